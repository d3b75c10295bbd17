//! Whether the grader's states can tell each mistake of the reference's
//! knobs: for each choice of each knob, how far its picture is from the
//! reference's in the states of the requirement it belongs to, drawn
//! with the shots the judges draw. A choice no state separates beyond
//! the match limits would pass unseen; the tests hold every mistake to
//! a state that shows it.

use std::sync::Arc;

use lueur_core::settings::Specular;

use super::faults::{Kind, Knob, Terms, Variant};
use super::plan::{Requirement, STATES, StateSpec};
use super::scene::{Assets, Camera, Shot};
use super::shade::ModelReference;
use super::{GradeError, GradeOptions};
use crate::app::{App, AppOptions};
use crate::picture::STEP;

/// How well the states separate one choice of one knob from the reference.
#[derive(Clone, Debug)]
pub struct Discerned {
    /// The knob.
    pub knob: Knob,
    /// Its choice.
    pub value: u8,
    /// How it counts.
    pub kind: Kind,
    /// The state that separates it best, if any state can show it.
    pub state: Option<&'static str>,
    /// The share of the model's pixels more than 3 steps off there.
    pub beyond: f64,
    /// The mean difference there, in 8-bit steps.
    pub mean_steps: f64,
}

impl Discerned {
    /// Whether the match limits cannot mistake it for the reference.
    pub fn told(&self) -> bool {
        let limits = super::fit::match_limits();
        self.beyond > 1.5 * limits.max_beyond_fraction
            || self.mean_steps > 1.5 * limits.max_mean * 255.0
    }
}

/// Whether a state shows its feature at all: the reference with the
/// requirement's switch on and off differ.
#[derive(Clone, Debug)]
pub struct Switch {
    /// The state.
    pub state: &'static str,
    /// The requirement whose switch it is.
    pub requirement: Requirement,
    /// The share of the model's pixels the switch moves by more than 3
    /// steps.
    pub changed: f64,
}

/// The share of covered pixels more than 3 steps apart, and the mean
/// difference in steps.
fn apart(a: &[[f32; 3]], b: &[[f32; 3]], covered: &[bool]) -> (f64, f64) {
    let (mut n, mut beyond, mut sum) = (0usize, 0usize, 0.0f64);
    for i in 0..a.len() {
        if !covered[i] {
            continue;
        }
        n += 1;
        let d = (0..3)
            .map(|c| (a[i][c] - b[i][c]).abs())
            .fold(0.0f32, f32::max);
        if d > 3.0 * STEP {
            beyond += 1;
        }
        sum += (0..3)
            .map(|c| f64::from((a[i][c] - b[i][c]).abs()))
            .sum::<f64>()
            / 3.0;
    }
    if n == 0 {
        return (0.0, 0.0);
    }
    (beyond as f64 / n as f64, sum / n as f64 * 255.0)
}

/// For each state of E3, E11 and E13, how much the reference changes
/// with the requirement's switch (Blinn, the normal texture, the spots).
pub fn switches(gl: Arc<glow::Context>, options: &GradeOptions) -> Result<Vec<Switch>, GradeError> {
    let app_options = AppOptions {
        assets_dir: options.assets_dir.clone(),
        ..AppOptions::default()
    };
    let mut app = App::new(Arc::clone(&gl), &app_options)?;
    app.res.light_model.two_side = false;
    let probe = lueur_gl::Probe::new(&gl).map_err(GradeError::Gl)?;
    let assets = Assets::load(&options.assets_dir);
    let mut camera = Camera::new(&mut app, &probe, &assets, options.size);
    let mut out = Vec::new();
    let gl_err = GradeError::Gl;
    for spec in STATES.iter().filter(|s| !s.terrain()) {
        let mut pairs: Vec<SwitchShots> = Vec::new();
        if spec.graded.contains(&Requirement::E11) {
            let flat = StateSpec {
                normal: lueur_core::settings::NormalTexture::None,
                short_normals: false,
                ..*spec
            };
            pairs.push((
                Requirement::E11,
                vec![(*spec, Shot::terms(Terms::NoSpecular))],
                vec![(
                    flat,
                    Shot {
                        normal: Some(false),
                        ..Shot::terms(Terms::NoSpecular)
                    },
                )],
            ));
        }
        if spec.graded.contains(&Requirement::E13) {
            let (on, off) = (0..3)
                .map(|j| {
                    let lone = Shot {
                        only_light: Some(j),
                        ..Shot::terms(Terms::Direct)
                    };
                    (
                        (
                            *spec,
                            Shot {
                                spots: Some(true),
                                ..lone
                            },
                        ),
                        (
                            StateSpec {
                                spots: None,
                                ..*spec
                            },
                            Shot {
                                spots: Some(false),
                                ..lone
                            },
                        ),
                    )
                })
                .unzip();
            pairs.push((Requirement::E13, on, off));
        }
        if spec.graded.contains(&Requirement::E3) {
            let twin = StateSpec {
                specular: match spec.specular {
                    Specular::Phong => Specular::Blinn,
                    Specular::Blinn => Specular::Phong,
                },
                ..*spec
            };
            pairs.push((
                Requirement::E3,
                vec![(*spec, Shot::terms(Terms::SpecularOnly))],
                vec![(
                    twin,
                    Shot {
                        specular: Some(twin.specular),
                        ..Shot::terms(Terms::SpecularOnly)
                    },
                )],
            ));
        }
        for (requirement, on, off) in pairs {
            let mut changed = 0.0f64;
            for ((a_spec, a_shot), (b_spec, b_shot)) in on.iter().zip(&off) {
                let a = camera.shoot(a_spec, a_shot).map_err(gl_err)?;
                let b = camera.shoot(b_spec, b_shot).map_err(gl_err)?;
                let scene = camera.model_scene(a_spec, &a.frame).map_err(gl_err)?;
                let map = camera.normal_map(a_spec);
                let ra = ModelReference::new(a_spec, &scene, &a.frame, map.as_ref());
                let rb = ModelReference::new(b_spec, &scene, &b.frame, None);
                let (pa, covered) = ra.picture(&Variant::default());
                let (pb, _) = rb.picture(&Variant::default());
                changed = changed.max(apart(&pa, &pb, &covered).0);
            }
            out.push(Switch {
                state: spec.name,
                requirement,
                changed,
            });
        }
    }
    Ok(out)
}

