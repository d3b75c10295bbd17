//! The grader of a course shader folder: for each requirement of the TP
//! that the shaders carry (E1–E3, E7–E13), it draws the states that show
//! it with the student's programs (through the renderer's course host)
//! and judges the requirement on its own evidence, so that a mistake in
//! one part of the shaders cannot fail another:
//!
//! - the lighting (E1, E2) and the highlight (E3) on pictures of each
//!   without the other, against the CPU reference under the variant of
//!   it the program's pictures are (`lighting`, `fit`, `shade`);
//! - the textures (E7, E12) against the student's own picture without
//!   the texture, times the texel (`textured`); the slide (E8) against
//!   the student's picture of the texture shifted on the CPU (`slide`);
//!   the dark texels (E9) from the depth buffer (`discard`);
//! - the spots (E13) against the student's own spot-off picture times
//!   the spot factor (`spots`); the bump (E11) against the lighting the
//!   program's pictures established;
//! - the terrain (E10) from what its evaluation shader emits, captured
//!   with transform feedback, apart from its colour (`terrain`).
//!
//! A requirement passes only when its feature shows in the student's
//! pictures and matches; a switch that changes nothing is "not
//! implemented", a program that draws nothing "drew nothing", and a
//! mistake is named only when its variant reproduces the picture.
//! `plan` lists the requirements and states, `verdict` adds them up,
//! `report` prints the table and writes the HTML report. Broken shaders
//! are results, not errors.

mod discard;
mod discern;
pub mod faults;
mod fit;
mod lighting;
mod model;
pub mod plan;
mod report;
mod scene;
mod shade;
mod slide;
mod spots;
pub mod summary;
mod terrain;
mod textured;
mod textures;
mod verdict;

use std::path::PathBuf;
use std::sync::Arc;

use lueur_core::settings::Illumination;
use lueur_gl::{CourseProgram, CourseShaders, Probe, ShaderError};

pub use discern::{Discerned, Switch, discernment, switches};
pub use fit::match_limits;
use lighting::ProgramFit;
use plan::{Requirement, STATES};
use scene::{Assets, Camera};
pub use verdict::{Figure, POINTS_RULE, StateFinding, Verdict};

use crate::app::{App, AppOptions};

/// How to grade.
#[derive(Clone, Debug)]
pub struct GradeOptions {
    /// Side of the square pictures, in pixels.
    pub size: u32,
    /// The asset folder (textures, heightmap).
    pub assets_dir: PathBuf,
}

/// The sides of the pictures the grader accepts: below, a model covers
/// too few pixels to say anything; above, a grade takes minutes.
pub const SIZES: std::ops::RangeInclusive<u32> = 32..=2048;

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

/// What kind of problem stops a program from building.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BuildProblem {
    /// A file it needs is empty: the part is not written yet.
    Empty,
    /// A file it needs is not in the folder; `similar` when a file of a
    /// close name is.
    Missing {
        /// A close name is there: a teacher should look.
        similar: bool,
    },
    /// The driver refused it, or a file could not be read.
    Error,
}

/// Why a program did not build.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BuildError {
    /// The whole message: the driver's, with each file and line.
    pub message: String,
    /// Its first error, on one line.
    pub summary: String,
    /// What kind of problem it is.
    pub problem: BuildProblem,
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
        let problem = match e {
            ShaderError::Empty { .. } => BuildProblem::Empty,
            ShaderError::Missing { similar, .. } => BuildProblem::Missing {
                similar: !similar.is_empty(),
            },
            _ => BuildProblem::Error,
        };
        Self {
            message: local(&e.to_string()),
            summary: local(&summary),
            problem,
        }
    }

    /// The verdict of what a program that does not build draws.
    pub fn verdict(&self) -> Verdict {
        match self.problem {
            BuildProblem::Empty | BuildProblem::Missing { similar: false } => {
                Verdict::NotImplemented
            }
            BuildProblem::Missing { similar: true } => Verdict::NotJudged,
            BuildProblem::Error => Verdict::Fail,
        }
    }
}

