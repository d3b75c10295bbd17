//! E1, E2 and E3: the lighting of each program and its highlight, each
//! judged on its own pictures. A state is drawn twice: without any
//! specular term (what E1 or E2 owns: the ambient terms, the diffuse
//! term, the normals and the vectors) and with the specular term alone
//! (E3's, drawn with each model: the state's and its twin with
//! `utiliseBlinn` toggled). One variant of the reference is fitted to
//! every picture of the program, since the program makes each decision
//! once; each decision is then told in the requirement it belongs to.
//!
//! E11 is judged here too: the bump is drawn without the highlight and
//! fitted with the lighting as the program's pictures established it.

use lueur_core::settings::{Illumination, NormalTexture, Specular};

use super::faults::{Kind, Knob, Terms, Variant};
use super::fit::{Case, Fit, Fitted, closest_single, explains, fit, measure};
use super::plan::{Requirement, STATES, StateSpec};
use super::scene::{Camera, ModelScene, Shot, Taken};
use super::shade::ModelReference;
use super::verdict::{
    Figure, StateFinding, Verdict, describe, differ, empty, for_difference, for_mistakes,
};
use crate::picture::{Picture, STEP};

/// What a program's lighting was found to be.
#[derive(Clone, Debug)]
pub(crate) struct ProgramFit {
    /// The variant found (the lighting's and the highlight's knobs).
    pub variant: Variant,
    /// Whether every picture without the highlight is explained.
    pub lighting_explained: bool,
}

impl ProgramFit {
    /// What is known of a program that does not build: nothing.
    pub(crate) fn unknown() -> Self {
        Self {
            variant: Variant::default(),
            lighting_explained: false,
        }
    }

    /// The lighting's knobs alone, to start a later fit from.
    pub(crate) fn lighting(&self) -> Variant {
        self.variant.only(|k| Knob::LIGHTING.contains(&k))
    }
}

/// The requirement a program's lighting is.
fn lighting_requirement(illumination: Illumination) -> Requirement {
    match illumination {
        Illumination::Gouraud => Requirement::E2,
        Illumination::Phong => Requirement::E1,
    }
}

fn program_name(illumination: Illumination) -> &'static str {
    match illumination {
        Illumination::Gouraud => "gouraud",
        Illumination::Phong => "phong",
    }
}

/// Whether a picture's model shows one colour only, where the
/// reference's varies: a program that does not light.
fn flat(actual: &Picture, expected: &Picture, covered: &[bool]) -> bool {
    let spread = |p: &Picture| {
        let px: Vec<[f32; 3]> = p
            .rgb()
            .iter()
            .zip(covered)
            .filter(|(_, c)| **c)
            .map(|(p, _)| *p)
            .collect();
        (0..3)
            .map(|c| {
                let lo = px.iter().map(|p| p[c]).fold(f32::INFINITY, f32::min);
                let hi = px.iter().map(|p| p[c]).fold(f32::NEG_INFINITY, f32::max);
                if px.is_empty() { 0.0 } else { hi - lo }
            })
            .fold(0.0f32, f32::max)
    };
    spread(actual) <= 2.0 * STEP && spread(expected) > 20.0 * STEP
}

/// The brightest channel of the covered pixels.
fn brightest(p: &Picture, covered: &[bool]) -> f32 {
    p.rgb()
        .iter()
        .zip(covered)
        .filter(|(_, c)| **c)
        .map(|(p, _)| p[0].max(p[1]).max(p[2]))
        .fold(0.0, f32::max)
}

/// A state's twin with the other specular model.
fn twin(spec: &StateSpec) -> StateSpec {
    StateSpec {
        specular: match spec.specular {
            Specular::Phong => Specular::Blinn,
            Specular::Blinn => Specular::Phong,
        },
        ..*spec
    }
}

fn twin_name(spec: &StateSpec) -> String {
    format!("{}+{}", spec.name, twin(spec).specular.label())
}

/// One picture of the program's fit.
struct Shown {
    spec: StateSpec,
    name: String,
    terms: Terms,
    taken: Taken,
    /// Index of the state's scene.
    scene: usize,
}

/// Whether departure `k` of `variant` changes case `case`'s picture.
fn shows(case: &mut Case<'_>, variant: &Variant, k: Knob) -> Result<bool, String> {
    if !case.relevant.contains(&k) {
        return Ok(false);
    }
    let with = (case.draw)(variant)?;
    let without = (case.draw)(&variant.with(k, 0))?;
    Ok(with
        .0
        .iter()
        .zip(&without.0)
        .any(|(a, b)| (0..3).any(|c| (a[c] - b[c]).abs() > 0.5 * STEP)))
}

