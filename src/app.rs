//! The application: the world, its resources and the renderer, and the
//! frame loop that ties them — input, systems in their fixed order,
//! extraction, upload and draw. Every front door (window, headless, the
//! browser's page) and the tests drive this one type.

use std::path::PathBuf;
use std::sync::Arc;

use glam::UVec2;
use hecs::World;
use lueur_core::Command;
use lueur_core::InputEvent;
use lueur_core::extract::{FrameData, extract_frame};
use lueur_core::render_config::{RenderChoices, RenderConfig, ShaderMode};
use lueur_core::settings::TerrainMesh;
use lueur_core::systems::{Requests, split_command, toggle_mode};

use crate::scene_load::SceneEntities;
use lueur_core::systems::{Resources, update};
use lueur_gl::{Renderer, ShaderLibrary, Target};

mod start;
mod state;

use start::{first_selected, load_world};
pub use state::{AppState, GlState, ShaderState};

use crate::activity::Activity;
use crate::assets::MeshDetail;
use crate::files::Files;
use crate::key_notes::KeyNotes;

/// Where the application finds its files.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AppOptions {
    /// The asset folder (textures, models).
    pub assets_dir: PathBuf,
    /// The shader folder; `None` uses the shaders built into the binary.
    pub shader_dir: Option<PathBuf>,
    /// Resolution of the generated meshes.
    pub detail: MeshDetail,
    /// A scene to show instead of the TP scene.
    pub scene: Option<SceneSource>,
    /// A key whose mode the right half of the view shows (overrides the
    /// scene's `split`).
    pub split: Option<String>,
    /// Force the shaders' mode (default: the renderer's choice for the
    /// driver for the TP, specialised programs for a scene).
    pub shader_mode: Option<ShaderMode>,
    /// A course shader folder to draw the lit models and the terrain with
    /// (see [`crate::course`]).
    pub course_shaders: Option<PathBuf>,
    /// What the terrain is drawn from at start, instead of the scene's
    /// choice (a context without tessellation shaders has only the grid).
    pub terrain_mesh: Option<TerrainMesh>,
    /// Where the assets and the scene are read: the disk, or in a browser
    /// the files the page fetched. With files in memory the shaders are
    /// not read by the app either: `v` is left to the front door.
    pub files: Files,
    /// Samples per pixel to start with (`--msaa`; default: see
    /// [`default_msaa_samples`]).
    pub msaa: Option<u32>,
    /// Draw the lit meshes with the texel-only program (`--floor`; see
    /// [`lueur_core::RenderConfig::floor`]).
    pub floor: bool,
    /// Where the app says what it is doing, for a watcher (the headless
    /// run's time limit).
    pub activity: Activity,
}

impl Default for AppOptions {
    fn default() -> Self {
        let shaders = crate::assets::default_shader_dir();
        Self {
            assets_dir: crate::assets::default_assets_dir(),
            shader_dir: shaders.is_dir().then_some(shaders),
            detail: MeshDetail::default(),
            scene: None,
            split: None,
            shader_mode: None,
            course_shaders: None,
            terrain_mesh: None,
            files: Files::disk(),
            msaa: None,
            floor: false,
            activity: Activity::default(),
        }
    }
}

/// The multisampling a driver starts with: none on a software rasteriser,
/// where 4× costs two to nine times the frame (the bench measures it),
/// 4× (or the driver's most, if fewer) on a GPU, where it is cheap.
pub fn default_msaa_samples(settings: &lueur_core::Settings, driver: &lueur_gl::DriverInfo) -> u32 {
    if driver.is_software() {
        return 1;
    }
    settings
        .msaa_choices()
        .into_iter()
        .filter(|&n| n <= 4)
        .max()
        .unwrap_or(1)
}

/// Where a scene comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneSource {
    /// A RON scene file.
    File(PathBuf),
    /// An OBJ model, fitted to the view, under the TP's lights.
    Obj(PathBuf),
}

/// How near the split view's line (in pixels) a drag grabs it.
const SPLIT_LINE_GRAB_PIXELS: f32 = 6.0;

/// Why the application could not start.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// The asset folder is missing. Said without a front door's option:
    /// the command line checks its folder before, in its own terms.
    #[error("asset folder not found: {0}")]
    NoAssets(PathBuf),
    /// A shader problem at start-up.
    #[error(transparent)]
    Shader(#[from] lueur_gl::ShaderError),
    /// A GL object could not be made.
    #[error("{0}")]
    Gl(String),
    /// The scene file could not be read or is wrong.
    #[error("{0}")]
    Scene(String),
    /// The driver does not take the samples asked for.
    #[error("--msaa: {0}")]
    Msaa(String),
}

