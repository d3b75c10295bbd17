//! The [`ShaderLibrary`], which holds the text of every shader file (read
//! from disk or embedded), and the assembly of a stage from it: `#version`,
//! defines, then the `#include`s expanded behind `#line` directives.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use lueur_mesh::file::read_text;

use super::{Assembled, EMBEDDED, MAX_SHADER_FILE_BYTES, SHADER_FILES, ShaderError};
use crate::dialect::Dialect;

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

    pub(super) fn display_path(&self, name: &str) -> String {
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
