//! Which variant of the reference a student's pictures are: one variant
//! for a set of pictures drawn by one program, since one program makes
//! each decision once, whatever the state.
//!
//! The search starts from a given variant (the reference, or what other
//! requirements established); each round tries every choice of every
//! knob it may turn, and keeps the one that brings the pictures closest,
//! if it is clearly closer (a tenth less mean error); it stops once every
//! picture is explained, so pictures that match are not searched at all,
//! and two mistakes take two rounds. A last pass drops each choice the
//! pictures do not clearly need.

use std::collections::HashMap;

use super::faults::{Kind, Knob, Variant};
use super::scene::is_background;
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
        // Fewer pixels than this say nothing.
        min_pixels: 20,
        ..Limits::default()
    }
}

/// Whether a comparison is within [`match_limits`].
pub(crate) fn explains(c: &Comparison) -> bool {
    match_limits().violations(c).is_empty()
}

/// Rounds of knob turning: mistakes found in one program at most.
const ROUNDS: usize = 4;

/// How much less mean error a knob's choice must give to be kept.
const GAIN: f64 = 0.9;

/// Choices within this factor of the best one's mean error are as good.
const TIE: f64 = 1.05;

/// How bad a choice is to be told, least first.
pub(crate) fn severity(kind: Kind) -> u8 {
    match kind {
        Kind::Reference => 0,
        Kind::Accepted => 1,
        Kind::Mistake => 2,
        Kind::Missing => 3,
    }
}

/// The picture a variant draws, and the pixels its subject covers.
pub(crate) type Drawn = (Vec<[f32; 3]>, Vec<bool>);

/// A drawing function of one case.
pub(crate) type DrawFn<'a> = Box<dyn FnMut(&Variant) -> Result<Drawn, String> + 'a>;

/// One picture a variant must explain.
pub(crate) struct Case<'a> {
    /// The student's picture.
    pub actual: &'a Picture,
    /// The pixels compared; `None`: wherever either picture has something.
    pub mask: Option<&'a [bool]>,
    /// The knobs that can change it.
    pub relevant: Vec<Knob>,
    /// The reference under a variant.
    pub draw: DrawFn<'a>,
}

/// A case under one variant.
#[derive(Clone, Debug)]
pub(crate) struct Fitted {
    /// Against the student's picture.
    pub comparison: Comparison,
    /// The variant's picture.
    pub picture: Picture,
    /// The variant's picture where it was compared.
    pub expected: Vec<Option<[f32; 3]>>,
}

/// The variant found and every case under it.
#[derive(Clone, Debug)]
pub(crate) struct Fit {
    /// The variant nearest the pictures.
    pub variant: Variant,
    /// Each case under it.
    pub cases: Vec<Fitted>,
    /// Each case under the variant the search started from.
    pub start: Vec<Fitted>,
}

impl Fit {
    /// Whether case `i` is explained.
    pub(crate) fn explained(&self, i: usize) -> bool {
        self.cases.get(i).is_some_and(|c| explains(&c.comparison))
    }
}

/// A variant's picture, and its comparison with `actual` where either
/// has something (the background alone would dilute every figure), or
/// where `mask` says.
pub(crate) fn measure(
    actual: &Picture,
    drawn: Drawn,
    mask: Option<&[bool]>,
) -> Result<Fitted, String> {
    let (rgb, covered) = drawn;
    let masked: Vec<Option<[f32; 3]>> = rgb
        .iter()
        .zip(covered)
        .zip(actual.rgb())
        .enumerate()
        .map(|(i, ((e, c), a))| {
            let compared = match mask {
                Some(m) => m.get(i).copied().unwrap_or(false),
                None => c || !is_background(a),
            };
            compared.then_some(*e)
        })
        .collect();
    let err = |e: crate::picture::PictureError| e.to_string();
    let expected = Expected::new(actual.width(), actual.height(), masked.clone()).map_err(err)?;
    let comparison = compare(actual, &expected, match_limits().tolerance).map_err(err)?;
    Ok(Fitted {
        comparison,
        picture: Picture::new(actual.width(), actual.height(), rgb).map_err(err)?,
        expected: masked,
    })
}

/// The cases with each one's results memoised by the knobs it shows.
struct Search<'c, 'a> {
    cases: &'c mut [Case<'a>],
    memo: Vec<HashMap<Variant, Fitted>>,
}