/// What the host found in a program that built.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ProgramNotes {
    /// The block members it cannot find or fill.
    pub missing: Vec<String>,
    /// The plain uniforms and attributes it cannot set or feed.
    pub interface: Vec<String>,
    /// Why nothing it writes can show, if so.
    pub silent: Option<String>,
}

/// One program of the folder: what the host found in it, or why it did
/// not build.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ProgramResult {
    /// Which program.
    pub program: CourseProgram,
    /// What the host found, once built, or why it did not build.
    pub outcome: Result<ProgramNotes, BuildError>,
}

/// One requirement's line of the table.
#[derive(Clone, Debug)]
pub struct RequirementResult {
    /// Which requirement.
    pub requirement: Requirement,
    /// The verdict over its states.
    pub verdict: Verdict,
    /// What differs, in one sentence (or the accepted choices).
    pub sentence: String,
    /// The points earned ([`POINTS_RULE`]).
    pub points: f64,
    /// Its worst state's error, with the bound.
    pub figure: Option<Figure>,
    /// The mistakes named, by their stable codes.
    pub mistakes: Vec<&'static str>,
    /// Each mistake named and what it means (the first state's words).
    pub said: Vec<(&'static str, String)>,
    /// The requirement whose mistake hides it, when not judged.
    pub hidden_by: Option<Requirement>,
    /// What each of its states said.
    pub states: Vec<StateFinding>,
}

/// Everything the grader found.
pub struct Report {
    /// The folder graded.
    pub dir: String,
    /// The three programs.
    pub programs: Vec<ProgramResult>,
    /// What was noticed in the files as they were read (their encoding,
    /// a byte-order mark, a name that differs in case).
    pub notes: Vec<String>,
    /// Each requirement.
    pub requirements: Vec<RequirementResult>,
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

    /// The points earned, and the points of all requirements.
    pub fn points(&self) -> (f64, u32) {
        let earned = self.requirements.iter().map(|r| r.points).sum();
        let total = self
            .requirements
            .iter()
            .map(|r| r.requirement.points())
            .sum();
        (earned, total)
    }
}

/// The requirements a missing block member or an interface note is
/// likely to break.
fn concerns(note: &str) -> &'static [Requirement] {
    use Requirement::*;
    let name = note.rsplit('.').next().unwrap_or(note);
    match name.split([' ', ':']).next().unwrap_or(name) {
        "utiliseBlinn" => &[E3],
        "utiliseSpot" | "utiliseDirect" | "spotDirection" | "spotExponent"
        | "spotAngleOuverture" => &[E13],
        "tempsGlissement" => &[E8],
        "iTexCoul" => &[E7, E8, E9, E12],
        "iTexNorm" => &[E11, E12],
        "afficheNormales" | "twoSide" => &[],
        _ => &[E1, E2, E3, E7, E8, E9, E10, E11, E12, E13],
    }
}

/// The finding of a state drawn by a program that does not build.
fn unbuilt(spec: &plan::StateSpec, requirement: Requirement, e: &BuildError) -> StateFinding {
    let program = spec.program().label();
    let sentence = match e.problem {
        BuildProblem::Error => e.summary.clone(),
        _ => format!("the {program} program cannot be built: {}", e.summary),
    };
    let mut f = StateFinding::new(spec, spec.name, requirement).with(e.verdict(), sentence);
    let code = match e.problem {
        BuildProblem::Empty => "empty-file",
        BuildProblem::Missing { .. } => "no-such-file",
        BuildProblem::Error => "does-not-build",
    };
    let said = f.sentence.clone();
    f.name(code, said);
    f
}

/// Grades the course shaders `shaders` on the current context of `gl`.
pub fn grade(
    gl: Arc<glow::Context>,
    shaders: CourseShaders,
    options: &GradeOptions,
) -> Result<Report, GradeError> {
    grade_requirements(gl, shaders, options, &Requirement::ALL)
}

/// What a requirement's verdict is drawn from: the judges whose states
/// it is graded on (a spot's and a bump's also need the lighting's fit).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Judges {
    phong: bool,
    gouraud: bool,
    texture: bool,
    slide: bool,
    discard: bool,
    terrain: bool,
    bump: bool,
    both: bool,
    spots: bool,
}

