//! The course's shader folder: its eight files, which of them make each
//! program, and the compile and link of one program from them, unchanged
//! (no include, no define: the files are the student's). A driver message
//! is rewritten to name the file and the line, as for lueur's own shaders.
//!
//! Before linking, the attributes are bound to the course's locations and
//! `FragColor` to output 0, so files that omit the `layout(location)`
//! qualifiers work too (an explicit qualifier wins over a binding).
//!
//! The files are read as students save them on Windows (`text`: a
//! byte-order mark, Windows-1252, CRLF, NUL padding) and found as Windows
//! finds them (`names`: a name in another letter case), with a note for
//! each; an absent file, an empty one and a link to nothing stay apart,
//! and each is an error only for a program that needs the file.

mod names;
mod text;

use std::collections::HashMap;
use std::io::ErrorKind;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glow::HasContext;
use lueur_core::settings::Illumination;

use crate::mesh::location;
use lueur_mesh::file::{FileProblem, read_file};

use crate::shader::{Assembled, MAX_SHADER_FILE_BYTES, ShaderError, compile_assembled};

pub use names::course_folder_problem;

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

    /// The program a lit mesh uses for its illumination model.
    pub fn for_illumination(illumination: Illumination) -> Self {
        match illumination {
            Illumination::Gouraud => Self::Gouraud,
            Illumination::Phong => Self::Phong,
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

/// What is at the path of one course file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FileState {
    /// A file with text.
    Present,
    /// A file with nothing but blank space (the course's skeleton ships
    /// `tess.ctrl.glsl` and `tess.eval.glsl` so).
    Empty,
    /// Nothing, under the name or one differing in case.
    Missing {
        /// Names in the folder the student may have meant for it.
        similar: Vec<String>,
    },
    /// A symbolic link to nothing.
    DanglingLink {
        /// Where the link points.
        target: String,
    },
}

/// Something a student should know about how one file was read: its
/// name's case, its encoding, its padding.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourceNote {
    /// The course's name of the file (one of [`COURSE_FILES`]).
    pub file: &'static str,
    /// The note, a sentence without the file's name.
    pub text: String,
}

/// One course file as read.
#[derive(Clone, Debug)]
struct CourseFile {
    /// The name on disk: the course's, or one differing only in case.
    on_disk: String,
    state: FileState,
    /// The decoded text; empty unless present.
    text: String,
    /// What decoding changed (see [`text::decode`]).
    notes: Vec<String>,
}

impl CourseFile {
    fn absent(name: &str, similar: Vec<String>) -> Self {
        Self {
            on_disk: name.to_string(),
            state: FileState::Missing { similar },
            text: String::new(),
            notes: Vec::new(),
        }
    }

    /// Reads `dir/on_disk`. `Ok(None)` when it went away since the folder
    /// was listed.
    fn read(dir: &Path, on_disk: String) -> Result<Option<Self>, ShaderError> {
        let path = dir.join(&on_disk);
        let is_link = path
            .symlink_metadata()
            .is_ok_and(|m| m.file_type().is_symlink());
        let leads_nowhere =
            |e: std::io::Error| matches!(e.kind(), ErrorKind::NotFound | ErrorKind::NotADirectory);
        if is_link && std::fs::metadata(&path).is_err_and(leads_nowhere) {
            let target = std::fs::read_link(&path)
                .map(|t| t.display().to_string())
                .unwrap_or_default();
            return Ok(Some(Self {
                on_disk,
                state: FileState::DanglingLink { target },
                text: String::new(),
                notes: Vec::new(),
            }));
        }
        // Bounded like lueur's own shader files: a device, a FIFO or a
        // huge file is refused by name, never read.
        let bytes = match read_file(&path, MAX_SHADER_FILE_BYTES) {
            Ok(bytes) => bytes,
            Err(e) if matches!(e.problem, FileProblem::NotFound) => return Ok(None),
            Err(e) => {
                return Err(ShaderError::Io {
                    path: path.display().to_string(),
                    reason: e.problem.to_string(),
                });
            }
        };
        let decoded = text::decode(&bytes);
        Ok(Some(Self {
            on_disk,
            state: state_of(&decoded.text),
            text: decoded.text,
            notes: decoded.notes,
        }))
    }
}

