//! The class's HTML index: one line that tells the run (its date, what
//! was graded now and what was unchanged), then the class's pass rate
//! per requirement, its most frequent mistakes (the sentence, how many
//! students, which), every student's points and verdicts in a table
//! sortable by any column, linking each student's own report, and the
//! submissions whose code is nearly the same. Everything but the run's
//! line depends only on the students' outcomes, so a second run on the
//! same input writes the same page but for that line.

use std::fmt::Write as _;

use super::table::{VERDICTS, mistakes, notes_of, points, tallies};
use super::{ClassOptions, ClassRun, Student};
use crate::grade::POINTS_RULE;
use crate::grade::plan::Requirement;
use lueur_mesh::file::human_size;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Names for a list: all of them up to ten, else their count.
fn names(ids: &[&str]) -> String {
    if ids.len() <= 10 {
        ids.join(", ")
    } else {
        format!("{} students", ids.len())
    }
}

/// The line that tells the run: the only one that differs between two
/// runs on the same input.
pub fn run_line(run: &ClassRun, options: &ClassOptions, date: &str) -> String {
    let now: Vec<&str> = run
        .students
        .iter()
        .filter(|s| s.run.is_some())
        .map(|s| s.id.as_str())
        .collect();
    let unchanged = run.students.iter().filter(|s| s.reused).count();
    let mut line = format!(
        "Run of {date} on {}: {} submissions; graded this run: {}",
        options.submissions.display(),
        run.students.len(),
        if now.is_empty() {
            "none".to_string()
        } else {
            names(&now)
        }
    );
    if unchanged > 0 {
        let _ = write!(
            line,
            "; unchanged since the last run in this folder, not graded again: {unchanged}"
        );
    }
    line.push('.');
    line
}

fn verdict_class(label: &str) -> String {
    label.replace(' ', "-")
}

fn student_row(h: &mut String, s: &Student) {
    let summary = s.outcome.summary();
    let (earned, total) = summary.map_or((None, 0), |x| {
        let (e, t) = x.points();
        (Some(e), t)
    });
    let link = if summary.is_some() {
        format!("students/{}/report/index.html", s.folder)
    } else {
        format!("students/{}/grade.log", s.folder)
    };
    let has_log = s.found.is_some();
    let name = if has_log {
        format!("<a href=\"{}\">{}</a>", escape(&link), escape(&s.id))
    } else {
        escape(&s.id)
    };
    let _ = write!(
        h,
        "<tr><td data-v=\"{}\">{name}</td><td data-v=\"{}\">{}</td>",
        escape(&s.id),
        earned.map_or(-1.0, |e| e),
        earned.map_or(s.outcome.label().to_string(), |e| format!(
            "{} / {total}",
            points(e)
        ))
    );
    for r in Requirement::ALL {
        match summary.and_then(|x| x.requirement(r.label())) {
            Some(l) => {
                let _ = write!(
                    h,
                    "<td class=\"{}\" data-v=\"{}\" title=\"{}\">{}</td>",
                    verdict_class(&l.verdict),
                    l.points,
                    escape(&format!("{}: {}", l.verdict, l.sentence)),
                    points(l.points)
                );
            }
            None => h.push_str("<td data-v=\"-1\">–</td>"),
        }
    }
    let mut notes = notes_of(s);
    if let Some(found) = s.found.as_deref().filter(|f| *f != ".") {
        notes.push(format!("shaders in {found}"));
    }
    let _ = writeln!(
        h,
        "<td class=\"notes\">{}</td></tr>",
        escape(&notes.join("; "))
    );
}

