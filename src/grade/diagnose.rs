//! Which variant of the reference a student's picture is, and what that
//! says of each requirement a state grades.
//!
//! The search starts from the reference; each round tries every choice of
//! every knob that can show in the state, and keeps the one that brings
//! the picture closest, if it is clearly closer (a tenth less mean
//! error); it stops once the picture is explained, so a picture that
//! matches the reference is not searched at all, and two mistakes in
//! different parts take two rounds.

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
        let mut round: Option<(Variant, Comparison, Picture)> = None;
        for &k in &knobs {
            let current = best.0.get(k);
            for value in (0..k.kinds().len() as u8).filter(|v| *v != current) {
                let candidate = best.0.with(k, value);
                let (c, e) = measure(actual, draw, &candidate)?;
                if round.as_ref().is_none_or(|r| c.error.mean < r.1.error.mean) {
                    round = Some((candidate, c, e));
                }
            }
        }
        match round {
            Some(r) if r.1.error.mean < best.1.error.mean * GAIN => best = r,
            _ => break,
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
