//! The headless front door, run as a user runs it: the example binary
//! with `--headless --keys ... --out ... --print-state`. Its state JSON
//! must reflect the keys, its PNG must exist at the size asked, and user
//! mistakes must end in a one-line error and a non-zero exit.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The viewer example, which `cargo test` builds beside the tests.
pub fn viewer_binary() -> PathBuf {
    let exe = std::env::current_exe().expect("the test's own path");
    let profile_dir = exe
        .parent()
        .and_then(|deps| deps.parent())
        .expect("target/<profile>/deps");
    let bin = profile_dir
        .join("examples")
        .join(format!("viewer{}", std::env::consts::EXE_SUFFIX));
    assert!(
        bin.exists(),
        "{} is missing: run the tests with `cargo test`, which builds the examples",
        bin.display()
    );
    bin
}

pub fn run_viewer(args: &[&str]) -> Output {
    Command::new(viewer_binary())
        .args(args)
        .output()
        .expect("the viewer starts")
}

pub fn temp_png(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("lueur-test-{}-{name}.png", std::process::id()))
}

/// The state a 64×64 headless run on the software rasteriser ends in,
/// with `extra` arguments; its picture goes to `png`.
pub fn small_state(png: &Path, extra: &[&str]) -> serde_json::Value {
    let png = png.to_str().expect("a UTF-8 temporary path");
    let mut args = vec![
        "--headless",
        "--software",
        "--size",
        "64x64",
        "--out",
        png,
        "--print-state",
    ];
    args.extend_from_slice(extra);
    state_of(&run_viewer(&args))
}

pub fn state_of(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "viewer failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("--print-state prints JSON")
}

#[test]
fn headless_renders_the_keyed_state_and_prints_it() {
    let png = temp_png("keys");
    let out = run_viewer(&[
        "--headless",
        "--size",
        "320x200",
        "--keys",
        "m m p r",
        "--frames",
        "3",
        "--dt",
        "0.016",
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]);
    let state = state_of(&out);
    assert_eq!(at(&state, "/settings/model"), "Sphere");
    assert_eq!(at(&state, "/settings/illumination"), "Gouraud");
    assert_eq!(at(&state, "/settings/specular"), "Blinn");
    assert_eq!(at(&state, "/viewport"), &serde_json::json!([320, 200]));
    assert_eq!(
        at(&state, "/frame"),
        4,
        "one start-up step and three frames"
    );
    assert_eq!(at(&state, "/lights").as_array().map(Vec::len), Some(3));
    let img = image::open(&png).expect("the PNG was written");
    assert_eq!((img.width(), img.height()), (320, 200));
    let _ = std::fs::remove_file(png);
}

#[test]
fn user_mistakes_are_one_line_errors() {
    for (args, needle) in [
        (vec!["--headless", "--keys", "m zz"], "zz"),
        (vec!["--headless", "--size", "12"], "WIDTHxHEIGHT"),
        (
            vec!["--headless", "--assets", "/no/such/folder"],
            "/no/such/folder",
        ),
        (vec!["--headless", "--dt=-1"], "--dt"),
    ] {
        let out = run_viewer(&args);
        assert!(!out.status.success(), "{args:?} should fail");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
        assert!(
            err.trim().lines().count() <= 3,
            "{args:?}: not a short message: {err}"
        );
    }
}

/// Runs the viewer headless with `keys` and returns its state.
fn state_after(keys: &str) -> serde_json::Value {
    let png = temp_png(&format!("k{}", keys.len()));
    let out = run_viewer(&[
        "--headless",
        "--size",
        "160x120",
        "--keys",
        keys,
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]);
    let _ = std::fs::remove_file(png);
    state_of(&out)
}

/// The value at a JSON pointer (`/settings/model`) of a state, which
/// must have it.
pub fn at<'a>(state: &'a serde_json::Value, pointer: &str) -> &'a serde_json::Value {
    state
        .pointer(pointer)
        .unwrap_or_else(|| panic!("the state has no {pointer}: {state}"))
}

