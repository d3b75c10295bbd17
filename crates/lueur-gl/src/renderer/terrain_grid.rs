//! The terrain without tessellation shaders: the same patches, subdivided
//! on the CPU ([`lueur_mesh::subdivide_quad`]) at the levels the control
//! shader would give them — the uniform levels, or with distance LOD each
//! edge's level from the eye's distance to its midpoint, computed as
//! `terrain.tesc` computes it — into one mesh that `terrain_grid.vert`
//! lifts by the heightmap. The mesh is rebuilt only when the levels, the
//! terrain's size or its grid of patches change.

use std::sync::Arc;

use glam::{Mat4, Vec3, Vec4};
use lueur_core::TerrainDraw;
use lueur_core::switches::DrawVars;
use lueur_core::terrain_layout::{lod_edge_level, patch_st, plane_point};
use lueur_mesh::{MeshData, equal_spacing_level, subdivide_quad};

use super::terrain::TerrainPatches;
use crate::mesh::GpuMesh;

/// The integer levels of one patch: inner (both directions), and outer
/// for the edges s = 0, t = 0, s = 1, t = 1 (`gl_TessLevelOuter`'s order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PatchLevels {
    pub inner: u32,
    pub outer: [u32; 4],
}

/// What a built grid was built from.
#[derive(Clone, Debug, PartialEq)]
struct GridKey {
    half_size: f32,
    patches: u32,
    levels: Vec<PatchLevels>,
    edges: bool,
}

/// The grid's mesh, once built. Dropping it frees it.
#[derive(Default)]
pub(crate) struct TerrainGrid {
    mesh: Option<GpuMesh>,
    built: Option<GridKey>,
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
    let n = TerrainPatches::grid(t.terrain.patches);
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

/// The grid of `levels.len()` patches over a square of half side
/// `half_size`: positions in the plane y = 0 and texture coordinates.
fn grid_mesh(half_size: f32, levels: &[PatchLevels]) -> MeshData {
    let n = (levels.len() as f64).sqrt().round().max(1.0) as u32;
    let mut mesh = MeshData::default();
    for (k, l) in levels.iter().enumerate() {
        let (i, j) = (k as u32 % n, k as u32 / n);
        let patch = subdivide_quad(l.inner, l.outer);
        let base = mesh.positions.len() as u32;
        for [u, v] in patch.uv {
            let (s, t) = patch_st(n, i, j, u, v);
            mesh.positions.push(plane_point(half_size, s, t).to_array());
            mesh.uvs.push([s, t]);
        }
        mesh.indices
            .extend(patch.indices.into_iter().map(|index| base + index));
    }
    mesh
}

impl TerrainGrid {
    /// The grid for `levels` (with its edges as lines when `edges`),
    /// rebuilt if it was built for other levels.
    pub(crate) fn ensure(
        &mut self,
        gl: &Arc<glow::Context>,
        half_size: f32,
        levels: Vec<PatchLevels>,
        edges: bool,
    ) -> Result<&GpuMesh, String> {
        let key = GridKey {
            half_size,
            patches: levels.len() as u32,
            levels,
            edges,
        };
        if self.built.as_ref() != Some(&key) || self.mesh.is_none() {
            let data = grid_mesh(half_size, &key.levels);
            self.mesh = None;
            self.mesh = Some(GpuMesh::upload_with_edges(gl, &data, edges)?);
            self.built = Some(key);
        }
        self.mesh
            .as_ref()
            .ok_or_else(|| "the terrain grid was not built".to_string())
    }

    /// The grid last built.
    pub(crate) fn mesh(&self) -> Option<&GpuMesh> {
        self.mesh.as_ref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lueur_core::{Terrain, TextureId};

    fn draw(distance_lod: bool, patches: u32) -> TerrainDraw {
        TerrainDraw {
            model: Mat4::IDENTITY,
            terrain: Terrain {
                half_size: 10.0,
                patches,
                height_scale: 5.0,
                heightmap: TextureId(0),
                distance_lod,
            },
            slot: 0,
            color_texture: None,
            lit: false,
            mesh: lueur_core::settings::TerrainMesh::Grid,
        }
    }

    fn vars(inner: f32, outer: f32) -> DrawVars {
        DrawVars {
            tess_inner: inner,
            tess_outer: outer,
            ..DrawVars::default()
        }
    }

    #[test]
    fn uniform_levels_are_the_uniforms_clamped_to_the_maximum() {
        let l = patch_levels(&draw(false, 1), &vars(8.0, 3.0), Vec3::ZERO, 64);
        assert_eq!(
            l,
            [PatchLevels {
                inner: 8,
                outer: [3; 4]
            }]
        );
        let l = patch_levels(&draw(false, 1), &vars(0.0, 1000.0), Vec3::ZERO, 64);
        assert_eq!(l[0].inner, 1);
        assert_eq!(l[0].outer, [64; 4]);
        let mesh = grid_mesh(
            10.0,
            &patch_levels(&draw(false, 1), &vars(8.0, 8.0), Vec3::ZERO, 64),
        );
        assert_eq!(mesh.triangle_count(), 2 * 8 * 8);
        assert!(
            mesh.uvs
                .iter()
                .all(|[s, t]| (0.0..=1.0).contains(s) && (0.0..=1.0).contains(t))
        );
    }

    #[test]
    fn distance_lod_gives_shared_edges_one_level_and_nearer_edges_more() {
        let eye = Vec3::new(0.0, 10.0, 12.0);
        let l = patch_levels(&draw(true, 8), &vars(16.0, 16.0), eye, 64);
        assert_eq!(l.len(), 64);
        for j in 0..8 {
            for i in 0..8 {
                let p = l[j * 8 + i];
                if i + 1 < 8 {
                    assert_eq!(p.outer[2], l[j * 8 + i + 1].outer[0], "s edge at {i},{j}");
                }
                if j + 1 < 8 {
                    assert_eq!(p.outer[3], l[(j + 1) * 8 + i].outer[1], "t edge at {i},{j}");
                }
                assert_eq!(p.inner, *p.outer.iter().max().unwrap());
            }
        }
        // The eye is above the edge t = 0 (z = 10): the first row is finer.
        assert!(l[0].outer[1] > l[7 * 8].outer[3]);
    }
}
