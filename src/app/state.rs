//! What `--print-state` prints: the scene and its modes, the shaders,
//! the context and, from a window or a `--stats` run, what the front
//! door measured.

use lueur_core::state::{StateReport, report};

use super::App;

impl App {
    /// The state report of `--print-state`.
    pub fn state(&self) -> AppState {
        AppState {
            scene: report(&self.world, &self.res, self.viewport),
            shaders: ShaderState {
                dir: self
                    .renderer
                    .shaders()
                    .dir()
                    .map(|d| d.display().to_string()),
                reloads: self.shader_reloads,
                last_error: self.renderer.last_error().map(str::to_string),
                mode: self.render.shader_mode.label(),
                floor: self.render.floor,
                set: if self.renderer.course_shaders().is_some() {
                    "course"
                } else {
                    "lueur"
                },
                course: crate::course::CourseState::of(self),
            },
            driver: self.renderer.limits().driver.renderer.clone(),
            gl: GlState::of(&self.renderer.limits().driver),
            frame_times: None,
            window_samples: None,
        }
    }
}

/// The context's side of the state report.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct GlState {
    /// The OpenGL version, e.g. `4.1`.
    pub version: String,
    /// `core` or `compatibility`.
    pub profile: &'static str,
    /// The GLSL version the driver accepts, e.g. `4.10`.
    pub glsl: String,
}

impl GlState {
    fn of(driver: &lueur_gl::DriverInfo) -> Self {
        Self {
            version: driver.gl.to_string(),
            profile: driver.profile.label(),
            glsl: driver.glsl.clone(),
        }
    }
}

/// The shaders' side of the state report.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ShaderState {
    /// The folder they are read from (`None`: built into the binary).
    pub dir: Option<String>,
    /// Successful reloads so far.
    pub reloads: u32,
    /// The error of the last failed build, if the last one failed.
    pub last_error: Option<String>,
    /// How the programs read their switches.
    pub mode: &'static str,
    /// The lit meshes are drawn by the texel-only program (`--floor`).
    pub floor: bool,
    /// Which shaders draw the lit models and the terrain: `lueur` (its
    /// own) or `course` (a course folder, `--course-shaders`).
    pub set: &'static str,
    /// The course folder and its programs, when `set` is `course`.
    pub course: Option<crate::course::CourseState>,
}

/// Everything `--print-state` prints.
#[derive(Clone, Debug, serde::Serialize)]
pub struct AppState {
    /// The scene and its modes.
    #[serde(flatten)]
    pub scene: StateReport,
    /// The shaders.
    pub shaders: ShaderState,
    /// `GL_RENDERER`.
    pub driver: String,
    /// The context's version and profile.
    pub gl: GlState,
    /// With `--stats`, the frame times the run measured (the same numbers
    /// as its statistics line).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frame_times: Option<crate::stats::FrameStats>,
    /// In a window, the samples of its own framebuffer (`GL_SAMPLES`, 0
    /// for none; more with `--msaa-surface`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub window_samples: Option<u32>,
}
