//! A host for the course's own shaders: a `nuanceurs/` folder written for
//! the course's C++ skeleton (eight files, `#version 410`), run unchanged
//! in place of lueur's lit programs. The renderer keeps its meshes,
//! textures, overlay and frame; only the lit meshes and the terrain are
//! drawn with the folder's Gouraud, Phong and terrain programs.
//!
//! `sources` reads the folder and links a program, `reflect` finds the
//! four uniform blocks and their members through the driver, `draw`
//! draws a frame with them. Programs are built when a frame first needs
//! them; a program that failed is not retried until the next reload, and
//! a reload replaces every program or none, so the last good ones keep
//! drawing while a file has an error.

mod capture;
mod draw;
mod interface;
mod reflect;
mod sources;

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

use glow::HasContext;
use lueur_core::extract::FrameData;

pub use capture::{CourseTerrainCapture, TessPrimitives};
pub use sources::{
    COURSE_FILES, CourseProgram, CourseShaders, FileState, SourceNote, course_folder_problem,
};

use super::Renderer;
use crate::mesh::{FloatVertices, location};
use crate::shader::ShaderError;
use crate::target::Target;
use reflect::Reflection;

/// A program is cached per kind and per polygon mode: Mesa's llvmpipe
/// keeps a tessellation program's polygon mode from its first draws
/// (see the terrain's own program), so the wireframe terrain gets its own.
type Key = (CourseProgram, bool);

/// Bytes of a terrain corner: position xyz, then texture coordinates st.
const CORNER_BYTES: usize = 5 * 4;

/// Locations of the plain uniforms the host sets.
#[derive(Debug, Default)]
struct Uniforms {
    matr_model: Option<glow::UniformLocation>,
    matr_visu: Option<glow::UniformLocation>,
    matr_proj: Option<glow::UniformLocation>,
    /// `matrNormale`, and whether it is declared `mat4` rather than `mat3`.
    matr_normale: Option<(glow::UniformLocation, bool)>,
    /// `TessLevelInner`, and whether it is declared an integer.
    tess_inner: Option<(glow::UniformLocation, bool)>,
    /// `TessLevelOuter`, and whether it is declared an integer.
    tess_outer: Option<(glow::UniformLocation, bool)>,
    tex_coul: Option<glow::UniformLocation>,
    tex_norm: Option<glow::UniformLocation>,
}

/// A linked course program; dropping it deletes the GL program.
struct LinkedCourse {
    gl: Arc<glow::Context>,
    raw: glow::Program,
    reflection: Reflection,
    uniforms: Uniforms,
    /// The plain uniforms and attributes the host cannot set or feed.
    interface: Vec<String>,
    /// Why nothing it writes can show, if so.
    silent: Option<String>,
}

impl Drop for LinkedCourse {
    fn drop(&mut self) {
        // SAFETY: the program belongs to this context and nothing uses it
        // after this value is gone.
        unsafe { self.gl.delete_program(self.raw) }
    }
}

/// The declared type of the active plain uniform `name`, if any.
fn uniform_type(gl: &glow::Context, program: glow::Program, name: &str) -> Option<u32> {
    // SAFETY: introspection of a linked program of this context.
    unsafe {
        let count = gl.get_active_uniforms(program);
        (0..count)
            .filter_map(|i| gl.get_active_uniform(program, i))
            .find(|u| u.name == name)
            .map(|u| u.utype)
    }
}

fn build(
    gl: &Arc<glow::Context>,
    shaders: &CourseShaders,
    which: CourseProgram,
) -> Result<LinkedCourse, ShaderError> {
    let raw = sources::link(gl, shaders, which)?;
    Ok(wrap(gl, raw, which))
}

/// A linked program with what the host finds in it.
fn wrap(gl: &Arc<glow::Context>, raw: glow::Program, which: CourseProgram) -> LinkedCourse {
    let reflection = reflect::reflect(gl, raw, which != CourseProgram::Terrain);
    if !reflection.missing.is_empty() {
        log::warn!(
            "course {} program: the host cannot find {}",
            which.label(),
            reflection.missing.join(", ")
        );
    }
    let interface = interface::check(gl, raw, which);
    let silent = interface::silent(gl, raw);
    if !interface.is_empty() {
        log::warn!("course {} program: {}", which.label(), interface.join("; "));
    }
    let integer = |name: &str| {
        matches!(
            uniform_type(gl, raw, name),
            Some(glow::INT | glow::UNSIGNED_INT)
        )
    };
    // SAFETY: uniform lookups on the program just linked.
    let uniforms = unsafe {
        let loc = |n: &str| gl.get_uniform_location(raw, n);
        Uniforms {
            matr_model: loc("matrModel"),
            matr_visu: loc("matrVisu"),
            matr_proj: loc("matrProj"),
            matr_normale: loc("matrNormale").map(|l| {
                let mat4 = uniform_type(gl, raw, "matrNormale") == Some(glow::FLOAT_MAT4);
                (l, mat4)
            }),
            tess_inner: loc("TessLevelInner").map(|l| (l, integer("TessLevelInner"))),
            tess_outer: loc("TessLevelOuter").map(|l| (l, integer("TessLevelOuter"))),
            tex_coul: loc("laTextureCoul"),
            tex_norm: loc("laTextureNorm"),
        }
    };
    LinkedCourse {
        gl: Arc::clone(gl),
        raw,
        reflection,
        uniforms,
        interface,
        silent,
    }
}

