//! System tests: the whole engine on a headless OpenGL core context of
//! version 4.1 or newer (Mesa llvmpipe, no window, no X server). Each test
//! makes its own context on its own thread (or runs the viewer, which
//! makes its own), so the tests run in parallel; pictures are checked with
//! `lueur::picture` against the CPU reference of the same formulas or the
//! stored pictures of `tests/references/`, layouts against the driver's
//! answers, captured vertex data against the CPU. The real-window tests
//! (`window`, `window_context`) need Xvfb and are ignored unless asked for
//! (`-- --ignored`).

mod budget;
mod bump_spots;
mod check_cli;
mod class;
mod compare;
mod course;
mod docs;
mod extremes;
mod flat_inputs;
mod floor;
mod grader;
mod hostile;
mod illumination;
mod layout;
mod live;
mod minimal;
mod msaa;
mod reload;
mod scenes;
mod srgb;
mod support;
mod terrain;
mod terrain_grid;
mod textures;
mod viewer_cli;
mod window;
mod window_context;
mod windows_paths;
mod wine;
mod xwindow;
