//! System tests: the whole engine on a headless OpenGL 4.5 context
//! (Mesa llvmpipe, no window, no X server). Each test makes its own
//! context on its own thread, so the tests run in parallel; pictures are
//! checked against the CPU reference of the same formulas, layouts against
//! the driver's answers, captured vertex data against the CPU.

mod bump_spots;
mod docs;
mod extremes;
mod hostile;
mod illumination;
mod layout;
mod reload;
mod scenes;
mod support;
mod terrain;
mod textures;
mod viewer_cli;
mod window;
