//! E13: the spots, judged by the student's spot-on pictures against its
//! own spot-off ones. Each light is drawn alone, without any ambient
//! term, with the spots off and on: in the phong program, where the
//! factor multiplies the light at each fragment, the spot-on picture
//! must be the spot-off one times the factor of Appendix D.3 at each
//! pixel, whatever the rest of the student's lighting does. The gouraud
//! program multiplies per vertex before interpolating (as does a phong
//! program that lights per vertex), so its spot-on pictures are compared
//! with the reference, lit as the program's pictures established.
//!
//! One variant is fitted to all the spot states of a program: a cone
//! read as radians covers the whole model in one state and not in
//! another, where "no spot at all" cannot explain both.

use glam::Vec3;
use lueur_core::settings::Illumination;

use super::faults::{Kind, Knob, Terms, Variant};
use super::fit::{Case, DrawFn, Fitted, closest_single, explains, fit};
use super::lighting::ProgramFit;
use super::plan::{Requirement, STATES, StateSpec};
use super::scene::{Camera, ModelScene, Shot, Taken};
use super::shade::{At, Lights, ModelReference};
use super::verdict::{
    Figure, StateFinding, Verdict, describe, differ, empty, for_difference, for_mistakes,
};
use crate::picture::{Picture, STEP};

/// Fewest pixels a comparison needs.
const MIN_PIXELS: usize = 20;

/// The pixels where a one-light, spot-off picture says something of the
/// factor: lit enough for 8 bits to resolve it, and not saturated.
fn informative(off: &Picture, covered: &[bool]) -> Vec<bool> {
    off.rgb()
        .iter()
        .zip(covered)
        .map(|(p, c)| {
            let hi = p[0].max(p[1]).max(p[2]);
            *c && (12.0 * STEP..=250.0 * STEP).contains(&hi)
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
    /// Its spot turned the other way for the spot-on picture.
    reversed: bool,
    on: Taken,
    off: Taken,
    /// Where its spot-off picture tells the factor.
    mask: Vec<bool>,
}

/// A spot state's pictures and what the reference needs.
struct Spotted {
    spec: &'static StateSpec,
    pairs: Vec<Pair>,
    scene: ModelScene,
}

impl Spotted {
    fn dark(&self) -> bool {
        self.pairs.iter().all(|p| {
            p.on.actual
                .rgb()
                .iter()
                .zip(&p.mask)
                .filter(|(_, m)| **m)
                .all(|(px, _)| px[0].max(px[1]).max(px[2]) <= 2.0 * STEP)
        }) && self.pairs.iter().any(|p| p.mask.iter().any(|m| *m))
    }

    fn changes(&self) -> bool {
        let covered = self.scene.covered();
        self.pairs
            .iter()
            .any(|p| differ(&p.on.actual, &p.off.actual, Some(&covered)))
    }
}

fn shoot(camera: &mut Camera<'_>, spec: &'static StateSpec) -> Result<Option<Spotted>, String> {
    let mut pairs = Vec::new();
    for light in 0..camera.light_count() {
        let lone = Shot {
            only_light: Some(light),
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
        pairs.push(Pair {
            light,
            reversed: false,
            on,
            off,
            mask: Vec::new(),
        });
    }
    let Some(first) = pairs.first() else {
        return Ok(None);
    };
    let scene = camera.model_scene(spec, &first.on.frame)?;
    let covered = scene.covered();
    for p in &mut pairs {
        p.mask = informative(&p.off.actual, &covered);
    }
    Ok(Some(Spotted { spec, pairs, scene }))
}

/// Adds to `s` each light's spot-on picture with its spot turned the
/// other way, beside the same spot-off picture.
fn reverse(camera: &mut Camera<'_>, s: &mut Spotted) -> Result<(), String> {
    let mut more = Vec::new();
    for p in s.pairs.iter().filter(|p| !p.reversed) {
        let on = camera.shoot(
            s.spec,
            &Shot {
                only_light: Some(p.light),
                spots: Some(true),
                reverse_spots: true,
                ..Shot::terms(Terms::Direct)
            },
        )?;
        more.push(Pair {
            light: p.light,
            reversed: true,
            on,
            off: Taken {
                actual: p.off.actual.clone(),
                depth: p.off.depth.clone(),
                frame: p.off.frame.clone(),
            },
            mask: p.mask.clone(),
        });
    }
    s.pairs.extend(more);
    Ok(())
}

/// The case of one light's spot-on picture: predicted from its spot-off
/// picture, or drawn by the reference for a program that lights per
/// vertex.
fn case<'a>(
    s: &'a Spotted,
    p: &'a Pair,
    lights: &'a Lights,
    reference: &'a ModelReference<'a>,
    per_vertex: bool,
) -> Case<'a> {
    let (off, light, scene) = (&p.off.actual, p.light, &s.scene);
    let draw: DrawFn<'a> = if per_vertex {
        Box::new(move |v: &Variant| Ok(reference.picture(v)))
    } else {
        Box::new(move |v: &Variant| Ok(predicted(v, lights, light, scene, off)))
    };
    Case {
        actual: &p.on.actual,
        mask: (!per_vertex).then_some(p.mask.as_slice()),
        relevant: Knob::ALL
            .into_iter()
            .filter(|k| k.relevant(s.spec, Terms::Direct))
            .collect(),
        draw,
    }
}

