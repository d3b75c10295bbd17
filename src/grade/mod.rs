//! The grader of a course shader folder: for each requirement of the TP
//! that the shaders carry (E1–E3, E7–E13), it draws the states that show
//! it with the student's programs (through the renderer's course host),
//! draws them again with the CPU reference of every formula, compares,
//! and says what differs — by finding which variant of the reference
//! (a mistake a student makes, or a choice the spec leaves open) the
//! student's picture is.
//!
//! `plan` lists the requirements and the states, `faults` the variants,
//! `scene` sets up and draws a state, `shade` and `terrain` are the CPU
//! reference under a variant, `diagnose` finds the nearest variant and
//! judges it, `report` prints the table and writes the HTML report.
//! Broken shaders are results, not errors: a program that does not
//! build fails the requirements drawn with it, with the driver's message.

mod diagnose;
pub mod faults;
pub mod plan;
mod report;
mod scene;
mod shade;
mod terrain;

use std::path::PathBuf;
use std::sync::Arc;

use lueur_gl::{CourseProgram, CourseShaders, Probe, ShaderError};

pub use diagnose::{Diagnosis, Finding, Verdict, match_limits};
use plan::{Requirement, STATES, StateSpec, Subject};
use scene::{Assets, Rendered, SceneKind};
use shade::{ModelReference, Textures};
use terrain::TerrainReference;

use crate::app::{App, AppOptions};
use crate::picture::{Comparison, Picture};

/// How to grade.
#[derive(Clone, Debug)]
pub struct GradeOptions {
    /// Side of the square pictures, in pixels.
    pub size: u32,
    /// The asset folder (textures, heightmap).
    pub assets_dir: PathBuf,
}

impl Default for GradeOptions {
    fn default() -> Self {
        Self {
            size: 160,
            assets_dir: crate::assets::default_assets_dir(),
        }
    }
}

/// Why grading could not run at all (never the student's shaders).
#[derive(Debug, thiserror::Error)]
pub enum GradeError {
    /// The viewer could not start.
    #[error("the viewer could not start: {0}")]
    App(#[from] crate::app::AppError),
    /// A GL object of the grader could not be made.
    #[error("{0}")]
    Gl(String),
}

/// Why a program did not build.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BuildError {
    /// The whole message: the driver's, with each file and line.
    pub message: String,
    /// Its first error, on one line.
    pub summary: String,
    /// A file is empty: the part is not written yet.
    pub empty: bool,
}

impl BuildError {
    /// The error `e`, with file names given relative to the folder `dir`.
    fn new(e: &ShaderError, dir: &str) -> Self {
        let local = |s: &str| s.replace(&format!("{dir}/"), "");
        let first = |log: &str| {
            let lines: Vec<&str> = log.lines().filter(|l| !l.trim().is_empty()).collect();
            lines
                .iter()
                .find(|l| l.contains("error"))
                .or(lines.first())
                .map(|l| l.trim().to_string())
                .unwrap_or_default()
        };
        let summary = match e {
            ShaderError::Compile { log, .. } => first(log),
            ShaderError::Link { program, log } => {
                format!("the {program} program does not link: {}", first(log))
            }
            ShaderError::Empty { path } => format!("{path} is empty"),
            other => other.to_string(),
        };
        Self {
            message: local(&e.to_string()),
            summary: local(&summary),
            empty: matches!(e, ShaderError::Empty { .. }),
        }
    }
}

/// One program of the folder: what the host found in it, or why it did
/// not build.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ProgramResult {
    /// Which program.
    pub program: CourseProgram,
    /// The block members it lacks, once built, or why it did not build.
    pub outcome: Result<Vec<String>, BuildError>,
}

/// One state as drawn and compared.
pub struct StateResult {
    /// What was drawn.
    pub spec: StateSpec,
    /// The student's picture, unless the state could not be drawn.
    pub actual: Option<Picture>,
    /// How it compares, unless it could not be drawn.
    pub diagnosis: Option<Diagnosis>,
    /// For each requirement it grades, the comparison with the reference
    /// where the other requirements' mistakes found are kept, and the
    /// requirement's accepted choices: what its own part costs.
    pub figures: Vec<(Requirement, Comparison)>,
    /// Why it could not be drawn.
    pub error: Option<BuildError>,
}

