//! Flat inputs (`LUEUR_FLAT_INPUTS`): the lit fragment shaders take what they
//! read from the blocks (the material's and lights' colour products, the
//! shininess, the attenuation, the spot exponent, two-sided lighting and
//! the slide offset) from flat inputs main.vert fills, instead of reading
//! the blocks per fragment. On llvmpipe, the renderer's default there,
//! they must draw exactly what the block reads draw, in every switch the
//! fragment shader has, and stay off where the inputs would not fit.

use std::path::PathBuf;

use lueur::app::{App, SceneSource};
use lueur::picture::{Expected, compare};
use lueur_core::ShaderMode;

use crate::scenes::{scene_app, scene_path};
use crate::support::*;

/// Four lights (the most whose flat inputs fit llvmpipe's 128
/// components), attenuated, one of them without colour, two-sided
/// lighting, a sliding discarding texture on a torus seen through its
/// holes, a bumped sphere and a plain cube. `{checker}` and `{bubbles}`
/// are the textures' paths.
const FOUR_LIGHTS: &str = r#"(
    camera: (theta_deg: 20, phi_deg: 25, distance: 9),
    light_model: (ambient: (0.15, 0.1, 0.1), two_side: true),
    lights: [
        (position: (-4, 3, 4), diffuse: (1, 0.4, 0.3), specular: (1, 0.8, 0.6), attenuation: (1, 0.05, 0.01)),
        (position: (4, 2, 3), diffuse: (0.3, 1, 0.4), specular: (0.5, 1, 0.5), attenuation: (0.5, 0.1, 0.0)),
        (position: (0, -4, 2), diffuse: (0.2, 0.3, 1), specular: (0.4, 0.4, 1)),
        (position: (0, 5, -3), ambient: (0, 0, 0), diffuse: (0, 0, 0), specular: (0, 0, 0)),
    ],
    materials: {
        "shiny": (emission: (0.05, 0.0, 0.02), ambient: (0.3, 0.3, 0.3), diffuse: (0.8, 0.7, 0.6), specular: (1, 1, 1), shininess: 60),
    },
    objects: [
        (mesh: Torus(major_radius: 0.75, minor_radius: 0.35, major_segments: 48, minor_segments: 24), material: Some("shiny"), position: (-2, 0, 0),
         textures: Some((color: Some("{checker}"), slide_per_sec: 0.1, discard_dark: true))),
        (mesh: Sphere(radius: 1, slices: 48, stacks: 24), material: Some("shiny"), position: (2, 0, 0),
         textures: Some((normal: Some("{bubbles}")))),
        (mesh: Cube(), material: Some("shiny"), position: (0, 2, -1), scale: 0.6),
    ],
)"#;

/// Eight lights: more flat inputs than llvmpipe takes.
const EIGHT_LIGHTS: &str = r#"(
    lights: [
        (position: (-4, 3, 4)), (position: (4, 3, 4)), (position: (-4, -3, 4)), (position: (4, -3, 4)),
        (position: (-4, 3, -4)), (position: (4, 3, -4)), (position: (-4, -3, -4)), (position: (4, -3, -4)),
    ],
    objects: [(mesh: Sphere(radius: 2, slices: 32, stacks: 16))],
)"#;

/// `text` as a scene file under the test output folder.
fn write_scene(name: &str, text: &str) -> PathBuf {
    let dir = output_dir();
    std::fs::create_dir_all(&dir).expect("the test output folder");
    let path = dir.join(format!("flat-inputs-{name}.ron"));
    std::fs::write(&path, text).expect("the scene is written");
    path
}

/// The app's state drawn with flat inputs and with block reads: the
/// largest channel difference in 8-bit steps, and whether the two drew
/// with different programs.
fn flat_against_blocks(app: &mut App, width: u32, height: u32) -> (f64, bool) {
    let chosen = app.render.flat_inputs;
    app.render.flat_inputs = true;
    let flat = render_picture(app, width, height);
    let flat_program = app.renderer.main_program_id();
    app.render.flat_inputs = false;
    let blocks = render_picture(app, width, height);
    let block_program = app.renderer.main_program_id();
    app.render.flat_inputs = chosen;
    let worst = compare(&flat, &Expected::all(&blocks), 0.0)
        .expect("pictures of one size")
        .max_steps();
    assert!(drawn_fraction(&flat) > 0.05, "nothing drawn");
    (worst, flat_program != block_program)
}

