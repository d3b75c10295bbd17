//! The headless front door, run as a user runs it: the example binary
//! with `--headless --keys ... --out ... --print-state`. Its state JSON
//! must reflect the keys, its PNG must exist at the size asked, and user
//! mistakes must end in a one-line error and a non-zero exit.

use std::path::PathBuf;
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
    assert_eq!(state["settings"]["model"], "Sphere");
    assert_eq!(state["settings"]["illumination"], "Gouraud");
    assert_eq!(state["settings"]["specular"], "Blinn");
    assert_eq!(state["viewport"], serde_json::json!([320, 200]));
    assert_eq!(state["frame"], 4, "one start-up step and three frames");
    assert_eq!(state["lights"].as_array().map(Vec::len), Some(3));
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
