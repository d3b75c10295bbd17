//! The terrain pass: a grid of four-corner patches in the xz plane, which
//! the tessellation shaders subdivide and lift by the heightmap, or, from
//! `terrain_grid`, the same patches subdivided on the CPU.

use std::ops::Range;
use std::sync::Arc;

use glow::HasContext;
use lueur_core::TerrainDraw;
use lueur_core::extract::{FrameData, normal_matrix};
use lueur_core::settings::TerrainMesh;
use lueur_core::terrain_layout::{patch_st, plane_point};

use super::blocks::BlockLayout;
use super::capture::Feedback;
use super::program::{ProgramKey, SrgbEncoding, unit};
use super::terrain_grid::{PatchLevels, patch_levels};
use super::{Renderer, set_camera};
use crate::mesh::{FloatVertices, location};

/// Floats per patch corner: position xyz, then texture coordinates st.
const CORNER_FLOATS: usize = 5;

/// The most patches along a side.
const MAX_PATCHES: u32 = 64;

/// The most vertices one draw's tessellation may make. Mesa's draw module
/// (llvmpipe's tessellator) numbers a draw's tessellated vertices in 16
/// bits, so beyond this a draw is torn into long stretched triangles:
/// measured against the CPU grid, 16 patches at level 63 (65,536
/// vertices) and 64 at level 31 (65,536) are right, 16 at level 64
/// (67,600) and 64 at level 32 (69,696) torn. The patches are drawn in
/// batches that stay within it, which costs a GPU without the limit a
/// few draws more.
const MAX_TESSELLATED_VERTICES: u32 = 1 << 16;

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

    /// The patches per side drawn for a terrain asking for `patches`.
    pub(crate) fn grid(patches: u32) -> u32 {
        patches.clamp(1, MAX_PATCHES)
    }

    /// Fills the buffer with `patches`² patches covering a square of half
    /// side `half_size`, unless it holds them already.
    fn ensure(&mut self, half_size: f32, patches: u32) {
        let patches = Self::grid(patches);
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
}

/// The most vertices a quad patch of `levels` tessellates into: a patch
/// of level `m` on every edge and inside has `(m + 1)²`, and one whose
/// edges are coarser fewer. One level is added for an edge the GPU rounds
/// up where the CPU, computing the same distance, did not.
fn vertex_bound(levels: &PatchLevels) -> u32 {
    let m = levels.outer.into_iter().fold(levels.inner, u32::max) + 1;
    (m + 1) * (m + 1)
}

/// The runs of consecutive patches, in the order the corners are stored,
/// that are drawn together: each within [`MAX_TESSELLATED_VERTICES`].
pub(crate) fn tessellation_batches(levels: &[PatchLevels]) -> Vec<Range<u32>> {
    let mut batches = Vec::new();
    let (mut start, mut vertices) = (0u32, 0u32);
    for (i, l) in (0u32..).zip(levels) {
        let v = vertex_bound(l);
        if i > start && vertices + v > MAX_TESSELLATED_VERTICES {
            batches.push(start..i);
            (start, vertices) = (i, 0);
        }
        vertices += v;
    }
    if (start as usize) < levels.len() {
        batches.push(start..levels.len() as u32);
    }
    batches
}

impl Renderer {
    /// Whether `t` is drawn from the CPU grid: when the frame asks for it,
    /// and always where there are no tessellation shaders.
    pub(crate) fn terrain_on_grid(&self, t: &TerrainDraw) -> bool {
        !self.limits.tessellation || t.mesh == TerrainMesh::Grid
    }

    /// Builds the CPU grid for this frame's levels if it is not built;
    /// returns its triangle count, or the error of its upload.
    pub(crate) fn ensure_terrain_grid(
        &mut self,
        frame: &FrameData,
        t: &TerrainDraw,
    ) -> Result<u32, String> {
        let vars = &frame.vars[t.slot as usize];
        let levels = patch_levels(t, vars, frame.eye, self.limits.max_tess_gen_level);
        let edges = !self.limits.polygon_mode;
        let mesh = self
            .grid
            .ensure(&self.gl, t.terrain.half_size, levels, edges)?;
        Ok(mesh.index_count / 3)
    }

