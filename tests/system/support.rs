//! Shared machinery of the system tests: a headless context per test,
//! the TP app, renders into AOV targets, the CPU reference for a frame's
//! uniform blocks, and image comparison that writes `actual`/`expected`/
//! `diff` PNGs under `target/test-output/` when it fails.

use std::path::PathBuf;
use std::sync::Arc;

use glam::{Mat3, Mat4, Vec3, Vec4};
use lueur::app::{App, AppOptions};
use lueur_gl::{
    Aov, ColorFormat, DevicePreference, Headless, Offscreen, OffscreenSpec, Target, create_headless,
};
use lueur_shading::Lighting;

/// A headless context current on this test's thread (contexts are not
/// `Send`, so every test makes its own; after the first one in the
/// process a context costs a couple of milliseconds).
pub fn context() -> Headless {
    create_headless(DevicePreference::Software)
        .expect("a headless OpenGL 4.1 (or newer) core context (Mesa llvmpipe)")
}

/// The TP app on `ctx`, with the axes and light markers hidden so only
/// the model covers pixels.
pub fn tp_app(ctx: &Headless) -> App {
    let mut app = App::new(Arc::clone(&ctx.gl), &AppOptions::default()).expect("the TP app starts");
    app.res.settings.show_axes = false;
    app
}

/// What an AOV render gives back, top row first.
pub struct AovFrame {
    /// Colour, from an RGBA8 or a float target, in [0, 1].
    pub color: Vec<[f32; 4]>,
    /// Camera-space position, w = 1 where covered.
    pub position: Vec<[f32; 4]>,
    /// Normal before bump mapping, w = ±1 where covered.
    pub normal: Vec<[f32; 4]>,
    /// Normal-map texel, w = 1 where sampled.
    pub texel_normal: Vec<[f32; 4]>,
    /// Colour texel, w = 1 where sampled.
    pub texel_color: Vec<[f32; 4]>,
    /// Camera-space tangent, w = handedness.
    pub tangent: Vec<[f32; 4]>,
}

impl AovFrame {
    /// Pixels the model covers.
    pub fn covered(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.position.len()).filter(|&i| self.position[i][3] > 0.5)
    }
}

/// Steps nothing, extracts and renders the app's current state into a
/// target with the AOV attachments.
pub fn render_aov(app: &mut App, width: u32, height: u32, color: ColorFormat) -> AovFrame {
    let gl = Arc::clone(app.renderer.gl());
    let spec = OffscreenSpec {
        width,
        height,
        color,
        aov: true,
        samples: 0,
    };
    let target = Offscreen::new(&gl, spec).expect("an AOV target");
    app.set_viewport(width, height);
    app.render(Target::Offscreen(&target));
    let color_px = match color {
        ColorFormat::Rgba8 => target
            .read_rgba8(&gl)
            .chunks_exact(4)
            .map(|c| std::array::from_fn(|i| c[i] as f32 / 255.0))
            .collect(),
        ColorFormat::Rgba32F => target.read_color_f32(&gl),
    };
    let frame = AovFrame {
        color: color_px,
        position: target.read_aov(&gl, Aov::Position),
        normal: target.read_aov(&gl, Aov::Normal),
        texel_normal: target.read_aov(&gl, Aov::TexelNormal),
        texel_color: target.read_aov(&gl, Aov::TexelColor),
        tangent: target.read_aov(&gl, Aov::Tangent),
    };
    target.delete(&gl);
    frame
}

/// Renders into a plain RGBA8 target and returns the pixels.
pub fn render_rgba8(app: &mut App, width: u32, height: u32) -> Vec<u8> {
    let gl = Arc::clone(app.renderer.gl());
    let target = Offscreen::new(&gl, OffscreenSpec::rgba8(width, height)).expect("a target");
    app.set_viewport(width, height);
    app.render(Target::Offscreen(&target));
    let px = target.read_rgba8(&gl);
    target.delete(&gl);
    px
}

/// The CPU reference of draw `draw`'s lighting, read from the frame's
/// uniform blocks as the shaders read them.
pub fn lighting(app: &App, draw: usize) -> Lighting {
    Lighting::from_frame(&app.frame, app.frame.draws[draw].slot as usize)
}

/// Result of a per-pixel comparison.
#[derive(Debug)]
pub struct Comparison {
    /// Pixels compared.
    pub compared: usize,
    /// Pixels above the tolerance.
    pub bad: usize,
    /// Largest error of any channel.
    pub max_error: f32,
}

impl Comparison {
    /// Fraction of compared pixels within the tolerance.
    pub fn good_fraction(&self) -> f64 {
        if self.compared == 0 {
            0.0
        } else {
            1.0 - self.bad as f64 / self.compared as f64
        }
    }
}

/// Folder for failure images.
pub fn output_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target")
        .join("test-output");
    let _ = std::fs::create_dir_all(&dir);
    dir
}

fn to_png(px: &[[f32; 4]], width: u32, height: u32) -> Vec<u8> {
    px.iter()
        .flat_map(|p| {
            let c = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
            [c(p[0]), c(p[1]), c(p[2]), 255]
        })
        .take((width * height * 4) as usize)
        .collect()
}