fn assert_same_both_ways(app: &mut App, what: &str) {
    for mode in [ShaderMode::Specialized, ShaderMode::Uniform] {
        app.render.shader_mode = mode;
        let (worst, other_program) = flat_against_blocks(app, 160, 120);
        assert!(
            other_program,
            "{what} ({mode:?}): flat inputs did not build a program of their own"
        );
        assert_eq!(
            worst, 0.0,
            "{what} ({mode:?}): flat inputs and block reads differ by {worst}/255"
        );
    }
}

#[test]
fn flat_inputs_draw_exactly_what_the_block_reads_draw() {
    let ctx = context();
    let app = tp_app(&ctx);
    assert!(
        app.render.flat_inputs && app.renderer.flat_inputs_fit(3),
        "llvmpipe takes flat inputs by default for the TP's three lights (limit {} components)",
        app.renderer.limits().max_varying_components
    );
    // Phong, Gouraud, Blinn, the Earth sliding (`a` runs time), checker
    // and bubbles (discard, bump mapping), spots of both styles, the
    // sphere, tangent-space bump mapping.
    for keys in [
        "",
        "p",
        "r",
        "t a",
        "t t e e",
        "t t e e y",
        "y d",
        "m m y",
        "t t t e f2",
    ] {
        let mut app = tp_app(&ctx);
        press(&mut app, keys);
        app.step(0.3);
        assert_same_both_ways(&mut app, &format!("TP `{keys}`"));
    }
    for name in ["earth", "spots", "gallery"] {
        let mut app = scene_app(&ctx, SceneSource::File(scene_path(name)));
        app.step(0.0);
        assert_same_both_ways(&mut app, name);
    }
    let textures = lueur::assets::default_assets_dir().join("textures");
    let text = FOUR_LIGHTS
        .replace(
            "{checker}",
            &textures.join("checkerboard.png").to_string_lossy(),
        )
        .replace(
            "{bubbles}",
            &textures.join("bubbles-normal.png").to_string_lossy(),
        );
    let mut app = scene_app(&ctx, SceneSource::File(write_scene("four-lights", &text)));
    press(&mut app, "a");
    app.step(0.25);
    assert_eq!(app.frame.light_count, 4);
    assert!(app.render.flat_inputs && app.renderer.flat_inputs_fit(4));
    assert_same_both_ways(&mut app, "four attenuated lights, two-sided");
}

#[test]
fn flat_inputs_stay_off_where_they_would_not_fit() {
    let ctx = context();
    let app = tp_app(&ctx);
    let max = app.renderer.limits().max_varying_components;
    assert!(max >= 64, "the driver reports {max} varying components");
    // 4 components for each of 10 + 5 n slots.
    for lights in 0..=8 {
        let n = lights.max(1);
        assert_eq!(
            app.render.flat_inputs && app.renderer.flat_inputs_fit(lights),
            4 * (10 + 5 * n) <= max as usize,
            "{lights} lights under a limit of {max}"
        );
    }
    // Eight lights do not fit llvmpipe's 128: forced on, the renderer
    // reads the blocks, and draws what it draws with them.
    let mut app = scene_app(
        &ctx,
        SceneSource::File(write_scene("eight-lights", EIGHT_LIGHTS)),
    );
    app.step(0.0);
    assert_eq!(app.frame.light_count, 8);
    app.render.flat_inputs = true;
    assert_eq!(
        app.renderer.flat_inputs_fit(8),
        4 * (10 + 5 * 8) <= max as usize
    );
    let forced = render_picture(&mut app, 64, 64);
    let forced_program = app.renderer.main_program_id();
    app.render.flat_inputs = false;
    let blocks = render_picture(&mut app, 64, 64);
    assert!(drawn_fraction(&blocks) > 0.05);
    if !app.renderer.flat_inputs_fit(8) {
        assert_eq!(forced_program, app.renderer.main_program_id());
    }
    let worst = compare(&forced, &Expected::all(&blocks), 0.0)
        .expect("pictures of one size")
        .max_steps();
    assert_eq!(worst, 0.0);
}