/// The index of `run`, dated `date` (UTC).
pub fn page(run: &ClassRun, options: &ClassOptions, date: &str) -> String {
    let mut h = String::from(HEAD);
    let students = &run.students;
    let graded: Vec<&Student> = students
        .iter()
        .filter(|s| s.outcome.summary().is_some())
        .collect();
    let _ = writeln!(
        h,
        "<h1>TP3 shaders: the class</h1>\n<p class=\"run\">{}</p>",
        escape(&run_line(run, options, date))
    );
    let mut counts: Vec<String> = Vec::new();
    for label in [
        "graded",
        "no shaders found",
        "timed out",
        "out of memory",
        "crashed",
    ] {
        let n = students
            .iter()
            .filter(|s| s.outcome.label() == label)
            .count();
        if n > 0 {
            counts.push(format!("{n} {label}"));
        }
    }
    let mean = if graded.is_empty() {
        String::new()
    } else {
        let sum: f64 = graded
            .iter()
            .filter_map(|s| s.outcome.summary())
            .map(|x| x.points().0)
            .sum();
        let total = graded[0].outcome.summary().map_or(0, |x| x.points().1);
        format!(
            "; the graded have {:.1} of {total} points on average",
            sum / graded.len() as f64
        )
    };
    let _ = writeln!(
        h,
        "<p class=\"summary\">{} students: {}{mean} ({POINTS_RULE}). Each submission is graded \
         in a process of its own, stopped after {:.0} s or past {} of memory.</p>",
        students.len(),
        counts.join(", "),
        options.limits.time.as_secs_f64(),
        human_size(options.limits.memory_bytes),
    );
    for note in &run.notes {
        let _ = writeln!(h, "<p class=\"note\">The class's zip: {}</p>", escape(note));
    }

    h.push_str(
        "<h2>Requirements</h2>\n<table class=\"grid\"><tr><th>Req.</th><th></th><th>Points</th>",
    );
    for v in VERDICTS {
        let _ = write!(
            h,
            "<th class=\"{}\">{}</th>",
            verdict_class(v.label()),
            v.label()
        );
    }
    h.push_str("<th>Pass rate</th></tr>\n");
    for t in tallies(students) {
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td>",
            t.requirement.label(),
            t.requirement.title(),
            t.requirement.points()
        );
        for c in t.counts {
            let _ = write!(h, "<td>{c}</td>");
        }
        let _ = writeln!(
            h,
            "<td><span class=\"bar\" style=\"width:{:.0}px\"></span> {:.0} %</td></tr>",
            100.0 * t.pass_rate(),
            100.0 * t.pass_rate()
        );
    }
    h.push_str("</table>\n");

    h.push_str(
        "<h2>Most frequent mistakes</h2>\n<table class=\"grid\"><tr><th>Req.</th><th>What \
         the grader says</th><th>Students</th><th>Who</th></tr>\n",
    );
    let list = mistakes(students);
    if list.is_empty() {
        h.push_str("<tr><td colspan=\"4\">none</td></tr>\n");
    }
    for m in &list {
        let who: Vec<&str> = m.students.iter().map(String::as_str).collect();
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{} <span class=\"code\">{}</span></td><td>{}</td><td>{}</td></tr>",
            m.requirement,
            escape(&m.sentence),
            escape(&m.what),
            m.students.len(),
            escape(&who.join(", "))
        );
    }
    h.push_str("</table>\n");

    h.push_str(
        "<h2>Students</h2>\n<p class=\"note\">Click a column's title to sort by it; hover a \
         cell for its verdict and sentence.</p>\n<table class=\"grid sortable\"><tr>\
         <th>Student</th><th>Points</th>",
    );
    for r in Requirement::ALL {
        let _ = write!(h, "<th title=\"{}\">{}</th>", r.title(), r.label());
    }
    h.push_str("<th>Notes</th></tr>\n");
    for s in students {
        student_row(&mut h, s);
    }
    h.push_str("</table>\n");

    let _ = writeln!(
        h,
        "<h2>Similar submissions</h2>\n<p class=\"note\">Pairs whose shader code is nearly \
         the same once comments, spaces and names are set aside: the share of their runs of \
         {} tokens in common, listed from {:.0} %. A list for a teacher to look at, not a \
         verdict: code both kept from the course's skeleton counts as the same.</p>",
        super::SHINGLE,
        100.0 * super::LISTED_FROM
    );
    if run.pairs.is_empty() {
        h.push_str("<p>None.</p>\n");
    } else {
        h.push_str("<ul class=\"pairs\">\n");
        for p in &run.pairs {
            let _ = writeln!(
                h,
                "<li>{} and {}: {:.0} %</li>",
                escape(&p.a),
                escape(&p.b),
                100.0 * p.similarity
            );
        }
        h.push_str("</ul>\n");
    }
    h.push_str(SORT);
    h.push_str("</body></html>\n");
    h
}

/// The index of `run`, dated now.
pub fn html(run: &ClassRun, options: &ClassOptions) -> String {
    let date = jiff::Timestamp::now()
        .strftime("%Y-%m-%d %H:%M UTC")
        .to_string();
    page(run, options, &date)
}

