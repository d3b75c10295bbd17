//! Parts 3b and 3c: every normal map with point lights and both spot
//! styles, Phong and Blinn, against the CPU reference; the spot cone's
//! edge where Appendix D.3 puts it, hard for OpenGL and soft for
//! Direct3D; and no NaN or garbage at the extremes of the parameters.

use glam::{Quat, Vec3, Vec4};
use lueur_core::settings::{
    BumpMode, Illumination, ModelKind, NormalTexture, Projection, Specular, SpotStyle,
};
use lueur_core::{Light, LightRig, Material, Spot, Transform};
use lueur_gl::ColorFormat;
use lueur_shading::{Lighting, bump_simplified, bump_tangent_space};

use crate::support::*;

const SIZE: u32 = 256;

/// The CPU reference for a Phong-lit draw with a normal map, from the
/// rasterised position, normal, tangent and normal texel.
fn bump_reference(frame: &AovFrame, l: &Lighting, mode: BumpMode) -> Vec<Option<[f32; 4]>> {
    (0..frame.color.len())
        .map(|i| {
            let (p, n, t, tx) = (
                frame.position[i],
                frame.normal[i],
                frame.tangent[i],
                frame.texel_normal[i],
            );
            (p[3] > 0.5).then(|| {
                let n = Vec3::new(n[0], n[1], n[2]);
                let n = if tx[3] > 0.5 {
                    let texel = Vec3::new(tx[0], tx[1], tx[2]);
                    match mode {
                        BumpMode::Simplified => bump_simplified(n, texel),
                        BumpMode::TangentSpace => {
                            bump_tangent_space(n, Vec3::new(t[0], t[1], t[2]), t[3], texel)
                        }
                    }
                } else {
                    n
                };
                l.shade(Vec3::new(p[0], p[1], p[2]), n).to_array()
            })
        })
        .collect()
}

#[test]
fn every_normal_map_with_every_light_kind_matches_the_cpu_reference() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Sphere;
    app.res.settings.illumination = Illumination::Phong;
    for &normal in &NormalTexture::ALL[1..] {
        for (spots, style) in [
            (false, SpotStyle::OpenGl),
            (true, SpotStyle::OpenGl),
            (true, SpotStyle::Direct3D),
        ] {
            for specular in [Specular::Phong, Specular::Blinn] {
                let mut normal_texels = Vec::new();
                for space in COLOR_SPACES {
                    let s = &mut app.res.settings;
                    s.normal_texture = normal;
                    s.spots = spots;
                    s.spot_style = style;
                    s.specular = specular;
                    s.color_space = space;
                    // Wide spots, so the cone crosses the sphere.
                    for spot in app.world.query_mut::<&mut Spot>() {
                        spot.angle_deg = 35.0;
                        spot.exponent = 4.0;
                    }
                    app.step(0.0);
                    let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
                    let l = lighting(&app, 0);
                    let reference = stored(&bump_reference(&frame, &l, BumpMode::Simplified), &l);
                    let name = format!(
                        "bump-{}-{}-{}-{}-{}",
                        normal.label(),
                        spots,
                        style.label(),
                        specular.label(),
                        space.label()
                    );
                    let c = assert_matches(&name, SIZE, &frame.color, &reference, 5_000);
                    let sampled = frame
                        .covered()
                        .filter(|&i| frame.texel_normal[i][3] > 0.5)
                        .count();
                    assert_eq!(
                        sampled, c.pixels,
                        "{name}: the normal map was not sampled everywhere"
                    );
                    normal_texels.push(frame.texel_normal);
                }
                // A normal map is data: sRGB-correct lighting reads the
                // same texels, undecoded.
                assert!(
                    normal_texels[0] == normal_texels[1],
                    "{}: the normal texels differ between the looks",
                    normal.label()
                );
            }
        }
    }
}

