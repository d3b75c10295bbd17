//! E8: how the texture moves with `tempsGlissement`, judged by the
//! student's pictures against its own: the picture at the slide, against
//! the picture at no slide of the same texture shifted on the CPU by the
//! same amount, in each direction the texture could move. Shifting the
//! texture by whole texels is exactly sliding its coordinates, so the
//! student's picture at the slide is one of these, whatever its lighting,
//! its texture combination or its dark-texel rule.

use super::faults::Kind;
use super::plan::{Requirement, SLIDE, STATES};
use super::scene::{Camera, Shot, is_background};
use super::verdict::{
    Hypothesis, StateFinding, Verdict, differ, empty, figure_of, for_difference, for_mistakes,
    weigh,
};

/// The directions tried: the texel read at `(s, t)` is the texture's at
/// `(s + ds·slide, t + dt·slide)`.
const DIRECTIONS: &[(&str, Kind, &str, i32, i32)] = &[
    (
        "reference",
        Kind::Reference,
        "slides eastwards (tempsGlissement subtracted from s)",
        -1,
        0,
    ),
    (
        "slide-west",
        Kind::Mistake,
        "the texture slides westwards (tempsGlissement added to s)",
        1,
        0,
    ),
    (
        "slide-along-t",
        Kind::Mistake,
        "the texture slides along t (north–south) instead of s",
        0,
        -1,
    ),
    (
        "slide-along-t",
        Kind::Mistake,
        "the texture slides along t (north–south) instead of s",
        0,
        1,
    ),
];

/// Judges E8 in its states.
pub(crate) fn judge_slide(camera: &mut Camera<'_>) -> Result<Vec<StateFinding>, String> {
    let mut findings = Vec::new();
    for spec in STATES
        .iter()
        .filter(|s| s.graded.contains(&Requirement::E8))
    {
        let base = StateFinding::new(spec, spec.name, Requirement::E8);
        let slid = camera.shoot(spec, &Shot::AS_IS)?;
        let still = camera.shoot(
            spec,
            &Shot {
                slide: Some(0.0),
                ..Shot::AS_IS
            },
        )?;
        let untextured = camera.shoot(
            spec,
            &Shot {
                no_color: true,
                slide: Some(0.0),
                ..Shot::AS_IS
            },
        )?;
        if empty(&slid.actual) && empty(&still.actual) {
            let program = spec.program().label();
            findings.push(base.with(
                Verdict::DrewNothing,
                format!("the {program} program drew no pixel"),
            ));
            continue;
        }
        if !differ(&still.actual, &untextured.actual, None) {
            let mut f = base.with(
                Verdict::NotJudged,
                "hidden by the mistake in E7: the colour texture is not applied, so its sliding \
                 cannot show",
            );
            f.hidden_by = Some(Requirement::E7);
            findings.push(f);
            continue;
        }
        if !differ(&slid.actual, &still.actual, None) {
            let mut f = base.with(
                Verdict::NotImplemented,
                "the texture does not slide: tempsGlissement changes nothing",
            );
            f.name("no-slide", "the texture does not slide");
            f.pictures.push(("student".into(), slid.actual.clone()));
            findings.push(f);
            continue;
        }
        let Some(texture) = camera.color_map(spec) else {
            findings.push(base.with(Verdict::NotJudged, "the colour texture could not be read"));
            continue;
        };
        let (w, h) = (f64::from(texture.width), f64::from(texture.height));
        let mut hypotheses = Vec::new();
        for &(code, kind, sentence, ds, dt) in DIRECTIONS {
            let by = [
                (f64::from(ds) * SLIDE * w).round() as i32,
                (f64::from(dt) * SLIDE * h).round() as i32,
            ];
            let shifted = camera.shoot(
                spec,
                &Shot {
                    rolled: Some(by),
                    slide: Some(0.0),
                    ..Shot::AS_IS
                },
            )?;
            hypotheses.push(Hypothesis {
                code,
                kind,
                sentence: sentence.to_string(),
                // Where both are the background, nothing is compared: it
                // would dilute every figure.
                expected: shifted
                    .actual
                    .rgb()
                    .iter()
                    .zip(slid.actual.rgb())
                    .map(|(e, a)| (!(is_background(e) && is_background(a))).then_some(*e))
                    .collect(),
            });
        }
        let outcome = weigh(&slid.actual, hypotheses)?;
        let mut f = base;
        f.figure = Some(figure_of(&outcome));
        f.pictures.push(("student".into(), slid.actual.clone()));
        f.pictures.push(("still".into(), still.actual.clone()));
        match &outcome.explained {
            Some(m) if outcome.hypotheses[m.index].kind == Kind::Reference => {}
            Some(m) => {
                let h = &outcome.hypotheses[m.index];
                f.verdict = for_mistakes(&[h.code]);
                f.sentence = h.sentence.clone();
                f.name(h.code, h.sentence.clone());
            }
            None => {
                f.verdict = for_difference(&outcome.reference);
                f.sentence = "the texture moves with tempsGlissement, but not by tempsGlissement \
                              along s or t"
                    .to_string();
                if let Some(c) = &outcome.closest {
                    f.sentence = format!(
                        "{}; the closest: {} (mean {:.1} steps)",
                        f.sentence,
                        outcome.hypotheses[c.index].sentence,
                        c.comparison.error.mean * 255.0
                    );
                }
            }
        }
        findings.push(f);
    }
    Ok(findings)
}
