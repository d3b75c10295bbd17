//! The grader's output: the table printed on the terminal, and the HTML
//! report — the same table, then for each requirement its states with the
//! expected, actual and difference pictures (and the picture of the
//! mistake that matched, when one did).

use std::fmt::Write as _;
use std::path::Path;

use super::plan::Requirement;
use super::{Report, RequirementResult, StateResult, Verdict};
use crate::picture::{Comparison, Expected, PictureError, write_pngs};

fn steps(v: f64) -> f64 {
    v * 255.0
}

fn figures(c: &Option<Comparison>) -> [String; 4] {
    match c {
        Some(c) => [
            format!("{:.2}", steps(c.error.mean)),
            format!("{:.1}", steps(c.error.p99)),
            format!("{:.1}", steps(c.error.max)),
            format!("{:.1}%", 100.0 * c.beyond_fraction()),
        ],
        None => ["–".into(), "–".into(), "–".into(), "–".into()],
    }
}

impl Report {
    /// The points of the requirements that pass, and of all of them.
    pub fn points(&self) -> (u32, u32) {
        let total = self
            .requirements
            .iter()
            .map(|r| r.requirement.points())
            .sum();
        let passed = self
            .requirements
            .iter()
            .filter(|r| r.verdict == Verdict::Pass)
            .map(|r| r.requirement.points())
            .sum();
        (passed, total)
    }

    fn program_lines(&self) -> Vec<String> {
        self.programs
            .iter()
            .map(|p| match &p.outcome {
                Ok(missing) if missing.is_empty() => format!("{}: built", p.program.label()),
                Ok(missing) => format!(
                    "{}: built; the host cannot find {}",
                    p.program.label(),
                    missing.join(", ")
                ),
                Err(e) => format!("{}: does not build: {}", p.program.label(), e.summary),
            })
            .collect()
    }

    /// The table: one line per requirement with its points, verdict,
    /// error figures (8-bit steps against the reference, in its worst
    /// state) and what differs.
    pub fn table(&self) -> String {
        let mut out = format!("Course shaders: {}\n", self.dir);
        for line in self.program_lines() {
            let _ = writeln!(out, "  {line}");
        }
        let _ = writeln!(
            out,
            "\n{:<4} {:<27} {:>3}  {:<15} {:>5} {:>5} {:>4} {:>6}  What differs",
            "Req", "", "Pts", "Verdict", "Mean", "p99", "Max", "Beyond"
        );
        for r in &self.requirements {
            let [mean, p99, max, beyond] = figures(&r.figures);
            let _ = writeln!(
                out,
                "{:<4} {:<27} {:>3}  {:<15} {:>5} {:>5} {:>4} {:>6}  {}",
                r.requirement.label(),
                r.requirement.title(),
                r.requirement.points(),
                r.verdict.label(),
                mean,
                p99,
                max,
                beyond,
                r.sentence.lines().next().unwrap_or_default()
            );
        }
        let (passed, total) = self.points();
        let n = self
            .requirements
            .iter()
            .filter(|r| r.verdict == Verdict::Pass)
            .count();
        let _ = writeln!(
            out,
            "\n{n} of {} requirements pass ({passed} of {total} points). Errors in 8-bit steps \
             against the reference (with the accepted variants that matched, and the mistakes \
             found in other requirements) in each requirement's worst state; beyond: pixels more \
             than 3 steps off.",
            self.requirements.len()
        );
        out
    }

    /// Writes `index.html` and the pictures into `dir`.
    pub fn write_html(&self, dir: &Path) -> Result<(), PictureError> {
        let io = |e: std::io::Error| PictureError::Write {
            path: dir.to_path_buf(),
            source: image::ImageError::IoError(e),
        };
        std::fs::create_dir_all(dir).map_err(io)?;
        for s in &self.states {
            write_state_pictures(dir, s)?;
        }
        std::fs::write(dir.join("index.html"), self.html()).map_err(io)
    }

