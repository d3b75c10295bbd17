//! The viewer's live check of a course folder (`lueur::live`): the
//! grader's verdicts for the requirements the view shows, computed off
//! the frame and asked again when the folder is saved; and the grader's
//! partial grade it rests on, which gives each requirement the verdict
//! of the whole grade.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use lueur::grade::plan::Requirement;
use lueur::grade::{GradeOptions, Verdict, grade, grade_requirements};
use lueur::live::{LiveCheck, LiveView, NOTHING_SHOWN};
use lueur_core::settings::{ModelKind, Settings, Specular};
use lueur_gl::CourseShaders;

use crate::support::context;

fn course_copy(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lueur-live-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let own = lueur::assets::default_shader_dir().join("course");
    for f in lueur_gl::renderer::course::COURSE_FILES {
        std::fs::copy(own.join(f), dir.join(f)).unwrap();
    }
    dir
}

/// The view once every verdict it needs is known.
fn settled(live: &mut LiveCheck, s: &Settings) -> LiveView {
    let start = Instant::now();
    loop {
        let v = live.view(s, false);
        if !v.checking {
            return v;
        }
        assert!(
            start.elapsed() < Duration::from_secs(300),
            "no verdict in 5 minutes"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn text(v: &LiveView) -> String {
    v.lines
        .iter()
        .map(|(_, l)| l.as_str())
        .chain(v.note.as_deref())
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn a_saved_slip_in_blinn_s_half_vector_is_named_and_its_fix_passes_again() {
    let dir = course_copy("blinn");
    let mut live = LiveCheck::start(dir.clone(), lueur::assets::default_assets_dir());
    let blinn = Settings {
        model: ModelKind::Sphere,
        specular: Specular::Blinn,
        ..Settings::default()
    };
    // A teacher reading lueur's own set: E1 and E3 pass.
    let v = settled(&mut live, &blinn);
    assert_eq!(
        v.lines.iter().map(|(v, _)| *v).collect::<Vec<_>>(),
        [Verdict::Pass, Verdict::Pass],
        "{}",
        text(&v)
    );
    assert!(
        v.lines[1]
            .1
            .starts_with("E3 Phong and Blinn specular — pass"),
        "{}",
        text(&v)
    );
    // The student writes L − O and saves.
    let p = dir.join("phong.fragments.glsl");
    let good = std::fs::read_to_string(&p).unwrap();
    std::fs::write(&p, good.replace("unitaire(L + O, N)", "unitaire(L - O, N)")).unwrap();
    live.saved();
    assert!(live.view(&blinn, false).checking, "a save asks again");
    let v = settled(&mut live, &blinn);
    // What a teacher reading the code says: Phong's lighting is right,
    // Blinn's half vector has the wrong sign.
    assert_eq!(v.lines[0].0, Verdict::Pass, "{}", text(&v));
    assert_eq!(v.lines[1].0, Verdict::Partial, "{}", text(&v));
    assert!(
        v.lines[1]
            .1
            .contains("normalize(L − O), not normalize(L + O)"),
        "{}",
        text(&v)
    );
    // Looking at Phong's highlight, the line says this view matches.
    let phong = Settings {
        specular: Specular::Phong,
        ..blinn.clone()
    };
    let v = settled(&mut live, &phong);
    assert!(
        v.lines[1].1.contains(": pass — matches the reference)"),
        "{}",
        text(&v)
    );
    // Restored: pass again.
    std::fs::write(&p, &good).unwrap();
    live.saved();
    let v = settled(&mut live, &blinn);
    assert_eq!(v.lines[1].0, Verdict::Pass, "{}", text(&v));
    assert!(live.last_secs.is_some_and(|s| s > 0.0));
    // Normals as colours show no requirement; it is said.
    let normals = Settings {
        show_normals: true,
        ..blinn
    };
    let v = settled(&mut live, &normals);
    assert!(v.lines.is_empty());
    assert_eq!(v.note.as_deref(), Some(NOTHING_SHOWN));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_folder_that_goes_missing_is_said_not_graded() {
    let dir = course_copy("gone");
    let mut live = LiveCheck::start(dir.clone(), lueur::assets::default_assets_dir());
    std::fs::remove_dir_all(&dir).unwrap();
    let v = settled(&mut live, &Settings::default());
    assert!(v.lines.is_empty(), "{}", text(&v));
    let note = v.note.unwrap_or_default();
    assert!(
        note.starts_with("the check could not run:") && note.contains(dir.to_str().unwrap()),
        "{note}"
    );
}

/// Grades `dir` whole and requirement by requirement; each verdict and
/// sentence must be the same.
fn partial_grades_agree(dir: &Path) {
    let ctx = context();
    let options = GradeOptions::default();
    let shaders = || CourseShaders::from_dir(dir).unwrap();
    let whole = grade(std::sync::Arc::clone(&ctx.gl), shaders(), &options).unwrap();
    for r in Requirement::ALL {
        let one =
            grade_requirements(std::sync::Arc::clone(&ctx.gl), shaders(), &options, &[r]).unwrap();
        assert_eq!(one.requirements.len(), 1);
        let (a, b) = (&one.requirements[0], whole.requirement(r).unwrap());
        assert_eq!(
            (a.verdict, &a.sentence),
            (b.verdict, &b.sentence),
            "{}: {}",
            dir.display(),
            r.label()
        );
    }
}

#[test]
fn a_requirement_graded_alone_has_the_whole_grade_s_verdict() {
    // A set with a mistake in most parts (stubs, empty terrain files):
    // every requirement's verdict rests on judges the others need too.
    let students = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/students");
    partial_grades_agree(&students.join("barely-started"));
    partial_grades_agree(&students.join("a-temps"));
}
