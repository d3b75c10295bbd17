//! E13: the spots, judged by the student's spot-on pictures against its
//! own spot-off ones. Each light is drawn alone, without any ambient
//! term, with the spots off and on: in the phong program, where the
//! factor multiplies the light at each fragment, the spot-on picture
//! must be the spot-off one times the factor of Appendix D.3 at each
//! pixel, whatever the rest of the student's lighting does. The gouraud
//! program multiplies per vertex before interpolating, so its spot-on
//! pictures are compared with the reference, lit as the program's
//! pictures established.

use glam::Vec3;
use lueur_core::settings::Illumination;

use super::faults::{Kind, Knob, Terms, Variant};
use super::fit::{Case, Fitted, closest_single, explains, fit};
use super::lighting::ProgramFit;
use super::plan::{Requirement, STATES, StateSpec};
use super::scene::{Camera, ModelScene, Shot, Taken};
use super::shade::{At, Lights, ModelReference};
use super::verdict::{Figure, StateFinding, Verdict, describe, differ, empty};
use crate::picture::{Picture, STEP};

/// Fewest pixels a comparison needs.
const MIN_PIXELS: usize = 20;

/// The knobs a picture drawn without ambient can show.
fn spot_knobs(spec: &StateSpec) -> Vec<Knob> {
    Knob::SPOT
        .iter()
        .copied()
        .filter(|k| *k != Knob::SpotAmbient && k.relevant(spec, Terms::Direct))
        .collect()
}

/// The pixels where a one-light, spot-off picture says something of the
/// factor: lit enough for 8 bits to resolve it, and not saturated.
fn informative(off: &Picture, covered: &[bool]) -> Vec<bool> {
    off.rgb()
        .iter()
        .zip(covered)
        .map(|(p, c)| {
            let hi = p[0].max(p[1]).max(p[2]);
            *c && hi >= 12.0 * STEP && hi <= 250.0 * STEP
        })
        .collect()
}

/// The spot-on picture a variant predicts from the spot-off one, for
/// light `j`.
fn predicted(
    v: &Variant,
    lights: &Lights,
    j: usize,
    scene: &ModelScene,
    off: &Picture,
) -> (Vec<[f32; 3]>, Vec<bool>) {
    scene
        .near
        .iter()
        .zip(off.rgb())
        .map(|(f, p)| match f {
            None => (*p, false),
            Some(f) => {
                let at = At {
                    pos: f.pos,
                    corners: Some(f.corners.map(|(i, w)| (scene.vertices[i as usize].pos, w))),
                };
                // The course's LightModel.twoSide is false: back faces keep
                // the interpolated normal.
                let factor = lights.spot_factor_at(v, j, &at, f.normal.normalize_or(Vec3::Z));
                (
                    std::array::from_fn(|c| (p[c] * factor).clamp(0.0, 1.0)),
                    true,
                )
            }
        })
        .unzip()
}

/// One light's two pictures.
struct Pair {
    /// Which light.
    light: usize,
    on: Taken,
    off: Taken,
}