/// Writes `name-actual.png`, `name-expected.png` and `name-diff.png`
/// (the error ×10) under `target/test-output/`.
pub fn write_failure(
    name: &str,
    width: u32,
    height: u32,
    actual: &[[f32; 4]],
    expected: &[Option<[f32; 4]>],
) {
    let dir = output_dir();
    let exp: Vec<[f32; 4]> = expected
        .iter()
        .map(|e| e.unwrap_or([1.0, 0.0, 1.0, 1.0]))
        .collect();
    let diff: Vec<[f32; 4]> = actual
        .iter()
        .zip(expected)
        .map(|(a, e)| match e {
            Some(e) => std::array::from_fn(|i| {
                if i == 3 {
                    1.0
                } else {
                    (a[i] - e[i]).abs() * 10.0
                }
            }),
            None => [0.0, 0.0, 0.0, 1.0],
        })
        .collect();
    for (suffix, img) in [
        ("actual", actual),
        ("expected", &exp[..]),
        ("diff", &diff[..]),
    ] {
        let path = dir.join(format!("{name}-{suffix}.png"));
        let _ = image::save_buffer(
            &path,
            &to_png(img, width, height),
            width,
            height,
            image::ColorType::Rgba8,
        );
    }
}

/// Compares the RGB of `actual` with `expected` wherever `expected` is
/// `Some`, writing the failure images when more than `max_bad_fraction`
/// of the pixels differ by more than `tolerance`.
pub fn compare(
    name: &str,
    width: u32,
    height: u32,
    actual: &[[f32; 4]],
    expected: &[Option<[f32; 4]>],
    tolerance: f32,
    max_bad_fraction: f64,
) -> Comparison {
    let mut c = Comparison {
        compared: 0,
        bad: 0,
        max_error: 0.0,
    };
    for (a, e) in actual.iter().zip(expected) {
        let Some(e) = e else { continue };
        c.compared += 1;
        let err = (0..3).map(|i| (a[i] - e[i]).abs()).fold(0.0, f32::max);
        c.max_error = c.max_error.max(err);
        if err > tolerance {
            c.bad += 1;
        }
    }
    if c.compared == 0 || (c.bad as f64) > max_bad_fraction * c.compared as f64 {
        write_failure(name, width, height, actual, expected);
    }
    c
}

/// Compares a square render with its reference at the lighting
/// tolerance ([`TWO_STEPS`] on all but [`MAX_BAD_FRACTION`] of the
/// pixels) and asserts that, and that at least `min_pixels` were compared.
pub fn assert_matches(
    name: &str,
    size: u32,
    actual: &[[f32; 4]],
    reference: &[Option<[f32; 4]>],
    min_pixels: usize,
) -> Comparison {
    let c = compare(
        name,
        size,
        size,
        actual,
        reference,
        TWO_STEPS,
        MAX_BAD_FRACTION,
    );
    assert!(
        c.compared > min_pixels && c.good_fraction() >= 1.0 - MAX_BAD_FRACTION,
        "{name}: {c:?}"
    );
    c
}

/// `reference` times the colour texel the GPU sampled, where it sampled one.
pub fn times_texel(reference: &[Option<[f32; 4]>], frame: &AovFrame) -> Vec<Option<[f32; 4]>> {
    reference
        .iter()
        .zip(&frame.texel_color)
        .map(|(r, t)| {
            r.filter(|_| t[3] > 0.5)
                .map(|r| [r[0] * t[0], r[1] * t[1], r[2] * t[2], 1.0])
        })
        .collect()
}

/// The CPU reference colour of every covered pixel of an AOV frame, for
/// a Phong-lit, untextured draw.
pub fn phong_reference(frame: &AovFrame, lighting: &Lighting) -> Vec<Option<[f32; 4]>> {
    (0..frame.position.len())
        .map(|i| {
            let p = frame.position[i];
            (p[3] > 0.5).then(|| {
                let n = frame.normal[i];
                lighting
                    .shade(Vec3::new(p[0], p[1], p[2]), Vec3::new(n[0], n[1], n[2]))
                    .to_array()
            })
        })
        .collect()
}

/// Two 8-bit steps: the tolerance of GPU-vs-CPU lighting comparisons
/// (one for float rounding in pow, one for the 8-bit quantisation).
pub const TWO_STEPS: f32 = 2.0 / 255.0;

/// At least 99.9 % of the covered pixels must be within tolerance; the
/// rest are pixels whose interpolated inputs sit on a threshold (N·L = 0,
/// a highlight's steepest slope).
pub const MAX_BAD_FRACTION: f64 = 0.001;

/// Unit camera-space direction through the centre of pixel (x, y) (top
/// row first) for a perspective projection.
pub fn ray_through_pixel(projection: Mat4, width: u32, height: u32, x: u32, y: u32) -> Vec3 {
    let ndc_x = (x as f32 + 0.5) / width as f32 * 2.0 - 1.0;
    let ndc_y = 1.0 - (y as f32 + 0.5) / height as f32 * 2.0;
    let inv = projection.inverse();
    let p = inv * Vec4::new(ndc_x, ndc_y, -1.0, 1.0);
    (p.truncate() / p.w).normalize()
}

/// Where the camera-space ray from the origin along `dir` first meets the
/// unit sphere transformed by `view_model`, and the analytic camera-space
/// normal there.
pub fn ray_ellipsoid(view_model: Mat4, dir: Vec3) -> Option<(Vec3, Vec3)> {
    let inv = view_model.inverse();
    let o = inv.transform_point3(Vec3::ZERO);
    let d = inv.transform_vector3(dir);
    let a = d.dot(d);
    let b = 2.0 * o.dot(d);
    let c = o.dot(o) - 1.0;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let t = (-b - disc.sqrt()) / (2.0 * a);
    if t <= 0.0 {
        return None;
    }
    let local = o + d * t;
    let normal_matrix = Mat3::from_mat4(view_model).inverse().transpose();
    Some((
        view_model.transform_point3(local),
        (normal_matrix * local).normalize(),
    ))
}
