//! The error type of mesh checks, of the teapot's patch data and of OBJ
//! loading. Each message names what was being read (the OBJ path, the patch
//! data) and what is wrong with it. Depends on nothing but `std`, `thiserror`,
//! `serde_json`'s error type and the file reader's.

use std::path::PathBuf;

/// Why a mesh, its patch data or an OBJ file was rejected.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// An attribute array does not have one entry per position.
    #[error("mesh data: {attribute} has {len} entries but there are {expected} positions")]
    LengthMismatch {
        /// Which attribute (`normals`, `uvs`, `tangents`).
        attribute: &'static str,
        /// Its length.
        len: usize,
        /// The number of positions.
        expected: usize,
    },
    /// The index list is not a whole number of triangles.
    #[error("mesh data: {count} indices is not a multiple of 3")]
    IndexCount {
        /// The number of indices.
        count: usize,
    },
    /// An index points past the last vertex.
    #[error(
        "mesh data: index {index} (entry {at} of the index list) is out of range for {vertex_count} vertices"
    )]
    IndexOutOfRange {
        /// Position of the bad entry in the index list.
        at: usize,
        /// The bad index.
        index: u32,
        /// The number of vertices.
        vertex_count: usize,
    },
    /// A vertex attribute holds a NaN or an infinity.
    #[error("mesh data: {attribute} of vertex {vertex} is not finite")]
    NonFinite {
        /// Which attribute.
        attribute: &'static str,
        /// The vertex.
        vertex: usize,
    },
    /// A normal or tangent is not of unit length.
    #[error("mesh data: {attribute} of vertex {vertex} has length {length}, not 1")]
    NotUnit {
        /// `normals` or `tangents`.
        attribute: &'static str,
        /// The vertex.
        vertex: usize,
        /// Its length.
        length: f32,
    },
    /// A tangent is not perpendicular to the normal of its vertex.
    #[error("mesh data: tangent of vertex {vertex} is not orthogonal to its normal (dot = {dot})")]
    NotOrthogonal {
        /// The vertex.
        vertex: usize,
        /// dot(normal, tangent.xyz).
        dot: f32,
    },
    /// A tangent's `w` is not exactly +1 or −1.
    #[error("mesh data: tangent handedness of vertex {vertex} is {w}, not +1 or -1")]
    Handedness {
        /// The vertex.
        vertex: usize,
        /// The bad `w`.
        w: f32,
    },
    /// The Bézier patch text is not the expected JSON.
    #[error("Bézier patch data: not valid patch JSON: {source}")]
    PatchJson {
        /// What serde_json found.
        #[source]
        source: serde_json::Error,
    },
    /// The Bézier patch JSON parsed but its content is unusable.
    #[error("Bézier patch data: {reason}")]
    PatchData {
        /// What is wrong.
        reason: String,
    },
    /// An OBJ file was not read: missing, not a regular file, too large.
    #[error("OBJ {source}")]
    ObjRead {
        /// What the reader said, with the file's name.
        #[source]
        source: crate::file::FileError,
    },
    /// An OBJ file was read but its content is broken or empty.
    #[error("OBJ {}: {reason}", path.display())]
    Obj {
        /// The file (`<memory>` for in-memory data).
        path: PathBuf,
        /// What is wrong, with the line or mesh where it is known.
        reason: String,
    },
}