fn state_of(text: &str) -> FileState {
    if text.trim().is_empty() {
        FileState::Empty
    } else {
        FileState::Present
    }
}

/// Whether a program may go without the file `name` (the terrain's
/// control shader).
fn is_optional(name: &str) -> bool {
    CourseProgram::ALL
        .iter()
        .flat_map(|p| p.stages())
        .any(|s| s.file == name && s.optional)
}

/// The text of a course shader folder, as the students' editors saved it
/// (UTF-8 or Windows-1252, CRLF or LF), and what is at each file's path:
/// a file, an empty one, nothing, or a link to nothing. A file whose name
/// differs from the course's only in letter case is used, with a note.
#[derive(Clone, Debug)]
pub struct CourseShaders {
    dir: PathBuf,
    files: HashMap<&'static str, CourseFile>,
}

impl CourseShaders {
    /// Reads the eight files of `dir`; fails when `dir` is not a folder
    /// or a file exists but cannot be read. An absent file is not an
    /// error here: it is one for the program that needs it.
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
        let listing = names::listing(&self.dir);
        let mut files = HashMap::new();
        for name in COURSE_FILES {
            let found = match names::locate(&self.dir, name, &listing) {
                Some(on_disk) => CourseFile::read(&self.dir, on_disk)?,
                None => None,
            };
            let file =
                found.unwrap_or_else(|| CourseFile::absent(name, names::similar(name, &listing)));
            files.insert(name, file);
        }
        self.files = files;
        Ok(())
    }

    /// One file's decoded text (empty when absent); `None` for a name
    /// that is not one of [`COURSE_FILES`].
    pub fn source(&self, name: &str) -> Option<&str> {
        self.files.get(name).map(|f| f.text.as_str())
    }

    /// What is at one file's path; `None` for a name that is not one of
    /// [`COURSE_FILES`].
    pub fn state(&self, name: &str) -> Option<&FileState> {
        self.files.get(name).map(|f| &f.state)
    }

    /// What a student should know about how the files were read, in the
    /// order of [`COURSE_FILES`]: a name differing in case, an encoding
    /// other than UTF-8, a byte-order mark or padding removed, an absent
    /// control shader skipped.
    pub fn notes(&self) -> Vec<SourceNote> {
        let mut notes = Vec::new();
        for name in COURSE_FILES {
            let Some(f) = self.files.get(name) else {
                continue;
            };
            let mut note = |text: String| notes.push(SourceNote { file: name, text });
            if f.on_disk != name {
                note(format!(
                    "read from {}, whose name differs in letter case: Windows finds it, \
                     Linux (and macOS on a case-sensitive disk) would not",
                    f.on_disk
                ));
            }
            for n in &f.notes {
                note(n.clone());
            }
            if matches!(f.state, FileState::Missing { .. }) && is_optional(name) {
                note("absent: the terrain is built without it, as from an empty one".into());
            }
        }
        notes
    }

    /// Replaces one file's text in memory; the file is then present, or
    /// empty for blank text. A name outside [`COURSE_FILES`] is ignored.
    pub fn set_source(&mut self, name: &str, text: &str) {
        if let Some(known) = COURSE_FILES.iter().find(|f| **f == name) {
            let file = self
                .files
                .entry(known)
                .or_insert_with(|| CourseFile::absent(known, Vec::new()));
            file.state = state_of(text);
            file.text = text.to_string();
            // The decoding notes were about the bytes on disk.
            file.notes.clear();
        }
    }

    /// The path messages name: the file on disk when there is one.
    fn path(&self, name: &str) -> String {
        let on_disk = self.files.get(name).map_or(name, |f| f.on_disk.as_str());
        self.dir.join(on_disk).display().to_string()
    }

    /// The text of `stage`'s file, checked as a driver will not check it;
    /// `None` when the stage is optional and its file empty or absent.
    fn stage_text(&self, stage: &CourseStage) -> Result<Option<&str>, ShaderError> {
        let path = self.path(stage.file);
        let Some(file) = self.files.get(stage.file) else {
            return Err(ShaderError::Missing {
                path,
                similar: Vec::new(),
            });
        };
        match &file.state {
            FileState::Present => {
                check_text(&path, &file.text)?;
                Ok(Some(&file.text))
            }
            FileState::Empty | FileState::Missing { .. } if stage.optional => Ok(None),
            FileState::Empty => Err(ShaderError::Empty { path }),
            FileState::Missing { similar } => Err(ShaderError::Missing {
                path,
                similar: similar.clone(),
            }),
            FileState::DanglingLink { target } => Err(ShaderError::Io {
                path,
                reason: format!("a link to {target}, which does not exist"),
            }),
        }
    }
}

