//! Shared machinery of the system tests: a headless context per test,
//! the TP app, renders into AOV targets, the CPU reference for a frame's
//! uniform blocks in either look (the course's, sRGB-correct), and the
//! assertions over `lueur::picture` comparisons that write
//! `actual`/`expected`/`diff` PNGs under `target/test-output/` when they
//! fail.

use std::path::PathBuf;
use std::sync::Arc;

use glam::{Mat3, Mat4, Vec3, Vec4};
use lueur::app::{App, AppOptions};
use lueur::picture::{self, Comparison, Expected, Limits, Picture};
use lueur_core::extract::CLEAR_COLOR;
use lueur_core::settings::ColorSpace;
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

/// Types `keys` (the viewer's `--keys` syntax) and steps once, with no
/// time passing.
pub fn press(app: &mut App, keys: &str) {
    for e in lueur_core::commands::parse_input_sequence(keys).expect("keys") {
        app.push_input(e);
    }
    app.step(0.0);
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

/// [`render_rgba8`] as a picture.
pub fn render_picture(app: &mut App, width: u32, height: u32) -> Picture {
    Picture::from_rgba8(width, height, &render_rgba8(app, width, height)).expect("a whole frame")
}

/// The CPU reference of draw `draw`'s lighting, read from the frame's
/// uniform blocks as the shaders read them.
pub fn lighting(app: &App, draw: usize) -> Lighting {
    Lighting::from_frame(&app.frame, app.frame.draws[draw].slot as usize)
}

/// Folder for failure images.
pub fn output_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target")
        .join("test-output")
}

/// Writes `name`'s actual, expected and difference pictures under
/// `target/test-output/` and says where, for a failure message.
pub fn write_failure(name: &str, actual: &Picture, expected: &Expected) -> String {
    match picture::write_pngs(&output_dir(), name, actual, expected) {
        Ok(w) => format!(
            "pictures in {}, {}, {}",
            w.actual.display(),
            w.expected.display(),
            w.diff.display()
        ),
        Err(e) => format!("no failure pictures: {e}"),
    }
}

/// Compares `actual` with `expected` and asserts the comparison is within
/// `limits`, writing the failure pictures when it is not.
pub fn assert_picture(
    name: &str,
    actual: &Picture,
    expected: &Expected,
    limits: &Limits,
) -> Comparison {
    let c = limits
        .compare(actual, expected)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    let violations = limits.violations(&c);
    if !violations.is_empty() {
        panic!(
            "{name}: {}\n{c}\n{}",
            violations.join("; "),
            write_failure(name, actual, expected)
        );
    }
    c
}

/// A square AOV colour render and its CPU reference, as pictures.
pub fn pictures(
    size: u32,
    actual: &[[f32; 4]],
    reference: &[Option<[f32; 4]>],
) -> (Picture, Expected) {
    (
        Picture::from_rgba_f32(size, size, actual).expect("a square render"),
        Expected::from_rgba(size, size, reference).expect("a square reference"),
    )
}

/// Compares a square render with its reference at the lighting
/// tolerance ([`TWO_STEPS`]), asserting nothing: for the checks that a
/// wrong reference is caught.
pub fn compare_lighting(
    size: u32,
    actual: &[[f32; 4]],
    reference: &[Option<[f32; 4]>],
) -> Comparison {
    let (actual, expected) = pictures(size, actual, reference);
    picture::compare(&actual, &expected, TWO_STEPS).expect("one size")
}

/// Compares a square render with its reference at the lighting
/// tolerance ([`TWO_STEPS`] on all but [`MAX_BAD_FRACTION`] of the
/// pixels) and asserts that, and that more than `min_pixels` were compared.
pub fn assert_matches(
    name: &str,
    size: u32,
    actual: &[[f32; 4]],
    reference: &[Option<[f32; 4]>],
    min_pixels: usize,
) -> Comparison {
    let (actual, expected) = pictures(size, actual, reference);
    let limits = Limits {
        tolerance: TWO_STEPS,
        max_beyond_fraction: MAX_BAD_FRACTION,
        min_pixels,
        ..Limits::default()
    };
    assert_picture(name, &actual, &expected, &limits)
}