#[test]
fn tangent_space_bump_matches_its_reference_and_differs_from_the_simplification() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.illumination = Illumination::Phong;
    app.res.settings.normal_texture = NormalTexture::Brick;
    for space in COLOR_SPACES {
        app.res.settings.color_space = space;
        for &model in &[
            ModelKind::Cube,
            ModelKind::Sphere,
            ModelKind::Torus,
            ModelKind::Teapot,
        ] {
            app.res.settings.model = model;
            app.res.settings.bump_mode = BumpMode::TangentSpace;
            app.step(0.0);
            let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
            let l = lighting(&app, 0);
            let name = format!("bump-tangent-{}-{}", model.label(), space.label());
            let tangent = stored(&bump_reference(&frame, &l, BumpMode::TangentSpace), &l);
            assert_matches(&name, SIZE, &frame.color, &tangent, 3_000);
            let simplified = stored(&bump_reference(&frame, &l, BumpMode::Simplified), &l);
            let c = compare_lighting(SIZE, &frame.color, &simplified);
            assert!(
                c.beyond_fraction() > 0.05,
                "{name}: the two bump modes look the same: {c}"
            );
        }
    }
}

#[test]
fn in_gouraud_mode_the_normal_map_changes_nothing() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Torus;
    app.res.settings.illumination = Illumination::Gouraud;
    app.step(0.0);
    let plain = render_picture(&mut app, 128, 128);
    app.res.settings.normal_texture = NormalTexture::Bubbles;
    app.step(0.0);
    let bumped = render_picture(&mut app, 128, 128);
    assert_same("gouraud-normal-map", &bumped, &plain);
}

/// A plane at z = 0 facing +Z, lit by light 0 alone from (0, 0, 10)
/// pointing straight down at it, seen head-on through an orthographic
/// camera (16 pixels per unit).
fn spot_stage(app: &mut lueur::App, angle_deg: f32, exponent: f32, style: SpotStyle) {
    let plane = app
        .renderer
        .add_mesh(&lueur_mesh::plane(10.0, 64))
        .expect("plane");
    let _ = app.world.despawn(app.model().unwrap());
    app.world.spawn((
        plane,
        Transform {
            rotation: Quat::from_rotation_x(std::f32::consts::FRAC_PI_2),
            ..Transform::default()
        },
        Material::default(),
    ));
    for (k, e) in app.scene.lights.iter().enumerate() {
        let (light, rig, spot) = app
            .world
            .query_one_mut::<(&mut Light, &mut LightRig, &mut Spot)>(*e)
            .unwrap();
        if k == 0 {
            rig.home = Vec3::new(0.0, 0.0, 10.0);
            rig.home_spot_direction = Vec3::new(0.0, 0.0, -4.0);
            light.ambient = Vec4::ZERO;
        } else {
            light.ambient = Vec4::ZERO;
            light.diffuse = Vec4::ZERO;
            light.specular = Vec4::ZERO;
        }
        spot.angle_deg = angle_deg;
        spot.exponent = exponent;
    }
    let cam = &mut app.res.camera;
    cam.theta_deg = 0.0;
    cam.phi_deg = 0.0;
    app.res.settings.projection = Projection::Orthographic;
    app.res.settings.spots = true;
    app.res.settings.spot_style = style;
    app.res.settings.illumination = Illumination::Phong;
    app.step(0.0);
}

/// Colour of the centre row, from the centre rightwards, and the world x
/// of each pixel centre.
fn centre_row(frame: &AovFrame) -> Vec<(f32, f32)> {
    let y = SIZE / 2;
    (SIZE / 2..SIZE)
        .map(|x| {
            let i = (y * SIZE + x) as usize;
            (frame.position[i][0], frame.color[i][0])
        })
        .collect()
}

