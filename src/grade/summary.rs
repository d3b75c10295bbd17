//! A grade as other programs read it: per requirement its label, the
//! points earned, the verdict's label, the sentence and the mistakes'
//! codes, with the programs' lines and the notes, all plain strings and
//! numbers that serialise to JSON and back. The class grader runs the
//! grader on each submission in a child process and reads this back;
//! the pictures and the states stay in the child's HTML report.

use serde::{Deserialize, Serialize};

use super::Report;

/// One requirement's line of a [`Summary`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RequirementSummary {
    /// Its label (`E1`).
    pub requirement: String,
    /// What it asks, in a few words.
    pub title: String,
    /// The points earned.
    pub points: f64,
    /// The requirement's points.
    pub out_of: u32,
    /// The verdict, as the table prints it (`pass`, `not implemented`).
    pub verdict: String,
    /// What differs, in one sentence (or the accepted choices).
    pub sentence: String,
    /// The mistakes named, by their stable codes.
    pub mistakes: Vec<String>,
    /// Each mistake named and what it means: `[code, sentence]`.
    #[serde(default)]
    pub said: Vec<[String; 2]>,
}

/// What a [`Report`] says, without its pictures and states.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// The folder graded.
    pub dir: String,
    /// One line per program: built, with what the host could not set,
    /// or why it does not build.
    pub programs: Vec<String>,
    /// What was noticed in the files as they were read.
    pub notes: Vec<String>,
    /// Each requirement, in the order of the table.
    pub requirements: Vec<RequirementSummary>,
}

impl Summary {
    /// The summary of `report`.
    pub fn of(report: &Report) -> Self {
        // The programs' lines are made once, for the table, where they
        // follow its first line one per program.
        let table = report.table();
        let programs = table
            .lines()
            .skip(1)
            .take(report.programs.len())
            .map(|l| l.trim_start().to_string())
            .collect();
        Self {
            dir: report.dir.clone(),
            programs,
            notes: report.notes.clone(),
            requirements: report
                .requirements
                .iter()
                .map(|r| RequirementSummary {
                    requirement: r.requirement.label().to_string(),
                    title: r.requirement.title().to_string(),
                    points: r.points,
                    out_of: r.requirement.points(),
                    verdict: r.verdict.label().to_string(),
                    sentence: r.sentence.clone(),
                    mistakes: r.mistakes.iter().map(|m| m.to_string()).collect(),
                    said: r
                        .said
                        .iter()
                        .map(|(c, s)| [c.to_string(), s.clone()])
                        .collect(),
                })
                .collect(),
        }
    }

    /// The points earned, and the points of all requirements.
    pub fn points(&self) -> (f64, u32) {
        (
            self.requirements.iter().map(|r| r.points).sum(),
            self.requirements.iter().map(|r| r.out_of).sum(),
        )
    }

    /// The line of requirement `label` (`E1`).
    pub fn requirement(&self, label: &str) -> Option<&RequirementSummary> {
        self.requirements.iter().find(|r| r.requirement == label)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grade::plan::Requirement;
    use crate::grade::{BuildError, BuildProblem, ProgramNotes, ProgramResult, RequirementResult};
    use crate::grade::{Figure, Verdict};
    use lueur_gl::CourseProgram;

    fn report() -> Report {
        let requirement = |requirement: Requirement, verdict: Verdict| RequirementResult {
            requirement,
            verdict,
            sentence: format!("{} sentence", requirement.label()),
            points: verdict.share() * f64::from(requirement.points()),
            figure: Some(Figure::share("of pixels", 0.5, 0.02)),
            mistakes: if verdict == Verdict::Pass {
                vec![]
            } else {
                vec!["half-vector-not-normalised"]
            },
            said: if verdict == Verdict::Pass {
                vec![]
            } else {
                vec![("half-vector-not-normalised", "L + O not normalised".into())]
            },
            hidden_by: None,
            states: vec![],
        };
        Report {
            dir: "students/ada/shaders".into(),
            programs: vec![
                ProgramResult {
                    program: CourseProgram::Gouraud,
                    outcome: Ok(ProgramNotes::default()),
                },
                ProgramResult {
                    program: CourseProgram::Phong,
                    outcome: Ok(ProgramNotes {
                        missing: vec!["LightSource.spotExponent".into()],
                        interface: vec![],
                        silent: None,
                    }),
                },
                ProgramResult {
                    program: CourseProgram::Terrain,
                    outcome: Err(BuildError {
                        message: "tess.eval.glsl is empty".into(),
                        summary: "tess.eval.glsl is empty".into(),
                        problem: BuildProblem::Empty,
                    }),
                },
            ],
            notes: vec!["every file: read as Windows-1252 (Latin-1): not UTF-8".into()],
            requirements: vec![
                requirement(Requirement::E1, Verdict::Pass),
                requirement(Requirement::E3, Verdict::Partial),
                requirement(Requirement::E10, Verdict::NotImplemented),
            ],
        }
    }

    #[test]
    fn a_summary_holds_the_table_and_survives_json() {
        let s = Summary::of(&report());
        assert_eq!(
            s.programs,
            [
                "gouraud: built",
                "phong: built; the host cannot find LightSource.spotExponent",
                "terrain: does not build: tess.eval.glsl is empty",
            ]
        );
        assert_eq!(s.notes, report().notes);
        assert_eq!(s.points(), (5.0 + 1.0, 5 + 2 + 7));
        let e3 = s.requirement("E3").unwrap();
        assert_eq!(e3.verdict, "partial");
        assert_eq!(e3.title, "Phong and Blinn specular");
        assert_eq!(e3.sentence, "E3 sentence");
        assert_eq!(e3.mistakes, ["half-vector-not-normalised"]);
        assert_eq!(s.requirement("E10").unwrap().verdict, "not implemented");
        assert!(s.requirement("E2").is_none());
        let json = serde_json::to_string(&s).unwrap();
        assert_eq!(serde_json::from_str::<Summary>(&json).unwrap(), s);
    }
}
