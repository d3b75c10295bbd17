//! The course's shader folder: its eight files, which of them make each
//! program, and the compile and link of one program from them, unchanged
//! (no include, no define: the files are the student's). A driver message
//! is rewritten to name the file and the line, as for lueur's own shaders.
//!
//! Before linking, the attributes are bound to the course's locations and
//! `FragColor` to output 0, so files that omit the `layout(location)`
//! qualifiers work too (an explicit qualifier wins over a binding).

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glow::HasContext;

use crate::mesh::location;
use lueur_mesh::file::{FileProblem, read_text};

use crate::shader::{Assembled, MAX_SHADER_FILE_BYTES, ShaderError, compile_assembled};

/// The files of a course shader folder, in the order the course lists them.
pub const COURSE_FILES: [&str; 8] = [
    "gouraud.sommets.glsl",
    "gouraud.fragments.glsl",
    "phong.sommets.glsl",
    "phong.fragments.glsl",
    "tess.sommets.glsl",
    "tess.ctrl.glsl",
    "tess.eval.glsl",
    "tess.fragments.glsl",
];

/// One of the three programs the course builds from its files.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CourseProgram {
    /// `gouraud.*`: lighting per vertex (`typeIllumination` 0).
    Gouraud,
    /// `phong.*`: lighting per fragment (`typeIllumination` 1).
    Phong,
    /// `tess.*`: the terrain.
    Terrain,
}

/// A stage of a course program: its kind, its file, and whether the
/// program may go without it (the terrain's control shader).
struct CourseStage {
    kind: u32,
    file: &'static str,
    optional: bool,
}

const fn stage(kind: u32, file: &'static str, optional: bool) -> CourseStage {
    CourseStage {
        kind,
        file,
        optional,
    }
}

impl CourseProgram {
    /// The three programs.
    pub const ALL: [CourseProgram; 3] = [Self::Gouraud, Self::Phong, Self::Terrain];

    /// The name messages and the state report use.
    pub fn label(self) -> &'static str {
        match self {
            Self::Gouraud => "gouraud",
            Self::Phong => "phong",
            Self::Terrain => "terrain",
        }
    }

    /// The program a lit mesh uses for `typeIllumination`.
    pub fn for_illumination(type_illumination: i32) -> Self {
        if type_illumination == 0 {
            Self::Gouraud
        } else {
            Self::Phong
        }
    }

    /// The files this program is built from.
    pub fn files(self) -> Vec<&'static str> {
        self.stages().iter().map(|s| s.file).collect()
    }

    fn stages(self) -> &'static [CourseStage] {
        const GOURAUD: &[CourseStage] = &[
            stage(glow::VERTEX_SHADER, COURSE_FILES[0], false),
            stage(glow::FRAGMENT_SHADER, COURSE_FILES[1], false),
        ];
        const PHONG: &[CourseStage] = &[
            stage(glow::VERTEX_SHADER, COURSE_FILES[2], false),
            stage(glow::FRAGMENT_SHADER, COURSE_FILES[3], false),
        ];
        // Empty terrain files are skipped, as the course's skeleton does;
        // without a control shader the driver's default levels apply.
        const TERRAIN: &[CourseStage] = &[
            stage(glow::VERTEX_SHADER, COURSE_FILES[4], false),
            stage(glow::TESS_CONTROL_SHADER, COURSE_FILES[5], true),
            stage(glow::TESS_EVALUATION_SHADER, COURSE_FILES[6], false),
            stage(glow::FRAGMENT_SHADER, COURSE_FILES[7], false),
        ];
        match self {
            Self::Gouraud => GOURAUD,
            Self::Phong => PHONG,
            Self::Terrain => TERRAIN,
        }
    }
}

/// The text of a course shader folder. A file that is absent reads as
/// empty: the course's skeleton ships some of them empty.
#[derive(Clone, Debug)]
pub struct CourseShaders {
    dir: PathBuf,
    files: HashMap<&'static str, String>,
}