/// What the host knows of one program it built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CourseProgramReport {
    /// Which program.
    pub program: CourseProgram,
    /// `Block.member` for each member (or `Block` for each block) the host
    /// looked for and could not find or fill.
    pub missing: Vec<String>,
    /// The plain uniforms and attributes the host cannot set or feed
    /// (a wrong type or location, a name it does not know), one line each.
    pub interface: Vec<String>,
    /// Why nothing the program writes can show, if so (its output is not
    /// the one the host draws into).
    pub silent: Option<String>,
}

/// The course shaders in use and what the host found in them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CourseReport {
    /// The folder.
    pub dir: String,
    /// The programs built so far.
    pub programs: Vec<CourseProgramReport>,
    /// The programs that failed to build since the last reload, with why.
    pub failed: Vec<(CourseProgram, String)>,
}

/// The host's state: the sources, the programs built, the buffers the
/// blocks are written to and the terrain's patch. Dropping it frees them.
pub(crate) struct CourseHost {
    shaders: CourseShaders,
    programs: HashMap<Key, LinkedCourse>,
    failed: HashMap<Key, ShaderError>,
    buffers: [glow::Buffer; 4],
    patch: FloatVertices,
    /// Half side of the corners the patch holds.
    patch_half_size: Option<f32>,
    gl: Arc<glow::Context>,
}

impl CourseHost {
    fn new(gl: &Arc<glow::Context>, shaders: CourseShaders) -> Result<Self, String> {
        // SAFETY: buffer creation on the current context.
        let buffers = unsafe {
            [
                gl.create_buffer()?,
                gl.create_buffer()?,
                gl.create_buffer()?,
                gl.create_buffer()?,
            ]
        };
        Ok(Self {
            shaders,
            programs: HashMap::new(),
            failed: HashMap::new(),
            buffers,
            patch: FloatVertices::new(
                gl,
                CORNER_BYTES,
                &[(location::POSITION, 3, 0), (location::TEXCOORD, 2, 12)],
            )?,
            patch_half_size: None,
            gl: Arc::clone(gl),
        })
    }

    /// Builds `key`'s program unless built; a failure is kept, and
    /// returned, until the next reload. `Ok(true)` when newly built.
    fn ensure(&mut self, key: Key) -> Result<bool, ShaderError> {
        if self.programs.contains_key(&key) {
            return Ok(false);
        }
        if let Some(e) = self.failed.get(&key) {
            return Err(e.clone());
        }
        match build(&self.gl, &self.shaders, key.0) {
            Ok(linked) => {
                self.programs.insert(key, linked);
                Ok(true)
            }
            Err(e) => {
                self.failed.insert(key, e.clone());
                Err(e)
            }
        }
    }

    fn report(&self) -> CourseReport {
        let mut programs: Vec<CourseProgramReport> = Vec::new();
        for ((program, _), linked) in &self.programs {
            if programs.iter().all(|p| p.program != *program) {
                programs.push(CourseProgramReport {
                    program: *program,
                    missing: linked.reflection.missing.clone(),
                    interface: linked.interface.clone(),
                    silent: linked.silent.clone(),
                });
            }
        }
        programs.sort_by_key(|p| p.program as u8);
        let mut failed: Vec<(CourseProgram, String)> = self
            .failed
            .iter()
            .map(|((p, _), e)| (*p, e.to_string()))
            .collect();
        failed.sort_by_key(|(p, _)| *p as u8);
        failed.dedup_by_key(|(p, _)| *p);
        CourseReport {
            dir: self.shaders.dir().display().to_string(),
            programs,
            failed,
        }
    }
}

impl Drop for CourseHost {
    fn drop(&mut self) {
        // SAFETY: the buffers belong to this context and nothing uses them
        // after the host is gone.
        unsafe {
            for b in self.buffers {
                self.gl.delete_buffer(b);
            }
        }
    }
}

/// The programs a frame draws with.
fn keys_of(frame: &FrameData) -> Vec<Key> {
    let mut keys: Vec<Key> = Vec::new();
    let mut add = |k: Key| {
        if !keys.contains(&k) {
            keys.push(k);
        }
    };
    if frame.terrain.is_some() {
        add((CourseProgram::Terrain, frame.config.wireframe));
    }
    for d in &frame.draws {
        let illumination = frame.vars[d.slot as usize].switches.illumination;
        add((CourseProgram::for_illumination(illumination), false));
    }
    keys
}

