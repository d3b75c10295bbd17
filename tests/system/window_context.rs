//! The viewer's window through both of X11's OpenGL interfaces, GLX and
//! EGL, on a private Xvfb display: each opens an OpenGL core context of
//! version 4.1 or newer (exactly `LUEUR_EXPECT_GL` when set, as `.ci/run`
//! does for its run on Mesa forced down to 4.1), says so in
//! `--print-state` as the headless viewer does, and its F12 screenshot is
//! the headless picture.
//! It needs Xvfb, so a plain `cargo test` reports it ignored and
//! `cargo test --test system -- --ignored` runs it.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use lueur::picture::{Expected, Limits, Picture};

use crate::support::{TWO_STEPS, assert_picture};
use crate::viewer_cli::viewer_binary;
use crate::xwindow::{Killed, Xvfb, wait_exit};

const ARGS: &[&str] = &["--size", "200x150", "--dt", "0.016", "--no-hud"];

/// Runs the viewer to completion in `dir`; returns its stdout and stderr.
fn viewer(dir: &Path, display: Option<&str>, args: &[&str]) -> (String, String) {
    let (out, err) = (dir.join("stdout"), dir.join("stderr"));
    let mut command = Command::new(viewer_binary());
    command
        .args(ARGS)
        .args(args)
        .current_dir(dir)
        .env("RUST_LOG", "lueur_platform=info")
        .stdout(File::create(&out).expect("a stdout file"))
        .stderr(File::create(&err).expect("a stderr file"));
    if let Some(d) = display {
        command.env("DISPLAY", d);
    }
    let mut child = Killed(command.spawn().expect("the viewer starts"));
    let status = wait_exit(&mut child, Duration::from_secs(120))
        .unwrap_or_else(|| panic!("the viewer {args:?} did not finish"));
    let read = |p: &PathBuf| std::fs::read_to_string(p).unwrap_or_default();
    assert!(
        status.success(),
        "viewer {args:?}: {status}\n{}",
        read(&err)
    );
    (read(&out), read(&err))
}

fn version(text: &str) -> (u32, u32) {
    text.split_once('.')
        .and_then(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)))
        .unwrap_or_else(|| panic!("`{text}` is not MAJOR.MINOR"))
}

fn load(path: &Path) -> Picture {
    Picture::load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
#[ignore = "needs Xvfb: cargo test --test system -- --ignored"]
fn the_window_gets_a_4_1_core_context_through_glx_and_egl_and_draws_the_headless_picture() {
    let expected = std::env::var("LUEUR_EXPECT_GL").ok().map(|v| version(&v));
    let dir = std::env::temp_dir().join(format!("lueur-window-gl-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");

    let check_gl = |front: &str, stdout: &str| {
        let state: serde_json::Value = serde_json::from_str(stdout)
            .unwrap_or_else(|e| panic!("{front}: --print-state: {e}\n{stdout}"));
        let gl = &state["gl"];
        assert_eq!(gl["profile"], "core", "{front}: {gl}");
        let got = version(gl["version"].as_str().unwrap_or_default());
        match expected {
            Some(want) => assert_eq!(got, want, "{front}: {gl}"),
            None => assert!(got >= (4, 1), "{front}: {gl}"),
        }
        // From OpenGL 3.3 on, GLSL's version is the context's, with a 0.
        assert_eq!(
            gl["glsl"].as_str(),
            Some(format!("{}.{}0", got.0, got.1).as_str()),
            "{front}: {gl}"
        );
    };

    let headless = [
        "--headless",
        "--software",
        "--out",
        "headless.png",
        "--print-state",
    ];
    let (stdout, _) = viewer(&dir, None, &headless);
    check_gl("headless", &stdout);
    let headless = load(&dir.join("headless.png"));
    let (w, h) = (headless.width(), headless.height());
    let drawn = crate::support::drawn_fraction(&headless) * f64::from(w * h);
    assert!(
        drawn > 2000.0,
        "the headless picture has only {drawn} drawn pixels"
    );
    let reference = Expected::all(&headless);

    let x = Xvfb::start("640x480x24");
    for (interface, flag) in [("GLX", None), ("EGL", Some("--egl"))] {
        let mut args = vec!["--frames", "3", "--keys", "f12", "--print-state"];
        args.extend(flag);
        let (stdout, stderr) = viewer(&dir, Some(&x.display), &args);
        assert!(
            stderr.contains(&format!("through {interface}")),
            "{interface}: the log does not say which interface opened the context:\n{stderr}"
        );
        check_gl(interface, &stdout);

        let shot = std::fs::read_dir(&dir)
            .expect("the temporary folder")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .find(|p| {
                p.file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with("lueur-"))
            })
            .unwrap_or_else(|| panic!("{interface}: no screenshot\n{stderr}"));
        let window = load(&shot);
        std::fs::remove_file(&shot).expect("the screenshot can be removed");
        assert_eq!((window.width(), window.height()), (w, h), "{interface}");
        // The same llvmpipe draws both; a window's framebuffer may round a
        // channel one step differently from the headless RGBA8 target.
        let limits = Limits {
            tolerance: TWO_STEPS,
            max_beyond_fraction: 0.0,
            ..Limits::default()
        };
        assert_picture(&format!("window-{interface}"), &window, &reference, &limits);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