/// The running viewer.
pub struct App {
    /// The entities.
    pub world: World,
    /// Settings, camera, time, input.
    pub res: Resources,
    /// The entities the viewer drives (model, lights, terrain).
    pub scene: SceneEntities,
    /// The renderer.
    pub renderer: Renderer,
    /// The last extracted frame.
    pub frame: FrameData,
    /// Warnings for the user (missing textures, shader errors).
    pub messages: Vec<String>,
    /// The render options that are not settings, built with the
    /// settings into each frame's config ([`RenderConfig::new`]): the
    /// driver's choices ([`lueur_gl::render_choices_for_driver`]),
    /// specialised programs for a scene, and what `--shader-mode` and
    /// `--floor` force.
    pub render: RenderChoices,
    /// What commands do differently here, shown beside their keys.
    pub key_notes: KeyNotes,
    reloads_shaders: bool,
    /// What the input asked since the last frame (the key script's
    /// requests wait for the first), acted on or handed to the front
    /// door by [`Self::frame`].
    requests: Requests,
    /// What the app is doing, said before each step that may take long.
    pub activity: Activity,
    viewport: UVec2,
    shader_reloads: u32,
    /// The mode the right half of a split view toggles.
    pub(crate) split: Option<Command>,
    /// The pass that sets a course folder's picture against lueur's
    /// reference (F9), made when first needed.
    compare: Option<lueur_gl::compare::ComparePass>,
}

impl App {
    /// Loads the assets and builds the TP scene on a current context.
    pub fn new(gl: Arc<glow::Context>, options: &AppOptions) -> Result<Self, AppError> {
        if !options.files.is_dir(&options.assets_dir) {
            return Err(AppError::NoAssets(options.assets_dir.clone()));
        }
        let shaders = match &options.shader_dir {
            Some(dir) => ShaderLibrary::from_dir(dir)?,
            None => ShaderLibrary::embedded(),
        };
        let mut renderer = Renderer::new(gl, shaders)?;
        let mut render = lueur_gl::render_choices_for_driver(&renderer.limits().driver);
        let mut messages = Vec::new();
        let mut world = World::new();
        let mut res = Resources::default();
        res.settings.max_tess_level = renderer.limits().max_tess_gen_level;
        res.settings.clamp_tess_levels();
        let key_notes = KeyNotes::for_limits(renderer.limits());
        res.settings.max_samples = renderer.limits().max_samples;
        res.settings.msaa_samples = match options.msaa {
            Some(n) => res.settings.check_msaa(n).map_err(AppError::Msaa)?,
            None => default_msaa_samples(&res.settings, &renderer.limits().driver),
        };
        let loaded = load_world(options, &mut renderer, &mut world, &mut res, &mut messages)?;
        if loaded.scene_file {
            // A scene pays only for what it declares: programs are
            // specialised to the features its entities use.
            render.shader_mode = ShaderMode::Specialized;
        }
        let (scene, split) = (loaded.entities, loaded.split);
        if let Some(mode) = options.shader_mode {
            render.shader_mode = mode;
        }
        render.floor = options.floor;
        if let Some(mesh) = options.terrain_mesh {
            res.settings.terrain_mesh = mesh;
        }
        let split = match options.split.clone().or(split) {
            Some(k) => Some(split_command(&k).map_err(AppError::Scene)?),
            None => None,
        };
        let mut app = Self {
            world,
            res,
            scene,
            renderer,
            frame: FrameData::default(),
            messages,
            render,
            key_notes,
            reloads_shaders: !options.files.is_memory(),
            requests: Requests::default(),
            activity: options.activity.clone(),
            viewport: UVec2::new(1, 1),
            shader_reloads: 0,
            split,
            compare: None,
        };
        if let Some(dir) = &options.course_shaders {
            app.set_course_shaders(Some(lueur_gl::CourseShaders::from_dir(dir)?))?;
        }
        // Apply the selection and animation systems once so the first
        // frame shows the scene's state, and build its programs now: one
        // of lueur's shaders that does not compile is a start-up error; a
        // course shader is the user's work in progress, reported while the
        // viewer runs.
        app.step(0.0);
        app.extract();
        app.activity
            .set(format!("building {}", app.programs_of(&app.frame)));
        if let Err(e) = app.renderer.prepare(&app.frame, false) {
            if app.renderer.course_shaders().is_none() {
                return Err(e.into());
            }
            app.messages.push(format!("course shaders: {e}"));
        }
        Ok(app)
    }