fn sentences(spec: &StateSpec, shown: &[(Knob, u8, Kind)], kinds: &[Kind]) -> Vec<String> {
    shown
        .iter()
        .filter(|(_, _, kind)| kinds.contains(kind))
        .map(|(k, v, _)| k.sentence(*v, spec))
        .collect()
}

/// The finding of `requirement` in one case of a fit: `owned` the
/// departures it owns that show there.
fn finding_of(
    base: StateFinding,
    fitted: &Fitted,
    owned: &[(Knob, u8, Kind)],
    closest: Option<(String, Fitted)>,
    actual: &Picture,
) -> StateFinding {
    let mut f = base;
    f.figure = Some(Figure::pixels(&fitted.comparison));
    f.pictures.push(("student".into(), actual.clone()));
    f.pictures.push(("expected".into(), fitted.picture.clone()));
    let spec = f.spec;
    if explains(&fitted.comparison) {
        let wrong = sentences(&spec, owned, &[Kind::Mistake]);
        let missing = sentences(&spec, owned, &[Kind::Missing]);
        f.accepted = sentences(&spec, owned, &[Kind::Accepted]);
        for (k, v, kind) in owned {
            if matches!(kind, Kind::Mistake | Kind::Missing) {
                f.name(k.code(*v), k.sentence(*v, &spec));
            }
        }
        if !wrong.is_empty() {
            let codes: Vec<&str> = owned
                .iter()
                .filter(|(_, _, kind)| *kind == Kind::Mistake)
                .map(|(k, v, _)| k.code(*v))
                .collect();
            f.verdict = for_mistakes(&codes);
            f.sentence = wrong.join("; ");
        } else if !missing.is_empty() {
            f.verdict = Verdict::NotImplemented;
            f.sentence = missing.join("; ");
        }
        return f;
    }
    f.verdict = for_difference(&fitted.comparison);
    f.sentence = describe(actual, &fitted.expected);
    if let Some((what, c)) = closest {
        f.sentence = format!(
            "{}; the closest known mistake: {what} (mean {:.1} steps)",
            f.sentence,
            c.comparison.error.mean * 255.0
        );
        f.pictures.push(("closest".into(), c.picture));
    }
    f
}

