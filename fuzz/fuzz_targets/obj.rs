//! Fuzzes the in-memory OBJ path: the input is split at its first NUL byte
//! into OBJ text and MTL text (no NUL: no MTL), loaded with
//! `load_obj_from_bytes`, which must return without panicking; every mesh
//! of an accepted model must pass `MeshData::validate` and every material
//! must be finite (see `checks/obj.rs`).
#![no_main]

#[path = "../checks/obj.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::check_obj(data));
