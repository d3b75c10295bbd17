//! Grades a TP3 shader folder (the eight `*.glsl` files of the course's
//! C++ skeleton) against lueur's reference, requirement by requirement:
//! prints a table of verdicts with the error figures and what differs,
//! and with `--out` writes an HTML report with the expected, actual and
//! difference pictures of every state. Exits 0 only when every
//! requirement passes, 1 when one fails, and 2 when the grader's own
//! inputs are wrong (the folder, `--size`, `--out`): those are checked
//! first, before any OpenGL context is made, and each is one line.
//! `--summary FILE` writes the grade as JSON as it goes (its stage, the
//! programs built, then the summary).
//!
//! With `--class SUBMISSIONS --out REPORT`, grades a whole class (a
//! folder or a zip of one entry per student), each submission in a
//! process of its own (this program, with `--summary`) under
//! `--time-limit` and `--memory-limit`, `--jobs` at a time, into
//! `REPORT/grades.csv`, `REPORT/index.html` and a report per student;
//! exits 0 once the class is graded, whatever its grades.
//!
//! ```sh
//! cargo run --release --example check -- path/to/nuanceurs --out report/
//! cargo run --release --example check -- --class submissions.zip --out class/
//! ```

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

use anyhow::{anyhow, bail};
use clap::Parser;
use indicatif::{ProgressBar, ProgressStyle};
use lueur::app::{App, AppOptions};
use lueur::class::record::{Built, GradeRecord, Stage};
use lueur::class::{
    ClassOptions, ClassRun, DEFAULT_MEMORY_LIMIT_MIB, DEFAULT_TIME_LIMIT_SECS, Event, Grader,
    RunLimits, grade_class,
};
use lueur::grade::summary::Summary;
use lueur::grade::{GradeOptions, SIZES, grade};
use lueur_gl::renderer::course::course_folder_problem;
use lueur_gl::{CourseProgram, CourseShaders, DevicePreference, create_headless};

