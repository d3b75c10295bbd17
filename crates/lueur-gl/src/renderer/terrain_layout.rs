//! The terrain's patches as plain data: how many along a side, the levels
//! `terrain.tesc` gives each (which the CPU grid subdivides at and the
//! tessellated draw is batched by), and the batches that keep one draw
//! within the tessellator's vertex limit. No GL here; where the points lie
//! is [`lueur_core::terrain_layout`].

use std::ops::Range;

use glam::{Mat4, Vec3, Vec4};
use lueur_core::TerrainDraw;
use lueur_core::switches::DrawVars;
use lueur_core::terrain_layout::{lod_edge_level, patch_st, plane_point};
use lueur_mesh::equal_spacing_level;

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

/// The patches per side drawn for a terrain asking for `patches`.
pub(crate) fn patches_per_side(patches: u32) -> u32 {
    patches.clamp(1, MAX_PATCHES)
}

/// The integer levels of one patch: inner (both directions), and outer
/// for the edges s = 0, t = 0, s = 1, t = 1 (`gl_TessLevelOuter`'s order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PatchLevels {
    pub inner: u32,
    pub outer: [u32; 4],
}

/// A corner of patch `(i, j)` of an `n × n` grid, `(ds, dt)` in {0, 1}²,
/// in the terrain's local space, placed as the patches the tessellation
/// shaders draw are, so that shared edges agree.
fn corner(half_size: f32, n: u32, i: u32, j: u32, ds: u32, dt: u32) -> Vec3 {
    let (s, t) = patch_st(n, i, j, ds as f32, dt as f32);
    plane_point(half_size, s, t)
}

/// The levels of every patch, row by row along t, as `terrain.tesc` sets
/// them for this frame, rounded as equal spacing rounds them (levels are
/// clamped to `[1, max]`).
pub(crate) fn patch_levels(
    t: &TerrainDraw,
    vars: &DrawVars,
    eye: Vec3,
    max: u32,
) -> Vec<PatchLevels> {
    let n = patches_per_side(t.terrain.patches);
    let level = |l: f32| equal_spacing_level(l, max);
    let h = t.terrain.half_size;
    let model: Mat4 = t.model;
    let edge_level = |a: Vec3, b: Vec3| {
        let middle = 0.5 * (a + b);
        let m = (model * Vec4::new(middle.x, middle.y, middle.z, 1.0)).truncate();
        lod_edge_level(vars.tess_outer, m.distance(eye))
    };
    let mut out = Vec::with_capacity((n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let c = |ds, dt| corner(h, n, i, j, ds, dt);
            out.push(if t.terrain.distance_lod {
                let outer = [
                    edge_level(c(0, 1), c(0, 0)),
                    edge_level(c(0, 0), c(1, 0)),
                    edge_level(c(1, 0), c(1, 1)),
                    edge_level(c(1, 1), c(0, 1)),
                ];
                let inner = outer.iter().copied().fold(1.0f32, f32::max);
                PatchLevels {
                    inner: level(inner),
                    outer: outer.map(level),
                }
            } else {
                PatchLevels {
                    inner: level(vars.tess_inner.max(1.0)),
                    outer: [level(vars.tess_outer.max(1.0)); 4],
                }
            });
        }
    }
    out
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
