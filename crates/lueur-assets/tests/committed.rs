//! The textures committed under `assets/textures/` must be exactly what the
//! generator produces for the default seed, so that editing a generator
//! without regenerating its files fails here.

use std::path::Path;

#[test]
fn committed_textures_match_the_generator() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/textures");
    let mut stale = Vec::new();
    for (name, bytes) in lueur_assets::generate_all(lueur_assets::DEFAULT_SEED) {
        match std::fs::read(dir.join(name)) {
            Ok(existing) if existing == bytes => {}
            Ok(_) => stale.push(format!("{name} differs")),
            Err(e) => stale.push(format!("{name} is missing ({e})")),
        }
    }
    assert!(
        stale.is_empty(),
        "{} in {}; run `cargo run -p lueur-assets --release -- --out assets/textures` from the workspace root",
        stale.join(", "),
        dir.display()
    );
}
