//! A frame drawn with the course's programs: the terrain as the course
//! draws it (one patch of four corners in the skeleton's strip order),
//! each lit mesh with the Gouraud or the Phong program its
//! `typeIllumination` names, then lueur's own overlay. Each draw writes
//! the four blocks member by member at the offsets its program reported.

use std::sync::Arc;

use glam::Mat4;
use glow::HasContext;
use lueur_core::extract::{FrameData, normal_matrix};

use super::reflect::{BLOCKS, Value, write};
use super::{CourseHost, CourseProgram, LinkedCourse, Renderer};
use crate::renderer::begin_frame;
use crate::renderer::store::Store;
use crate::target::Target;

/// What a block's members are given for draw slot `slot`, by member name.
fn values(frame: &FrameData, slot: usize, block: usize) -> Vec<(&'static str, Value)> {
    let n = frame.light_count;
    let ls = &frame.light_source;
    let vectors = |a: &[[f32; 4]]| Value::Vectors(a[..n.min(a.len())].to_vec());
    match block {
        0 => vec![
            ("ambient", vectors(&ls.ambient)),
            ("diffuse", vectors(&ls.diffuse)),
            ("specular", vectors(&ls.specular)),
            ("position", vectors(&ls.position)),
            ("spotDirection", vectors(&ls.spot_direction)),
            ("spotExponent", Value::Float(ls.spot_exponent)),
            ("spotAngleOuverture", Value::Float(ls.spot_angle_deg)),
            ("constantAttenuation", Value::Float(ls.constant_attenuation)),
            ("linearAttenuation", Value::Float(ls.linear_attenuation)),
            (
                "quadraticAttenuation",
                Value::Float(ls.quadratic_attenuation),
            ),
        ],
        1 => {
            let m = frame.materials.get(slot).copied().unwrap_or_default();
            vec![
                ("emission", Value::Vectors(vec![m.emission])),
                ("ambient", Value::Vectors(vec![m.ambient])),
                ("diffuse", Value::Vectors(vec![m.diffuse])),
                ("specular", Value::Vectors(vec![m.specular])),
                ("shininess", Value::Float(m.shininess)),
            ]
        }
        2 => vec![
            ("ambient", Value::Vectors(vec![frame.light_model.ambient])),
            ("twoSide", Value::Bool(frame.light_model.two_side != 0)),
        ],
        _ => {
            let v = frame.vars.get(slot).copied().unwrap_or_default();
            let s = &v.switches;
            vec![
                ("typeIllumination", Value::Int(s.type_illumination())),
                ("utiliseSpot", Value::Bool(s.spot)),
                ("utiliseBlinn", Value::Bool(s.blinn)),
                ("utiliseDirect", Value::Bool(s.direct3d)),
                ("afficheNormales", Value::Bool(s.show_normals)),
                ("tempsGlissement", Value::Float(v.slide)),
                ("iTexCoul", Value::Int(v.i_tex_coul())),
                ("iTexNorm", Value::Int(v.i_tex_norm())),
            ]
        }
    }
}

