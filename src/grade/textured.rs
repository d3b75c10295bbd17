//! E7 and E12: how the colour texel combines with the lighting, judged
//! from the student's own pictures. The student's picture of the same
//! state without the colour texture is its lighting, mistakes and all;
//! with the texture, the spec's picture is that lighting times the texel
//! at each fragment. Only the fragments both the student and the spec
//! keep (the depth buffer says which the student discarded) and whose
//! lighting is not saturated are compared, so a mistake in the lighting
//! (E1, E2) or in the dark-texel rule (E9) cannot fail them.
//!
//! E12 is E7's rule on the bumped lighting: the student's picture with
//! the normal texture alone, times the colour texel.

use glam::Vec3;
use lueur_mesh::TextureData;

use super::faults::{Kind, Terms};
use super::plan::{Requirement, STATES, StateSpec};
use super::scene::{Camera, ModelScene, Shot, Taken};
use super::verdict::{
    Hypothesis, StateFinding, Verdict, describe, differ, empty, figure_of, for_difference,
    for_mistakes, weigh,
};
use crate::picture::{Picture, STEP};

/// The texel each pixel's nearest fragment samples.
pub(crate) fn texels(
    scene: &ModelScene,
    texture: &TextureData,
    slide: f32,
) -> Vec<Option<[f32; 4]>> {
    scene
        .near
        .iter()
        .map(|f| f.map(|f| texture.sample_bilinear(f.uv.x - slide, f.uv.y)))
        .collect()
}

/// The length of a texel's colour, as the dark-texel rule takes it.
pub(crate) fn length(t: &[f32; 4]) -> f32 {
    Vec3::new(t[0], t[1], t[2]).length()
}

/// Kept by the spec's rule beyond any doubt of filtering.
fn surely_kept(t: &[f32; 4]) -> bool {
    length(t) >= 0.5 + 0.03
}

fn unsaturated(p: &[f32; 3]) -> bool {
    p[0].max(p[1]).max(p[2]) < 254.0 * STEP
}

/// The pixels compared: kept by the student and by the spec, and of
/// those, the ones lit below saturation in `base` (where the lighting
/// times the texel can be predicted).
fn compared(
    scene: &ModelScene,
    taken: &Taken,
    texel: &[Option<[f32; 4]>],
    base: &Picture,
) -> (Vec<bool>, Vec<bool>) {
    let kept = scene.kept(&taken.depth);
    let both: Vec<bool> = (0..kept.len())
        .map(|i| kept[i] == Some(true) && texel[i].is_some_and(|t| surely_kept(&t)))
        .collect();
    let lit = (0..kept.len())
        .map(|i| both[i] && unsaturated(&base.rgb()[i]))
        .collect();
    (both, lit)
}

/// Pixels below this many the lighting's saturation leaves, nothing can
/// be said of the texture's part.
const FEWEST: usize = 50;

/// A predicted picture from a per-pixel rule where `mask` is true.
fn predict(mask: &[bool], rule: impl Fn(usize) -> [f32; 3]) -> Vec<Option<[f32; 3]>> {
    (0..mask.len()).map(|i| mask[i].then(|| rule(i))).collect()
}

fn times(a: [f32; 3], t: [f32; 4]) -> [f32; 3] {
    std::array::from_fn(|c| (a[c] * t[c]).clamp(0.0, 1.0))
}

fn hypothesis(
    code: &'static str,
    kind: Kind,
    sentence: &str,
    expected: Vec<Option<[f32; 3]>>,
) -> Hypothesis {
    Hypothesis {
        code,
        kind,
        sentence: sentence.to_string(),
        expected,
    }
}

