//! The cost floor (`RenderConfig::floor`, the viewer's `--floor`): each
//! lit mesh drawn with its own vertices and colour texture by a program
//! that writes only the texel, in one pass, so that what the bench
//! measures above it is the lighting's cost.

use lueur_core::settings::ColorTexture;
use lueur_gl::ColorFormat;

use crate::support::*;
use crate::viewer_cli::{at, small_state, temp_png};

const SIZE: u32 = 256;

#[test]
fn the_floor_writes_the_texel_the_lit_program_samples_in_one_pass() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.color_texture = ColorTexture::Earth;
    app.step(0.0);
    let lit = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
    // The Earth's dark texels are discarded: a depth pass (the cube's
    // front faces, then its back faces), then the shading.
    let lit_draws = app.renderer.stats().draw_calls;

    app.render.floor = true;
    let floor = render_picture(&mut app, SIZE, SIZE);
    assert!(app.frame.config.floor);
    assert_eq!(
        app.renderer.stats().draw_calls + 2,
        lit_draws,
        "the floor draws the cube in one pass"
    );
    // Where the lit program kept a front face's texel (a discarded one
    // shows the cube's inside, which the floor hides), the floor shows
    // that texel, to the 8-bit rounding of the target.
    let mut compared = 0;
    let mut worst = 0.0f32;
    for i in lit.covered() {
        let t = lit.texel_color[i];
        let front = lit.normal[i][3] > 0.0;
        let kept = front && t[3] > 0.5 && (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt() >= 0.55;
        if !kept {
            continue;
        }
        for (f, t) in floor.rgb()[i].iter().zip(t) {
            worst = worst.max((f - t).abs());
        }
        compared += 1;
    }
    assert!(compared > 3_000, "only {compared} pixels compared");
    assert!(
        worst <= 0.6 / 255.0,
        "the floor is up to {worst} from the texel"
    );
    // And it is not the lit picture.
    let differ = lit
        .covered()
        .filter(|&i| (0..3).any(|c| (lit.color[i][c] - floor.rgb()[i][c]).abs() > 0.1))
        .count();
    assert!(differ > compared / 4, "only {differ} pixels changed");
}

#[test]
fn an_untextured_floor_is_white_and_the_state_report_says_floor() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.step(0.0);
    // The floor writes no AOV: the lit frame says which pixels the cube covers.
    let covered: Vec<usize> = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8)
        .covered()
        .collect();
    app.render.floor = true;
    let floor = render_picture(&mut app, SIZE, SIZE);
    assert!(covered.len() > 5_000, "{} pixels covered", covered.len());
    assert!(
        covered
            .iter()
            .all(|&i| floor.rgb()[i].iter().all(|&c| c == 1.0)),
        "a covered pixel of the untextured floor is not white: {:?}",
        covered
            .iter()
            .map(|&i| floor.rgb()[i])
            .find(|p| p.iter().any(|&c| c != 1.0))
    );

    let png = temp_png("floor");
    let args = |floor: bool| small_state(&png, if floor { &["--floor"] } else { &[] });
    assert_eq!(at(&args(true), "/shaders/floor"), true);
    assert_eq!(at(&args(false), "/shaders/floor"), false);
    let _ = std::fs::remove_file(png);
}
