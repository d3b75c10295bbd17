//! The grader from the command line (`check`): its table, its report and
//! its exit status by the verdicts.

use super::*;

fn check_binary() -> PathBuf {
    let viewer = crate::viewer_cli::viewer_binary();
    let check = viewer.with_file_name(format!("check{}", std::env::consts::EXE_SUFFIX));
    assert!(
        check.exists(),
        "{} is missing: run the tests with `cargo test`, which builds the examples",
        check.display()
    );
    check
}

fn run_check(dir: &Path, out: Option<&Path>) -> std::process::Output {
    let mut c = std::process::Command::new(check_binary());
    c.arg(dir).args(["--size", "96", "--software"]);
    if let Some(out) = out {
        c.arg("--out").arg(out);
    }
    c.output().expect("the grader starts")
}

#[test]
fn the_grader_prints_its_table_writes_its_report_and_exits_by_the_verdicts() {
    let report = std::env::temp_dir().join(format!("lueur-check-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&report);
    let good = run_check(&course_dir(), Some(&report));
    let table = String::from_utf8_lossy(&good.stdout);
    assert!(
        good.status.success(),
        "{table}{}",
        String::from_utf8_lossy(&good.stderr)
    );
    for r in lueur::grade::plan::Requirement::ALL {
        assert!(
            table
                .lines()
                .any(|l| l.starts_with(r.label()) && l.contains(" pass ")),
            "{table}"
        );
    }
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert_eq!(html.matches("<section id=\"E").count(), 10);
    for s in lueur::grade::plan::STATES {
        for r in s.graded {
            // Every state shows the student's picture; the spots one per
            // light that lights enough of the model.
            let names: Vec<String> = match r {
                lueur::grade::plan::Requirement::E13 => {
                    (1..=3).map(|k| format!("light{k}-student")).collect()
                }
                _ => vec!["student".to_string()],
            };
            let shown = names.iter().any(|name| {
                let png = format!("{}-{}-{name}.png", r.label(), s.name);
                report.join(&png).exists() && html.contains(&png)
            });
            assert!(shown, "{} {}: no student picture", r.label(), s.name);
        }
    }
    for picture in ["expected", "difference"] {
        let png = format!("E1-phong-sphere-{picture}.png");
        assert!(report.join(&png).exists() && html.contains(&png), "{png}");
    }

    let dir = course_copy("cli-check");
    let f = dir.join("phong.fragments.glsl");
    let text = std::fs::read_to_string(&f).unwrap();
    std::fs::write(
        &f,
        text.replace("- vec2(tempsGlissement", "+ vec2(tempsGlissement"),
    )
    .unwrap();
    let bad = run_check(&dir, None);
    assert_eq!(bad.status.code(), Some(1));
    let table = String::from_utf8_lossy(&bad.stdout);
    assert!(
        table
            .lines()
            .any(|l| l.starts_with("E8") && l.contains("slides westwards")),
        "{table}"
    );

    let none = run_check(Path::new("/no/such/folder"), None);
    assert_eq!(none.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_dir_all(report);
}