/// One requirement's line of the table.
#[derive(Clone, Debug)]
pub struct RequirementResult {
    /// Which requirement.
    pub requirement: Requirement,
    /// The verdict over its states.
    pub verdict: Verdict,
    /// Its worst state against the reference, with the other
    /// requirements' mistakes found kept, when a state was drawn.
    pub figures: Option<Comparison>,
    /// What differs, in one sentence.
    pub sentence: String,
    /// The mistakes found, with the states they were found in.
    pub faults: Vec<(faults::Knob, u8, &'static str)>,
    /// The states it was graded on.
    pub states: Vec<&'static str>,
}

/// Everything the grader found.
pub struct Report {
    /// The folder graded.
    pub dir: String,
    /// The three programs.
    pub programs: Vec<ProgramResult>,
    /// Each requirement.
    pub requirements: Vec<RequirementResult>,
    /// Each state.
    pub states: Vec<StateResult>,
}

impl Report {
    /// Whether every requirement passes.
    pub fn passed(&self) -> bool {
        self.requirements.iter().all(|r| r.verdict == Verdict::Pass)
    }

    /// The result of one requirement.
    pub fn requirement(&self, r: Requirement) -> Option<&RequirementResult> {
        self.requirements.iter().find(|x| x.requirement == r)
    }
}

fn program_of(spec: &StateSpec) -> CourseProgram {
    match spec.subject {
        Subject::Terrain { .. } => CourseProgram::Terrain,
        Subject::Model(_) if spec.gouraud() => CourseProgram::Gouraud,
        Subject::Model(_) => CourseProgram::Phong,
    }
}

/// The diagnosis of a state and each graded requirement's figures.
type Analysis = (Diagnosis, Vec<(Requirement, Comparison)>);

fn analyse_with(
    spec: &StateSpec,
    actual: &Picture,
    draw: &mut dyn FnMut(&faults::Variant) -> Result<diagnose::Drawn, String>,
) -> Result<Analysis, String> {
    let d = diagnose::diagnose(spec, actual, draw)?;
    let mut figures = Vec::new();
    for &r in spec.graded {
        let own = d.closest.without(r, spec);
        let c = if own == d.closest {
            d.closest_comparison
        } else if own == faults::Variant::default() {
            d.reference
        } else {
            diagnose::measure(actual, draw, &own)?.0
        };
        figures.push((r, c));
    }
    Ok((d, figures))
}

fn analyse(
    spec: &StateSpec,
    rendered: &Rendered,
    assets: &Assets,
    probe: &Probe,
    size: u32,
) -> Result<Analysis, String> {
    match &rendered.scene {
        SceneKind::Model(m) => {
            let textures = Textures {
                color: assets.color(spec.color),
                normal: assets.normal(spec.normal),
            };
            let reference = ModelReference::new(spec, m, &rendered.frame, textures);
            analyse_with(spec, &rendered.actual, &mut |v| Ok(reference.picture(v)))
        }
        SceneKind::Terrain(t) => {
            let mut reference = TerrainReference::new(probe, t, &assets.heightmap, size);
            analyse_with(spec, &rendered.actual, &mut |v| reference.picture(v))
        }
    }
}

/// The requirements a missing member is likely to break.
fn concerns(member: &str) -> &'static [Requirement] {
    use Requirement::*;
    let name = member.rsplit('.').next().unwrap_or(member);
    match name.split(' ').next().unwrap_or(name) {
        "utiliseBlinn" => &[E3],
        "utiliseSpot" | "utiliseDirect" | "spotDirection" | "spotExponent"
        | "spotAngleOuverture" => &[E13],
        "tempsGlissement" => &[E8],
        "iTexCoul" => &[E7, E8, E9, E12],
        "iTexNorm" => &[E11, E12],
        "afficheNormales" | "twoSide" => &[],
        _ => &[E1, E2],
    }
}

