//! What is drawn when the scene is extreme: no lights, a light in the
//! plane of a face, mirrored and degenerate transforms, lights and models
//! at coordinates whose squares overflow a float, textures an OBJ's MTL
//! names, empty scenes. Pictures come from the viewer binary; where a
//! colour is predicted, it is the CPU reference's, read from the frame the
//! same scene extracts.

use std::sync::Arc;

use glam::Vec3;
use image::RgbaImage;
use lueur::app::{App, AppOptions, SceneSource};
use lueur_shading::Lighting;

use super::{Scratch, is_background};
use crate::support::context;

/// The share of pixels more than 10 levels, in some channel, from the
/// median of their 3×3 neighbourhood: isolated specks and seams. A clean
/// TP cube gives a few thousandths of a percent (its silhouette's
/// corners); salt-and-pepper shading gives tenths of a percent.
fn speck_share(img: &RgbaImage) -> f64 {
    let (w, h) = img.dimensions();
    let mut specks = 0usize;
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let far = (0..3).any(|c| {
                let mut n: [u8; 9] = std::array::from_fn(|k| {
                    img.get_pixel(x + k as u32 % 3 - 1, y + k as u32 / 3 - 1).0[c]
                });
                n.sort_unstable();
                img.get_pixel(x, y).0[c].abs_diff(n[4]) > 10
            });
            specks += usize::from(far);
        }
    }
    specks as f64 / ((w - 2) * (h - 2)) as f64
}

/// Pixels where `a` and `b` differ by more than `tolerance` levels.
fn differing(a: &RgbaImage, b: &RgbaImage, tolerance: u8) -> usize {
    assert_eq!(a.dimensions(), b.dimensions());
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| (0..3).any(|c| p.0[c].abs_diff(q.0[c]) > tolerance))
        .count()
}

fn covered(img: &RgbaImage) -> usize {
    img.pixels().filter(|p| !is_background(p)).count()
}

/// The CPU reference's lighting of draw `slot` of `scene`, as its first
/// frame extracts it.
fn reference_lighting(scene: &std::path::Path, slot: usize) -> Lighting {
    let ctx = context();
    let options = AppOptions {
        scene: Some(SceneSource::File(scene.to_path_buf())),
        ..AppOptions::default()
    };
    let mut app = App::new(Arc::clone(&ctx.gl), &options).expect("the scene loads");
    app.set_viewport(64, 64);
    app.extract();
    Lighting::from_frame(&app.frame, slot)
}

