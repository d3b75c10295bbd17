//! Fuzzes texture decoding: `decode_texture` must return without panicking
//! on any bytes, and an accepted image must have a size within the limit
//! and exactly four bytes per pixel (see `checks/texture.rs`).
#![no_main]

#[path = "../checks/texture.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::check_texture(data));