#[test]
fn the_cone_edge_is_where_the_formula_puts_it_hard_for_opengl_soft_for_direct3d() {
    let (angle, exponent, d) = (20.0f32, 2.0f32, 10.0f32);
    let px_per_unit = SIZE as f32 / 16.0;
    let r_inner = d * angle.to_radians().tan();
    let cos_outer = angle.to_radians().cos().powf(1.01 + exponent / 2.0);
    let r_outer = d * cos_outer.acos().tan();
    for style in [SpotStyle::OpenGl, SpotStyle::Direct3D] {
        let ctx = context();
        let mut app = tp_app(&ctx);
        spot_stage(&mut app, angle, exponent, style);
        let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
        let base = lighting(&app, 0).base().x;
        let row = centre_row(&frame);
        let lit = |v: f32| v > base + 1e-3;
        // The first unlit pixel going outwards.
        let edge = row
            .iter()
            .position(|(_, v)| !lit(*v))
            .expect("the cone ends on the plane");
        let edge_x = row[edge].0;
        let (expect, name) = match style {
            SpotStyle::OpenGl => (r_inner, "OpenGL"),
            SpotStyle::Direct3D => (r_outer, "Direct3D"),
        };
        assert!(
            (edge_x - expect).abs() * px_per_unit <= 1.0,
            "{name}: edge at x = {edge_x}, formula says {expect}"
        );
        // Hard or soft: the drop over the last lit pixels.
        let before = row[edge - 1].1 - base;
        let soft_band = row
            .iter()
            .filter(|(x, v)| *x > r_inner + 0.1 && *x < r_outer - 0.1 && lit(*v))
            .count();
        match style {
            SpotStyle::OpenGl => {
                assert!(
                    before > 0.1,
                    "OpenGL: the last lit pixel is still bright ({before}): a hard edge"
                );
                assert_eq!(soft_band, 0, "OpenGL: nothing lit beyond δ");
            }
            SpotStyle::Direct3D => {
                assert!(
                    before < 0.05,
                    "Direct3D: the light fades to nothing at the edge ({before})"
                );
                let band_px = ((r_outer - r_inner) * px_per_unit) as usize;
                assert!(
                    soft_band + 3 >= band_px && band_px > 8,
                    "Direct3D: a soft band of {soft_band} px, expected about {band_px}"
                );
            }
        }
        // And the whole picture matches the reference.
        let reference = phong_reference(&frame, &lighting(&app, 0));
        assert_matches(
            &format!("cone-{name}"),
            SIZE,
            &frame.color,
            &reference,
            5_000,
        );
    }
}

/// Renders the current state into a float target and checks: no NaN or
/// infinity, every channel in [0, 1], and agreement with the CPU reference.
fn render_extreme(app: &mut lueur::App, name: &str) -> AovFrame {
    app.step(0.0);
    let frame = render_aov(app, SIZE, SIZE, ColorFormat::Rgba32F);
    for (i, c) in frame.color.iter().enumerate() {
        assert!(
            c.iter().all(|v| v.is_finite() && (0.0..=1.0).contains(v)),
            "{name}: pixel {i} is {c:?}"
        );
    }
    let reference = bump_reference(&frame, &lighting(app, 0), app.res.settings.bump_mode);
    for e in reference.iter().flatten() {
        assert!(
            e.iter().all(|v| v.is_finite()),
            "{name}: the CPU reference gives {e:?}"
        );
    }
    assert_matches(name, SIZE, &frame.color, &reference, 1_000);
    frame
}

#[test]
fn spot_and_shininess_extremes_are_finite_and_agree_with_the_reference() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Teapot;
    app.res.settings.spots = true;
    for style in [SpotStyle::OpenGl, SpotStyle::Direct3D] {
        app.res.settings.spot_style = style;
        // Beyond 90° (a scene may ask for the course's 180°) the cone is
        // a half-space, as at 90°.
        for angle in [0.0, 0.001, 89.9, 90.0, 180.0] {
            for exponent in [0.0, 100.0, 1e4] {
                for spot in app.world.query_mut::<&mut Spot>() {
                    spot.angle_deg = angle;
                    spot.exponent = exponent;
                }
                let frame = render_extreme(
                    &mut app,
                    &format!("extreme-spot-{}-{angle}-{exponent}", style.label()),
                );
                let base = lighting(&app, 0).base();
                let lit = frame
                    .covered()
                    .filter(|&i| frame.color[i][0] > base.x + 0.02)
                    .count();
                if angle < 0.01 {
                    // δ ≈ 0: the cone is a line; no pixel is lit by a spot.
                    assert_eq!(lit, 0, "δ = {angle}° lit {lit} pixels");
                } else if angle > 89.0 && exponent == 0.0 {
                    // A half-space at full intensity: most of the teapot is lit.
                    assert!(lit > 2_000, "δ = {angle}°, c = 0 lit only {lit} pixels");
                }
            }
        }
    }
    // Spots turned away from the model: cos γ < 0 everywhere, so even the
    // widest cone (90°, or 180° clamped to it) lights nothing, in both styles.
    for rig in app.world.query_mut::<&mut LightRig>() {
        rig.home_spot_direction = -rig.home_spot_direction;
    }
    for style in [SpotStyle::OpenGl, SpotStyle::Direct3D] {
        app.res.settings.spot_style = style;
        for angle in [90.0, 180.0] {
            for spot in app.world.query_mut::<&mut Spot>() {
                spot.angle_deg = angle;
                spot.exponent = 1.0;
            }
            let frame = render_extreme(
                &mut app,
                &format!("extreme-spot-away-{}-{angle}", style.label()),
            );
            let base = lighting(&app, 0).base();
            for i in frame.covered() {
                assert!(
                    (frame.color[i][0] - base.x).abs() < 1e-4,
                    "{angle}°: pixel {i} is lit: {:?}",
                    frame.color[i]
                );
            }
        }
    }
    app.res.settings.spots = false;
    for shininess in [0.0, 1e-6, 1e6] {
        app.world
            .get::<&mut Material>(app.model().unwrap())
            .unwrap()
            .shininess = shininess;
        render_extreme(&mut app, &format!("extreme-shininess-{shininess}"));
    }
}

