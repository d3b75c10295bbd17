//! The class's grade book, `grades.csv` (one row per student: points per
//! requirement, the total, the verdict per requirement and the notes),
//! the tallies the index shows (each requirement's verdicts over the
//! class, the mistakes most students made) and `run.log`, the one file
//! that tells this run's times. Everything but `run.log` depends only on
//! the students' outcomes, in their order.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use super::{ClassRun, Student};
use crate::grade::Verdict;
use crate::grade::plan::Requirement;

/// Every verdict, in the order the index counts them.
pub const VERDICTS: [Verdict; 6] = [
    Verdict::Pass,
    Verdict::Partial,
    Verdict::Fail,
    Verdict::NotImplemented,
    Verdict::DrewNothing,
    Verdict::NotJudged,
];

/// Points as the reports print them: `3`, `2.5`.
pub fn points(v: f64) -> String {
    if v.fract() == 0.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

/// What a teacher should read of a student: why it was not graded,
/// what was noticed as its files were taken, and the grader's notes.
pub fn notes_of(s: &Student) -> Vec<String> {
    let mut notes: Vec<String> = s.outcome.note().into_iter().collect();
    notes.extend(s.notes.iter().cloned());
    if let Some(summary) = s.outcome.summary() {
        notes.extend(summary.notes.iter().cloned());
    }
    notes
}

/// The grade book: a header, then one row per student. A student not
/// graded has empty points and verdicts, and says why in its notes.
pub fn csv(students: &[Student]) -> Result<String, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["student".to_string()];
    header.extend(Requirement::ALL.iter().map(|r| r.label().to_string()));
    header.push("total".into());
    header.extend(
        Requirement::ALL
            .iter()
            .map(|r| format!("{} verdict", r.label())),
    );
    header.push("notes".into());
    let error = |e: csv::Error| format!("grades.csv: cannot be written: {e}");
    w.write_record(&header).map_err(error)?;
    for s in students {
        let summary = s.outcome.summary();
        let line = |label: &str| summary.and_then(|x| x.requirement(label));
        let mut row = vec![s.id.clone()];
        row.extend(
            Requirement::ALL
                .iter()
                .map(|r| line(r.label()).map_or(String::new(), |l| points(l.points))),
        );
        row.push(summary.map_or(String::new(), |x| points(x.points().0)));
        row.extend(
            Requirement::ALL
                .iter()
                .map(|r| line(r.label()).map_or(String::new(), |l| l.verdict.clone())),
        );
        row.push(notes_of(s).join("; "));
        w.write_record(&row).map_err(error)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| format!("grades.csv: cannot be written: {e}"))?;
    String::from_utf8(bytes).map_err(|e| format!("grades.csv: not UTF-8: {e}"))
}

/// How the class did on one requirement.
#[derive(Clone, Debug, PartialEq)]
pub struct Tally {
    /// The requirement.
    pub requirement: Requirement,
    /// Students of each verdict, in the order of [`VERDICTS`].
    pub counts: [usize; VERDICTS.len()],
    /// Students graded.
    pub graded: usize,
}

impl Tally {
    /// The share of the graded students who pass, 0 to 1.
    pub fn pass_rate(&self) -> f64 {
        if self.graded == 0 {
            0.0
        } else {
            self.counts[0] as f64 / self.graded as f64
        }
    }
}

/// Each requirement's verdicts over the graded students.
pub fn tallies(students: &[Student]) -> Vec<Tally> {
    Requirement::ALL
        .iter()
        .map(|&requirement| {
            let mut t = Tally {
                requirement,
                counts: [0; VERDICTS.len()],
                graded: 0,
            };
            for s in students {
                let Some(line) = s
                    .outcome
                    .summary()
                    .and_then(|x| x.requirement(requirement.label()))
                else {
                    continue;
                };
                t.graded += 1;
                if let Some(k) = VERDICTS.iter().position(|v| v.label() == line.verdict) {
                    t.counts[k] += 1;
                }
            }
            t
        })
        .collect()
}