const HEAD: &str = "<!DOCTYPE html>
<html lang=\"en\"><head><meta charset=\"utf-8\"><title>TP3 shaders: the class</title>
<style>
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 90em; }
table.grid { border-collapse: collapse; margin-bottom: 1em; }
table.grid td, table.grid th { border-bottom: 1px solid #ddd; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
table.sortable th { cursor: pointer; }
td.notes { font-size: 0.85em; color: #555; max-width: 40em; }
.pass { color: #1a7f37; font-weight: bold; }
.partial { color: #9a6700; font-weight: bold; }
.fail { color: #cf222e; font-weight: bold; }
.not-implemented, .drew-nothing, .not-judged { color: #6e7781; font-weight: bold; }
.bar { display: inline-block; height: 0.7em; background: #1a7f37; }
.code { font-family: monospace; font-size: 0.85em; color: #6e7781; }
.run, .note { font-size: 0.9em; color: #555; }
</style></head><body>
";

/// Sorts the students' table by the column clicked, by each cell's
/// `data-v` (numbers as numbers), a second click the other way.
const SORT: &str = "<script>
for (const table of document.querySelectorAll('table.sortable')) {
  const head = table.rows[0];
  for (const th of head.cells) {
    th.addEventListener('click', () => {
      const k = th.cellIndex, up = th.dataset.up !== '1';
      for (const other of head.cells) delete other.dataset.up;
      th.dataset.up = up ? '1' : '0';
      const rows = Array.from(table.rows).slice(1);
      const key = r => r.cells[k].dataset.v ?? r.cells[k].textContent;
      rows.sort((a, b) => {
        const x = key(a), y = key(b), nx = parseFloat(x), ny = parseFloat(y);
        const c = isNaN(nx) || isNaN(ny) ? x.localeCompare(y) : nx - ny;
        return up ? c : -c;
      });
      for (const r of rows) table.tBodies[0].appendChild(r);
    });
  }
}
</script>
";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::class::table::tests::{graded, student};
    use crate::class::{Grader, Outcome, Pair, RunLimits};
    use crate::grade::Verdict;
    use std::time::Duration;

    fn options() -> ClassOptions {
        ClassOptions {
            submissions: "class.zip".into(),
            out: "report".into(),
            jobs: 2,
            limits: RunLimits {
                time: Duration::from_secs(3),
                memory_bytes: 64 << 20,
            },
            grader: Grader {
                program: "check".into(),
                args: vec![],
                env: vec![],
            },
        }
    }

    #[test]
    fn the_index_differs_between_runs_only_by_its_run_line() {
        let mut run = ClassRun {
            students: vec![
                graded(
                    "ada",
                    &[("E3", Verdict::Partial, "half-vector-not-normalised")],
                ),
                student(
                    "<b>",
                    Outcome::NoShaders {
                        held: "the entry is empty".into(),
                    },
                ),
            ],
            notes: vec!["in class.zip: ../x: the name climbs out with `..`, refused".into()],
            pairs: vec![Pair {
                a: "ada".into(),
                b: "bob".into(),
                similarity: 0.97,
            }],
            wall: Duration::from_secs(9),
        };
        let first = page(&run, &options(), "2026-01-01 10:00 UTC");
        for part in [
            "2 students: 1 graded, 1 no shaders found; the graded have 36.0 of 37 points",
            "stopped after 3 s or past 64 MiB of memory",
            "The class's zip: in class.zip: ../x: the name climbs out with `..`, refused",
            "<a href=\"students/ada/report/index.html\">ada</a>",
            "&lt;b&gt;",
            "no shaders found: the entry is empty",
            "<li>ada and bob: 97 %</li>",
            "half-vector-not-normalised",
        ] {
            assert!(first.contains(part), "{part}\n{first}");
        }
        run.students[0].reused = true;
        let second = page(&run, &options(), "2026-01-02 11:00 UTC");
        let lines = |s: &str| s.lines().map(String::from).collect::<Vec<_>>();
        let (a, b) = (lines(&first), lines(&second));
        assert_eq!(a.len(), b.len());
        let differ: Vec<usize> = (0..a.len()).filter(|&i| a[i] != b[i]).collect();
        assert_eq!(differ.len(), 1, "{differ:?}");
        assert!(b[differ[0]].contains(
            "Run of 2026-01-02 11:00 UTC on class.zip: 2 submissions; graded this run: none; \
             unchanged since the last run in this folder, not graded again: 1."
        ));
    }
}
