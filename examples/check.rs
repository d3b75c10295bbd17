//! Grades a TP3 shader folder (the eight `*.glsl` files of the course's
//! C++ skeleton) against lueur's reference, requirement by requirement:
//! prints a table of verdicts with the error figures and what differs,
//! and with `--out` writes an HTML report with the expected, actual and
//! difference pictures of every state. Exits 0 only when every
//! requirement passes.
//!
//! ```sh
//! cargo run --release --example check -- path/to/nuanceurs --out report/
//! ```

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use clap::Parser;
use lueur::grade::{GradeOptions, grade};
use lueur_gl::{CourseShaders, DevicePreference, create_headless};

/// Grades a course shader folder against lueur's reference.
#[derive(Parser)]
struct Args {
    /// The folder of course shaders.
    dir: PathBuf,
    /// Folder for the HTML report (index.html and the pictures).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Side of the square pictures, in pixels.
    #[arg(long, default_value_t = GradeOptions::default().size)]
    size: u32,
    /// Prefer Mesa's software rasteriser.
    #[arg(long)]
    software: bool,
}

fn run(args: &Args) -> anyhow::Result<bool> {
    let preference = if args.software {
        DevicePreference::Software
    } else {
        DevicePreference::Hardware
    };
    let ctx = create_headless(preference)?;
    let shaders = CourseShaders::from_dir(&args.dir)?;
    let options = GradeOptions {
        size: args.size.clamp(32, 2048),
        ..GradeOptions::default()
    };
    let report = grade(Arc::clone(&ctx.gl), shaders, &options)?;
    print!("{}", report.table());
    if let Some(out) = &args.out {
        report.write_html(out)?;
        println!("report: {}", out.join("index.html").display());
    }
    Ok(report.passed())
}

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("error")).init();
    match run(&Args::parse()) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("check: error: {e:#}");
            ExitCode::from(2)
        }
    }
}
