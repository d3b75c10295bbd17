//! The grader's output: the table printed on the terminal, and the HTML
//! report — the same table, then for each requirement what each of its
//! states showed, with the student's picture, the expected one and their
//! difference (and the picture of the closest mistake, when one was
//! tried). Each line gives the sentence first, then the points, then the
//! error with the bound it is held to.

use std::fmt::Write as _;
use std::path::Path;

use super::plan::Requirement;
use super::verdict::POINTS_RULE;
use super::{Report, RequirementResult, Verdict};
use crate::picture::{DIFF_GAIN, Picture, PictureError};

fn points(v: f64) -> String {
    if v.fract() == 0.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

impl Report {
    fn program_lines(&self) -> Vec<String> {
        self.programs
            .iter()
            .map(|p| match &p.outcome {
                Ok(n) if n.missing.is_empty() && n.interface.is_empty() => {
                    format!("{}: built", p.program.label())
                }
                Ok(n) => {
                    let mut parts = Vec::new();
                    if !n.missing.is_empty() {
                        parts.push(format!("the host cannot find {}", n.missing.join(", ")));
                    }
                    parts.extend(n.interface.iter().cloned());
                    format!("{}: built; {}", p.program.label(), parts.join("; "))
                }
                Err(e) => format!("{}: does not build: {}", p.program.label(), e.summary),
            })
            .collect()
    }

    /// The table: for each requirement its verdict, points and what
    /// differs, then its error in its worst state with the bound.
    pub fn table(&self) -> String {
        let mut out = format!("Course shaders: {}\n", self.dir);
        for line in self.program_lines() {
            let _ = writeln!(out, "  {line}");
        }
        for note in &self.notes {
            let _ = writeln!(out, "  note: {note}");
        }
        out.push('\n');
        for r in &self.requirements {
            let _ = writeln!(
                out,
                "{:<4} {:<27} {:>3} / {:<2} {:<16} {}",
                r.requirement.label(),
                r.requirement.title(),
                points(r.points),
                r.requirement.points(),
                r.verdict.label(),
                r.sentence
            );
            if let Some(f) = &r.figure {
                let _ = writeln!(out, "{:<33} error: {}", "", f.text);
            }
        }
        let (earned, total) = self.points();
        let n = self
            .requirements
            .iter()
            .filter(|r| r.verdict == Verdict::Pass)
            .count();
        let _ = writeln!(
            out,
            "\n{n} of {} requirements pass: {} of {total} points ({POINTS_RULE}). Errors in 8-bit \
             steps, in each requirement's worst state.",
            self.requirements.len(),
            points(earned),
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
        for r in &self.requirements {
            for s in &r.states {
                for (label, picture) in &s.pictures {
                    picture.save(&dir.join(file_name(r, &s.name, label)))?;
                }
                if let Some(diff) = difference(&s.pictures) {
                    diff.save(&dir.join(file_name(r, &s.name, "difference")))?;
                }
            }
        }
        std::fs::write(dir.join("index.html"), self.html()).map_err(io)
    }

    fn html(&self) -> String {
        let mut h = String::from(HEAD);
        let (earned, total) = self.points();
        let _ = write!(
            h,
            "<h1>TP3 shaders: {}</h1>\n<p class=\"summary\">{} of {} requirements pass: {} of \
             {total} points ({POINTS_RULE}).</p>\n<ul class=\"programs\">",
            escape(&self.dir),
            self.requirements
                .iter()
                .filter(|r| r.verdict == Verdict::Pass)
                .count(),
            self.requirements.len(),
            points(earned),
        );
        for line in self.program_lines() {
            let _ = write!(h, "<li>{}</li>", escape(&line));
        }
        for note in &self.notes {
            let _ = write!(h, "<li>note: {}</li>", escape(note));
        }
        h.push_str(
            "</ul>\n<table class=\"grades\"><tr><th>Req.</th><th></th><th>Verdict</th>\
             <th>What differs</th><th>Points</th><th>Error (bound)</th></tr>\n",
        );
        for r in &self.requirements {
            let _ = writeln!(
                h,
                "<tr><td><a href=\"#{id}\">{id}</a></td><td>{title}</td>\
                 <td class=\"{class}\">{verdict}</td><td>{sentence}</td><td>{earned} / {pts}</td>\
                 <td>{figure}</td></tr>",
                id = r.requirement.label(),
                title = r.requirement.title(),
                class = r.verdict.label().replace(' ', "-"),
                verdict = r.verdict.label(),
                sentence = escape(&r.sentence),
                earned = points(r.points),
                pts = r.requirement.points(),
                figure = r.figure.as_ref().map_or("–".into(), |f| escape(&f.text)),
            );
        }
        h.push_str(
            "</table>\n<p class=\"note\">Errors in 8-bit steps, in each requirement's worst \
             state. Pictures: the student's, the expected one (from the CPU reference of the \
             spec's formulas, or from the student's own pictures with the feature applied as \
             the spec says), their difference ×10, and the closest known mistake when one was \
             tried.</p>\n",
        );
        for r in &self.requirements {
            requirement_section(&mut h, r);
        }
        h.push_str("</body></html>\n");
        h
    }
}

fn file_name(r: &RequirementResult, state: &str, label: &str) -> String {
    let safe: String = state
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("{}-{safe}-{label}.png", r.requirement.label())
}

/// The difference ×10 of the student's and the expected pictures.
fn difference(pictures: &[(String, Picture)]) -> Option<Picture> {
    let find = |l: &str| pictures.iter().find(|(x, _)| x == l).map(|(_, p)| p);
    let (a, e) = (find("student")?, find("expected")?);
    let rgb = a
        .rgb()
        .iter()
        .zip(e.rgb())
        .map(|(a, e)| std::array::from_fn(|c| ((a[c] - e[c]).abs() * DIFF_GAIN).min(1.0)))
        .collect();
    Picture::new(a.width(), a.height(), rgb).ok()
}

/// How a requirement's states are drawn and compared, for the report's
/// reader.
fn how(r: Requirement) -> &'static str {
    use Requirement::*;
    match r {
        E1 | E2 => {
            "drawn with every specular colour at zero: the lighting's own part, against the CPU \
             reference"
        }
        E3 => {
            "the specular term alone (everything else at zero), with each model, against the CPU \
             reference"
        }
        E7 => {
            "with the colour texture, against the student's own picture without it times the \
             texel, where both keep the fragment and the lighting is not saturated"
        }
        E8 => {
            "at tempsGlissement 37/128, against the student's own pictures at 0 of the texture \
             shifted on the CPU by as much (still: the picture at 0)"
        }
        E9 => {
            "which fragments the depth buffer says the student discarded (discarded: grey where \
             the student and the rule agree, red where only the student discards, blue where \
             only the rule does)"
        }
        E10 => {
            "the vertices its evaluation shader emits, captured and put back on the patch; \
             expected: the height colour on the student's own triangles; spec: the terrain the \
             spec gives"
        }
        E11 => {
            "without the specular term, the normal texture on (without: off), against the CPU \
             reference lit as the program's own pictures established"
        }
        E12 => {
            "with both textures, against the student's own picture with the normal texture alone \
             times the colour texel"
        }
        E13 => {
            "each light alone, without any ambient term, spots on, against the student's own \
             spots-off picture times the spot factor (the phong program) or the CPU reference \
             (a program lighting per vertex)"
        }
    }
}

fn requirement_section(h: &mut String, r: &RequirementResult) {
    let _ = writeln!(
        h,
        "<section id=\"{id}\"><h2>{id} — {title} <span class=\"{class}\">{verdict}</span> \
         ({earned} / {pts})</h2><p>{sentence}</p>",
        id = r.requirement.label(),
        title = r.requirement.title(),
        class = r.verdict.label().replace(' ', "-"),
        verdict = r.verdict.label(),
        earned = points(r.points),
        pts = r.requirement.points(),
        sentence = escape(&r.sentence),
    );
    let _ = writeln!(
        h,
        "<p class=\"note\">Each state: {}.</p>",
        how(r.requirement)
    );
    for s in &r.states {
        let _ = write!(
            h,
            "<div class=\"state\"><h3>{} <span class=\"{}\">{}</span></h3><p>{}</p>",
            escape(&s.spec.describe()),
            s.verdict.label().replace(' ', "-"),
            s.verdict.label(),
            escape(if s.sentence.is_empty() {
                "matches the reference"
            } else {
                &s.sentence
            }),
        );
        if let Some(f) = &s.figure {
            let _ = write!(h, "<p class=\"note\">error: {}</p>", escape(&f.text));
        }
        h.push_str("<div class=\"pictures\">");
        let mut labels: Vec<&str> = s.pictures.iter().map(|(l, _)| l.as_str()).collect();
        if difference(&s.pictures).is_some() {
            labels.insert(2.min(labels.len()), "difference");
        }
        for label in labels {
            let _ = write!(
                h,
                "<figure><img src=\"{}\" alt=\"{label}\"><figcaption>{label}</figcaption></figure>",
                file_name(r, &s.name, label)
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
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 75em; }
table.grades { border-collapse: collapse; }
table.grades td, table.grades th { border-bottom: 1px solid #ddd; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
.pass { color: #1a7f37; font-weight: bold; }
.partial { color: #9a6700; font-weight: bold; }
.fail { color: #cf222e; font-weight: bold; }
.not-implemented, .drew-nothing, .not-judged { color: #6e7781; font-weight: bold; }
.state { margin: 0.8em 0 1.2em 0; }
.pictures { display: flex; gap: 0.6em; flex-wrap: wrap; }
figure { margin: 0; text-align: center; font-size: 0.85em; }
figure img { width: 200px; image-rendering: pixelated; }
pre { background: #f6f8fa; padding: 0.6em; white-space: pre-wrap; }
.note { font-size: 0.9em; color: #555; }
</style></head><body>
";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn html_is_escaped_and_points_are_short() {
        assert_eq!(escape("a < b & \"c\""), "a &lt; b &amp; &quot;c&quot;");
        assert_eq!(points(2.5), "2.5");
        assert_eq!(points(3.0), "3");
    }
}
