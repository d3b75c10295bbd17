//! The bench: for each quality knob of lueur, what it costs and how far
//! its picture is from a computed ground truth, measured on the same
//! frames; the budget states of the TP against their budgets, headless and
//! in a window, against their floor (the same geometry and textures with
//! a fragment shader that writes only the texel) without and with 4×
//! multisampling, and what sRGB-correct lighting costs them and changes in
//! their pictures; how the frame cost scales with entities,
//! resolution and lights; and what grading a generated class of 30
//! submissions takes at 1 and 2 processes (the `check` binary beside the
//! bench, one process per submission; 6 to 10 minutes of its own); and how
//! long after a save the viewer's live check (F9's panel) has the verdicts
//! of a view of each part of the TP.
//!
//! Run it (12 to 20 minutes on 2 cores with llvmpipe):
//!     cargo build --release --examples && cargo run --release --example bench -- --out bench/
//! It writes `bench/results.md` (every table), `bench/results.csv` (one
//! line per configuration), `bench/pareto.svg` (cost against error, one
//! panel per knob) and rewrites the section of `docs/measurements.md`
//! between `<!-- bench:start -->` and `<!-- bench:end -->`. `--quick` is a
//! smoke run of a minute without the class (it leaves the page alone), `--frames N` sets the
//! frames timed after warm-up (60), `--no-window` skips the viewer under
//! Xvfb, `--no-profile` the `perf` samples of the budget states, `--only
//! budgets,density` runs some sections and `--shaders DIR` measures another
//! shader folder (both leave the page alone). The window numbers come
//! from `target/release/examples/viewer` and the class's from
//! `target/release/examples/check`, which `cargo build --release
//! --examples` builds. The pure functions are tested by `cargo test
//! --example bench`.
//!
//! `plan` says what each section sweeps, `sections/` measures (one module
//! per section), `measure` times frames and compares pictures, and
//! `report/` turns the rows into the tables, the CSV, the plot and the
//! measurements page's section.
//!
//! Cost is the wall clock of whole frames up to `glFinish` (GPU timer
//! queries are added when the driver is a real GPU; llvmpipe's mean
//! nothing), with the CPU time of the systems, the extraction and the
//! upload timed separately. Error is in linear RGB over the covered
//! pixels: RMSE, 99th percentile and maximum of the channel error.

mod context;
mod measure;
mod plan;
mod profile;
mod report;
mod row;
mod sections;
mod terrain;

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context as _, bail};
use clap::Parser;
use indicatif::{ProgressBar, ProgressStyle};
use lueur::app::{App, AppOptions};
use lueur_core::ShaderMode;
use lueur_gl::{DevicePreference, shader_mode_for_driver};

use context::Bench;
use plan::Plan;
use sections::Part;

/// The bench's options.
#[derive(Debug, Parser)]
#[command(
    name = "bench",
    about = "Cost and error of lueur's quality knobs, and its budgets"
)]
pub struct Cli {
    /// Folder for results.md, results.csv and pareto.svg.
    #[arg(long, default_value = "bench")]
    pub out: PathBuf,
    /// A fast smoke run: few frames, short sweeps, measurements page untouched.
    #[arg(long)]
    pub quick: bool,
    /// Frames timed per configuration, after the warm-up.
    #[arg(long, default_value_t = 60)]
    pub frames: usize,
    /// Skip the window measurements (the viewer under Xvfb).
    #[arg(long)]
    pub no_window: bool,
    /// Skip sampling the budget states with `perf`.
    #[arg(long)]
    pub no_profile: bool,
    /// Leave the measurements page (`docs/measurements.md`) alone.
    #[arg(long)]
    pub no_readme: bool,
    /// Use Mesa's software rasteriser even where a GPU exists.
    #[arg(long)]
    pub software: bool,
    /// Shader folder to measure instead of the source tree's `shaders/`.
    #[arg(long)]
    pub shaders: Option<PathBuf>,
    /// Run only these sections (comma-separated); the measurements page is left alone.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub only: Vec<Part>,
}

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<()> {
    let started = Instant::now();
    std::fs::create_dir_all(&cli.out)
        .with_context(|| format!("cannot create {}", cli.out.display()))?;
    let pref = if cli.software {
        DevicePreference::Software
    } else {
        DevicePreference::Hardware
    };
    let load_before = report::load_average();
    let cpu_at_start = report::CpuTicks::now();
    let ctx =
        lueur_gl::create_headless(pref).context("headless OpenGL 4.1 (or newer) core context")?;
    let mut options = AppOptions::default();
    if let Some(dir) = &cli.shaders {
        if !dir.is_dir() {
            bail!("--shaders {}: no such folder", dir.display());
        }
        options.shader_dir = Some(dir.clone());
    }
    let app = App::new(Arc::clone(&ctx.gl), &options)?;
    let plan = Plan::new(&cli);
    let progress = ProgressBar::new(plan.total());
    progress.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:32}] {pos}/{len} (eta {eta}) {wide_msg}",
        )
        .map_err(|e| anyhow::anyhow!("progress template: {e}"))?
        .progress_chars("=> "),
    );
    let mut b = Bench {
        ctx,
        app,
        options,
        plan,
        progress,
        rows: Vec::new(),
        dense: Vec::new(),
        notes: Vec::new(),
    };
    b.say(format!(
        "bench: {} ({}), {} frames after {} of warm-up per configuration",
        b.ctx.driver.renderer, b.ctx.driver.version, b.plan.runs.frames, b.plan.runs.warmup
    ));
    for &part in Part::all() {
        if b.plan.runs(part) {
            part.run(&mut b)?;
        }
    }
    b.progress.finish_and_clear();

    let machine = report::Machine::probe(
        &b.ctx.driver,
        b.plan.runs,
        started.elapsed(),
        load_before,
        cpu_at_start,
    );
    let summary = report::Report {
        machine: &machine,
        rows: &b.rows,
        notes: &b.notes,
        quick: cli.quick,
        specialised_default: shader_mode_for_driver(&b.ctx.driver) == ShaderMode::Specialized,
    };
    let md = summary.markdown();
    let written = [
        ("results.md", md.clone()),
        ("results.csv", report::csv(&b.rows)?),
    ];
    for (name, text) in written {
        let path = cli.out.join(name);
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    }
    let svg = cli.out.join("pareto.svg");
    report::pareto(&svg, &b.rows)?;
    if !cli.quick && !cli.no_readme && cli.only.is_empty() && cli.shaders.is_none() {
        let page = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/measurements.md");
        report::update_readme(&page, &summary.readme_section(&cli.out))?;
        println!("bench: measurements section rewritten ({})", page.display());
    }
    println!("{}", summary.budget_lines());
    println!(
        "bench: wrote {}/results.md, results.csv, pareto.svg in {:.0} s",
        cli.out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
