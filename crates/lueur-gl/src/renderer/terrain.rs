//! The terrain pass: a grid of four-corner patches in the xz plane
//! (`patches`), which the tessellation shaders subdivide and lift by the
//! heightmap, drawn in the batches of `terrain_layout`, or, from
//! `terrain_grid`, the same patches subdivided on the CPU.

use glow::HasContext;
use lueur_core::TerrainDraw;
use lueur_core::extract::{FrameData, normal_matrix};
use lueur_core::settings::TerrainMesh;

use super::blocks::BlockLayout;
use super::feedback::Feedback;
use super::interface::unit;
use super::program::{ProgramKey, SrgbEncoding};
use super::terrain_layout::{patch_levels, tessellation_batches};
use super::{Renderer, set_camera};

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
            gl.bind_vertex_array(Some(self.patches.vao()));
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
