//! Fuzzes the scene-file parser: any bytes that are UTF-8 go to
//! `parse_scene`, which must return without panicking; an accepted scene
//! must respect the light and entity limits, and a refusal must name the
//! file (see `checks/scene.rs`).
#![no_main]

#[path = "../checks/scene.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::check_scene(data));
