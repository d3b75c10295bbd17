//! Part 2: the world map on the cube, whole textures on the other faces,
//! lit textures in Gouraud and Phong, sliding (the right way, and as
//! crisp after 10⁷ s), and dark texels discarded. Texture lookups are
//! checked against lueur-mesh's CPU sampler at the texture coordinates the
//! spec prescribes, computed here from the rasterised position, not taken
//! from the mesh under test.

use glam::{Quat, Vec3, Vec4};
use lueur::picture::{Limits, STEP, compare};
use lueur_core::settings::TextureFilter;
use lueur_core::settings::{ColorTexture, Illumination, ModelKind};
use lueur_core::{GpuVarsUnif, Material, Selected, TextureSet};
use lueur_gl::ColorFormat;
use lueur_mesh::TextureData;

use crate::support::*;

const SIZE: u32 = 256;

fn texture(file: &str) -> TextureData {
    lueur_mesh::load_texture(&lueur::assets::default_assets_dir().join(file))
        .expect("the texture loads")
}

/// Lighting saturated to 1 by the emission, so a pixel is its texel.
fn neutralise_lighting(app: &mut lueur::App) {
    let mut m = app
        .world
        .get::<&mut Material>(app.model().unwrap())
        .unwrap();
    m.emission = Vec4::ONE;
}

fn set_rotation(app: &mut lueur::App, q: Quat) {
    app.world
        .get::<&mut Selected>(app.model().unwrap())
        .unwrap()
        .user_rotation = q;
    app.step(0.0);
}

/// The spec's layout (issue text and Part 2): per face, the outward
/// normal, the u and v axes seen from outside, and the uv rectangle.
fn world_map_face(local: Vec3) -> (usize, Vec3, Vec3, [f32; 4]) {
    let a = local.abs();
    if a.y >= a.x && a.y >= a.z {
        if local.y > 0.0 {
            (0, Vec3::X, Vec3::NEG_Z, [0.0, 0.0, 3.0, 3.0]) // the world 3×3
        } else {
            (1, Vec3::X, Vec3::Z, [0.8, 0.25, 0.95, 0.45]) // Australia
        }
    } else if a.x >= a.z {
        if local.x > 0.0 {
            (2, Vec3::NEG_Z, Vec3::Y, [0.45, 0.3, 0.65, 0.7]) // Africa + Middle East
        } else {
            (3, Vec3::Z, Vec3::Y, [0.45, 0.7, 0.55, 0.825]) // Europe
        }
    } else if local.z > 0.0 {
        (4, Vec3::X, Vec3::Y, [0.275, 0.75, 0.35, 0.85]) // Québec
    } else {
        (5, Vec3::NEG_X, Vec3::Y, [0.2, 0.2, 0.45, 0.6]) // South America
    }
}

fn face_uv(local: Vec3, u_axis: Vec3, v_axis: Vec3, rect: [f32; 4]) -> (f32, f32) {
    let s = (local.dot(u_axis) + 1.0) * 0.5;
    let t = (local.dot(v_axis) + 1.0) * 0.5;
    (
        rect[0] + (rect[2] - rect[0]) * s,
        rect[1] + (rect[3] - rect[1]) * t,
    )
}

/// Compares every covered pixel of the cube with the CPU texel at the
/// expected uv; returns the pixels checked per face and the failures.
fn check_cube(
    app: &mut lueur::App,
    tex: &TextureData,
    layout: impl Fn(Vec3) -> (usize, Vec3, Vec3, [f32; 4]),
    name: &str,
) -> ([usize; 6], usize) {
    let frame = render_aov(app, SIZE, SIZE, ColorFormat::Rgba8);
    let inv = (app.frame.view * app.frame.draws[0].model).inverse();
    let mut per_face = [0; 6];
    let mut expected = vec![None; frame.color.len()];
    for i in frame.covered() {
        let p = frame.position[i];
        let local = inv.transform_point3(Vec3::new(p[0], p[1], p[2])) / 1.0;
        let (face, u, v, rect) = layout(local);
        // Stay off the edges, where a pixel may straddle two faces.
        let inner = local.abs().max_element();
        let off_edge = [local.x, local.y, local.z]
            .iter()
            .filter(|c| c.abs() > 0.97 * inner)
            .count()
            == 1;
        if !off_edge {
            continue;
        }
        let (s, t) = face_uv(local / inner, u, v, rect);
        expected[i] = Some(tex.sample_bilinear(s, t));
        per_face[face] += 1;
    }
    let (actual, expected) = pictures(SIZE, &frame.color, &expected);
    let c = compare(&actual, &expected, 4.0 * STEP).expect("one size");
    if c.beyond_fraction() > 0.01 {
        eprintln!("{name}: {c}; {}", write_failure(name, &actual, &expected));
    }
    (per_face, c.beyond)
}