/// A mistake several students made.
#[derive(Clone, Debug, PartialEq)]
pub struct Mistake {
    /// The requirement's label.
    pub requirement: String,
    /// The mistake's code, or the verdict where the grader named none.
    pub what: String,
    /// The sentence most of them got (the first by text among equals).
    pub sentence: String,
    /// Who, by identifier.
    pub students: Vec<String>,
}

/// The mistakes of the graded students, the most frequent first: each
/// named mistake of a requirement, and for a requirement that does not
/// pass without a named mistake, its verdict.
pub fn mistakes(students: &[Student]) -> Vec<Mistake> {
    // (requirement's rank, what) → (students, sentence → count)
    type Seen = (Vec<String>, BTreeMap<String, usize>);
    let mut seen: BTreeMap<(usize, String), Seen> = BTreeMap::new();
    for s in students {
        let Some(summary) = s.outcome.summary() else {
            continue;
        };
        for (rank, r) in Requirement::ALL.iter().enumerate() {
            let Some(line) = summary.requirement(r.label()) else {
                continue;
            };
            if line.verdict == Verdict::Pass.label() {
                continue;
            }
            let whats = if line.mistakes.is_empty() {
                vec![line.verdict.clone()]
            } else {
                line.mistakes.clone()
            };
            for what in whats {
                // A named mistake in its own words; a verdict without one
                // in the requirement's sentence.
                let sentence = line
                    .said
                    .iter()
                    .find(|[code, _]| *code == what)
                    .map_or_else(|| line.sentence.clone(), |[_, s]| s.clone());
                let e = seen.entry((rank, what)).or_default();
                e.0.push(s.id.clone());
                *e.1.entry(sentence).or_default() += 1;
            }
        }
    }
    let mut list: Vec<(usize, Mistake)> = seen
        .into_iter()
        .map(|((rank, what), (students, sentences))| {
            let sentence = sentences
                .iter()
                .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
                .map(|(s, _)| s.clone())
                .unwrap_or_default();
            let mistake = Mistake {
                requirement: Requirement::ALL[rank].label().to_string(),
                what,
                sentence,
                students,
            };
            (rank, mistake)
        })
        .collect();
    list.sort_by(|a, b| {
        b.1.students
            .len()
            .cmp(&a.1.students.len())
            .then(a.0.cmp(&b.0))
            .then_with(|| a.1.what.cmp(&b.1.what))
    });
    list.into_iter().map(|(_, m)| m).collect()
}

