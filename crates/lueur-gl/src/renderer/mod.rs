//! The renderer: owns every GL object a frame needs and turns a
//! [`FrameData`] into pixels, with the options of the frame's
//! [`RenderConfig`](lueur_core::RenderConfig). A frame builds the
//! programs it lacks, writes once each uniform buffer whose bytes
//! changed, then draws the terrain, the lit meshes and the overlay. With
//! sRGB-correct lighting the lit passes sample the colour textures' sRGB
//! twins and write through `GL_FRAMEBUFFER_SRGB`, which encodes their
//! linear results (or encode in the shader where the colour buffer
//! cannot: a float target, a window without an sRGB framebuffer); the
//! clear colour and the overlay are written as they are in both looks.
//!
//! One concern per file: `interface` (what programs and passes agree on,
//! GL-free: binding points, texture units, block sizes, feedback
//! varyings), `program` (keys, cache, reload, what the driver says of a
//! program), `blocks` (the uniform buffers' layout and upload), `store`
//! (meshes and textures), `meshes`, `terrain` and `overlay` (the passes),
//! `terrain_layout` (the terrain's patch levels and batches, GL-free),
//! `patches` (the tessellated terrain's patch buffer), `terrain_grid` (the
//! terrain subdivided on the CPU, where there are no tessellation
//! shaders), `feedback` (a transform-feedback buffer), `capture` (what the
//! shaders computed, read back), `timer` (GPU time) and `course` (a course
//! shader folder, drawn in place of the lit programs). Every GL object is
//! freed when the renderer is dropped, which must happen while its context
//! is still current.
//!
//! On WebGL2 the renderer does without what it lacks, visibly: the
//! terrain is always the CPU grid, and the wireframe is drawn from line
//! primitives (each mesh keeps its edges) instead of `glPolygonMode`.

mod blocks;
mod capture;
pub mod course;
mod features;
mod feedback;
mod interface;
mod meshes;
mod msaa;
mod overlay;
mod patches;
mod program;
mod store;
mod terrain;
mod terrain_grid;
mod terrain_layout;
mod timer;

use std::sync::Arc;

use glow::HasContext;
use lueur_core::extract::FrameData;
use lueur_core::settings::ColorSpace;
use lueur_core::{RenderChoices, TextureId};

pub use capture::TerrainVertex;
pub use features::shader_mode_for_driver;
pub use interface::BlockSizes;
pub use program::SrgbEncoding;

use crate::context::DriverInfo;
use crate::dialect::Dialect;
use crate::shader::{Program, ShaderError, ShaderLibrary};
use crate::target::{AOV_COUNT, Target};
use blocks::UniformBuffers;
use msaa::MsaaBuffer;
use overlay::Overlay;
use patches::TerrainPatches;
use program::{Output, ProgramCache, ProgramKey};
use store::Store;
use terrain_grid::TerrainGrid;
use timer::GpuTimer;

/// The highest level of the terrain's CPU grid where there are no
/// tessellation shaders: 64, the `GL_MAX_TESS_GEN_LEVEL` every OpenGL 4
/// driver must allow at least, so the levels reach as far as on the desktop.
pub const GRID_MAX_LEVEL: u32 = 64;

/// What the driver allows.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DriverLimits {
    /// `GL_MAX_TESS_GEN_LEVEL`, or [`GRID_MAX_LEVEL`] without
    /// tessellation shaders.
    pub max_tess_gen_level: u32,
    /// The shaders' dialect.
    pub dialect: Dialect,
    /// Tessellation shaders exist (not on WebGL2).
    pub tessellation: bool,
    /// `glPolygonMode` exists (not on WebGL2); without it the wireframe
    /// is drawn from line primitives.
    pub polygon_mode: bool,
    /// `GL_MAX_SAMPLES`.
    pub max_samples: u32,
    /// `GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT`.
    pub ubo_offset_alignment: u32,
    /// The fewest of `GL_MAX_VARYING_COMPONENTS`,
    /// `GL_MAX_VERTEX_OUTPUT_COMPONENTS` and
    /// `GL_MAX_FRAGMENT_INPUT_COMPONENTS`: what a vertex shader may hand
    /// the fragment shader.
    pub max_varying_components: u32,
    /// The driver's strings.
    pub driver: DriverInfo,
}

