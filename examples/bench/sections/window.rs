//! The budget states in the viewer's window under Xvfb.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::Context as _;
use lueur::stats::FrameStats;

use crate::context::Bench;
use crate::plan::{SIZE, budget_states};
use crate::row::Section;

/// The viewer in a 900×600 window under Xvfb, vsync off: the median
/// interval between frames, which includes the swap.
pub fn window(b: &mut Bench) -> anyhow::Result<()> {
    let states = budget_states();
    let Some(viewer) = viewer_binary() else {
        b.notes.push(
            "Window numbers skipped: no viewer binary next to the bench \
             (build it with `cargo build --release --examples`)."
                .into(),
        );
        b.progress.inc(states.len() as u64);
        return Ok(());
    };
    if !xvfb_available() {
        b.notes.push(
            "Window numbers skipped: `xvfb-run` is not installed (apt-get install xvfb).".into(),
        );
        b.progress.inc(states.len() as u64);
        return Ok(());
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let sources = newest_source(&root.join("src"))
        .max(newest_source(&root.join("crates")))
        .max(newest_source(&root.join("examples").join("viewer.rs")));
    let built = viewer.metadata().and_then(|m| m.modified()).ok();
    if let (Some(src), Some(built)) = (sources, built) {
        if src > built {
            b.notes.push(
                "The viewer binary is older than the sources: rebuild it with \
                 `cargo build --release --examples` before trusting the window column."
                    .into(),
            );
        }
    }
    let frames = b.plan.runs.warmup + b.plan.runs.frames + 1;
    let run_viewer = |keys: &str, hud: bool| {
        let args: &[&str] = if hud { &[] } else { &["--no-hud"] };
        run_in_window(&viewer, keys, args, frames)
    };
    for state in &states {
        // The TP's picture alone (the panel is lueur's, not the TP's),
        // then with the panel, as the viewer starts.
        let bare = run_viewer(&state.keys, false)?;
        let hud = run_viewer(&state.keys, true)?;
        match &bare {
            Ok(t) => {
                let verdict = if t.median_ms <= state.budget_ms {
                    "ok"
                } else {
                    "over"
                };
                b.say(format!(
                    "{:<34} budget {:>5.1} ms   window   {:>6.2} ms  {verdict}",
                    state.name, state.budget_ms, t.median_ms
                ));
            }
            Err(e) => b.notes.push(format!(
                "Window run of `{}` gave no statistics: {e}",
                state.name
            )),
        }
        if let Some(r) = b
            .rows
            .iter_mut()
            .find(|r| r.section == Some(Section::Budget) && r.scene == state.name)
        {
            r.window = bare.ok();
            r.window_hud = hud.ok();
        }
        b.tick(state.name);
    }
    Ok(())
}

/// The viewer next to the bench's binary (`cargo build --release
/// --examples` builds both), if it is there.
pub fn viewer_binary() -> Option<PathBuf> {
    std::env::current_exe()
        .ok()
        .and_then(|p| p.parent().map(|d| d.join("viewer")))
        .filter(|p| p.is_file())
}

/// Whether `xvfb-run` can be started.
pub fn xvfb_available() -> bool {
    Command::new("xvfb-run").arg("--help").output().is_ok()
}

/// The viewer in a 900×600 window on a fresh Xvfb display, vsync off,
/// `keys` typed, with `args` added, for `frames` frames: its interval
/// statistics, or why it printed none.
pub fn run_in_window(
    viewer: &Path,
    keys: &str,
    args: &[&str],
    frames: usize,
) -> anyhow::Result<Result<FrameStats, String>> {
    let (w, h) = SIZE;
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x1024x24"])
        .arg(viewer)
        .args(["--keys", keys, "--no-vsync", "--stats", "--print-state"])
        .args([
            "--frames",
            &frames.to_string(),
            "--size",
            &format!("{w}x{h}"),
        ])
        .args(args)
        .output()
        .with_context(|| format!("cannot run {}", viewer.display()))?;
    Ok(viewer_stats(
        &out.stdout,
        &String::from_utf8_lossy(&out.stderr),
    ))
}

/// The newest modification time of the Rust files under `path`, tests
/// and benches left out (the viewer is not built from them).
fn newest_source(path: &std::path::Path) -> Option<std::time::SystemTime> {
    let meta = std::fs::metadata(path).ok()?;
    if meta.is_file() {
        let rust = path.extension().is_some_and(|e| e == "rs");
        return rust.then(|| meta.modified().ok()).flatten();
    }
    std::fs::read_dir(path)
        .ok()?
        .filter_map(|e| e.ok())
        .filter(|e| {
            !["target", "tests", "benches", "fuzz"].contains(&&*e.file_name().to_string_lossy())
        })
        .filter_map(|e| newest_source(&e.path()))
        .max()
}

/// The frame times of the viewer's state report (`--print-state`'s
/// `frame_times`), or why there are none (its stderr's last line).
fn viewer_stats(stdout: &[u8], stderr: &str) -> Result<FrameStats, String> {
    let why = || stderr.lines().last().unwrap_or("no output").to_string();
    let state: serde_json::Value = serde_json::from_slice(stdout).map_err(|_| why())?;
    match state.get("frame_times") {
        Some(times) => serde_json::from_value(times.clone()).map_err(|e| e.to_string()),
        None => Err(why()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viewer_statistics_are_read_from_the_state_report() {
        let printed = FrameStats::of(&[0.012, 0.013, 0.026]).unwrap();
        let state = serde_json::json!({ "driver": "llvmpipe", "frame_times": printed });
        let t = viewer_stats(state.to_string().as_bytes(), "").unwrap();
        assert_eq!(t, printed);
        assert_eq!(
            viewer_stats(b"", "a\nviewer: error: no display\n"),
            Err("viewer: error: no display".to_string())
        );
        assert_eq!(
            viewer_stats(b"{\"driver\": \"x\"}", "viewer: only a warning"),
            Err("viewer: only a warning".to_string())
        );
    }
}
