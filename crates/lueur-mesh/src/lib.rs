//! lueur's geometry and image data: procedural shapes (cube, sphere, torus,
//! cylinder, cone, plane), Newell's teapot from its Bézier patches, Wavefront
//! OBJ/MTL loading and PNG/JPEG texture decoding, all as plain CPU-side data
//! ready to be uploaded, and the bounded reader every file goes through.
//!
//! This crate is pure: it must not depend on OpenGL, a window or any other
//! lueur crate, so everything in it is unit-tested without a context. Bad
//! input (a broken file, a silly parameter) is an error value or a clamped
//! parameter, never a panic.
#![forbid(unsafe_code)]

mod error;
pub mod file;
mod mesh;
pub mod obj;
pub mod shapes;
pub mod teapot;
pub mod texture;

pub use error::MeshError;
pub use file::{FileError, FileProblem};
pub use mesh::{MeshData, ORTHOGONALITY_TOLERANCE, UNIT_TOLERANCE, WELD_TOLERANCE};
pub use obj::*;
pub use shapes::*;
pub use teapot::*;
pub use texture::*;
