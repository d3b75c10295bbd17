//! lueur: a scene engine and viewer for learning, teaching and measuring
//! classic real-time illumination and texturing — Gouraud and Phong
//! shading, Phong and Blinn highlights, textures that slide, bump mapping,
//! OpenGL and Direct3D spots, and a terrain tessellated from a heightmap.
//!
//! This crate glues the parts: [`app::App`] owns the ECS world, its
//! resources and the renderer, `cli` is the viewer's command line with
//! its window and headless front doors (the browser's is the lueur-web
//! crate, which builds on the rest of this one: everything here but
//! `cli` and the shader watcher builds for `wasm32`), [`script`] the key
//! scripts every front door plays, [`files`] where the files are read,
//! [`stats`] the frame-time statistics the viewer prints and the bench
//! reads back, [`picture`] the picture comparison the tests and the bench
//! measure pictures with, [`course`] the viewer on a course shader folder,
//! [`activity`] what the app is doing for a watcher on another thread,
//! [`grade`] the grader of such a folder against the reference and
//! `class` the grader of a whole class's submissions (native only: it
//! reads zips and starts processes).

pub mod activity;
pub mod app;
pub mod assets;
#[cfg(not(target_arch = "wasm32"))]
pub mod class;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod course;
pub mod files;
pub mod grade;
pub mod hud;
pub mod key_notes;
#[cfg(not(target_arch = "wasm32"))]
pub mod live;
pub mod picture;
pub mod scene_load;
pub mod script;
pub mod stats;
#[cfg(not(target_arch = "wasm32"))]
pub mod watch;

pub use app::{App, AppError, AppOptions};
