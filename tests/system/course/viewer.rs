//! The viewer from the command line with a course folder: headless runs,
//! the state it reports, a folder that does not build, F6 and `--floor`
//! unavailable, and a slow shader stopped by `--time-limit`.

use super::*;

#[test]
fn the_viewer_runs_a_course_folder_headless_and_says_so() {
    let png = temp_png("course");
    let dir = course_dir();
    let out = run_viewer(&[
        "--headless",
        "--size",
        "96x96",
        "--course-shaders",
        dir.to_str().unwrap(),
        "--keys",
        "m m t p",
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]);
    let state = state_of(&out);
    let shaders = &state["shaders"];
    assert_eq!(shaders["set"], "course");
    let programs = shaders["course"]["programs"].as_array().unwrap();
    let names: Vec<&str> = programs
        .iter()
        .map(|p| p["program"].as_str().unwrap())
        .collect();
    // Phong draws the first frame, Gouraud the last: each is built when
    // first drawn with, and the terrain never was.
    assert_eq!(names, ["gouraud", "phong"]);
    assert_eq!(state["model"]["i_tex_coul"], 1);
    assert!(
        programs
            .iter()
            .all(|p| p["built"] == true && p["missing"].as_array().unwrap().is_empty())
    );
    assert!(png.exists());
    let _ = std::fs::remove_file(png);
}

