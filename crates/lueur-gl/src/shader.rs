//! Shader sources and programs. Sources come from `shaders/` on disk (so
//! `v` and the file watcher can reload them), from the copies embedded
//! in the binary, or from wherever a front door read them (a browser
//! fetches them from its server). The files carry no `#version` line: the
//! builder writes the context's [`Dialect`] first (`#version 410 core`,
//! or `#version 300 es` and precision qualifiers), then the defines, then
//! the stage's file with each `#include "file"` expanded, with `#line`
//! directives whose source-string numbers map back to file names, so a
//! driver message names the file and the line that caused it.
//!
//! GLSL 4.10 has no `layout(binding = …)`: a program's uniform blocks and
//! samplers are bound by name after linking, from its [`Bindings`], and a
//! block or sampler the table leaves out is a link error.
//!
//! A failed compile or link returns an error and leaves every existing
//! program untouched: the caller keeps drawing with the last good one.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glow::HasContext;
use lueur_mesh::file::read_text;

use crate::dialect::Dialect;

/// Declares the shader files once: their names, and their text embedded
/// in the binary.
macro_rules! shader_files {
    ($($name:literal),* $(,)?) => {
        /// Every shader file lueur uses.
        pub const SHADER_FILES: &[&str] = &[$($name),*];

        const EMBEDDED: &[(&str, &str)] =
            &[$(($name, include_str!(concat!("../../../shaders/", $name)))),*];
    };
}

shader_files!(
    "lighting.glsl",
    "attribs.glsl",
    "texels.glsl",
    "terrain.glsl",
    "terrain_attribs.glsl",
    "main.vert",
    "main.frag",
    "depth.frag",
    "floor.frag",
    "unlit.vert",
    "unlit.frag",
    "terrain.vert",
    "terrain_grid.vert",
    "terrain.tesc",
    "terrain.tese",
    "terrain.frag",
);

/// The `#version` every stage is compiled with on a desktop context: GLSL
/// 4.10, which every desktop context lueur accepts (OpenGL 4.1 core or
/// newer) compiles, macOS's included. Nothing lueur's shaders do needs a
/// newer one. WebGL2 gets `300 es` ([`Dialect`]).
pub const GLSL_VERSION: &str = "410 core";

/// Largest shader file read, in bytes; lueur's are a few kilobytes.
pub const MAX_SHADER_FILE_BYTES: u64 = 1 << 20;

/// A shader problem, with the file and line when known.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ShaderError {
    /// A file could not be read.
    #[error("{path}: {reason}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        reason: String,
    },
    /// A file is empty (an editor may be in the middle of saving it).
    #[error("{path}: the file is empty (still being saved?)")]
    Empty {
        /// The file.
        path: String,
    },
    /// `#include` names a file that is not a shader file, or includes recurse.
    #[error("{path}:{line}: {reason}")]
    Include {
        /// The including file.
        path: String,
        /// The `#include` line.
        line: usize,
        /// Why.
        reason: String,
    },
    /// A file has a `#version` line, which the builder writes itself.
    #[error(
        "{path}:{line}: remove this `#version` line: lueur writes `#version {GLSL_VERSION}` (`#version 300 es` on WebGL2) itself"
    )]
    Version {
        /// The file.
        path: String,
        /// The `#version` line.
        line: usize,
    },
    /// A file a program needs does not exist.
    #[error("{path}: no such file{}", found(.similar))]
    Missing {
        /// The file.
        path: String,
        /// Names beside it that may be the one meant.
        similar: Vec<String>,
    },
    /// A file's text holds a NUL character, where a driver stops reading.
    #[error("{path}:{line}: a NUL byte (character 0) in the text; a driver reads no further")]
    NulByte {
        /// The file.
        path: String,
        /// The NUL's line.
        line: usize,
    },
    /// A course file does not start with its `#version` line.
    #[error("{path}:{line}: {}", no_version(.found))]
    NoVersion {
        /// The file.
        path: String,
        /// The line of what comes first.
        line: usize,
        /// That line, or `None` when the file holds only comments.
        found: Option<String>,
    },
    /// The driver refused to compile a stage.
    #[error("compile error in {stage}:\n{log}")]
    Compile {
        /// The stage's file.
        stage: String,
        /// The driver's messages, rewritten as `file:line: message`.
        log: String,
    },
    /// The driver refused to link.
    #[error("link error in program {program}:\n{log}")]
    Link {
        /// The program.
        program: String,
        /// The driver's messages.
        log: String,
    },
    /// A GL object could not be created.
    #[error("{0}")]
    Gl(String),
}

