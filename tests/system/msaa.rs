//! Multisampling: a 4× frame resolved into a plain target smooths the
//! cube's outline and leaves every pixel inside a face as the
//! single-sampled frame has it (the shaders run once per pixel, at its
//! centre, either way; only a pixel whose samples fall on two faces, or
//! on a face and the background, blends), in the course's look and with
//! sRGB-correct lighting; the viewer refuses more samples than the driver
//! has, naming its maximum, and reports the samples in `--print-state`,
//! F8 cycling them.

use lueur::picture::{Expected, Limits, Picture, STEP};
use lueur_core::settings::ColorSpace;
use lueur_gl::ColorFormat;

use crate::support::*;
use crate::viewer_cli::{at, run_viewer, small_state, temp_png};

const SIZE: u32 = 256;

/// The cube's picture with `samples` samples per pixel.
fn cube(app: &mut lueur::App, samples: u32) -> Picture {
    app.res.settings.msaa_samples = samples;
    app.step(0.0);
    render_picture(app, SIZE, SIZE)
}

#[test]
fn msaa_smooths_the_outline_and_leaves_the_faces_alone() {
    smooths_the_outline_only(ColorSpace::Course);
}

#[test]
fn msaa_with_srgb_correct_lighting_resolves_into_the_encoding_target() {
    smooths_the_outline_only(ColorSpace::Srgb);
}

/// The 4× cube against the 1× cube in `space`: the same inside every
/// face (in sRGB-correct lighting, encoded once, by the multisampled
/// buffer, and resolved in linear light into the 8-bit target), between
/// the face and the background on the outline.
fn smooths_the_outline_only(space: ColorSpace) {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.color_space = space;
    assert!(app.renderer.limits().max_samples >= 4, "llvmpipe has 4×");
    // The face under each pixel, by its normal (None: the background).
    let face: Vec<Option<[i32; 3]>> = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8)
        .normal
        .iter()
        .map(|p| (p[3] != 0.0).then(|| [0, 1, 2].map(|i| (p[i] * 4.0).round() as i32)))
        .collect();
    let plain = cube(&mut app, 1);
    let smooth = cube(&mut app, 4);
    assert_eq!(app.frame.config.msaa_samples, 4);
    if space == ColorSpace::Srgb {
        assert_eq!(
            app.renderer.srgb_encoding(),
            Some(lueur_gl::SrgbEncoding::Framebuffer)
        );
    }

    let n = SIZE as usize;
    let neighbours = |x: usize, y: usize| {
        (y.saturating_sub(1)..=(y + 1).min(n - 1))
            .flat_map(move |j| (x.saturating_sub(1)..=(x + 1).min(n - 1)).map(move |i| j * n + i))
    };
    // Inside: the pixel and its eight neighbours on the same face.
    // Outline: a pixel with neighbours on the background and on one face
    // only, where the samples straddle the cube's outline.
    let mut inside = vec![false; n * n];
    let mut edge = Vec::new();
    for y in 0..n {
        for x in 0..n {
            let k = y * n + x;
            let mut faces: Vec<[i32; 3]> = neighbours(x, y).filter_map(|i| face[i]).collect();
            faces.sort_unstable();
            faces.dedup();
            let background = neighbours(x, y).any(|i| face[i].is_none());
            if face[k].is_some() && !background && faces.len() == 1 {
                inside[k] = true;
            } else if background && faces.len() == 1 {
                edge.push((k, faces[0]));
            }
        }
    }
    assert!(edge.len() > 200, "{} pixels on the outline", edge.len());
    let expected = Expected::masked(&plain, &inside).expect("one size");
    // Where a face's two triangles meet on its diagonal, each shades the
    // same point from its own vertices: a step of rounding, on a handful
    // of pixels.
    let limits = Limits {
        tolerance: 0.5 * STEP,
        max_beyond_fraction: 0.001,
        max_error: 1.5 * f64::from(STEP),
        min_pixels: 5_000,
        ..Limits::default()
    };
    assert_picture("msaa-inside", &smooth, &expected, &limits);

    // On the outline, a resolved pixel lies between the background and
    // the face's colour there (read two pixels inside the face, so a
    // highlight's gradient puts a few a little out of range), and
    // many take a value strictly between the two: with 4 samples, a pixel
    // whose centre is within 3/8 of a pixel of the outline.
    let (p, s) = (plain.rgb(), smooth.rgb());
    let background = p[0];
    let colour_of = |f: [i32; 3], near: usize| {
        let (x, y) = (near % n, near / n);
        let pixels: Vec<usize> = (y.saturating_sub(2)..=(y + 2).min(n - 1))
            .flat_map(|j| (x.saturating_sub(2)..=(x + 2).min(n - 1)).map(move |i| j * n + i))
            .filter(|&i| inside[i] && face[i] == Some(f))
            .collect();
        pixels.first().map(|&i| p[i])
    };
    let (mut between, mut outside) = (0, 0);
    for &(k, f) in &edge {
        let Some(surface) = colour_of(f, k) else {
            continue;
        };
        let range = |c: usize| (background[c].min(surface[c]), background[c].max(surface[c]));
        if (0..3).any(|c| s[k][c] < range(c).0 - 2.0 * STEP || s[k][c] > range(c).1 + 2.0 * STEP) {
            outside += 1;
        } else if (0..3)
            .any(|c| s[k][c] > range(c).0 + 2.0 * STEP && s[k][c] < range(c).1 - 2.0 * STEP)
        {
            between += 1;
        }
    }
    assert!(
        between > edge.len() / 4,
        "only {between} of {} outline pixels blend the face and the background",
        edge.len()
    );
    assert!(
        outside < edge.len() / 20,
        "{outside} of {} outline pixels left the range between the face and the background",
        edge.len()
    );
}

#[test]
fn the_viewer_refuses_more_samples_than_the_driver_has_and_reports_them() {
    let png = temp_png("msaa");
    let out = run_viewer(&[
        "--headless",
        "--software",
        "--size",
        "64x64",
        "--msaa",
        "8",
        "--out",
        png.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("--msaa") && err.contains("at most 4") && err.lines().count() == 1,
        "{err}"
    );

    let state = |args: &[&str]| small_state(&png, args);
    // Off by default on a software rasteriser; F8 steps through 2× and 4×.
    let default = state(&[]);
    assert_eq!(at(&default, "/settings/msaa_samples"), 1);
    assert_eq!(at(&default, "/settings/max_samples"), 4);
    assert_eq!(at(&state(&["--keys", "f8"]), "/settings/msaa_samples"), 2);
    assert_eq!(
        at(
            &state(&["--msaa", "4", "--keys", "f8"]),
            "/settings/msaa_samples"
        ),
        1
    );
    assert_eq!(at(&state(&["--msaa", "4"]), "/settings/msaa_samples"), 4);
    let _ = std::fs::remove_file(png);
}
