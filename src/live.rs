//! The student's loop: with a course folder in the window, the grader's
//! verdict for the requirements the view on screen exercises, kept
//! beside the picture and recomputed when a file is saved.
//!
//! Grading runs off the frame, on a worker thread with its own headless
//! context: it reads the folder as saved and grades only the
//! requirements asked for ([`grade_requirements`]), the view's first,
//! then the others one by one, so that a key that shows another
//! requirement usually finds its verdict ready. Results of a folder
//! that changed since they were asked are dropped. Meanwhile the panel
//! says "checking…".

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::time::Instant;

use lueur_core::settings::{ColorTexture, NormalTexture, Settings, SpotStyle};
use lueur_gl::CourseShaders;

use crate::grade::plan::{Requirement, StateSpec, Subject};
use crate::grade::{GradeOptions, Verdict, grade_requirements};

/// The requirements a view of `settings` exercises, in the spec's order:
/// none when it shows no requirement in particular (normals as colours,
/// the wireframe). `slid` says whether the model's texture is slid from
/// its start (its time runs, or ran).
pub fn shown_requirements(settings: &Settings, slid: bool) -> Vec<Requirement> {
    use Requirement::*;
    let s = settings;
    if s.show_normals || s.wireframe {
        return Vec::new();
    }
    if s.show_terrain {
        return vec![E10];
    }
    let mut r = vec![match s.illumination {
        lueur_core::settings::Illumination::Phong => E1,
        lueur_core::settings::Illumination::Gouraud => E2,
    }];
    r.push(E3);
    let colour = s.color_texture != ColorTexture::None;
    let normal = s.normal_texture != NormalTexture::None;
    if colour {
        r.push(E7);
        if slid || s.time_running {
            r.push(E8);
        }
        r.push(E9);
    }
    if normal {
        r.push(E11);
    }
    if colour && normal {
        r.push(E12);
    }
    if s.spots {
        r.push(E13);
    }
    r
}

/// How near a graded state is to the view: one point per knob they
/// share (the model or the terrain, the program, the highlight, the
/// spots, each texture).
fn nearness(spec: &StateSpec, s: &Settings) -> u32 {
    let subject = match spec.subject {
        Subject::Model(m) => !s.show_terrain && m == s.model,
        Subject::Terrain { inner, outer } => {
            s.show_terrain && inner == s.tess_inner && outer == s.tess_outer
        }
    };
    let spots: Option<SpotStyle> = s.spots.then_some(s.spot_style);
    [
        subject,
        spec.illumination == s.illumination,
        spec.specular == s.specular,
        spec.spots == spots,
        spec.color == s.color_texture,
        spec.normal == s.normal_texture,
    ]
    .into_iter()
    .map(u32::from)
    .sum::<u32>()
        * 2
        // Between states as near, the one at the TP's own values (the
        // view's unless a key changed them).
        + u32::from(
            spec.shininess.is_none()
                && spec.spot_angle_deg.is_none()
                && spec.spot_exponent.is_none()
                && !spec.short_normals
                && spec.slide == 0.0,
        )
}

/// One graded state's finding, without its pictures.
#[derive(Clone, Debug, PartialEq)]
pub struct StateVerdict {
    /// The state, as the grader names it.
    pub name: String,
    /// The state's settings.
    pub spec: StateSpec,
    /// Its verdict.
    pub verdict: Verdict,
    /// Its sentence (empty when it matches).
    pub sentence: String,
}

/// A requirement's verdict, with its states' own.
#[derive(Clone, Debug, PartialEq)]
pub struct Judged {
    /// The requirement.
    pub requirement: Requirement,
    /// The grader's verdict on it.
    pub verdict: Verdict,
    /// The grader's sentence for it.
    pub sentence: String,
    /// Each state it was graded on.
    pub states: Vec<StateVerdict>,
}

impl Judged {
    /// The requirement's line for a view of `settings`: its verdict and
    /// sentence, and the nearest graded state's own when that differs
    /// (a Blinn mistake seen on Phong's highlight says the view matches).
    pub fn line(&self, settings: &Settings) -> String {
        let r = self.requirement;
        let mut line = format!(
            "{} {} — {}: {}",
            r.label(),
            r.title(),
            self.verdict.label(),
            self.sentence
        );
        let nearest = self
            .states
            .iter()
            .max_by_key(|s| nearness(&s.spec, settings));
        if let Some(s) = nearest {
            if s.verdict != self.verdict {
                let said = match s.sentence.as_str() {
                    "" => " — matches the reference".to_string(),
                    // Already said in the requirement's sentence.
                    said if self.sentence.contains(said) => String::new(),
                    other => format!(" — {other}"),
                };
                line.push_str(&format!(
                    " (in the graded state nearest this view, {}: {}{said})",
                    s.name,
                    s.verdict.label()
                ));
            }
        }
        line
    }
}