#[test]
fn a_light_on_or_inside_the_surface_and_a_mid_grey_normal_texel_are_finite() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Sphere;
    // Light 1 exactly on the sphere's surface, light 2 at its centre.
    let lights = app.scene.lights.clone();
    app.world.get::<&mut LightRig>(lights[1]).unwrap().home = Vec3::new(0.0, 0.0, 5.0);
    app.world.get::<&mut LightRig>(lights[2]).unwrap().home = Vec3::ZERO;
    let frame = render_extreme(&mut app, "extreme-light-on-surface");
    assert!(frame.covered().count() > 5_000);

    // A flat mid-grey normal map: dN has length ≈ 0.0078 and is
    // normalised, never NaN.
    let grey = app
        .renderer
        .add_texture(&lueur_mesh::TextureData {
            width: 1,
            height: 1,
            pixels: vec![128, 128, 128, 255],
        })
        .expect("texture");
    if let Some(c) = app.res.catalog.as_mut() {
        c.normals[NormalTexture::Stone.index()] = Some(grey);
    }
    app.res.settings.normal_texture = NormalTexture::Stone;
    for mode in [BumpMode::Simplified, BumpMode::TangentSpace] {
        app.res.settings.bump_mode = mode;
        render_extreme(&mut app, &format!("extreme-mid-grey-{}", mode.label()));
    }
}

#[test]
fn colour_and_normal_textures_together_match_the_reference() {
    // E12: any colour texture with any normal map: the lit, bumped colour
    // times the texel, in both looks.
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Teapot;
    app.res.settings.illumination = Illumination::Phong;
    for space in COLOR_SPACES {
        app.res.settings.color_space = space;
        for (color, normal) in [
            (
                lueur_core::settings::ColorTexture::Wall,
                NormalTexture::Wall,
            ),
            (
                lueur_core::settings::ColorTexture::Metal,
                NormalTexture::Circuit,
            ),
            (
                lueur_core::settings::ColorTexture::Mosaic,
                NormalTexture::Stone,
            ),
        ] {
            app.res.settings.color_texture = color;
            app.res.settings.normal_texture = normal;
            app.step(0.0);
            let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
            let l = lighting(&app, 0);
            let bumped = bump_reference(&frame, &l, BumpMode::Simplified);
            let reference = times_texel(&bumped, &frame, &l);
            let name = format!(
                "colour-and-bump-{}-{}-{}",
                color.label(),
                normal.label(),
                space.label()
            );
            let c = assert_matches(&name, SIZE, &frame.color, &reference, 3_000);
            // The reference bumps only where the normal map was sampled:
            // it must have been at every compared pixel, and bumping must
            // matter there, or a draw that never applied the map would
            // match too.
            let sampled = frame
                .covered()
                .filter(|&i| frame.texel_normal[i][3] > 0.5)
                .count();
            assert_eq!(
                sampled, c.pixels,
                "{name}: the normal map was not sampled everywhere"
            );
            let unbumped: Vec<Option<[f32; 4]>> = frame
                .position
                .iter()
                .zip(&frame.normal)
                .map(|(p, n)| {
                    (p[3] > 0.5).then(|| {
                        l.shade(Vec3::new(p[0], p[1], p[2]), Vec3::new(n[0], n[1], n[2]))
                            .to_array()
                    })
                })
                .collect();
            let flat = compare_lighting(SIZE, &frame.color, &times_texel(&unbumped, &frame, &l));
            assert!(
                flat.beyond_fraction() > 0.05,
                "{name}: the picture is the unbumped one: {flat}"
            );
        }
    }
}
