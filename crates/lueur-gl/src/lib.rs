//! lueur's OpenGL layer: contexts, shader programs, meshes, textures,
//! framebuffers, readback and the renderer that turns a frame's plain
//! data into pixels.
//!
//! This is the only crate that owns GL objects and the only one with
//! `unsafe` (each block says why it is sound), so it is also where every
//! context is made: [`create_headless`] without a window, and
//! [`WindowContext::new`] on a window that lueur-platform opens. It reads
//! lueur-core's frame data and lueur-mesh's CPU data, and never touches
//! the ECS world.

pub mod context;
pub mod mesh;
pub mod probe;
pub mod renderer;
pub mod shader;
pub mod target;
pub mod texture;

pub use context::{
    ContextProfile, DevicePreference, DriverInfo, GlVersion, Headless, MIN_GL, WindowContext,
    create_headless,
};
pub use probe::{Faces, Probe, ProbePixel};
pub use renderer::course::{CourseProgram, CourseReport, CourseShaders};
pub use renderer::{
    BlockSizes, Features, Limits, Renderer, SrgbEncoding, TerrainVertex, shader_mode_for_driver,
};
pub use shader::{Bindings, GLSL_VERSION, MAX_SHADER_FILE_BYTES, ShaderError, ShaderLibrary};
pub use target::{Aov, ColorFormat, Offscreen, OffscreenSpec, Target, read_default_rgba8};