fn summarise(
    r: Requirement,
    states: &[StateResult],
    programs: &[ProgramResult],
) -> RequirementResult {
    let graded: Vec<&StateResult> = states
        .iter()
        .filter(|s| s.spec.graded.contains(&r))
        .collect();
    let figures = graded
        .iter()
        .flat_map(|s| s.figures.iter().filter(|(x, _)| *x == r).map(|(_, c)| *c))
        .max_by(|a, b| a.error.mean.total_cmp(&b.error.mean));
    let names = graded.iter().map(|s| s.spec.name).collect();
    let mut verdicts = Vec::new();
    let mut sentences: Vec<String> = Vec::new();
    let mut faults = Vec::new();
    for s in &graded {
        let finding = match (&s.error, &s.diagnosis) {
            (Some(e), _) => Finding {
                verdict: if e.empty {
                    Verdict::NotImplemented
                } else {
                    Verdict::Fail
                },
                sentences: vec![e.summary.clone()],
                faults: Vec::new(),
            },
            (None, Some(d)) => diagnose::judge(&s.spec, r, d),
            (None, None) => continue,
        };
        verdicts.push(finding.verdict);
        faults.extend(finding.faults.iter().map(|&(k, v)| (k, v, s.spec.name)));
        for sentence in finding.sentences {
            if !sentences.contains(&sentence) {
                sentences.push(sentence);
            }
        }
    }
    let all = |v: Verdict| !verdicts.is_empty() && verdicts.iter().all(|x| *x == v);
    // A program that does not compile fails what it draws, whatever the
    // other states show.
    let broken = graded
        .iter()
        .any(|s| s.error.as_ref().is_some_and(|e| !e.empty));
    let verdict = if broken {
        Verdict::Fail
    } else if all(Verdict::Pass) {
        Verdict::Pass
    } else if all(Verdict::NotImplemented) {
        Verdict::NotImplemented
    } else if verdicts
        .iter()
        .all(|v| matches!(v, Verdict::Fail | Verdict::NotImplemented))
    {
        Verdict::Fail
    } else {
        Verdict::Partial
    };
    if verdict != Verdict::Pass {
        for p in programs {
            let Ok(missing) = &p.outcome else { continue };
            for m in missing.iter().filter(|m| concerns(m).contains(&r)) {
                sentences.push(format!("the {} program has no {m}", p.program.label()));
            }
        }
    }
    let sentence = if sentences.is_empty() {
        "matches the reference".to_string()
    } else {
        let mut s = sentences.join("; ");
        if verdict == Verdict::Pass {
            s = format!("matches the reference: {s}");
        }
        s
    };
    RequirementResult {
        requirement: r,
        verdict,
        figures,
        sentence,
        faults,
        states: names,
    }
}

/// Grades the course shaders `shaders` on the current context of `gl`.
pub fn grade(
    gl: Arc<glow::Context>,
    shaders: CourseShaders,
    options: &GradeOptions,
) -> Result<Report, GradeError> {
    let app_options = AppOptions {
        assets_dir: options.assets_dir.clone(),
        ..AppOptions::default()
    };
    // Below this a model covers too few pixels to say anything.
    let size = options.size.max(32);
    let mut app = App::new(Arc::clone(&gl), &app_options)?;
    let dir = shaders.dir().display().to_string();
    app.set_course_shaders(Some(shaders))?;
    let mut programs = Vec::new();
    for p in CourseProgram::ALL {
        let outcome = match app.renderer.build_course_program(p) {
            Ok(()) => Ok(app
                .renderer
                .course_report()
                .and_then(|r| r.programs.into_iter().find(|x| x.program == p))
                .map(|x| x.missing)
                .unwrap_or_default()),
            Err(e) => Err(BuildError::new(&e, &dir)),
        };
        programs.push(ProgramResult {
            program: p,
            outcome,
        });
    }
    let probe = Probe::new(&gl).map_err(GradeError::Gl)?;
    let assets = Assets::load(&options.assets_dir);
    let mut states = Vec::new();
    for spec in STATES {
        let program = program_of(spec);
        let failure = programs
            .iter()
            .find(|p| p.program == program)
            .and_then(|p| p.outcome.clone().err());
        let mut result = StateResult {
            spec: *spec,
            actual: None,
            diagnosis: None,
            figures: Vec::new(),
            error: failure.clone(),
        };
        if failure.is_none() {
            match scene::render(&mut app, &probe, spec, size).and_then(|rendered| {
                analyse(spec, &rendered, &assets, &probe, size).map(|a| (rendered.actual, a))
            }) {
                Ok((actual, (d, figures))) => {
                    result.actual = Some(actual);
                    result.diagnosis = Some(d);
                    result.figures = figures;
                }
                Err(e) => {
                    result.error = Some(BuildError {
                        summary: format!("could not be drawn: {e}"),
                        message: format!("could not be drawn: {e}"),
                        empty: false,
                    })
                }
            }
        }
        states.push(result);
    }
    let requirements = Requirement::ALL
        .into_iter()
        .map(|r| summarise(r, &states, &programs))
        .collect();
    Ok(Report {
        dir,
        programs,
        requirements,
        states,
    })
}
