//! The grader's own inputs, run as a teacher runs it: the `check` example
//! binary. A wrong folder, `--size` or `--out` ends in exit code 2 and one
//! line on stderr, `check: error: …`, before anything is graded (no
//! table on stdout); a course set saved by a Windows editor (Latin-1,
//! CRLF) is graded like the original and its notes are printed. Each test
//! runs the binary, which makes its own context, so they run in parallel.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use lueur_gl::renderer::course::COURSE_FILES;

/// The grader example, which `cargo test` builds beside the tests.
pub fn check_binary() -> PathBuf {
    let viewer = crate::viewer_cli::viewer_binary();
    let check = viewer.with_file_name(format!("check{}", std::env::consts::EXE_SUFFIX));
    assert!(
        check.exists(),
        "{} is missing: run the tests with `cargo test`, which builds the examples",
        check.display()
    );
    check
}

fn run_check(args: &[&str]) -> Output {
    Command::new(check_binary())
        .args(args)
        .args(["--size", "64", "--software"])
        .output()
        .expect("the grader starts")
}

/// A folder of its own under the system's temporary folder, removed on
/// drop.
struct Scratch(PathBuf);

impl Scratch {
    fn new(tag: &str) -> Self {
        let p = std::env::temp_dir().join(format!("lueur-check-cli-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Self(p)
    }

    fn path(&self) -> &str {
        self.0.to_str().expect("a UTF-8 temporary path")
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn course_dir() -> PathBuf {
    lueur::assets::default_shader_dir().join("course")
}

/// Asserts that `out` is a refusal of the grader's input: exit code 2,
/// nothing graded, and one line on stderr that holds each of `parts`.
fn assert_refused(out: &Output, parts: &[&str]) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(2), "{stderr}{stdout}");
    assert!(stdout.is_empty(), "nothing graded: {stdout}");
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "one message, once: {stderr}");
    assert!(lines[0].starts_with("check: error: "), "{stderr}");
    for part in parts {
        assert!(lines[0].contains(part), "{part}: {stderr}");
    }
}

#[test]
fn a_folder_that_is_not_a_course_folder_is_refused_in_one_line() {
    let s = Scratch::new("folders");
    let gone = s.0.join("gone");
    assert_refused(
        &run_check(&[gone.to_str().unwrap()]),
        &[&format!("{}: no such folder", gone.display())],
    );
    let file = s.0.join("phong.sommets.glsl");
    std::fs::write(&file, "#version 410\n").unwrap();
    assert_refused(
        &run_check(&[file.to_str().unwrap()]),
        &[&format!("{}: not a folder", file.display())],
    );
    std::fs::remove_file(&file).unwrap();
    assert_refused(
        &run_check(&[s.path()]),
        &["no course shader there (expected gouraud.sommets.glsl, "],
    );
    // The student gave the TP's folder: the shaders are two levels down.
    let below = s.0.join("TP3").join("nuanceurs");
    std::fs::create_dir_all(&below).unwrap();
    std::fs::copy(
        course_dir().join("phong.sommets.glsl"),
        below.join("phong.sommets.glsl"),
    )
    .unwrap();
    assert_refused(
        &run_check(&[s.path()]),
        &[&format!(
            "; they are in {}: give that folder",
            below.display()
        )],
    );
}

#[test]
fn a_size_outside_its_range_is_refused_naming_the_range() {
    let dir = course_dir();
    for size in ["16", "4096"] {
        let out = Command::new(check_binary())
            .arg(&dir)
            .args(["--size", size, "--software"])
            .output()
            .expect("the grader starts");
        assert_refused(&out, &[&format!("--size {size}"), "32 to 2048"]);
    }
}

#[test]
fn an_out_that_cannot_be_a_folder_is_refused_before_grading() {
    let s = Scratch::new("out");
    let dir = course_dir();
    let dir = dir.to_str().unwrap();
    let file = s.0.join("report.html");
    std::fs::write(&file, "").unwrap();
    for taken in [Path::new("/dev/null"), file.as_path()] {
        let shown = taken.display().to_string();
        assert_refused(
            &run_check(&[dir, "--out", &shown]),
            &[&format!("--out {shown}: exists and is not a folder")],
        );
    }
    let under_file = file.join("report");
    let shown = under_file.display().to_string();
    assert_refused(
        &run_check(&[dir, "--out", &shown]),
        &[&format!("--out {shown}: the folder cannot be made")],
    );
}

#[test]
fn a_set_saved_as_latin1_with_crlf_is_graded_like_the_original() {
    let s = Scratch::new("latin1");
    for f in COURSE_FILES {
        let text = std::fs::read_to_string(course_dir().join(f)).expect("a course file");
        // The skeleton's empty files stay empty.
        let text = if text.trim().is_empty() {
            text
        } else {
            text.replacen('\n', "\n// Éclairage « à la française », 20 °\n", 1)
        };
        let latin1: Vec<u8> = text
            .replace('\n', "\r\n")
            .chars()
            .map(|c| u8::try_from(u32::from(c)).expect("a Latin-1 character"))
            .collect();
        std::fs::write(s.0.join(f), latin1).unwrap();
    }
    let out = run_check(&[s.path()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "every requirement passes: {stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout
            .lines()
            .any(|l| l.contains("every file: read as Windows-1252")),
        "{stdout}"
    );
}
