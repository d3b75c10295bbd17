//! Which variant of the reference a student's picture is, and what that
//! says of each requirement a state grades.
//!
//! The search starts from the reference; each round tries every choice of
//! every knob that can show in the state, and keeps the one that brings
//! the picture closest, if it is clearly closer (a tenth less mean
//! error); it stops once the picture is explained, so a picture that
//! matches the reference is not searched at all, and two mistakes in
//! different parts take two rounds. A last pass drops each choice the
//! picture does not clearly need.

use super::faults::{Kind, Knob, Variant};
use super::plan::{Requirement, StateSpec};
use super::scene::background;
use crate::picture::{Comparison, Expected, Limits, Picture, STEP, compare};

/// What "the same picture" means between a student's shaders and the
/// reference: driver and float-order differences stay within 3 steps,
/// and pixels on an edge or a highlight's steepest slope may go beyond.
pub fn match_limits() -> Limits {
    Limits {
        // Two steps of rounding in pow and the 8-bit output, one of
        // llvmpipe's 8-bit texture filtering.
        tolerance: 3.0 * STEP,
        // Silhouette pixels, and fragments on N·L = 0 or a cone's edge.
        max_beyond_fraction: 0.02,
        // A systematic shift of a step everywhere is a different formula.
        max_mean: f64::from(STEP),
        ..Limits::default()
    }
}

/// Rounds of knob turning: mistakes found in one state at most.
const ROUNDS: usize = 4;

/// How much less mean error a knob's choice must give to be kept.
const GAIN: f64 = 0.9;

/// Choices within this factor of the best one's mean error are as good.
const TIE: f64 = 1.05;

/// How bad a choice is to be told, least first.
fn severity(kind: Kind) -> u8 {
    match kind {
        Kind::Reference => 0,
        Kind::Accepted => 1,
        Kind::Mistake => 2,
        Kind::Missing => 3,
    }
}

/// The picture a variant draws, and the pixels its subject covers.
pub(crate) type Drawn = (Vec<[f32; 3]>, Vec<bool>);

/// What the student's picture was compared with.
#[derive(Clone, Debug)]
pub struct Diagnosis {
    /// Against the reference.
    pub reference: Comparison,
    /// The reference picture.
    pub reference_picture: Picture,
    /// The variant nearest the student's picture.
    pub closest: Variant,
    /// Against that variant.
    pub closest_comparison: Comparison,
    /// That variant's picture.
    pub closest_picture: Picture,
}

/// A variant's picture, and its comparison with `actual` where either
/// has something: the background alone would dilute every figure.
pub(crate) fn measure(
    actual: &Picture,
    draw: &mut dyn FnMut(&Variant) -> Result<Drawn, String>,
    v: &Variant,
) -> Result<(Comparison, Picture), String> {
    let (rgb, covered) = draw(v)?;
    let back = background();
    let empty = |p: &[f32; 3]| (0..3).all(|c| (p[c] - back[c]).abs() < 0.5 * STEP);
    let masked = rgb
        .iter()
        .zip(covered)
        .zip(actual.rgb())
        .map(|((e, c), a)| (c || !empty(a)).then_some(*e))
        .collect();
    let err = |e: crate::picture::PictureError| e.to_string();
    let expected = Expected::new(actual.width(), actual.height(), masked).map_err(err)?;
    let c = compare(actual, &expected, match_limits().tolerance).map_err(err)?;
    Ok((
        c,
        Picture::new(actual.width(), actual.height(), rgb).map_err(err)?,
    ))
}