    /// The model the object keys act on and the panel and the state
    /// report describe: the first [`Selected`](lueur_core::Selected)
    /// entity (the TP's model, or a scene's first object that spins).
    pub fn model(&self) -> Option<hecs::Entity> {
        first_selected(&self.world)
    }

    /// Queues input for the next step; a command unavailable here is
    /// refused with a message instead (see [`KeyNotes`]). In the split
    /// view of F9, a left drag that starts on the line moves the line.
    pub fn push_input(&mut self, event: InputEvent) {
        let event = self.split_line_drag(event);
        match self.key_notes.refusal(&event) {
            Some(m) => self.messages.push(m),
            None => self.res.input.events.push(event),
        }
    }

    /// A left drag from the split view's line (within a few pixels) as
    /// the line's new place; any other input as it is.
    fn split_line_drag(&self, event: InputEvent) -> InputEvent {
        let InputEvent::Drag {
            button: lueur_core::commands::MouseButton::Left,
            dx,
            from: Some((x, _)),
            ..
        } = event
        else {
            return event;
        };
        let Some(lueur_gl::compare::Composite::Split { x: line }) = self.composite() else {
            return event;
        };
        if (x - line).abs() > SPLIT_LINE_GRAB_PIXELS {
            return event;
        }
        let width = self.viewport.x.max(1) as f32;
        InputEvent::Set(lueur_core::SetValue::CompareSplit((x + dx) / width))
    }

    /// What the view sets against lueur's reference (F9), if anything: a
    /// course folder draws and the student asked for a comparison.
    pub fn composite(&self) -> Option<lueur_gl::compare::Composite> {
        use lueur_core::settings::CompareView;
        self.renderer.course_shaders()?;
        let s = &self.res.settings;
        match s.compare {
            CompareView::Yours => None,
            CompareView::Split => Some(lueur_gl::compare::Composite::Split {
                x: s.compare_split.clamp(0.0, 1.0) * self.viewport.x as f32,
            }),
            CompareView::Difference => Some(lueur_gl::compare::Composite::Difference),
        }
    }

    /// Sets the size the mouse, the projection and the next frame use.
    pub fn set_viewport(&mut self, width: u32, height: u32) {
        self.viewport = UVec2::new(width, height);
    }

    /// The current viewport.
    pub fn viewport(&self) -> UVec2 {
        self.viewport
    }

    /// One frame, the same for every front door (window, headless, the
    /// browser's page): the systems for `delta_secs`, the requests acted
    /// on, and the frame drawn into `target` at its size (`None`: time
    /// passes and nothing is drawn, for a headless run's frames that are
    /// neither shown nor timed). Returns the requests that are the front
    /// door's: quitting, screenshots, and a shader reload where the app's
    /// files are in memory (a browser's page fetches them and calls
    /// [`Self::reload_shaders_from`]); with its files on disk the app has
    /// reloaded the shaders itself.
    pub fn frame(&mut self, delta_secs: f64, target: Option<Target<'_>>) -> Requests {
        if let Some(t) = target {
            let (w, h) = t.size();
            self.set_viewport(w, h);
        }
        let step = self.step(delta_secs);
        let mut requests = std::mem::take(&mut self.requests) | step;
        if requests.reload_shaders && self.reloads_shaders {
            self.reload_shaders();
            requests.reload_shaders = false;
        }
        if let Some(t) = target {
            let start = web_time::Instant::now();
            self.render(t);
            // The driver compiles a program when it is first drawn with:
            // the frame that waited for a slow one says which it was.
            self.note_frame_time(start.elapsed().as_secs_f64());
        }
        requests
    }

    /// Runs the systems for `delta_secs` and returns what the input asked;
    /// nothing is acted on, and nothing drawn (see [`Self::frame`]).
    pub fn step(&mut self, delta_secs: f64) -> Requests {
        self.res.input.viewport = self.viewport;
        let requests = update(&mut self.world, &mut self.res, delta_secs);
        if !self.renderer.limits().tessellation
            && self.res.settings.terrain_mesh == TerrainMesh::Tessellation
        {
            // A scene file may ask for it; the context cannot.
            self.res.settings.terrain_mesh = TerrainMesh::Grid;
        }
        requests
    }

    /// Keeps what steps outside a frame asked (the key script's), for
    /// the next [`Self::frame`] to act on.
    pub fn keep_requests(&mut self, requests: Requests) {
        self.requests |= requests;
    }

    /// The config a frame drawn with `settings` gets: the one place it
    /// is built.
    fn config_for(&self, settings: &lueur_core::Settings) -> RenderConfig {
        RenderConfig::new(settings, self.render)
    }

    /// Reloads the shaders; on error the last good programs stay and the
    /// message is kept for the HUD.
    pub fn reload_shaders(&mut self) -> bool {
        let result = self.renderer.reload_shaders();
        self.reloaded(result)
    }

