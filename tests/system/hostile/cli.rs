//! Flags and key scripts pushed past what makes sense: waits and frame
//! counts of hours, steps that overflow time, output formats the viewer
//! does not write, keys after `q`, scene values that are not numbers, too
//! large, or of the wrong shape. Each is refused up front with a message
//! saying what is accepted, or gives a well-defined result.

use super::Scratch;

#[test]
fn runs_of_hours_are_refused_with_a_suggested_step() {
    let s = Scratch::new("long-runs");
    for (args, needles) in [
        (vec!["--keys", "wait:1e12"], vec!["wait:1e12", "--dt"]),
        (vec!["--keys", "m wait:1e5 p"], vec!["wait:1e5", "--dt"]),
        (
            vec!["--frames", "4294967295"],
            vec!["--frames", "4294967295"],
        ),
        (
            vec!["--keys", "wait:10000", "--frames", "900000"],
            vec!["--frames", "--dt"],
        ),
        (vec!["--dt", "1e308"], vec!["--dt", "1e308", "at most"]),
        (
            vec!["--keys", "wait:1e300", "--dt", "1e9"],
            vec!["wait:1e300"],
        ),
    ] {
        let mut all = vec!["--headless", "--out", "x.png"];
        all.extend(args.iter());
        let run = s.viewer(&all);
        run.assert_refused(&needles);
        run.assert_says(&["at most"]);
        assert!(!s.path("x.png").exists(), "{args:?}: it ran anyway");
    }
    // The same time with a step that fits runs, and time stays a number.
    let run = s.viewer(&[
        "--headless",
        "--keys",
        "a space wait:1e12",
        "--dt",
        "1e9",
        "--frames",
        "10",
        "--out",
        "y.png",
        "--print-state",
    ]);
    let state = run.state();
    let elapsed = state["elapsed_secs"]
        .as_f64()
        .expect("a finite elapsed time");
    assert!((elapsed - (1e12 + 1e10)).abs() < 1e3, "{elapsed}");
    let slide = state["model"]["slide_offset"].as_f64().expect("finite");
    assert!((0.0..1.0).contains(&slide), "{slide}");
    let spin = state["model"]["spin_rad"].as_f64().expect("finite");
    assert!((0.0..std::f64::consts::TAU).contains(&spin), "{spin}");
}

