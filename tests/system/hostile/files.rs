//! Files that are not what they claim: folders, devices (`/dev/zero`,
//! `/dev/stdin`, `/dev/null`), FIFOs nobody writes to, and sparse files of
//! gigabytes that cost no disk space. Only regular files are read, their
//! size is checked before reading, and each refusal is one message naming
//! the file and the reason; the viewer never hangs or reads without bound.

use std::path::PathBuf;

use super::{Scratch, is_background};

const GIB: u64 = 1 << 30;

#[test]
fn scene_and_obj_flags_refuse_what_is_not_a_regular_file() {
    let s = Scratch::new("flags");
    let dir = s.path("folder.ron");
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = s.fifo("pipe.obj");
    let folder = "is a folder";
    let device = "not a regular file";
    let cases: Vec<(&str, PathBuf, &str)> = vec![
        ("--scene", dir.clone(), folder),
        ("--obj", dir, folder),
        ("--scene", "/dev/zero".into(), device),
        ("--obj", "/dev/zero".into(), device),
        ("--scene", fifo.clone(), device),
        ("--obj", fifo, device),
        ("--obj", "/dev/stdin".into(), device),
        ("--scene", "/dev/null".into(), device),
        ("--scene", s.path("missing.ron"), "no such file"),
    ];
    for (flag, path, reason) in cases {
        let p = path.to_str().unwrap();
        let run = s.viewer(&["--headless", flag, p, "--out", "x.png"]);
        run.assert_refused(&[flag, p, reason]);
        assert!(
            !s.path("x.png").exists(),
            "{flag} {p}: a picture was written"
        );
    }
}

#[test]
fn files_too_big_are_refused_before_they_are_read() {
    let s = Scratch::new("oversize");
    let scene = s.sparse("huge.ron", GIB);
    let obj = s.sparse("huge.obj", 3 * GIB);
    for (flag, path, limit) in [("--scene", &scene, "64 MiB"), ("--obj", &obj, "512 MiB")] {
        let p = path.to_str().unwrap();
        let run = s.viewer(&["--headless", flag, p, "--out", "x.png"]);
        run.assert_refused(&[flag, p, "at most", limit]);
    }
}

/// A scene of one cube with `textures`, and a terrain whose heightmap is
/// `heightmap`.
fn textured_scene(s: &Scratch, name: &str, color: &str, heightmap: &str) -> PathBuf {
    s.write(
        name,
        &format!(
            "(modes: (show_axes: Some(false)), objects: [(mesh: Cube(), scale: 5, \
             textures: Some((color: Some(\"{color}\"))))], \
             terrain: Some((heightmap: \"{heightmap}\")))"
        ),
    )
}

#[test]
fn textures_and_heightmaps_that_cannot_be_read_are_reported_and_replaced() {
    let s = Scratch::new("textures");
    std::fs::create_dir_all(s.path("folder.png")).unwrap();
    s.fifo("pipe.png");
    s.sparse("huge.png", GIB);
    s.sparse("huge-height.png", 2 * GIB);
    let good = lueur::assets::default_assets_dir().join("textures/wall.png");
    let good = good.to_str().unwrap();
    for (color, heightmap, reasons) in [
        ("folder.png", good, vec!["folder.png", "is a folder"]),
        ("/dev/zero", good, vec!["/dev/zero", "not a regular file"]),
        ("pipe.png", good, vec!["pipe.png", "not a regular file"]),
        ("/dev/stdin", good, vec!["/dev/stdin", "not a regular file"]),
        ("huge.png", good, vec!["huge.png", "at most 256 MiB"]),
        (good, "/dev/zero", vec!["/dev/zero", "not a regular file"]),
        (good, "pipe.png", vec!["pipe.png", "not a regular file"]),
        (
            good,
            "huge-height.png",
            vec!["huge-height.png", "at most 256 MiB"],
        ),
    ] {
        let scene = textured_scene(&s, "scene.ron", color, heightmap);
        let (run, img) = s.picture("shot", "96x96", &["--scene", scene.to_str().unwrap()]);
        run.assert_says(&reasons);
        run.assert_says(&["fallback texture"]);
        let drawn = img.pixels().filter(|p| !is_background(p)).count();
        assert!(drawn > 500, "{color} / {heightmap}: {drawn} pixels drawn");
        let lines = run
            .stderr
            .lines()
            .filter(|l| l.contains(reasons[0]))
            .count();
        assert_eq!(lines, 1, "one message per refusal: {}", run.stderr);
    }
}

