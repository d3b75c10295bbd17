//! Focus in a real window, on a private Xvfb display driven by xdotool:
//! Tab, which a panel uses to move between its widgets, must not leave the
//! shortcuts dead. Xvfb and xdotool must be installed; set
//! LUEUR_SKIP_WINDOW_TEST=1 to skip this test on a machine without them.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use super::{Scratch, viewer_binary};

struct Killed(Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Polls `ready` until it holds; `false` after `timeout`.
fn wait_until(timeout: Duration, mut ready: impl FnMut() -> bool) -> bool {
    let start = Instant::now();
    while !ready() {
        if start.elapsed() > timeout {
            return false;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    true
}

fn xdotool(display: &str, args: &[&str]) -> String {
    let out = Command::new("xdotool")
        .args(args)
        .env("DISPLAY", display)
        .output()
        .expect("xdotool runs");
    String::from_utf8_lossy(&out.stdout).trim().to_string()
}

fn pngs(dir: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "png"))
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn after_tab_the_shortcuts_still_work() {
    if std::env::var_os("LUEUR_SKIP_WINDOW_TEST").is_some() {
        eprintln!("skipped: LUEUR_SKIP_WINDOW_TEST is set");
        return;
    }
    let mut xvfb = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "640x480x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb is installed (apt-get install xvfb), or set LUEUR_SKIP_WINDOW_TEST=1");
    let mut line = String::new();
    let stdout = xvfb.stdout.take().expect("Xvfb's stdout");
    std::io::BufRead::read_line(&mut std::io::BufReader::new(stdout), &mut line)
        .expect("Xvfb reports its display");
    let _xvfb = Killed(xvfb);
    let display = format!(":{}", line.trim());
    assert!(display.len() > 1, "Xvfb did not start");
    // Xvfb names its display a moment before it takes connections.
    let ready = wait_until(Duration::from_secs(30), || {
        Command::new("xdotool")
            .arg("getdisplaygeometry")
            .env("DISPLAY", &display)
            .output()
            .is_ok_and(|o| o.status.success())
    });
    assert!(ready, "Xvfb's display {display} takes no connection");

    let s = Scratch::new("window-focus");
    let viewer = Command::new(viewer_binary())
        .args(["--size", "400x300", "--dt", "0.016"])
        .current_dir(&s.0)
        .env("DISPLAY", &display)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the viewer starts");
    let mut viewer = Killed(viewer);
    let mut window = String::new();
    let opened = wait_until(Duration::from_secs(120), || {
        if let Ok(Some(status)) = viewer.0.try_wait() {
            panic!("the viewer exited before opening its window: {status}");
        }
        window = xdotool(&display, &["search", "--name", "^lueur$"])
            .lines()
            .next()
            .unwrap_or("")
            .to_string();
        !window.is_empty()
    });
    assert!(opened, "the viewer's window did not open");
    xdotool(&display, &["windowfocus", &window]);
    // Over the 3-D view, away from the panel.
    xdotool(&display, &["mousemove", "--window", &window, "390", "290"]);
    std::thread::sleep(Duration::from_millis(500));

    // Tab, then F12: the screenshot is still taken.
    xdotool(&display, &["key", "Tab"]);
    std::thread::sleep(Duration::from_millis(300));
    xdotool(&display, &["key", "F12"]);
    let shot = wait_until(Duration::from_secs(30), || !pngs(&s.0).is_empty());
    assert!(shot, "F12 after Tab took no screenshot");

    // More Tabs, then `q`: the viewer quits.
    for _ in 0..3 {
        xdotool(&display, &["key", "Tab"]);
        std::thread::sleep(Duration::from_millis(200));
    }
    xdotool(&display, &["key", "q"]);
    let mut status = None;
    let quit = wait_until(Duration::from_secs(30), || {
        status = viewer.0.try_wait().expect("wait");
        status.is_some()
    });
    assert!(quit, "`q` after Tab did not quit");
    assert!(
        status.is_some_and(|s| s.success()),
        "exit status {status:?}"
    );
}
