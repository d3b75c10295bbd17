//! `examples/minimal.rs`, the engine used without the viewer: its render
//! shows the lit sphere, at the size the camera gives it, lit as the CPU
//! reference says.

use lueur::picture::{Expected, Limits, Picture};
use lueur_shading::Lighting;

use crate::support::*;

// The example's own file, so the test runs the code a newcomer copies;
// its `main` (which only saves the PNG) is not called here.
#[allow(dead_code)]
#[path = "../../examples/minimal.rs"]
mod example;

#[test]
fn the_minimal_example_draws_its_lit_sphere() {
    let (w, h) = (example::WIDTH, example::HEIGHT);
    let (frame, pixels) = example::render(w, h).expect("the example renders");
    let picture = Picture::from_rgba8(w, h, &pixels).expect("a whole frame");
    assert_eq!(frame.draws.len(), 1);
    assert_eq!(frame.light_count, 1);

    // The sphere covers the disc the camera's projection gives it.
    let camera = lueur_core::Camera::default();
    let focal_px = h as f32 / 2.0 / (camera.fovy_deg.to_radians() / 2.0).tan();
    let r = example::RADIUS;
    let radius_px = focal_px * r / (camera.distance * camera.distance - r * r).sqrt();
    let disc = std::f32::consts::PI * radius_px * radius_px / (w * h) as f32;
    let drawn = drawn_fraction(&picture) as f32;
    assert!(
        (drawn - disc).abs() < 0.05 * disc,
        "{:.2} % drawn, the disc is {:.2} %",
        100.0 * drawn,
        100.0 * disc
    );

    // Every pixel well inside the silhouette (facing the eye at more than
    // 0.3) against the CPU reference at the analytic sphere's point and
    // normal.
    let lighting = Lighting::from_frame(&frame, frame.draws[0].slot as usize);
    let view_model = frame.view * frame.draws[0].model;
    let mut expected = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let dir = ray_through_pixel(frame.projection, w, h, x, y);
            let hit = ray_ellipsoid(view_model, dir).filter(|(_, n)| n.dot(-dir) > 0.3);
            expected.push(hit.map(|(p, n)| lighting.shade(p, n).truncate().to_array()));
        }
    }
    let expected = Expected::new(w, h, expected).expect("one colour per pixel");
    // The lighting tests' bound: the 64 × 32 mesh's interpolated normals
    // are within it of the analytic sphere's away from the silhouette.
    let limits = Limits {
        tolerance: TWO_STEPS,
        max_beyond_fraction: MAX_BAD_FRACTION,
        min_pixels: 10_000,
        ..Limits::default()
    };
    assert_picture("minimal-example", &picture, &expected, &limits);
}
