//! The lit meshes' pass: for each draw, the texture units it samples
//! (bound only when they change), the front faces' winding (clockwise for
//! a mirrored transform), then one program per pass — one pass, or a depth
//! pass and a shading pass for a mesh whose dark texels are discarded (see
//! [`MeshPass`]).

use glow::HasContext;
use lueur_core::extract::FrameData;

use super::blocks::BlockLayout;
use super::program::{MeshPass, Output, ProgramKey};
use super::{Renderer, set_camera};

/// What the pass issued.
pub(crate) struct MeshPassCounts {
    /// Draw calls.
    pub draws: u32,
    /// Texture binds.
    pub texture_binds: u32,
}

impl Renderer {
    pub(crate) fn draw_meshes(
        &self,
        frame: &FrameData,
        layout: &BlockLayout,
        out: Output,
    ) -> MeshPassCounts {
        let mut counts = MeshPassCounts {
            draws: 0,
            texture_binds: 0,
        };
        let mut bound: [Option<glow::Texture>; 4] = [None; 4];
        let gl = &self.gl;
        let store = &self.store;
        let mut current: Option<ProgramKey> = None;
        // A mirrored draw's triangles wind the other way on screen; its
        // front faces must stay front faces for two-sided lighting.
        let mut clockwise = false;
        let srgb = out.srgb.is_some();
        for d in &frame.draws {
            let Some(mesh) = store.mesh(d.mesh) else {
                continue;
            };
            let vars = &frame.vars[d.slot as usize];
            // Only the units this draw samples, and only when they change:
            // a scene without textures binds none.
            let colour = |id| store.color_texture_or(id, &store.white, srgb);
            // The floor's program samples its colour unit, textured or not.
            let wanted = [
                (vars.i_tex_coul != 0 || frame.config.floor).then(|| colour(d.color_texture)),
                (vars.i_tex_norm != 0)
                    .then(|| store.texture_or(d.normal_texture, &store.flat_normal)),
                None,
                (vars.i_tex_nuit != 0).then(|| colour(d.night_texture)),
            ];
            for (unit, texture) in wanted.into_iter().enumerate() {
                if texture.is_some() && texture != bound[unit] {
                    // SAFETY: binds a texture of this context to a unit below GL_MAX_TEXTURE_IMAGE_UNITS.
                    unsafe {
                        gl.active_texture(glow::TEXTURE0 + unit as u32);
                        gl.bind_texture(glow::TEXTURE_2D, texture);
                    }
                    bound[unit] = texture;
                    counts.texture_binds += 1;
                }
            }
            for &pass in MeshPass::of(frame, vars) {
                let key = ProgramKey::mesh(frame, vars, out, pass);
                let Some(linked) = self.programs.get(&key) else {
                    continue;
                };
                let p = &linked.program;
                if current != Some(key) {
                    set_camera(gl, p, frame);
                    current = Some(key);
                }
                self.blocks.bind_slot(d.slot, layout);
                // SAFETY: uniforms of the program in use and plain state.
                unsafe {
                    if d.mirrored != clockwise {
                        clockwise = d.mirrored;
                        gl.front_face(if clockwise { glow::CW } else { glow::CCW });
                    }
                    gl.uniform_matrix_4_f32_slice(
                        p.matr_model.as_ref(),
                        false,
                        &d.model.to_cols_array(),
                    );
                    gl.uniform_matrix_3_f32_slice(
                        p.matr_normale.as_ref(),
                        false,
                        &d.normal_matrix.to_cols_array(),
                    );
                    match pass {
                        MeshPass::Single => {}
                        MeshPass::Depth => gl.color_mask(false, false, false, false),
                        MeshPass::Shade => {
                            gl.color_mask(true, true, true, true);
                            gl.depth_func(glow::EQUAL);
                            gl.depth_mask(false);
                        }
                    }
                }
                if frame.wireframe && !self.limits.polygon_mode {
                    mesh.draw_edges(gl);
                } else {
                    mesh.draw(gl);
                }
                counts.draws += 1;
                if pass == MeshPass::Shade {
                    // SAFETY: plain state, back to the single pass's.
                    unsafe {
                        gl.depth_func(glow::LESS);
                        gl.depth_mask(true);
                    }
                }
            }
        }
        if clockwise {
            // SAFETY: plain state, back to GL's default for the next passes.
            unsafe { gl.front_face(glow::CCW) };
        }
        counts
    }
}