impl CourseHost {
    /// Writes the blocks `linked` declares for slot `slot` and binds them.
    fn bind_blocks(&self, linked: &LinkedCourse, frame: &FrameData, slot: usize) {
        let gl = &self.gl;
        for (i, block) in linked.reflection.blocks.iter().enumerate() {
            let Some(block) = block else { continue };
            let mut bytes = vec![0u8; block.size];
            for (name, value) in values(frame, slot, i) {
                if let Some(member) = block.members.get(name) {
                    // The link-time check tried this member's type already.
                    let _ = write(&mut bytes, member, &value);
                }
            }
            // SAFETY: uploads a slice of the size passed and binds the whole
            // buffer, of the block's size, to the block's binding point.
            unsafe {
                gl.bind_buffer(glow::UNIFORM_BUFFER, Some(self.buffers[i]));
                gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, &bytes, glow::STREAM_DRAW);
                gl.bind_buffer_base(
                    glow::UNIFORM_BUFFER,
                    BLOCKS[i].binding,
                    Some(self.buffers[i]),
                );
            }
        }
    }

    /// Makes `linked` current with the camera and this draw's matrices.
    fn set_matrices(&self, linked: &LinkedCourse, frame: &FrameData, model: Mat4) {
        let gl = &self.gl;
        let u = &linked.uniforms;
        let normal = normal_matrix(frame.view * model);
        // SAFETY: uniforms of the program made current here.
        unsafe {
            gl.use_program(Some(linked.raw));
            gl.uniform_matrix_4_f32_slice(u.matr_model.as_ref(), false, &model.to_cols_array());
            gl.uniform_matrix_4_f32_slice(u.matr_visu.as_ref(), false, &frame.view.to_cols_array());
            gl.uniform_matrix_4_f32_slice(
                u.matr_proj.as_ref(),
                false,
                &frame.projection.to_cols_array(),
            );
            match &u.matr_normale {
                Some((l, true)) => gl.uniform_matrix_4_f32_slice(
                    Some(l),
                    false,
                    &Mat4::from_mat3(normal).to_cols_array(),
                ),
                Some((l, false)) => {
                    gl.uniform_matrix_3_f32_slice(Some(l), false, &normal.to_cols_array())
                }
                None => {}
            }
        }
    }

    /// Fills the patch with the course's four corners in strip order,
    /// (−h,−h), (−h,h), (h,−h), (h,h) in (x, z) at y = 0, with s along
    /// +x and t along −z as lueur's own terrain has them.
    fn ensure_patch(&mut self, half: f32) {
        if self.patch_half_size == Some(half) {
            return;
        }
        let mut data = Vec::with_capacity(20);
        for (s, t) in [(0.0, 1.0), (0.0, 0.0), (1.0, 1.0), (1.0, 0.0)] {
            let p = lueur_core::terrain_layout::plane_point(half, s, t);
            data.extend_from_slice(&[p.x, p.y, p.z, s, t]);
        }
        self.patch
            .fill(bytemuck::cast_slice(&data), glow::STATIC_DRAW);
        self.patch_half_size = Some(half);
    }

    /// Makes `linked` current with everything the terrain's patch is
    /// drawn with: the matrices, the blocks, the levels, the heightmap on
    /// unit 0 and the patch's vertex array. `false` without a terrain.
    pub(super) fn bind_terrain(
        &mut self,
        linked: &LinkedCourse,
        frame: &FrameData,
        store: &Store,
    ) -> bool {
        let Some(t) = &frame.terrain else {
            return false;
        };
        self.ensure_patch(t.terrain.half_size);
        let gl = &self.gl;
        let vars = frame.vars.get(t.slot as usize).copied().unwrap_or_default();
        self.set_matrices(linked, frame, t.model);
        self.bind_blocks(linked, frame, t.slot as usize);
        let u = &linked.uniforms;
        let level = |gl: &glow::Context, at: &Option<(glow::UniformLocation, bool)>, v: f32| {
            // SAFETY: a uniform of the program in use, set by its declared
            // type (a student may declare a level `int`).
            unsafe {
                match at {
                    Some((l, true)) => gl.uniform_1_i32(Some(l), v as i32),
                    Some((l, false)) => gl.uniform_1_f32(Some(l), v),
                    None => {}
                }
            }
        };
        level(gl, &u.tess_inner, vars.tess_inner);
        level(gl, &u.tess_outer, vars.tess_outer);
        // SAFETY: a texture of this context on unit 0; the patch's vertex
        // array holds four corners.
        unsafe {
            gl.active_texture(glow::TEXTURE0);
            gl.bind_texture(
                glow::TEXTURE_2D,
                Some(store.texture_or(Some(t.terrain.heightmap), &store.white)),
            );
            spread_height(gl);
            gl.bind_vertex_array(Some(self.patch.vao));
            gl.patch_parameter_i32(glow::PATCH_VERTICES, 4);
        }
        true
    }

    fn draw_terrain(&mut self, frame: &FrameData, store: &Store) -> u32 {
        let key = (CourseProgram::Terrain, frame.config.wireframe);
        let Some(linked) = self.programs.remove(&key) else {
            return 0;
        };
        let drawn = self.bind_terrain(&linked, frame, store);
        if drawn {
            // SAFETY: the patch's vertex array, bound above, holds four corners.
            unsafe { self.gl.draw_arrays(glow::PATCHES, 0, 4) };
        }
        self.programs.insert(key, linked);
        u32::from(drawn)
    }

    fn draw_meshes(&self, frame: &FrameData, store: &Store) -> (u32, Option<glow::Program>) {
        let gl = &self.gl;
        let mut draws = 0;
        let mut first = None;
        for d in &frame.draws {
            let Some(mesh) = store.mesh(d.mesh) else {
                continue;
            };
            let vars = frame.vars.get(d.slot as usize).copied().unwrap_or_default();
            let which = CourseProgram::for_illumination(vars.switches.illumination);
            let Some(linked) = self.programs.get(&(which, false)) else {
                continue;
            };
            first.get_or_insert(linked.raw);
            self.set_matrices(linked, frame, d.model);
            self.bind_blocks(linked, frame, d.slot as usize);
            let u = &linked.uniforms;
            // Every unit is bound on every draw, so a shader that samples a
            // texture it was told is absent reads white or a flat normal,
            // never the previous draw's texture.
            let color = store.texture_or(
                d.color_texture.filter(|_| vars.switches.color_texture),
                &store.white,
            );
            let normal = store.texture_or(
                d.normal_texture.filter(|_| vars.switches.normal_texture),
                &store.flat_normal,
            );
            // SAFETY: uniforms of the program in use; textures of this
            // context bound to units 0 and 1.
            unsafe {
                gl.uniform_1_i32(u.tex_coul.as_ref(), 0);
                gl.uniform_1_i32(u.tex_norm.as_ref(), 1);
                gl.active_texture(glow::TEXTURE0);
                gl.bind_texture(glow::TEXTURE_2D, Some(color));
                gl.active_texture(glow::TEXTURE1);
                gl.bind_texture(glow::TEXTURE_2D, Some(normal));
                gl.active_texture(glow::TEXTURE0);
            }
            mesh.draw(gl);
            draws += 1;
        }
        (draws, first)
    }
}