    /// Draws the terrain, capturing what the evaluation shader (or the
    /// grid's vertex shader) emits into `feedback` when given; `srgb` as
    /// [`super::program::Output::srgb`].
    pub(crate) fn draw_terrain(
        &mut self,
        frame: &FrameData,
        t: &TerrainDraw,
        layout: &BlockLayout,
        feedback: Option<&Feedback>,
        srgb: Option<SrgbEncoding>,
    ) {
        let grid = self.terrain_on_grid(t);
        let batches = if grid {
            if let Err(e) = self.ensure_terrain_grid(frame, t) {
                log::error!("terrain grid: {e}");
                self.last_error = Some(format!("terrain grid: {e}"));
                return;
            }
            Vec::new()
        } else {
            self.patches.ensure(t.terrain.half_size, t.terrain.patches);
            let vars = &frame.vars[t.slot as usize];
            let max = self.limits.max_tess_gen_level;
            tessellation_batches(&patch_levels(t, vars, frame.eye, max))
        };
        let key = ProgramKey::terrain(
            frame,
            &frame.vars[t.slot as usize].switches,
            feedback.is_some(),
            srgb,
            self.limits.tessellation,
        );
        let Some(linked) = self.programs.get(&key) else {
            return;
        };
        let p = &linked.program;
        let gl = &self.gl;
        set_camera(gl, p, frame);
        self.blocks.bind_slot(t.slot, layout);
        let nm = normal_matrix(frame.view * t.model);
        let uniform = |n: &str| p.extra.get(n);
        let extent = 2.0 * t.terrain.half_size;
        // SAFETY: uniforms of the program in use; the patch VAO holds
        // `count` corners, the grid's its own indices.
        unsafe {
            gl.uniform_matrix_4_f32_slice(p.matr_model.as_ref(), false, &t.model.to_cols_array());
            gl.uniform_matrix_3_f32_slice(p.matr_normale.as_ref(), false, &nm.to_cols_array());
            gl.uniform_1_f32(uniform("hauteurEchelle"), t.terrain.height_scale);
            gl.uniform_2_f32(uniform("etendueTerrain"), extent, extent);
            gl.uniform_1_i32(uniform("lodDistance"), t.terrain.distance_lod as i32);
            gl.uniform_3_f32(
                uniform("positionOeil"),
                frame.eye.x,
                frame.eye.y,
                frame.eye.z,
            );
            gl.active_texture(glow::TEXTURE0 + unit::HEIGHT);
            gl.bind_texture(
                glow::TEXTURE_2D,
                Some(
                    self.store
                        .texture_or(Some(t.terrain.heightmap), &self.store.white),
                ),
            );
            gl.active_texture(glow::TEXTURE0 + unit::COLOR);
            gl.bind_texture(
                glow::TEXTURE_2D,
                Some(self.store.color_texture_or(
                    t.color_texture,
                    &self.store.white,
                    srgb.is_some(),
                )),
            );
            if let (true, Some(mesh)) = (grid, self.grid.mesh()) {
                match feedback {
                    Some(f) => f.capture(gl, glow::TRIANGLES, || mesh.draw(gl)),
                    None if frame.config.wireframe && !self.limits.polygon_mode => {
                        mesh.draw_edges(gl)
                    }
                    None => mesh.draw(gl),
                }
                return;
            }
            gl.bind_vertex_array(Some(self.patches.corners.vao));
            gl.patch_parameter_i32(glow::PATCH_VERTICES, 4);
            let draw = || {
                for b in &batches {
                    gl.draw_arrays(glow::PATCHES, 4 * b.start as i32, 4 * b.len() as i32);
                }
            };
            match feedback {
                Some(f) => f.capture(gl, glow::TRIANGLES, draw),
                None => draw(),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform(level: u32, patches: usize) -> Vec<PatchLevels> {
        vec![
            PatchLevels {
                inner: level,
                outer: [level; 4],
            };
            patches
        ]
    }

    #[test]
    fn batches_cover_every_patch_once_each_within_the_vertex_limit() {
        // One patch at the driver's highest level, and a grid small enough,
        // are one draw.
        assert_eq!(
            tessellation_batches(&uniform(64, 1)),
            vec![Range { start: 0, end: 1 }]
        );
        assert_eq!(
            tessellation_batches(&uniform(8, 64)),
            vec![Range { start: 0, end: 64 }]
        );
        for (level, patches) in [(32, 64), (64, 64), (64, 4096), (1, 4096), (63, 16)] {
            let levels = uniform(level, patches);
            let batches = tessellation_batches(&levels);
            assert_eq!(batches.first().map(|b| b.start), Some(0));
            assert_eq!(batches.last().map(|b| b.end), Some(patches as u32));
            for pair in batches.windows(2) {
                assert_eq!(pair[0].end, pair[1].start, "level {level}: {batches:?}");
            }
            for b in &batches {
                let vertices: u32 = levels[b.start as usize..b.end as usize]
                    .iter()
                    .map(vertex_bound)
                    .sum();
                assert!(vertices <= MAX_TESSELLATED_VERTICES, "level {level}: {b:?}");
                assert!(!b.is_empty());
            }
        }
        // The bound holds the vertices Mesa makes: (level + 1)² a patch.
        assert!(vertex_bound(&uniform(31, 1)[0]) >= 32 * 32);
        let coarse_edges = PatchLevels {
            inner: 20,
            outer: [3, 20, 7, 1],
        };
        assert_eq!(vertex_bound(&coarse_edges), 22 * 22);
    }
}
