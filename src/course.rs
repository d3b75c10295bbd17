//! The viewer with the course's own shaders (`--course-shaders DIR`): the
//! TP scene set to the values the course's C++ skeleton gives its
//! shaders, and the state report of the folder in use.
//!
//! The skeleton's `LightModel.twoSide` is false and its `tempsGlissement`
//! is 0.1 × the seconds of sliding; the lights, the material, the models
//! and their texture coordinates stay lueur's (the host's part of the
//! TP). Leaving the course shaders restores lueur's values.

use lueur_core::TextureSet;
use lueur_core::scene::SLIDE_PER_SEC;
use lueur_gl::{CourseProgram, CourseShaders};

use crate::app::{App, AppError};

/// `tempsGlissement` per second of sliding, as the course's skeleton
/// advances it.
pub const COURSE_SLIDE_PER_SEC: f64 = 0.1;

impl App {
    /// Draws with a course shader folder from now on (`Some`), or with
    /// lueur's shaders again (`None`), and sets the scene's values to the
    /// course's or back. Nothing is compiled here: a program is built
    /// when a frame first needs it, and its errors go to
    /// [`lueur_gl::Renderer::last_error`].
    pub fn set_course_shaders(&mut self, shaders: Option<CourseShaders>) -> Result<(), AppError> {
        let course = shaders.is_some();
        self.renderer.set_course_shaders(shaders)?;
        self.res.light_model.two_side = !course;
        let per_sec = if course {
            COURSE_SLIDE_PER_SEC
        } else {
            SLIDE_PER_SEC
        };
        if let Some(model) = self.scene.model {
            if let Ok(mut t) = self.world.get::<&mut TextureSet>(model) {
                t.slide_per_sec = per_sec;
            }
        }
        Ok(())
    }
}

/// One course program in the state report.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CourseProgramState {
    /// `gouraud`, `phong` or `terrain`.
    pub program: &'static str,
    /// Built (`true`) or failed since the last reload (`false`).
    pub built: bool,
    /// The block members the host looked for and could not find or fill.
    pub missing: Vec<String>,
    /// The plain uniforms and attributes the host cannot set or feed.
    pub interface: Vec<String>,
    /// Why it did not build.
    pub error: Option<String>,
}

/// The course shaders in the state report.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CourseState {
    /// The folder.
    pub dir: String,
    /// Each program built or failed so far (programs are built when first
    /// drawn with).
    pub programs: Vec<CourseProgramState>,
    /// How the files were read, as `file: note` (a name in another letter
    /// case, an encoding other than UTF-8, …).
    pub notes: Vec<String>,
}

impl CourseState {
    /// The report of the course shaders `app` draws with, if any.
    pub fn of(app: &App) -> Option<Self> {
        let report = app.renderer.course_report()?;
        let programs = CourseProgram::ALL
            .into_iter()
            .filter_map(|p| {
                if let Some(built) = report.programs.iter().find(|b| b.program == p) {
                    return Some(CourseProgramState {
                        program: p.label(),
                        built: true,
                        missing: built.missing.clone(),
                        interface: built.interface.clone(),
                        error: None,
                    });
                }
                report
                    .failed
                    .iter()
                    .find(|(f, _)| *f == p)
                    .map(|(_, e)| CourseProgramState {
                        program: p.label(),
                        built: false,
                        missing: Vec::new(),
                        interface: Vec::new(),
                        error: Some(e.clone()),
                    })
            })
            .collect();
        let notes = app
            .renderer
            .course_shaders()
            .map(|s| {
                s.notes()
                    .into_iter()
                    .map(|n| format!("{}: {}", n.file, n.text))
                    .collect()
            })
            .unwrap_or_default();
        Some(Self {
            dir: report.dir,
            programs,
            notes,
        })
    }
}
