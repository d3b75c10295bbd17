//! Programs: their [`ProgramSpec`] (stages, defines, feedback varyings,
//! [`Bindings`]), the compile and link that turn it into a [`Program`],
//! and the binding of its blocks and samplers by name.

use std::collections::HashMap;
use std::sync::Arc;

use glow::HasContext;

use super::{Assembled, ShaderError, ShaderLibrary};
use crate::dialect::Dialect;

/// A stage of a program: the GL enum and its file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Stage {
    /// `glow::VERTEX_SHADER`, etc.
    pub kind: u32,
    /// The file, e.g. `main.vert`.
    pub file: &'static str,
}

/// Where a program's uniform blocks and samplers are bound, by their GLSL
/// names (GLSL 4.10 has no `layout(binding = …)`). Names the program does
/// not use are skipped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Bindings {
    /// Uniform block name and its binding point (`glUniformBlockBinding`).
    pub blocks: &'static [(&'static str, u32)],
    /// Sampler uniform name and its texture unit (`glUniform1i`).
    pub samplers: &'static [(&'static str, u32)],
}

impl Bindings {
    /// For a program with no uniform block and no sampler.
    pub const NONE: Self = Self {
        blocks: &[],
        samplers: &[],
    };
}

/// How to build one program.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ProgramSpec {
    /// A name for messages.
    pub name: &'static str,
    /// Its stages.
    pub stages: Vec<Stage>,
    /// `#define NAME VALUE` lines.
    pub defines: Vec<(String, String)>,
    /// Transform-feedback varyings captured interleaved, if any.
    pub feedback: Vec<String>,
    /// Where its blocks and samplers are bound.
    pub bindings: Bindings,
}

/// A linked program and the locations of the uniforms lueur sets;
/// dropping it deletes the GL program.
#[derive(Debug)]
pub struct Program {
    gl: Arc<glow::Context>,
    /// The GL program.
    pub raw: glow::Program,
    /// `matrModel`.
    pub matr_model: Option<glow::UniformLocation>,
    /// `matrVisu`.
    pub matr_visu: Option<glow::UniformLocation>,
    /// `matrProj`.
    pub matr_proj: Option<glow::UniformLocation>,
    /// `matrNormale`.
    pub matr_normale: Option<glow::UniformLocation>,
    /// Other uniforms by name, looked up once at link time.
    pub extra: HashMap<&'static str, glow::UniformLocation>,
}

/// Names of the extra uniforms looked up after linking.
pub const EXTRA_UNIFORMS: &[&str] = &[
    "hauteurEchelle",
    "etendueTerrain",
    "lodDistance",
    "positionOeil",
];

fn compile_stage(
    gl: &glow::Context,
    lib: &ShaderLibrary,
    stage: Stage,
    defines: &[(String, String)],
) -> Result<glow::Shader, ShaderError> {
    let assembled = lib.assemble(Dialect::of(gl), stage.file, defines)?;
    compile_assembled(gl, stage.kind, &assembled, lib.display_path(stage.file))
}

/// Compiles one stage of `kind` from `assembled`; a failure's log names
/// the files its lines came from, and the error names `stage`.
pub(crate) fn compile_assembled(
    gl: &glow::Context,
    kind: u32,
    assembled: &Assembled,
    stage: String,
) -> Result<glow::Shader, ShaderError> {
    // SAFETY: plain shader object calls on the current context; the
    // shader is deleted on every error path.
    unsafe {
        let shader = gl.create_shader(kind).map_err(ShaderError::Gl)?;
        gl.shader_source(shader, &assembled.text);
        gl.compile_shader(shader);
        if !gl.get_shader_compile_status(shader) {
            let log = assembled.rewrite_log(&gl.get_shader_info_log(shader));
            gl.delete_shader(shader);
            return Err(ShaderError::Compile { stage, log });
        }
        Ok(shader)
    }
}