#[test]
fn every_appendix_a_key_changes_the_state_it_should_and_is_in_the_help() {
    use serde_json::json;
    let base = state_after("");
    // key sequence, then (path, expected value after it).
    let cases: Vec<(&str, Vec<(&str, serde_json::Value)>)> = vec![
        ("x", vec![("/settings/show_axes", json!(false))]),
        ("9", vec![("/settings/show_terrain", json!(true))]),
        ("v", vec![("/shaders/reloads", json!(1))]),
        ("p", vec![("/settings/illumination", json!("Gouraud"))]),
        ("y", vec![("/settings/spots", json!(true))]),
        ("r", vec![("/settings/specular", json!("Blinn"))]),
        ("d", vec![("/settings/spot_style", json!("Direct3D"))]),
        ("h", vec![("/model/material/shininess", json!(99.0))]),
        (
            "c",
            vec![
                ("/lights/0/spot_angle_deg", json!(21.0)),
                ("/lights/2/spot_angle_deg", json!(21.0)),
            ],
        ),
        ("f", vec![("/lights/1/spot_angle_deg", json!(19.0))]),
        ("w", vec![("/lights/0/spot_exponent", json!(2.0))]),
        ("w w s", vec![("/lights/0/spot_exponent", json!(2.0))]),
        ("m", vec![("/settings/model", json!("Torus"))]),
        (
            "t",
            vec![
                ("/settings/color_texture", json!("Earth")),
                ("/model/i_tex_coul", json!(1)),
            ],
        ),
        (
            "e e",
            vec![
                ("/settings/normal_texture", json!("Bubbles")),
                ("/model/i_tex_norm", json!(2)),
            ],
        ),
        (
            "i",
            vec![
                ("/settings/tess_inner", json!(9)),
                ("/settings/tess_outer", json!(8)),
            ],
        ),
        ("k", vec![("/settings/tess_inner", json!(7))]),
        (
            "o",
            vec![
                ("/settings/tess_outer", json!(9)),
                ("/settings/tess_inner", json!(8)),
            ],
        ),
        ("l", vec![("/settings/tess_outer", json!(7))]),
        (
            "u",
            vec![
                ("/settings/tess_inner", json!(9)),
                ("/settings/tess_outer", json!(9)),
            ],
        ),
        (
            "j",
            vec![
                ("/settings/tess_inner", json!(7)),
                ("/settings/tess_outer", json!(7)),
            ],
        ),
        (
            "slash",
            vec![("/settings/projection", json!("Orthographic"))],
        ),
        ("g", vec![("/settings/wireframe", json!(true))]),
        ("n", vec![("/settings/show_normals", json!(true))]),
        ("a", vec![("/settings/time_running", json!(true))]),
        ("space", vec![("/settings/auto_rotate", json!(true))]),
        ("wheel:2", vec![("/lights/0/spot_angle_deg", json!(22.0))]),
    ];
    for (keys, expected) in &cases {
        let s = state_after(keys);
        for (path, value) in expected {
            let got = at(&s, path);
            let close = match (got.as_f64(), value.as_f64()) {
                (Some(a), Some(b)) => (a - b).abs() < 1e-3,
                _ => got == value,
            };
            assert!(
                close,
                "`{keys}`: {path} is {got}, expected {value} (was {})",
                at(&base, path)
            );
        }
    }
    // `q` ends the run at the first of ten frames: one start-up step and one frame.
    let png = temp_png("quit");
    let quit = state_of(&run_viewer(&[
        "--headless",
        "--size",
        "160x120",
        "--keys",
        "q",
        "--frames",
        "10",
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]));
    let _ = std::fs::remove_file(png);
    assert_eq!(at(&quit, "/frame"), 2, "`q` did not stop the run");
    // `b` divides the shininess.
    let b = at(&state_after("b"), "/model/material/shininess")
        .as_f64()
        .unwrap();
    assert!((b - 90.0 / 1.1).abs() < 1e-3);
    // Time and motion: `a` slides, `z` resets, SPACE turns, `0` restores.
    let slid = state_after("a wait:1");
    assert!((at(&slid, "/model/slide_offset").as_f64().unwrap() - 0.05).abs() < 2e-3);
    let reset = state_after("a wait:1 z");
    assert!(at(&reset, "/model/slide_offset").as_f64().unwrap() < 0.002);
    let turned = state_after("space wait:1");
    assert!(at(&turned, "/model/spin_rad").as_f64().unwrap() > 0.4);
    assert_ne!(
        at(&turned, "/lights/0/position_world"),
        at(&base, "/lights/0/position_world")
    );
    let back = state_after("space wait:1 space 0");
    assert_eq!(
        at(&back, "/model/model_matrix"),
        at(&base, "/model/model_matrix")
    );
    assert_eq!(
        at(&back, "/lights/0/position_world"),
        at(&base, "/lights/0/position_world")
    );
    // The mouse: left turns the model, right moves a light, middle turns a spot.
    let dragged = state_after("lmb:80,0 rmb:20,10 mmb:0,40");
    assert_ne!(
        at(&dragged, "/model/model_matrix"),
        at(&base, "/model/model_matrix")
    );
    let moved = (0..3)
        .filter(|i| {
            at(&dragged, &format!("/lights/{i}/position_world"))
                != at(&base, &format!("/lights/{i}/position_world"))
        })
        .count();
    assert_eq!(moved, 1, "exactly the nearest light moves");
    let turned_spots = (0..3)
        .filter(|i| {
            at(&dragged, &format!("/lights/{i}/spot_direction_world"))
                != at(&base, &format!("/lights/{i}/spot_direction_world"))
        })
        .count();
    assert_eq!(turned_spots, 1, "exactly the nearest spot turns");
    // The shaders' mode can be forced either way.
    for mode in ["uniform", "specialized"] {
        let png = temp_png(mode);
        let out = run_viewer(&[
            "--headless",
            "--size",
            "64x48",
            "--shader-mode",
            mode,
            "--out",
            png.to_str().unwrap(),
            "--print-state",
        ]);
        let _ = std::fs::remove_file(png);
        assert_eq!(at(&state_of(&out), "/shaders/mode"), mode);
    }
    // Every key is in the help.
    let help = run_viewer(&["--help-keys"]);
    let help = String::from_utf8_lossy(&help.stdout);
    for b in lueur_core::KEY_TABLE {
        assert!(help.contains(b.description), "--help-keys misses {}", b.key);
    }
}