/// This run's times, one line per student: whether it was graded now,
/// taken from the last run or had no shaders; its wall-clock time and
/// peak memory when graded now.
pub fn run_log(run: &ClassRun) -> String {
    let mut s = format!(
        "# this run: {:.1} s for {} students; student, outcome, this run, wall s, peak MiB\n",
        run.wall.as_secs_f64(),
        run.students.len()
    );
    for st in &run.students {
        let now = match (&st.run, st.reused) {
            (Some(_), _) => "graded now",
            (None, true) => "unchanged, not graded again",
            (None, false) => "not graded",
        };
        let wall = st
            .run
            .map_or(String::new(), |r| format!("{:.2}", r.wall.as_secs_f64()));
        let peak = st
            .run
            .and_then(|r| r.peak_bytes)
            .map_or(String::new(), |b| {
                format!("{:.0}", b as f64 / f64::from(1 << 20))
            });
        let _ = writeln!(
            s,
            "{}\t{}\t{now}\t{wall}\t{peak}",
            st.id,
            st.outcome.label()
        );
    }
    s
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::class::Outcome;
    use crate::class::record::Stage;
    use crate::grade::summary::{RequirementSummary, Summary};

    /// A student graded with `verdicts` (requirement label, verdict,
    /// mistake), every other requirement passing.
    pub fn graded(id: &str, verdicts: &[(&str, Verdict, &str)]) -> Student {
        let requirements = Requirement::ALL
            .iter()
            .map(|r| {
                let (verdict, mistake) = verdicts
                    .iter()
                    .find(|v| v.0 == r.label())
                    .map_or((Verdict::Pass, ""), |v| (v.1, v.2));
                RequirementSummary {
                    requirement: r.label().into(),
                    title: r.title().into(),
                    points: verdict.share() * f64::from(r.points()),
                    out_of: r.points(),
                    verdict: verdict.label().into(),
                    sentence: format!("{} of {id}", verdict.label()),
                    mistakes: if mistake.is_empty() {
                        vec![]
                    } else {
                        vec![mistake.into()]
                    },
                    said: if mistake.is_empty() {
                        vec![]
                    } else {
                        vec![[mistake.into(), format!("{mistake} said")]]
                    },
                }
            })
            .collect();
        student(
            id,
            Outcome::Graded {
                summary: Summary {
                    dir: format!("students/{id}/shaders"),
                    programs: vec!["gouraud: built".into()],
                    notes: vec![],
                    requirements,
                },
            },
        )
    }

    pub fn student(id: &str, outcome: Outcome) -> Student {
        Student {
            id: id.into(),
            folder: id.into(),
            found: Some(".".into()),
            notes: vec![],
            outcome,
            reused: false,
            run: None,
        }
    }

    fn class() -> Vec<Student> {
        vec![
            graded(
                "ada",
                &[("E3", Verdict::Partial, "half-vector-not-normalised")],
            ),
            graded(
                "bob",
                &[
                    ("E3", Verdict::Fail, "half-vector-not-normalised"),
                    ("E10", Verdict::NotImplemented, ""),
                ],
            ),
            student(
                "eve, \"the late\"",
                Outcome::TimedOut {
                    limit_secs: 3.0,
                    stage: Stage::Building("phong".into()),
                    before: "built: gouraud".into(),
                },
            ),
        ]
    }

    #[test]
    fn the_csv_has_a_row_per_student_and_says_why_one_is_not_graded() {
        let text = csv(&class()).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "student,E1,E2,E3,E7,E8,E9,E10,E11,E12,E13,total,E1 verdict,E2 verdict,E3 verdict,\
             E7 verdict,E8 verdict,E9 verdict,E10 verdict,E11 verdict,E12 verdict,E13 verdict,notes"
        );
        assert_eq!(
            lines[1],
            "ada,5,5,1,3,2,2,7,3,3,5,36,pass,pass,partial,pass,pass,pass,pass,pass,pass,pass,"
        );
        assert_eq!(
            lines[2],
            "bob,5,5,0,3,2,2,0,3,3,5,28,pass,pass,fail,pass,pass,pass,not implemented,pass,pass,pass,"
        );
        // Every cell between the name and the notes is empty.
        assert_eq!(
            lines[3],
            format!(
                "\"eve, \"\"the late\"\"\"{}timed out: stopped at the 3 s limit while building \
                 the phong program (built: gouraud)",
                ",".repeat(22)
            )
        );
        assert_eq!(lines.len(), 4);
    }

    #[test]
    fn the_tallies_count_the_graded_and_the_mistakes_are_the_most_frequent_first() {
        let t = tallies(&class());
        let e3 = &t[2];
        assert_eq!(e3.requirement, Requirement::E3);
        assert_eq!(e3.graded, 2);
        assert_eq!(e3.counts, [0, 1, 1, 0, 0, 0]);
        assert_eq!(t[0].pass_rate(), 1.0);
        let m = mistakes(&class());
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].requirement, "E3");
        assert_eq!(m[0].what, "half-vector-not-normalised");
        assert_eq!(m[0].students, ["ada", "bob"]);
        // The mistake's own sentence, not the verdict's (which differ
        // between a partial and a fail).
        assert_eq!(m[0].sentence, "half-vector-not-normalised said");
        assert_eq!(m[1].requirement, "E10");
        assert_eq!(m[1].what, "not implemented");
        assert_eq!(m[1].students, ["bob"]);
    }
}
