//! F9 with a course folder: the student's picture beside lueur's
//! reference of the same state, split by a line the mouse drags, and
//! their difference through the colour scale of `lueur_gl::compare`.
//! The reference is taken here the independent way, by drawing without
//! the course folder; the pictures are read back byte for byte.

use std::path::PathBuf;

use lueur_core::InputEvent;
use lueur_core::commands::MouseButton;
use lueur_core::settings::{CompareView, ModelKind, Specular};
use lueur_gl::CourseShaders;
use lueur_gl::compare::difference_colour;

use crate::support::*;

const W: u32 = 200;
const H: u32 = 150;

/// A copy of lueur's course set whose Phong program's Blinn half vector
/// is `L − O` (a student's sign slip).
fn slipped_half_vector(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lueur-compare-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let own = lueur::assets::default_shader_dir().join("course");
    for f in lueur_gl::renderer::course::COURSE_FILES {
        std::fs::copy(own.join(f), dir.join(f)).unwrap();
    }
    let p = dir.join("phong.fragments.glsl");
    let text = std::fs::read_to_string(&p).unwrap();
    let slipped = text.replace("unitaire(L + O, N)", "unitaire(L - O, N)");
    assert_ne!(
        slipped, text,
        "the half vector is where the test expects it"
    );
    std::fs::write(&p, slipped).unwrap();
    dir
}

/// The app on the Blinn sphere drawn by the course folder `dir`.
fn blinn_sphere(ctx: &lueur_gl::Headless, dir: &std::path::Path) -> lueur::App {
    let mut app = tp_app(ctx);
    app.set_course_shaders(Some(CourseShaders::from_dir(dir).unwrap()))
        .unwrap();
    app.res.settings.model = ModelKind::Sphere;
    app.res.settings.specular = Specular::Blinn;
    app.step(0.0);
    app
}

/// The student's picture and lueur's (drawn without the course folder),
/// as the view shows them alone.
fn both(app: &mut lueur::App, dir: &std::path::Path) -> (Vec<u8>, Vec<u8>) {
    app.res.settings.compare = CompareView::Yours;
    let yours = render_rgba8(app, W, H);
    app.renderer.set_course_shaders(None).unwrap();
    let reference = render_rgba8(app, W, H);
    app.renderer
        .set_course_shaders(Some(CourseShaders::from_dir(dir).unwrap()))
        .unwrap();
    (yours, reference)
}

fn px(rgba: &[u8], x: u32, y: u32) -> [u8; 3] {
    let i = ((y * W + x) * 4) as usize;
    [rgba[i], rgba[i + 1], rgba[i + 2]]
}

