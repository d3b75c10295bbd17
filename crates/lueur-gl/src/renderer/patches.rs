//! The tessellated terrain's patch buffer: four corners a patch, placed by
//! [`lueur_core::terrain_layout`], refilled only when the terrain's size or
//! its grid of patches change.

use std::sync::Arc;

use lueur_core::terrain_layout::{patch_st, plane_point};

use super::terrain_layout::patches_per_side;
use crate::mesh::{FloatVertices, location};

/// Floats per patch corner: position xyz, then texture coordinates st.
const CORNER_FLOATS: usize = 5;

/// The patch corners, rebuilt when the terrain's size or grid changes.
/// Dropping them frees them.
pub(crate) struct TerrainPatches {
    corners: FloatVertices,
    /// Half side and patches per side of the corners held.
    built: Option<(f32, u32)>,
}

impl TerrainPatches {
    pub(crate) fn new(gl: &Arc<glow::Context>) -> Result<Self, String> {
        Ok(Self {
            corners: FloatVertices::new(
                gl,
                CORNER_FLOATS * 4,
                &[(location::POSITION, 3, 0), (location::TEXCOORD, 2, 12)],
            )?,
            built: None,
        })
    }

    /// Fills the buffer with `patches`² patches covering a square of half
    /// side `half_size`, unless it holds them already.
    pub(crate) fn ensure(&mut self, half_size: f32, patches: u32) {
        let patches = patches_per_side(patches);
        if self.built == Some((half_size, patches)) {
            return;
        }
        let corners = (patches * patches * 4) as usize;
        let mut data: Vec<f32> = Vec::with_capacity(corners * CORNER_FLOATS);
        for j in 0..patches {
            for i in 0..patches {
                // Corners (s, t): (0,0) (1,0) (1,1) (0,1), the order
                // terrain.tesc names them in.
                for (ds, dt) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    let (s, t) = patch_st(patches, i, j, ds, dt);
                    let p = plane_point(half_size, s, t);
                    data.extend_from_slice(&[p.x, p.y, p.z, s, t]);
                }
            }
        }
        self.corners
            .fill(bytemuck::cast_slice(&data), glow::STATIC_DRAW);
        self.built = Some((half_size, patches));
    }

    /// The vertex array of the corners held.
    pub(crate) fn vao(&self) -> glow::VertexArray {
        self.corners.vao
    }
}
