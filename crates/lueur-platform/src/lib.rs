//! Where frames get shown: a headless EGL context (no window, no X
//! server), or a winit window with a glutin context. This crate only
//! makes contexts and turns window events into lueur's [`InputEvent`]s;
//! it knows nothing of the scene, and the GL calls it needs live in
//! lueur-gl.
#![forbid(unsafe_code)]

pub mod input;
pub mod window;

pub use input::InputTranslator;
pub use lueur_core::InputEvent;
pub use lueur_gl::context::{DevicePreference, Headless, create_headless};
pub use window::{Flow, WindowApp, WindowOptions, run_window};