impl DriverLimits {
    /// Reads the limits from the current context.
    pub fn query(gl: &glow::Context) -> Self {
        let dialect = Dialect::of(gl);
        let desktop = dialect == Dialect::Glsl410;
        // SAFETY: GetIntegerv with enums valid on this kind of context.
        unsafe {
            Self {
                max_tess_gen_level: if desktop {
                    gl.get_parameter_i32(glow::MAX_TESS_GEN_LEVEL).max(1) as u32
                } else {
                    GRID_MAX_LEVEL
                },
                dialect,
                tessellation: dialect.has_tessellation(),
                polygon_mode: desktop,
                max_samples: gl.get_parameter_i32(glow::MAX_SAMPLES).max(0) as u32,
                ubo_offset_alignment: gl
                    .get_parameter_i32(glow::UNIFORM_BUFFER_OFFSET_ALIGNMENT)
                    .max(1) as u32,
                max_varying_components: [
                    glow::MAX_VARYING_COMPONENTS,
                    glow::MAX_VERTEX_OUTPUT_COMPONENTS,
                    glow::MAX_FRAGMENT_INPUT_COMPONENTS,
                ]
                .into_iter()
                .map(|e| gl.get_parameter_i32(e).max(0) as u32)
                .min()
                .unwrap_or(0),
                driver: DriverInfo::query(gl),
            }
        }
    }
}

/// The render choices a driver runs best ([`shader_mode_for_driver`]),
/// and flat inputs on a software rasteriser, where a block read in a
/// fragment shader is a gather with a bounds check per lane and a flat
/// input one load; no floor.
pub fn render_choices_for_driver(driver: &DriverInfo) -> RenderChoices {
    RenderChoices {
        shader_mode: shader_mode_for_driver(driver),
        flat_inputs: driver.is_software(),
        floor: false,
    }
}

/// What the last frame cost on the CPU side and wrote.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RenderStats {
    /// Seconds spent building and writing the uniform buffers.
    pub upload_secs: f64,
    /// Bytes written to uniform buffers (a buffer whose bytes did not
    /// change is not written).
    pub uniform_bytes: usize,
    /// Uniform-buffer writes made.
    pub uniform_writes: u32,
    /// Draw calls issued.
    pub draw_calls: u32,
    /// Texture binds made for the meshes.
    pub texture_binds: u32,
    /// Mesh draws whose hidden back faces were culled.
    pub culled_draws: u32,
}

/// Draws frames.
pub struct Renderer {
    gl: Arc<glow::Context>,
    shaders: ShaderLibrary,
    programs: ProgramCache,
    last_error: Option<String>,
    store: Store,
    blocks: UniformBuffers,
    overlay: Overlay,
    patches: TerrainPatches,
    grid: TerrainGrid,
    timer: GpuTimer,
    limits: DriverLimits,
    stats: RenderStats,
    last_mesh_program: Option<glow::Program>,
    course: Option<course::CourseHost>,
    msaa: MsaaBuffer,
    /// A single-sampled buffer between the multisampled one and a window
    /// multisampled otherwise (a blit needs equal sample counts).
    bridge: MsaaBuffer,
    /// Whether the window's framebuffer encodes sRGB, asked once.
    default_srgb: Option<bool>,
    /// Where the last frame encoded sRGB-correct lighting.
    last_srgb: Option<SrgbEncoding>,
}

fn gl_err(e: String) -> ShaderError {
    ShaderError::Gl(e)
}

/// Makes `p` current and sets its camera matrices.
fn set_camera(gl: &glow::Context, p: &Program, frame: &FrameData) {
    // SAFETY: uniforms of the program made current here.
    unsafe {
        gl.use_program(Some(p.raw));
        gl.uniform_matrix_4_f32_slice(p.matr_visu.as_ref(), false, &frame.view.to_cols_array());
        gl.uniform_matrix_4_f32_slice(
            p.matr_proj.as_ref(),
            false,
            &frame.projection.to_cols_array(),
        );
    }
}