fn finding(
    mut f: StateFinding,
    spec: &StateSpec,
    variant: &Variant,
    fitted: &[Fitted],
    closest: Option<(String, Vec<Fitted>)>,
    pairs: &[Pair],
) -> StateFinding {
    let worst = fitted
        .iter()
        .max_by(|a, b| a.comparison.error.mean.total_cmp(&b.comparison.error.mean));
    if let Some(w) = worst {
        f.figure = Some(Figure::pixels(&w.comparison));
    }
    for (p, fit) in pairs.iter().zip(fitted) {
        let j = p.light + 1;
        f.pictures
            .push((format!("light{j}-student"), p.on.actual.clone()));
        f.pictures
            .push((format!("light{j}-expected"), fit.picture.clone()));
    }
    let owned: Vec<(Knob, u8, Kind)> = variant
        .departures()
        .into_iter()
        .filter(|d| Knob::SPOT.contains(&d.0))
        .collect();
    let said = |kinds: &[Kind]| -> Vec<String> {
        owned
            .iter()
            .filter(|d| kinds.contains(&d.2))
            .map(|(k, v, _)| k.sentence(*v, spec))
            .collect()
    };
    if fitted.iter().all(|x| explains(&x.comparison)) {
        f.accepted = said(&[Kind::Accepted]);
        f.mistakes = owned
            .iter()
            .filter(|d| matches!(d.2, Kind::Mistake | Kind::Missing))
            .map(|(k, v, _)| k.code(*v))
            .collect();
        let wrong = said(&[Kind::Mistake]);
        let missing = said(&[Kind::Missing]);
        if !wrong.is_empty() {
            f.verdict = Verdict::Fail;
            f.sentence = wrong.join("; ");
        } else if !missing.is_empty() {
            f.verdict = Verdict::NotImplemented;
            f.sentence = missing.join("; ");
        }
        return f;
    }
    f.verdict = Verdict::Fail;
    let (j, w) = fitted
        .iter()
        .enumerate()
        .max_by(|a, b| {
            a.1.comparison
                .error
                .mean
                .total_cmp(&b.1.comparison.error.mean)
        })
        .map_or((0, None), |(j, w)| (j, Some(w)));
    if let Some(w) = w {
        f.sentence = format!(
            "with light {} alone, the spot {}",
            pairs[j].light + 1,
            describe(&pairs[j].on.actual, &w.expected)
        );
    }
    if let Some((what, c)) = closest {
        let mean = c
            .iter()
            .map(|x| x.comparison.error.mean)
            .fold(0.0, f64::max);
        f.sentence = format!(
            "{}; the closest known mistake: {what} (mean {:.1} steps)",
            f.sentence,
            mean * 255.0
        );
    }
    f
}

