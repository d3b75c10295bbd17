//! Numerical stability at the extremes, each case with the picture it
//! should give (the spot, shininess, light-on-surface and mid-grey cases
//! are in `bump_spots`, tessellation levels 0 and 1000 in `terrain`):
//! shininess limits, degenerate teapot corners, a slide time of 10⁹ s,
//! the camera at the near and far planes, and a zero-size window. Colours
//! are read from float targets, so a NaN cannot hide behind 8-bit rounding.

use glam::Vec3;
use lueur::picture::{Expected, Limits, Picture, STEP, compare};
use lueur_core::settings::{ModelKind, Projection};
use lueur_core::{Material, TextureSet};
use lueur_gl::{ColorFormat, Offscreen, OffscreenSpec, Target};

use crate::support::*;

const SIZE: u32 = 128;

fn finite_in_unit_range(frame: &AovFrame, name: &str) {
    for (i, c) in frame.color.iter().enumerate() {
        assert!(
            c.iter().all(|v| v.is_finite() && (0.0..=1.0).contains(v)),
            "{name}: pixel {i} is {c:?}"
        );
    }
}

fn matches_reference(app: &lueur::App, frame: &AovFrame, name: &str) {
    let reference = phong_reference(frame, &lighting(app, 0));
    assert_matches(name, SIZE, &frame.color, &reference, 500);
}

/// A float render's colour, and the same expected wherever the model
/// covers a pixel.
fn covered_picture(frame: &AovFrame) -> (Picture, Expected) {
    let picture = Picture::from_rgba_f32(SIZE, SIZE, &frame.color).expect("a square render");
    let mask: Vec<bool> = frame.position.iter().map(|p| p[3] > 0.5).collect();
    let expected = Expected::masked(&picture, &mask).expect("one mask entry per pixel");
    (picture, expected)
}

fn mean_covered(frame: &AovFrame) -> f32 {
    let (sum, n) = frame.covered().fold((0.0, 0), |(s, n), i| {
        (s + frame.color[i][..3].iter().sum::<f32>(), n + 1)
    });
    sum / n.max(1) as f32
}

fn set_shininess(app: &mut lueur::App, s: f32) {
    app.world
        .get::<&mut Material>(app.model().unwrap())
        .unwrap()
        .shininess = s;
    app.step(0.0);
}

#[test]
fn shininess_at_its_limits_spreads_or_removes_the_highlight() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Sphere;
    set_shininess(&mut app, 90.0);
    let normal = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
    // 0: (R·O)^0 = 1 wherever R·O > 0: the whole lit side is highlighted.
    set_shininess(&mut app, 0.0);
    let zero = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
    finite_in_unit_range(&zero, "shininess 0");
    matches_reference(&app, &zero, "shininess-0");
    assert!(
        mean_covered(&zero) > mean_covered(&normal) + 0.2,
        "{} vs {}",
        mean_covered(&zero),
        mean_covered(&normal)
    );
    // 10⁻⁶ is that same picture, to the 8-bit step.
    set_shininess(&mut app, 1e-6);
    let tiny = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
    finite_in_unit_range(&tiny, "shininess 1e-6");
    let limits = Limits {
        tolerance: STEP,
        max_beyond_fraction: 0.0,
        min_pixels: 500,
        ..Limits::default()
    };
    let (_, zero_expected) = covered_picture(&zero);
    let (tiny_picture, _) = covered_picture(&tiny);
    assert_picture("shininess-1e-6", &tiny_picture, &zero_expected, &limits);
    // 10⁶: the highlight shrinks to nothing; the picture is the one
    // without any specular term.
    set_shininess(&mut app, 1e6);
    let huge = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
    finite_in_unit_range(&huge, "shininess 1e6");
    matches_reference(&app, &huge, "shininess-1e6");
    app.world
        .get::<&mut Material>(app.model().unwrap())
        .unwrap()
        .specular = glam::Vec4::ZERO;
    app.step(0.0);
    let matte = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
    let (huge_px, _) = covered_picture(&huge);
    let (_, matte_covered) = covered_picture(&matte);
    let c = compare(&huge_px, &matte_covered, TWO_STEPS).expect("one size");
    assert!(
        c.beyond <= 2,
        "{} pixels still show a highlight at shininess 10⁶",
        c.beyond
    );
}