/// Grades a course shader folder, or a whole class, against lueur's
/// reference.
#[derive(Parser)]
struct Args {
    /// The folder of course shaders (not with --class).
    #[arg(required_unless_present = "class", conflicts_with = "class")]
    dir: Option<PathBuf>,
    /// Folder for the HTML report (index.html and the pictures); with
    /// --class, for the class's report.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Side of the square pictures, in pixels (32 to 2048).
    #[arg(long, default_value_t = GradeOptions::default().size)]
    size: u32,
    /// Prefer Mesa's software rasteriser.
    #[arg(long)]
    software: bool,
    /// Write the grade to this JSON file as it goes: its stage, the
    /// programs built, then the summary.
    #[arg(long, value_name = "FILE")]
    summary: Option<PathBuf>,
    /// Grade a class: a folder or a .zip with one entry (a folder or a
    /// zip) per student, into --out.
    #[arg(long, value_name = "SUBMISSIONS", requires = "out")]
    class: Option<PathBuf>,
    /// With --class: submissions graded at a time [default: the
    /// machine's cores].
    #[arg(long)]
    jobs: Option<usize>,
    /// With --class: the seconds one submission's grade may take.
    #[arg(long, value_name = "SECS", default_value_t = DEFAULT_TIME_LIMIT_SECS)]
    time_limit: u64,
    /// With --class: the memory one submission's grade may use, MiB.
    #[arg(long, value_name = "MIB", default_value_t = DEFAULT_MEMORY_LIMIT_MIB)]
    memory_limit: u64,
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

fn check_size(size: u32) -> anyhow::Result<()> {
    if !SIZES.contains(&size) {
        bail!(
            "--size {size}: the pictures' side is {} to {} pixels",
            SIZES.start(),
            SIZES.end()
        );
    }
    Ok(())
}

/// The grader's own inputs, checked before anything is drawn, and the
/// folder's files.
fn inputs(args: &Args, dir: &Path) -> anyhow::Result<CourseShaders> {
    check_size(args.size)?;
    if let Some(problem) = course_folder_problem(dir) {
        bail!("{problem}");
    }
    if let Some(out) = &args.out {
        check_out(out)?;
    }
    Ok(CourseShaders::from_dir(dir)?)
}

/// Builds each program once before the grade, telling `record` which
/// one it is at, so that a grade stopped by the class grader's limits
/// says which program the driver was on and which built before.
fn build_first(
    gl: &Arc<glow::Context>,
    shaders: &CourseShaders,
    record: &mut GradeRecord,
    path: &Path,
) -> anyhow::Result<()> {
    let mut app = App::new(Arc::clone(gl), &AppOptions::default())?;
    app.set_course_shaders(Some(shaders.clone()))?;
    for p in CourseProgram::ALL {
        record.stage = Stage::Building(p.label().into());
        record.write(path).map_err(anyhow::Error::msg)?;
        let problem = app.renderer.build_course_program(p).err().map(|e| {
            let text = e.to_string();
            text.lines().next().unwrap_or_default().to_string()
        });
        record.built.push(Built {
            program: p.label().into(),
            problem,
        });
    }
    Ok(())
}

fn run(args: &Args, shaders: CourseShaders) -> anyhow::Result<bool> {
    let preference = if args.software {
        DevicePreference::Software
    } else {
        DevicePreference::Hardware
    };
    let mut record = GradeRecord::default();
    if let Some(path) = &args.summary {
        record.write(path).map_err(anyhow::Error::msg)?;
    }
    let ctx = create_headless(preference)?;
    if let Some(path) = &args.summary {
        build_first(&ctx.gl, &shaders, &mut record, path)?;
        record.stage = Stage::Grading;
        record.write(path).map_err(anyhow::Error::msg)?;
    }
    let options = GradeOptions {
        size: args.size,
        ..GradeOptions::default()
    };
    let report = grade(Arc::clone(&ctx.gl), shaders, &options)?;
    print!("{}", report.table());
    if let Some(path) = &args.summary {
        record.stage = Stage::Writing;
        record.summary = Some(Summary::of(&report));
        record.write(path).map_err(anyhow::Error::msg)?;
    }
    if let Some(out) = &args.out {
        report.write_html(out)?;
        println!("report: {}", out.join("index.html").display());
    }
    if let Some(path) = &args.summary {
        record.stage = Stage::Done;
        record.write(path).map_err(anyhow::Error::msg)?;
    }
    Ok(report.passed())
}

/// The class's options from the command line, checked.
fn class_options(args: &Args, submissions: &Path) -> anyhow::Result<ClassOptions> {
    check_size(args.size)?;
    let Some(out) = &args.out else {
        bail!("--class needs --out: the folder of the class's report");
    };
    check_out(out)?;
    if !submissions.exists() {
        bail!("--class {}: no such folder or zip", submissions.display());
    }
    let jobs = match args.jobs {
        Some(0) => bail!("--jobs 0: at least one submission is graded at a time"),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    if args.time_limit == 0 {
        bail!("--time-limit 0: a grade needs at least a second");
    }
    if args.memory_limit < 16 {
        bail!(
            "--memory-limit {}: a grade needs at least 16 MiB",
            args.memory_limit
        );
    }
    let program = std::env::current_exe()
        .map_err(|e| anyhow!("the grader's own program cannot be found: {e}"))?;
    let mut child_args = vec!["--size".to_string(), args.size.to_string()];
    if args.software {
        child_args.push("--software".into());
    }
    Ok(ClassOptions {
        submissions: submissions.to_path_buf(),
        out: out.clone(),
        jobs,
        limits: RunLimits {
            time: Duration::from_secs(args.time_limit),
            memory_bytes: args.memory_limit << 20,
        },
        grader: Grader {
            program,
            args: child_args,
            env: Vec::new(),
        },
    })
}

/// What the class run did, in one line.
fn told(run: &ClassRun, out: &Path) -> String {
    let now = run.students.iter().filter(|s| s.run.is_some()).count();
    let reused = run.students.iter().filter(|s| s.reused).count();
    let none = run.students.len() - now - reused;
    format!(
        "class: {} submissions: {now} graded this run, {reused} unchanged since the last run \
         (not graded again), {none} without shaders to grade; {} and {} ({:.1} s)",
        run.students.len(),
        out.join("index.html").display(),
        out.join("grades.csv").display(),
        run.wall.as_secs_f64()
    )
}

fn run_class(options: &ClassOptions) -> anyhow::Result<()> {
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:32}] {pos}/{len} (eta {eta}) {wide_msg}",
        )
        .map_err(|e| anyhow!("progress template: {e}"))?
        .progress_chars("=> "),
    );
    let run = grade_class(options, |event| match event {
        Event::Queued { graded, students } => {
            bar.set_length(graded as u64);
            bar.println(format!(
                "class: {students} submissions, {graded} to grade, {} at a time",
                options.jobs
            ));
        }
        Event::Done { id, label, wall } => {
            bar.inc(1);
            bar.set_message(format!("{id}: {label} ({:.1} s)", wall.as_secs_f64()));
        }
    })
    .map_err(anyhow::Error::msg)?;
    bar.finish_and_clear();
    println!("{}", told(&run, &options.out));
    Ok(())
}

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("error")).init();
    let args = Args::parse();
    let result = match (&args.class, &args.dir) {
        (Some(submissions), _) => class_options(&args, submissions)
            .and_then(|o| run_class(&o))
            .map(|()| true),
        (None, Some(dir)) => inputs(&args, dir).and_then(|shaders| run(&args, shaders)),
        (None, None) => Err(anyhow!("a folder of course shaders, or --class, is needed")),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("check: error: {e:#}");
            ExitCode::from(2)
        }
    }
}
