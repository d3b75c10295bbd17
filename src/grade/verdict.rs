//! Verdicts: what one state says of one requirement (a [`StateFinding`]),
//! and how a requirement's states add up. A requirement can have parts
//! that are right or wrong on their own (Phong's highlight and Blinn's,
//! each spot style, each program): a part fails when any of its states
//! shows a mistake, and the requirement is partial when some parts pass
//! and others do not. A state another requirement's mistake hides is
//! left out ("not judged"), and said.

use super::faults::Kind;
use super::fit::{explains, match_limits, severity};
use super::plan::{Part, Requirement, StateSpec};
use crate::picture::{Comparison, Expected, Picture, STEP, compare};

/// How a requirement fares.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Verdict {
    /// Everything as the spec asks (or as it allows).
    Pass,
    /// Some parts right, others wrong.
    Partial,
    /// Wrong.
    Fail,
    /// Not there: the code is absent, a stub, or its switch changes
    /// nothing in the student's pictures.
    NotImplemented,
    /// The program drew no pixel.
    DrewNothing,
    /// Another requirement's mistake hides it: a teacher must look.
    NotJudged,
}

impl Verdict {
    /// As the table prints it.
    pub fn label(self) -> &'static str {
        match self {
            Self::Pass => "pass",
            Self::Partial => "partial",
            Self::Fail => "fail",
            Self::NotImplemented => "not implemented",
            Self::DrewNothing => "drew nothing",
            Self::NotJudged => "not judged",
        }
    }

    /// The share of a requirement's points it earns: all for a pass,
    /// half for a partial, none otherwise.
    pub fn share(self) -> f64 {
        match self {
            Self::Pass => 1.0,
            Self::Partial => 0.5,
            _ => 0.0,
        }
    }
}

/// The rule the points follow, as the reports state it.
pub const POINTS_RULE: &str =
    "a pass earns the requirement's points, a partial half of them, anything else none";

/// The mistakes that leave a requirement's feature not working at all:
/// a state that shows one fails. Any other mistake named is a detail of
/// a formula otherwise right (a normalisation, a term, a scale, a rule's
/// threshold), which a teacher takes points off for: a partial.
const GRAVE: &[&str] = &[
    "interpolation",
    "lights-in-world-space",
    "discard-with-alpha",
    "specular-models-swapped",
    "texel-replaces-colour",
    "texel-added",
    "slide-west",
    "slide-along-t",
    "discard-all",
    "discard-bright",
    "no-height",
    "isolines",
    "point-mode",
    "bump-ignored-with-colour",
    "spot-styles-swapped",
    "angle-as-radians",
    "spot-axis-not-negated",
    "spot-axis-in-world-space",
    "spot-axis-not-normalised",
    "direct3d-edges-swapped",
    "reflect-sign",
    "half-vector-l-minus-o",
];

/// The verdict a state earns for the mistakes named in it (their stable
/// codes): a fail when one leaves the feature not working, a partial
/// when each is a detail of a formula otherwise right.
pub(crate) fn for_mistakes(codes: &[&str]) -> Verdict {
    if codes.iter().any(|c| GRAVE.contains(c)) {
        Verdict::Fail
    } else {
        Verdict::Partial
    }
}

/// The verdict of a difference no known mistake explains: a partial when
/// it is small (under a fifth of the pixels, under 5 steps on average: the
/// feature is there, a detail differs), a fail otherwise.
pub(crate) fn for_difference(c: &Comparison) -> Verdict {
    if c.beyond_fraction() < 0.2 && c.error.mean * 255.0 < 5.0 {
        Verdict::Partial
    } else {
        Verdict::Fail
    }
}

/// An error, with the bound it is held to.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The error and its bound, in words.
    pub text: String,
    /// Whether it is within the bound.
    pub within: bool,
    /// How large it is, to pick a requirement's worst state.
    pub magnitude: f64,
}