    /// Rebuilds the programs from shader files read by the front door
    /// (`(file name, text)`, or why they could not be read), with the
    /// messages of [`Self::reload_shaders`].
    pub fn reload_shaders_from(&mut self, sources: Result<Vec<(String, String)>, String>) -> bool {
        let result = sources
            .map_err(lueur_gl::ShaderError::Gl)
            .and_then(|files| {
                for (name, text) in &files {
                    self.renderer.shaders_mut().set_source(name, text);
                }
                self.renderer.rebuild_programs()
            });
        self.reloaded(result)
    }

    fn reloaded(&mut self, result: Result<(), lueur_gl::ShaderError>) -> bool {
        match result {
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
            self.config_for(&self.res.settings),
            &mut self.frame,
        );
    }

    /// Extracts and draws the frame into `target`. With a split view, the
    /// left half shows the current modes and the right half the same
    /// scene with the split key's mode toggled.
    pub fn render(&mut self, target: Target<'_>) {
        if let Some(how) = self.composite() {
            self.render_compared(how, target);
            return;
        }
        let Some(command) = self.split else {
            self.extract();
            self.say_drawing();
            self.renderer.render(&self.frame, target);
            return;
        };
        let full = self.viewport;
        let left = UVec2::new(full.x / 2, full.y);
        let right = UVec2::new(full.x - left.x, full.y);
        let mut other = self.res.settings.clone();
        toggle_mode(&mut other, command);
        for (settings, size, origin) in [
            (self.res.settings.clone(), left, UVec2::ZERO),
            (other, right, UVec2::new(left.x, 0)),
        ] {
            extract_frame(
                &self.world,
                &settings,
                &self.res.camera,
                &self.res.light_model,
                size,
                self.config_for(&settings),
                &mut self.frame,
            );
            self.frame.origin = origin;
            self.say_drawing();
            self.renderer.render(&self.frame, target);
        }
    }

    /// Draws the student's picture and lueur's reference of the same frame
    /// and shows them as `how` says (F9). A split view of modes is not
    /// drawn meanwhile: the comparison takes the whole view.
    fn render_compared(&mut self, how: lueur_gl::compare::Composite, target: Target<'_>) {
        self.extract();
        self.say_drawing();
        if self.compare.is_none() {
            match lueur_gl::compare::ComparePass::new(self.renderer.gl()) {
                Ok(p) => self.compare = Some(p),
                Err(e) => {
                    self.messages.push(format!("F9: {e}; showing your picture"));
                    self.res.settings.compare = lueur_core::settings::CompareView::Yours;
                    self.renderer.render(&self.frame, target);
                    return;
                }
            }
        }
        let Some(pass) = self.compare.as_mut() else {
            return;
        };
        let (w, h) = (self.viewport.x, self.viewport.y);
        match pass.targets(w, h) {
            Ok((yours, reference)) => {
                self.renderer.render(&self.frame, Target::Offscreen(yours));
                self.renderer
                    .render_reference(&self.frame, Target::Offscreen(reference));
                pass.compose(how, target);
            }
            Err(e) => {
                self.messages.push(format!("F9: {e}; showing your picture"));
                self.res.settings.compare = lueur_core::settings::CompareView::Yours;
                self.renderer.render(&self.frame, target);
            }
        }
    }

    /// Says which programs the frame about to be drawn uses.
    fn say_drawing(&self) {
        self.activity
            .set(format!("drawing with {}", self.programs_of(&self.frame)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multisampling_starts_off_on_a_software_rasteriser_and_at_4x_on_a_gpu() {
        let driver = |renderer: &str| lueur_gl::DriverInfo {
            vendor: "v".into(),
            renderer: renderer.into(),
            version: "4.6".into(),
            gl: lueur_gl::GlVersion { major: 4, minor: 6 },
            profile: lueur_gl::ContextProfile::Core,
            glsl: "4.60".into(),
        };
        let with_max = |max_samples| lueur_core::Settings {
            max_samples,
            ..lueur_core::Settings::default()
        };
        let llvmpipe = driver("llvmpipe (LLVM 15.0.6, 256 bits)");
        let gpu = driver("NVIDIA GeForce RTX 3060");
        assert_eq!(default_msaa_samples(&with_max(4), &llvmpipe), 1);
        assert_eq!(default_msaa_samples(&with_max(32), &gpu), 4);
        assert_eq!(default_msaa_samples(&with_max(2), &gpu), 2);
        assert_eq!(default_msaa_samples(&with_max(0), &gpu), 1);
    }
}