fn found(similar: &[String]) -> String {
    if similar.is_empty() {
        String::new()
    } else {
        format!(" (found {}?)", similar.join(" or "))
    }
}

fn no_version(found: &Option<String>) -> String {
    let first = match found {
        Some(line) => format!("`{line}` comes before any `#version` line"),
        None => "no `#version` line, only comments".to_string(),
    };
    format!("{first}: the course's files start with `#version 410`")
}

/// The text of every shader file, and where it came from.
#[derive(Clone, Debug)]
pub struct ShaderLibrary {
    dir: Option<PathBuf>,
    files: HashMap<String, String>,
}

impl ShaderLibrary {
    /// The sources compiled into the binary.
    pub fn embedded() -> Self {
        Self {
            dir: None,
            files: EMBEDDED
                .iter()
                .map(|(n, s)| (n.to_string(), s.to_string()))
                .collect(),
        }
    }

    /// Reads every shader file from `dir` (regular files of at most
    /// [`MAX_SHADER_FILE_BYTES`]).
    pub fn from_dir(dir: &Path) -> Result<Self, ShaderError> {
        let mut lib = Self {
            dir: Some(dir.to_path_buf()),
            files: HashMap::new(),
        };
        lib.reload()?;
        Ok(lib)
    }

    /// The folder the sources are read from, if any.
    pub fn dir(&self) -> Option<&Path> {
        self.dir.as_deref()
    }

    /// Re-reads the files from the folder. On error nothing changes.
    pub fn reload(&mut self) -> Result<(), ShaderError> {
        let Some(dir) = &self.dir else {
            return Ok(());
        };
        let mut files = HashMap::new();
        for name in SHADER_FILES {
            let path = dir.join(name);
            let text = read_text(&path, MAX_SHADER_FILE_BYTES).map_err(|e| ShaderError::Io {
                path: path.display().to_string(),
                reason: e.problem.to_string(),
            })?;
            files.insert(name.to_string(), text);
        }
        self.files = files;
        Ok(())
    }

    /// Replaces one file's text (for tests and for the HUD's editor).
    pub fn set_source(&mut self, name: &str, text: &str) {
        self.files.insert(name.to_string(), text.to_string());
    }

    /// One file's text.
    pub fn source(&self, name: &str) -> Option<&str> {
        self.files.get(name).map(String::as_str)
    }

    fn display_path(&self, name: &str) -> String {
        match &self.dir {
            Some(d) => d.join(name).display().to_string(),
            None => format!("shaders/{name} (embedded)"),
        }
    }

    /// The full text of a stage in `dialect`: `#version` and the
    /// dialect's preamble, the defines, then the file with its includes
    /// expanded. `files[i]` is the file behind GLSL source-string number `i`.
    pub fn assemble(
        &self,
        dialect: Dialect,
        stage: &str,
        defines: &[(String, String)],
    ) -> Result<Assembled, ShaderError> {
        let text = self.text_of(stage)?;
        let mut out = Assembled {
            text: String::new(),
            files: vec![self.display_path(stage)],
        };
        let _ = writeln!(out.text, "#version {}", dialect.version());
        out.text.push_str(dialect.preamble());
        for (name, value) in defines {
            let _ = writeln!(out.text, "#define {name} {value}");
        }
        let _ = writeln!(out.text, "#line 1 0");
        self.expand(
            stage,
            0,
            text.lines(),
            &mut out,
            &mut vec![stage.to_string()],
        )?;
        Ok(out)
    }

    fn text_of(&self, name: &str) -> Result<&str, ShaderError> {
        let text = self.files.get(name).ok_or_else(|| ShaderError::Io {
            path: self.display_path(name),
            reason: "no such shader file".into(),
        })?;
        if text.trim().is_empty() {
            return Err(ShaderError::Empty {
                path: self.display_path(name),
            });
        }
        Ok(text)
    }

