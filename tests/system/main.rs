//! System tests: the whole engine on a headless OpenGL 4.5 context
//! (Mesa llvmpipe, no window, no X server). Each test makes its own
//! context on its own thread (or runs the viewer, which makes its own),
//! so the tests run in parallel; pictures are checked with
//! `lueur::picture` against the CPU reference of the same formulas or the
//! stored pictures of `tests/references/`, layouts against the driver's
//! answers, captured vertex data against the CPU. The real-window test is
//! ignored unless asked for (`-- --ignored`).

mod budget;
mod bump_spots;
mod docs;
mod extremes;
mod illumination;
mod layout;
mod minimal;
mod reload;
mod scenes;
mod srgb;
mod support;
mod terrain;
mod textures;
mod viewer_cli;
mod window;
