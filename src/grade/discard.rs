//! E9: which fragments the student's shader discards, read from its depth
//! buffer (a discarded front fragment leaves the depth of what lies
//! behind it, or of nothing), against the texels the spec's rule
//! `length(rgb) < 0.5` discards, and against the other rules students
//! write. The lighting plays no part: only which pixels are gone.

use super::faults::Kind;
use super::plan::{Requirement, STATES};
use super::scene::{Camera, Shot};
use super::textured::{length, texels};
use super::verdict::{Figure, StateFinding, Verdict, empty, for_mistakes};
use crate::picture::Picture;

/// Pixels discarded otherwise than a rule, at most: silhouette pixels
/// the probe and the student's draw cover differently.
const MISMATCH: f64 = 0.02;

/// Values within this of a rule's threshold are left out: 8-bit
/// filtering can put them on either side.
const MARGIN: f32 = 0.02;

/// A rule a student may discard by: its code, kind, sentence, the value
/// it tests and the threshold below which it discards (`None`: it
/// discards nothing, or everything).
struct Rule {
    code: &'static str,
    kind: Kind,
    sentence: &'static str,
    test: Test,
}

/// What a rule tests of a texel: `(value, threshold, below)`, discarding
/// when `value < threshold` if `below`, when `value >= threshold`
/// otherwise.
type Test = fn(&[f32; 4]) -> Option<(f32, f32, bool)>;

const RULES: &[Rule] = &[
    Rule {
        code: "reference",
        kind: Kind::Reference,
        sentence: "texels with length(rgb) < 0.5 are discarded",
        test: |t| Some((length(t), 0.5, true)),
    },
    Rule {
        code: "no-discard",
        kind: Kind::Missing,
        sentence: "dark texels are not discarded",
        test: |_| Some((1.0, 0.0, true)),
    },
    Rule {
        code: "discard-all",
        kind: Kind::Mistake,
        sentence: "every fragment is discarded, dark or not",
        test: |_| Some((0.0, 1.0, true)),
    },
    Rule {
        code: "discard-bright",
        kind: Kind::Mistake,
        sentence: "bright texels are discarded instead of dark ones",
        test: |t| Some((length(t), 0.5, false)),
    },
    Rule {
        code: "discard-by-mean",
        kind: Kind::Mistake,
        sentence: "texels are discarded by the mean of r, g and b, not by length(rgb) < 0.5",
        test: |t| Some(((t[0] + t[1] + t[2]) / 3.0, 0.5, true)),
    },
    Rule {
        code: "discard-by-squared-length",
        kind: Kind::Mistake,
        sentence: "texels are discarded by dot(rgb, rgb) < 0.5 (the squared length), not by \
                   length(rgb) < 0.5",
        test: |t| Some((length(t) * length(t), 0.5, true)),
    },
    Rule {
        code: "discard-by-luminance",
        kind: Kind::Mistake,
        sentence: "texels are discarded by their luminance, not by length(rgb) < 0.5",
        test: |t| Some((0.299 * t[0] + 0.587 * t[1] + 0.114 * t[2], 0.5, true)),
    },
    Rule {
        code: "discard-by-brightest",
        kind: Kind::Mistake,
        sentence: "texels are discarded by their brightest channel, not by length(rgb) < 0.5",
        test: |t| Some((t[0].max(t[1]).max(t[2]), 0.5, true)),
    },
    Rule {
        code: "discard-by-red",
        kind: Kind::Mistake,
        sentence: "texels are discarded by their red channel alone, not by length(rgb) < 0.5",
        test: |t| Some((t[0], 0.5, true)),
    },
];

/// How one rule fares: the share of the pixels it is sure of that the
/// student discards otherwise, and what it discards.
struct Tally {
    mismatch: f64,
    discards: Vec<bool>,
}

