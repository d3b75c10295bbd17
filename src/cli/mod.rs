//! The viewer's command line and its two front doors: a window, or
//! headless (an EGL context with no window) that applies `--keys`, steps
//! `--frames` frames of `--dt` seconds, writes `--out` and prints
//! `--print-state`. Every user mistake is a one-line error, not a panic.
//!
//! `args` holds the flags and what they turn into, `screenshot` the PNG
//! files, `headless` and `windowed` the two runs; the key scripts are
//! `crate::script`, shared with the browser's front door.

mod args;
mod headless;
mod screenshot;
mod windowed;

use anyhow::bail;
use clap::Parser;

use crate::script::parse_script;
pub use args::{Cli, ShaderModeArg, TerrainMeshArg, key_table_markdown};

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
    let script = parse_script(&cli.keys)?;
    if let Some(dt) = cli.dt {
        if !dt.is_finite() || dt < 0.0 {
            bail!("--dt {dt}: expected a number of seconds ≥ 0");
        }
    }
    let options = args::app_options(&cli)?;
    if cli.headless {
        headless::run_headless(&cli, &options, script)
    } else {
        windowed::run_windowed(&cli, &options, script)
    }
}

fn print_messages(app: &App) {
    for m in &app.messages {
        eprintln!("viewer: warning: {m}");
    }
}
