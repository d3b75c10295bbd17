//! The lit meshes' pass: for each draw, the texture units it samples
//! (bound only when they change), the front faces' winding (clockwise for
//! a mirrored transform), back faces culled where none can be seen, then
//! one program per pass — one pass, or a depth pass and a shading pass for
//! a mesh whose dark texels are discarded (see [`MeshPass`]), whose depth
//! pass draws a solid's front faces before its back faces.

use glam::Mat4;
use glow::HasContext;
use lueur_core::extract::FrameData;
use lueur_mesh::BoundingSphere;

use super::blocks::BlockLayout;
use super::program::{MeshPass, Output, ProgramKey};
use super::{Renderer, set_camera};

/// What the pass issued.
pub(crate) struct MeshPassCounts {
    /// Draw calls.
    pub draws: u32,
    /// Texture binds.
    pub texture_binds: u32,
    /// Draws whose back faces were culled.
    pub culled: u32,
}

/// True when no back face of a solid mesh drawn with `model` can show:
/// the whole bounding sphere lies beyond the near plane of a perspective
/// projection, so the eye is outside the solid and the near plane does
/// not cut it open. Back faces are not culled in wireframe (whose back
/// edges show), for a mesh whose dark texels are discarded (the holes
/// show its inside), or under any other projection. A rasteriser that
/// shades fragments before their depth test (llvmpipe with multisampling
/// does) would otherwise shade every hidden back face too, and one that
/// tests depth first still rasterises them.
fn back_faces_hidden(frame: &FrameData, model: &Mat4, sphere: &BoundingSphere) -> bool {
    let p = &frame.projection;
    let perspective = p.x_axis.w == 0.0
        && p.y_axis.w == 0.0
        && p.z_axis.w == -1.0
        && p.w_axis.w == 0.0
        && p.z_axis.z < -1.0;
    if !perspective || frame.config.wireframe {
        return false;
    }
    // glam's right-handed GL projection: z_axis.z = (f + n) / (n - f),
    // w_axis.z = 2fn / (n - f).
    let near = p.w_axis.z / (p.z_axis.z - 1.0);
    let model_view = frame.view * *model;
    let center = model_view.transform_point3(sphere.center.into());
    let scale = model_view
        .x_axis
        .truncate()
        .length()
        .max(model_view.y_axis.truncate().length())
        .max(model_view.z_axis.truncate().length());
    // A thousandth of the near distance to spare; anything not finite
    // compares false and culls nothing.
    -center.z - sphere.radius * scale > near * 1.001 && near > 0.0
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
            culled: 0,
        };
        let mut bound: [Option<glow::Texture>; 4] = [None; 4];
        let gl = &self.gl;
        let store = &self.store;
        let mut current: Option<ProgramKey> = None;
        // A mirrored draw's triangles wind the other way on screen; its
        // front faces must stay front faces for two-sided lighting.
        let mut clockwise = false;
        let mut culling = false;
        let srgb = out.srgb.is_some();
        for d in &frame.draws {
            let Some(mesh) = store.mesh(d.mesh) else {
                continue;
            };
            let switches = &frame.vars[d.slot as usize].switches;
            // Only the units this draw samples, and only when they change:
            // a scene without textures binds none.
            let colour = |id| store.color_texture_or(id, &store.white, srgb);
            // The floor's program samples its colour unit, textured or not.
            let wanted = [
                (switches.color_texture || frame.config.floor).then(|| colour(d.color_texture)),
                switches
                    .normal_texture
                    .then(|| store.texture_or(d.normal_texture, &store.flat_normal)),
                None,
                switches.night_texture.then(|| colour(d.night_texture)),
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
            // The floor culls what lueur culls, so both draw the same
            // triangles: the draw's texels decide, not whether this
            // program acts on them.
            let discards = switches.discards_dark_texels();
            let outside = mesh
                .solid
                .is_some_and(|s| back_faces_hidden(frame, &d.model, &s));
            let cull = !discards && outside;
            // A discarding solid seen from outside: its depth pass draws
            // the front faces, then the back faces, which a solid texel in
            // front hides before they are shaded (a shader that discards
            // is still depth-tested first, its depth written after). The
            // depths stored are the same in either order.
            let split_depth = discards && outside;
            if cull != culling {
                culling = cull;
                // SAFETY: plain state; the winding of front faces is set per draw below.
                unsafe {
                    if cull {
                        gl.enable(glow::CULL_FACE);
                        gl.cull_face(glow::BACK);
                    } else {
                        gl.disable(glow::CULL_FACE);
                    }
                }
            }
            counts.culled += u32::from(cull);
            for &pass in MeshPass::of(frame, switches) {
                let key = ProgramKey::mesh(frame, switches, out, pass);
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
                if frame.config.wireframe && !self.limits.polygon_mode {
                    mesh.draw_edges(gl);
                } else if pass == MeshPass::Depth && split_depth {
                    // SAFETY: plain state; culling is off again after.
                    unsafe {
                        gl.enable(glow::CULL_FACE);
                        gl.cull_face(glow::BACK);
                        mesh.draw(gl);
                        gl.cull_face(glow::FRONT);
                        mesh.draw(gl);
                        gl.cull_face(glow::BACK);
                        gl.disable(glow::CULL_FACE);
                    }
                    counts.draws += 1;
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
        // SAFETY: plain state, back to GL's defaults for the next passes.
        unsafe {
            if clockwise {
                gl.front_face(glow::CCW);
            }
            if culling {
                gl.disable(glow::CULL_FACE);
            }
        }
        counts
    }
}