#[test]
fn the_world_map_cube_shows_the_regions_of_the_spec_unmirrored() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.texture_filter = TextureFilter::Linear;
    app.res.settings.model = ModelKind::Cube;
    app.res.settings.color_texture = ColorTexture::Earth;
    neutralise_lighting(&mut app);
    let earth = texture("textures/earth-day.jpg");
    let mut seen = [0; 6];
    let mut bad = 0;
    let mut total = 0;
    for (k, q) in [
        Quat::IDENTITY,
        Quat::from_rotation_y(std::f32::consts::PI),
        Quat::from_rotation_x(std::f32::consts::PI),
    ]
    .into_iter()
    .enumerate()
    {
        set_rotation(&mut app, q);
        let (faces, b) = check_cube(
            &mut app,
            &earth,
            world_map_face,
            &format!("world-map-cube-{k}"),
        );
        for f in 0..6 {
            seen[f] += faces[f];
        }
        total += faces.iter().sum::<usize>();
        bad += b;
    }
    for (f, n) in seen.iter().enumerate() {
        assert!(*n > 300, "face {f}: only {n} pixels seen");
    }
    assert!(
        (bad as f64) < 0.01 * total as f64,
        "{bad} of {total} pixels show the wrong part of the map"
    );

    // The comparison can fail: with Québec mirrored left-right it does.
    set_rotation(&mut app, Quat::IDENTITY);
    let mirrored = |local: Vec3| {
        let (f, u, v, r) = world_map_face(local);
        if f == 4 { (f, -u, v, r) } else { (f, u, v, r) }
    };
    let (faces, bad) = check_cube(&mut app, &earth, mirrored, "world-map-cube-mirrored");
    assert!(
        bad as f64 > 0.3 * faces[4] as f64,
        "a mirrored Québec went unnoticed: {bad} of {}",
        faces[4]
    );
}

#[test]
fn other_textures_cover_each_cube_face_whole_and_unmirrored() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.texture_filter = TextureFilter::Linear;
    app.res.settings.model = ModelKind::Cube;
    app.res.settings.color_texture = ColorTexture::Mosaic;
    neutralise_lighting(&mut app);
    let mosaic = texture("textures/mosaic.png");
    let whole = |local: Vec3| {
        let (f, u, v, _) = world_map_face(local);
        (f, u, v, [0.0, 0.0, 1.0, 1.0])
    };
    let mut seen = [0; 6];
    for q in [
        Quat::IDENTITY,
        Quat::from_rotation_y(std::f32::consts::PI),
        Quat::from_rotation_x(std::f32::consts::PI),
    ] {
        set_rotation(&mut app, q);
        let (faces, bad) = check_cube(&mut app, &mosaic, whole, "mosaic-cube");
        assert!(
            (bad as f64) < 0.01 * faces.iter().sum::<usize>() as f64,
            "{bad} bad pixels"
        );
        for f in 0..6 {
            seen[f] += faces[f];
        }
    }
    assert!(seen.iter().all(|&n| n > 300), "{seen:?}");
}

#[test]
fn textures_modulate_the_lighting_in_phong_and_gouraud() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    for space in COLOR_SPACES {
        app.res.settings.color_space = space;
        for &model in &[ModelKind::Sphere, ModelKind::Torus, ModelKind::Teapot] {
            app.res.settings.model = model;
            app.res.settings.illumination = Illumination::Phong;
            app.res.settings.color_texture = ColorTexture::Wall;
            app.step(0.0);
            let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
            let l = lighting(&app, 0);
            let reference = times_texel(&phong_reference(&frame, &l), &frame, &l);
            let name = format!("lit-texture-phong-{}-{}", model.label(), space.label());
            assert_matches(&name, SIZE, &frame.color, &reference, 3_000);

            // Gouraud: the textured picture is the untextured one times
            // the texel, in linear light (float targets hold the colour
            // unrounded, encoded by the shader in sRGB-correct lighting).
            app.res.settings.illumination = Illumination::Gouraud;
            app.res.settings.color_texture = ColorTexture::None;
            app.step(0.0);
            let plain = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
            app.res.settings.color_texture = ColorTexture::Wall;
            app.step(0.0);
            let textured = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
            let expected: Vec<Option<[f32; 4]>> = (0..plain.color.len())
                .map(|i| {
                    let (c, t) = (
                        Vec4::from(plain.color[i]),
                        Vec4::from(textured.texel_color[i]),
                    );
                    (plain.position[i][3] > 0.5 && t.w > 0.5).then(|| {
                        let lit = l.decode(c) * t.truncate().extend(1.0);
                        l.encode(lit).to_array()
                    })
                })
                .collect();
            let name = format!("lit-texture-gouraud-{}-{}", model.label(), space.label());
            let (actual, expected) = pictures(SIZE, &textured.color, &expected);
            let limits = Limits {
                // f32 rounding; through the sRGB curve and back, whose
                // slope reaches 12.92 near black, it stays below 1e-4.
                tolerance: 1e-4,
                max_beyond_fraction: 0.0,
                min_pixels: 3_000,
                ..Limits::default()
            };
            assert_picture(&name, &actual, &expected, &limits);
        }
    }
}

