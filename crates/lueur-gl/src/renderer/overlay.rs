//! The unlit overlay drawn over the scene: the axes and spot directions
//! (lines with a colour per vertex) and a small sphere at each light.

use std::sync::Arc;

use glam::{Mat4, Vec3};
use glow::HasContext;
use lueur_core::extract::{FrameData, LineVertex};

use super::program::ProgramKey;
use super::{Renderer, set_camera};
use crate::mesh::{FloatVertices, GpuMesh, location};

/// Radius of a light's marker, in world units.
const MARKER_RADIUS: f32 = 0.3;

/// The overlay's vertices. Dropping them frees them.
pub(crate) struct Overlay {
    lines: FloatVertices,
    marker: GpuMesh,
}

impl Overlay {
    pub(crate) fn new(gl: &Arc<glow::Context>) -> Result<Self, String> {
        Ok(Self {
            lines: FloatVertices::new(
                gl,
                std::mem::size_of::<LineVertex>(),
                &[(location::POSITION, 3, 0), (location::COLOR, 4, 12)],
            )?,
            marker: GpuMesh::upload(gl, &lueur_mesh::shapes::sphere(1.0, 12, 8))?,
        })
    }
}

impl Renderer {
    pub(crate) fn draw_overlay(&self, frame: &FrameData) {
        if frame.lines.is_empty() && frame.light_markers.is_empty() {
            return;
        }
        let Some(linked) = self.programs.get(&ProgramKey::Unlit) else {
            return;
        };
        let p = &linked.program;
        let gl = &self.gl;
        let o = &self.overlay;
        set_camera(gl, p, frame);
        // SAFETY: the line buffer is filled from the slice drawn; the
        // marker VAO has no colour array, so the constant attribute applies.
        unsafe {
            gl.uniform_matrix_4_f32_slice(
                p.matr_model.as_ref(),
                false,
                &Mat4::IDENTITY.to_cols_array(),
            );
            if !frame.lines.is_empty() {
                o.lines
                    .fill(bytemuck::cast_slice(&frame.lines), glow::STREAM_DRAW);
                gl.bind_vertex_array(Some(o.lines.vao));
                gl.draw_arrays(glow::LINES, 0, frame.lines.len() as i32);
            }
            for m in &frame.light_markers {
                let model = Mat4::from_translation(m.position)
                    * Mat4::from_scale(Vec3::splat(MARKER_RADIUS));
                gl.uniform_matrix_4_f32_slice(p.matr_model.as_ref(), false, &model.to_cols_array());
                let [r, g, b, a] = m.color;
                gl.vertex_attrib_4_f32(location::COLOR, r, g, b, a);
                o.marker.draw(gl);
            }
        }
    }
}
