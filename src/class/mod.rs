//! The class grader: a whole class's submissions (a folder or a zip,
//! one entry per student) graded into one report folder — a CSV for the
//! grade book, an HTML index with the class's pass rate per requirement,
//! its most frequent mistakes and the submissions whose code is nearly
//! the same, and each student's own report.
//!
//! Each submission's course folder is found and copied under the report
//! (`intake`, `tree`, `archive`), then graded by the grader of one
//! folder in a child process of its own (`check DIR --summary FILE`),
//! under a wall-clock limit and a memory limit a watchdog keeps
//! (`isolate`): a shader that takes the driver minutes or gigabytes, or
//! crashes it, ends that child with what it had graded (`record`), and
//! the class goes on. Submissions are graded `jobs` at a time. A
//! submission whose files and grading options are those of the last run
//! in the same report folder is not graded again. The same input gives
//! the same CSV and index, byte for byte, but for the index's line that
//! tells the run (`table`, `index`); `run.log` holds the run's times.
//!
//! Native only: it reads zips and starts processes.

mod archive;
mod index;
mod intake;
mod isolate;
pub mod record;
mod similar;
mod table;
mod tree;

use std::collections::VecDeque;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::grade::summary::Summary;
use lueur_mesh::file::{human_size, read_file};
use record::{GradeRecord, Stage};

pub use archive::{MAX_NESTED_ZIP_BYTES, MAX_SUBMISSION_BYTES, MAX_ZIP_DEPTH, MAX_ZIP_ENTRIES};
pub use intake::MAX_FOLDER_FILES;
pub use isolate::{Ended, Run, RunLimits, describe, run_limited};
pub use similar::{Fingerprint, LISTED_FROM, Pair, SHINGLE, similar_pairs, tokens};
pub use tree::{MAX_FOLDER_DEPTH, MAX_ITEMS};

/// The wall-clock limit of one submission's grade by default, seconds:
/// at the default size a grade takes 13 to 30 s on two cores with
/// llvmpipe in a debug build with its shader cache off.
pub const DEFAULT_TIME_LIMIT_SECS: u64 = 120;

/// The memory limit of one submission's grade by default, MiB: a grade
/// peaks at 300 to 650 MiB with llvmpipe at the default size.
pub const DEFAULT_MEMORY_LIMIT_MIB: u64 = 2048;

/// The grader of one folder, as a command: `program DIR --out REPORT
/// --summary FILE` followed by `args`, with `env` added to the
/// environment it inherits.
#[derive(Clone, Debug)]
pub struct Grader {
    /// The program (the `check` example's binary).
    pub program: PathBuf,
    /// Arguments after the folder's (`--size 160`).
    pub args: Vec<String>,
    /// Variables set for it (`MESA_SHADER_CACHE_DISABLE`).
    pub env: Vec<(String, String)>,
}

/// How to grade a class.
#[derive(Clone, Debug)]
pub struct ClassOptions {
    /// A folder or a `.zip` of one entry per student.
    pub submissions: PathBuf,
    /// The report's folder.
    pub out: PathBuf,
    /// Submissions graded at a time.
    pub jobs: usize,
    /// The limits of each submission's grade.
    pub limits: RunLimits,
    /// The grader of one folder.
    pub grader: Grader,
}

/// What came of one submission.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Outcome {
    /// Graded.
    Graded {
        /// The grade.
        summary: Summary,
    },
    /// No course folder in the entry.
    NoShaders {
        /// What it held, in a few words.
        held: String,
    },
    /// Stopped at the time limit.
    TimedOut {
        /// The limit, seconds.
        limit_secs: f64,
        /// Where the grade was.
        stage: Stage,
        /// What was done before, in a few words.
        before: String,
    },
    /// Stopped past the memory limit.
    OutOfMemory {
        /// The limit, bytes.
        limit_bytes: u64,
        /// Where the grade was.
        stage: Stage,
        /// What was done before, in a few words.
        before: String,
    },
    /// The grader ended without a grade.
    Crashed {
        /// How it ended: `exit code 101`, `killed by signal 11 (SIGSEGV)`.
        how: String,
        /// Where the grade was, when it said.
        stage: Option<Stage>,
        /// Its last line of output, if any.
        message: String,
    },
}

