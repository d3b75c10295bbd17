//! The terrain without tessellation shaders: the same patches, subdivided
//! on the CPU ([`lueur_mesh::subdivide_quad`]) at the levels the control
//! shader would give them — the uniform levels, or with distance LOD each
//! edge's level from the eye's distance to its midpoint, computed as
//! `terrain.tesc` computes it (`terrain_layout`) — into one mesh that `terrain_grid.vert`
//! lifts by the heightmap. The mesh is rebuilt only when the levels, the
//! terrain's size or its grid of patches change.

use std::sync::Arc;

use lueur_core::terrain_layout::{patch_st, plane_point};
use lueur_mesh::{MeshData, subdivide_quad};

use super::terrain_layout::PatchLevels;
use crate::mesh::GpuMesh;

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
    use glam::{Mat4, Vec3};
    use lueur_core::switches::DrawVars;
    use lueur_core::{Terrain, TerrainDraw, TextureId};

    use super::*;
    use crate::renderer::terrain_layout::patch_levels;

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