#[test]
fn an_obj_s_material_libraries_and_textures_that_cannot_be_read_are_reported() {
    let s = Scratch::new("mtl");
    s.fifo("pipe.mtl");
    s.sparse("huge.mtl", 2 * GIB);
    std::fs::create_dir_all(s.path("folder.mtl")).unwrap();
    s.fifo("pipe.png");
    s.write("zero.mtl", "newmtl m\nKd 1 0 0\nmap_Kd /dev/zero\n");
    s.write("pipe-texture.mtl", "newmtl m\nKd 1 0 0\nmap_Kd pipe.png\n");
    let quad = |mtl: &str| {
        s.write(
            "model.obj",
            &format!(
                "mtllib {mtl}\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
                 usemtl m\nf 1/1 2/2 3/3 4/4\n"
            ),
        )
    };
    for (mtl, reasons) in [
        ("pipe.mtl", vec!["pipe.mtl", "not a regular file"]),
        ("huge.mtl", vec!["huge.mtl", "at most 16 MiB"]),
        ("folder.mtl", vec!["folder.mtl", "is a folder"]),
        ("zero.mtl", vec!["/dev/zero", "not a regular file"]),
        ("pipe-texture.mtl", vec!["pipe.png", "not a regular file"]),
    ] {
        let obj = quad(mtl);
        let (run, img) = s.picture("shot", "96x96", &["--obj", obj.to_str().unwrap()]);
        run.assert_says(&reasons);
        let drawn = img.pixels().filter(|p| !is_background(p)).count();
        assert!(
            drawn > 500,
            "{mtl}: the model loads without it ({drawn} pixels)"
        );
    }
    // A scene's OBJ that is a FIFO: the object is left out, the rest drawn.
    let fifo = s.fifo("pipe.obj");
    let scene = s.write(
        "scene.ron",
        &format!(
            "(modes: (show_axes: Some(false)), objects: [(mesh: Obj(path: \"{}\")), (mesh: Cube(), scale: 3)])",
            fifo.display()
        ),
    );
    let (run, img) = s.picture("scene", "96x96", &["--scene", scene.to_str().unwrap()]);
    run.assert_says(&["pipe.obj", "not a regular file", "left out"]);
    assert!(img.pixels().filter(|p| !is_background(p)).count() > 500);
}

#[test]
fn shader_files_that_cannot_be_read_are_refused_by_name() {
    let source = lueur::assets::default_shader_dir();
    for (file, make, reason) in [
        ("lighting.glsl", "fifo", "not a regular file"),
        ("main.frag", "folder", "is a folder"),
        ("unlit.vert", "sparse", "at most 1 MiB"),
    ] {
        let s = Scratch::new(&format!("shaders-{make}"));
        let dir = s.path("shaders");
        std::fs::create_dir_all(&dir).unwrap();
        // lueur's own files; `course/` is another shader set.
        for entry in std::fs::read_dir(&source).unwrap() {
            let entry = entry.unwrap();
            if entry.file_type().unwrap().is_file() {
                std::fs::copy(entry.path(), dir.join(entry.file_name())).unwrap();
            }
        }
        let target = dir.join(file);
        std::fs::remove_file(&target).unwrap();
        match make {
            "fifo" => {
                s.fifo(&format!("shaders/{file}"));
            }
            "folder" => std::fs::create_dir_all(&target).unwrap(),
            _ => {
                s.sparse(&format!("shaders/{file}"), GIB);
            }
        }
        let run = s.viewer(&[
            "--headless",
            "--shaders",
            dir.to_str().unwrap(),
            "--out",
            "x.png",
        ]);
        run.assert_refused(&[file, reason]);
    }
}

#[test]
fn obj_paths_are_found_where_they_were_given_and_a_model_that_cannot_load_fails_the_run() {
    let s = Scratch::new("obj-paths");
    std::fs::create_dir_all(s.path("obj")).unwrap();
    s.write(
        "obj/groups.obj",
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\ng a\nf 1 2 3\ng b\nf 1 3 4\n",
    );
    let here = s.0.file_name().unwrap().to_str().unwrap().to_string();
    let beside = format!("../{here}/obj/groups.obj");
    for path in ["obj/groups.obj", "./obj/groups.obj", beside.as_str()] {
        let (run, img) = s.picture("shot", "96x96", &["--obj", path]);
        assert!(!run.stderr.contains("not found"), "{path}: {}", run.stderr);
        let drawn = img.pixels().filter(|p| !is_background(p)).count();
        assert!(drawn > 500, "{path}: {drawn} pixels drawn");
    }
    // A picture named as a model: the run fails saying why, and no
    // picture of an empty scene is written.
    let jpeg = s.path("photo.obj");
    image::RgbImage::from_pixel(8, 8, image::Rgb([200, 30, 30]))
        .save_with_format(&jpeg, image::ImageFormat::Jpeg)
        .unwrap();
    let run = s.viewer(&["--headless", "--obj", "photo.obj", "--out", "x.png"]);
    run.assert_refused(&["photo.obj", "not valid UTF-8"]);
    assert!(!s.path("x.png").exists(), "a picture was written");
}