fn to_level(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The TP's three lights written as a scene's `lights` entry.
fn tp_lights_ron() -> String {
    let v = |v: glam::Vec4| format!("({:?}, {:?}, {:?})", v.x, v.y, v.z);
    let lights: Vec<String> = lueur_core::scene::tp_lights()
        .iter()
        .map(|(l, _)| {
            format!(
                "(position: {}, ambient: {}, diffuse: {}, specular: {})",
                v(l.position),
                v(l.ambient),
                v(l.diffuse),
                v(l.specular)
            )
        })
        .collect();
    format!("[{}]", lights.join(", "))
}

const SPHERE: &str = "(mesh: Sphere(radius: 1, slices: 32, stacks: 16), scale: 5)";

#[test]
fn a_scene_without_lights_shows_emission_and_global_ambient_only() {
    let s = Scratch::new("no-lights");
    for (name, modes) in [
        ("phong", ""),
        ("gouraud", "illumination: Some(\"gouraud\"), "),
        ("spots-key", ""),
    ] {
        let scene = s.write(
            &format!("{name}.ron"),
            &format!("(lights: [], modes: ({modes}show_axes: Some(false)), objects: [{SPHERE}])"),
        );
        let keys = if name == "spots-key" { "y r" } else { "" };
        let (run, img) = s.picture(
            name,
            "128x128",
            &["--scene", scene.to_str().unwrap(), "--keys", keys],
        );
        run.assert_says(&[]);
        let base = reference_lighting(&scene, 0).shade(Vec3::new(0.0, 0.0, -30.0), Vec3::Z);
        let want = [to_level(base.x), to_level(base.y), to_level(base.z)];
        let n = covered(&img);
        assert!(n > 2_000, "{name}: the sphere covers {n} pixels");
        let wrong = img
            .pixels()
            .filter(|p| !is_background(p))
            .filter(|p| (0..3).any(|c| p.0[c].abs_diff(want[c]) > 1))
            .count();
        assert_eq!(
            wrong,
            0,
            "{name}: {wrong} of {n} pixels are not the ambient {want:?}, e.g. {:?}",
            img.pixels().find(|p| !is_background(p))
        );
    }
}

#[test]
fn a_scene_that_omits_its_lights_is_lit_by_the_tp_s_three() {
    let s = Scratch::new("omitted-lights");
    let omitted = s.write(
        "omitted.ron",
        &format!("(modes: (show_axes: Some(false)), objects: [{SPHERE}])"),
    );
    let explicit = s.write(
        "explicit.ron",
        &format!(
            "(lights: {}, modes: (show_axes: Some(false)), objects: [{SPHERE}])",
            tp_lights_ron()
        ),
    );
    let args = |p: &std::path::Path| ["--scene".to_string(), p.display().to_string()];
    let a = args(&omitted);
    let (run, omitted_img) = s.picture("omitted", "128x128", &[&a[0], &a[1], "--print-state"]);
    assert_eq!(run.state()["lights"].as_array().map(Vec::len), Some(3));
    let b = args(&explicit);
    let (_, explicit_img) = s.picture("explicit", "128x128", &[&b[0], &b[1]]);
    assert!(covered(&omitted_img) > 2_000);
    assert_eq!(differing(&omitted_img, &explicit_img, 0), 0);
}

#[test]
fn a_light_in_the_plane_of_a_face_leaves_the_face_smooth() {
    // The TP's first light is at z = 5, the plane of the ×5 cube's front
    // face, so N·L there is zero give or take rounding.
    let s = Scratch::new("grazing");
    let b = |n: usize| vec!["b"; n].join(" ");
    let clean = {
        // The cube at the default shininess, whose highlight is too narrow
        // to reach the grazing pixels: what a smooth face measures.
        let (_, img) = s.picture("default", "900x600", &["--keys", "x"]);
        speck_share(&img)
    };
    for (name, keys) in [
        ("blinn", format!("x r {}", b(15))),
        ("phong", format!("x {}", b(20))),
        ("phong-gouraud", format!("x p {}", b(20))),
    ] {
        let (_, img) = s.picture(name, "900x600", &["--keys", &keys]);
        let share = speck_share(&img);
        assert!(
            share < 5e-4,
            "{name}: {:.4} % of the pixels are specks (a clean cube: {:.4} %)",
            share * 100.0,
            clean * 100.0
        );
    }
}

/// `img` mirrored left to right.
fn flipped(img: &RgbaImage) -> RgbaImage {
    image::imageops::flip_horizontal(img)
}

/// A teapot under one light on the mirror plane x = 0, seen from +z on
/// that plane, so that mirroring the scene in x mirrors the picture.
fn teapot_scene(modes: &str, scale: &str, rotation: &str) -> String {
    format!(
        "(camera: (theta_deg: 0, phi_deg: 0, distance: 30), lights: [(position: (0, 6, 20))], \
         modes: ({modes}show_axes: Some(false)), \
         objects: [(mesh: Teapot(subdivisions: 8), scale: {scale}, rotation_deg: {rotation})])"
    )
}

#[test]
fn a_mirrored_object_is_lit_like_its_twin_in_a_mirror() {
    let s = Scratch::new("mirror");
    let render = |name: &str, text: String| {
        let scene = s.write(&format!("{name}.ron"), &text);
        s.picture(name, "200x160", &["--scene", scene.to_str().unwrap()])
            .1
    };
    for (shading, modes) in [
        ("phong", ""),
        ("gouraud", "illumination: Some(\"gouraud\"), "),
    ] {
        let cases = [
            // (mirrored, its unmirrored twin): the twin's picture, flipped,
            // is what the mirrored scene must show.
            ("x", "(-6, 6, 6)", "(0, 0, 0)", "6", "(0, 0, 0)"),
            // −1 on every axis is a mirror in x and a half-turn about x.
            ("xyz", "(-6, -6, -6)", "(0, 0, 0)", "6", "(180, 0, 0)"),
        ];
        for (tag, scale, rotation, twin_scale, twin_rotation) in cases {
            let name = format!("{shading}-{tag}");
            let mirrored = render(&name, teapot_scene(modes, scale, rotation));
            let twin = render(
                &format!("{name}-twin"),
                teapot_scene(modes, twin_scale, twin_rotation),
            );
            let n = covered(&twin);
            assert!(n > 5_000, "{name}: the teapot covers {n} pixels");
            // Silhouette pixels may round the other way; the lit surface
            // must agree.
            let bad = differing(&mirrored, &flipped(&twin), 3);
            assert!(
                bad * 100 < n,
                "{name}: {bad} of {n} pixels differ from the mirrored twin"
            );
        }
    }
}

#[test]
fn degenerate_scales_draw_finite_colours_or_nothing() {
    let s = Scratch::new("degenerate");
    for (name, scale, drawn) in [
        ("flat", "(3, 3, 0)", true),
        ("zero", "0", false),
        ("tiny", "1e-30", false),
        ("flat-mirrored", "(-3, 3, 0)", true),
    ] {
        let text = teapot_scene("", scale, "(0, 0, 0)");
        let scene = s.write(&format!("{name}.ron"), &text);
        let (_, img) = s.picture(name, "160x120", &["--scene", scene.to_str().unwrap()]);
        let base = reference_lighting(&scene, 0).base();
        let floor = to_level(base.x).saturating_sub(1);
        let n = covered(&img);
        assert_eq!(n > 100, drawn, "{name}: {n} pixels drawn");
        // Every light adds a non-negative term: no pixel is darker than
        // the ambient floor (a NaN would be).
        let dark = img
            .pixels()
            .filter(|p| !is_background(p) && p.0[..3].iter().any(|&c| c < floor))
            .count();
        assert_eq!(dark, 0, "{name}: {dark} pixels below the ambient floor");
    }
}

#[test]
fn lights_and_models_far_beyond_a_float_s_square_root_draw_the_same_picture() {
    let s = Scratch::new("huge");
    // A light straight above, ever farther: every one gives the same
    // direction, so the same picture.
    let light = |y: &str| {
        format!(
            "(camera: (theta_deg: 0, phi_deg: 30, distance: 30), lights: [(position: (0, {y}, 0))], \
             modes: (show_axes: Some(false)), objects: [{SPHERE}])"
        )
    };
    let near = s.write("light-near.ron", &light("1e6"));
    let (_, near_img) = s.picture(
        "light-near",
        "128x128",
        &["--scene", near.to_str().unwrap()],
    );
    let base = reference_lighting(&near, 0).base();
    let lit = near_img
        .pixels()
        .filter(|p| p.0[0] > to_level(base.x) + 40)
        .count();
    assert!(lit > 500, "the light from above lights {lit} pixels");
    for y in ["1e18", "2e19", "1e25", "1e30"] {
        let far = s.write(&format!("light-{y}.ron"), &light(y));
        let (_, img) = s.picture(
            &format!("light-{y}"),
            "128x128",
            &["--scene", far.to_str().unwrap()],
        );
        let d = differing(&img, &near_img, 1);
        assert_eq!(d, 0, "a light at y = {y}: {d} pixels differ");
    }

    // The same box at ever larger coordinates, fitted to the view.
    let boxed = |k: f64| {
        let mut text = String::new();
        for (x, y, z) in [
            (-2.0, -1.0, -0.5),
            (2.0, -1.0, -0.5),
            (2.0, 1.0, -0.5),
            (-2.0, 1.0, -0.5),
            (-2.0, -1.0, 0.5),
            (2.0, -1.0, 0.5),
            (2.0, 1.0, 0.5),
            (-2.0, 1.0, 0.5),
        ] {
            text.push_str(&format!("v {:e} {:e} {:e}\n", x * k, y * k, z * k));
        }
        text.push_str("f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
        text
    };
    let unit = s.write("box-1.obj", &boxed(1.0));
    let (_, unit_img) = s.picture("box-1", "128x128", &["--obj", unit.to_str().unwrap()]);
    let n = covered(&unit_img);
    assert!(n > 2_000, "the box covers {n} pixels");
    for k in [1e20, 1e30, 1e38] {
        let obj = s.write(&format!("box-{k:e}.obj"), &boxed(k));
        let (run, img) = s.picture(
            &format!("box-{k:e}"),
            "128x128",
            &["--obj", obj.to_str().unwrap()],
        );
        run.assert_says(&[]);
        let d = differing(&img, &unit_img, 2);
        assert!(d * 200 < n, "coordinates ×{k:e}: {d} of {n} pixels differ");
    }
}

/// A unit quad facing +z with texture coordinates, and its MTL.
fn textured_quad(s: &Scratch, mtl: &str) -> std::path::PathBuf {
    s.write("quad.mtl", mtl);
    s.write(
        "quad.obj",
        "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n\
         vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl m\nf 1/1/1 2/2/1 3/3/1 4/4/1\n",
    )
}

/// Writes a `width`×1 PNG of the given RGB texels.
fn texels_png(s: &Scratch, name: &str, texels: &[[u8; 3]]) {
    let px: Vec<u8> = texels
        .iter()
        .flat_map(|t| [t[0], t[1], t[2], 255])
        .collect();
    image::save_buffer(
        s.path(name),
        &px,
        texels.len() as u32,
        1,
        image::ColorType::Rgba8,
    )
    .expect("a texture file");
}

/// Mean RGB of the covered pixels of columns `from..to`.
fn mean_of_columns(img: &RgbaImage, from: u32, to: u32) -> [f64; 3] {
    let mut sum = [0.0; 3];
    let mut n = 0.0;
    for (x, _, p) in img.enumerate_pixels() {
        if (from..to).contains(&x) && !is_background(p) {
            for (s, &c) in sum.iter_mut().zip(&p.0) {
                *s += c as f64;
            }
            n += 1.0;
        }
    }
    assert!(n > 50.0, "columns {from}..{to} are empty");
    sum.map(|v| v / n)
}

/// A white light from the eye onto a quad fitted to the view.
fn quad_scene(s: &Scratch) -> std::path::PathBuf {
    s.write(
        "quad.ron",
        "(camera: (theta_deg: 0, phi_deg: 0, distance: 30), lights: [(position: (0, 0, 30))], \
         modes: (show_axes: Some(false)), objects: [(mesh: Obj(path: \"quad.obj\", fit: Some(12)))])",
    )
}

#[test]
fn an_obj_s_mtl_textures_are_drawn() {
    let s = Scratch::new("mtl-textures");
    // Red on the left half, black then blue on the right: a dark texel of
    // a model's own texture is drawn, not discarded.
    texels_png(
        &s,
        "rb.png",
        &[
            [255, 0, 0],
            [255, 0, 0],
            [0, 0, 0],
            [0, 0, 255],
            [0, 0, 255],
        ],
    );
    texels_png(&s, "bumps.png", &[[255, 128, 128], [0, 128, 128]]);
    textured_quad(
        &s,
        "newmtl m\nKa 0.2 0.2 0.2\nKd 1 1 1\nKs 0 0 0\nmap_Kd rb.png\nmap_Bump bumps.png\n",
    );
    let scene = quad_scene(&s);
    let (run, img) = s.picture(
        "quad",
        "160x160",
        &["--scene", scene.to_str().unwrap(), "--print-state"],
    );
    // The quad spans columns 8 to 152: texel k's centre is at 22 + 29 k.
    let left = mean_of_columns(&img, 24, 50);
    let right = mean_of_columns(&img, 112, 136);
    assert!(left[0] > 2.0 * left[2] + 40.0, "left {left:?}");
    assert!(right[2] > 2.0 * right[0] + 40.0, "right {right:?}");
    let dark = mean_of_columns(&img, 78, 83);
    assert!(dark.iter().all(|&c| c < 30.0), "the black texel: {dark:?}");
    run.assert_says(&[]);

    // With --obj the model is the selected one: its textures are in the state.
    let obj = s.path("quad.obj");
    let run = s.viewer(&[
        "--headless",
        "--obj",
        obj.to_str().unwrap(),
        "--out",
        "obj.png",
        "--print-state",
    ]);
    let state = run.state();
    assert_eq!(state["model"]["i_tex_coul"], 1, "{}", run.stderr);
    assert_eq!(state["model"]["i_tex_norm"], 1, "{}", run.stderr);

    // A texture that cannot be read: a message, and the fallback texture.
    textured_quad(&s, "newmtl m\nKd 1 1 1\nmap_Kd gone.png\n");
    let (run, img) = s.picture("gone", "160x160", &["--scene", scene.to_str().unwrap()]);
    run.assert_says(&["gone.png"]);
    assert!(covered(&img) > 2_000);
}

#[test]
fn model_and_texture_keys_leave_an_obj_as_it_is() {
    let s = Scratch::new("obj-keys");
    texels_png(&s, "rb.png", &[[255, 0, 0], [0, 0, 255]]);
    let obj = textured_quad(&s, "newmtl m\nKd 1 1 1\nmap_Kd rb.png\n");
    let obj = obj.to_str().unwrap();
    let (_, plain) = s.picture("plain", "96x96", &["--obj", obj]);
    for keys in ["t", "e", "t t e", "m"] {
        let (run, img) = s.picture(
            &format!("keys-{}", keys.len()),
            "96x96",
            &["--obj", obj, "--keys", keys, "--print-state"],
        );
        let state = run.state();
        assert_eq!(state["settings"]["color_texture"], "None", "`{keys}`");
        assert_eq!(state["settings"]["normal_texture"], "None", "`{keys}`");
        assert_eq!(state["settings"]["model"], "Cube", "`{keys}`");
        assert_eq!(
            differing(&img, &plain, 0),
            0,
            "`{keys}` changed the picture"
        );
    }
}

#[test]
fn empty_scenes_draw_the_background() {
    let s = Scratch::new("empty");
    for (name, text) in [
        ("nothing", "(modes: (show_axes: Some(false)))"),
        (
            "no-lights",
            "(lights: [], objects: [], modes: (show_axes: Some(false)))",
        ),
        (
            "no-objects-keys",
            "(objects: [], grids: [], modes: (show_axes: Some(false)))",
        ),
    ] {
        let scene = s.write(&format!("{name}.ron"), text);
        let keys = if name == "no-objects-keys" {
            "9 m t e y p r h b c w 0"
        } else {
            ""
        };
        let (run, img) = s.picture(
            name,
            "64x48",
            &["--scene", scene.to_str().unwrap(), "--keys", keys],
        );
        run.assert_says(&[]);
        assert_eq!(covered(&img), 0, "{name}");
    }
}
