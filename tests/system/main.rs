//! System tests: the whole engine on a headless OpenGL core context of
//! version 4.1 or newer (Mesa llvmpipe, no window, no X server). Each test
//! makes its own context on its own thread, so the tests run in parallel;
//! pictures are checked against the CPU reference of the same formulas,
//! layouts against the driver's answers, captured vertex data against the
//! CPU. `window` and `window_context` open real windows on Xvfb.

mod bump_spots;
mod docs;
mod extremes;
mod illumination;
mod layout;
mod reload;
mod scenes;
mod support;
mod terrain;
mod textures;
mod viewer_cli;
mod window;
mod window_context;