/// What a driver would take badly or report obscurely: a NUL (the
/// driver's text ends there) and a first line other than `#version`
/// (GLSL's rule; the driver's message names a line far below).
fn check_text(path: &str, text: &str) -> Result<(), ShaderError> {
    if let Some(line) = text::nul_line(text) {
        return Err(ShaderError::NulByte {
            path: path.to_string(),
            line,
        });
    }
    if let Some((line, found)) = text::before_version(text) {
        return Err(ShaderError::NoVersion {
            path: path.to_string(),
            line,
            found,
        });
    }
    Ok(())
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
        let text = match shaders.stage_text(stage) {
            Ok(Some(text)) => text,
            Ok(None) => continue,
            Err(e) => {
                result = Err(e);
                break;
            }
        };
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

    /// The error building `stage` of `which` would give before any
    /// driver is asked, or the text it would compile.
    fn stage_of(s: &CourseShaders, which: CourseProgram, file: &str) -> Result<String, String> {
        let stage = which.stages().iter().find(|st| st.file == file).unwrap();
        s.stage_text(stage)
            .map(|t| t.unwrap_or("(skipped)").to_string())
            .map_err(|e| e.to_string())
    }

    fn note_texts(s: &CourseShaders, file: &str) -> Vec<String> {
        s.notes()
            .into_iter()
            .filter(|n| n.file == file)
            .map(|n| n.text)
            .collect()
    }

    #[test]
    fn absent_empty_and_unknown_names_stay_apart() {
        let dir = folder("absent");
        std::fs::write(dir.join("phong.sommets.glsl"), "#version 410\n").unwrap();
        std::fs::write(dir.join("tess.eval.glsl"), " \n\n").unwrap();
        let mut s = CourseShaders::from_dir(&dir).unwrap();
        assert_eq!(s.source("phong.sommets.glsl"), Some("#version 410\n"));
        assert_eq!(s.state("phong.sommets.glsl"), Some(&FileState::Present));
        assert_eq!(s.state("tess.eval.glsl"), Some(&FileState::Empty));
        assert_eq!(
            s.state("phong.fragments.glsl"),
            Some(&FileState::Missing { similar: vec![] })
        );
        assert_eq!(s.source("tess.ctrl.glsl"), Some(""), "absent: no text");
        assert_eq!(s.state("main.frag"), None);
        assert_eq!(s.source("main.frag"), None);

        let path = |f: &str| dir.join(f).display().to_string();
        assert_eq!(
            stage_of(&s, CourseProgram::Phong, "phong.fragments.glsl").unwrap_err(),
            format!("{}: no such file", path("phong.fragments.glsl"))
        );
        assert_eq!(
            stage_of(&s, CourseProgram::Terrain, "tess.eval.glsl").unwrap_err(),
            format!(
                "{}: the file is empty (still being saved?)",
                path("tess.eval.glsl")
            )
        );
        // The control shader is optional: absent or empty, it is skipped,
        // and its absence is noted.
        assert_eq!(
            stage_of(&s, CourseProgram::Terrain, "tess.ctrl.glsl").unwrap(),
            "(skipped)"
        );
        let notes = note_texts(&s, "tess.ctrl.glsl");
        assert_eq!(notes.len(), 1, "{notes:?}");
        assert!(notes[0].starts_with("absent"), "{notes:?}");
        std::fs::write(dir.join("tess.ctrl.glsl"), "").unwrap();
        s.reload().unwrap();
        assert_eq!(s.state("tess.ctrl.glsl"), Some(&FileState::Empty));
        assert!(s.notes().is_empty(), "{:?}", s.notes());
        assert_eq!(
            stage_of(&s, CourseProgram::Terrain, "tess.ctrl.glsl").unwrap(),
            "(skipped)"
        );

        s.set_source("main.frag", "x");
        assert_eq!(s.source("main.frag"), None);
        s.set_source("phong.fragments.glsl", "#version 410\nvoid main() {}\n");
        assert_eq!(s.state("phong.fragments.glsl"), Some(&FileState::Present));
        s.set_source("phong.sommets.glsl", "\n  ");
        assert_eq!(s.state("phong.sommets.glsl"), Some(&FileState::Empty));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[cfg(unix)]
    #[test]
    fn a_link_to_nothing_is_neither_absent_nor_empty() {
        let dir = folder("dangling");
        let target = dir.join("elsewhere").join("phong.sommets.glsl");
        std::os::unix::fs::symlink(&target, dir.join("phong.sommets.glsl")).unwrap();
        let s = CourseShaders::from_dir(&dir).unwrap();
        assert_eq!(
            s.state("phong.sommets.glsl"),
            Some(&FileState::DanglingLink {
                target: target.display().to_string()
            })
        );
        assert_eq!(
            stage_of(&s, CourseProgram::Phong, "phong.sommets.glsl").unwrap_err(),
            format!(
                "{}: a link to {}, which does not exist",
                dir.join("phong.sommets.glsl").display(),
                target.display()
            )
        );
        // A link through a file leads nowhere either.
        let through = dir.join("notes.txt").join("phong.fragments.glsl");
        std::fs::write(dir.join("notes.txt"), "").unwrap();
        std::os::unix::fs::symlink(&through, dir.join("phong.fragments.glsl")).unwrap();
        let s = CourseShaders::from_dir(&dir).unwrap();
        assert_eq!(
            s.state("phong.fragments.glsl"),
            Some(&FileState::DanglingLink {
                target: through.display().to_string()
            })
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_name_in_another_case_is_used_with_a_note() {
        let dir = folder("case");
        std::fs::write(
            dir.join("Phong.sommets.glsl"),
            "#version 410\nvoid main() {}\n",
        )
        .unwrap();
        let s = CourseShaders::from_dir(&dir).unwrap();
        assert_eq!(s.state("phong.sommets.glsl"), Some(&FileState::Present));
        assert_eq!(
            s.source("phong.sommets.glsl"),
            Some("#version 410\nvoid main() {}\n")
        );
        let notes = note_texts(&s, "phong.sommets.glsl");
        assert_eq!(notes.len(), 1, "{notes:?}");
        for word in [
            "Phong.sommets.glsl",
            "letter case",
            "Windows",
            "Linux",
            "macOS",
        ] {
            assert!(notes[0].contains(word), "{word}: {notes:?}");
        }
        // Messages name the file as it is on disk.
        assert_eq!(
            s.path("phong.sommets.glsl"),
            dir.join("Phong.sommets.glsl").display().to_string()
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_absent_file_offers_the_names_that_are_close() {
        let dir = folder("close");
        for f in ["phong.sommet.glsl", "gouraud.vert.glsl", "lisezmoi.txt"] {
            std::fs::write(dir.join(f), "#version 410\n").unwrap();
        }
        std::fs::write(dir.join("phong.fragments.glsl"), "#version 410\n").unwrap();
        let s = CourseShaders::from_dir(&dir).unwrap();
        assert_eq!(
            s.state("phong.sommets.glsl"),
            Some(&FileState::Missing {
                similar: vec!["phong.sommet.glsl".into()]
            })
        );
        assert_eq!(
            stage_of(&s, CourseProgram::Phong, "phong.sommets.glsl").unwrap_err(),
            format!(
                "{}: no such file (found phong.sommet.glsl?)",
                dir.join("phong.sommets.glsl").display()
            )
        );
        assert_eq!(
            s.state("gouraud.sommets.glsl"),
            Some(&FileState::Missing {
                similar: vec!["gouraud.vert.glsl".into()]
            }),
            "another *.glsl with the same first word"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn windows_files_are_read_as_saved_with_their_notes() {
        let dir = folder("windows");
        // Latin-1 and Windows-1252 accents in comments, CRLF line ends.
        std::fs::write(
            dir.join("phong.sommets.glsl"),
            b"#version 410\r\n// \xC9clairage \xAB Phong \xBB, 20 \xB0, 5 \x80\r\nvoid main() {}\r\n",
        )
        .unwrap();
        // Notepad's byte-order mark, and NUL padding at the end.
        std::fs::write(
            dir.join("phong.fragments.glsl"),
            b"\xEF\xBB\xBF#version 410\nvoid main() {}\n\0\0",
        )
        .unwrap();
        let s = CourseShaders::from_dir(&dir).unwrap();
        assert_eq!(
            s.source("phong.sommets.glsl"),
            Some("#version 410\n// Éclairage « Phong », 20 °, 5 €\nvoid main() {}\n")
        );
        assert_eq!(
            note_texts(&s, "phong.sommets.glsl"),
            ["read as Windows-1252 (Latin-1): not UTF-8"]
        );
        assert_eq!(
            s.source("phong.fragments.glsl"),
            Some("#version 410\nvoid main() {}\n")
        );
        let notes = note_texts(&s, "phong.fragments.glsl");
        assert_eq!(notes.len(), 2, "{notes:?}");
        assert!(notes[0].contains("byte-order mark"), "{notes:?}");
        assert!(notes[1].contains("NUL"), "{notes:?}");
        for f in ["phong.sommets.glsl", "phong.fragments.glsl"] {
            assert!(stage_of(&s, CourseProgram::Phong, f).is_ok(), "{f}");
        }
        // The notes are about the bytes on disk: text set in memory has none.
        let mut edited = s.clone();
        edited.set_source("phong.sommets.glsl", "#version 410\n");
        assert!(note_texts(&edited, "phong.sommets.glsl").is_empty());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_nul_inside_or_a_late_version_fails_naming_the_line() {
        let dir = folder("checks");
        std::fs::write(
            dir.join("phong.sommets.glsl"),
            b"#version 410\r\n// ok\r\nvoid\0 main() {}\r\n",
        )
        .unwrap();
        std::fs::write(
            dir.join("phong.fragments.glsl"),
            "// Phong\n\nout vec4 FragColor;\n#version 410\n",
        )
        .unwrap();
        std::fs::write(
            dir.join("gouraud.sommets.glsl"),
            "// TP3, Gouraud\n/* a\n   b */\n#version 410\nvoid main() {}\n",
        )
        .unwrap();
        std::fs::write(dir.join("gouraud.fragments.glsl"), "// to do\n").unwrap();
        let s = CourseShaders::from_dir(&dir).unwrap();
        let path = |f: &str| dir.join(f).display().to_string();
        assert_eq!(
            stage_of(&s, CourseProgram::Phong, "phong.sommets.glsl").unwrap_err(),
            format!(
                "{}:3: a NUL byte (character 0) in the text; a driver reads no further",
                path("phong.sommets.glsl")
            )
        );
        assert_eq!(
            stage_of(&s, CourseProgram::Phong, "phong.fragments.glsl").unwrap_err(),
            format!(
                "{}:3: `out vec4 FragColor;` comes before any `#version` line: the course's \
                 files start with `#version 410`",
                path("phong.fragments.glsl")
            )
        );
        assert!(stage_of(&s, CourseProgram::Gouraud, "gouraud.sommets.glsl").is_ok());
        assert_eq!(
            stage_of(&s, CourseProgram::Gouraud, "gouraud.fragments.glsl").unwrap_err(),
            format!(
                "{}:1: no `#version` line, only comments: the course's files start with \
                 `#version 410`",
                path("gouraud.fragments.glsl")
            )
        );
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
        assert_eq!(
            CourseProgram::for_illumination(Illumination::Gouraud),
            CourseProgram::Gouraud
        );
        assert_eq!(
            CourseProgram::for_illumination(Illumination::Phong),
            CourseProgram::Phong
        );
    }
}
