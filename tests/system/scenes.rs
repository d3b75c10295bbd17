//! Scenes that declare what they need: every example scene loads and
//! renders headless without a warning; a scene pays only for what it
//! declares (its number of lights in the block and the loop, no spot,
//! texture or terrain code or binding when it has none) yet draws the same
//! picture as the spec's uniform-driven program; scene errors name the
//! file, line and column; user OBJ models load with computed normals, a
//! fallback material and clear messages, big ones with a progress message.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use lueur::app::{App, AppOptions, SceneSource};
use lueur::picture::{Expected, Picture, STEP, compare};
use lueur_core::ShaderMode;

use crate::support::*;
use crate::viewer_cli::run_viewer;

const SCENES: &[&str] = &["earth", "spots", "terrain", "gallery", "stress"];

pub(crate) fn scene_path(name: &str) -> PathBuf {
    lueur::assets::default_assets_dir()
        .join("scenes")
        .join(format!("{name}.ron"))
}

pub(crate) fn scene_app(ctx: &lueur_gl::Headless, source: SceneSource) -> App {
    let options = AppOptions {
        scene: Some(source),
        ..AppOptions::default()
    };
    App::new(Arc::clone(&ctx.gl), &options).expect("the scene loads")
}

#[test]
fn every_example_scene_loads_and_renders_without_a_warning() {
    let ctx = context();
    for name in SCENES {
        let mut app = scene_app(&ctx, SceneSource::File(scene_path(name)));
        assert!(app.messages.is_empty(), "{name}: {:?}", app.messages);
        app.step(0.016);
        let f = drawn_fraction(&render_picture(&mut app, 160, 100));
        assert!(
            f > 0.1,
            "{name}: only {:.1} % of the picture is drawn",
            f * 100.0
        );
        assert!(
            app.renderer.last_error().is_none(),
            "{name}: {:?}",
            app.renderer.last_error()
        );
    }
}

#[test]
fn a_scene_pays_only_for_what_it_declares() {
    let ctx = context();
    // The Earth: one light, a colour and a night texture, no spot, no
    // normal map, no terrain.
    let mut app = scene_app(&ctx, SceneSource::File(scene_path("earth")));
    let _ = render_rgba8(&mut app, 64, 64);
    assert_eq!(app.frame.light_count, 1);
    let features = app.renderer.mesh_program_features();
    assert!(!features.is_empty());
    for f in &features {
        let f = f.expect("a scene's programs are specialised");
        assert!(!f.spot && !f.normal_texture && !f.tangents, "{f:?}");
        assert!(f.color_texture && f.night_texture, "{f:?}");
    }
    assert!(!app.renderer.has_terrain_program());
    let sizes = app.renderer.block_sizes(1).expect("sizes");
    assert_eq!(sizes.light_source, 5 * 16 + 32);
    // Colour and night textures: the one object binds two units.
    assert_eq!(app.renderer.stats().texture_binds, 2);
    let one_object = app.renderer.stats();

    // The stress scene: 10,000 objects, no textures at all.
    let mut app = scene_app(&ctx, SceneSource::File(scene_path("stress")));
    let _ = render_rgba8(&mut app, 64, 64);
    assert_eq!(app.frame.draws.len(), 10_000);
    let stats = app.renderer.stats();
    assert_eq!(stats.texture_binds, 0);
    // The blocks of all 10,000 draws go up in as many buffer writes as
    // the one object's did, and every draw's blocks are in them.
    assert_eq!(
        stats.uniform_writes, one_object.uniform_writes,
        "uniform writes grow with the objects"
    );
    let per_draw = sizes.material + sizes.vars;
    assert!(
        stats.uniform_bytes >= 10_000 * per_draw,
        "{} bytes written for 10,000 draws of {per_draw} bytes",
        stats.uniform_bytes
    );
    assert!(
        app.renderer
            .mesh_program_features()
            .iter()
            .all(|f| f.is_some_and(|f| !f.color_texture && !f.spot))
    );
}