#[test]
fn the_output_format_is_checked_before_any_work_and_never_left_half_written() {
    let s = Scratch::new("out");
    for name in ["shot.jpg", "shot.jpeg", "shot.JPG", "shot.png", "shot.PNG"] {
        let run = s.viewer(&["--headless", "--size", "64x40", "--out", name]);
        run.assert_says(&[]);
        assert!(run.status.success(), "{name}: {}", run.stderr);
        let img = image::open(s.path(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((img.width(), img.height()), (64, 40), "{name}");
    }
    std::fs::create_dir_all(s.path("taken.png")).unwrap();
    for (out, needles) in [
        ("shot.bmp", vec!["shot.bmp", ".png", ".jpg"]),
        ("shot", vec!["shot", ".png"]),
        (
            "no/such/folder/shot.png",
            vec!["no/such/folder", "no such folder"],
        ),
        ("taken.png", vec!["taken.png", "folder"]),
    ] {
        let run = s.viewer(&["--headless", "--size", "64x40", "--out", out]);
        run.assert_refused(&needles);
    }
    // Nothing half-written was left behind.
    let mut left: Vec<String> = std::fs::read_dir(&s.0)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with(".std"))
        .collect();
    left.sort();
    let mut want = vec![
        "shot.JPG",
        "shot.PNG",
        "shot.jpeg",
        "shot.jpg",
        "shot.png",
        "taken.png",
    ];
    want.sort();
    assert_eq!(left, want);
    assert!(
        std::fs::read_dir(s.path("taken.png"))
            .unwrap()
            .next()
            .is_none()
    );
}

#[test]
fn keys_after_quit_are_not_applied() {
    let s = Scratch::new("quit");
    for (keys, path, value) in [
        ("q p", "illumination", "Phong"),
        ("escape m", "model", "Cube"),
        ("r q r r r", "specular", "Blinn"),
        ("q wait:5 y", "spots", "false"),
    ] {
        let run = s.viewer(&[
            "--headless",
            "--keys",
            keys,
            "--frames",
            "5",
            "--out",
            "x.png",
            "--print-state",
        ]);
        let state = run.state();
        assert_eq!(
            state["settings"][path].to_string().trim_matches('"'),
            value,
            "`{keys}`"
        );
        assert_eq!(
            state["frame"], 2,
            "`{keys}`: one start-up step and one frame"
        );
    }
}

#[test]
fn scene_values_of_the_wrong_shape_or_size_name_the_entry_and_the_limit() {
    let s = Scratch::new("values");
    let cube = |extra: &str| format!("(objects: [(mesh: Cube(){extra})])");
    for (text, needles) in [
        (
            cube(", scale: \"big\""),
            vec!["scale", "one number", "three"],
        ),
        (cube(", scale: (1, 2)"), vec!["scale", "three"]),
        (cube(", scale: (1, 2, 3, 4)"), vec!["scale", "three"]),
        (
            "(grids: [(meshes: [Cube()], count: (2, 2, 2), spacing: 1, scale: [1])])".into(),
            vec!["scale", "three"],
        ),
        (cube(", scale: inf"), vec!["objects[0]", "finite"]),
        (
            cube(", position: (NaN, 0, 0)"),
            vec!["objects[0]", "finite"],
        ),
        (
            "(lights: [(position: (0, 1e31, 0))])".into(),
            vec!["lights[0]", "1e31", "1e30"],
        ),
        (
            cube(", position: (0, 0, -2e30)"),
            vec!["objects[0]", "1e30"],
        ),
        (cube(", scale: 5e30"), vec!["objects[0]", "1e30"]),
        (
            "(materials: { \"m\": (shininess: 1e39) })".into(),
            vec!["materials", "m", "finite"],
        ),
    ] {
        let scene = s.write("scene.ron", &text);
        let run = s.viewer(&["--headless", "--scene", scene.to_str().unwrap()]);
        run.assert_refused(&needles);
        assert!(!run.stderr.contains("ScaleDesc"), "{}", run.stderr);
        assert!(!run.stderr.contains("untagged"), "{}", run.stderr);
    }
}

#[test]
fn a_large_model_s_loading_messages_are_printed_once() {
    let s = Scratch::new("big-model");
    // Over 20 MB of comments around one triangle: big enough to be
    // reported, quick to read.
    let mut text = String::with_capacity(22 << 20);
    let comment = format!("# {}\n", "x".repeat(98));
    while text.len() < 21 << 20 {
        text.push_str(&comment);
    }
    text.push_str("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    let obj = s.write("big.obj", &text);
    drop(text);
    let run = s.viewer(&[
        "--headless",
        "--obj",
        obj.to_str().unwrap(),
        "--out",
        "x.png",
    ]);
    assert!(run.status.success(), "{}", run.stderr);
    for word in ["loading", "loaded"] {
        let n = run.stderr.lines().filter(|l| l.contains(word)).count();
        assert_eq!(n, 1, "`{word}` printed {n} times: {}", run.stderr);
    }
}

/// Every number under `value`, or the path of the first value that is
/// not a number (a non-finite float is printed as `null`).
fn numbers(value: &serde_json::Value, at: &str, out: &mut Vec<f64>) -> Result<(), String> {
    match value {
        serde_json::Value::Number(n) => {
            out.push(n.as_f64().ok_or(at.to_string())?);
            Ok(())
        }
        serde_json::Value::Array(a) => a
            .iter()
            .enumerate()
            .try_for_each(|(i, v)| numbers(v, &format!("{at}[{i}]"), out)),
        _ => Err(at.to_string()),
    }
}

#[test]
fn drags_and_held_keys_of_any_length_keep_the_view_and_the_lights_finite() {
    let s = Scratch::new("long-drags");
    for keys in [
        "shift+rmb:1e20,0",
        "shift+lmb:3.4e38,-3.4e38",
        "rmb:1e20,1e20 rmb:-3.4e38,3.4e38@0,0",
        "y mmb:3.4e38,1e20 lmb:-3.4e38,3.4e38",
        "shift+left:1e14 up:1e14 minus:1e14",
    ] {
        let run = s.viewer(&[
            "--headless",
            "--size",
            "64x64",
            "--dt",
            "1e9",
            "--keys",
            keys,
            "--out",
            "x.png",
            "--print-state",
        ]);
        let state = run.state();
        for field in [
            "camera_eye",
            "camera_target",
            "view_matrix",
            "projection_matrix",
        ] {
            let mut found = Vec::new();
            numbers(&state[field], field, &mut found)
                .unwrap_or_else(|at| panic!("`{keys}`: {at} is not a number: {}", state[field]));
        }
        for (i, light) in state["lights"]
            .as_array()
            .expect("lights")
            .iter()
            .enumerate()
        {
            for field in ["position_world", "position_camera", "spot_direction_world"] {
                let mut found = Vec::new();
                numbers(&light[field], field, &mut found)
                    .unwrap_or_else(|at| panic!("`{keys}`: light {i}: {at}: {}", light[field]));
                if field == "position_world" {
                    assert!(
                        found.iter().all(|v| v.abs() <= 1e30),
                        "`{keys}`: light {i} at {found:?}, beyond the ±1e30 of a scene file"
                    );
                }
            }
        }
    }
}