/// The knobs a picture drawn without ambient can show.
fn spot_knobs(spec: &StateSpec, per_vertex: bool) -> Vec<Knob> {
    let mut knobs: Vec<Knob> = Knob::SPOT
        .iter()
        .copied()
        .filter(|k| *k != Knob::SpotAmbient && k.relevant(spec, Terms::Direct))
        .collect();
    if per_vertex {
        // Choices of the lighting the spec leaves open that the
        // program's own states may not have shown.
        knobs.extend([Knob::VertexClamp, Knob::BackFaces]);
    }
    knobs
}

/// Judges E13 in every spot state.
pub(crate) fn judge_spots(
    camera: &mut Camera<'_>,
    phong: &ProgramFit,
    gouraud: &ProgramFit,
) -> Result<Vec<StateFinding>, String> {
    let mut findings = Vec::new();
    for (illumination, program) in [
        (Illumination::Phong, phong),
        (Illumination::Gouraud, gouraud),
    ] {
        let specs: Vec<&'static StateSpec> = STATES
            .iter()
            .filter(|s| s.graded.contains(&Requirement::E13) && s.illumination == illumination)
            .collect();
        // The phong program's spot-on picture is its spot-off one times
        // the factor at each fragment, unless it lights per vertex (E1's
        // mistake): then it is compared with the reference.
        let per_vertex =
            illumination == Illumination::Gouraud || program.variant.is(Knob::Interpolation, 1);
        let mut shots = Vec::new();
        for spec in specs {
            let base = StateFinding::new(spec, spec.name, Requirement::E13);
            match shoot(camera, spec)? {
                None => findings.push(base.with(Verdict::NotJudged, "the scene has no light")),
                Some(s)
                    if s.pairs
                        .iter()
                        .all(|p| empty(&p.on.actual) && empty(&p.off.actual)) =>
                {
                    let name = spec.program().label();
                    findings.push(base.with(
                        Verdict::DrewNothing,
                        format!("the {name} program drew no pixel"),
                    ));
                }
                Some(s) => shots.push(s),
            }
        }
        if shots.is_empty() {
            continue;
        }
        // A switch that changes nothing in any state, or puts every light
        // out: the spot is not written.
        let mut missing = if shots.iter().all(|s| !s.changes()) {
            Some(2)
        } else if shots.iter().all(Spotted::dark) {
            Some(3)
        } else {
            None
        };
        if missing == Some(3) {
            // Every light out: a factor of 0, or cones that point away from
            // the model. The spots turned the other way tell them apart,
            // and join the evidence.
            for s in &mut shots {
                reverse(camera, s)?;
            }
            if !shots.iter().all(Spotted::dark) {
                missing = None;
            }
        }
        if missing.is_none() && !per_vertex {
            // A light that lights too little of the model says nothing of
            // its factor.
            for s in &mut shots {
                s.pairs
                    .retain(|p| p.mask.iter().filter(|m| **m).count() > 2 * MIN_PIXELS);
            }
            let (kept, none): (Vec<Spotted>, Vec<Spotted>) =
                shots.into_iter().partition(|s| !s.pairs.is_empty());
            for s in none {
                findings.push(
                    StateFinding::new(s.spec, s.spec.name, Requirement::E13).with(
                        Verdict::NotJudged,
                        "no light lights enough of the model to judge its spot",
                    ),
                );
            }
            shots = kept;
            if shots.is_empty() {
                continue;
            }
        }
        if let Some(value) = missing {
            for s in &shots {
                let mut f = StateFinding::new(s.spec, s.spec.name, Requirement::E13).with(
                    Verdict::NotImplemented,
                    Knob::SpotStyle.sentence(value, s.spec),
                );
                f.name(
                    Knob::SpotStyle.code(value),
                    Knob::SpotStyle.sentence(value, s.spec),
                );
                f.pictures
                    .push(("student".into(), s.pairs[0].on.actual.clone()));
                f.pictures
                    .push(("spots-off".into(), s.pairs[0].off.actual.clone()));
                findings.push(f);
            }
            continue;
        }
        findings.extend(judge_program(&shots, program, per_vertex)?);
    }
    Ok(findings)
}