/// The largest channel difference between two pictures, in 8-bit steps.
fn largest_step(a: &Picture, b: &Picture) -> f64 {
    compare(a, &Expected::all(b), 0.0)
        .expect("pictures of one size")
        .max_steps()
}

/// The app's current state drawn by the specialised programs, and its
/// largest difference from the uniform programs' picture, in 8-bit steps.
fn specialised_against_uniform(app: &mut App, width: u32, height: u32) -> (Picture, f64) {
    // Two pictures of one program would agree too: each mode must have
    // built its own (the lit meshes' programs: `Some` switches compiled
    // in, or `None` for the uniform-driven one).
    // A scene of a terrain alone has no lit mesh to build them for.
    let built = |app: &App| app.renderer.mesh_program_features();
    let had_uniform = built(app).contains(&None);
    let meshes = !app.frame.draws.is_empty();
    app.render.shader_mode = ShaderMode::Specialized;
    let special = render_picture(app, width, height);
    assert!(
        !meshes || built(app).iter().any(Option::is_some),
        "the specialised mode built no specialised program"
    );
    assert!(
        had_uniform || !built(app).contains(&None),
        "the specialised mode built the uniform-driven program"
    );
    app.render.shader_mode = ShaderMode::Uniform;
    let uniform = render_picture(app, width, height);
    assert!(
        !meshes || built(app).contains(&None),
        "the uniform mode built no uniform-driven program"
    );
    let worst = largest_step(&special, &uniform);
    (special, worst)
}

#[test]
fn nine_in_the_gallery_hides_none_of_its_objects() {
    let ctx = context();
    let mut app = scene_app(&ctx, SceneSource::File(scene_path("gallery")));
    app.step(0.0);
    let before = render_picture(&mut app, 200, 120);
    assert_eq!(app.frame.draws.len(), 9, "the gallery's nine objects");
    app.push_input(lueur_core::InputEvent::Command(
        lueur_core::Command::ToggleTessellation,
    ));
    app.step(0.0);
    assert!(app.res.settings.show_terrain);
    let after = render_picture(&mut app, 200, 120);
    assert_eq!(app.frame.draws.len(), 9, "`9` hid an object of the gallery");
    assert_eq!(
        largest_step(&before, &after),
        0.0,
        "a scene without a terrain looks the same with `9`"
    );
}

#[test]
fn specialised_and_uniform_programs_draw_the_same_picture() {
    let ctx = context();
    for name in ["gallery", "spots", "earth", "terrain"] {
        let mut app = scene_app(&ctx, SceneSource::File(scene_path(name)));
        app.step(0.0);
        let (special, worst) = specialised_against_uniform(&mut app, 200, 120);
        // 8-bit pictures differ by whole steps: under 1.5 is at most one.
        assert!(
            worst < 1.5,
            "{name}: the two programs differ by {worst}/255"
        );
        assert!(drawn_fraction(&special) > 0.1);
    }
    // And the TP, in both modes, through a few of its states.
    let mut app = tp_app(&ctx);
    for keys in ["", "p", "t e", "y d r", "m m t", "9"] {
        press(&mut app, keys);
        let (_, worst) = specialised_against_uniform(&mut app, 160, 120);
        assert!(
            worst < 1.5,
            "TP `{keys}`: the two programs differ by {worst}/255"
        );
    }
}

