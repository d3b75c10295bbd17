//! sRGB-correct lighting beside the course's look: colour textures are
//! decoded from sRGB as the CPU decodes them, normal maps stay linear, the
//! TP's dark-texel rule discards the same texels, the shader encodes
//! exactly as the sRGB framebuffer does where a colour buffer cannot, and
//! a split view shows both looks. The lit pictures of both looks are
//! compared with the CPU reference in `illumination`, `textures` and
//! `bump_spots`; the course's look is the default, and the budget states
//! check it draws what it drew before.

use std::sync::Arc;

use lueur::app::{App, AppOptions};
use lueur::picture::{Expected, Limits, Picture, STEP};
use lueur_core::settings::{ColorSpace, ColorTexture, ModelKind, NormalTexture, TextureFilter};
use lueur_gl::{ColorFormat, SrgbEncoding};
use lueur_shading::srgb_to_linear;

use crate::support::*;

const SIZE: u32 = 256;

/// The TP's sphere with the wall texture and the bubbles, unfiltered so
/// that every pixel samples one texel, in `space`.
fn textured_sphere(app: &mut App, space: ColorSpace, color: ColorTexture) -> AovFrame {
    let s = &mut app.res.settings;
    s.model = ModelKind::Sphere;
    s.color_texture = color;
    s.normal_texture = NormalTexture::Bubbles;
    s.texture_filter = TextureFilter::Nearest;
    s.color_space = space;
    app.step(0.0);
    render_aov(app, SIZE, SIZE, ColorFormat::Rgba8)
}

#[test]
fn colour_texels_are_decoded_as_the_cpu_decodes_them_and_normal_texels_not_at_all() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let course = textured_sphere(&mut app, ColorSpace::Course, ColorTexture::Wall);
    let srgb = textured_sphere(&mut app, ColorSpace::Srgb, ColorTexture::Wall);
    let mut compared = 0;
    let mut worst = 0.0f32;
    for i in course.covered() {
        let (stored, decoded) = (course.texel_color[i], srgb.texel_color[i]);
        assert!(
            stored[3] > 0.5 && decoded[3] > 0.5,
            "pixel {i} sampled no texel"
        );
        for c in 0..3 {
            worst = worst.max((decoded[c] - srgb_to_linear(stored[c])).abs());
        }
        assert_eq!(
            course.texel_normal[i], srgb.texel_normal[i],
            "pixel {i}: the normal map was decoded"
        );
        compared += 1;
    }
    assert!(compared > 10_000, "only {compared} pixels compared");
    // The driver decodes an 8-bit value to a float with its own
    // approximation of the curve (llvmpipe: within 0.0012); half an 8-bit
    // step of linear light bounds it, far below what decoding changes.
    assert!(
        worst < 0.5 / 255.0,
        "decoded texels are up to {worst} from the CPU's"
    );
    // And the comparison can fail: the mid-tones of the wall drop a lot.
    let drop = course
        .covered()
        .map(|i| course.texel_color[i][0] - srgb.texel_color[i][0])
        .fold(0.0f32, f32::max);
    assert!(drop > 0.15, "decoding changed the texels by at most {drop}");
}

#[test]
fn the_dark_texel_rule_discards_the_same_texels_in_both_looks() {
    // The rule is `length(rgb) < 0.5` on the texel as stored: a decoded
    // texel is encoded back before the test, so the same oceans go. Only
    // a texel within the decoder's error of the threshold may go one way
    // in one look and the other in the other.
    let ctx = context();
    let mut app = tp_app(&ctx);
    let course = textured_sphere(&mut app, ColorSpace::Course, ColorTexture::Earth);
    let srgb = textured_sphere(&mut app, ColorSpace::Srgb, ColorTexture::Earth);
    let holes = course.position.iter().filter(|p| p[3] < 0.5).count();
    assert!(
        holes > 10_000,
        "the Earth's oceans are discarded: {holes} holes"
    );
    let mut differ = 0;
    for i in 0..course.position.len() {
        let (a, b) = (course.position[i], srgb.position[i]);
        if a == b {
            continue;
        }
        differ += 1;
        // The look that kept the front texel saw it nearer the eye (or
        // at all); its texel, as stored, sits on the threshold.
        let stored = if b[3] < 0.5 || (a[3] > 0.5 && a[2] > b[2]) {
            let t = course.texel_color[i];
            [t[0], t[1], t[2]]
        } else {
            let t = srgb.texel_color[i];
            [t[0], t[1], t[2]].map(lueur_shading::linear_to_srgb)
        };
        let length = stored.iter().map(|c| c * c).sum::<f32>().sqrt();
        assert!(
            (length - 0.5).abs() < 0.01,
            "pixel {i}: a texel of length {length} discarded in one look only"
        );
    }
    assert!(
        differ < 100,
        "{differ} pixels are discarded in one look only"
    );
}

