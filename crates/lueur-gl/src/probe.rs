//! The rasteriser as a measuring instrument: triangles given in clip
//! space are drawn with the depth test, and each pixel reads back which
//! triangle covers it and the perspective-correct barycentric weights of
//! its centre in that triangle — the weights the driver interpolates any
//! other shader's outputs with. A CPU reference can then interpolate
//! whatever per-vertex data it likes (positions, normals, texture
//! coordinates, Gouraud colours) exactly as a shader's `in` variables
//! would be, without knowing anything of that shader.

use std::sync::Arc;

use glow::HasContext;

use crate::target::{ColorFormat, Offscreen, OffscreenSpec};

const VERTEX: &str = "#version 410 core
layout(location = 0) in vec4 clip;
out vec3 poids;
flat out int triangle;
void main()
{
    gl_Position = clip;
    poids = vec3(gl_VertexID % 3 == 0, gl_VertexID % 3 == 1, gl_VertexID % 3 == 2);
    triangle = gl_VertexID / 3;
}
";

const FRAGMENT: &str = "#version 410 core
in vec3 poids;
flat in int triangle;
out vec4 sortie;
void main()
{
    sortie = vec4(float(triangle), poids);
}
";

/// What covers one pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbePixel {
    /// The triangle's index in the list given (vertices `3t`, `3t+1`, `3t+2`).
    pub triangle: u32,
    /// The weights of its three vertices at the pixel's centre (sum 1).
    pub weights: [f32; 3],
}

/// Which faces are drawn (counter-clockwise is the front, as GL's default).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Faces {
    /// Both, nearest first: what a shader without culling shows.
    Both,
    /// Front faces only.
    Front,
    /// Back faces only: behind a convex object's front, its inside.
    Back,
}

/// The probe's program and vertex buffer; dropping it frees them.
pub struct Probe {
    gl: Arc<glow::Context>,
    program: glow::Program,
    vao: glow::VertexArray,
    vbo: glow::Buffer,
}

/// Compiles and links a program of lueur's own tools (the probe, the
/// comparison pass) from a vertex and a fragment shader written for 4.1
/// core; `what` names it in the error. Nothing is left behind on error.
pub(crate) fn tool_program(
    gl: &glow::Context,
    what: &str,
    vertex: &str,
    fragment: &str,
) -> Result<glow::Program, String> {
    let compile = |kind: u32, text: &str| -> Result<glow::Shader, String> {
        // SAFETY: shader object calls on the current context; deleted on error.
        unsafe {
            let s = gl.create_shader(kind)?;
            gl.shader_source(s, text);
            gl.compile_shader(s);
            if !gl.get_shader_compile_status(s) {
                let log = gl.get_shader_info_log(s);
                gl.delete_shader(s);
                return Err(format!("{what}'s shader does not compile: {log}"));
            }
            Ok(s)
        }
    };
    let vs = compile(glow::VERTEX_SHADER, vertex)?;
    let fs = match compile(glow::FRAGMENT_SHADER, fragment) {
        Ok(fs) => fs,
        Err(e) => {
            // SAFETY: the vertex shader was created above and is unused.
            unsafe { gl.delete_shader(vs) };
            return Err(e);
        }
    };
    // SAFETY: program calls on the current context; the shaders are
    // deleted once linked, the program on a failed link.
    unsafe {
        let program = match gl.create_program() {
            Ok(p) => p,
            Err(e) => {
                gl.delete_shader(vs);
                gl.delete_shader(fs);
                return Err(e);
            }
        };
        gl.attach_shader(program, vs);
        gl.attach_shader(program, fs);
        gl.link_program(program);
        for s in [vs, fs] {
            gl.detach_shader(program, s);
            gl.delete_shader(s);
        }
        if !gl.get_program_link_status(program) {
            let log = gl.get_program_info_log(program);
            gl.delete_program(program);
            return Err(format!("{what}'s program does not link: {log}"));
        }
        Ok(program)
    }
}