/// Runs the viewer headless at 160×120 with `keys` and `--dt dt`, and
/// returns its state.
fn state_with_dt(keys: &str, dt: &str) -> serde_json::Value {
    let png = temp_png(&format!("dt{}-{dt}", keys.len()));
    let out = run_viewer(&[
        "--headless",
        "--size",
        "160x120",
        "--keys",
        keys,
        "--dt",
        dt,
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]);
    let _ = std::fs::remove_file(png);
    state_of(&out)
}

#[test]
fn the_camera_controls_move_the_camera_per_second_and_zero_restores_it() {
    let number = |s: &serde_json::Value, p: &str| at(s, p).as_f64().unwrap();
    let base = state_after("");
    assert_eq!(number(&base, "/camera/theta_deg"), 30.0);
    assert_eq!(number(&base, "/camera/distance"), 30.0);
    // Held keys move per second, whatever the step.
    for dt in ["0.1", "0.004"] {
        let s = state_with_dt("left:0.5 plus:1 shift+up:0.5", dt);
        assert!(
            (number(&s, "/camera/theta_deg") - 345.0).abs() < 1e-3,
            "--dt {dt}: {s}"
        );
        assert!((number(&s, "/camera/distance") - 15.0).abs() < 1e-3);
        assert!(number(&s, "/camera/target/1") > 1.0, "panned up: {s}");
    }
    // A key word is held for one step.
    let tap = state_with_dt("right", "0.1");
    assert!((number(&tap, "/camera/theta_deg") - 39.0).abs() < 1e-3);
    // Drags with Shift orbit and pan, Ctrl + wheel zooms: the model and
    // the lights stay as they were.
    let dragged = state_after("shift+lmb:60,0 shift+rmb:0,30 ctrl+wheel:1");
    assert!((number(&dragged, "/camera/theta_deg") - 300.0).abs() < 1e-3);
    assert!((number(&dragged, "/camera/distance") - 30.0 / 1.1).abs() < 1e-3);
    assert_ne!(at(&dragged, "/camera/target"), at(&base, "/camera/target"));
    assert_ne!(at(&dragged, "/camera_eye"), at(&base, "/camera_eye"));
    for path in [
        "/model/model_matrix",
        "/lights/0/position_world",
        "/lights/0/spot_angle_deg",
    ] {
        assert_eq!(at(&dragged, path), at(&base, path), "{path}");
    }
    // `0` restores the camera.
    let back = state_after("shift+lmb:60,0 shift+rmb:0,30 minus:3 0");
    assert_eq!(at(&back, "/camera"), at(&base, "/camera"));
    assert_eq!(at(&back, "/view_matrix"), at(&base, "/view_matrix"));
    // Zoom stops short of the target and of the far plane.
    let near = state_with_dt("plus:30", "0.5");
    let far = state_with_dt("minus:30", "0.5");
    assert!(
        (number(&near, "/camera/distance") - 0.2).abs() < 1e-4,
        "{near}"
    );
    assert!(
        (number(&far, "/camera/distance") - 48.0).abs() < 1e-3,
        "{far}"
    );
}

#[test]
fn f6_switches_to_srgb_correct_lighting_and_the_state_says_so() {
    let base = state_after("");
    assert_eq!(at(&base, "/settings/color_space"), "Course");
    let srgb = state_after("f6");
    assert_eq!(at(&srgb, "/settings/color_space"), "Srgb");
    assert_eq!(at(&state_after("f6 f6"), "/settings/color_space"), "Course");
    // Nothing else changes: the same lights, camera and model.
    for path in ["/lights", "/camera", "/model"] {
        assert_eq!(at(&srgb, path), at(&base, path), "{path}");
    }
}