#[test]
fn the_shader_encodes_exactly_as_the_srgb_framebuffer_where_the_buffer_cannot() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Teapot;
    app.res.settings.color_texture = ColorTexture::Metal;
    app.res.settings.color_space = ColorSpace::Srgb;
    app.step(0.0);
    let eight = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
    assert_eq!(
        app.renderer.srgb_encoding(),
        Some(SrgbEncoding::Framebuffer)
    );
    // A float buffer stores what it is given: the shader encodes.
    let float = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
    assert_eq!(app.renderer.srgb_encoding(), Some(SrgbEncoding::Shader));
    let (actual, expected) = pictures(
        SIZE,
        &eight.color,
        &float
            .color
            .iter()
            .zip(&float.position)
            .map(|(c, p)| (p[3] > 0.5).then_some(*c))
            .collect::<Vec<_>>(),
    );
    let limits = Limits {
        // The 8-bit buffer rounds the encoded value (half a step), and
        // the driver's encoding may round the other way at a step's edge.
        tolerance: 1.0 * STEP + 1e-4,
        max_beyond_fraction: 0.0,
        min_pixels: 5_000,
        ..Limits::default()
    };
    assert_picture("srgb-shader-vs-framebuffer", &actual, &expected, &limits);
    // And both are the CPU reference, encoded: not the linear light.
    let l = lighting(&app, 0);
    let reference = times_texel(&phong_reference(&float, &l), &float, &l);
    assert_matches("srgb-float", SIZE, &float.color, &reference, 5_000);
    app.res.settings.color_space = ColorSpace::Course;
    app.step(0.0);
    render_aov(&mut app, 16, 16, ColorFormat::Rgba32F);
    assert_eq!(app.renderer.srgb_encoding(), None);
}

#[test]
fn a_split_view_shows_the_course_look_beside_srgb_correct_lighting() {
    let ctx = context();
    let options = AppOptions {
        split: Some("f6".into()),
        ..AppOptions::default()
    };
    let mut split = App::new(Arc::clone(&ctx.gl), &options).expect("the TP app starts");
    let mut single = tp_app(&ctx);
    for app in [&mut split, &mut single] {
        app.res.settings.show_axes = false;
        app.res.settings.model = ModelKind::Sphere;
        app.res.settings.color_texture = ColorTexture::Earth;
        app.step(0.0);
    }
    let (w, h) = (2 * SIZE, SIZE);
    let both = render_picture(&mut split, w, h);
    let half = |x0: u32| -> Picture {
        let rgb = both
            .rgb()
            .chunks_exact(w as usize)
            .flat_map(|row| &row[x0 as usize..(x0 + SIZE) as usize])
            .copied()
            .collect();
        Picture::new(SIZE, h, rgb).expect("half the picture")
    };
    let course = render_picture(&mut single, SIZE, SIZE);
    single.res.settings.color_space = ColorSpace::Srgb;
    single.step(0.0);
    let srgb = render_picture(&mut single, SIZE, SIZE);
    assert_same("split-srgb-left", &half(0), &course);
    // The right half is drawn SIZE pixels to the right, where the
    // rasteriser's interpolation rounds a few texture coordinates the
    // other way: one step, on a few pixels.
    let shifted = Limits {
        tolerance: 0.5 * STEP,
        max_beyond_fraction: 0.002,
        max_error: 1.5 * f64::from(STEP),
        ..Limits::default()
    };
    assert_picture(
        "split-srgb-right",
        &half(SIZE),
        &Expected::all(&srgb),
        &shifted,
    );
    let c = Limits::exact()
        .compare(&course, &Expected::all(&srgb))
        .expect("one size");
    assert!(c.beyond_fraction() > 0.1, "the two looks are alike: {c}");
}