/// The heightmap seen with every component equal, as the course's grey
/// image is: lueur stores only its red channel.
fn spread_height(gl: &glow::Context) {
    let swizzle = [glow::RED, glow::RED, glow::RED, glow::ONE].map(|c| c as i32);
    // SAFETY: a parameter of the texture bound to unit 0's 2-D target.
    unsafe { gl.tex_parameter_i32_slice(glow::TEXTURE_2D, glow::TEXTURE_SWIZZLE_RGBA, &swizzle) };
}

impl Renderer {
    /// Draws `frame` into `target` (`w`×`h` pixels from the frame's
    /// origin) with the course's programs and lueur's overlay.
    pub(crate) fn render_course(&mut self, frame: &FrameData, target: Target<'_>, w: u32, h: u32) {
        if let Err(e) = self.prepare_course(frame) {
            log::error!("{e}");
        }
        let gl = Arc::clone(&self.gl);
        begin_frame(&gl, frame, target, w, h);
        let polygons = if frame.config.wireframe {
            glow::LINE
        } else {
            glow::FILL
        };
        // SAFETY: plain state; the course's fragment shaders write output
        // 0 only, so only the colour buffer is drawn into.
        unsafe {
            gl.polygon_mode(glow::FRONT_AND_BACK, polygons);
            if target.has_aov() {
                gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
            }
        }
        let (terrain, (meshes, first)) = match self.course.as_mut() {
            Some(host) => (
                host.draw_terrain(frame, &self.store),
                host.draw_meshes(frame, &self.store),
            ),
            None => (0, (0, None)),
        };
        self.stats.draw_calls = terrain + meshes;
        self.stats.texture_binds = 2 * meshes + terrain;
        self.last_mesh_program = first;
        // SAFETY: plain state.
        unsafe { gl.polygon_mode(glow::FRONT_AND_BACK, glow::FILL) };
        self.draw_overlay(frame);
        // SAFETY: restores the default bindings.
        unsafe {
            gl.bind_vertex_array(None);
            gl.use_program(None);
            if let Target::Offscreen(o) = target {
                gl.draw_buffers(&o.draw_buffers());
                gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            }
        }
    }
}
