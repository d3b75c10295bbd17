//! What must hold for any input to `lueur_mesh::BezierPatches::from_json`:
//! it returns, and accepted patches give, through `teapot_from(&patches, 2)`,
//! a mesh of 8 triangles per patch that passes `MeshData::validate` (finite,
//! unit normals and tangents). Shared by the `teapot` fuzz target and
//! `crates/lueur-mesh/tests/fuzz_corpus.rs`.

use lueur_mesh::{BezierPatches, teapot_from};

/// Subdivisions per patch: the smallest grid with an inner vertex, which
/// keeps each run cheap while still exercising the degenerate-normal nudges.
const SUBDIVISIONS: u32 = 2;

/// Parses `bytes` as patch JSON and panics if an invariant breaks. Input
/// that is not UTF-8 is skipped: `from_json` takes text.
pub fn check_teapot(bytes: &[u8]) {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    let Ok(patches) = BezierPatches::from_json(text) else {
        return;
    };
    assert!(!patches.patches.is_empty(), "accepted an empty patch set");
    let mesh = teapot_from(&patches, SUBDIVISIONS);
    if let Err(e) = mesh.validate() {
        panic!("teapot mesh is invalid: {e}");
    }
    let per_patch = 2 * SUBDIVISIONS as usize * SUBDIVISIONS as usize;
    assert_eq!(mesh.triangle_count(), per_patch * patches.patches.len());
}
