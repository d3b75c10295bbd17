//! The budget states in the viewer's window under Xvfb.

use std::path::PathBuf;
use std::process::Command;

use anyhow::Context as _;

use crate::context::Bench;
use crate::plan::{SIZE, budget_states};
use crate::row::{Section, WindowTime};

/// The viewer in a 900×600 window under Xvfb, vsync off: the median
/// interval between frames, which includes the swap.
pub fn window(b: &mut Bench) -> anyhow::Result<()> {
    let states = budget_states();
    let viewer = std::env::current_exe()
        .ok()
        .and_then(|p| p.parent().map(|d| d.join("viewer")))
        .filter(|p| p.is_file());
    let Some(viewer) = viewer else {
        b.notes.push(
            "Window numbers skipped: no viewer binary next to the bench \
             (build it with `cargo build --release --examples`)."
                .into(),
        );
        b.progress.inc(states.len() as u64);
        return Ok(());
    };
    if Command::new("xvfb-run").arg("--help").output().is_err() {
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
    let (w, h) = SIZE;
    let run_viewer = |keys: &str, hud: bool| -> anyhow::Result<Result<WindowTime, String>> {
        let mut cmd = Command::new("xvfb-run");
        cmd.args(["-a", "-s", "-screen 0 1280x1024x24"])
            .arg(&viewer)
            .args(["--keys", keys, "--no-vsync", "--stats"])
            .args([
                "--frames",
                &frames.to_string(),
                "--size",
                &format!("{w}x{h}"),
            ]);
        if !hud {
            cmd.arg("--no-hud");
        }
        let out = cmd
            .output()
            .with_context(|| format!("cannot run {}", viewer.display()))?;
        let stderr = String::from_utf8_lossy(&out.stderr);
        Ok(parse_viewer_stats(&stderr)
            .ok_or_else(|| stderr.lines().last().unwrap_or("no output").to_string()))
    };
    for state in &states {
        // The TP's picture alone (the panel is lueur's, not the TP's),
        // then with the panel, as the viewer starts.
        let bare = run_viewer(&state.keys, false)?;
        let hud = run_viewer(&state.keys, true)?;
        match &bare {
            Ok(t) => {
                let verdict = if t.median <= state.budget_ms {
                    "ok"
                } else {
                    "over"
                };
                b.say(format!(
                    "{:<34} budget {:>5.1} ms   window   {:>6.2} ms  {verdict}",
                    state.name, state.budget_ms, t.median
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

/// Reads `frames: N  median: X ms  p95: Y ms …` from the viewer's stderr.
fn parse_viewer_stats(text: &str) -> Option<WindowTime> {
    let line = text.lines().rev().find(|l| l.contains("median:"))?;
    let field = |name: &str| -> Option<f64> {
        let rest = &line[line.find(name)? + name.len()..];
        rest.split_whitespace().next()?.parse().ok()
    };
    Some(WindowTime {
        frames: field("frames:")? as usize,
        median: field("median:")?,
        p95: field("p95:")?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viewer_statistics_parse() {
        let t = parse_viewer_stats(
            "warning: x\nframes: 69  median: 12.964 ms  p95: 25.869 ms  max: 43.888 ms\n",
        )
        .unwrap();
        assert_eq!(t.frames, 69);
        assert!((t.median - 12.964).abs() < 1e-9 && (t.p95 - 25.869).abs() < 1e-9);
        assert!(parse_viewer_stats("viewer: error: no display").is_none());
    }
}