/// The shots a knob is judged on in a state.
fn shots_for(knob: Knob, spec: &StateSpec) -> Vec<(StateSpec, Shot)> {
    let lighting = Knob::LIGHTING.contains(&knob);
    let specular = Knob::SPECULAR.contains(&knob);
    let mut out = Vec::new();
    if knob == Knob::Bump && spec.graded.contains(&Requirement::E11) {
        out.push((*spec, Shot::terms(Terms::NoSpecular)));
    }
    if Knob::SPOT.contains(&knob) && spec.graded.contains(&Requirement::E13) {
        for j in 0..3 {
            out.push((
                *spec,
                Shot {
                    only_light: Some(j),
                    spots: Some(true),
                    ..Shot::terms(Terms::Direct)
                },
            ));
        }
    }
    let lit = spec.graded.contains(&Requirement::E1) || spec.graded.contains(&Requirement::E2);
    if lit && lighting {
        out.push((*spec, Shot::terms(Terms::NoSpecular)));
    }
    if lit && (lighting || specular) {
        out.push((*spec, Shot::terms(Terms::SpecularOnly)));
        let twin = StateSpec {
            specular: match spec.specular {
                Specular::Phong => Specular::Blinn,
                Specular::Blinn => Specular::Phong,
            },
            ..*spec
        };
        out.push((
            twin,
            Shot {
                specular: Some(twin.specular),
                ..Shot::terms(Terms::SpecularOnly)
            },
        ));
    }
    out
}

/// A requirement's switch in one state: the shots with it on and off.
type SwitchShots = (Requirement, Vec<(StateSpec, Shot)>, Vec<(StateSpec, Shot)>);

/// How far each knob's choices are from the reference in the grader's
/// states, drawn on the current context of `gl`.
pub fn discernment(
    gl: Arc<glow::Context>,
    options: &GradeOptions,
) -> Result<Vec<Discerned>, GradeError> {
    let app_options = AppOptions {
        assets_dir: options.assets_dir.clone(),
        ..AppOptions::default()
    };
    let mut app = App::new(Arc::clone(&gl), &app_options)?;
    app.res.light_model.two_side = false;
    let probe = lueur_gl::Probe::new(&gl).map_err(GradeError::Gl)?;
    let assets = Assets::load(&options.assets_dir);
    let size = options.size;
    let mut camera = Camera::new(&mut app, &probe, &assets, size);
    let mut out = Vec::new();
    for knob in Knob::ALL {
        for value in 1..knob.kinds().len() as u8 {
            let mut best = Discerned {
                knob,
                value,
                kind: knob.kinds()[usize::from(value)],
                state: None,
                beyond: 0.0,
                mean_steps: 0.0,
            };
            for spec in STATES {
                if spec.terrain() || !spec.graded.contains(&knob.owner(spec)) {
                    continue;
                }
                for (shown, shot) in shots_for(knob, spec) {
                    if !knob.relevant(&shown, shot.terms) {
                        continue;
                    }
                    let taken = camera.shoot(&shown, &shot).map_err(GradeError::Gl)?;
                    let scene = camera
                        .model_scene(&shown, &taken.frame)
                        .map_err(GradeError::Gl)?;
                    let map = camera.normal_map(&shown);
                    let r = ModelReference::new(&shown, &scene, &taken.frame, map.as_ref());
                    let (a, covered) = r.picture(&Variant::default());
                    let (b, _) = r.picture(&Variant::default().with(knob, value));
                    let (share, mean) = apart(&a, &b, &covered);
                    if share + mean / 100.0 > best.beyond + best.mean_steps / 100.0 {
                        best.state = Some(spec.name);
                        best.beyond = share;
                        best.mean_steps = mean;
                    }
                }
            }
            out.push(best);
        }
    }
    Ok(out)
}