impl Probe {
    /// Builds the probe's program on the current context.
    pub fn new(gl: &Arc<glow::Context>) -> Result<Self, String> {
        let program = tool_program(gl, "the probe", VERTEX, FRAGMENT)?;
        // SAFETY: buffer and vertex array creation on the current context.
        unsafe {
            let vao = gl.create_vertex_array()?;
            let vbo = gl.create_buffer()?;
            gl.bind_vertex_array(Some(vao));
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(vbo));
            gl.enable_vertex_attrib_array(0);
            gl.vertex_attrib_pointer_f32(0, 4, glow::FLOAT, false, 16, 0);
            gl.bind_vertex_array(None);
            Ok(Self {
                gl: Arc::clone(gl),
                program,
                vao,
                vbo,
            })
        }
    }

    /// Draws the triangles `clip` (three vertices each, clip space) into
    /// a `width`×`height` viewport and returns what covers each pixel,
    /// top row first.
    pub fn rasterise(
        &self,
        clip: &[[f32; 4]],
        width: u32,
        height: u32,
        faces: Faces,
    ) -> Result<Vec<Option<ProbePixel>>, String> {
        self.rasterise_with_depth(clip, width, height, faces)
            .map(|(pixels, _)| pixels)
    }

    /// [`Self::rasterise`], and the depth the rasteriser stored at each
    /// pixel (window coordinates, 1 where nothing covers it): what a
    /// shader drawing the same triangles without discarding leaves in its
    /// depth buffer.
    pub fn rasterise_with_depth(
        &self,
        clip: &[[f32; 4]],
        width: u32,
        height: u32,
        faces: Faces,
    ) -> Result<(Vec<Option<ProbePixel>>, Vec<f32>), String> {
        let gl = &self.gl;
        let spec = OffscreenSpec {
            color: ColorFormat::Rgba32F,
            ..OffscreenSpec::rgba8(width, height)
        };
        let target = Offscreen::new(gl, spec)?;
        let count = (clip.len() / 3 * 3) as i32;
        // SAFETY: the buffer is filled from the slice drawn, `count` never
        // exceeds its vertices; plain state, restored before returning.
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(target.fbo));
            gl.viewport(0, 0, width.max(1) as i32, height.max(1) as i32);
            gl.disable(glow::SCISSOR_TEST);
            gl.disable(glow::BLEND);
            gl.enable(glow::DEPTH_TEST);
            gl.depth_func(glow::LESS);
            gl.depth_mask(true);
            gl.color_mask(true, true, true, true);
            gl.polygon_mode(glow::FRONT_AND_BACK, glow::FILL);
            gl.clear_color(-1.0, 0.0, 0.0, 0.0);
            gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
            match faces {
                Faces::Both => gl.disable(glow::CULL_FACE),
                Faces::Front | Faces::Back => {
                    gl.enable(glow::CULL_FACE);
                    gl.cull_face(if faces == Faces::Front {
                        glow::BACK
                    } else {
                        glow::FRONT
                    });
                }
            }
            gl.use_program(Some(self.program));
            gl.bind_vertex_array(Some(self.vao));
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(self.vbo));
            gl.buffer_data_u8_slice(
                glow::ARRAY_BUFFER,
                bytemuck::cast_slice(clip),
                glow::STREAM_DRAW,
            );
            if count > 0 {
                gl.draw_arrays(glow::TRIANGLES, 0, count);
            }
            gl.disable(glow::CULL_FACE);
            gl.bind_vertex_array(None);
            gl.use_program(None);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
        let pixels = target.read_color_f32(gl);
        let depth = target.read_depth(gl);
        target.delete(gl);
        let pixels = pixels
            .into_iter()
            .map(|p| {
                (p[0] >= 0.0).then(|| ProbePixel {
                    triangle: p[0] as u32,
                    weights: [p[1], p[2], p[3]],
                })
            })
            .collect();
        Ok((pixels, depth))
    }
}

impl Drop for Probe {
    fn drop(&mut self) {
        // SAFETY: the objects belong to this context and nothing uses them
        // after the probe is gone.
        unsafe {
            self.gl.delete_program(self.program);
            self.gl.delete_vertex_array(self.vao);
            self.gl.delete_buffer(self.vbo);
        }
    }
}