impl Renderer {
    /// Creates the renderer and builds the overlay's program. Fails when
    /// the shaders do not compile: there is nothing to fall back on yet.
    pub fn new(gl: Arc<glow::Context>, shaders: ShaderLibrary) -> Result<Self, ShaderError> {
        let mut r = Self {
            shaders,
            programs: ProgramCache::default(),
            last_error: None,
            store: Store::new(&gl).map_err(gl_err)?,
            blocks: UniformBuffers::new(&gl).map_err(gl_err)?,
            overlay: Overlay::new(&gl).map_err(gl_err)?,
            patches: TerrainPatches::new(&gl).map_err(gl_err)?,
            grid: TerrainGrid::default(),
            timer: GpuTimer::new(&gl),
            limits: DriverLimits::query(&gl),
            stats: RenderStats::default(),
            last_mesh_program: None,
            course: None,
            msaa: MsaaBuffer::new(&gl),
            bridge: MsaaBuffer::new(&gl),
            default_srgb: None,
            last_srgb: None,
            gl,
        };
        r.ensure_program(ProgramKey::Unlit)?;
        Ok(r)
    }

    /// The GL context.
    pub fn gl(&self) -> &Arc<glow::Context> {
        &self.gl
    }

    /// What the driver allows.
    pub fn limits(&self) -> &DriverLimits {
        &self.limits
    }

    /// The shader sources.
    pub fn shaders(&self) -> &ShaderLibrary {
        &self.shaders
    }

    /// The shader sources, for editing before a [`Self::rebuild_programs`].
    pub fn shaders_mut(&mut self) -> &mut ShaderLibrary {
        &mut self.shaders
    }

    /// The error of the last failed build, cleared by a good rebuild.
    pub fn last_error(&self) -> Option<&str> {
        self.last_error.as_deref()
    }

    /// Whether the lit fragment shaders of a frame of `lights` lights can
    /// take what they read from the blocks from flat inputs: whether the
    /// inputs fit the driver's limit. A frame whose config asks for them
    /// ([`lueur_core::RenderConfig::flat_inputs`]) gets them where they fit.
    pub fn flat_inputs_fit(&self, lights: usize) -> bool {
        interface::flat_inputs_fit(lights, self.limits.max_varying_components)
    }

    /// Whether `frame` is drawn with flat inputs.
    pub(crate) fn uses_flat_inputs(&self, frame: &FrameData) -> bool {
        frame.config.flat_inputs && self.flat_inputs_fit(frame.light_count)
    }

    /// What the last frame cost and wrote.
    pub fn stats(&self) -> RenderStats {
        self.stats
    }

    /// The GL name of the program that drew the last frame's first mesh
    /// (tests use it to see whether a reload replaced it).
    pub fn main_program_id(&self) -> Option<glow::Program> {
        self.last_mesh_program
    }

    /// Where the last frame drawn with sRGB-correct lighting had its
    /// results encoded (`None` after a frame in the course's look).
    pub fn srgb_encoding(&self) -> Option<SrgbEncoding> {
        self.last_srgb
    }

    /// Whether `target`'s colour buffer encodes sRGB itself (with
    /// `GL_FRAMEBUFFER_SRGB`): the 8-bit offscreen targets do, float ones
    /// do not, and the window's framebuffer is asked once.
    fn target_encodes(&mut self, target: Target<'_>) -> bool {
        match target {
            Target::Offscreen(o) => o.encodes_srgb(),
            Target::Default { .. } => *self
                .default_srgb
                .get_or_insert_with(|| default_framebuffer_is_srgb(&self.gl)),
        }
    }

