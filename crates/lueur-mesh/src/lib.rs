//! lueur's geometry and image data: procedural shapes (cube, sphere, torus,
//! cylinder, cone, plane), Newell's teapot from its Bézier patches, Wavefront
//! OBJ/MTL loading and PNG/JPEG texture decoding, the paths files name
//! (written on any system), the bounded reader every
//! file goes through, and for contexts without tessellation shaders or
//! polygon mode, quad patches subdivided as the tessellator does and
//! triangle edges as lines, whether a mesh is a closed solid (whose back
//! faces may be culled), all as plain CPU-side data ready to be
//! uploaded.
//!
//! This crate is pure: it must not depend on OpenGL, a window or any other
//! lueur crate, so everything in it is unit-tested without a context. Bad
//! input (a broken file, a silly parameter) is an error value or a clamped
//! parameter, never a panic.
#![forbid(unsafe_code)]

pub mod closed;
mod error;
pub mod file;
pub mod lines;
mod mesh;
pub mod obj;
pub mod patch_grid;
pub mod shapes;
pub mod teapot;
pub mod text;
pub mod texture;
pub mod written_path;

pub use closed::{BoundingSphere, bounding_sphere, encloses_volume};
pub use error::MeshError;
pub use file::{FileError, FileProblem};
pub use lines::edge_lines;
pub use mesh::{MeshData, ORTHOGONALITY_TOLERANCE, UNIT_TOLERANCE, WELD_TOLERANCE};
pub use obj::*;
pub use patch_grid::{PatchGrid, equal_spacing_level, subdivide_quad};
pub use shapes::*;
pub use teapot::*;
pub use texture::*;
pub use written_path::WrittenPath;
