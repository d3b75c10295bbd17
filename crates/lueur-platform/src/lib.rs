//! The window: a winit window and its event loop, which measures frame
//! time, presents, and turns window events into lueur's [`InputEvent`]s.
//! It knows nothing of the scene. The window's OpenGL context comes from
//! lueur-gl's `WindowContext` (context creation needs `unsafe`, which only
//! lueur-gl has); so does a headless context, `lueur_gl::create_headless`.
//! In a browser (`wasm32`) only the event translation builds: the page's
//! front door (lueur-web) runs winit's web event loop itself.
#![forbid(unsafe_code)]

pub mod input;
#[cfg(not(target_arch = "wasm32"))]
pub mod window;

pub use input::InputTranslator;
pub use lueur_core::InputEvent;
#[cfg(not(target_arch = "wasm32"))]
pub use window::{Flow, GlInterface, WindowApp, WindowOptions, run_window};