impl Figure {
    /// A picture comparison held to the grader's match limits.
    pub fn pixels(c: &Comparison) -> Self {
        let limits = match_limits();
        Self {
            text: format!(
                "mean {:.2} steps (≤ {:.2}), {:.1} % of {} pixels beyond {:.0} steps (≤ {:.0} %)",
                c.error.mean * 255.0,
                limits.max_mean * 255.0,
                100.0 * c.beyond_fraction(),
                c.pixels,
                f64::from(limits.tolerance) * 255.0,
                100.0 * limits.max_beyond_fraction,
            ),
            within: explains(c),
            magnitude: c.error.mean * 255.0 + 100.0 * c.beyond_fraction(),
        }
    }

    /// A share of pixels or vertices, held to `limit`.
    pub fn share(what: &str, value: f64, limit: f64) -> Self {
        Self {
            text: format!("{:.1} % {what} (≤ {:.0} %)", 100.0 * value, 100.0 * limit),
            within: value <= limit,
            magnitude: 100.0 * value,
        }
    }
}

/// What one state says of one requirement.
#[derive(Clone, Debug)]
pub struct StateFinding {
    /// The state (a twin of a planned state keeps its settings).
    pub spec: StateSpec,
    /// The name its pictures are saved under.
    pub name: String,
    /// The requirement.
    pub requirement: Requirement,
    /// The verdict in this state.
    pub verdict: Verdict,
    /// What this state shows, in one sentence (empty when it matches).
    pub sentence: String,
    /// The accepted choices that matched.
    pub accepted: Vec<String>,
    /// The mistakes named, by their stable codes.
    pub mistakes: Vec<&'static str>,
    /// Each mistake named and what it means, said of the student's code.
    pub said: Vec<(&'static str, String)>,
    /// The error the verdict rests on, with its bound.
    pub figure: Option<Figure>,
    /// The requirement whose mistake hides this one, for "not judged".
    pub hidden_by: Option<Requirement>,
    /// The pictures to show: the student's, the expected one, and more.
    pub pictures: Vec<(String, Picture)>,
}

impl StateFinding {
    /// A finding of `requirement` in `spec`, passing, with nothing shown.
    pub fn new(spec: &StateSpec, name: &str, requirement: Requirement) -> Self {
        Self {
            spec: *spec,
            name: name.to_string(),
            requirement,
            verdict: Verdict::Pass,
            sentence: String::new(),
            accepted: Vec::new(),
            mistakes: Vec::new(),
            said: Vec::new(),
            figure: None,
            hidden_by: None,
            pictures: Vec::new(),
        }
    }

    /// The same with `verdict` and `sentence`.
    pub fn with(mut self, verdict: Verdict, sentence: impl Into<String>) -> Self {
        self.verdict = verdict;
        self.sentence = sentence.into();
        self
    }

    /// Names a mistake: its code, and what it means.
    pub fn name(&mut self, code: &'static str, sentence: impl Into<String>) {
        if !self.mistakes.contains(&code) {
            self.mistakes.push(code);
            self.said.push((code, sentence.into()));
        }
    }