    fn expand<'a>(
        &self,
        name: &str,
        index: usize,
        lines: impl Iterator<Item = &'a str>,
        out: &mut Assembled,
        stack: &mut Vec<String>,
    ) -> Result<(), ShaderError> {
        for (offset, line) in lines.enumerate() {
            let number = offset + 1;
            let directive = line.trim_start();
            if directive.starts_with('#') && directive[1..].trim_start().starts_with("version") {
                return Err(ShaderError::Version {
                    path: self.display_path(name),
                    line: number,
                });
            }
            let Some(rest) = directive.strip_prefix("#include") else {
                out.text.push_str(line);
                out.text.push('\n');
                continue;
            };
            let include_err = |reason: String| ShaderError::Include {
                path: self.display_path(name),
                line: number,
                reason,
            };
            let target = rest
                .trim()
                .strip_prefix('"')
                .and_then(|r| r.strip_suffix('"'))
                .ok_or_else(|| include_err("expected #include \"file\"".into()))?;
            if stack.iter().any(|s| s == target) {
                return Err(include_err(format!("{target} includes itself")));
            }
            let text = self
                .text_of(target)
                .map_err(|e| include_err(e.to_string()))?;
            let child = out.files.len();
            out.files.push(self.display_path(target));
            let _ = writeln!(out.text, "#line 1 {child}");
            stack.push(target.to_string());
            self.expand(target, child, text.lines(), out, stack)?;
            stack.pop();
            let _ = writeln!(out.text, "#line {} {index}", number + 1);
        }
        Ok(())
    }
}

/// A stage's assembled source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Assembled {
    /// What the driver compiles.
    pub text: String,
    /// File name of each GLSL source-string number.
    pub files: Vec<String>,
}

