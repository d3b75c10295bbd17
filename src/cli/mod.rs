//! The viewer's command line and its two front doors: a window, or
//! headless (an EGL context with no window) that applies `--keys`, steps
//! `--frames` frames of `--dt` seconds, writes `--out` and prints
//! `--print-state`. Every user mistake is a one-line error, not a panic.
//!
//! `args` holds the flags and what they turn into, `screenshot` the PNG
//! files, `headless` and `windowed` the two runs, `watchdog` the
//! headless run's time limit; the key scripts are
//! `crate::script`, shared with the browser's front door.

mod args;
mod headless;
mod screenshot;
mod watchdog;
mod windowed;

use anyhow::bail;
use clap::Parser;

pub use crate::script::MAX_STEPS;
use crate::script::{DEFAULT_DT_SECS, Terms, parse_script, script_steps, secs};
pub use args::{Cli, ShaderModeArg, TerrainMeshArg, key_table_markdown};
use lueur_core::time::MAX_STEP_SECS;
pub use watchdog::{DEFAULT_TIME_LIMIT_SECS, TIME_LIMIT_EXIT_CODE};

use crate::app::App;

/// The viewer's `main`: parses the command line, runs, and turns an error
/// into a one-line message and a failure status. The example scenes pass
/// their scene file (in `assets/scenes/`), used unless the command line
/// names a scene or a model.
pub fn main(default_scene: Option<&str>) -> std::process::ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let mut cli = Cli::parse();
    if let Some(file) = default_scene {
        if cli.scene.is_none() && cli.obj.is_none() {
            cli.scene = Some(
                crate::assets::default_assets_dir()
                    .join("scenes")
                    .join(file),
            );
        }
    }
    match run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("viewer: error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// Runs the viewer with these arguments.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    if cli.help_keys {
        print!("{}", key_table_markdown());
        return Ok(());
    }
    if let Some(dt) = cli.dt {
        if !dt.is_finite() || dt < 0.0 {
            bail!("--dt {dt}: expected a number of seconds ≥ 0");
        }
        if dt > MAX_STEP_SECS {
            bail!(
                "--dt {}: at most {} s per step",
                secs(dt),
                secs(MAX_STEP_SECS)
            );
        }
    }
    let dt = cli.dt.unwrap_or(DEFAULT_DT_SECS);
    let script = parse_script(&cli.keys, dt, &Terms::CLI)?;
    let frames = u64::from(cli.frames.unwrap_or(0));
    if frames > MAX_STEPS {
        bail!("--frames {frames}: at most {MAX_STEPS} frames are run");
    }
    let total = script_steps(&script, dt) + frames;
    if total > MAX_STEPS {
        bail!(
            "--keys and --frames: {total} steps of --dt {} in all; at most {MAX_STEPS} are run: pass a larger --dt or fewer --frames",
            secs(dt)
        );
    }
    if cli.headless {
        screenshot::check_output(&cli.out_path())?;
        cli.time_limit()?;
    } else if let Some(out) = &cli.out {
        // In a window, `--out` writes the last frame's view at the end.
        screenshot::check_output(out)?;
    }
    let options = args::app_options(&cli)?;
    if cli.headless {
        headless::run_headless(&cli, &options, script)
    } else {
        windowed::run_windowed(&cli, &options, script)
    }
}

/// Prints what loading had to say, once each: every message names its
/// file and what was done about it.
fn print_messages(app: &App) {
    for m in &app.messages {
        eprintln!("viewer: {m}");
    }
}
