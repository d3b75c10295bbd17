//! The window: a winit window and its event loop, which measures frame
//! time, presents, and turns window events into lueur's [`InputEvent`]s.
//! It knows nothing of the scene. The window's OpenGL context comes from
//! lueur-gl's `WindowContext` (context creation needs `unsafe`, which only
//! lueur-gl has); so does a headless context, `lueur_gl::create_headless`.
#![forbid(unsafe_code)]

pub mod input;
pub mod window;

pub use input::InputTranslator;
pub use lueur_core::InputEvent;
pub use window::{Flow, GlInterface, WindowApp, WindowOptions, run_window};