/// Shift (in pixels, positive = right) that best aligns `b` onto `a`
/// over a band of rows around the centre.
fn horizontal_shift(
    a: &[u8],
    b: &[u8],
    width: usize,
    rows: std::ops::Range<usize>,
    cols: std::ops::Range<usize>,
) -> i32 {
    let at = |img: &[u8], x: usize, y: usize| -> f32 {
        (0..3).map(|c| img[(y * width + x) * 4 + c] as f32).sum()
    };
    (-30i32..=30)
        .min_by(|&s1, &s2| {
            let cost = |s: i32| -> f32 {
                let mut e = 0.0;
                for y in rows.clone() {
                    for x in cols.clone() {
                        let xb = (x as i32 + s) as usize;
                        e += (at(a, x, y) - at(b, xb, y)).powi(2);
                    }
                }
                e
            };
            cost(s1).total_cmp(&cost(s2))
        })
        .unwrap_or(0)
}

#[test]
fn the_earth_slides_eastward_by_the_expected_amount() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.camera.theta_deg = 0.0;
    app.res.camera.phi_deg = 0.0;
    app.res.settings.model = ModelKind::Sphere;
    app.res.settings.color_texture = ColorTexture::Earth;
    neutralise_lighting(&mut app);
    app.step(0.0);
    const W: u32 = 512;
    let first = render_rgba8(&mut app, W, W);
    app.res.settings.time_running = true;
    let dt = 0.2;
    app.step(dt);
    let second = render_rgba8(&mut app, W, W);
    let slide = app
        .world
        .get::<&TextureSet>(app.model().unwrap())
        .unwrap()
        .slide_per_sec;
    // Where a point of the equator facing the camera goes when the
    // texture slides by Δu: Δlon = 2π·Δu eastward (towards +X).
    let dlon = (std::f64::consts::TAU * slide * dt) as f32;
    let to_px = |p: Vec3| {
        let clip = app.frame.projection * app.frame.view * p.extend(1.0);
        (clip.x / clip.w + 1.0) * 0.5 * W as f32
    };
    let expected =
        to_px(Vec3::new(5.0 * dlon.sin(), 0.0, 5.0 * dlon.cos())) - to_px(Vec3::new(0.0, 0.0, 5.0));
    let c = W as usize / 2;
    let measured = horizontal_shift(&second, &first, W as usize, c - 20..c + 20, c - 60..c + 60);
    assert!(
        expected > 3.0,
        "the test needs a visible shift, got {expected}"
    );
    // `second` at x + s equals `first` at x: features moved right (east) by s.
    assert!(
        ((-measured) as f32 - expected).abs() <= 1.0,
        "moved {} px, expected {expected:.2} px eastward",
        -measured
    );
}

#[test]
fn after_ten_million_seconds_the_picture_is_the_same_as_after_the_wrapped_time() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.model = ModelKind::Sphere;
    app.res.settings.color_texture = ColorTexture::Earth;
    app.res.settings.time_running = true;
    app.step(3.7);
    let short = render_picture(&mut app, 128, 128);
    let offset_short = app
        .world
        .get::<&TextureSet>(app.model().unwrap())
        .unwrap()
        .slide_offset;
    app.res.input.events.push(lueur_core::InputEvent::Command(
        lueur_core::Command::ResetTime,
    ));
    app.step(0.0);
    for _ in 0..1000 {
        app.step(1e4);
    }
    app.step(3.7);
    let long = render_picture(&mut app, 128, 128);
    let ts = *app.world.get::<&TextureSet>(app.model().unwrap()).unwrap();
    assert!((0.0..1.0).contains(&ts.slide_offset));
    assert!(
        (ts.slide_offset - offset_short).abs() < 1e-9,
        "{} vs {offset_short}",
        ts.slide_offset
    );
    let sent =
        GpuVarsUnif::from(&app.frame.vars[app.frame.draws[0].slot as usize]).temps_glissement;
    assert!((0.0..1.0).contains(&sent));
    // The picture after 10⁷ s is the one after 3.7 s.
    assert_same("slide-1e7", &long, &short);
}