impl Assembled {
    /// Rewrites a driver log so each message starts with `file:line:`.
    /// Understands Mesa's `0:12(5): error: …`, NVIDIA's
    /// `0(12) : error C0000: …` and ANGLE's (browsers') `ERROR: 0:12: …`;
    /// other lines pass through.
    pub fn rewrite_log(&self, log: &str) -> String {
        log.lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| self.rewrite_line(l))
            .collect::<Vec<_>>()
            .join("\n")
    }

    fn rewrite_line(&self, line: &str) -> String {
        // ANGLE puts the kind first; the other drivers put it in the message.
        let (kind, rest) = [("ERROR: ", "error: "), ("WARNING: ", "warning: ")]
            .iter()
            .find_map(|(prefix, kind)| line.strip_prefix(prefix).map(|r| (*kind, r)))
            .unwrap_or(("", line));
        match self.locate(rest) {
            Some((file, line_no, message)) => format!("{file}:{line_no}: {kind}{message}"),
            None => line.to_string(),
        }
    }

    /// The file, line and message of a driver message that starts with
    /// `source:line` or `source(line)`.
    fn locate<'a>(&'a self, line: &'a str) -> Option<(&'a str, usize, &'a str)> {
        let digits = |s: &str| s.chars().take_while(char::is_ascii_digit).count();
        let n = digits(line);
        let source = line[..n].parse::<usize>().ok()?;
        let rest = &line[n..];
        let (sep, after) = match rest.chars().next() {
            Some(c @ (':' | '(')) => (c, &rest[1..]),
            _ => return None,
        };
        let m = digits(after);
        let line_no = after[..m].parse::<usize>().ok()?;
        let mut tail = &after[m..];
        tail = match sep {
            ':' => tail
                .strip_prefix('(')
                .map_or(tail, |t| t.split_once(')').map_or(t, |(_, r)| r)),
            _ => tail.strip_prefix(')').unwrap_or(tail),
        };
        let message = tail.trim_start_matches([' ', ':']).trim();
        let file = self.files.get(source)?;
        Some((file, line_no, message))
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    fn lib(files: &[(&str, &str)]) -> ShaderLibrary {
        let mut l = ShaderLibrary::embedded();
        for (n, t) in files {
            l.set_source(n, t);
        }
        l
    }

    #[test]
    fn includes_map_back_to_files_and_lines() {
        let l = lib(&[
            (
                "main.vert",
                "// a\n#include \"lighting.glsl\"\nvoid main() {}\n",
            ),
            ("lighting.glsl", "float x;\nfloat y;\n"),
        ]);
        let a = l
            .assemble(
                Dialect::Glsl410,
                "main.vert",
                &[("NB_LUMIERES".into(), "2".into())],
            )
            .unwrap();
        assert!(a.text.starts_with(
            "#version 410 core\n#define NB_LUMIERES 2\n#line 1 0\n// a\n#line 1 1\nfloat x;"
        ));
        assert!(a.text.contains("#line 3 0\nvoid main() {}"));
        assert_eq!(a.files.len(), 2);
        let mesa = a.rewrite_log("1:2(7): error: `y' redeclared");
        assert_eq!(
            mesa,
            "shaders/lighting.glsl (embedded):2: error: `y' redeclared"
        );
        let nvidia = a.rewrite_log("0(3) : error C0000: syntax error");
        assert_eq!(
            nvidia,
            "shaders/main.vert (embedded):3: error C0000: syntax error"
        );
        assert_eq!(a.rewrite_log("warning: something"), "warning: something");
        let angle = a.rewrite_log("ERROR: 1:2: 'y' : redefinition");
        assert_eq!(
            angle,
            "shaders/lighting.glsl (embedded):2: error: 'y' : redefinition"
        );
        assert_eq!(
            a.rewrite_log("ERROR: 2 compilation errors."),
            "ERROR: 2 compilation errors."
        );
    }

    #[test]
    fn empty_and_bad_files_are_errors_naming_the_file() {
        let l = lib(&[("main.frag", "   \n")]);
        let e = l.assemble(Dialect::Glsl410, "main.frag", &[]).unwrap_err();
        assert!(matches!(e, ShaderError::Empty { .. }));
        assert!(e.to_string().contains("main.frag"));
        let l = lib(&[("main.frag", "// ok\n#include \"nope.glsl\"\n")]);
        let e = l
            .assemble(Dialect::Glsl410, "main.frag", &[])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("main.frag") && e.contains(":2:") && e.contains("nope.glsl"),
            "{e}"
        );
        let l = lib(&[("lighting.glsl", "#include \"lighting.glsl\"\n")]);
        assert!(
            l.assemble(Dialect::Glsl410, "main.frag", &[])
                .unwrap_err()
                .to_string()
                .contains("includes itself")
        );
    }

    #[test]
    fn a_version_line_in_a_file_is_an_error_naming_its_line() {
        let l = lib(&[("main.frag", "#version 450 core\nvoid main(){}\n")]);
        let e = l.assemble(Dialect::Glsl410, "main.frag", &[]).unwrap_err();
        assert_eq!(
            e,
            ShaderError::Version {
                path: "shaders/main.frag (embedded)".into(),
                line: 1
            }
        );
        assert!(e.to_string().contains("#version 410 core"), "{e}");
        let l = lib(&[("texels.glsl", "float a;\n  #  version 410\n")]);
        let e = l.assemble(Dialect::Glsl410, "main.frag", &[]).unwrap_err();
        assert!(
            matches!(&e, ShaderError::Version { path, line: 2 } if path.contains("texels.glsl")),
            "{e}"
        );
    }

    #[test]
    fn shipped_shaders_leave_the_version_and_bindings_to_the_builder() {
        let l = ShaderLibrary::embedded();
        for f in SHADER_FILES {
            let text = l.source(f).unwrap_or_default();
            for (i, line) in text.lines().enumerate() {
                let code = line.split("//").next().unwrap_or_default();
                // Neither is GLSL 4.10; the test run on an OpenGL 4.1
                // context compiles the rest.
                assert!(
                    !code.contains("binding") && !code.contains("std430"),
                    "shaders/{f}:{}: needs GLSL 4.20 or newer: {line}",
                    i + 1
                );
            }
            let stage = !f.ends_with(".glsl");
            if stage {
                for dialect in [Dialect::Glsl410, Dialect::Essl300] {
                    l.assemble(dialect, f, &[])
                        .unwrap_or_else(|e| panic!("{e}"));
                }
            }
        }
    }

    #[test]
    fn es_stages_get_the_es_preamble_and_declare_no_blocks_between_stages() {
        let l = ShaderLibrary::embedded();
        let a = l
            .assemble(
                Dialect::Essl300,
                "main.frag",
                &[("NB_LUMIERES".into(), "3".into())],
            )
            .unwrap();
        assert!(a.text.starts_with(
            "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n#define NB_LUMIERES 3\n#line 1 0\n"
        ));
        // Every stage but the tessellation pipeline's is built on WebGL2,
        // where blocks between stages (`out Attribs { … }`) do not exist.
        let tessellation = ["terrain.vert", "terrain.tesc", "terrain.tese"];
        for f in SHADER_FILES
            .iter()
            .filter(|f| !f.ends_with(".glsl") && !tessellation.contains(f))
        {
            let text = l.assemble(Dialect::Essl300, f, &[]).unwrap().text;
            let words: Vec<&str> = text
                .lines()
                .map(|line| line.split("//").next().unwrap_or_default())
                .flat_map(str::split_whitespace)
                .collect();
            for w in words.windows(3) {
                assert!(
                    !(matches!(w[0], "in" | "out") && (w[2] == "{" || w[1].ends_with('{'))),
                    "{f}: a block between stages: {}",
                    w.join(" ")
                );
            }
        }
    }

    #[test]
    fn embedded_library_has_every_file() {
        let l = ShaderLibrary::embedded();
        for f in SHADER_FILES {
            assert!(l.source(f).is_some_and(|s| !s.is_empty()), "{f}");
        }
    }
}
