//! The pure heart of lueur: ECS components, resources, the systems that
//! update a frame, and the extraction of a frame into plain data and the
//! std140 mirrors of the shaders' uniform blocks.
//!
//! Nothing here touches OpenGL, windows or files: it depends on hecs,
//! glam and bytemuck (plus serde and ron for the state report and the
//! scene files' text) and on no other lueur crate, so every system is
//! tested by building a world and stepping it with a fixed `dt`. The
//! renderer (lueur-gl), the CPU reference (lueur-shading), the window
//! (lueur-platform) and the application build on it; contexts are made
//! by lueur-gl alone.
#![forbid(unsafe_code)]

pub mod camera;
pub mod camera_control;
pub mod commands;
pub mod components;
pub mod extract;
pub mod gpu;
pub mod render_config;
pub mod scene;
pub mod scene_file;
pub mod settings;
pub mod state;
pub mod switches;
pub mod systems;
pub mod terrain_layout;
pub mod time;

pub use camera::Camera;
pub use camera_control::{CameraInput, CameraMotion};
pub use commands::{Command, InputEvent, KEY_TABLE, KeyBinding, Modifiers, MouseButton, SetValue};
pub use components::*;
pub use extract::{DrawItem, FrameData, LineVertex, TerrainDraw};
pub use gpu::{GpuLightModel, GpuLightSource, GpuMaterial, GpuVarsUnif, MAX_LIGHTS};
pub use render_config::{RenderChoices, RenderConfig, ShaderMode};
pub use settings::Settings;
pub use switches::{DrawVars, Switches};
pub use systems::{Input, Requests, Resources};
pub use time::Time;
