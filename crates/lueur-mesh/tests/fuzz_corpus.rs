//! Replays the fuzz corpora of the mesh loaders (`fuzz/corpus/{obj,teapot,texture}/`)
//! and every kept crash input (`fuzz/regressions/<target>/`) under plain
//! `cargo test`, with the same invariants as the fuzz targets: each check
//! is the target's own (`fuzz/checks/<target>.rs`), so the two cannot drift
//! apart. Pure: no GL, only the files of the fuzz folder.

use std::path::{Path, PathBuf};

#[path = "../../../fuzz/checks/obj.rs"]
mod obj;

#[path = "../../../fuzz/checks/teapot.rs"]
mod teapot;

#[path = "../../../fuzz/checks/texture.rs"]
mod texture;

#[path = "../../../fuzz/checks/corpus.rs"]
mod corpus;

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz")
}

#[test]
fn the_obj_corpus_and_regressions_pass_the_fuzz_checks() {
    corpus::replay(&fuzz_dir(), "obj", obj::check_obj);
}

#[test]
fn the_teapot_corpus_and_regressions_pass_the_fuzz_checks() {
    corpus::replay(&fuzz_dir(), "teapot", teapot::check_teapot);
}

#[test]
fn the_texture_corpus_and_regressions_pass_the_fuzz_checks() {
    corpus::replay(&fuzz_dir(), "texture", texture::check_texture);
}

#[test]
fn the_mtl_separator_splits_once() {
    let (o, m) = obj::split(b"v 0 0 0\0Kd 1 1 1\0more");
    assert_eq!((o, m), (&b"v 0 0 0"[..], Some(&b"Kd 1 1 1\0more"[..])));
    assert_eq!(obj::split(b"v 0 0 0"), (&b"v 0 0 0"[..], None));
}