    fn html(&self) -> String {
        let mut h = String::from(HEAD);
        let (passed, total) = self.points();
        let _ = write!(
            h,
            "<h1>TP3 shaders: {}</h1>\n<p class=\"summary\">{} of {} requirements pass, {passed} of \
             {total} points.</p>\n<ul class=\"programs\">",
            escape(&self.dir),
            self.requirements
                .iter()
                .filter(|r| r.verdict == Verdict::Pass)
                .count(),
            self.requirements.len(),
        );
        for line in self.program_lines() {
            let _ = write!(h, "<li>{}</li>", escape(&line));
        }
        h.push_str(
            "</ul>\n<table class=\"grades\"><tr><th>Req.</th><th></th><th>Pts</th>\
             <th>Verdict</th><th>Mean</th><th>p99</th><th>Max</th><th>Beyond</th>\
             <th>What differs</th></tr>\n",
        );
        for r in &self.requirements {
            let [mean, p99, max, beyond] = figures(&r.figures);
            let _ = writeln!(
                h,
                "<tr><td><a href=\"#{id}\">{id}</a></td><td>{title}</td><td>{pts}</td>\
                 <td class=\"{class}\">{verdict}</td><td>{mean}</td><td>{p99}</td><td>{max}</td>\
                 <td>{beyond}</td><td>{sentence}</td></tr>",
                id = r.requirement.label(),
                title = r.requirement.title(),
                pts = r.requirement.points(),
                class = r.verdict.label().replace(' ', "-"),
                verdict = r.verdict.label(),
                sentence = escape(&r.sentence),
            );
        }
        h.push_str(
            "</table>\n<p class=\"note\">Errors in 8-bit steps against the reference (with the \
             accepted variants that matched, and the mistakes found in other requirements) in \
             each requirement's worst state; beyond: pixels more than 3 steps off. Pictures: expected \
             (the CPU reference of the spec's formulas), actual (the shaders), difference ×10, and \
             the closest variant when it is not the reference.</p>\n",
        );
        for r in &self.requirements {
            requirement_section(&mut h, r, &self.states);
        }
        h.push_str("</body></html>\n");
        h
    }
}

fn write_state_pictures(dir: &Path, s: &StateResult) -> Result<(), PictureError> {
    let (Some(actual), Some(d)) = (&s.actual, &s.diagnosis) else {
        return Ok(());
    };
    write_pngs(
        dir,
        s.spec.name,
        actual,
        &Expected::all(&d.reference_picture),
    )?;
    if !d.closest.departures().is_empty() {
        d.closest_picture
            .save(&dir.join(format!("{}-closest.png", s.spec.name)))?;
    }
    Ok(())
}

fn requirement_section(h: &mut String, r: &RequirementResult, states: &[StateResult]) {
    let req: Requirement = r.requirement;
    let _ = writeln!(
        h,
        "<section id=\"{id}\"><h2>{id} — {title} <span class=\"{class}\">{verdict}</span></h2>\
         <p>{sentence}</p>",
        id = req.label(),
        title = req.title(),
        class = r.verdict.label().replace(' ', "-"),
        verdict = r.verdict.label(),
        sentence = escape(&r.sentence),
    );
    for s in states.iter().filter(|s| s.spec.graded.contains(&req)) {
        let _ = write!(
            h,
            "<div class=\"state\"><h3>{}</h3>",
            escape(&s.spec.describe())
        );
        if let Some(e) = &s.error {
            let _ = writeln!(h, "<pre>{}</pre></div>", escape(&e.message));
            continue;
        }
        let Some(d) = &s.diagnosis else {
            h.push_str("</div>\n");
            continue;
        };
        let [mean, p99, max, beyond] = figures(&Some(d.reference));
        let _ = write!(
            h,
            "<p>against the reference: mean {mean}, p99 {p99}, max {max}, beyond {beyond}</p>"
        );
        let departures = d.closest.departures();
        if !departures.is_empty() {
            let said: Vec<String> = departures
                .iter()
                .map(|(k, v, _)| k.sentence(*v, &s.spec))
                .collect();
            let [mean, ..] = figures(&Some(d.closest_comparison));
            let _ = write!(
                h,
                "<p>closest variant (mean {mean}): {}</p>",
                escape(&said.join("; "))
            );
        }
        h.push_str("<div class=\"pictures\">");
        let mut pictures = vec![
            ("expected", "expected"),
            ("actual", "actual"),
            ("diff", "difference ×10"),
        ];
        if !departures.is_empty() {
            pictures.push(("closest", "closest variant"));
        }
        for (suffix, caption) in pictures {
            let _ = write!(
                h,
                "<figure><img src=\"{}-{suffix}.png\" alt=\"{caption}\"><figcaption>{caption}\
                 </figcaption></figure>",
                s.spec.name
            );
        }
        h.push_str("</div></div>\n");
    }
    h.push_str("</section>\n");
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

const HEAD: &str = "<!DOCTYPE html>
<html lang=\"en\"><head><meta charset=\"utf-8\"><title>TP3 shaders</title>
<style>
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 70em; }
table.grades { border-collapse: collapse; }
table.grades td, table.grades th { border-bottom: 1px solid #ddd; padding: 0.25em 0.6em; text-align: left; }
.pass { color: #1a7f37; font-weight: bold; }
.partial { color: #9a6700; font-weight: bold; }
.fail { color: #cf222e; font-weight: bold; }
.not-implemented { color: #6e7781; font-weight: bold; }
.state { margin: 0.8em 0 1.2em 0; }
.pictures { display: flex; gap: 0.6em; flex-wrap: wrap; }
figure { margin: 0; text-align: center; font-size: 0.85em; }
figure img { width: 240px; image-rendering: pixelated; }
pre { background: #f6f8fa; padding: 0.6em; white-space: pre-wrap; }
.note { font-size: 0.9em; color: #555; }
</style></head><body>
";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn html_is_escaped() {
        assert_eq!(escape("a < b & \"c\""), "a &lt; b &amp; &quot;c&quot;");
    }
}
