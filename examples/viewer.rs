//! The lueur viewer: the TP scene (a model lit by three coloured lights)
//! with every command of Appendix A.
//!
//! Run it in a window:
//!     cargo run --release --example viewer
//! or without one, writing a PNG and the state:
//!     cargo run --release --example viewer -- --headless --keys "m m p r" --out shot.png --print-state
//! `--help` lists the options and `--help-keys` the keys.

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let cli = lueur::cli::Cli::parse();
    match lueur::cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("viewer: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