impl Outcome {
    /// The grade, when there is one.
    pub fn summary(&self) -> Option<&Summary> {
        match self {
            Self::Graded { summary } => Some(summary),
            _ => None,
        }
    }

    /// In one word or two, as the index groups them.
    pub fn label(&self) -> &'static str {
        match self {
            Self::Graded { .. } => "graded",
            Self::NoShaders { .. } => "no shaders found",
            Self::TimedOut { .. } => "timed out",
            Self::OutOfMemory { .. } => "out of memory",
            Self::Crashed { .. } => "crashed",
        }
    }

    /// What a teacher reads of it; `None` for a grade.
    pub fn note(&self) -> Option<String> {
        let secs = |s: f64| format!("{s:.0} s");
        match self {
            Self::Graded { .. } => None,
            Self::NoShaders { held } => Some(format!("no shaders found: {held}")),
            Self::TimedOut {
                limit_secs,
                stage,
                before,
            } => Some(format!(
                "timed out: stopped at the {} limit {} ({before})",
                secs(*limit_secs),
                stage.doing()
            )),
            Self::OutOfMemory {
                limit_bytes,
                stage,
                before,
            } => Some(format!(
                "out of memory: stopped past the {} limit {} ({before})",
                human_size(*limit_bytes),
                stage.doing()
            )),
            Self::Crashed {
                how,
                stage,
                message,
            } => {
                let mut s = format!("crashed: the grader ended with {how}");
                if let Some(stage) = stage {
                    let _ = write!(s, " {}", stage.doing());
                }
                if !message.is_empty() {
                    let _ = write!(s, ": {message}");
                }
                Some(s)
            }
        }
    }
}

/// One student of the class.
#[derive(Clone, Debug)]
pub struct Student {
    /// The identifier: the entry's name.
    pub id: String,
    /// Its folder under `students/` in the report.
    pub folder: String,
    /// Where its course folder was in the entry (`.`: the entry itself).
    pub found: Option<String>,
    /// What was noticed as its files were taken: links not followed,
    /// names refused, files too large.
    pub notes: Vec<String>,
    /// What came of it.
    pub outcome: Outcome,
    /// Taken from the last run: its files and the options did not change.
    pub reused: bool,
    /// This run's child process, when one ran.
    pub run: Option<Run>,
}

/// A class graded.
#[derive(Clone, Debug)]
pub struct ClassRun {
    /// The students, sorted by identifier.
    pub students: Vec<Student>,
    /// What was noticed in the class's own zip (names refused).
    pub notes: Vec<String>,
    /// The pairs whose code is nearly the same.
    pub pairs: Vec<Pair>,
    /// The whole run's wall-clock time.
    pub wall: Duration,
}

/// What the class grader tells as it goes.
#[derive(Clone, Debug)]
pub enum Event {
    /// The submissions are read: how many will be graded, of how many.
    Queued {
        /// To be graded by a child.
        graded: usize,
        /// Students in all.
        students: usize,
    },
    /// One submission's grade ended.
    Done {
        /// The student.
        id: String,
        /// [`Outcome::label`].
        label: &'static str,
        /// Its wall-clock time.
        wall: Duration,
    },
}

/// What a run keeps per student for the next run.
#[derive(Serialize, Deserialize)]
struct Kept {
    key: String,
    outcome: Outcome,
}

