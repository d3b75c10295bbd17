//! What must hold for any input to `lueur_mesh::load_obj_from_bytes`: it
//! returns; an accepted model has at least one mesh, every mesh has
//! triangles and passes `MeshData::validate`, and every material has finite
//! colours and a finite shininess ≥ 0; a refusal names `<memory>`.
//! Shared by the `obj` fuzz target and `crates/lueur-mesh/tests/fuzz_corpus.rs`.

use lueur_mesh::load_obj_from_bytes;

/// Separates the OBJ text from the MTL text in one fuzz input.
pub const MTL_SEPARATOR: u8 = 0;

/// Splits `bytes` at the first [`MTL_SEPARATOR`]: the OBJ before it, and
/// the MTL after it when there is one (no separator: no MTL data at all).
pub fn split(bytes: &[u8]) -> (&[u8], Option<&[u8]>) {
    match bytes.iter().position(|&b| b == MTL_SEPARATOR) {
        Some(at) => (&bytes[..at], Some(&bytes[at + 1..])),
        None => (bytes, None),
    }
}

/// Loads `bytes` (split by [`split`]) and panics if an invariant breaks.
pub fn check_obj(bytes: &[u8]) {
    let (obj, mtl) = split(bytes);
    match load_obj_from_bytes(obj, mtl) {
        Ok(model) => {
            assert!(!model.meshes.is_empty(), "a model without meshes");
            for mesh in &model.meshes {
                let data = &mesh.data;
                if let Err(e) = data.validate() {
                    panic!("mesh '{}' is invalid: {e}", mesh.name);
                }
                assert!(
                    data.triangle_count() > 0,
                    "mesh '{}' has no triangles",
                    mesh.name
                );
                if let Some(m) = &mesh.material {
                    let colours = [m.ambient, m.diffuse, m.specular];
                    assert!(
                        colours.iter().flatten().all(|c| c.is_finite()),
                        "material '{}': {colours:?}",
                        m.name
                    );
                    assert!(
                        m.shininess.is_finite() && m.shininess >= 0.0,
                        "material '{}': Ns {}",
                        m.name,
                        m.shininess
                    );
                }
            }
        }
        Err(e) => assert!(e.to_string().contains("<memory>"), "{e}"),
    }
}