    /// The part of its requirement it shows.
    pub fn part(&self) -> Part {
        self.spec.part(self.requirement)
    }
}

/// One guess at what the student's picture is, drawn from the student's
/// own other pictures or from the reference.
pub(crate) struct Hypothesis {
    /// Its stable code (`reference` for the spec's).
    pub code: &'static str,
    /// How it counts.
    pub kind: Kind,
    /// What it means, said of the student's picture.
    pub sentence: String,
    /// The picture it predicts where it predicts one.
    pub expected: Vec<Option<[f32; 3]>>,
}

/// A hypothesis measured against the student's picture.
pub(crate) struct Measured {
    /// Its index among those tried.
    pub index: usize,
    /// The comparison.
    pub comparison: Comparison,
}

/// What the hypotheses say: the least severe one that explains the
/// picture, or, when none does, the reference's comparison and the
/// closest other hypothesis.
pub(crate) struct Outcome {
    /// The hypotheses, as given.
    pub hypotheses: Vec<Hypothesis>,
    /// The reference's (the first hypothesis's) comparison.
    pub reference: Comparison,
    /// The one that explains the picture.
    pub explained: Option<Measured>,
    /// The closest one other than the reference, when none explains.
    pub closest: Option<Measured>,
}

/// Measures each hypothesis (the first is the reference) on `actual`.
pub(crate) fn weigh(actual: &Picture, hypotheses: Vec<Hypothesis>) -> Result<Outcome, String> {
    let mut measured = Vec::new();
    for (index, h) in hypotheses.iter().enumerate() {
        let expected = Expected::new(actual.width(), actual.height(), h.expected.clone())
            .map_err(|e| e.to_string())?;
        let comparison =
            compare(actual, &expected, match_limits().tolerance).map_err(|e| e.to_string())?;
        measured.push(Measured { index, comparison });
    }
    let reference = measured.first().map(|m| m.comparison).unwrap_or_default();
    let explained = measured
        .iter()
        .filter(|m| explains(&m.comparison))
        .min_by(|a, b| {
            severity(hypotheses[a.index].kind)
                .cmp(&severity(hypotheses[b.index].kind))
                .then(a.comparison.error.mean.total_cmp(&b.comparison.error.mean))
        })
        .map(|m| Measured {
            index: m.index,
            comparison: m.comparison,
        });
    let closest = if explained.is_some() {
        None
    } else {
        measured
            .iter()
            .filter(|m| m.index != 0)
            .min_by(|a, b| a.comparison.error.mean.total_cmp(&b.comparison.error.mean))
            .map(|m| Measured {
                index: m.index,
                comparison: m.comparison,
            })
    };
    Ok(Outcome {
        hypotheses,
        reference,
        explained,
        closest,
    })
}

/// Says where and how much `actual` differs from `expected`, in one
/// sentence: the share of pixels beyond the tolerance, their mean error,
/// and whether the student's picture is darker or brighter there.
pub(crate) fn describe(actual: &Picture, expected: &[Option<[f32; 3]>]) -> String {
    let tolerance = match_limits().tolerance;
    let (mut beyond, mut compared, mut signed, mut total) = (0usize, 0usize, 0.0f64, 0.0f64);
    for (a, e) in actual.rgb().iter().zip(expected) {
        let Some(e) = e else { continue };
        compared += 1;
        let d: Vec<f32> = (0..3).map(|c| a[c] - e[c]).collect();
        if d.iter().any(|x| x.abs() > tolerance) {
            beyond += 1;
            signed += d.iter().map(|x| f64::from(*x)).sum::<f64>() / 3.0;
            total += d.iter().map(|x| f64::from(x.abs())).sum::<f64>() / 3.0;
        }
    }
    if compared == 0 {
        return "nothing to compare".into();
    }
    if beyond == 0 {
        return "within 3 steps everywhere, but off by more than a step on average".into();
    }
    let mean = total / beyond as f64 * 255.0;
    let lean = signed / beyond as f64 * 255.0;
    let how = if lean < -0.5 * mean {
        "darker"
    } else if lean > 0.5 * mean {
        "brighter"
    } else {
        "darker in places and brighter in others"
    };
    format!(
        "differs from what the spec gives on {:.0} % of the pixels, by {mean:.0} steps on \
         average, the student's picture {how}",
        100.0 * beyond as f64 / compared as f64
    )
}

/// Whether `step` steps of difference separate two pictures on more than
/// a few pixels: a switch that changes this little changes nothing.
pub(crate) fn differ(a: &Picture, b: &Picture, mask: Option<&[bool]>) -> bool {
    let mut changed = 0usize;
    let mut compared = 0usize;
    for (i, (x, y)) in a.rgb().iter().zip(b.rgb()).enumerate() {
        if mask.is_some_and(|m| !m.get(i).copied().unwrap_or(false)) {
            continue;
        }
        compared += 1;
        if (0..3).any(|c| (x[c] - y[c]).abs() > 3.0 * STEP) {
            changed += 1;
        }
    }
    compared > 0 && changed as f64 > 0.005 * compared as f64 && changed >= 5
}

/// Whether a picture has no pixel but the background.
pub(crate) fn empty(p: &Picture) -> bool {
    p.rgb().iter().all(super::scene::is_background)
}

/// One requirement's verdict, sentence and mistakes from its states.
pub(crate) struct Summary {
    /// The verdict.
    pub verdict: Verdict,
    /// What differs, or the accepted choices that matched.
    pub sentence: String,
    /// The requirement whose mistake hides it, when not judged.
    pub hidden_by: Option<Requirement>,
}

fn unique(out: &mut Vec<String>, s: &str) {
    if !s.is_empty() && !out.iter().any(|x| x == s) {
        out.push(s.to_string());
    }
}

/// A part's verdict from its states: its worst mistake, as any state
/// shows it.
fn part_verdict(states: &[&StateFinding]) -> Verdict {
    let any = |v: Verdict| states.iter().any(|s| s.verdict == v);
    if any(Verdict::Fail) {
        Verdict::Fail
    } else if any(Verdict::Partial) {
        Verdict::Partial
    } else if any(Verdict::DrewNothing) {
        Verdict::DrewNothing
    } else if any(Verdict::NotImplemented) {
        Verdict::NotImplemented
    } else if states.iter().all(|s| s.verdict == Verdict::NotJudged) {
        Verdict::NotJudged
    } else {
        Verdict::Pass
    }
}

/// Adds up a requirement's states.
pub(crate) fn summarise(findings: &[&StateFinding]) -> Summary {
    let mut parts: Vec<Part> = Vec::new();
    for f in findings {
        if !parts.contains(&f.part()) {
            parts.push(f.part());
        }
    }
    let mut judged = Vec::new();
    let mut hidden = Vec::new();
    for &p in &parts {
        let states: Vec<&StateFinding> =
            findings.iter().copied().filter(|f| f.part() == p).collect();
        let v = part_verdict(&states);
        if v == Verdict::NotJudged {
            hidden.push((p, states));
        } else {
            judged.push((p, v, states));
        }
    }
    let hidden_by = findings.iter().find_map(|f| f.hidden_by);
    if judged.is_empty() {
        let mut sentences = Vec::new();
        for (_, states) in &hidden {
            for s in states {
                unique(&mut sentences, &s.sentence);
            }
        }
        return Summary {
            verdict: Verdict::NotJudged,
            sentence: sentences.join("; "),
            hidden_by,
        };
    }
    let all = |v: Verdict| judged.iter().all(|(_, x, _)| *x == v);
    let any = |v: Verdict| judged.iter().any(|(_, x, _)| *x == v);
    let verdict = if all(Verdict::Pass) {
        Verdict::Pass
    } else if any(Verdict::Pass) || any(Verdict::Partial) {
        Verdict::Partial
    } else if any(Verdict::Fail) {
        Verdict::Fail
    } else if all(Verdict::DrewNothing) {
        Verdict::DrewNothing
    } else {
        Verdict::NotImplemented
    };
    let named = judged.len() > 1;
    // What each part that does not pass says, its states' sentences split
    // into their clauses, each said once; parts that say the same are
    // named together.
    let mut said_by: Vec<(String, Vec<Part>)> = Vec::new();
    for (p, v, states) in &judged {
        if *v == Verdict::Pass {
            continue;
        }
        let mut said = Vec::new();
        for s in states {
            let counts = !matches!(s.verdict, Verdict::Pass | Verdict::NotJudged);
            if counts {
                for clause in s.sentence.split("; ") {
                    unique(&mut said, clause);
                }
            }
        }
        if said.is_empty() {
            continue;
        }
        let text = said.join("; ");
        match said_by.iter_mut().find(|(t, _)| *t == text) {
            Some((_, parts)) => parts.push(*p),
            None => said_by.push((text, vec![*p])),
        }
    }
    // Parts that all say the same need no naming.
    let everywhere = said_by.len() == 1 && said_by[0].1.len() == judged.len();
    let mut sentences = Vec::new();
    for (text, parts) in said_by {
        if named && !everywhere {
            unique(
                &mut sentences,
                &format!("{}: {text}", Part::describe_all(&parts)),
            );
        } else {
            unique(&mut sentences, &text);
        }
    }
    let mut accepted = Vec::new();
    for f in findings {
        if f.verdict == Verdict::Pass {
            for a in &f.accepted {
                unique(&mut accepted, a);
            }
        }
    }
    let mut sentence = if sentences.is_empty() {
        "matches the reference".to_string()
    } else {
        sentences.join("; ")
    };
    if !accepted.is_empty() {
        if verdict == Verdict::Pass {
            sentence = format!("matches the reference: {}", accepted.join("; "));
        } else {
            sentence = format!("{sentence}; accepted: {}", accepted.join("; "));
        }
    }
    for (p, states) in &hidden {
        let why = states
            .iter()
            .map(|s| s.sentence.as_str())
            .find(|s| !s.is_empty());
        let what = if p.describe().is_empty() {
            "some states".to_string()
        } else {
            p.describe()
        };
        sentence = format!(
            "{sentence} ({what} not judged: {})",
            why.unwrap_or("hidden")
        );
    }
    Summary {
        verdict,
        sentence,
        hidden_by: None,
    }
}

/// A finding's figure from a hypothesis outcome: the explaining one's
/// comparison, else the reference's.
pub(crate) fn figure_of(o: &Outcome) -> Figure {
    Figure::pixels(o.explained.as_ref().map_or(&o.reference, |m| &m.comparison))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grade::plan::STATES;
    use lueur_core::settings::{Illumination, Specular};

    fn finding(name: &str, r: Requirement, v: Verdict, s: &str) -> StateFinding {
        let spec = crate::grade::plan::state(name).unwrap();
        StateFinding::new(spec, name, r).with(v, s)
    }

    #[test]
    fn a_part_wrong_and_a_part_right_is_partial() {
        let a = finding("phong-sphere", Requirement::E3, Verdict::Pass, "");
        let b = finding(
            "phong-torus-blinn",
            Requirement::E3,
            Verdict::Fail,
            "half vector",
        );
        let s = summarise(&[&a, &b]);
        assert_eq!(s.verdict, Verdict::Partial);
        assert!(
            s.sentence
                .contains("Blinn's highlight in the phong program: half vector")
        );
        assert_eq!(
            b.part(),
            Part::Highlight(Illumination::Phong, Specular::Blinn)
        );
    }

    #[test]
    fn a_grave_mistake_shown_in_one_state_of_a_part_fails_the_part() {
        let a = finding("terrain-8", Requirement::E10, Verdict::Pass, "");
        let b = finding(
            "terrain-3-12",
            Requirement::E10,
            Verdict::Fail,
            "levels swapped",
        );
        let s = summarise(&[&a, &b]);
        assert_eq!(s.verdict, Verdict::Fail);
        assert_eq!(s.sentence, "levels swapped");
    }

    #[test]
    fn a_hidden_state_is_left_out_and_said() {
        let a = finding("spots-opengl-torus", Requirement::E13, Verdict::Pass, "");
        let mut b = finding(
            "spots-opengl-gouraud-teapot",
            Requirement::E13,
            Verdict::NotJudged,
            "hidden by the mistake in E2",
        );
        b.hidden_by = Some(Requirement::E2);
        let s = summarise(&[&a, &b]);
        assert_eq!(s.verdict, Verdict::Pass);
        assert!(
            s.sentence
                .contains("not judged: hidden by the mistake in E2"),
            "{}",
            s.sentence
        );
        let only = summarise(&[&b]);
        assert_eq!(only.verdict, Verdict::NotJudged);
        assert_eq!(only.hidden_by, Some(Requirement::E2));
    }

    #[test]
    fn not_implemented_everywhere_is_not_implemented() {
        let names: Vec<&str> = STATES
            .iter()
            .filter(|s| s.graded.contains(&Requirement::E9))
            .map(|s| s.name)
            .collect();
        let f: Vec<StateFinding> = names
            .iter()
            .map(|n| finding(n, Requirement::E9, Verdict::NotImplemented, "no discard"))
            .collect();
        let refs: Vec<&StateFinding> = f.iter().collect();
        let s = summarise(&refs);
        assert_eq!(s.verdict, Verdict::NotImplemented);
        assert_eq!(Verdict::Partial.share(), 0.5);
    }
}