    /// Draws a frame. A zero-sized target draws nothing. A frame whose
    /// config asks for multisampling is drawn into the renderer's
    /// multisampled buffer and resolved into `target` (see `msaa`).
    pub fn render(&mut self, frame: &FrameData, target: Target<'_>) {
        let (tw, th) = target.size();
        let w = frame.viewport.x.min(tw.saturating_sub(frame.origin.x));
        let h = frame.viewport.y.min(th.saturating_sub(frame.origin.y));
        if w == 0 || h == 0 {
            return;
        }
        let Some(samples) =
            msaa::samples_for(frame.config.msaa_samples, target, self.limits.max_samples)
        else {
            self.render_into(frame, target, w, h);
            return;
        };
        match self.msaa.take(target, samples) {
            Ok(buffer) => {
                self.render_into(frame, Target::Offscreen(&buffer), w, h);
                // Encoded samples are averaged in linear light where the
                // target can encode the average again.
                let linear = self.last_srgb == Some(SrgbEncoding::Framebuffer)
                    && self.target_encodes(target);
                let multisampled_window =
                    matches!(target, Target::Default { samples: s, .. } if s > 1);
                if samples > 1 && multisampled_window {
                    match self.bridge.take(target, 1) {
                        Ok(bridge) => {
                            let via = Target::Offscreen(&bridge);
                            msaa::resolve(&self.gl, &buffer, via, frame, (w, h), linear);
                            msaa::resolve(&self.gl, &bridge, target, frame, (w, h), linear);
                            self.bridge.put(bridge);
                        }
                        Err(e) => self.bridge.report(format!(
                            "{samples}× multisampling into a multisampled window: {e}"
                        )),
                    }
                } else {
                    msaa::resolve(&self.gl, &buffer, target, frame, (w, h), linear);
                }
                self.msaa.put(buffer);
            }
            Err(e) => {
                self.msaa
                    .report(format!("{samples}× multisampling: {e}; drawing without it"));
                self.render_into(frame, target, w, h);
            }
        }
    }

    /// Draws a frame's `w`×`h` rectangle into `target` itself.
    fn render_into(&mut self, frame: &FrameData, target: Target<'_>, w: u32, h: u32) {
        self.store.set_filter(frame.config.texture_filter);
        if self.course.is_some() {
            // The course's programs light the stored values, as the course does.
            self.last_srgb = None;
            self.render_course(frame, target, w, h);
            return;
        }
        let aov = target.has_aov();
        let srgb = frame.config.color_space == ColorSpace::Srgb;
        let flat = self.uses_flat_inputs(frame);
        let out = Output::of(frame, aov, srgb && self.target_encodes(target), flat);
        self.last_srgb = out.srgb;
        if srgb {
            if let Err(e) = self.store.ensure_srgb(colour_textures(frame)) {
                // The textures as stored are still there to draw with.
                log::error!("sRGB texture: {e}");
            }
        }
        // Build what this frame needs before touching the pipeline state.
        if let Err(e) = self.prepare_for(frame, out) {
            log::error!("{e}");
            self.last_error = Some(e.to_string());
        }
        let sizes = self
            .programs
            .get(&ProgramKey::for_block_sizes(
                frame,
                out,
                self.limits.tessellation,
            ))
            .map(|p| p.blocks)
            .unwrap_or_default();
        let gl = Arc::clone(&self.gl);
        begin_frame(&gl, frame, target, w, h);
        let layout = self.upload_blocks(frame, sizes);
        let polygons = if frame.config.wireframe {
            glow::LINE
        } else {
            glow::FILL
        };
        // SAFETY: polygon mode and sRGB encoding are plain state; the
        // encoding is enabled after the clear, so the background is the
        // same in both looks.
        unsafe {
            if self.limits.polygon_mode {
                gl.polygon_mode(glow::FRONT_AND_BACK, polygons);
            }
            if out.srgb == Some(SrgbEncoding::Framebuffer) {
                gl.enable(glow::FRAMEBUFFER_SRGB);
            }
        }
        let timing = self.timer.begin();
        if let Some(t) = &frame.terrain {
            self.draw_terrain(frame, t, &layout, None, out.srgb);
        }
        self.last_mesh_program = frame
            .draws
            .first()
            .and_then(|d| {
                let key = ProgramKey::main(frame, &frame.vars[d.slot as usize].switches, out);
                self.programs.get(&key)
            })
            .map(|p| p.program.raw);
        let counts = self.draw_meshes(frame, &layout, out);
        self.stats.draw_calls = counts.draws + u32::from(frame.terrain.is_some());
        self.stats.texture_binds = counts.texture_binds;
        self.stats.culled_draws = counts.culled;
        // SAFETY: plain state; the overlay writes the colour buffer only.
        unsafe {
            gl.disable(glow::FRAMEBUFFER_SRGB);
            if self.limits.polygon_mode {
                gl.polygon_mode(glow::FRONT_AND_BACK, glow::FILL);
            }
            if aov {
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
            }
        }
        self.draw_overlay(frame);
        if timing {
            self.timer.end();
        }
        // SAFETY: restores the default bindings.
        unsafe {
            gl.bind_vertex_array(None);
            gl.use_program(None);
            if let Target::Offscreen(o) = target {
                gl.draw_buffers(&o.draw_buffers());
                gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            }
        }
    }
}