/// One variant for every spot state of a program, and what it says of
/// each.
fn judge_program(
    shots: &[Spotted],
    program: &ProgramFit,
    per_vertex: bool,
) -> Result<Vec<StateFinding>, String> {
    let start = program.variant;
    let lights: Vec<Vec<Lights>> = shots
        .iter()
        .map(|s| {
            s.pairs
                .iter()
                .map(|p| {
                    let slot = p.on.frame.draws.first().map_or(0, |d| d.slot as usize);
                    Lights::from_frame(&p.on.frame, slot)
                })
                .collect()
        })
        .collect();
    let references: Vec<Vec<ModelReference<'_>>> = shots
        .iter()
        .map(|s| {
            s.pairs
                .iter()
                .map(|p| ModelReference::new(s.spec, &s.scene, &p.on.frame, None))
                .collect()
        })
        .collect();
    let mut knobs: Vec<Knob> = Vec::new();
    let mut cases: Vec<Case<'_>> = Vec::new();
    let mut owner: Vec<usize> = Vec::new();
    for (i, s) in shots.iter().enumerate() {
        for k in spot_knobs(s.spec, per_vertex) {
            if !knobs.contains(&k) {
                knobs.push(k);
            }
        }
        for (j, p) in s.pairs.iter().enumerate() {
            cases.push(case(s, p, &lights[i][j], &references[i][j], per_vertex));
            owner.push(i);
        }
    }
    let found = fit(&mut cases, &knobs, start)?;
    let departures: Vec<(Knob, u8, Kind)> = found
        .variant
        .departures()
        .into_iter()
        .filter(|d| knobs.contains(&d.0))
        .collect();
    let mut findings = Vec::new();
    for (i, s) in shots.iter().enumerate() {
        let mut f = StateFinding::new(s.spec, s.spec.name, Requirement::E13);
        let mine: Vec<usize> = (0..cases.len()).filter(|&c| owner[c] == i).collect();
        let fitted: Vec<&Fitted> = mine.iter().map(|&c| &found.cases[c]).collect();
        if let Some(w) = fitted
            .iter()
            .max_by(|a, b| a.comparison.error.mean.total_cmp(&b.comparison.error.mean))
        {
            f.figure = Some(Figure::pixels(&w.comparison));
        }
        for (p, fit) in s.pairs.iter().zip(&fitted) {
            let j = p.light + 1;
            let j = if p.reversed {
                format!("{j}-reversed")
            } else {
                j.to_string()
            };
            f.pictures
                .push((format!("light{j}-student"), p.on.actual.clone()));
            f.pictures
                .push((format!("light{j}-expected"), fit.picture.clone()));
        }
        // The departures that show in this state.
        let mut shown = Vec::new();
        for &d in &departures {
            let mut any = false;
            for &c in &mine {
                let with = (cases[c].draw)(&found.variant)?;
                let without = (cases[c].draw)(&found.variant.with(d.0, start.get(d.0)))?;
                any |= with
                    .0
                    .iter()
                    .zip(&without.0)
                    .any(|(a, b)| (0..3).any(|k| (a[k] - b[k]).abs() > 0.5 * STEP));
            }
            if any {
                shown.push(d);
            }
        }
        let said = |kinds: &[Kind]| -> Vec<String> {
            shown
                .iter()
                .filter(|d| kinds.contains(&d.2) && Knob::SPOT.contains(&d.0))
                .map(|(k, v, _)| k.sentence(*v, s.spec))
                .collect()
        };
        if fitted.iter().all(|x| explains(&x.comparison)) {
            f.accepted = said(&[Kind::Accepted]);
            for (k, v, kind) in &shown {
                if matches!(kind, Kind::Mistake | Kind::Missing) && Knob::SPOT.contains(k) {
                    f.name(k.code(*v), k.sentence(*v, s.spec));
                }
            }
            let wrong = said(&[Kind::Mistake]);
            let missing = said(&[Kind::Missing]);
            if !wrong.is_empty() {
                let codes: Vec<&str> = shown
                    .iter()
                    .filter(|d| d.2 == Kind::Mistake && Knob::SPOT.contains(&d.0))
                    .map(|(k, v, _)| k.code(*v))
                    .collect();
                f.verdict = for_mistakes(&codes);
                f.sentence = wrong.join("; ");
            } else if !missing.is_empty() {
                f.verdict = Verdict::NotImplemented;
                f.sentence = missing.join("; ");
            }
            findings.push(f);
            continue;
        }
        if per_vertex && !program.lighting_explained {
            let by = if s.spec.gouraud() {
                Requirement::E2
            } else {
                Requirement::E1
            };
            f.verdict = Verdict::NotJudged;
            f.sentence = format!("hidden by the mistake in {}", by.label());
            f.hidden_by = Some(by);
            findings.push(f);
            continue;
        }
        let worst = mine
            .iter()
            .copied()
            .max_by(|&a, &b| {
                found.cases[a]
                    .comparison
                    .error
                    .mean
                    .total_cmp(&found.cases[b].comparison.error.mean)
            })
            .unwrap_or(mine[0]);
        f.verdict = for_difference(&found.cases[worst].comparison);
        let pair = &s.pairs[mine.iter().position(|&c| c == worst).unwrap_or(0)];
        f.sentence = format!(
            "with light {} alone, the spot {}",
            pair.light + 1,
            describe(&pair.on.actual, &found.cases[worst].expected)
        );
        let spot_knobs: Vec<Knob> = knobs
            .iter()
            .copied()
            .filter(|k| Knob::SPOT.contains(k))
            .collect();
        let mut own: Vec<Case<'_>> = s
            .pairs
            .iter()
            .enumerate()
            .map(|(j, p)| case(s, p, &lights[i][j], &references[i][j], per_vertex))
            .collect();
        let now: f64 = fitted.iter().map(|x| x.comparison.error.mean).sum();
        if let Some((k, v, c)) = closest_single(&mut own, &spot_knobs, found.variant)? {
            let mean: f64 = c.iter().map(|x| x.comparison.error.mean).sum();
            if mean < 0.9 * now {
                let worst = c
                    .iter()
                    .map(|x| x.comparison.error.mean)
                    .fold(0.0, f64::max);
                f.sentence = format!(
                    "{}; the closest known mistake: {} (mean {:.1} steps)",
                    f.sentence,
                    k.sentence(v, s.spec),
                    worst * 255.0
                );
            }
        }
        findings.push(f);
    }
    Ok(findings)
}