impl CourseShaders {
    /// Reads the eight files of `dir`; fails when `dir` is not a folder
    /// or a file exists but cannot be read.
    pub fn from_dir(dir: &Path) -> Result<Self, ShaderError> {
        let mut shaders = Self {
            dir: dir.to_path_buf(),
            files: HashMap::new(),
        };
        shaders.reload()?;
        Ok(shaders)
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Re-reads the files. On error nothing changes.
    pub fn reload(&mut self) -> Result<(), ShaderError> {
        if !self.dir.is_dir() {
            return Err(ShaderError::Io {
                path: self.dir.display().to_string(),
                reason: "not a folder of course shaders".into(),
            });
        }
        let mut files = HashMap::new();
        for name in COURSE_FILES {
            let path = self.dir.join(name);
            // Bounded like lueur's own shader files: a device, a FIFO or
            // a huge file is refused by name, never read.
            let text = match read_text(&path, MAX_SHADER_FILE_BYTES) {
                Ok(text) => text,
                Err(e) if matches!(e.problem, FileProblem::NotFound) => String::new(),
                Err(e) => {
                    return Err(ShaderError::Io {
                        path: path.display().to_string(),
                        reason: e.problem.to_string(),
                    });
                }
            };
            files.insert(name, text);
        }
        self.files = files;
        Ok(())
    }

    /// One file's text (empty when absent); `None` for a name that is
    /// not one of [`COURSE_FILES`].
    pub fn source(&self, name: &str) -> Option<&str> {
        self.files.get(name).map(String::as_str)
    }

    /// Replaces one file's text in memory; a name outside
    /// [`COURSE_FILES`] is ignored.
    pub fn set_source(&mut self, name: &str, text: &str) {
        if let Some(known) = COURSE_FILES.iter().find(|f| **f == name) {
            self.files.insert(known, text.to_string());
        }
    }

    fn path(&self, name: &str) -> String {
        self.dir.join(name).display().to_string()
    }
}

fn compile(
    gl: &glow::Context,
    shaders: &CourseShaders,
    stage: &CourseStage,
    text: &str,
) -> Result<glow::Shader, ShaderError> {
    let assembled = Assembled {
        text: text.to_string(),
        files: vec![shaders.path(stage.file)],
    };
    compile_assembled(gl, stage.kind, &assembled, shaders.path(stage.file))
}

/// Compiles and links `which` from the folder's files; nothing is left
/// behind on error. The caller owns the program returned.
pub(crate) fn link(
    gl: &Arc<glow::Context>,
    shaders: &CourseShaders,
    which: CourseProgram,
) -> Result<glow::Program, ShaderError> {
    link_with_feedback(gl, shaders, which, &[])
}

/// [`link`], with the outputs `feedback` captured by transform feedback
/// (interleaved) when not empty.
pub(crate) fn link_with_feedback(
    gl: &Arc<glow::Context>,
    shaders: &CourseShaders,
    which: CourseProgram,
    feedback: &[&str],
) -> Result<glow::Program, ShaderError> {
    let mut compiled = Vec::new();
    let mut result = Ok(());
    for stage in which.stages() {
        let text = shaders.source(stage.file).unwrap_or_default();
        if text.trim().is_empty() {
            if stage.optional {
                continue;
            }
            result = Err(ShaderError::Empty {
                path: shaders.path(stage.file),
            });
            break;
        }
        match compile(gl, shaders, stage, text) {
            Ok(s) => compiled.push(s),
            Err(e) => {
                result = Err(e);
                break;
            }
        }
    }
    // SAFETY: program and shader calls on the current context; every
    // object created here is deleted, except the program returned.
    unsafe {
        if let Err(e) = result {
            for s in compiled {
                gl.delete_shader(s);
            }
            return Err(e);
        }
        let program = gl.create_program().map_err(ShaderError::Gl)?;
        for s in &compiled {
            gl.attach_shader(program, *s);
        }
        gl.bind_attrib_location(program, location::POSITION, "Vertex");
        gl.bind_attrib_location(program, location::NORMAL, "Normal");
        gl.bind_attrib_location(program, location::TEXCOORD, "TexCoord");
        gl.bind_frag_data_location(program, 0, "FragColor");
        if !feedback.is_empty() {
            gl.transform_feedback_varyings(program, feedback, glow::INTERLEAVED_ATTRIBS);
        }
        gl.link_program(program);
        for s in compiled {
            gl.detach_shader(program, s);
            gl.delete_shader(s);
        }
        if !gl.get_program_link_status(program) {
            let log = gl.get_program_info_log(program);
            gl.delete_program(program);
            return Err(ShaderError::Link {
                program: format!("{} ({})", which.label(), which.files().join(", ")),
                log: log.trim().to_string(),
            });
        }
        Ok(program)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder(tag: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("lueur-course-src-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn absent_files_read_as_empty_and_unknown_names_are_ignored() {
        let dir = folder("absent");
        std::fs::write(dir.join("phong.sommets.glsl"), "#version 410\n").unwrap();
        let mut s = CourseShaders::from_dir(&dir).unwrap();
        assert_eq!(s.source("phong.sommets.glsl"), Some("#version 410\n"));
        assert_eq!(s.source("tess.ctrl.glsl"), Some(""));
        assert_eq!(s.source("main.frag"), None);
        s.set_source("main.frag", "x");
        assert_eq!(s.source("main.frag"), None);
        s.set_source("tess.ctrl.glsl", "y");
        assert_eq!(s.source("tess.ctrl.glsl"), Some("y"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_missing_folder_is_an_error_naming_it() {
        let dir = folder("gone");
        let _ = std::fs::remove_dir_all(&dir);
        let e = CourseShaders::from_dir(&dir).unwrap_err().to_string();
        assert!(e.contains(&dir.display().to_string()), "{e}");
    }

    #[test]
    fn each_program_names_its_files() {
        assert_eq!(
            CourseProgram::Phong.files(),
            ["phong.sommets.glsl", "phong.fragments.glsl"]
        );
        assert_eq!(CourseProgram::Terrain.files().len(), 4);
        assert_eq!(CourseProgram::for_illumination(0), CourseProgram::Gouraud);
        assert_eq!(CourseProgram::for_illumination(1), CourseProgram::Phong);
    }
}