impl Search<'_, '_> {
    fn case(&mut self, i: usize, v: &Variant) -> Result<Fitted, String> {
        let relevant = &self.cases[i].relevant;
        let key = v.only(|k| relevant.contains(&k));
        if let Some(f) = self.memo[i].get(&key) {
            return Ok(f.clone());
        }
        let drawn = (self.cases[i].draw)(&key)?;
        let f = measure(self.cases[i].actual, drawn, self.cases[i].mask)?;
        self.memo[i].insert(key, f.clone());
        Ok(f)
    }

    fn all(&mut self, v: &Variant) -> Result<Vec<Fitted>, String> {
        (0..self.cases.len()).map(|i| self.case(i, v)).collect()
    }
}

/// How many cases a variant leaves unexplained.
fn unexplained(fitted: &[Fitted]) -> usize {
    fitted.iter().filter(|f| !explains(&f.comparison)).count()
}

/// The mean error over every pixel of every case.
fn total(fitted: &[Fitted]) -> f64 {
    let pixels: usize = fitted.iter().map(|f| f.comparison.pixels).sum();
    if pixels == 0 {
        return 0.0;
    }
    let sum: f64 = fitted
        .iter()
        .map(|f| f.comparison.error.mean * f.comparison.pixels as f64)
        .sum();
    sum / pixels as f64
}

