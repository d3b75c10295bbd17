//! What the shaders computed, read back with transform feedback: each
//! vertex's Gouraud colour, and every vertex the terrain's evaluation
//! shader (or the CPU grid's vertex shader) emits. The tests compare them with the CPU reference.

use std::sync::Arc;

use glam::Vec3;
use glow::HasContext;
use lueur_core::extract::FrameData;

use super::feedback::Feedback;
use super::interface::{GOURAUD_STRIDE, TERRAIN_STRIDE};
use super::program::ProgramKey;
use super::terrain_layout::patches_per_side;
use super::{Renderer, gl_err, set_camera};
use crate::shader::ShaderError;
use crate::target::{Offscreen, OffscreenSpec};

/// One vertex produced by the terrain's evaluation shader.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TerrainVertex {
    /// Camera-space position.
    pub pos_camera: Vec3,
    /// Texture coordinates.
    pub st: [f32; 2],
    /// The heightmap's value.
    pub height: f32,
}

/// A 1×1 framebuffer bound while capturing: a surfaceless context has no
/// default framebuffer, and drawing with none bound is an error even with
/// rasterisation off. Dropping it unbinds and frees it.
pub(crate) struct CaptureTarget {
    gl: Arc<glow::Context>,
    target: Option<Offscreen>,
}

impl CaptureTarget {
    pub(crate) fn bind(gl: &Arc<glow::Context>) -> Result<Self, ShaderError> {
        let t = Offscreen::new(gl, OffscreenSpec::rgba8(1, 1)).map_err(gl_err)?;
        // SAFETY: binds a complete framebuffer of this context.
        unsafe { gl.bind_framebuffer(glow::FRAMEBUFFER, Some(t.fbo)) };
        Ok(Self {
            gl: Arc::clone(gl),
            target: Some(t),
        })
    }
}

impl Drop for CaptureTarget {
    fn drop(&mut self) {
        // SAFETY: unbinds before deleting.
        unsafe { self.gl.bind_framebuffer(glow::FRAMEBUFFER, None) };
        if let Some(t) = self.target.take() {
            t.delete(&self.gl);
        }
    }
}

/// Leaves no program or vertex array bound, as a frame does: a program
/// in use when deleted would outlive the renderer.
pub(crate) fn restore_bindings(gl: &glow::Context) {
    // SAFETY: plain state.
    unsafe {
        gl.bind_vertex_array(None);
        gl.use_program(None);
    }
}

pub(crate) fn f32_at(bytes: &[u8], i: usize) -> f32 {
    f32::from_ne_bytes(bytes[i * 4..i * 4 + 4].try_into().unwrap_or([0; 4]))
}

impl Renderer {
    /// Captures each vertex's Gouraud colour (`Attribs_couleur`) for
    /// draw `index` of the frame, with transform feedback.
    pub fn capture_gouraud(
        &mut self,
        frame: &FrameData,
        index: usize,
    ) -> Result<Vec<[f32; 4]>, ShaderError> {
        let d = *frame
            .draws
            .get(index)
            .ok_or_else(|| ShaderError::Gl(format!("no draw {index}")))?;
        let key = ProgramKey::uniform_main(frame.light_count, true);
        let sizes = self.ensure_program(key)?.blocks;
        let layout = self.upload_blocks(frame, sizes);
        let mesh = self
            .store
            .mesh(d.mesh)
            .ok_or_else(|| ShaderError::Gl("unknown mesh".into()))?;
        let count = mesh.vertex_count as usize;
        let p = &self.programs.ensure(&self.gl, &self.shaders, key)?.program;
        let gl = &self.gl;
        set_camera(gl, p, frame);
        self.blocks.bind_slot(d.slot, &layout);
        let f = Feedback::new(gl, count * GOURAUD_STRIDE)?;
        let _target = CaptureTarget::bind(gl)?;
        // SAFETY: the feedback buffer holds one vec4 per vertex drawn;
        // rasterisation is off while capturing.
        let bytes = unsafe {
            gl.uniform_matrix_4_f32_slice(p.matr_model.as_ref(), false, &d.model.to_cols_array());
            gl.uniform_matrix_3_f32_slice(
                p.matr_normale.as_ref(),
                false,
                &d.normal_matrix.to_cols_array(),
            );
            gl.enable(glow::RASTERIZER_DISCARD);
            gl.bind_vertex_array(Some(mesh.vao));
            f.capture(gl, glow::POINTS, || {
                gl.draw_arrays(glow::POINTS, 0, count as i32)
            });
            gl.disable(glow::RASTERIZER_DISCARD);
            restore_bindings(gl);
            f.read(count * GOURAUD_STRIDE)
        };
        Ok(bytes
            .chunks_exact(GOURAUD_STRIDE)
            .map(|c| std::array::from_fn(|i| f32_at(c, i)))
            .collect())
    }

    /// Runs the terrain pass with transform feedback and returns the
    /// number of triangles generated and every vertex the evaluation
    /// shader (or, on the CPU grid, the vertex shader) produced (three per
    /// triangle).
    pub fn capture_terrain(
        &mut self,
        frame: &FrameData,
    ) -> Result<(u32, Vec<TerrainVertex>), ShaderError> {
        let t = frame
            .terrain
            .ok_or_else(|| ShaderError::Gl("the frame has no terrain".into()))?;
        let key = ProgramKey::terrain(
            frame,
            &frame.vars[t.slot as usize].switches,
            true,
            None,
            self.limits.tessellation,
        );
        let sizes = self.ensure_program(key)?.blocks;
        let layout = self.upload_blocks(frame, sizes);
        let max_vertices = if self.terrain_on_grid(&t) {
            3 * self.ensure_terrain_grid(frame, &t).map_err(gl_err)? as usize
        } else {
            let level = self.limits.max_tess_gen_level as usize + 2;
            let patches = patches_per_side(t.terrain.patches) as usize;
            3 * 2 * level * level * patches * patches
        };
        let gl = Arc::clone(&self.gl);
        let f = Feedback::new(&gl, max_vertices * TERRAIN_STRIDE)?;
        let _target = CaptureTarget::bind(&gl)?;
        // SAFETY: plain state.
        unsafe { gl.enable(glow::RASTERIZER_DISCARD) };
        self.draw_terrain(frame, &t, &layout, Some(&f), None);
        // SAFETY: the query result is read after the draw that wrote it;
        // the buffer holds at least `primitives × 3` vertices.
        let (primitives, bytes) = unsafe {
            gl.disable(glow::RASTERIZER_DISCARD);
            restore_bindings(&gl);
            let primitives = f.primitives();
            let n = (primitives as usize * 3).min(max_vertices);
            (primitives, f.read(n * TERRAIN_STRIDE))
        };
        let vertices = bytes
            .chunks_exact(TERRAIN_STRIDE)
            .map(|c| TerrainVertex {
                pos_camera: Vec3::new(f32_at(c, 0), f32_at(c, 1), f32_at(c, 2)),
                st: [f32_at(c, 3), f32_at(c, 4)],
                height: f32_at(c, 5),
            })
            .collect();
        Ok((primitives, vertices))
    }
}