#[test]
fn the_split_view_shows_yours_left_of_the_line_and_the_reference_right_of_it() {
    let ctx = context();
    let dir = slipped_half_vector("split");
    let mut app = blinn_sphere(&ctx, &dir);
    let (yours, reference) = both(&mut app, &dir);
    // The slip shows: without a difference on both sides of the line
    // this test could not tell the halves apart.
    let line = 0.45_f32;
    let line_x = line * W as f32;
    let differ = |left: bool| {
        (0..H)
            .flat_map(|y| (0..W).map(move |x| (x, y)))
            .filter(|&(x, _)| ((x as f32 + 0.5) < line_x - 1.0) == left)
            .filter(|&(x, y)| px(&yours, x, y) != px(&reference, x, y))
            .count()
    };
    assert!(
        differ(true) > 20 && differ(false) > 20,
        "{} {}",
        differ(true),
        differ(false)
    );
    app.res.settings.compare = CompareView::Split;
    app.res.settings.compare_split = line;
    let split = render_rgba8(&mut app, W, H);
    for y in 0..H {
        for x in 0..W {
            let centre = x as f32 + 0.5;
            let want = if (centre - line_x).abs() <= lueur_gl::compare::SPLIT_LINE_HALF_WIDTH {
                [255; 3]
            } else if centre < line_x {
                px(&yours, x, y)
            } else {
                px(&reference, x, y)
            };
            assert_eq!(px(&split, x, y), want, "pixel {x},{y}");
        }
    }
    // The line follows a drag that starts on it (within a few pixels),
    // and only such a drag: another turns the model.
    app.set_viewport(W, H);
    let on_line = (line_x + 3.0, 70.0);
    app.push_input(InputEvent::Drag {
        button: MouseButton::Left,
        dx: 40.0,
        dy: 5.0,
        from: Some(on_line),
    });
    app.step(0.0);
    let moved = app.res.settings.compare_split;
    assert!(
        (moved - (on_line.0 + 40.0) / W as f32).abs() < 1e-6,
        "{moved}"
    );
    let model = app.state().scene.model.unwrap().model_matrix;
    app.push_input(InputEvent::Drag {
        button: MouseButton::Left,
        dx: 40.0,
        dy: 0.0,
        from: Some((10.0, 70.0)),
    });
    app.step(0.0);
    assert_eq!(app.res.settings.compare_split, moved);
    assert_ne!(app.state().scene.model.unwrap().model_matrix, model);
    // Dragged past the edge, the line stays in the view.
    app.push_input(InputEvent::Drag {
        button: MouseButton::Left,
        dx: 1e9,
        dy: 0.0,
        from: Some((moved * W as f32, 70.0)),
    });
    app.step(0.0);
    assert_eq!(app.res.settings.compare_split, 1.0);
    // A value that is not a number leaves the line where it is.
    for v in [f32::NAN, f32::INFINITY] {
        app.push_input(InputEvent::Set(lueur_core::SetValue::CompareSplit(v)));
        app.step(0.0);
        assert_eq!(app.res.settings.compare_split, 1.0);
    }
    app.push_input(InputEvent::Set(lueur_core::SetValue::CompareSplit(-3.0)));
    app.step(0.0);
    assert_eq!(app.res.settings.compare_split, 0.0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_difference_view_is_the_colour_scale_of_the_largest_channel_difference() {
    let ctx = context();
    let dir = slipped_half_vector("difference");
    let mut app = blinn_sphere(&ctx, &dir);
    let (yours, reference) = both(&mut app, &dir);
    app.res.settings.compare = CompareView::Difference;
    let diff = render_rgba8(&mut app, W, H);
    let mut strong = 0;
    for y in 0..H {
        for x in 0..W {
            let (a, b) = (px(&yours, x, y), px(&reference, x, y));
            let steps = (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap();
            strong += usize::from(steps >= 32);
            let want = difference_colour(f32::from(steps)).map(|v| v * 255.0);
            let got = px(&diff, x, y);
            for c in 0..3 {
                assert!(
                    (f32::from(got[c]) - want[c]).abs() <= 1.0,
                    "pixel {x},{y}: {got:?} for a difference of {steps} steps (want {want:?})"
                );
            }
        }
    }
    // The slipped half vector moves the highlight: red where it was and
    // where it went.
    assert!(strong > 50, "{strong} pixels differ by 32 steps or more");
    // The right set beside the reference, in a state of each part (the
    // view follows the keys): black but for a step or two of rounding,
    // and the outline.
    let own = lueur::assets::default_shader_dir().join("course");
    let mut app = blinn_sphere(&ctx, &own);
    app.res.settings.compare = CompareView::Difference;
    for keys in ["", "p t t e y d", "9 u u u u"] {
        press(&mut app, keys);
        let diff = render_rgba8(&mut app, W, H);
        let loud = (0..H)
            .flat_map(|y| (0..W).map(move |x| (x, y)))
            .filter(|&(x, y)| px(&diff, x, y).iter().any(|&v| v > 100))
            .count();
        assert!(
            loud * 500 < (W * H) as usize,
            "after `{keys}`: {loud} pixels differ by more than 3 steps"
        );
    }
    assert!(app.res.settings.show_terrain && app.res.settings.tess_inner == 12);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn f9_without_a_course_folder_says_what_it_needs() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    press(&mut app, "f9");
    assert_eq!(app.res.settings.compare, CompareView::Yours);
    assert!(
        app.messages
            .iter()
            .any(|m| m.starts_with("f9:") && m.contains("--course-shaders DIR")),
        "{:?}",
        app.messages
    );
    // With a folder, F9 cycles the three views; leaving the folder goes
    // back to the student's picture.
    let own = lueur::assets::default_shader_dir().join("course");
    app.set_course_shaders(Some(CourseShaders::from_dir(&own).unwrap()))
        .unwrap();
    let mut seen = Vec::new();
    for _ in 0..3 {
        press(&mut app, "f9");
        seen.push(app.res.settings.compare);
    }
    assert_eq!(
        seen,
        [
            CompareView::Split,
            CompareView::Difference,
            CompareView::Yours
        ]
    );
    press(&mut app, "f9");
    app.set_course_shaders(None).unwrap();
    assert_eq!(app.res.settings.compare, CompareView::Yours);
}