/// Turns the hypotheses' outcome into the state's finding.
fn conclude(
    mut f: StateFinding,
    actual: &Picture,
    outcome: super::verdict::Outcome,
    hidden: &[(&'static str, Requirement)],
    saturated: Option<Requirement>,
) -> StateFinding {
    f.figure = Some(figure_of(&outcome));
    f.pictures.push(("student".into(), actual.clone()));
    let shown = outcome.explained.as_ref().map_or(0, |m| m.index);
    let expected_of = |i: usize| -> Picture {
        let rgb = outcome.hypotheses[i]
            .expected
            .iter()
            .zip(actual.rgb())
            .map(|(e, a)| e.unwrap_or(*a))
            .collect();
        Picture::new(actual.width(), actual.height(), rgb).unwrap_or_else(|_| actual.clone())
    };
    f.pictures.push(("expected".into(), expected_of(shown)));
    match &outcome.explained {
        Some(m) => {
            let h = &outcome.hypotheses[m.index];
            if let Some((_, by)) = hidden.iter().find(|(code, _)| *code == h.code) {
                f.verdict = Verdict::NotJudged;
                f.sentence = format!("hidden by the mistake in {}: {}", by.label(), h.sentence);
                f.hidden_by = Some(*by);
                return f;
            }
            match h.kind {
                Kind::Reference => {}
                Kind::Accepted => f.accepted.push(h.sentence.clone()),
                Kind::Mistake => {
                    f.verdict = for_mistakes(&[h.code]);
                    f.sentence = h.sentence.clone();
                    f.name(h.code, h.sentence.clone());
                }
                Kind::Missing => {
                    f.verdict = Verdict::NotImplemented;
                    f.sentence = h.sentence.clone();
                    f.name(h.code, h.sentence.clone());
                }
            }
        }
        None if saturated.is_some() => {
            let by = saturated.unwrap_or(Requirement::E1);
            f.verdict = Verdict::NotJudged;
            f.sentence = format!(
                "hidden by the mistake in {}: the lighting saturates nearly every pixel",
                by.label()
            );
            f.hidden_by = Some(by);
        }
        None => {
            f.verdict = for_difference(&outcome.reference);
            f.sentence = describe(actual, &outcome.hypotheses[0].expected);
            if let Some(c) = &outcome.closest {
                let h = &outcome.hypotheses[c.index];
                f.sentence = format!(
                    "{}; the closest known mistake: {} (mean {:.1} steps)",
                    f.sentence,
                    h.sentence,
                    c.comparison.error.mean * 255.0
                );
                f.pictures.push(("closest".into(), expected_of(c.index)));
            }
        }
    }
    f
}

/// A state whose every fragment the student discards says nothing of how
/// the texel combines: E9's mistake hides it.
fn hidden_by_discards(base: StateFinding) -> StateFinding {
    let mut f = base.with(
        Verdict::NotJudged,
        "hidden by the mistake in E9: every fragment is discarded",
    );
    f.hidden_by = Some(Requirement::E9);
    f
}

/// Shots of a textured state: as it is, and the colour texture off,
/// with and without the highlight.
struct Textured {
    with: Taken,
    base: Taken,
    base_no_specular: Taken,
}

fn shoot_textured(
    camera: &mut Camera<'_>,
    spec: &StateSpec,
    normal: Option<bool>,
) -> Result<Textured, String> {
    let with = camera.shoot(
        spec,
        &Shot {
            normal,
            ..Shot::AS_IS
        },
    )?;
    let base = camera.shoot(
        spec,
        &Shot {
            no_color: true,
            normal,
            ..Shot::AS_IS
        },
    )?;
    let base_no_specular = camera.shoot(
        spec,
        &Shot {
            no_color: true,
            normal,
            ..Shot::terms(Terms::NoSpecular)
        },
    )?;
    Ok(Textured {
        with,
        base,
        base_no_specular,
    })
}

/// The combinations of texel and lighting the spec accepts, from the
/// student's pictures without the texture.
fn accepted_combinations(
    shots: &Textured,
    mask: &[bool],
    texel: &[Option<[f32; 4]>],
) -> [Hypothesis; 2] {
    let t = |i: usize| texel[i].unwrap_or([1.0; 4]);
    let base = shots.base.actual.rgb();
    let matte = shots.base_no_specular.actual.rgb();
    [
        hypothesis(
            "reference",
            Kind::Reference,
            "the texel multiplies the lit colour",
            predict(mask, |i| times(base[i], t(i))),
        ),
        hypothesis(
            "specular-after-texture",
            Kind::Accepted,
            "the texel multiplies ambient and diffuse, the specular is added after (accepted)",
            predict(mask, |i| {
                let m = times(matte[i], t(i));
                std::array::from_fn(|c| {
                    (m[c] + (base[i][c] - matte[i][c]).max(0.0)).clamp(0.0, 1.0)
                })
            }),
        ),
    ]
}

/// Judges E7 in its states.
pub(crate) fn judge_texture(camera: &mut Camera<'_>) -> Result<Vec<StateFinding>, String> {
    let mut findings = Vec::new();
    for spec in STATES
        .iter()
        .filter(|s| s.graded.contains(&Requirement::E7))
    {
        let base = StateFinding::new(spec, spec.name, Requirement::E7);
        let shots = shoot_textured(camera, spec, None)?;
        if empty(&shots.with.actual) && empty(&shots.base.actual) {
            let program = spec.program().label();
            findings.push(base.with(
                Verdict::DrewNothing,
                format!("the {program} program drew no pixel"),
            ));
            continue;
        }
        let scene = camera.model_scene(spec, &shots.with.frame)?;
        let Some(texture) = camera.color_map(spec) else {
            findings.push(base.with(Verdict::NotJudged, "the colour texture could not be read"));
            continue;
        };
        let texel = texels(&scene, texture, 0.0);
        let (both, mask) = compared(&scene, &shots.with, &texel, &shots.base.actual);
        let kept = scene.kept(&shots.with.depth);
        if !kept.contains(&Some(true)) {
            findings.push(hidden_by_discards(base));
            continue;
        }
        if !differ(&shots.with.actual, &shots.base.actual, Some(&both)) {
            let mut f = base.with(
                Verdict::NotImplemented,
                "the colour texture changes nothing in the student's picture",
            );
            f.name("no-colour-texture", "the colour texture changes nothing");
            f.pictures
                .push(("student".into(), shots.with.actual.clone()));
            findings.push(f);
            continue;
        }
        let t = |i: usize| texel[i].unwrap_or([1.0; 4]);
        let b = shots.base.actual.rgb();
        let [reference, after] = accepted_combinations(&shots, &mask, &texel);
        let hypotheses = vec![
            reference,
            after,
            hypothesis(
                "texel-replaces-colour",
                Kind::Mistake,
                "the texel replaces the lit colour: textured objects are unlit",
                predict(&both, |i| {
                    let x = t(i);
                    [x[0], x[1], x[2]]
                }),
            ),
            hypothesis(
                "texel-added",
                Kind::Mistake,
                "the texel is added to the lit colour instead of multiplying it",
                predict(&mask, |i| {
                    std::array::from_fn(|c| (b[i][c] + t(i)[c]).clamp(0.0, 1.0))
                }),
            ),
        ];
        let outcome = weigh(&shots.with.actual, hypotheses)?;
        let lighting = if spec.gouraud() {
            Requirement::E2
        } else {
            Requirement::E1
        };
        let saturated = (mask.iter().filter(|m| **m).count() < FEWEST).then_some(lighting);
        findings.push(conclude(base, &shots.with.actual, outcome, &[], saturated));
    }
    Ok(findings)
}

/// Judges E12 in its states.
pub(crate) fn judge_both(camera: &mut Camera<'_>) -> Result<Vec<StateFinding>, String> {
    let mut findings = Vec::new();
    for spec in STATES
        .iter()
        .filter(|s| s.graded.contains(&Requirement::E12))
    {
        let base = StateFinding::new(spec, spec.name, Requirement::E12);
        let bumped = shoot_textured(camera, spec, None)?;
        let flat = camera.shoot(
            spec,
            &Shot {
                no_color: true,
                normal: Some(false),
                ..Shot::AS_IS
            },
        )?;
        if empty(&bumped.with.actual) && empty(&bumped.base.actual) {
            findings.push(base.with(Verdict::DrewNothing, "the phong program drew no pixel"));
            continue;
        }
        let scene = camera.model_scene(spec, &bumped.with.frame)?;
        let covered = scene.covered();
        let (Some(texture), Some(normal_map)) = (camera.color_map(spec), camera.normal_map(spec))
        else {
            findings.push(base.with(Verdict::NotJudged, "a texture could not be read"));
            continue;
        };
        let texel = texels(&scene, texture, 0.0);
        let normal_texel = texels(&scene, &normal_map, 0.0);
        if !differ(&bumped.base.actual, &flat.actual, Some(&covered)) {
            let mut f = base.with(
                Verdict::NotImplemented,
                "the normal texture changes nothing in the student's picture",
            );
            f.name("no-bump", "the normal texture changes nothing");
            f.pictures
                .push(("student".into(), bumped.with.actual.clone()));
            findings.push(f);
            continue;
        }
        let kept = scene.kept(&bumped.with.depth);
        if !kept.contains(&Some(true)) {
            findings.push(hidden_by_discards(base));
            continue;
        }
        let (both, mask) = compared(&scene, &bumped.with, &texel, &bumped.base.actual);
        let t = |i: usize| texel[i].unwrap_or([1.0; 4]);
        let n = |i: usize| normal_texel[i].unwrap_or([1.0; 4]);
        let flat_rgb = flat.actual.rgb();
        let bumped_rgb = bumped.base.actual.rgb();
        let [reference, after] = accepted_combinations(&bumped, &mask, &texel);
        let hypotheses = vec![
            reference,
            after,
            hypothesis(
                "bump-ignored-with-colour",
                Kind::Mistake,
                "the normal texture has no effect when a colour texture is applied",
                predict(&mask, |i| times(flat_rgb[i], t(i))),
            ),
            hypothesis(
                "normal-texel-in-colour",
                Kind::Mistake,
                "the normal-map texel is multiplied into the colour",
                predict(&mask, |i| {
                    let tn: [f32; 4] = std::array::from_fn(|c| t(i)[c] * n(i)[c]);
                    times(bumped_rgb[i], tn)
                }),
            ),
            hypothesis(
                "colour-ignored-with-bump",
                Kind::Missing,
                "the colour texture is not applied when a normal texture is",
                predict(&mask, |i| bumped_rgb[i]),
            ),
            hypothesis(
                "texel-replaces-colour",
                Kind::Mistake,
                "the texel replaces the lit colour",
                predict(&both, |i| {
                    let x = t(i);
                    [x[0], x[1], x[2]]
                }),
            ),
        ];
        let outcome = weigh(&bumped.with.actual, hypotheses)?;
        let saturated = (mask.iter().filter(|m| **m).count() < FEWEST).then_some(Requirement::E11);
        findings.push(conclude(
            base,
            &bumped.with.actual,
            outcome,
            &[("texel-replaces-colour", Requirement::E7)],
            saturated,
        ));
    }
    Ok(findings)
}