#[test]
fn the_split_view_shows_both_spot_styles_side_by_side() {
    let ctx = context();
    let mut app = scene_app(&ctx, SceneSource::File(scene_path("spots")));
    app.step(0.0);
    let (w, h) = (320u32, 160u32);
    let px = render_picture(&mut app, w, h);
    let half = |x0: u32| -> Picture {
        let rgb = px
            .rgb()
            .chunks_exact(w as usize)
            .flat_map(|row| &row[x0 as usize..(x0 + w / 2) as usize])
            .copied()
            .collect();
        Picture::new(w / 2, h, rgb).expect("half the picture")
    };
    let (left, right) = (half(0), half(w / 2));
    assert!(drawn_fraction(&left) > 0.3 && drawn_fraction(&right) > 0.3);
    // The Direct3D half spreads the same light wider: more lit pixels
    // (channels summing to over 200 of 765 steps; half a step of slack
    // for the float sum of whole steps).
    let lit = |p: &Picture| {
        p.rgb()
            .iter()
            .filter(|c| c.iter().sum::<f32>() > 200.5 * STEP)
            .count()
    };
    assert!(
        lit(&right) > lit(&left),
        "Direct3D half {} lit pixels, OpenGL half {}",
        lit(&right),
        lit(&left)
    );
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lueur-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the viewer headless on a scene file, writing into `dir`.
fn run_scene(scene: &Path, dir: &Path) -> std::process::Output {
    let out = dir.join("x.png");
    run_viewer(&[
        "--headless",
        "--scene",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
}

#[test]
fn scene_errors_name_the_file_line_and_column() {
    let dir = temp_dir("bad-scene");
    let bad = dir.join("bad.ron");
    std::fs::write(
        &bad,
        "(\n    lights: [\n        (positon: (0, 0, 0)),\n    ],\n)\n",
    )
    .unwrap();
    let out = run_scene(&bad, &dir);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.ron:3:"), "{err}");
    assert!(err.contains("positon"), "{err}");
    assert!(!err.contains("panicked"));

    std::fs::write(
        &bad,
        "(objects: [(mesh: Cube(), material: Some(\"gold\"))])",
    )
    .unwrap();
    let out = run_scene(&bad, &dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("objects[0]") && err.contains("gold"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_scene_names_the_object_its_camera_looks_at_and_zero_goes_back_to_it() {
    let dir = temp_dir("camera-target");
    let scene = dir.join("target.ron");
    std::fs::write(
        &scene,
        "(camera: (target: \"pot\", distance: 12), lights: [(position: (0, 10, 20))], objects: [(mesh: Cube()), (name: Some(\"pot\"), mesh: Teapot(subdivisions: 4), position: (4, 1, -2))])",
    )
    .unwrap();
    let out = dir.join("x.png");
    let state = |keys: &str| {
        crate::viewer_cli::state_of(&run_viewer(&[
            "--headless",
            "--size",
            "160x120",
            "--scene",
            scene.to_str().unwrap(),
            "--keys",
            keys,
            "--out",
            out.to_str().unwrap(),
            "--print-state",
        ]))
    };
    let start = state("");
    assert_eq!(
        start["camera"]["target"],
        serde_json::json!([4.0, 1.0, -2.0])
    );
    assert_eq!(start["camera"]["distance"], serde_json::json!(12.0));
    // Panned, turned and zoomed, `0` brings back the scene's camera, not the TP's.
    let back = state("shift+rmb:30,10 left:1 minus:1 0");
    assert_eq!(back["camera"], start["camera"]);

    std::fs::write(
        &scene,
        "(camera: (target: \"cup\"), objects: [(name: Some(\"pot\"), mesh: Cube())])",
    )
    .unwrap();
    let out = run_scene(&scene, &dir);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(
        err.contains("target.ron")
            && err.contains("camera.target")
            && err.contains("`cup`")
            && err.contains("pot"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

fn write_obj(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn user_models_load_with_normals_fallbacks_and_clear_messages() {
    let ctx = context();
    let dir = temp_dir("objs");
    // No normals, no texture coordinates, a missing MTL.
    let obj = write_obj(
        &dir,
        "pyramid.obj",
        "mtllib missing.mtl\nv 0 1 0\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nusemtl stone\nf 1 3 2\nf 1 4 3\nf 1 5 4\nf 1 2 5\nf 2 3 4 5\n",
    );
    let mut app = scene_app(&ctx, SceneSource::Obj(obj));
    let all = app.messages.join("\n");
    assert!(all.contains("missing.mtl"), "{all}");
    app.res.settings.show_axes = false;
    app.step(0.0);
    let frame = render_aov(&mut app, 128, 128, lueur_gl::ColorFormat::Rgba8);
    let covered: Vec<usize> = frame.covered().collect();
    assert!(
        covered.len() > 1_000,
        "the fitted model covers {} pixels",
        covered.len()
    );
    for &i in &covered {
        let n = frame.normal[i];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        assert!((len - 1.0).abs() < 1e-3, "normal {n:?}");
    }
    // The default material, lit like the TP model.
    let reference = phong_reference(&frame, &lighting(&app, 0));
    assert_matches("obj-pyramid", 128, &frame.color, &reference, 1_000);

    // A texture path from another machine, and an MTL that exists.
    std::fs::write(dir.join("box.mtl"), "newmtl red\nKd 0.9 0.1 0.1\nKa 0.2 0 0\nKs 0.5 0.5 0.5\nNs 30\nmap_Kd /home/someone/else/wall.png\n").unwrap();
    let obj = write_obj(
        &dir,
        "box.obj",
        "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl red\nf 1/1 2/2 3/3 4/4\n",
    );
    let app = scene_app(&ctx, SceneSource::Obj(obj));
    let all = app.messages.join("\n");
    assert!(all.contains("wall.png"), "{all}");
    let material = app
        .world
        .query::<&lueur_core::Material>()
        .iter()
        .next()
        .copied()
        .unwrap();
    assert!((material.diffuse.x - 0.9).abs() < 1e-6 && (material.shininess - 30.0).abs() < 1e-6);

    // A broken OBJ, the only model asked for: no app, an error naming
    // the file and the reason, no panic.
    let obj = write_obj(&dir, "broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 99\n");
    let options = AppOptions {
        scene: Some(SceneSource::Obj(obj)),
        ..AppOptions::default()
    };
    match App::new(Arc::clone(&ctx.gl), &options) {
        Ok(_) => panic!("a broken OBJ alone is an error"),
        Err(e) => {
            let e = e.to_string();
            assert!(
                e.contains("broken.obj") && e.contains("position index 99 is out of range"),
                "{e}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_model_of_a_million_triangles_loads_with_a_progress_message() {
    let ctx = context();
    let dir = temp_dir("big-obj");
    let (nx, nz) = (708usize, 708usize);
    let mut text = String::with_capacity(40 * 1024 * 1024);
    for z in 0..=nz {
        for x in 0..=nx {
            let h = ((x as f32 * 0.05).sin() * (z as f32 * 0.05).cos()) * 3.0;
            text.push_str(&format!("v {x} {h:.3} {z}\n"));
        }
    }
    let at = |x: usize, z: usize| z * (nx + 1) + x + 1;
    for z in 0..nz {
        for x in 0..nx {
            text.push_str(&format!(
                "f {} {} {}\nf {} {} {}\n",
                at(x, z),
                at(x, z + 1),
                at(x + 1, z + 1),
                at(x, z),
                at(x + 1, z + 1),
                at(x + 1, z)
            ));
        }
    }
    let obj = write_obj(&dir, "terrain.obj", &text);
    drop(text);
    let mut app = scene_app(&ctx, SceneSource::Obj(obj));
    let triangles = 2 * nx * nz;
    assert!(
        app.messages
            .iter()
            .any(|m| m.contains(&format!("{triangles} triangles"))),
        "{:?}",
        app.messages
    );
    app.step(0.0);
    assert!(drawn_fraction(&render_picture(&mut app, 96, 96)) > 0.1);
    // Every triangle of the file reached the GPU.
    assert_eq!(app.frame.draws.len(), 1);
    let (_, indices) = app
        .renderer
        .mesh_counts(app.frame.draws[0].mesh)
        .expect("the model's mesh is uploaded");
    assert_eq!(indices as usize, 3 * triangles);
    let _ = std::fs::remove_dir_all(dir);
}