impl Renderer {
    /// Draws the lit meshes and the terrain with the programs of a course
    /// shader folder from now on, or with lueur's own again (`None`).
    /// Nothing is compiled yet: each program is built when a frame first
    /// needs it (or by [`Self::build_course_program`]).
    pub fn set_course_shaders(
        &mut self,
        shaders: Option<CourseShaders>,
    ) -> Result<(), ShaderError> {
        self.course = match shaders {
            Some(s) => Some(CourseHost::new(&self.gl, s).map_err(ShaderError::Gl)?),
            None => None,
        };
        self.last_error = None;
        Ok(())
    }

    /// Draws `frame` with lueur's own programs even while a course folder
    /// draws the others: the reference a student's picture is compared
    /// with (they draw what the course's own set draws; a test holds
    /// it). The course's programs, their errors and the last frame's
    /// program are left as they were.
    pub fn render_reference(&mut self, frame: &FrameData, target: Target<'_>) {
        let host = self.course.take();
        let error = self.last_error.take();
        let program = self.last_mesh_program;
        self.render(frame, target);
        if let Some(e) = self.last_error.take() {
            log::error!("lueur's reference: {e}");
        }
        self.course = host;
        self.last_error = error;
        self.last_mesh_program = program;
    }

    /// The course shaders in use, if any.
    pub fn course_shaders(&self) -> Option<&CourseShaders> {
        self.course.as_ref().map(|c| &c.shaders)
    }

    /// The course shaders in use, for editing before a
    /// [`Self::rebuild_programs`].
    pub fn course_shaders_mut(&mut self) -> Option<&mut CourseShaders> {
        self.course.as_mut().map(|c| &mut c.shaders)
    }

    /// The course shaders' folder, the programs built and what they lack.
    pub fn course_report(&self) -> Option<CourseReport> {
        self.course.as_ref().map(CourseHost::report)
    }

    /// Builds one course program now (filled polygons), unless it is
    /// built; returns the driver's error with the file and line.
    pub fn build_course_program(&mut self, which: CourseProgram) -> Result<(), ShaderError> {
        let host = self
            .course
            .as_mut()
            .ok_or_else(|| ShaderError::Gl("no course shaders in use".into()))?;
        let result = host.ensure((which, false)).map(|_| ());
        if let Err(e) = &result {
            self.last_error = Some(e.to_string());
        }
        result
    }

    /// Builds the course programs `frame` needs. Only a new failure is an
    /// error; one already reported stays quiet until the next reload.
    pub(crate) fn prepare_course(&mut self, frame: &FrameData) -> Result<(), ShaderError> {
        let Some(host) = self.course.as_mut() else {
            return Ok(());
        };
        let mut first = None;
        for key in keys_of(frame) {
            let known_failure = host.failed.contains_key(&key);
            if let Err(e) = host.ensure(key) {
                if !known_failure {
                    first.get_or_insert(e);
                }
            }
        }
        match first {
            Some(e) => {
                self.last_error = Some(e.to_string());
                Err(e)
            }
            None => Ok(()),
        }
    }

    /// Rebuilds every course program built or tried so far, after
    /// re-reading the folder when `reread`; on any error the previous
    /// programs all stay (and the failures are kept, so a frame does not
    /// try them again).
    pub(crate) fn rebuild_course(&mut self, reread: bool) -> Result<(), ShaderError> {
        let Some(host) = self.course.as_mut() else {
            return Ok(());
        };
        let result = (|| {
            let mut shaders = host.shaders.clone();
            if reread {
                shaders.reload()?;
            }
            let mut keys: Vec<Key> = host
                .programs
                .keys()
                .chain(host.failed.keys())
                .copied()
                .collect();
            keys.sort_by_key(|(p, wireframe)| (*p as u8, *wireframe));
            keys.dedup();
            let mut fresh = HashMap::new();
            let mut failed = HashMap::new();
            let mut first = None;
            for key in keys {
                match build(&self.gl, &shaders, key.0) {
                    Ok(linked) => {
                        fresh.insert(key, linked);
                    }
                    Err(e) => {
                        first.get_or_insert_with(|| e.clone());
                        failed.insert(key, e);
                    }
                }
            }
            host.shaders = shaders;
            match first {
                None => {
                    host.programs = fresh;
                    host.failed.clear();
                    Ok(())
                }
                Some(e) => {
                    host.failed.extend(failed);
                    Err(e)
                }
            }
        })();
        self.last_error = result.as_ref().err().map(ToString::to_string);
        result
    }
}

/// Whether `dir` looks like a course shader folder: it holds at least one
/// of the course's files (see [`course_folder_problem`] for why not).
pub fn is_course_folder(dir: &Path) -> bool {
    course_folder_problem(dir).is_none()
}