/// The textures a frame samples as colours (colour and night textures,
/// the terrain's): those that need an sRGB twin in sRGB-correct lighting.
fn colour_textures(frame: &FrameData) -> impl Iterator<Item = TextureId> + '_ {
    frame
        .draws
        .iter()
        .flat_map(|d| [d.color_texture, d.night_texture])
        .chain(frame.terrain.map(|t| t.color_texture))
        .flatten()
}

/// Whether the window's framebuffer (bound as framebuffer 0) stores
/// sRGB. A context without one (headless) answers no.
fn default_framebuffer_is_srgb(gl: &glow::Context) -> bool {
    // SAFETY: a query of the default framebuffer's back buffer; an error
    // (no default framebuffer) leaves the answer 0, which is not SRGB.
    unsafe {
        gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        let encoding = gl.get_framebuffer_attachment_parameter_i32(
            glow::FRAMEBUFFER,
            glow::BACK_LEFT,
            glow::FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING,
        );
        for _ in 0..8 {
            if gl.get_error() == glow::NO_ERROR {
                break;
            }
        }
        encoding == glow::SRGB as i32
    }
}

/// Binds the target, sets the pipeline state every pass starts from and
/// clears the frame's `w`×`h` rectangle.
fn begin_frame(gl: &glow::Context, frame: &FrameData, target: Target<'_>, w: u32, h: u32) {
    // SAFETY: state setting and clears on the current context; the
    // framebuffer bound is the target's.
    unsafe {
        match target {
            Target::Default { .. } => gl.bind_framebuffer(glow::FRAMEBUFFER, None),
            Target::Offscreen(o) => {
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(o.fbo));
                gl.draw_buffers(&o.draw_buffers());
            }
        }
        gl.enable(glow::DEPTH_TEST);
        gl.depth_func(glow::LESS);
        gl.disable(glow::CULL_FACE);
        gl.front_face(glow::CCW);
        gl.disable(glow::BLEND);
        // A panel drawn over the last frame may have left this changed.
        gl.depth_mask(true);
        gl.color_mask(true, true, true, true);
        let (x, y) = (frame.origin.x as i32, frame.origin.y as i32);
        gl.viewport(x, y, w as i32, h as i32);
        // Clear only this frame's rectangle: a split view draws two.
        gl.enable(glow::SCISSOR_TEST);
        gl.scissor(x, y, w as i32, h as i32);
        let c = frame.clear_color;
        gl.clear_color(c[0], c[1], c[2], c[3]);
        gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
        if target.has_aov() {
            for i in 1..=AOV_COUNT as u32 {
                gl.clear_buffer_f32_slice(glow::COLOR, i, &[0.0; 4]);
            }
        }
        gl.disable(glow::SCISSOR_TEST);
    }
}

/// Waits until the GPU has finished every command (`glFinish`), for
/// wall-clock timing where timer queries mean nothing (llvmpipe).
pub fn finish(gl: &glow::Context) {
    // SAFETY: glFinish has no preconditions beyond a current context.
    unsafe { gl.finish() }
}
