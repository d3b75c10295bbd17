//! The grader (`lueur::grade`) on course-format shader folders, each with
//! the verdicts a teacher reading its code gives, written before the
//! grader ran on it:
//!
//! - the student-like sets of `tests/students/`, in styles unlike
//!   lueur's own (`expected.txt` in each holds the verdicts, written from
//!   their code; the mistake codes below say which mistake each
//!   non-passing verdict must name);
//! - `shaders/course/`, which passes everything, and mutants of it: one
//!   mistake, which fails its requirement alone, with its sentence; two
//!   mistakes in two requirements, each found in its own; and the cases
//!   where a pass needs evidence (a switch that changes nothing, a
//!   program that draws nothing or one flat colour);
//! - files as students save them (Windows-1252, a byte-order mark, CRLF,
//!   a name in another case, a file missing);
//! - the states themselves: every mistake of the reference's knobs shows
//!   in a state of its requirement, and every state's switch changes its
//!   picture.
//!
//! A verdict the grader gives that is not the teacher's fails the test,
//! and so does a mistake named that is not in the code. Each test grades
//! on its own context, with pictures of 128 pixels.
//!
//! This file holds the helpers every theme shares, the course set's own
//! grade and the states; each theme is a module below.

mod evidence;
mod files;
mod mutants;
mod students;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use lueur::grade::faults::Kind;
use lueur::grade::plan::Requirement;
use lueur::grade::{GradeOptions, Report, Verdict, discernment, grade, switches};
use lueur_gl::CourseShaders;

use crate::support::*;

const SIZE: u32 = 128;

use Requirement::*;
use Verdict::{DrewNothing, Fail, NotImplemented, NotJudged, Partial, Pass};

fn course_dir() -> PathBuf {
    lueur::assets::default_shader_dir().join("course")
}

fn own_set() -> CourseShaders {
    CourseShaders::from_dir(&course_dir()).expect("shaders/course")
}

fn students() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/students")
}

fn graded(set: CourseShaders) -> Report {
    let ctx = context();
    let options = GradeOptions {
        size: SIZE,
        ..GradeOptions::default()
    };
    let report = grade(Arc::clone(&ctx.gl), set, &options).expect("the grader runs");
    println!("{}", report.table());
    report
}

/// What a teacher gives one requirement: the verdict and the mistakes
/// (by the grader's codes) the sentence must name.
type Expect = (Requirement, Verdict, &'static [&'static str]);

/// Asserts `report` gives exactly `expected`, and a pass with nothing
/// named to every other requirement.
fn assert_verdicts(report: &Report, expected: &[Expect]) {
    let mut wrong = Vec::new();
    for r in &report.requirements {
        let (verdict, codes) = expected
            .iter()
            .find(|(x, _, _)| *x == r.requirement)
            .map_or((Pass, &[][..]), |(_, v, c)| (*v, *c));
        if r.verdict != verdict {
            wrong.push(format!(
                "{}: {} where a teacher gives {} ({})",
                r.requirement.label(),
                r.verdict.label(),
                verdict.label(),
                r.sentence
            ));
            continue;
        }
        let mut named = r.mistakes.clone();
        named.sort_unstable();
        let mut want: Vec<&str> = codes.to_vec();
        want.sort_unstable();
        if named != want {
            wrong.push(format!(
                "{}: names {named:?} where the code has {want:?} ({})",
                r.requirement.label(),
                r.sentence
            ));
        }
        if verdict == Pass && !r.sentence.starts_with("matches the reference") {
            wrong.push(format!(
                "{}: a pass that says `{}`",
                r.requirement.label(),
                r.sentence
            ));
        }
        if verdict == Pass && !r.figure.as_ref().is_some_and(|f| f.within) {
            wrong.push(format!(
                "{}: a pass beside an error beyond its bound",
                r.requirement.label()
            ));
        }
    }
    assert!(wrong.is_empty(), "{}\n{}", wrong.join("\n"), report.table());
}