#[test]
fn the_state_names_the_plain_uniforms_the_host_cannot_set() {
    let dir = course_copy("cli-interface");
    let f = dir.join("phong.sommets.glsl");
    let text = std::fs::read_to_string(&f).unwrap();
    std::fs::write(&f, text.replace("matrProj", "matrProjection")).unwrap();
    let png = temp_png("course-interface");
    let out = run_viewer(&[
        "--headless",
        "--size",
        "64x64",
        "--course-shaders",
        dir.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]);
    let state = state_of(&out);
    let programs = state["shaders"]["course"]["programs"].as_array().unwrap();
    let phong = programs.iter().find(|p| p["program"] == "phong").unwrap();
    let interface: Vec<&str> = phong["interface"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|n| n.as_str())
        .collect();
    assert!(
        interface
            .iter()
            .any(|n| n.contains("uniform matrProjection (mat4) is not one the host sets")),
        "{interface:?}"
    );
    let _ = std::fs::remove_file(png);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_viewer_fails_on_a_course_folder_that_does_not_build() {
    let dir = course_copy("cli-broken");
    std::fs::write(
        dir.join("phong.sommets.glsl"),
        "#version 410\nvoid main() { nope }\n",
    )
    .unwrap();
    let png = temp_png("course-broken");
    let out = run_viewer(&[
        "--headless",
        "--size",
        "32x32",
        "--course-shaders",
        dir.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("phong.sommets.glsl:2:"), "{err}");
    let none = run_viewer(&["--headless", "--course-shaders", "/no/such/folder"]);
    assert!(!none.status.success());
    assert!(String::from_utf8_lossy(&none.stderr).contains("/no/such/folder"));
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_file(png);
}

#[test]
fn the_viewer_reports_how_the_course_files_were_read() {
    let dir = course_copy("cli-notes");
    let text = std::fs::read(dir.join("phong.sommets.glsl")).unwrap();
    std::fs::write(
        dir.join("phong.sommets.glsl"),
        [b"\xEF\xBB\xBF".as_slice(), &text].concat(),
    )
    .unwrap();
    std::fs::rename(
        dir.join("phong.fragments.glsl"),
        dir.join("Phong.fragments.glsl"),
    )
    .unwrap();
    let png = temp_png("course-notes");
    let state = state_of(&run_viewer(&[
        "--headless",
        "--software",
        "--size",
        "32x32",
        "--course-shaders",
        dir.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]));
    let course = &state["shaders"]["course"];
    assert_eq!(course["programs"][0]["program"], "phong");
    assert_eq!(course["programs"][0]["built"], true, "{course}");
    let notes: Vec<&str> = course["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    assert_eq!(notes.len(), 2, "{notes:?}");
    assert!(
        notes[0].starts_with("phong.sommets.glsl: starts with a UTF-8 byte-order mark"),
        "{notes:?}"
    );
    assert!(
        notes[1].starts_with("phong.fragments.glsl: read from Phong.fragments.glsl"),
        "{notes:?}"
    );

    // The folder above the course's: refused, naming the one to give.
    let above = std::env::temp_dir().join(format!("lueur-course-above-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&above);
    std::fs::create_dir_all(&above).unwrap();
    let nested = above.join("nuanceurs");
    std::fs::rename(&dir, &nested).unwrap();
    let out = run_viewer(&["--headless", "--course-shaders", above.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(&format!(
            "; they are in {}: give that folder",
            nested.display()
        )),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(above);
    let _ = std::fs::remove_file(png);
}

#[test]
fn with_the_course_s_shaders_f6_and_floor_are_unavailable_and_said_so() {
    let dir = course_dir();
    let dir = dir.to_str().unwrap();
    let run = |tag: &str, args: &[&str]| {
        let png = temp_png(tag);
        let mut all = vec![
            "--headless",
            "--size",
            "64x64",
            "--course-shaders",
            dir,
            "--out",
            png.to_str().unwrap(),
            "--print-state",
        ];
        all.extend_from_slice(args);
        let out = run_viewer(&all);
        let picture = std::fs::read(&png).ok();
        let _ = std::fs::remove_file(png);
        (out, picture)
    };
    // F6 is refused with its reason, and the state says the course's look.
    let (out, with_f6) = run("course-f6", &["--keys", "t f6"]);
    let state = state_of(&out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(state["settings"]["color_space"], "Course", "{err}");
    assert!(err.contains("f6: sRGB-correct lighting"), "{err}");
    let unavailable = state["shaders"]["course"]["unavailable"]
        .as_array()
        .expect("the keys unavailable with the course's shaders");
    assert!(
        unavailable
            .iter()
            .any(|l| l.as_str().is_some_and(|l| l.starts_with("f6: "))),
        "{unavailable:?}"
    );
    let (_, without) = run("course-no-f6", &["--keys", "t"]);
    assert_eq!(with_f6, without, "f6 changed the picture");
    // What the command line asks for and cannot be: refused in one line.
    for (args, needles) in [
        (&["--floor"][..], &["--floor", "--course-shaders"][..]),
        (
            &["--split", "f6"][..],
            &["--split f6", "--course-shaders"][..],
        ),
    ] {
        let (out, picture) = run("course-refused", args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} ran: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: `{n}` missing from {err}");
        }
        assert!(err.trim().lines().count() == 1, "{err}");
        assert!(picture.is_none(), "{args:?}: a picture was written");
    }
    // A scene asking for sRGB-correct lighting and its split is told no.
    let scene = std::env::temp_dir().join(format!("lueur-course-srgb-{}.ron", std::process::id()));
    std::fs::write(
        &scene,
        "(modes: (color_space: Some(\"srgb\")), split: Some(\"f6\"), objects: [(mesh: Cube(), scale: 3)])",
    )
    .unwrap();
    let (out, _) = run("course-scene", &["--scene", scene.to_str().unwrap()]);
    let _ = std::fs::remove_file(&scene);
    let state = state_of(&out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(state["settings"]["color_space"], "Course", "{err}");
    assert!(
        err.contains("color_space srgb: sRGB-correct lighting"),
        "{err}"
    );
    assert!(err.contains("split f6: sRGB-correct lighting"), "{err}");
}

#[test]
fn a_slow_course_shader_stops_at_the_time_limit_naming_its_program() {
    let dir = course_copy("slow");
    slow_shader(&dir, "phong.fragments.glsl", 65536);
    let png = temp_png("course-slow");
    let start = std::time::Instant::now();
    // Mesa's shader cache would hide the compile on a second run.
    let out = std::process::Command::new(crate::viewer_cli::viewer_binary())
        .args([
            "--headless",
            "--software",
            "--size",
            "64x64",
            "--time-limit",
            "8",
        ])
        .args(["--course-shaders", dir.to_str().unwrap()])
        .args(["--out", png.to_str().unwrap()])
        .env("MESA_SHADER_CACHE_DISABLE", "true")
        .output()
        .expect("the viewer starts");
    let took = start.elapsed();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(lueur::cli::TIME_LIMIT_EXIT_CODE),
        "{err}"
    );
    assert!(err.contains("--time-limit 8 s"), "{err}");
    let program = dir.join("phong.fragments.glsl");
    assert!(
        err.contains("the course's phong program") && err.contains(program.to_str().unwrap()),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(!png.exists(), "a picture was written");
    // Stopped at the limit, not when the compile ended (a minute or more).
    assert!(took < std::time::Duration::from_secs(30), "{took:?}");
    // A limit that is not a number of seconds is refused up front, and
    // the limit is a headless run's.
    for (bad, said) in [
        ("-1", "-1"),
        ("nan", "NaN"),
        ("1e300", "1e300"),
        ("inf", "inf"),
    ] {
        let flag = format!("--time-limit={bad}");
        let out = run_viewer(&["--headless", &flag, "--out", png.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.contains(&format!("--time-limit {said}: expected")),
            "{bad}: {err}"
        );
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(!png.exists(), "{bad}: a picture was written");
    }
    let windowed = run_viewer(&["--time-limit", "5"]);
    assert!(!windowed.status.success());
    let _ = std::fs::remove_dir_all(dir);
}