/// Asserts two renders are identical, writing the failure pictures when
/// they are not.
pub fn assert_same(name: &str, actual: &Picture, expected: &Picture) {
    assert_picture(name, actual, &Expected::all(expected), &Limits::exact());
}

/// Compares a render with the stored reference `tests/references/NAME.png`
/// under `limits`. A missing reference fails the test; with
/// `LUEUR_UPDATE_REFERENCES=1` a missing or different one is written
/// instead (look at it before committing it).
pub fn assert_matches_reference(name: &str, actual: &Picture, limits: &Limits) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("references")
        .join(format!("{name}.png"));
    let update = std::env::var_os("LUEUR_UPDATE_REFERENCES").is_some();
    let write = || {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).expect("the references folder");
        }
        actual.save(&path).expect("write the reference");
        eprintln!("wrote {}", path.display());
    };
    let reference = match Picture::load(&path) {
        Ok(r) => r,
        Err(_) if update => return write(),
        Err(e) => panic!("{e}; run with LUEUR_UPDATE_REFERENCES=1 to create it, then look at it"),
    };
    let expected = Expected::all(&reference);
    let within = limits
        .compare(actual, &expected)
        .map(|c| limits.violations(&c).is_empty());
    if update && !matches!(within, Ok(true)) {
        return write();
    }
    assert_picture(name, actual, &expected, limits);
}

/// Fraction of a picture's pixels that differ from the background grey
/// by more than three 8-bit steps in a channel.
pub fn drawn_fraction(picture: &Picture) -> f64 {
    let grey = CLEAR_COLOR;
    let background = Picture::new(
        picture.width(),
        picture.height(),
        vec![[grey[0], grey[1], grey[2]]; picture.rgb().len()],
    )
    .expect("a picture of the same size");
    // Half a step above three: 8-bit values differ by whole steps.
    picture::compare(picture, &Expected::all(&background), 3.5 * picture::STEP)
        .expect("same size")
        .beyond_fraction()
}

/// Both looks, for the comparisons of lit pictures with the reference.
pub const COLOR_SPACES: [ColorSpace; 2] = [ColorSpace::Course, ColorSpace::Srgb];

/// A lit `reference` (linear light in sRGB-correct lighting) as the
/// target stores it: encoded in that look, as it is in the course's.
pub fn stored(reference: &[Option<[f32; 4]>], lighting: &Lighting) -> Vec<Option<[f32; 4]>> {
    reference
        .iter()
        .map(|r| r.map(|r| lighting.encode(Vec4::from(r)).to_array()))
        .collect()
}

/// The lit `reference` times the colour texel the GPU sampled, where it
/// sampled one, as the target stores it. The texel is the one the shader
/// multiplied by, already decoded in sRGB-correct lighting (the sRGB
/// tests check that decoding against the CPU's separately).
pub fn times_texel(
    reference: &[Option<[f32; 4]>],
    frame: &AovFrame,
    lighting: &Lighting,
) -> Vec<Option<[f32; 4]>> {
    let textured: Vec<Option<[f32; 4]>> = reference
        .iter()
        .zip(&frame.texel_color)
        .map(|(r, t)| {
            r.filter(|_| t[3] > 0.5)
                .map(|r| [r[0] * t[0], r[1] * t[1], r[2] * t[2], 1.0])
        })
        .collect();
    stored(&textured, lighting)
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
///
/// The same bound holds for sRGB-correct lighting, compared on the
/// encoded values as the target stores them: the encoding's slope is
/// 12.92 at black and would multiply a linear error there, but the lit
/// pictures never get that dark (the course's ambient floor is 0.3 × 0.2
/// = 0.06, where the slope is 2.4, and the errors in linear light are
/// float roundings, far below a step); the driver's own approximation of
/// the curve adds about 0.15 step, so on llvmpipe the worst pixel is 0.65
/// step away (1.3 on a cube's edge), as against 0.5 in the course's look.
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
