//! lueur's OpenGL layer: contexts, shader programs, meshes, textures,
//! framebuffers, readback and the renderer that turns a frame's plain
//! data into pixels.
//!
//! This is the only crate that owns GL objects and the only one with
//! `unsafe` (each block says why it is sound), so it is also where every
//! context is made: `create_headless` without a window,
//! `WindowContext::new` on a window that lueur-platform opens, and in a
//! browser `webgl::create_webgl2` on a page's canvas. It reads
//! lueur-core's frame data and lueur-mesh's CPU data, and never touches
//! the ECS world.

pub mod compare;
pub mod context;
pub mod dialect;
pub mod mesh;
pub mod probe;
pub mod renderer;
pub mod shader;
pub mod target;
pub mod texture;
#[cfg(target_arch = "wasm32")]
pub mod webgl;

pub use context::{ContextProfile, DevicePreference, DriverInfo, GlVersion, MIN_GL};
#[cfg(not(target_arch = "wasm32"))]
pub use context::{Headless, WindowContext, create_headless};
pub use dialect::Dialect;
pub use probe::{Faces, Probe, ProbePixel};
pub use renderer::course::{
    CourseProgram, CourseReport, CourseShaders, CourseTerrainCapture, FileState, SourceNote,
    TessPrimitives,
};
pub use renderer::{
    BlockSizes, DriverLimits, Renderer, SrgbEncoding, TerrainVertex, render_choices_for_driver,
    shader_mode_for_driver,
};
pub use shader::{Bindings, GLSL_VERSION, MAX_SHADER_FILE_BYTES, ShaderError, ShaderLibrary};
pub use target::{Aov, ColorFormat, Offscreen, OffscreenSpec, Target, read_default_rgba8};