/// Judges E1 or E2 (by `illumination`) and E3 in that program.
pub(crate) fn judge_lighting(
    camera: &mut Camera<'_>,
    illumination: Illumination,
) -> Result<(Vec<StateFinding>, ProgramFit), String> {
    let own = lighting_requirement(illumination);
    let specs: Vec<&StateSpec> = STATES.iter().filter(|s| s.graded.contains(&own)).collect();
    let mut scenes: Vec<ModelScene> = Vec::new();
    let mut shots: Vec<Shown> = Vec::new();
    for spec in &specs {
        let sf = camera.shoot(spec, &Shot::terms(Terms::NoSpecular))?;
        let so = camera.shoot(spec, &Shot::terms(Terms::SpecularOnly))?;
        let other = twin(spec);
        let tw = camera.shoot(
            spec,
            &Shot {
                specular: Some(other.specular),
                ..Shot::terms(Terms::SpecularOnly)
            },
        )?;
        scenes.push(camera.model_scene(spec, &sf.frame)?);
        let scene = scenes.len() - 1;
        for (spec, name, terms, taken) in [
            (**spec, spec.name.to_string(), Terms::NoSpecular, sf),
            (**spec, spec.name.to_string(), Terms::SpecularOnly, so),
            (other, twin_name(spec), Terms::SpecularOnly, tw),
        ] {
            shots.push(Shown {
                spec,
                name,
                terms,
                taken,
                scene,
            });
        }
    }
    let references: Vec<ModelReference<'_>> = shots
        .iter()
        .map(|s| ModelReference::new(&s.spec, &scenes[s.scene], &s.taken.frame, None))
        .collect();
    let knobs: Vec<Knob> = Knob::LIGHTING
        .iter()
        .chain(&Knob::SPECULAR)
        .copied()
        .collect();
    let mut cases: Vec<Case<'_>> = shots
        .iter()
        .zip(&references)
        .map(|(s, r)| Case {
            actual: &s.taken.actual,
            mask: None,
            relevant: knobs
                .iter()
                .copied()
                .filter(|k| k.relevant(&s.spec, s.terms))
                .collect(),
            draw: Box::new(move |v: &Variant| Ok(r.picture(v))),
        })
        .collect();
    let found: Fit = fit(&mut cases, &knobs, Variant::default())?;
    let lighting_explained = shots
        .iter()
        .enumerate()
        .filter(|(_, s)| s.terms == Terms::NoSpecular)
        .all(|(i, _)| found.explained(i));
    // Which departures show in which state (any of its pictures).
    let departures = found.variant.departures();
    let mut shown_in: Vec<Vec<(Knob, u8, Kind)>> = vec![Vec::new(); shots.len()];
    for (i, case) in cases.iter_mut().enumerate() {
        for &(k, v, kind) in &departures {
            if shows(case, &found.variant, k)? {
                shown_in[i].push((k, v, kind));
            }
        }
    }
    let mut findings = Vec::new();
    for (i, s) in shots.iter().enumerate() {
        let covered = scenes[s.scene].covered();
        let requirement = if s.terms == Terms::NoSpecular {
            own
        } else {
            Requirement::E3
        };
        let base = StateFinding::new(&s.spec, &s.name, requirement);
        let fitted = &found.cases[i];
        if empty(&s.taken.actual) {
            let program = program_name(illumination);
            findings.push(base.with(
                Verdict::DrewNothing,
                format!("the {program} program drew no pixel"),
            ));
            continue;
        }
        let lighting_case = (0..shots.len())
            .find(|&j| shots[j].scene == s.scene && shots[j].terms == Terms::NoSpecular);
        let lighting_explained = lighting_case.is_some_and(|j| found.explained(j));
        // A picture of one flat colour is not lit at all (a stub), even
        // where saturating mistakes would draw it; a picture no variant
        // explains may have no highlight where the lighting is right.
        let black = brightest(&s.taken.actual, &covered) <= 2.0 * STEP;
        // No highlight in either model: the term itself is missing.
        let twin_black = (0..shots.len())
            .filter(|&j| j != i && shots[j].scene == s.scene && shots[j].terms == s.terms)
            .all(|j| brightest(&shots[j].taken.actual, &covered) <= 2.0 * STEP);
        let flat_colour = flat(&s.taken.actual, &found.start[i].picture, &covered) && !black;
        if flat_colour || !explains(&fitted.comparison) {
            let (verdict, sentence, code) = if flat_colour {
                let program = program_name(illumination);
                (
                    Verdict::NotImplemented,
                    format!(
                        "the {program} program draws one flat colour: it does not light the model"
                    ),
                    "flat-colour",
                )
            } else if requirement == Requirement::E3
                && black
                && twin_black
                && lighting_explained
                && brightest(&found.start[i].picture, &covered) > 20.0 * STEP
            {
                (
                    Verdict::NotImplemented,
                    "no specular highlight at all: the specular term is missing".to_string(),
                    "no-specular-term",
                )
            } else {
                (Verdict::Pass, String::new(), "")
            };
            if verdict != Verdict::Pass {
                let mut f = base.with(verdict, sentence);
                let said = f.sentence.clone();
                f.name(code, said);
                f.pictures.push(("student".into(), s.taken.actual.clone()));
                f.pictures
                    .push(("expected".into(), found.start[i].picture.clone()));
                findings.push(f);
                continue;
            }
        }
        // A lighting decision shows in the state's pictures, with or
        // without the highlight; a highlight decision in its own.
        let owned: Vec<(Knob, u8, Kind)> = if requirement == own {
            let same_state: Vec<usize> = (0..shots.len())
                .filter(|&j| shots[j].scene == s.scene)
                .collect();
            let mut all: Vec<(Knob, u8, Kind)> = Vec::new();
            for j in same_state {
                for d in &shown_in[j] {
                    if d.0.owner(&s.spec) == own && !all.contains(d) {
                        all.push(*d);
                    }
                }
            }
            all
        } else {
            shown_in[i]
                .iter()
                .copied()
                .filter(|d| d.0.owner(&s.spec) == requirement)
                .collect()
        };
        if !explains(&fitted.comparison) && requirement == Requirement::E3 && !lighting_explained {
            let mut f = base.with(
                Verdict::NotJudged,
                format!("hidden by the mistake in {}", own.label()),
            );
            f.hidden_by = Some(own);
            f.figure = Some(Figure::pixels(&fitted.comparison));
            f.pictures.push(("student".into(), s.taken.actual.clone()));
            f.pictures.push(("expected".into(), fitted.picture.clone()));
            findings.push(f);
            continue;
        }
        let closest = if explains(&fitted.comparison) {
            None
        } else {
            let own_knobs: Vec<Knob> = knobs
                .iter()
                .copied()
                .filter(|k| k.owner(&s.spec) == requirement)
                .collect();
            let single = closest_single(
                std::slice::from_mut(&mut cases[i]),
                &own_knobs,
                found.variant,
            )?;
            single
                .filter(|(_, _, f)| f[0].comparison.error.mean < 0.9 * fitted.comparison.error.mean)
                .map(|(k, v, mut f)| (k.sentence(v, &s.spec), f.remove(0)))
        };
        findings.push(finding_of(base, fitted, &owned, closest, &s.taken.actual));
    }
    Ok((
        findings,
        ProgramFit {
            variant: found.variant,
            lighting_explained,
        },
    ))
}

