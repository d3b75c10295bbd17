//! What must hold for any input to `lueur_mesh::decode_texture`: it
//! returns; an accepted image has a size within `MAX_TEXTURE_SIDE` and
//! exactly `width · height · 4` bytes; a refusal names the file. Shared by
//! the `texture` fuzz target and `crates/lueur-mesh/tests/fuzz_corpus.rs`.

use lueur_mesh::{MAX_TEXTURE_SIDE, decode_texture};

/// The file name given to the decoder, which every error must repeat.
const FILE: &str = "fuzz.png";

/// Decodes `bytes` and panics if an invariant breaks.
pub fn check_texture(bytes: &[u8]) {
    match decode_texture(bytes, FILE) {
        Ok(t) => {
            let sides = 1..=MAX_TEXTURE_SIDE;
            assert!(
                sides.contains(&t.width) && sides.contains(&t.height),
                "{}×{}",
                t.width,
                t.height
            );
            assert_eq!(t.pixels.len(), t.width as usize * t.height as usize * 4);
        }
        Err(e) => assert!(e.to_string().contains(FILE), "{e}"),
    }
}