#[test]
fn the_teapot_lid_knob_and_bottom_centre_are_lit_smoothly() {
    // The Bézier patches collapse a whole edge to one point at the knob
    // and at the bottom centre; seen from straight above and below, those
    // points are in the middle of the picture and must be lit like their
    // neighbours: unit normals pointing at the camera, colours matching
    // the reference.
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Teapot;
    for (name, phi) in [("above", 89.0), ("below", -89.0)] {
        app.res.camera.theta_deg = 0.0;
        app.res.camera.phi_deg = phi;
        app.step(0.0);
        let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
        finite_in_unit_range(&frame, name);
        matches_reference(&app, &frame, &format!("teapot-{name}"));
        // The centre pixel: on the knob or the bottom, facing the camera.
        let centre = (SIZE / 2 * SIZE + SIZE / 2) as usize;
        let n = frame.normal[centre];
        assert!(
            frame.position[centre][3] > 0.5,
            "{name}: the centre is not covered"
        );
        let n = Vec3::new(n[0], n[1], n[2]);
        assert!(
            (n.length() - 1.0).abs() < 1e-3 && n.z > 0.9,
            "{name}: centre normal {n}"
        );
    }
}

#[test]
fn after_a_billion_seconds_the_slide_offset_is_still_exact() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Sphere;
    app.res.settings.color_texture = lueur_core::settings::ColorTexture::Earth;
    app.res.settings.time_running = true;
    app.step(0.25);
    let short = render_picture(&mut app, SIZE, SIZE);
    let expected = app
        .world
        .get::<&TextureSet>(app.model().unwrap())
        .unwrap()
        .slide_offset;
    app.push_input(lueur_core::InputEvent::Command(
        lueur_core::Command::ResetTime,
    ));
    app.step(0.0);
    app.step(1e9);
    app.step(0.25);
    let offset = app
        .world
        .get::<&TextureSet>(app.model().unwrap())
        .unwrap()
        .slide_offset;
    // 10⁹ s × 0.05 widths/s is a whole number of widths: the offset is the
    // one of 0.25 s, to f64 precision, and the picture is identical.
    assert!((offset - expected).abs() < 1e-9, "{offset} vs {expected}");
    let long = render_picture(&mut app, SIZE, SIZE);
    assert_same("slide-1e9", &long, &short);
}

#[test]
fn the_camera_at_the_near_and_far_planes_draws_only_finite_colours() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Sphere;
    // The eye on the +Z axis; the sphere's front point is at z = 5.
    app.res.camera.theta_deg = 0.0;
    app.res.camera.phi_deg = 0.0;
    let near = app.res.camera.near;
    let far = app.res.camera.far;
    for (name, distance) in [("near", 5.0 + near), ("far", far)] {
        app.res.camera.distance = distance;
        app.step(0.0);
        let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
        finite_in_unit_range(&frame, name);
        let covered = frame.covered().count();
        if name == "near" {
            // At the near plane the sphere fills the view, and every pixel
            // is lit as the reference says.
            assert!(
                covered > (SIZE * SIZE) as usize * 9 / 10,
                "near: {covered} pixels"
            );
            matches_reference(&app, &frame, "camera-near");
        } else {
            // The sphere's centre on the far plane: its front half survives,
            // a whole disc, and nothing beyond the plane.
            let f = (SIZE as f32 / 2.0) / (app.res.camera.fovy_deg.to_radians() / 2.0).tan();
            let radius_px = f * 5.0 / (far * far - 25.0).sqrt();
            let disc = std::f32::consts::PI * radius_px * radius_px;
            assert!(
                covered as f32 > 0.8 * disc && (covered as f32) < 1.2 * disc,
                "far: {covered} pixels, the disc has {disc:.0}"
            );
            for i in frame.covered() {
                let z = -frame.position[i][2];
                assert!(z <= far * 1.001, "a fragment beyond the far plane at {z}");
            }
            matches_reference(&app, &frame, "camera-far");
        }
    }
}

#[test]
fn an_orthographic_view_of_a_zero_size_window_draws_nothing_and_recovers() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.projection = Projection::Orthographic;
    let gl = std::sync::Arc::clone(app.renderer.gl());
    let target = Offscreen::new(
        &gl,
        OffscreenSpec {
            width: 4,
            height: 4,
            color: ColorFormat::Rgba32F,
            aov: false,
            samples: 0,
        },
    )
    .expect("target");
    // A minimised window: the state is still sane and nothing is drawn.
    app.set_viewport(0, 0);
    app.step(0.016);
    let projection = app.res.camera.projection(Projection::Orthographic, 0, 0);
    assert!(projection.to_cols_array().iter().all(|v| v.is_finite()));
    app.render(Target::Offscreen(&target));
    assert!(
        app.state()
            .scene
            .projection_matrix
            .iter()
            .all(|v| v.is_finite())
    );
    // Back to 4×4: a finite picture of the cube's middle.
    app.set_viewport(4, 4);
    app.render(Target::Offscreen(&target));
    let px = target.read_color_f32(&gl);
    assert!(px.iter().flatten().all(|v| v.is_finite()));
    assert!(
        px.iter().any(|p| (p[0] - 0.2).abs() > 0.01),
        "the cube is drawn again"
    );
    target.delete(&gl);
}