/// Judges E11: the normal texture against the same state without it,
/// both drawn without the highlight, with the phong program's lighting.
pub(crate) fn judge_bump(
    camera: &mut Camera<'_>,
    phong: &ProgramFit,
) -> Result<Vec<StateFinding>, String> {
    let mut findings = Vec::new();
    for spec in STATES
        .iter()
        .filter(|s| s.graded.contains(&Requirement::E11))
    {
        let base = StateFinding::new(spec, spec.name, Requirement::E11);
        let on = camera.shoot(spec, &Shot::terms(Terms::NoSpecular))?;
        let off = camera.shoot(
            spec,
            &Shot {
                normal: Some(false),
                ..Shot::terms(Terms::NoSpecular)
            },
        )?;
        if empty(&on.actual) {
            findings.push(base.with(Verdict::DrewNothing, "the phong program drew no pixel"));
            continue;
        }
        let scene = camera.model_scene(spec, &on.frame)?;
        let covered = scene.covered();
        if !differ(&on.actual, &off.actual, Some(&covered)) {
            let mut f = base.with(
                Verdict::NotImplemented,
                "the normal texture changes nothing in the student's picture",
            );
            f.name("no-bump", "the normal texture changes nothing");
            f.pictures.push(("student".into(), on.actual.clone()));
            f.pictures.push(("without".into(), off.actual.clone()));
            findings.push(f);
            continue;
        }
        let map = camera.normal_map(spec);
        let flat_spec = StateSpec {
            normal: NormalTexture::None,
            ..*spec
        };
        let reference_on = ModelReference::new(spec, &scene, &on.frame, map.as_ref());
        let reference_off = ModelReference::new(&flat_spec, &scene, &off.frame, None);
        let start = phong.lighting();
        let turned = [Knob::Bump];
        let mut cases = [Case {
            actual: &on.actual,
            mask: None,
            relevant: Knob::ALL
                .into_iter()
                .filter(|k| k.relevant(spec, Terms::NoSpecular))
                .collect(),
            draw: Box::new(|v: &Variant| Ok(reference_on.picture(v))),
        }];
        let found = fit(&mut cases, &turned, start)?;
        let fitted = &found.cases[0];
        let owned: Vec<(Knob, u8, Kind)> = found
            .variant
            .departures()
            .into_iter()
            .filter(|d| d.0 == Knob::Bump)
            .collect();
        if explains(&fitted.comparison) {
            findings.push(finding_of(base, fitted, &owned, None, &on.actual));
            continue;
        }
        if !phong.lighting_explained {
            // The lighting has a mistake no variant explains: judge the
            // bump by what it changes, carried onto the student's own
            // picture without it.
            let (off_rgb, _) = reference_off.picture(&start);
            let mut judged = None;
            for value in 0..Knob::Bump.kinds().len() as u8 {
                let (on_rgb, covered_on) = reference_on.picture(&start.with(Knob::Bump, value));
                let expected: Vec<[f32; 3]> = (0..on_rgb.len())
                    .map(|i| {
                        let a = off.actual.rgb()[i];
                        std::array::from_fn(|c| {
                            (a[c] + on_rgb[i][c] - off_rgb[i][c]).clamp(0.0, 1.0)
                        })
                    })
                    .collect();
                let f = measure(&on.actual, (expected, covered_on), None)?;
                if explains(&f.comparison) {
                    judged = Some((value, f));
                    break;
                }
            }
            match judged {
                Some((value, f)) => {
                    let kind = Knob::Bump.kinds()[usize::from(value)];
                    let owned: Vec<(Knob, u8, Kind)> = if value == 0 {
                        Vec::new()
                    } else {
                        vec![(Knob::Bump, value, kind)]
                    };
                    let mut finding = finding_of(base, &f, &owned, None, &on.actual);
                    finding.accepted.push(
                        "judged on what the normal texture changes, the lighting's mistake (E1) \
                         aside"
                            .into(),
                    );
                    findings.push(finding);
                }
                None => {
                    let mut f = base.with(Verdict::NotJudged, "hidden by the mistake in E1");
                    f.hidden_by = Some(Requirement::E1);
                    f.figure = Some(Figure::pixels(&fitted.comparison));
                    f.pictures.push(("student".into(), on.actual.clone()));
                    f.pictures.push(("expected".into(), fitted.picture.clone()));
                    findings.push(f);
                }
            }
            continue;
        }
        let single = closest_single(&mut cases, &turned, start)?;
        let closest = single
            .filter(|(_, _, f)| f[0].comparison.error.mean < 0.9 * fitted.comparison.error.mean)
            .map(|(k, v, mut f)| (k.sentence(v, spec), f.remove(0)));
        findings.push(finding_of(base, fitted, &owned, closest, &on.actual));
    }
    Ok(findings)
}
