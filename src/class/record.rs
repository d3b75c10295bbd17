//! What the grader of one folder tells the class grader, written as the
//! grade goes (`check DIR --summary FILE`): the stage it is in, each
//! program once built or refused, and at the end the whole [`Summary`]. A child killed for its time or its memory
//! leaves the record of the stage it reached, which is what the class
//! table says was graded before.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::grade::summary::Summary;
use lueur_mesh::file::read_file;

/// The largest record read back: a summary is a few kilobytes; more is
/// not a record the grader wrote.
const MAX_RECORD_BYTES: u64 = 4 << 20;

/// Where a grade is.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// Reading the files (nothing else done yet).
    #[default]
    Reading,
    /// Compiling and linking one program (its label).
    Building(String),
    /// Drawing and judging the requirements.
    Grading,
    /// Writing the HTML report.
    Writing,
    /// Finished: the summary is there.
    Done,
}

impl Stage {
    /// What the grader was doing, as a sentence's end: `while building
    /// the phong program`.
    pub fn doing(&self) -> String {
        match self {
            Self::Reading => "while reading the files".into(),
            Self::Building(p) => format!("while building the {p} program"),
            Self::Grading => "while drawing and judging the requirements".into(),
            Self::Writing => "while writing the report".into(),
            Self::Done => "after grading".into(),
        }
    }
}

/// One program built (or not) before the grade.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Built {
    /// The program's label (`phong`).
    pub program: String,
    /// Why it does not build, on one line; `None` when it built.
    pub problem: Option<String>,
}

/// The record of one folder's grade, so far.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GradeRecord {
    /// Where the grade is.
    pub stage: Stage,
    /// The programs built so far.
    pub built: Vec<Built>,
    /// The grade, once done.
    pub summary: Option<Summary>,
}

impl GradeRecord {
    /// Writes the record to `path` whole: a reader never sees half of it
    /// (it is written beside, then renamed).
    pub fn write(&self, path: &Path) -> Result<(), String> {
        let json = serde_json::to_string_pretty(self)
            .map_err(|e| format!("{}: the record cannot be written: {e}", path.display()))?;
        let partial = path.with_extension("partial");
        std::fs::write(&partial, json + "\n")
            .and_then(|()| std::fs::rename(&partial, path))
            .map_err(|e| format!("{}: cannot be written: {e}", path.display()))
    }

    /// Reads the record at `path`.
    pub fn read(path: &Path) -> Result<Self, String> {
        let bytes = read_file(path, MAX_RECORD_BYTES).map_err(|e| e.to_string())?;
        serde_json::from_slice(&bytes)
            .map_err(|e| format!("{}: not a grade record: {e}", path.display()))
    }

    /// What was done before the grade stopped, in a few words: the
    /// programs built and refused.
    pub fn before(&self) -> String {
        let built: Vec<&str> = self
            .built
            .iter()
            .filter(|b| b.problem.is_none())
            .map(|b| b.program.as_str())
            .collect();
        let refused: Vec<&str> = self
            .built
            .iter()
            .filter(|b| b.problem.is_some())
            .map(|b| b.program.as_str())
            .collect();
        let mut parts = Vec::new();
        if !built.is_empty() {
            parts.push(format!("built: {}", built.join(", ")));
        }
        if !refused.is_empty() {
            parts.push(format!("does not build: {}", refused.join(", ")));
        }
        if parts.is_empty() {
            "no program built before".into()
        } else {
            parts.join("; ")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_is_written_whole_and_read_back() {
        let dir = std::env::temp_dir().join(format!("lueur-record-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("summary.json");
        let mut r = GradeRecord {
            stage: Stage::Building("phong".into()),
            built: vec![Built {
                program: "gouraud".into(),
                problem: None,
            }],
            summary: None,
        };
        r.write(&path).unwrap();
        assert!(!path.with_extension("partial").exists());
        let back = GradeRecord::read(&path).unwrap();
        assert_eq!(back, r);
        assert_eq!(back.stage.doing(), "while building the phong program");
        assert_eq!(back.before(), "built: gouraud");
        r.built.push(Built {
            program: "terrain".into(),
            problem: Some("tess.eval.glsl is empty".into()),
        });
        assert_eq!(r.before(), "built: gouraud; does not build: terrain");
        assert_eq!(GradeRecord::default().before(), "no program built before");
        std::fs::write(&path, "{").unwrap();
        let e = GradeRecord::read(&path).unwrap_err();
        assert!(e.contains("not a grade record"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