/// The key of a grade: the files graded, the grader and its options.
fn key(options: &ClassOptions, files: &[(String, Vec<u8>)]) -> String {
    let mut h = Sha256::new();
    h.update(b"lueur class grade 1\n");
    // A rebuilt grader grades again.
    if let Ok(m) = std::fs::metadata(&options.grader.program) {
        let modified = m
            .modified()
            .ok()
            .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok())
            .map_or(0, |d| d.as_nanos());
        h.update(format!(
            "{} {} {modified}\n",
            options.grader.program.display(),
            m.len()
        ));
    }
    h.update(format!(
        "{:?} {:?} {} {}\n",
        options.grader.args,
        options.grader.env,
        options.limits.time.as_millis(),
        options.limits.memory_bytes
    ));
    let mut sorted: Vec<&(String, Vec<u8>)> = files.iter().collect();
    sorted.sort_by(|a, b| a.0.cmp(&b.0));
    for (name, bytes) in sorted {
        h.update(format!("{name} {}\n", bytes.len()));
        h.update(bytes);
    }
    h.finalize().iter().fold(String::new(), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

/// Refuses an `out` inside the submissions' folder (it would be graded
/// as a student) and makes it.
fn prepare_out(options: &ClassOptions) -> Result<(), String> {
    let out = &options.out;
    std::fs::create_dir_all(out)
        .map_err(|e| format!("--out {}: the folder cannot be made: {e}", out.display()))?;
    let canonical = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    if options.submissions.is_dir() && canonical(out).starts_with(canonical(&options.submissions)) {
        return Err(format!(
            "--out {}: inside the submissions' folder {}, where it would be taken for a student",
            out.display(),
            options.submissions.display()
        ));
    }
    Ok(())
}

/// One submission to grade by a child.
struct Job {
    index: usize,
    dir: PathBuf,
    key: String,
}

/// The last non-empty line of the grader's output, shortened.
fn last_line(log: &Path) -> String {
    let bytes = read_file(log, 16 << 20).unwrap_or_default();
    let text = String::from_utf8_lossy(&bytes);
    let line = text
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("");
    line.trim().chars().take(300).collect()
}

/// Grades one submission in a child.
fn grade_one(options: &ClassOptions, dir: &Path) -> Result<(Outcome, Run), String> {
    let record_path = dir.join("summary.json");
    let report = dir.join("report");
    let log_path = dir.join("grade.log");
    let _ = std::fs::remove_file(&record_path);
    let _ = std::fs::remove_dir_all(&report);
    let log = std::fs::File::create(&log_path)
        .map_err(|e| format!("{}: cannot be written: {e}", log_path.display()))?;
    let err = log
        .try_clone()
        .map_err(|e| format!("{}: cannot be written: {e}", log_path.display()))?;
    let mut command = Command::new(&options.grader.program);
    command
        .arg(dir.join("shaders"))
        .arg("--out")
        .arg(&report)
        .arg("--summary")
        .arg(&record_path)
        .args(&options.grader.args)
        .envs(options.grader.env.iter().map(|(k, v)| (k, v)))
        .stdin(Stdio::null())
        .stdout(log)
        .stderr(err);
    // llvmpipe starts a thread per core in each child: N children at once
    // share the cores rather than each taking them all.
    if std::env::var_os("LP_NUM_THREADS").is_none() {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        command.env(
            "LP_NUM_THREADS",
            (cores / options.jobs.max(1)).max(1).to_string(),
        );
    }
    let run = run_limited(command, &options.limits).map_err(|e| {
        format!(
            "{}: the grader cannot be started: {e}",
            options.grader.program.display()
        )
    })?;
    let record = GradeRecord::read(&record_path).ok();
    let seen = record.as_ref().map(|r| r.stage.clone());
    let stage = seen.clone().unwrap_or(Stage::Reading);
    let before = record
        .as_ref()
        .map_or_else(|| "no program built before".into(), GradeRecord::before);
    let outcome = match run.ended {
        Ended::TimedOut => Outcome::TimedOut {
            limit_secs: options.limits.time.as_secs_f64(),
            stage,
            before,
        },
        Ended::OverMemory { .. } => Outcome::OutOfMemory {
            limit_bytes: options.limits.memory_bytes,
            stage,
            before,
        },
        Ended::Exited(status) => match record.and_then(|r| r.summary) {
            Some(summary) if matches!(status.code(), Some(0 | 1)) => Outcome::Graded { summary },
            _ => Outcome::Crashed {
                how: describe(status),
                stage: seen,
                message: last_line(&log_path),
            },
        },
    };
    Ok((outcome, run))
}

/// Grades the class of `options`, telling `progress` as it goes, and
/// writes `grades.csv`, `index.html` and `run.log` into the report's
/// folder. An error only for what stops the whole class: the report's
/// folder, the submissions, the grader.
pub fn grade_class(
    options: &ClassOptions,
    mut progress: impl FnMut(Event),
) -> Result<ClassRun, String> {
    let started = Instant::now();
    prepare_out(options)?;
    if !options.grader.program.is_file() {
        return Err(format!(
            "{}: the grader is not there",
            options.grader.program.display()
        ));
    }
    let work = options.out.join(".work");
    std::fs::create_dir_all(&work)
        .map_err(|e| format!("{}: the folder cannot be made: {e}", work.display()))?;
    let mut class = intake::Class::open(&options.submissions, &work)?;
    let mut students = Vec::new();
    let mut prints = Vec::new();
    let mut jobs = VecDeque::new();
    for i in 0..class.entries.len() {
        let (id, folder) = (class.entries[i].id.clone(), class.entries[i].folder.clone());
        let dir = options.out.join("students").join(&folder);
        let staged = class.stage(i, &dir.join("shaders"))?;
        let mut student = Student {
            id: id.clone(),
            folder,
            found: staged.found.clone(),
            notes: staged.notes,
            outcome: Outcome::NoShaders { held: staged.held },
            reused: false,
            run: None,
        };
        if staged.found.is_some() {
            let key = key(options, &staged.files);
            let kept = read_file(&dir.join("result.json"), 64 << 20)
                .ok()
                .and_then(|b| serde_json::from_slice::<Kept>(&b).ok())
                .filter(|k| k.key == key);
            match kept {
                Some(k) => {
                    student.outcome = k.outcome;
                    student.reused = true;
                }
                None => jobs.push_back(Job {
                    index: students.len(),
                    dir,
                    key,
                }),
            }
            prints.push((id, Fingerprint::of(&staged.files)));
        }
        students.push(student);
    }
    let _ = std::fs::remove_dir_all(&work);
    progress(Event::Queued {
        graded: jobs.len(),
        students: students.len(),
    });

    let workers = options.jobs.clamp(1, jobs.len().max(1));
    let queue = Mutex::new(jobs);
    let (send, receive) = mpsc::channel();
    std::thread::scope(|scope| -> Result<(), String> {
        for _ in 0..workers {
            let (queue, send) = (&queue, send.clone());
            scope.spawn(move || {
                loop {
                    let job = match queue.lock() {
                        Ok(mut q) => q.pop_front(),
                        Err(_) => None,
                    };
                    let Some(job) = job else { break };
                    let result = grade_one(options, &job.dir);
                    if send.send((job, result)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(send);
        for (job, result) in receive {
            let (outcome, run) = result?;
            let kept = Kept {
                key: job.key.clone(),
                outcome: outcome.clone(),
            };
            let path = job.dir.join("result.json");
            let json = serde_json::to_string_pretty(&kept)
                .map_err(|e| format!("{}: cannot be written: {e}", path.display()))?;
            std::fs::write(&path, json + "\n")
                .map_err(|e| format!("{}: cannot be written: {e}", path.display()))?;
            let student = &mut students[job.index];
            progress(Event::Done {
                id: student.id.clone(),
                label: outcome.label(),
                wall: run.wall,
            });
            student.outcome = outcome;
            student.run = Some(run);
        }
        Ok(())
    })?;

    let run = ClassRun {
        students,
        notes: class.notes,
        pairs: similar_pairs(&prints),
        wall: started.elapsed(),
    };
    let write = |name: &str, text: String| {
        let path = options.out.join(name);
        std::fs::write(&path, text)
            .map_err(|e| format!("{}: cannot be written: {e}", path.display()))
    };
    write("grades.csv", table::csv(&run.students)?)?;
    write("index.html", index::html(&run, options))?;
    write("run.log", table::run_log(&run))?;
    Ok(run)
}