/// Finds the variant nearest the cases' pictures, turning only `knobs`
/// from `start`.
pub(crate) fn fit(cases: &mut [Case<'_>], knobs: &[Knob], start: Variant) -> Result<Fit, String> {
    let memo = (0..cases.len()).map(|_| HashMap::new()).collect();
    let mut search = Search { cases, memo };
    let first = search.all(&start)?;
    let mut best = (start, total(&first), first.clone());
    let turnable: Vec<Knob> = knobs
        .iter()
        .copied()
        .filter(|k| search.cases.iter().any(|c| c.relevant.contains(k)))
        .collect();
    // Steepest descent: each round takes the one change that helps most,
    // so a single mistake is found as itself rather than as a mix of
    // others that happen to look alike.
    for _ in 0..ROUNDS {
        if best.2.iter().all(|f| explains(&f.comparison)) {
            break;
        }
        let mut tried = Vec::new();
        for &k in &turnable {
            let current = best.0.get(k);
            for value in (0..k.kinds().len() as u8).filter(|v| *v != current) {
                let candidate = best.0.with(k, value);
                let fitted = search.all(&candidate)?;
                tried.push((
                    k.kinds()[usize::from(value)],
                    candidate,
                    total(&fitted),
                    fitted,
                ));
            }
        }
        // A choice helps when it explains more pictures without drawing
        // them worse overall, or draws them clearly closer: a choice that
        // shows in a few pixels of one picture (back faces) can still
        // explain it.
        let now = unexplained(&best.2);
        let helps = |t: &(Kind, Variant, f64, Vec<Fitted>)| {
            let fewer = unexplained(&t.3) < now && t.2 <= best.1;
            fewer || (unexplained(&t.3) <= now && t.2 < best.1 * GAIN)
        };
        let tried: Vec<_> = tried.into_iter().filter(|t| helps(t)).collect();
        let Some(fewest) = tried.iter().map(|t| unexplained(&t.3)).min() else {
            break;
        };
        let tried: Vec<_> = tried
            .into_iter()
            .filter(|t| unexplained(&t.3) == fewest)
            .collect();
        let Some(lowest) = tried.iter().map(|t| t.2).min_by(f64::total_cmp) else {
            break;
        };
        // Among choices as good as the best, the least severe: pictures
        // that an accepted choice explains are not blamed on a mistake,
        // nor ones a mistake explains on a missing feature.
        let pick = tried
            .into_iter()
            .filter(|t| t.2 <= lowest * TIE + f64::from(STEP) * 0.01)
            .min_by(|a, b| severity(a.0).cmp(&severity(b.0)).then(a.2.total_cmp(&b.2)));
        match pick {
            Some((_, v, t, f)) => best = (v, t, f),
            None => break,
        }
    }
    // An early step may have been a stand-in for a later one: drop every
    // choice the pictures do not clearly need.
    for (k, _, _) in best.0.departures() {
        if start.get(k) == best.0.get(k) {
            continue;
        }
        let simpler = best.0.with(k, start.get(k));
        let fitted = search.all(&simpler)?;
        let t = total(&fitted);
        if unexplained(&fitted) <= unexplained(&best.2) && t * GAIN <= best.1 {
            best = (simpler, t, fitted);
        }
    }
    Ok(Fit {
        variant: best.0,
        cases: best.2,
        start: first,
    })
}

/// The single-knob choice, among `knobs`, that brings the cases closest
/// from `variant`, with its cases: the closest known mistake, told
/// beside a difference no variant explains.
pub(crate) fn closest_single(
    cases: &mut [Case<'_>],
    knobs: &[Knob],
    variant: Variant,
) -> Result<Option<(Knob, u8, Vec<Fitted>)>, String> {
    let memo = (0..cases.len()).map(|_| HashMap::new()).collect();
    let mut search = Search { cases, memo };
    let mut best: Option<(Knob, u8, f64, Vec<Fitted>)> = None;
    for &k in knobs {
        if !search.cases.iter().any(|c| c.relevant.contains(&k)) {
            continue;
        }
        for value in 1..k.kinds().len() as u8 {
            if variant.get(k) == value {
                continue;
            }
            let fitted = search.all(&variant.with(k, value))?;
            let t = total(&fitted);
            if best.as_ref().is_none_or(|b| t < b.2) {
                best = Some((k, value, t, fitted));
            }
        }
    }
    Ok(best.map(|(k, v, _, f)| (k, v, f)))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIDE: u32 = 8;

    fn flat(v: f32) -> Drawn {
        (
            vec![[v; 3]; (SIDE * SIDE) as usize],
            vec![true; (SIDE * SIDE) as usize],
        )
    }

    fn picture(v: f32) -> Picture {
        Picture::new(SIDE, SIDE, flat(v).0).unwrap()
    }

    #[test]
    fn pictures_that_match_the_start_are_not_searched() {
        let actual = picture(0.5);
        let mut calls = 0;
        let mut cases = [Case {
            actual: &actual,
            mask: None,
            relevant: vec![Knob::SpotAngle],
            draw: Box::new(|_| {
                calls += 1;
                Ok(flat(0.5))
            }),
        }];
        let f = fit(&mut cases, &Knob::SPOT, Variant::default()).unwrap();
        drop(cases);
        assert_eq!(calls, 1);
        assert!(f.variant.departures().is_empty() && f.explained(0));
    }

    #[test]
    fn of_two_equal_explanations_the_least_severe_is_kept() {
        // The angle read as radians and no spot at all draw the same
        // picture: the mistake is kept, not the missing feature.
        let actual = picture(0.8);
        let mut cases = [Case {
            actual: &actual,
            mask: None,
            relevant: Knob::SPOT.to_vec(),
            draw: Box::new(|v| {
                let wide = v.is(Knob::SpotAngle, 1) || v.is(Knob::SpotStyle, 2);
                Ok(flat(if wide { 0.8 } else { 0.3 }))
            }),
        }];
        let f = fit(&mut cases, &Knob::SPOT, Variant::default()).unwrap();
        assert_eq!(
            f.variant.departures(),
            [(Knob::SpotAngle, 1, Kind::Mistake)]
        );
    }

    #[test]
    fn one_variant_explains_every_case_of_a_program() {
        // One case shows the mistake, the other cannot: the variant found
        // explains both.
        let (a, b) = (picture(0.4), picture(0.6));
        let mut cases = [
            Case {
                actual: &a,
                mask: None,
                relevant: vec![Knob::HalfVector],
                draw: Box::new(|v| Ok(flat(if v.is(Knob::HalfVector, 1) { 0.4 } else { 0.7 }))),
            },
            Case {
                actual: &b,
                mask: None,
                relevant: vec![],
                draw: Box::new(|_| Ok(flat(0.6))),
            },
        ];
        let f = fit(&mut cases, &Knob::SPECULAR, Variant::default()).unwrap();
        assert!(f.variant.is(Knob::HalfVector, 1));
        assert!(f.explained(0) && f.explained(1));
        assert!(!explains(&f.start[0].comparison));
        let closest = closest_single(&mut cases, &Knob::SPECULAR, Variant::default())
            .unwrap()
            .unwrap();
        assert_eq!((closest.0, closest.1), (Knob::HalfVector, 1));
    }
}
