//! Replays the scene fuzzer's corpus (`fuzz/corpus/scene/`) and every kept
//! crash input (`fuzz/regressions/scene/`) through `parse_scene` under plain
//! `cargo test`, with the same invariants as the `scene` fuzz target: the
//! check is the fuzz target's own (`fuzz/checks/scene.rs`), so the two
//! cannot drift apart. Pure: no GL, only the files of the fuzz folder.

use std::path::Path;

#[path = "../../../fuzz/checks/scene.rs"]
mod scene;

#[path = "../../../fuzz/checks/corpus.rs"]
mod corpus;

#[test]
fn the_scene_corpus_and_regressions_pass_the_fuzz_checks() {
    let fuzz = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz");
    corpus::replay(&fuzz, "scene", scene::check_scene);
}
