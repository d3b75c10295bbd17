//! The hostile suite: inputs a careless or hostile user gives the viewer
//! (device files and FIFOs where files are expected, files too big to
//! read, non-finite and overflowing numbers, mirrored and degenerate
//! transforms, empty scenes, pictures at grazing incidence, shortcuts
//! after the panel took the keyboard). Each case runs the viewer binary as
//! a user does, under a deadline, so a hang fails instead of blocking the
//! run, and checks the message, the exit status, the picture or the state.
//!
//! `files` covers what is read, `cli` the flags and key scripts, `pictures`
//! what is drawn, `window` the real window (Xvfb, xdotool), and `limits`
//! that the limits page (`docs/limits.md`) states each limit the code
//! enforces.

mod cli;
mod files;
mod limits;
mod pictures;
mod window;

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

use crate::viewer_cli::viewer_binary;

/// Longest a case may run: far above what any of them needs, so only a
/// hang (a FIFO read, a run of 10¹³ steps) reaches it.
const DEADLINE: Duration = Duration::from_secs(90);

/// What one run of the viewer gave.
pub struct Run {
    /// Its exit status.
    pub status: ExitStatus,
    /// Standard output (`--print-state`).
    pub stdout: String,
    /// Standard error (messages).
    pub stderr: String,
}

impl Run {
    /// The state it printed, after checking it succeeded.
    pub fn state(&self) -> serde_json::Value {
        assert!(self.status.success(), "the viewer failed: {}", self.stderr);
        serde_json::from_str(&self.stdout).expect("--print-state prints JSON")
    }

    /// Asserts a failure whose message is one short line containing every
    /// one of `needles`, and no panic.
    pub fn assert_refused(&self, needles: &[&str]) {
        assert!(
            !self.status.success(),
            "should have failed: {}",
            self.stderr
        );
        self.assert_says(needles);
        assert!(
            self.stderr.trim().lines().count() <= 2,
            "not a short message: {}",
            self.stderr
        );
    }

    /// Asserts that stderr holds every one of `needles` and no panic.
    pub fn assert_says(&self, needles: &[&str]) {
        assert!(!self.stderr.contains("panicked"), "{}", self.stderr);
        for n in needles {
            assert!(
                self.stderr.contains(n),
                "`{n}` missing from: {}",
                self.stderr
            );
        }
    }
}

/// Runs the viewer in `dir` with `args`, its standard input a pipe that
/// is never written (so `/dev/stdin` is a pipe, not a file), killing it
/// and failing the test if it outlives [`DEADLINE`].
pub fn viewer_in(dir: &Path, args: &[&str]) -> Run {
    let out_path = dir.join(".stdout");
    let err_path = dir.join(".stderr");
    let start = Instant::now();
    let mut child = Command::new(viewer_binary())
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(File::create(&out_path).expect("a stdout file"))
        .stderr(File::create(&err_path).expect("a stderr file"))
        .spawn()
        .expect("the viewer starts");
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait for the viewer") {
            break s;
        }
        if start.elapsed() > DEADLINE {
            let _ = child.kill();
            let _ = child.wait();
            panic!("the viewer hung: {args:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let read = |p: &Path| std::fs::read_to_string(p).unwrap_or_default();
    Run {
        status,
        stdout: read(&out_path),
        stderr: read(&err_path),
    }
}

/// A folder of its own for one case, removed when dropped.
pub struct Scratch(pub PathBuf);

impl Scratch {
    /// A new empty folder named after `tag`.
    pub fn new(tag: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("lueur-hostile-{}-{tag}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a scratch folder");
        Self(dir)
    }

    /// `name` in the folder.
    pub fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }

    /// Writes `text` to `name` and returns its path.
    pub fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.path(name);
        std::fs::write(&p, text).expect("a scratch file");
        p
    }

    /// A FIFO called `name` (nothing ever writes to it).
    pub fn fifo(&self, name: &str) -> PathBuf {
        let p = self.path(name);
        let ok = Command::new("mkfifo")
            .arg(&p)
            .status()
            .is_ok_and(|s| s.success());
        assert!(ok, "mkfifo {}", p.display());
        p
    }

    /// A sparse file of `bytes` bytes called `name`: it takes no disk space.
    pub fn sparse(&self, name: &str, bytes: u64) -> PathBuf {
        let p = self.path(name);
        File::create(&p)
            .and_then(|f| f.set_len(bytes))
            .expect("a sparse file");
        p
    }

    /// Runs the viewer in this folder.
    pub fn viewer(&self, args: &[&str]) -> Run {
        viewer_in(&self.0, args)
    }

    /// Runs the viewer headless in this folder at `size` with `args`,
    /// writing `name`.png, and returns the run and the picture.
    pub fn picture(&self, name: &str, size: &str, args: &[&str]) -> (Run, image::RgbaImage) {
        let png = format!("{name}.png");
        let mut all = vec!["--headless", "--size", size, "--out", &png];
        all.extend_from_slice(args);
        let run = self.viewer(&all);
        assert!(run.status.success(), "{name}: {}", run.stderr);
        let img = image::open(self.path(&png))
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .to_rgba8();
        (run, img)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The course's background grey, 0.2 in 8 bits.
pub const BACKGROUND: u8 = 51;

/// Whether a pixel is the background.
pub fn is_background(p: &image::Rgba<u8>) -> bool {
    p.0[..3].iter().all(|&c| c.abs_diff(BACKGROUND) <= 1)
}