/// The verdicts of a set's `expected.txt`.
fn read_expected(dir: &Path) -> Vec<(Requirement, Verdict)> {
    let text = std::fs::read_to_string(dir.join("expected.txt")).expect("expected.txt");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let mut words = l.split_whitespace();
            let r = words.next().and_then(Requirement::from_label).expect(l);
            let v = match words.next() {
                Some("pass") => Pass,
                Some("partial") => Partial,
                Some("fail") => Fail,
                Some("not-implemented") => NotImplemented,
                other => panic!("{}: unknown verdict {other:?}", dir.display()),
            };
            (r, v)
        })
        .collect()
}

#[test]
fn the_course_set_passes_every_requirement() {
    let report = graded(own_set());
    assert_verdicts(&report, &[]);
    for r in &report.requirements {
        assert_eq!(
            r.sentence,
            "matches the reference",
            "{}",
            r.requirement.label()
        );
    }
    assert!(
        report
            .programs
            .iter()
            .all(|p| p.outcome == Ok(Default::default()))
    );
    assert!(report.passed());
    assert_eq!(report.points(), (37.0, 37));
}

/// A textual change to some of the files; the test fails if the text to
/// change is not there (so the mutant cannot silently become the set).
struct Edit {
    files: &'static [&'static str],
    from: &'static str,
    to: &'static str,
}

const LIT: &[&str] = &["gouraud.sommets.glsl", "phong.fragments.glsl"];
const FRAGMENTS: &[&str] = &["gouraud.fragments.glsl", "phong.fragments.glsl"];
const PHONG_FS: &[&str] = &["phong.fragments.glsl"];
const PHONG_VS: &[&str] = &["phong.sommets.glsl"];
const EVAL: &[&str] = &["tess.eval.glsl"];

fn mutate(edits: &[Edit]) -> CourseShaders {
    let mut set = own_set();
    for e in edits {
        for f in e.files {
            let text = set.source(f).expect("a course file").to_string();
            assert!(text.contains(e.from), "{f} has no `{}`", e.from);
            set.set_source(f, &text.replace(e.from, e.to));
        }
    }
    set
}

// The states themselves.

#[test]
fn every_mistake_of_the_reference_shows_in_a_state_of_its_requirement() {
    let ctx = context();
    let options = GradeOptions {
        size: SIZE,
        ..GradeOptions::default()
    };
    let table = discernment(Arc::clone(&ctx.gl), &options).expect("the states draw");
    let mut unseen = Vec::new();
    for d in &table {
        println!(
            "{:?} {} {:?}: {:?} beyond {:.1} % mean {:.2}",
            d.knob,
            d.value,
            d.kind,
            d.state,
            100.0 * d.beyond,
            d.mean_steps
        );
        if matches!(d.kind, Kind::Mistake | Kind::Missing) && !d.told() && !d.knob.faint() {
            unseen.push(format!("{:?} {}", d.knob, d.value));
        }
    }
    assert!(unseen.is_empty(), "no state shows {unseen:?}");
}

#[test]
fn every_state_shows_its_requirement_s_switch() {
    let ctx = context();
    let options = GradeOptions {
        size: SIZE,
        ..GradeOptions::default()
    };
    let all = switches(Arc::clone(&ctx.gl), &options).expect("the states draw");
    for s in &all {
        println!(
            "{} {}: {:.1} %",
            s.state,
            s.requirement.label(),
            100.0 * s.changed
        );
    }
    for s in &all {
        // A spot or a bump the student's switch must visibly change in
        // each state, or a right shader would read as "not implemented";
        // the highlight's model is judged over all the program's states,
        // and the cube's small highlights move a few per cent.
        let least = if s.requirement == E3 { 0.03 } else { 0.05 };
        assert!(
            s.changed > least,
            "{}: {} barely changes the picture ({:.1} % of the pixels)",
            s.state,
            s.requirement.label(),
            100.0 * s.changed
        );
    }
}