pub use crate::hud::LiveView;

/// Said when the view exercises no requirement in particular.
pub const NOTHING_SHOWN: &str =
    "this view shows no requirement in particular (normals as colours or the wireframe)";

struct Job {
    generation: u64,
    requirements: Vec<Requirement>,
}

struct Done {
    generation: u64,
    result: Result<Vec<Judged>, String>,
    secs: f64,
}

/// The check of one course folder, and its worker.
pub struct LiveCheck {
    jobs: Sender<Job>,
    done: Receiver<Done>,
    generation: u64,
    verdicts: HashMap<Requirement, Judged>,
    in_flight: Option<Vec<Requirement>>,
    failure: Option<String>,
    /// Seconds the last finished grade took on the worker.
    pub last_secs: Option<f64>,
}

/// The side of the pictures the live check grades at (the grader's
/// default: what `check` gives a teacher).
fn options(assets_dir: PathBuf) -> GradeOptions {
    GradeOptions {
        assets_dir,
        ..GradeOptions::default()
    }
}

fn judge(
    gl: &std::sync::Arc<glow::Context>,
    dir: &std::path::Path,
    options: &GradeOptions,
    wanted: &[Requirement],
) -> Result<Vec<Judged>, String> {
    let shaders = CourseShaders::from_dir(dir).map_err(|e| e.to_string())?;
    let report = grade_requirements(std::sync::Arc::clone(gl), shaders, options, wanted)
        .map_err(|e| e.to_string())?;
    Ok(report
        .requirements
        .into_iter()
        .map(|r| Judged {
            requirement: r.requirement,
            verdict: r.verdict,
            sentence: r.sentence,
            states: r
                .states
                .into_iter()
                .map(|f| StateVerdict {
                    name: f.name,
                    spec: f.spec,
                    verdict: f.verdict,
                    sentence: f.sentence,
                })
                .collect(),
        })
        .collect())
}

impl LiveCheck {
    /// Starts the worker on the course folder `dir`, with the textures
    /// and heightmap of `assets_dir`.
    pub fn start(dir: PathBuf, assets_dir: PathBuf) -> Self {
        let (jobs, inbox) = channel::<Job>();
        let (outbox, done) = channel::<Done>();
        let spawned = std::thread::Builder::new()
            .name("live check".into())
            .spawn(move || {
                let options = options(assets_dir);
                let ctx = lueur_gl::create_headless(lueur_gl::DevicePreference::Hardware)
                    .map_err(|e| format!("no headless OpenGL context to grade in: {e}"));
                for job in inbox {
                    let start = Instant::now();
                    let result = match &ctx {
                        Ok(ctx) => std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                            judge(&ctx.gl, &dir, &options, &job.requirements)
                        }))
                        .unwrap_or_else(|_| Err("the grader stopped on this folder".into())),
                        Err(e) => Err(e.clone()),
                    };
                    let done = Done {
                        generation: job.generation,
                        result,
                        secs: start.elapsed().as_secs_f64(),
                    };
                    if outbox.send(done).is_err() {
                        return;
                    }
                }
            });
        let failure = spawned
            .err()
            .map(|e| format!("the check cannot start a thread: {e}"));
        Self {
            jobs,
            done,
            generation: 0,
            verdicts: HashMap::new(),
            in_flight: None,
            failure,
            last_secs: None,
        }
    }

    /// The folder was saved: every verdict is asked again.
    pub fn saved(&mut self) {
        self.generation += 1;
        self.verdicts.clear();
    }

    /// Takes the worker's answers and gives it the next job: the view's
    /// missing verdicts first, then the others one by one.
    fn pump(&mut self, wanted: &[Requirement]) {
        while let Ok(d) = self.done.try_recv() {
            self.in_flight = None;
            if d.generation != self.generation {
                continue;
            }
            self.last_secs = Some(d.secs);
            match d.result {
                Ok(judged) => {
                    self.failure = None;
                    for j in judged {
                        self.verdicts.insert(j.requirement, j);
                    }
                }
                Err(e) => self.failure = Some(e),
            }
        }
        if self.in_flight.is_some() || self.failure.is_some() {
            return;
        }
        let missing: Vec<Requirement> = wanted
            .iter()
            .copied()
            .filter(|r| !self.verdicts.contains_key(r))
            .collect();
        let next = if missing.is_empty() {
            Requirement::ALL
                .into_iter()
                .find(|r| !self.verdicts.contains_key(r))
                .map(|r| vec![r])
        } else {
            Some(missing)
        };
        let Some(requirements) = next else {
            return;
        };
        let job = Job {
            generation: self.generation,
            requirements: requirements.clone(),
        };
        match self.jobs.send(job) {
            Ok(()) => self.in_flight = Some(requirements),
            Err(_) => self.failure = Some("the check's worker has stopped".into()),
        }
    }

    /// What the panel shows for a view of `settings`; asks the worker for
    /// what is missing.
    pub fn view(&mut self, settings: &Settings, slid: bool) -> LiveView {
        let wanted = shown_requirements(settings, slid);
        self.pump(&wanted);
        let lines: Vec<(Verdict, String)> = wanted
            .iter()
            .filter_map(|r| self.verdicts.get(r))
            .map(|j| (j.verdict, j.line(settings)))
            .collect();
        let checking =
            self.failure.is_none() && wanted.iter().any(|r| !self.verdicts.contains_key(r));
        let note = match (&self.failure, wanted.is_empty()) {
            (Some(e), _) => Some(format!("the check could not run: {e}")),
            (None, true) => Some(NOTHING_SHOWN.to_string()),
            (None, false) => None,
        };
        LiveView {
            lines,
            checking,
            note,
        }
    }
}

