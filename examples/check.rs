//! Grades a TP3 shader folder (the eight `*.glsl` files of the course's
//! C++ skeleton) against lueur's reference, requirement by requirement:
//! prints a table of verdicts with the error figures and what differs,
//! and with `--out` writes an HTML report with the expected, actual and
//! difference pictures of every state. Exits 0 only when every
//! requirement passes, 1 when one fails, and 2 when the grader's own
//! inputs are wrong (the folder, `--size`, `--out`): those are checked
//! first, before any OpenGL context is made, and each is one line.
//!
//! ```sh
//! cargo run --release --example check -- path/to/nuanceurs --out report/
//! ```

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::{anyhow, bail};
use clap::Parser;
use lueur::grade::{GradeOptions, SIZES, grade};
use lueur_gl::renderer::course::course_folder_problem;
use lueur_gl::{CourseShaders, DevicePreference, create_headless};

/// Grades a course shader folder against lueur's reference.
#[derive(Parser)]
struct Args {
    /// The folder of course shaders.
    dir: PathBuf,
    /// Folder for the HTML report (index.html and the pictures).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Side of the square pictures, in pixels (32 to 2048).
    #[arg(long, default_value_t = GradeOptions::default().size)]
    size: u32,
    /// Prefer Mesa's software rasteriser.
    #[arg(long)]
    software: bool,
}

/// Refuses `--out` unless it is a folder or can be made one, so that a
/// grade of minutes does not end in a report it cannot write.
fn check_out(out: &Path) -> anyhow::Result<()> {
    let shown = out.display();
    match std::fs::metadata(out) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(_) => bail!("--out {shown}: exists and is not a folder"),
        Err(_) => std::fs::create_dir_all(out)
            .map_err(|e| anyhow!("--out {shown}: the folder cannot be made: {e}")),
    }
}

/// The grader's own inputs, checked before anything is drawn, and the
/// folder's files.
fn inputs(args: &Args) -> anyhow::Result<CourseShaders> {
    if !SIZES.contains(&args.size) {
        bail!(
            "--size {}: the pictures' side is {} to {} pixels",
            args.size,
            SIZES.start(),
            SIZES.end()
        );
    }
    if let Some(problem) = course_folder_problem(&args.dir) {
        bail!("{problem}");
    }
    if let Some(out) = &args.out {
        check_out(out)?;
    }
    Ok(CourseShaders::from_dir(&args.dir)?)
}

fn run(args: &Args, shaders: CourseShaders) -> anyhow::Result<bool> {
    let preference = if args.software {
        DevicePreference::Software
    } else {
        DevicePreference::Hardware
    };
    let ctx = create_headless(preference)?;
    let options = GradeOptions {
        size: args.size,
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
    let args = Args::parse();
    match inputs(&args).and_then(|shaders| run(&args, shaders)) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("check: error: {e:#}");
            ExitCode::from(2)
        }
    }
}