fn tally(rule: &Rule, texel: &[Option<[f32; 4]>], student: &[bool]) -> Tally {
    let (mut sure, mut wrong) = (0usize, 0usize);
    let mut discards = vec![false; texel.len()];
    for (i, t) in texel.iter().enumerate() {
        let Some(t) = t else { continue };
        let Some((value, threshold, below)) = (rule.test)(t) else {
            continue;
        };
        let d = if below {
            value < threshold
        } else {
            value >= threshold
        };
        discards[i] = d;
        if (value - threshold).abs() < MARGIN {
            continue;
        }
        sure += 1;
        if d != student[i] {
            wrong += 1;
        }
    }
    Tally {
        mismatch: if sure == 0 {
            1.0
        } else {
            wrong as f64 / sure as f64
        },
        discards,
    }
}

/// A picture of which pixels were discarded: grey where the student and
/// the spec agree (dark: discarded), red where only the student
/// discards, blue where only the spec does.
fn discard_picture(
    size: u32,
    covered: &[bool],
    student: &[bool],
    spec: &[bool],
) -> Option<Picture> {
    let rgb = (0..covered.len())
        .map(|i| match (covered[i], student[i], spec[i]) {
            (false, _, _) => [0.2, 0.2, 0.2],
            (true, true, true) => [0.1, 0.1, 0.1],
            (true, false, false) => [0.7, 0.7, 0.7],
            (true, true, false) => [0.9, 0.1, 0.1],
            (true, false, true) => [0.1, 0.3, 0.9],
        })
        .collect();
    Picture::new(size, size, rgb).ok()
}

