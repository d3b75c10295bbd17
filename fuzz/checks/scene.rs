//! What must hold for any input to `lueur_core::scene_file::parse_scene`:
//! it returns, an accepted scene respects the limits the checker promises,
//! and a refusal names the file (and a 1-based position when it has one).
//! Shared by the `scene` fuzz target and `crates/lueur-core/tests/scene_corpus.rs`
//! so that the regression test asserts exactly what the fuzzer did.

use lueur_core::MAX_LIGHTS;
use lueur_core::scene_file::{MAX_ENTITIES, parse_scene};

/// The file name given to the parser, which every error must repeat.
const FILE: &str = "fuzz.ron";

/// Parses `bytes` as a scene and panics if an invariant breaks. Input that
/// is not UTF-8 is skipped: scene files are read as text before parsing.
pub fn check_scene(bytes: &[u8]) {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    match parse_scene(text, FILE) {
        Ok(scene) => {
            assert!(
                scene.lights.len() <= MAX_LIGHTS,
                "{} lights",
                scene.lights.len()
            );
            assert!(
                scene.entity_count() <= MAX_ENTITIES,
                "{} entities",
                scene.entity_count()
            );
        }
        Err(e) => {
            assert_eq!(e.file, FILE);
            assert!(!e.message.is_empty(), "empty message: {e:?}");
            assert!(e.to_string().starts_with(FILE), "{e}");
            if let Some((line, column)) = e.position {
                assert!(line >= 1 && column >= 1, "position {line}:{column}: {e}");
            }
        }
    }
}
