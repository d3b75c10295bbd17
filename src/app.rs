//! The application: the world, its resources and the renderer, and the
//! frame loop that ties them — input, systems in their fixed order,
//! extraction, upload and draw. Both front doors (window and headless)
//! and the tests drive this one type.

use std::path::PathBuf;
use std::sync::Arc;

use glam::UVec2;
use hecs::World;
use lueur_core::InputEvent;
use lueur_core::extract::{FrameData, extract_frame};
use lueur_core::scene::{TpScene, spawn_tp_scene};
use lueur_core::state::{StateReport, report};
use lueur_core::systems::{Resources, update};
use lueur_gl::{Renderer, ShaderLibrary, Target};

use crate::assets::{MeshDetail, load_catalog};

/// Where the application finds its files.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AppOptions {
    /// The asset folder (textures, models).
    pub assets_dir: PathBuf,
    /// The shader folder; `None` uses the shaders built into the binary.
    pub shader_dir: Option<PathBuf>,
    /// Resolution of the generated meshes.
    pub detail: MeshDetail,
}

impl Default for AppOptions {
    fn default() -> Self {
        let shaders = crate::assets::default_shader_dir();
        Self {
            assets_dir: crate::assets::default_assets_dir(),
            shader_dir: shaders.is_dir().then_some(shaders),
            detail: MeshDetail::default(),
        }
    }
}

/// Why the application could not start.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// The asset folder is missing.
    #[error("asset folder not found: {0} (pass --assets DIR)")]
    NoAssets(PathBuf),
    /// A shader problem at start-up.
    #[error(transparent)]
    Shader(#[from] lueur_gl::ShaderError),
    /// A GL object could not be made.
    #[error("{0}")]
    Gl(String),
}

/// The running viewer.
pub struct App {
    /// The entities.
    pub world: World,
    /// Settings, camera, time, input.
    pub res: Resources,
    /// The TP scene's entities.
    pub scene: TpScene,
    /// The renderer.
    pub renderer: Renderer,
    /// The last extracted frame.
    pub frame: FrameData,
    /// Warnings for the user (missing textures, shader errors).
    pub messages: Vec<String>,
    viewport: UVec2,
    shader_reloads: u32,
}

impl App {
    /// Loads the assets and builds the TP scene on a current context.
    pub fn new(gl: Arc<glow::Context>, options: &AppOptions) -> Result<Self, AppError> {
        if !options.assets_dir.is_dir() {
            return Err(AppError::NoAssets(options.assets_dir.clone()));
        }
        let shaders = match &options.shader_dir {
            Some(dir) => ShaderLibrary::from_dir(dir)?,
            None => ShaderLibrary::embedded(),
        };
        let mut renderer = Renderer::new(gl, shaders)?;
        let mut messages = Vec::new();
        let catalog = load_catalog(
            &mut renderer,
            &options.assets_dir,
            options.detail,
            &mut messages,
        )
        .map_err(AppError::Gl)?;
        let mut world = World::new();
        let scene = spawn_tp_scene(&mut world, &catalog);
        let mut res = Resources {
            catalog: Some(catalog),
            ..Resources::default()
        };
        res.settings.max_tess_level = renderer.limits().max_tess_gen_level;
        res.settings.clamp_tess_levels();
        let mut app = Self {
            world,
            res,
            scene,
            renderer,
            frame: FrameData::default(),
            messages,
            viewport: UVec2::new(1, 1),
            shader_reloads: 0,
        };
        // Apply the selection and animation systems once so the first
        // frame shows the scene's state.
        app.step(0.0);
        Ok(app)
    }

    /// Queues input for the next step.
    pub fn push_input(&mut self, event: InputEvent) {
        self.res.input.events.push(event);
    }

    /// Sets the size the mouse, the projection and the next frame use.
    pub fn set_viewport(&mut self, width: u32, height: u32) {
        self.viewport = UVec2::new(width, height);
    }

    /// The current viewport.
    pub fn viewport(&self) -> UVec2 {
        self.viewport
    }

    /// Runs the systems for `delta_secs`, then a shader reload if `v` asked.
    pub fn step(&mut self, delta_secs: f64) {
        self.res.input.viewport = self.viewport;
        update(&mut self.world, &mut self.res, delta_secs);
        if std::mem::take(&mut self.res.settings.reload_requested) {
            self.reload_shaders();
        }
    }

    /// Reloads the shaders; on error the last good programs stay and the
    /// message is kept for the HUD.
    pub fn reload_shaders(&mut self) -> bool {
        match self.renderer.reload_shaders() {
            Ok(()) => {
                self.shader_reloads += 1;
                log::info!("shaders reloaded");
                self.messages.push("shaders reloaded".into());
                true
            }
            Err(e) => {
                let m = format!("shader reload failed, keeping the previous programs:\n{e}");
                log::error!("{m}");
                self.messages.push(m);
                false
            }
        }
    }

    /// Extracts the frame from the world (no GL).
    pub fn extract(&mut self) {
        extract_frame(
            &self.world,
            &self.res.settings,
            &self.res.camera,
            &self.res.light_model,
            self.viewport,
            &mut self.frame,
        );
    }

    /// Extracts and draws the frame into `target`.
    pub fn render(&mut self, target: Target<'_>) {
        self.extract();
        self.renderer.render(&self.frame, target);
    }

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
            },
            driver: self.renderer.limits().driver.renderer.clone(),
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
}
