//! What the real-window tests share: a private Xvfb display, xdotool on
//! it, the viewer started in a window there, and polling with a timeout.
//! The tests that use it need Xvfb and xdotool and are `#[ignore]`d, so a
//! plain `cargo test` reports them ignored and `-- --ignored` runs them.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::viewer_cli::viewer_binary;

/// A child process killed and reaped when dropped, so a failing test
/// leaves no server or viewer behind.
pub struct Killed(pub Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// An Xvfb server on a display it picked itself.
pub struct Xvfb {
    _server: Killed,
    /// The display's name, `:N`.
    pub display: String,
}

impl Xvfb {
    /// Starts a server with one screen of `screen` (`WxHxDEPTH`) and waits
    /// until it takes connections.
    pub fn start(screen: &str) -> Self {
        let mut child = Command::new("Xvfb")
            .args(["-displayfd", "1", "-screen", "0", screen])
            // No reset when the last client leaves: the viewer connecting
            // just after an xdotool call left would find no server.
            .args(["-noreset", "-nolisten", "tcp"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb is installed (apt-get install xvfb)");
        let stdout = child.stdout.take().expect("Xvfb's stdout");
        let mut line = String::new();
        std::io::BufRead::read_line(&mut std::io::BufReader::new(stdout), &mut line)
            .expect("Xvfb reports its display");
        let server = Killed(child);
        assert!(!line.trim().is_empty(), "Xvfb did not start");
        let display = format!(":{}", line.trim());
        // Xvfb names its display a moment before it takes connections.
        let ready = wait_until(Duration::from_secs(30), || {
            Command::new("xdotool")
                .arg("getdisplaygeometry")
                .env("DISPLAY", &display)
                .output()
                .is_ok_and(|o| o.status.success())
        });
        assert!(ready, "Xvfb's display {display} takes no connection");
        Self {
            _server: server,
            display,
        }
    }

    /// Runs xdotool on this display; returns its trimmed output.
    pub fn xdotool(&self, args: &[&str]) -> String {
        let out = Command::new("xdotool")
            .args(args)
            .env("DISPLAY", &self.display)
            .output()
            .expect("xdotool runs (apt-get install xdotool)");
        String::from_utf8_lossy(&out.stdout).trim().to_string()
    }

    /// Starts the viewer in a window on this display, in `dir`, waits for
    /// its window, focuses it and puts the pointer over the 3-D view at
    /// `pointer` (window pixels); returns the viewer and the window's id.
    pub fn open_viewer(&self, dir: &Path, args: &[&str], pointer: (u32, u32)) -> (Killed, String) {
        self.open_viewer_logged(dir, args, pointer, Stdio::null())
    }

    /// [`Self::open_viewer`] with the viewer's standard error going to
    /// `stderr` (a file the test reads while the viewer runs).
    pub fn open_viewer_logged(
        &self,
        dir: &Path,
        args: &[&str],
        pointer: (u32, u32),
        stderr: Stdio,
    ) -> (Killed, String) {
        let mut viewer = Command::new(viewer_binary());
        viewer.args(args).current_dir(dir).stderr(stderr);
        self.open_window(viewer, pointer)
    }

    /// [`Self::open_viewer`] for a viewer started by `command` (the
    /// Windows build under Wine, say), given this display.
    pub fn open_window(&self, mut command: Command, pointer: (u32, u32)) -> (Killed, String) {
        let viewer = command
            .env("DISPLAY", &self.display)
            .stdout(Stdio::null())
            .spawn()
            .expect("the viewer starts");
        let mut viewer = Killed(viewer);
        let mut window = String::new();
        let opened = wait_until(Duration::from_secs(120), || {
            if let Ok(Some(status)) = viewer.0.try_wait() {
                panic!("the viewer exited before opening its window: {status}");
            }
            window = self
                .xdotool(&["search", "--name", "^lueur$"])
                .lines()
                .next()
                .unwrap_or("")
                .to_string();
            !window.is_empty()
        });
        assert!(opened, "the viewer's window did not open");
        self.xdotool(&["windowfocus", &window]);
        let (x, y) = (pointer.0.to_string(), pointer.1.to_string());
        self.xdotool(&["mousemove", "--window", &window, &x, &y]);
        (viewer, window)
    }
}

/// Polls `ready` every 50 ms until it holds; `false` after `timeout`.
pub fn wait_until(timeout: Duration, mut ready: impl FnMut() -> bool) -> bool {
    let start = Instant::now();
    while !ready() {
        if start.elapsed() > timeout {
            return false;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    true
}

/// Waits for `child` to exit; `None` after `timeout`.
pub fn wait_exit(child: &mut Killed, timeout: Duration) -> Option<std::process::ExitStatus> {
    let mut status = None;
    wait_until(timeout, || {
        status = child.0.try_wait().expect("wait");
        status.is_some()
    });
    status
}

/// The PNG files in `dir`, sorted by name.
pub fn pngs(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "png"))
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}