/// Compiles and links a program. Nothing is left behind on error.
pub fn build_program(
    gl: &Arc<glow::Context>,
    lib: &ShaderLibrary,
    spec: &ProgramSpec,
) -> Result<Program, ShaderError> {
    let mut shaders = Vec::with_capacity(spec.stages.len());
    for stage in &spec.stages {
        match compile_stage(gl, lib, *stage, &spec.defines) {
            Ok(s) => shaders.push(s),
            Err(e) => {
                // SAFETY: these shaders were created above and are not attached.
                unsafe {
                    for s in shaders {
                        gl.delete_shader(s);
                    }
                }
                return Err(e);
            }
        }
    }
    // SAFETY: program and shader calls on the current context; every
    // object created here is either returned or deleted.
    unsafe {
        let raw = gl.create_program().map_err(ShaderError::Gl)?;
        for s in &shaders {
            gl.attach_shader(raw, *s);
        }
        if !spec.feedback.is_empty() {
            let names: Vec<&str> = spec.feedback.iter().map(String::as_str).collect();
            gl.transform_feedback_varyings(raw, &names, glow::INTERLEAVED_ATTRIBS);
        }
        gl.link_program(raw);
        for s in shaders {
            gl.detach_shader(raw, s);
            gl.delete_shader(s);
        }
        let log = gl.get_program_info_log(raw);
        if !gl.get_program_link_status(raw) {
            gl.delete_program(raw);
            return Err(ShaderError::Link {
                program: spec.name.to_string(),
                log: log.trim().to_string(),
            });
        }
        if !log.trim().is_empty() {
            log::warn!("program {}: link warnings:\n{}", spec.name, log.trim());
        }
        if let Err(log) = bind_by_name(gl, raw, &spec.bindings) {
            gl.delete_program(raw);
            return Err(ShaderError::Link {
                program: spec.name.to_string(),
                log,
            });
        }
        let loc = |name: &str| gl.get_uniform_location(raw, name);
        let extra = EXTRA_UNIFORMS
            .iter()
            .filter_map(|n| loc(n).map(|l| (*n, l)))
            .collect();
        Ok(Program {
            gl: Arc::clone(gl),
            raw,
            matr_model: loc("matrModel"),
            matr_visu: loc("matrVisu"),
            matr_proj: loc("matrProj"),
            matr_normale: loc("matrNormale"),
            extra,
        })
    }
}

fn is_sampler(kind: u32) -> bool {
    [
        glow::SAMPLER_1D,
        glow::SAMPLER_2D,
        glow::SAMPLER_3D,
        glow::SAMPLER_CUBE,
        glow::SAMPLER_2D_RECT,
        glow::SAMPLER_1D_ARRAY,
        glow::SAMPLER_2D_ARRAY,
        glow::SAMPLER_BUFFER,
        glow::SAMPLER_2D_MULTISAMPLE,
        glow::SAMPLER_1D_SHADOW,
        glow::SAMPLER_2D_SHADOW,
        glow::SAMPLER_CUBE_SHADOW,
        glow::SAMPLER_2D_ARRAY_SHADOW,
        glow::INT_SAMPLER_2D,
        glow::INT_SAMPLER_3D,
        glow::INT_SAMPLER_2D_ARRAY,
        glow::UNSIGNED_INT_SAMPLER_2D,
        glow::UNSIGNED_INT_SAMPLER_3D,
        glow::UNSIGNED_INT_SAMPLER_2D_ARRAY,
    ]
    .contains(&kind)
}

/// Binds every active uniform block and sampler of `program` where
/// `bindings` says. One the table leaves out is an error: it would share
/// binding point or unit 0 with another without a word.
fn bind_by_name(
    gl: &glow::Context,
    program: glow::Program,
    bindings: &Bindings,
) -> Result<(), String> {
    let find = |table: &[(&str, u32)], name: &str| {
        table.iter().find(|(n, _)| *n == name).map(|&(_, at)| at)
    };
    // SAFETY: introspection and binding of a linked program of this
    // context (OpenGL 3.1 calls); the program in use is reset to none.
    unsafe {
        let blocks = gl.get_program_parameter_i32(program, glow::ACTIVE_UNIFORM_BLOCKS);
        for index in 0..blocks.max(0) as u32 {
            let name = gl.get_active_uniform_block_name(program, index);
            let point = find(bindings.blocks, &name)
                .ok_or_else(|| format!("uniform block `{name}` has no binding point"))?;
            gl.uniform_block_binding(program, index, point);
        }
        let uniforms = gl.get_program_parameter_i32(program, glow::ACTIVE_UNIFORMS);
        let mut samplers = Vec::new();
        for index in 0..uniforms.max(0) as u32 {
            let Some(u) = gl.get_active_uniform(program, index) else {
                continue;
            };
            if is_sampler(u.utype) {
                let unit = find(bindings.samplers, &u.name)
                    .ok_or_else(|| format!("sampler `{}` has no texture unit", u.name))?;
                samplers.push((gl.get_uniform_location(program, &u.name), unit));
            }
        }
        if !samplers.is_empty() {
            // A sampler's unit is a uniform of the program in use.
            gl.use_program(Some(program));
            for (location, unit) in &samplers {
                gl.uniform_1_i32(location.as_ref(), *unit as i32);
            }
            gl.use_program(None);
        }
    }
    Ok(())
}

impl Drop for Program {
    fn drop(&mut self) {
        // SAFETY: the program belongs to this context and nothing uses it
        // after this value is gone.
        unsafe { self.gl.delete_program(self.raw) }
    }
}
