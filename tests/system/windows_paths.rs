//! Files students write on Windows: an MTL whose `map_Kd` is
//! `textures\red.png` or `C:\Users\…\red.png`, a scene whose textures,
//! model and heightmap are `textures\\….png`. The real textures are
//! drawn, not the fallback checkerboard: each test looks at the colour
//! texels the shaders sampled (one context per test, on its own thread).

use std::path::{Path, PathBuf};

use lueur::app::{App, SceneSource};
use lueur::picture::Picture;
use lueur_gl::ColorFormat;

use crate::scenes::scene_app;
use crate::support::*;

/// A folder of its own under the temp dir, emptied first.
fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lueur-windows-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes a 4 × 4 PNG of one colour at `path`, making its folder.
fn write_png(path: &Path, rgb: [f32; 3]) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    Picture::new(4, 4, vec![rgb; 16])
        .unwrap()
        .save(path)
        .unwrap();
}

/// The colour texels sampled where the scene covers the picture, after
/// checking there are some.
fn sampled_texels(app: &mut App) -> Vec<[f32; 4]> {
    app.res.settings.show_axes = false;
    app.step(0.0);
    let frame = render_aov(app, 96, 96, ColorFormat::Rgba8);
    let texels: Vec<[f32; 4]> = frame
        .covered()
        .map(|i| frame.texel_color[i])
        .filter(|t| t[3] > 0.5)
        .collect();
    assert!(texels.len() > 200, "{} textured pixels", texels.len());
    texels
}

fn assert_all_red(texels: &[[f32; 4]], what: &str, messages: &[String]) {
    for t in texels {
        assert!(
            t[0] > 0.95 && t[1] < 0.05 && t[2] < 0.05,
            "{what}: texel {t:?}, not the red texture; messages: {messages:?}"
        );
    }
}

const QUAD: &str = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
                    usemtl red\nf 1/1 2/2 3/3 4/4\n";

#[test]
fn an_mtl_written_on_windows_finds_its_textures() {
    let ctx = context();
    let dir = temp_dir("mtl");
    write_png(&dir.join("textures/red.png"), [1.0, 0.0, 0.0]);
    write_png(&dir.join("red.png"), [1.0, 0.0, 0.0]);
    let obj = dir.join("quad.obj");
    std::fs::write(&obj, format!("mtllib quad.mtl\n{QUAD}")).unwrap();
    for (map_kd, says) in [
        (r"textures\red.png", None),
        (
            r"C:\Users\étudiant\tp3\red.png",
            Some(dir.join("red.png").display().to_string()),
        ),
    ] {
        std::fs::write(
            dir.join("quad.mtl"),
            format!("newmtl red\r\nKd 1 1 1\r\nmap_Kd {map_kd}\r\n"),
        )
        .unwrap();
        let mut app = scene_app(&ctx, SceneSource::Obj(obj.clone()));
        let messages = app.messages.clone();
        let all = messages.join("\n");
        assert!(!all.contains("not found"), "{map_kd}: {all}");
        if let Some(beside) = says {
            // Said once: what was written, and where it was found instead.
            assert!(all.contains(map_kd) && all.contains(&beside), "{all}");
        }
        assert_all_red(&sampled_texels(&mut app), map_kd, &messages);
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_scene_written_on_windows_finds_its_textures_model_and_heightmap() {
    let ctx = context();
    let dir = temp_dir("scene");
    // Beside the scene, in a folder, and from another machine.
    write_png(&dir.join("textures/red.png"), [1.0, 0.0, 0.0]);
    write_png(&dir.join("wall.png"), [1.0, 0.0, 0.0]);
    std::fs::create_dir_all(dir.join("models")).unwrap();
    std::fs::write(
        dir.join("models/quad.obj"),
        format!("mtllib quad.mtl\n{QUAD}"),
    )
    .unwrap();
    std::fs::write(
        dir.join("models/quad.mtl"),
        "newmtl red\nKd 1 1 1\nmap_Kd ..\\textures\\red.png\n",
    )
    .unwrap();
    let scene = dir.join("scene.ron");
    let write_scene = |objects: &str| {
        std::fs::write(
            &scene,
            format!("(modes: (show_axes: Some(false)), objects: [{objects}])"),
        )
        .unwrap();
    };
    for (objects, what) in [
        (
            r#"(mesh: Cube(), scale: 5, textures: Some((color: Some("textures\\red.png"))))"#,
            "a texture in a folder",
        ),
        (
            r#"(mesh: Cube(), scale: 5, textures: Some((color: Some("C:\\Users\\étudiant\\tp3\\wall.png"))))"#,
            "a texture from another machine",
        ),
        (
            r#"(mesh: Obj(path: "models\\quad.obj", fit: Some(5)))"#,
            "a model in a folder, whose MTL climbs out of it",
        ),
    ] {
        write_scene(objects);
        let mut app = scene_app(&ctx, SceneSource::File(scene.clone()));
        let messages = app.messages.clone();
        let all = messages.join("\n");
        assert!(
            !all.contains("not found") && !all.contains("fallback"),
            "{what}: {all}"
        );
        assert_all_red(&sampled_texels(&mut app), what, &messages);
    }

    // The asset folder's checkerboard, and a terrain's heightmap and colour.
    std::fs::write(
        &scene,
        r#"(modes: (show_axes: Some(false)), objects: [(mesh: Cube(), scale: 5, textures: Some((color: Some("textures\\checkerboard.png"))))], terrain: Some((heightmap: "textures\\heightmap.png", color: Some("C:\\tp3\\wall.png"))))"#,
    )
    .unwrap();
    let app = scene_app(&ctx, SceneSource::File(scene.clone()));
    let all = app.messages.join("\n");
    assert!(
        !all.contains("not found") && !all.contains("fallback"),
        "{all}"
    );

    // Nothing there: the message names what was written and where it looked.
    write_scene(r#"(mesh: Cube(), textures: Some((color: Some("C:\\Users\\x\\gone.png"))))"#);
    let app = scene_app(&ctx, SceneSource::File(scene.clone()));
    let all = app.messages.join("\n");
    let beside = dir.join("gone.png").display().to_string();
    assert!(
        all.contains(r"C:\Users\x\gone.png: not found") && all.contains(&beside),
        "{all}"
    );
    let _ = std::fs::remove_dir_all(dir);
}
