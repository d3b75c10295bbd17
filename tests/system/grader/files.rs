//! Files as students save them, in a folder of their own.

use super::*;

/// A copy of the course set in a fresh folder, each file passed through
/// `bytes`.
fn copied(tag: &str, bytes: impl Fn(&str, &str) -> Option<Vec<u8>>) -> PathBuf {
    let dir = output_dir().join("grader-files").join(tag);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let set = own_set();
    for f in lueur_gl::renderer::course::COURSE_FILES {
        if let Some(b) = bytes(f, set.source(f).unwrap()) {
            std::fs::write(dir.join(f), b).unwrap();
        }
    }
    dir
}

#[test]
fn files_with_a_byte_order_mark_and_crlf_are_graded_and_noted() {
    let dir = copied("bom", |_, text| {
        let mut b = vec![0xEF, 0xBB, 0xBF];
        b.extend(text.replace('\n', "\r\n").into_bytes());
        Some(b)
    });
    let report = graded(CourseShaders::from_dir(&dir).unwrap());
    assert_verdicts(&report, &[]);
    assert!(
        report.notes.iter().any(|n| n.contains("byte-order mark")),
        "{:?}",
        report.notes
    );
}

#[test]
fn a_file_named_in_another_case_is_used_and_noted() {
    let dir = copied("case", |_, text| Some(text.as_bytes().to_vec()));
    std::fs::rename(
        dir.join("phong.sommets.glsl"),
        dir.join("Phong.sommets.glsl"),
    )
    .unwrap();
    let report = graded(CourseShaders::from_dir(&dir).unwrap());
    assert_verdicts(&report, &[]);
    assert!(
        report
            .notes
            .iter()
            .any(|n| n.contains("Phong.sommets.glsl")),
        "{:?}",
        report.notes
    );
}

#[test]
fn a_missing_file_is_not_an_empty_one() {
    let dir = copied("missing", |f, text| {
        (f != "tess.eval.glsl").then(|| text.as_bytes().to_vec())
    });
    let report = graded(CourseShaders::from_dir(&dir).unwrap());
    assert_verdicts(&report, &[(E10, NotImplemented, &["no-such-file"])]);
    let e10 = report.requirement(E10).unwrap();
    assert!(
        e10.sentence.contains("no such file") && !e10.sentence.contains("empty"),
        "{}",
        e10.sentence
    );
    // With a file of a close name, a teacher should look.
    std::fs::write(dir.join("tess.evaluation.glsl"), "#version 410\n").unwrap();
    let report = graded(CourseShaders::from_dir(&dir).unwrap());
    assert_verdicts(&report, &[(E10, NotJudged, &["no-such-file"])]);
    let e10 = report.requirement(E10).unwrap();
    assert!(
        e10.sentence.contains("tess.evaluation.glsl"),
        "{}",
        e10.sentence
    );
}