/// Judges E9 in its states.
pub(crate) fn judge_discard(camera: &mut Camera<'_>) -> Result<Vec<StateFinding>, String> {
    let mut findings = Vec::new();
    for spec in STATES
        .iter()
        .filter(|s| s.graded.contains(&Requirement::E9))
    {
        let mut f = StateFinding::new(spec, spec.name, Requirement::E9);
        let with = camera.shoot(spec, &Shot::AS_IS)?;
        let without = camera.shoot(
            spec,
            &Shot {
                no_color: true,
                ..Shot::AS_IS
            },
        )?;
        if empty(&without.actual) {
            let program = spec.program().label();
            findings.push(f.with(
                Verdict::DrewNothing,
                format!("the {program} program drew no pixel"),
            ));
            continue;
        }
        let scene = camera.model_scene(spec, &with.frame)?;
        let covered = scene.covered();
        let Some(texture) = camera.color_map(spec) else {
            findings.push(f.with(Verdict::NotJudged, "the colour texture could not be read"));
            continue;
        };
        let texel = texels(&scene, texture, 0.0);
        let kept = scene.kept(&with.depth);
        let known: Vec<Option<[f32; 4]>> =
            (0..texel.len()).map(|i| kept[i].and(texel[i])).collect();
        let student: Vec<bool> = kept.iter().map(|k| *k == Some(false)).collect();
        let tallies: Vec<Tally> = RULES.iter().map(|r| tally(r, &known, &student)).collect();
        let size = camera.size;
        f.pictures.push(("student".into(), with.actual.clone()));
        let explaining = RULES
            .iter()
            .zip(&tallies)
            .enumerate()
            .filter(|(_, (_, t))| t.mismatch <= MISMATCH)
            .min_by(|a, b| {
                super::fit::severity(a.1.0.kind)
                    .cmp(&super::fit::severity(b.1.0.kind))
                    .then(a.1.1.mismatch.total_cmp(&b.1.1.mismatch))
            })
            .map(|(i, _)| i);
        let shown = explaining.unwrap_or(0);
        if let Some(p) = discard_picture(size, &covered, &student, &tallies[shown].discards) {
            f.pictures.push(("discarded".into(), p));
        }
        let what = "of the pixels discarded otherwise than the rule";
        f.figure = Some(Figure::share(what, tallies[shown].mismatch, MISMATCH));
        // Nothing discarded may be a test on the whole texel, alpha
        // included, which the TP's opaque textures never pass: the same
        // texture with its alpha at 0 tells it from no test at all.
        let explaining = match explaining {
            Some(i) if RULES[i].code == "no-discard" => {
                let clear = camera.shoot(
                    spec,
                    &Shot {
                        transparent: true,
                        ..Shot::AS_IS
                    },
                )?;
                let kept = scene.kept(&clear.depth);
                let student: Vec<bool> = kept.iter().map(|k| *k == Some(false)).collect();
                let known: Vec<Option<[f32; 4]>> =
                    (0..texel.len()).map(|j| kept[j].and(texel[j])).collect();
                if tally(&RULES[0], &known, &student).mismatch <= MISMATCH {
                    f.verdict = Verdict::Fail;
                    f.sentence = "texels are discarded by the length of the whole texel, alpha \
                                  included (length(texel) rather than length(texel.rgb)): the \
                                  TP's opaque textures lose none"
                        .to_string();
                    let said = f.sentence.clone();
                    f.name("discard-with-alpha", said);
                    findings.push(f);
                    continue;
                }
                Some(i)
            }
            other => other,
        };
        match explaining {
            Some(i) => match RULES[i].kind {
                Kind::Reference | Kind::Accepted => {}
                Kind::Mistake => {
                    f.verdict = for_mistakes(&[RULES[i].code]);
                    f.sentence = RULES[i].sentence.to_string();
                    f.name(RULES[i].code, RULES[i].sentence);
                }
                Kind::Missing => {
                    f.verdict = Verdict::NotImplemented;
                    f.sentence = RULES[i].sentence.to_string();
                    f.name(RULES[i].code, RULES[i].sentence);
                }
            },
            None => {
                let (mut dark, mut dark_kept, mut bright, mut bright_gone) = (0, 0, 0, 0);
                for (i, t) in known.iter().enumerate() {
                    let Some(t) = t else { continue };
                    let l = length(t);
                    if (l - 0.5).abs() < MARGIN {
                        continue;
                    }
                    if l < 0.5 {
                        dark += 1;
                        dark_kept += usize::from(!student[i]);
                    } else {
                        bright += 1;
                        bright_gone += usize::from(student[i]);
                    }
                }
                let pct = |a: usize, b: usize| 100.0 * a as f64 / b.max(1) as f64;
                // Most texels right: the rule is there, its threshold off.
                f.verdict = if tallies[0].mismatch < 0.2 {
                    Verdict::Partial
                } else {
                    Verdict::Fail
                };
                f.sentence = format!(
                    "{:.0} % of the dark texels are kept and {:.0} % of the bright ones \
                     discarded (the rule is length(rgb) < 0.5)",
                    pct(dark_kept, dark),
                    pct(bright_gone, bright)
                );
                let closest = tallies
                    .iter()
                    .enumerate()
                    .skip(1)
                    .min_by(|a, b| a.1.mismatch.total_cmp(&b.1.mismatch));
                if let Some((i, t)) = closest {
                    f.sentence = format!(
                        "{}; the closest known rule: {} ({:.0} % of the pixels otherwise)",
                        f.sentence,
                        RULES[i].sentence,
                        100.0 * t.mismatch
                    );
                }
            }
        }
        findings.push(f);
    }
    Ok(findings)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rules_tell_dark_and_bright_texels_as_they_say() {
        let land = [0.4, 0.35, 0.2, 1.0];
        let rule = |code: &str| RULES.iter().find(|r| r.code == code).unwrap();
        let discards = |code: &str, t: &[f32; 4]| {
            let (v, th, below) = (rule(code).test)(t).unwrap();
            if below { v < th } else { v >= th }
        };
        assert!(!discards("reference", &land), "length 0.57 is kept");
        assert!(discards("discard-by-mean", &land), "mean 0.32 is discarded");
        assert!(discards("discard-bright", &land));
        assert!(!discards("no-discard", &[0.0; 4]));
        assert!(discards("discard-all", &[1.0; 4]));
        let codes: Vec<&str> = RULES.iter().map(|r| r.code).collect();
        let mut unique = codes.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), codes.len());
    }
}