/// Whether the model's texture of `app` is slid from its start.
pub fn slid(app: &crate::App) -> bool {
    app.model().is_some_and(|m| {
        app.world
            .get::<&lueur_core::TextureSet>(m)
            .is_ok_and(|t| t.slide_offset != 0.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use Requirement::*;
    use lueur_core::settings::{Illumination, Specular};

    #[test]
    fn each_view_names_the_requirements_it_shows() {
        let s = |f: fn(&mut Settings)| {
            let mut s = Settings::default();
            f(&mut s);
            s
        };
        assert_eq!(shown_requirements(&Settings::default(), false), [E1, E3]);
        assert_eq!(
            shown_requirements(&s(|s| s.illumination = Illumination::Gouraud), false),
            [E2, E3]
        );
        let textured = s(|s| s.color_texture = ColorTexture::Checkerboard);
        assert_eq!(shown_requirements(&textured, false), [E1, E3, E7, E9]);
        assert_eq!(shown_requirements(&textured, true), [E1, E3, E7, E8, E9]);
        let both = s(|s| {
            s.color_texture = ColorTexture::Earth;
            s.normal_texture = NormalTexture::Bubbles;
            s.time_running = true;
            s.spots = true;
        });
        assert_eq!(
            shown_requirements(&both, false),
            [E1, E3, E7, E8, E9, E11, E12, E13]
        );
        assert_eq!(
            shown_requirements(&s(|s| s.show_terrain = true), false),
            [E10]
        );
        assert!(shown_requirements(&s(|s| s.show_normals = true), false).is_empty());
        assert!(shown_requirements(&s(|s| s.wireframe = true), false).is_empty());
    }

    #[test]
    fn a_line_says_the_nearest_state_s_own_verdict_when_it_differs() {
        let state = |name: &str, specular, verdict, sentence: &str| StateVerdict {
            name: name.into(),
            spec: StateSpec {
                specular,
                ..*crate::grade::plan::state("phong-sphere").unwrap()
            },
            verdict,
            sentence: sentence.into(),
        };
        let j = Judged {
            requirement: E3,
            verdict: Verdict::Partial,
            sentence: "Blinn's half vector is normalize(L − O)".into(),
            states: vec![
                state("phong-sphere", Specular::Phong, Verdict::Pass, ""),
                state(
                    "phong-sphere-blinn",
                    Specular::Blinn,
                    Verdict::Fail,
                    "the half vector",
                ),
            ],
        };
        let mut s = Settings {
            model: lueur_core::settings::ModelKind::Sphere,
            ..Settings::default()
        };
        let phong = j.line(&s);
        assert!(
            phong.starts_with("E3 Phong and Blinn specular — partial: Blinn's half vector")
                && phong.ends_with("(in the graded state nearest this view, phong-sphere: pass — matches the reference)"),
            "{phong}"
        );
        s.specular = Specular::Blinn;
        let blinn = j.line(&s);
        assert!(
            blinn.ends_with("phong-sphere-blinn: fail — the half vector)"),
            "{blinn}"
        );
    }
}