/// Finds the variant of `spec`'s reference nearest `actual`.
pub(crate) fn diagnose(
    spec: &StateSpec,
    actual: &Picture,
    draw: &mut dyn FnMut(&Variant) -> Result<Drawn, String>,
) -> Result<Diagnosis, String> {
    let limits = match_limits();
    let (reference, reference_picture) = measure(actual, draw, &Variant::default())?;
    let mut best = (Variant::default(), reference, reference_picture.clone());
    let knobs: Vec<Knob> = Knob::ALL.into_iter().filter(|k| k.relevant(spec)).collect();
    // Steepest descent: each round takes the one change that helps most,
    // so a single mistake is found as itself rather than as a mix of
    // others that happen to look alike (two saturating mistakes can pass
    // for an unlit texture).
    for _ in 0..ROUNDS {
        if limits.violations(&best.1).is_empty() {
            break;
        }
        let mut tried = Vec::new();
        for &k in &knobs {
            let current = best.0.get(k);
            for value in (0..k.kinds().len() as u8).filter(|v| *v != current) {
                let candidate = best.0.with(k, value);
                let (c, e) = measure(actual, draw, &candidate)?;
                tried.push((k.kinds()[usize::from(value)], candidate, c, e));
            }
        }
        let Some(lowest) = tried.iter().map(|t| t.2.error.mean).min_by(f64::total_cmp) else {
            break;
        };
        // Among choices as good as the best, the least severe: a picture
        // that an accepted choice explains is not blamed on a mistake, nor
        // one a mistake explains on a missing feature.
        let pick = tried
            .into_iter()
            .filter(|t| t.2.error.mean <= lowest * TIE + f64::from(STEP) * 0.01)
            .min_by(|a, b| {
                severity(a.0)
                    .cmp(&severity(b.0))
                    .then(a.2.error.mean.total_cmp(&b.2.error.mean))
            });
        match pick {
            Some((_, v, c, e)) if c.error.mean < best.1.error.mean * GAIN => best = (v, c, e),
            _ => break,
        }
    }
    // An early step may have been a stand-in for a later one (a cone as
    // wide as the model looks like no spot at all): drop every choice the
    // picture does not clearly need.
    for (k, _, _) in best.0.departures() {
        let simpler = best.0.with(k, 0);
        let (c, e) = measure(actual, draw, &simpler)?;
        if c.error.mean * GAIN <= best.1.error.mean {
            best = (simpler, c, e);
        }
    }
    Ok(Diagnosis {
        reference,
        reference_picture,
        closest: best.0,
        closest_comparison: best.1,
        closest_picture: best.2,
    })
}

/// How a requirement fares.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Verdict {
    /// Everything as the spec asks (or as it allows).
    Pass,
    /// Right in some states, wrong in others.
    Partial,
    /// Wrong.
    Fail,
    /// Not there.
    NotImplemented,
}

impl Verdict {
    /// As the table prints it.
    pub fn label(self) -> &'static str {
        match self {
            Self::Pass => "pass",
            Self::Partial => "partial",
            Self::Fail => "fail",
            Self::NotImplemented => "not implemented",
        }
    }
}

/// What one state says of one requirement.
#[derive(Clone, Debug, PartialEq)]
pub struct Finding {
    /// The verdict in this state.
    pub verdict: Verdict,
    /// What differs, or the accepted variants that matched.
    pub sentences: Vec<String>,
    /// The requirement's knobs away from the reference.
    pub faults: Vec<(Knob, u8)>,
}

