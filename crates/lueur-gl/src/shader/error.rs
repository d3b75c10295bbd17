//! [`ShaderError`], what a shader file, a compile or a link can go
//! wrong with, and the wording of its messages.

use super::GLSL_VERSION;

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
