//! Fuzzes the teapot's patch JSON: `BezierPatches::from_json` must return
//! without panicking, and patches it accepts must give, at 2 subdivisions,
//! a valid mesh with finite unit normals (see `checks/teapot.rs`).
#![no_main]

#[path = "../checks/teapot.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::check_teapot(data));