/// What `d` says of `requirement` in `spec`.
pub(crate) fn judge(spec: &StateSpec, requirement: Requirement, d: &Diagnosis) -> Finding {
    let limits = match_limits();
    if limits.violations(&d.reference).is_empty() {
        return Finding {
            verdict: Verdict::Pass,
            sentences: Vec::new(),
            faults: Vec::new(),
        };
    }
    let owned: Vec<(Knob, u8, Kind)> = d
        .closest
        .departures()
        .into_iter()
        .filter(|(k, _, _)| k.owner(spec) == requirement)
        .collect();
    let sentences_of = |kinds: &[Kind]| -> Vec<String> {
        owned
            .iter()
            .filter(|(_, _, kind)| kinds.contains(kind))
            .map(|(k, v, _)| k.sentence(*v, spec))
            .collect()
    };
    let wrong = sentences_of(&[Kind::Mistake, Kind::Missing]);
    let none_wrong = wrong.is_empty();
    let faults = owned
        .iter()
        .filter(|(_, _, kind)| *kind != Kind::Accepted)
        .map(|(k, v, _)| (*k, *v))
        .collect();
    let explained = limits.violations(&d.closest_comparison).is_empty();
    let c = &d.closest_comparison;
    let (verdict, mut sentences) = match (explained, none_wrong) {
        (true, true) => (Verdict::Pass, sentences_of(&[Kind::Accepted])),
        (true, false) if sentences_of(&[Kind::Mistake]).is_empty() => {
            (Verdict::NotImplemented, wrong)
        }
        (true, false) => (Verdict::Fail, wrong),
        (false, false) => (Verdict::Fail, wrong),
        (false, true) if c.error.mean < 2.0 * f64::from(STEP) && c.beyond_fraction() < 0.1 => (
            Verdict::Partial,
            vec![format!(
                "close to the reference, but {:.1} % of the pixels are more than 3 steps off",
                100.0 * c.beyond_fraction()
            )],
        ),
        (false, true) => (
            Verdict::Fail,
            vec!["differs from the reference in a way no known mistake explains".into()],
        ),
    };
    if !explained && !none_wrong {
        sentences.push("and more differs, which no known mistake explains".into());
    }
    Finding {
        verdict,
        sentences,
        faults,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grade::plan::STATES;

    const SIDE: u32 = 8;

    fn flat(v: f32) -> Drawn {
        (
            vec![[v; 3]; (SIDE * SIDE) as usize],
            vec![true; (SIDE * SIDE) as usize],
        )
    }

    fn spots() -> &'static StateSpec {
        STATES
            .iter()
            .find(|s| s.name == "spots-direct3d-cube")
            .unwrap()
    }

    #[test]
    fn a_picture_that_matches_the_reference_is_not_searched() {
        let actual = Picture::new(SIDE, SIDE, flat(0.5).0).unwrap();
        let mut calls = 0;
        let d = diagnose(spots(), &actual, &mut |_| {
            calls += 1;
            Ok(flat(0.5))
        })
        .unwrap();
        assert_eq!(calls, 1);
        assert!(d.closest.departures().is_empty());
        let f = judge(spots(), Requirement::E13, &d);
        assert_eq!(f.verdict, Verdict::Pass);
    }

    #[test]
    fn of_two_equal_explanations_the_least_severe_is_told() {
        // The angle read as radians and no spot at all draw the same
        // picture: the mistake is told, not the missing feature.
        let actual = Picture::new(SIDE, SIDE, flat(0.8).0).unwrap();
        let d = diagnose(spots(), &actual, &mut |v| {
            let wide = v.is(Knob::SpotAngle, 1) || v.is(Knob::SpotStyle, 2);
            Ok(flat(if wide { 0.8 } else { 0.3 }))
        })
        .unwrap();
        assert_eq!(
            d.closest.departures(),
            [(Knob::SpotAngle, 1, Kind::Mistake)]
        );
        let f = judge(spots(), Requirement::E13, &d);
        assert_eq!(f.verdict, Verdict::Fail);
        assert_eq!(f.faults, [(Knob::SpotAngle, 1)]);
        assert!(f.sentences[0].contains("radians"), "{:?}", f.sentences);
        // The mistake is E13's: the lighting of the same state passes.
        assert_eq!(judge(spots(), Requirement::E1, &d).verdict, Verdict::Pass);
    }

    #[test]
    fn a_choice_the_picture_does_not_need_is_dropped() {
        // The spot's axis looks like half of two other mistakes together,
        // so the search takes it first, then both; then it is dropped.
        let actual = Picture::new(SIDE, SIDE, flat(1.0).0).unwrap();
        let d = diagnose(spots(), &actual, &mut |v| {
            let angle = v.is(Knob::SpotAngle, 1);
            let axis = !v.is(Knob::SpotAxis, 0);
            let edges = v.is(Knob::SpotEdges, 1);
            let value = match (angle, axis, edges) {
                (true, _, true) => 1.0,
                (true, true, false) | (false, true, true) => 0.8,
                (false, true, false) => 0.5,
                (true, false, false) | (false, false, true) => 0.4,
                (false, false, false) => 0.0,
            };
            Ok(flat(value))
        })
        .unwrap();
        let knobs: Vec<Knob> = d.closest.departures().iter().map(|d| d.0).collect();
        assert_eq!(knobs, [Knob::SpotEdges, Knob::SpotAngle]);
        assert!(match_limits().violations(&d.closest_comparison).is_empty());
    }
}