#[test]
fn dark_texels_are_discarded_and_bright_ones_kept() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.settings.texture_filter = TextureFilter::Nearest;
    app.res.camera.theta_deg = 0.0;
    app.res.camera.phi_deg = 0.0;
    app.res.settings.model = ModelKind::Sphere;
    app.res.settings.color_texture = ColorTexture::Checkerboard;
    app.step(0.0);
    let checker = texture("textures/checkerboard.png");
    let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
    let view_model = app.frame.view * app.frame.draws[0].model;
    let inv = view_model.inverse();
    let (mut holes, mut kept, mut wrong) = (0, 0, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let dir = ray_through_pixel(app.frame.projection, SIZE, SIZE, x, y);
            let Some((hit, n)) = ray_ellipsoid(view_model, dir) else {
                continue;
            };
            if n.dot(-dir) < 0.3 {
                continue;
            }
            // The spec's sphere coordinates at the front hit.
            let l = inv.transform_point3(hit).normalize();
            let (u, v) = (
                (l.x.atan2(l.z) + std::f32::consts::PI) / std::f32::consts::TAU,
                (l.y.asin() + std::f32::consts::FRAC_PI_2) / std::f32::consts::PI,
            );
            // Away from the squares' borders.
            let (fu, fv) = ((u * 8.0).fract(), (v * 8.0).fract());
            if !(0.1..0.9).contains(&fu) || !(0.1..0.9).contains(&fv) {
                continue;
            }
            let t = checker.sample_nearest(u, v);
            let dark = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt() < 0.5;
            let i = (y * SIZE + x) as usize;
            let p = frame.position[i];
            // The facets lie up to ~0.1 inside the sphere along a slanted
            // ray; the far side is 5 to 10 units further.
            let front = p[3] > 0.5 && (Vec3::new(p[0], p[1], p[2]) - hit).length() < 0.3;
            match (dark, front) {
                (true, false) => holes += 1,
                (false, true) => kept += 1,
                _ => wrong += 1,
            }
        }
    }
    assert!(holes > 2_000 && kept > 2_000, "holes {holes}, kept {kept}");
    assert_eq!(wrong, 0, "{wrong} pixels disagree with the CPU texel");
}

#[test]
fn a_missing_texture_shows_the_fallback_and_says_which_file() {
    let ctx = context();
    let dir = std::env::temp_dir().join(format!("lueur-assets-{}", std::process::id()));
    let src = lueur::assets::default_assets_dir().join("textures");
    std::fs::create_dir_all(dir.join("textures")).unwrap();
    for entry in std::fs::read_dir(&src).unwrap() {
        let entry = entry.unwrap();
        let name = entry.file_name();
        if name != "wall.png" && name != "stone-normal.png" {
            std::fs::copy(entry.path(), dir.join("textures").join(&name)).unwrap();
        }
    }
    std::fs::write(dir.join("textures").join("stone-normal.png"), b"").unwrap();
    let options = lueur::AppOptions {
        assets_dir: dir.clone(),
        ..lueur::AppOptions::default()
    };
    let mut app = lueur::App::new(std::sync::Arc::clone(&ctx.gl), &options)
        .expect("starts with the fallbacks");
    let all = app.messages.join("\n");
    assert!(all.contains("wall.png"), "{all}");
    assert!(all.contains("stone-normal.png"), "{all}");
    assert_eq!(app.messages.len(), 2, "{all}");
    // The wall shows the magenta fallback.
    app.res.settings.show_axes = false;
    app.res.settings.color_texture = ColorTexture::Wall;
    neutralise_lighting(&mut app);
    app.step(0.0);
    let px = render_rgba8(&mut app, 64, 64);
    let magenta = px
        .chunks_exact(4)
        .filter(|p| p[0] > 200 && p[1] < 40 && p[2] > 200)
        .count();
    assert!(magenta > 100, "{magenta} magenta pixels");
    let _ = std::fs::remove_dir_all(dir);
}