impl Judges {
    fn of(wanted: &[Requirement]) -> Self {
        use Requirement::*;
        let any = |rs: &[Requirement]| rs.iter().any(|r| wanted.contains(r));
        Self {
            phong: any(&[E1, E3, E11, E13]),
            gouraud: any(&[E2, E3, E13]),
            texture: any(&[E7, E9]),
            slide: any(&[E7, E8]),
            discard: any(&[E9]),
            terrain: any(&[E10]),
            bump: any(&[E11]),
            both: any(&[E12]),
            spots: any(&[E13]),
        }
    }
}

/// Grades only the requirements `wanted` (in the spec's order in the
/// report), drawing only the states they are graded on: what the
/// viewer's live check asks for the state on screen. Each verdict is the
/// one [`grade`] gives it.
pub fn grade_requirements(
    gl: Arc<glow::Context>,
    shaders: CourseShaders,
    options: &GradeOptions,
    wanted: &[Requirement],
) -> Result<Report, GradeError> {
    let judges = Judges::of(wanted);
    let app_options = AppOptions {
        assets_dir: options.assets_dir.clone(),
        ..AppOptions::default()
    };
    let size = options.size.clamp(*SIZES.start(), *SIZES.end());
    let mut app = App::new(Arc::clone(&gl), &app_options)?;
    let dir = shaders.dir().display().to_string();
    // A note every file has is said once.
    let mut notes: Vec<(Vec<&'static str>, String)> = Vec::new();
    for n in shaders.notes() {
        match notes.iter_mut().find(|(_, t)| *t == n.text) {
            Some((files, _)) => files.push(n.file),
            None => notes.push((vec![n.file], n.text)),
        }
    }
    let notes = notes
        .into_iter()
        .map(|(files, text)| {
            if files.len() == lueur_gl::renderer::course::COURSE_FILES.len() {
                format!("every file: {text}")
            } else {
                format!("{}: {text}", files.join(", "))
            }
        })
        .collect();
    app.set_course_shaders(Some(shaders))?;
    let mut programs = Vec::new();
    for p in CourseProgram::ALL {
        let outcome = match app.renderer.build_course_program(p) {
            Ok(()) => Ok(app
                .renderer
                .course_report()
                .and_then(|r| r.programs.into_iter().find(|x| x.program == p))
                .map(|x| ProgramNotes {
                    missing: x.missing,
                    interface: x.interface,
                    silent: x.silent,
                })
                .unwrap_or_default()),
            Err(e) => Err(BuildError::new(&e, &dir)),
        };
        programs.push(ProgramResult {
            program: p,
            outcome,
        });
    }
    let failure = |p: CourseProgram| {
        programs
            .iter()
            .find(|x| x.program == p)
            .and_then(|x| x.outcome.clone().err())
    };
    let probe = Probe::new(&gl).map_err(GradeError::Gl)?;
    let assets = Assets::load(&options.assets_dir);
    let mut camera = Camera::new(&mut app, &probe, &assets, size);
    let mut findings: Vec<StateFinding> = Vec::new();
    let mut fits = Vec::new();
    for illumination in [Illumination::Phong, Illumination::Gouraud] {
        let program = match illumination {
            Illumination::Phong => CourseProgram::Phong,
            Illumination::Gouraud => CourseProgram::Gouraud,
        };
        let needed = match illumination {
            Illumination::Phong => judges.phong,
            Illumination::Gouraud => judges.gouraud,
        };
        let fit = if failure(program).is_some() || !needed {
            ProgramFit::unknown()
        } else {
            let (f, fit) =
                lighting::judge_lighting(&mut camera, illumination).map_err(GradeError::Gl)?;
            findings.extend(f);
            fit
        };
        fits.push(fit);
    }
    let (phong, gouraud) = (&fits[0], &fits[1]);
    if judges.texture {
        findings.extend(textured::judge_texture(&mut camera).map_err(GradeError::Gl)?);
    }
    if judges.slide {
        findings.extend(slide::judge_slide(&mut camera).map_err(GradeError::Gl)?);
    }
    if judges.discard {
        findings.extend(discard::judge_discard(&mut camera).map_err(GradeError::Gl)?);
    }
    if judges.terrain {
        findings.extend(terrain::judge_terrain(&mut camera).map_err(GradeError::Gl)?);
    }
    if judges.bump {
        findings.extend(lighting::judge_bump(&mut camera, phong).map_err(GradeError::Gl)?);
    }
    if judges.both {
        findings.extend(textured::judge_both(&mut camera).map_err(GradeError::Gl)?);
    }
    if judges.spots {
        findings.extend(spots::judge_spots(&mut camera, phong, gouraud).map_err(GradeError::Gl)?);
    }
    findings.retain(|f| wanted.contains(&f.requirement));
    // A state drawn by a program that does not build, or whose output
    // cannot show, says why.
    let silent = |p: CourseProgram| {
        programs
            .iter()
            .find(|x| x.program == p)
            .and_then(|x| x.outcome.as_ref().ok())
            .and_then(|n| n.silent.clone())
    };
    for f in &mut findings {
        if let Some(e) = failure(f.spec.program()) {
            *f = unbuilt(&f.spec, f.requirement, &e);
        } else if let Some(why) = silent(f.spec.program()) {
            let program = f.spec.program().label();
            *f = StateFinding::new(&f.spec, &f.name, f.requirement).with(
                Verdict::DrewNothing,
                format!("the {program} program drew no pixel: {why}"),
            );
        }
    }
    for spec in STATES {
        for &r in spec.graded.iter().filter(|r| wanted.contains(r)) {
            let lighting = matches!(r, Requirement::E1 | Requirement::E2 | Requirement::E3);
            let missing = !findings
                .iter()
                .any(|f| f.spec.name == spec.name && f.requirement == r);
            if let (true, true, Some(e)) = (lighting, missing, failure(spec.program())) {
                findings.push(unbuilt(spec, r, &e));
            }
        }
    }
    let requirements = Requirement::ALL
        .into_iter()
        .filter(|r| wanted.contains(r))
        .map(|r| {
            let mine: Vec<&StateFinding> = findings.iter().filter(|f| f.requirement == r).collect();
            let s = verdict::summarise(&mine);
            let mut sentence = s.sentence;
            if s.verdict != Verdict::Pass {
                let used: Vec<CourseProgram> = mine.iter().map(|f| f.spec.program()).collect();
                for p in &programs {
                    let Ok(n) = &p.outcome else { continue };
                    if !used.contains(&p.program) {
                        continue;
                    }
                    for m in n.missing.iter().chain(&n.interface) {
                        if concerns(m).contains(&r) {
                            sentence.push_str(&format!("; the {} program: {m}", p.program.label()));
                        }
                    }
                }
            }
            // The states a verdict rests on: those not left out as hidden.
            let judged: Vec<&StateFinding> = mine
                .iter()
                .copied()
                .filter(|f| f.verdict != Verdict::NotJudged)
                .collect();
            let figures = if judged.is_empty() { &mine } else { &judged };
            let figure = figures
                .iter()
                .filter_map(|f| f.figure.clone())
                .max_by(|a, b| {
                    (!a.within)
                        .cmp(&(!b.within))
                        .then(a.magnitude.total_cmp(&b.magnitude))
                });
            let mut mistakes: Vec<&'static str> =
                mine.iter().flat_map(|f| f.mistakes.clone()).collect();
            mistakes.sort_unstable();
            mistakes.dedup();
            let mut said: Vec<(&'static str, String)> = Vec::new();
            for (code, sentence) in mine.iter().flat_map(|f| f.said.iter()) {
                if !said.iter().any(|(c, _)| c == code) {
                    said.push((code, sentence.clone()));
                }
            }
            said.sort_by_key(|(c, _)| *c);
            RequirementResult {
                requirement: r,
                verdict: s.verdict,
                sentence,
                points: s.verdict.share() * f64::from(r.points()),
                figure,
                mistakes,
                said,
                hidden_by: s.hidden_by,
                states: mine.into_iter().cloned().collect(),
            }
        })
        .collect();
    Ok(Report {
        dir,
        programs,
        notes,
        requirements,
    })
}