/// Judges E13 in every spot state.
pub(crate) fn judge_spots(
    camera: &mut Camera<'_>,
    phong: &ProgramFit,
    gouraud: &ProgramFit,
) -> Result<Vec<StateFinding>, String> {
    let mut findings = Vec::new();
    for spec in STATES
        .iter()
        .filter(|s| s.graded.contains(&Requirement::E13))
    {
        let base = StateFinding::new(spec, spec.name, Requirement::E13);
        let mut pairs = Vec::new();
        for j in 0..camera.light_count() {
            let lone = Shot {
                only_light: Some(j),
                ..Shot::terms(Terms::Direct)
            };
            let on = camera.shoot(
                spec,
                &Shot {
                    spots: Some(true),
                    ..lone
                },
            )?;
            let off = camera.shoot(
                spec,
                &Shot {
                    spots: Some(false),
                    ..lone
                },
            )?;
            pairs.push(Pair { light: j, on, off });
        }
        let Some(first) = pairs.first() else {
            findings.push(base.with(Verdict::NotJudged, "the scene has no light"));
            continue;
        };
        if pairs
            .iter()
            .all(|p| empty(&p.on.actual) && empty(&p.off.actual))
        {
            let program = spec.program().label();
            findings.push(base.with(
                Verdict::DrewNothing,
                format!("the {program} program drew no pixel"),
            ));
            continue;
        }
        let scene = camera.model_scene(spec, &first.on.frame)?;
        let covered = scene.covered();
        let gouraud_program = spec.illumination == Illumination::Gouraud;
        if !pairs
            .iter()
            .any(|p| differ(&p.on.actual, &p.off.actual, Some(&covered)))
        {
            let mut f = base.with(Verdict::NotImplemented, Knob::SpotStyle.sentence(2, spec));
            f.mistakes.push(Knob::SpotStyle.code(2));
            f.pictures.push(("student".into(), first.on.actual.clone()));
            findings.push(f);
            continue;
        }
        let mut knobs = spot_knobs(spec);
        if gouraud_program {
            // Choices of the lighting the spec leaves open that the
            // program's own states may not have shown.
            knobs.extend([Knob::VertexClamp, Knob::BackFaces]);
        }
        let program = if gouraud_program { gouraud } else { phong };
        let start = program.lighting();
        // A light that lights too little of the model says nothing of
        // its factor.
        let masks: Vec<Vec<bool>> = pairs
            .iter()
            .map(|p| informative(&p.off.actual, &covered))
            .collect();
        let (pairs, masks): (Vec<Pair>, Vec<Vec<bool>>) = pairs
            .into_iter()
            .zip(masks)
            .filter(|(_, m)| gouraud_program || m.iter().filter(|x| **x).count() > 2 * MIN_PIXELS)
            .unzip();
        if pairs.is_empty() {
            findings.push(base.with(
                Verdict::NotJudged,
                "no light lights enough of the model to judge its spot",
            ));
            continue;
        }
        // No light at all with the spots on, where each light alone lights
        // the model: the skeleton's calculerSpot, which returns 0.
        let dark = pairs.iter().zip(&masks).all(|(p, m)| {
            p.on.actual
                .rgb()
                .iter()
                .zip(m)
                .filter(|(_, m)| **m)
                .all(|(px, _)| px[0].max(px[1]).max(px[2]) <= 2.0 * STEP)
        });
        if dark && masks.iter().any(|m| m.iter().any(|x| *x)) {
            let mut f = base.with(Verdict::NotImplemented, Knob::SpotStyle.sentence(3, spec));
            f.mistakes.push(Knob::SpotStyle.code(3));
            f.pictures
                .push(("student".into(), pairs[0].on.actual.clone()));
            findings.push(f);
            continue;
        }
        let lights: Vec<Lights> = pairs
            .iter()
            .map(|p| {
                let slot = p.on.frame.draws.first().map_or(0, |d| d.slot as usize);
                Lights::from_frame(&p.on.frame, slot)
            })
            .collect();
        let references: Vec<ModelReference<'_>> = pairs
            .iter()
            .map(|p| ModelReference::new(spec, &scene, &p.on.frame, None))
            .collect();
        let scene_ref = &scene;
        let mut cases: Vec<Case<'_>> = pairs
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let off = &p.off.actual;
                let l = &lights[i];
                let r = &references[i];
                let light = p.light;
                let draw: super::fit::DrawFn<'_> = if gouraud_program {
                    Box::new(move |v: &Variant| Ok(r.picture(v)))
                } else {
                    Box::new(move |v: &Variant| Ok(predicted(v, l, light, scene_ref, off)))
                };
                Case {
                    actual: &p.on.actual,
                    mask: (!gouraud_program).then_some(masks[i].as_slice()),
                    relevant: Knob::ALL
                        .into_iter()
                        .filter(|k| k.relevant(spec, Terms::Direct))
                        .collect(),
                    draw,
                }
            })
            .collect();
        let found = fit(&mut cases, &knobs, start)?;
        let explained = found.cases.iter().all(|c| explains(&c.comparison));
        if !explained && gouraud_program && !gouraud.lighting_explained {
            let mut f = base.with(Verdict::NotJudged, "hidden by the mistake in E2");
            f.hidden_by = Some(Requirement::E2);
            findings.push(f);
            continue;
        }
        let closest = if explained {
            None
        } else {
            closest_single(&mut cases, &knobs, found.variant)?
                .filter(|(_, _, c)| {
                    let m = |x: &[Fitted]| x.iter().map(|f| f.comparison.error.mean).sum::<f64>();
                    m(c) < 0.9 * m(&found.cases)
                })
                .map(|(k, v, c)| (k.sentence(v, spec), c))
        };
        findings.push(finding(
            base,
            spec,
            &found.variant,
            &found.cases,
            closest,
            &pairs,
        ));
    }
    Ok(findings)
}
