//! The viewer with the course's own shaders (`--course-shaders DIR`): the
//! TP scene set to the values the course's C++ skeleton gives its
//! shaders, and the state report of the folder in use.
//!
//! The skeleton's `LightModel.twoSide` is false and its `tempsGlissement`
//! is 0.1 × the seconds of sliding; the lights, the material, the models
//! and their texture coordinates stay lueur's (the host's part of the
//! TP). Leaving the course shaders restores lueur's values.
//!
//! What lueur adds around its own programs and cannot add around the
//! student's is shown unavailable, as the page shows F7: F6's
//! sRGB-correct lighting (a scene's `color_space` or `split` asking for
//! it is told so), and `--floor`, refused with the folder on the command
//! line.

use lueur_core::scene::SLIDE_PER_SEC;
use lueur_core::settings::ColorSpace;
use lueur_core::{Command, TextureSet};
use lueur_gl::{CourseProgram, CourseShaders};

use crate::app::{App, AppError};

/// `tempsGlissement` per second of sliding, as the course's skeleton
/// advances it.
pub const COURSE_SLIDE_PER_SEC: f64 = 0.1;

/// Why sRGB-correct lighting (F6) is not offered with the course's
/// shaders. The decoding and the encoding are the host's, but the dark
/// texels are the shader's: it would test decoded texels and discard
/// other ones, a picture that is not the student's.
pub const COURSE_COLOR_SPACE_NOTE: &str = "sRGB-correct lighting is lueur's programs' only: the course's shaders light the stored 8-bit values, as the course does (decoded texels would change which ones their dark-texel test discards)";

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
        if course {
            self.key_notes
                .unavailable(Command::ToggleColorSpace, COURSE_COLOR_SPACE_NOTE);
            // A scene may have asked for what is not offered here.
            if self.res.settings.color_space == ColorSpace::Srgb {
                self.res.settings.color_space = ColorSpace::Course;
                self.messages.push(format!(
                    "color_space srgb: {COURSE_COLOR_SPACE_NOTE}; drawn in the course's look"
                ));
            }
            if self.split == Some(Command::ToggleColorSpace) {
                self.split = None;
                self.messages.push(format!(
                    "split f6: {COURSE_COLOR_SPACE_NOTE}; the view is not split"
                ));
            }
            self.key_notes.remove(Command::CycleCompare);
        } else {
            self.key_notes.remove(Command::ToggleColorSpace);
            self.key_notes.unavailable(
                Command::CycleCompare,
                crate::key_notes::COMPARE_NEEDS_COURSE,
            );
            self.res.settings.compare = lueur_core::settings::CompareView::Yours;
        }
        let per_sec = if course {
            COURSE_SLIDE_PER_SEC
        } else {
            SLIDE_PER_SEC
        };
        if let Some(model) = self.model() {
            if let Ok(mut t) = self.world.get::<&mut TextureSet>(model) {
                t.slide_per_sec = per_sec;
            }
        }
        Ok(())
    }

    /// Which shaders draw the lit models and the terrain, for the panel.
    pub fn shader_set_line(&self) -> String {
        match self.renderer.course_report() {
            Some(r) => format!("shaders: the course's, from {}", r.dir),
            None => match self.renderer.shaders().dir() {
                Some(d) => format!("shaders: lueur's, from {}", d.display()),
                None => "shaders: lueur's, built into the binary".to_string(),
            },
        }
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
    /// The keys that do nothing with the course's shaders, as `key: why`
    /// (`f6`: sRGB-correct lighting).
    pub unavailable: Vec<String>,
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
            unavailable: app.key_notes.unavailable_lines(),
        })
    }
}
