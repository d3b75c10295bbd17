//! The CPU reference of a lit model under a [`Variant`]: lueur-shading's
//! formulas (Appendix D) with each knob able to turn one decision the
//! way a student's shader might. With every knob at the reference it is
//! lueur-shading's `Lighting::shade` operation for operation (a test
//! holds the two together), and the per-vertex and per-fragment paths
//! interpolate with the weights the rasteriser used.
//!
//! It draws the untextured states (the lighting, the highlight, the bump,
//! the spots in the Gouraud program); the textures' requirements are
//! judged from the student's own pictures.

use glam::{Mat3, Vec3, Vec4};
use lueur_core::extract::FrameData;
use lueur_mesh::TextureData;
use lueur_shading::{attenuation, normalize_or, reflect};

use super::faults::{Knob, Variant};
use super::plan::StateSpec;
use super::scene::{Fragment, ModelScene, background};

/// One light as the blocks give it.
#[derive(Clone, Copy, Debug)]
struct LightIn {
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
    /// `matrVisu · position`.
    camera: Vec3,
    /// `position` as given, world space.
    world: Vec3,
    /// `spotDirection`, world space.
    spot_world: Vec3,
}

/// What the lighting reads from the four blocks for one draw.
#[derive(Clone, Debug)]
pub(crate) struct Lights {
    lights: Vec<LightIn>,
    view3: Mat3,
    emission: Vec4,
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
    shininess: f32,
    model_ambient: Vec4,
    blinn: bool,
    spot: bool,
    direct3d: bool,
    exponent: f32,
    angle_deg: f32,
    attenuation: [f32; 3],
}

/// GLSL's `smoothstep`, whatever the order of its edges: with
/// `e0 > e1` it falls instead of rising, as a driver computes it.
fn smoothstep_any(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Where a fragment's vectors come from: the fragment alone, or (for a
/// shader that normalises them per vertex) the corners it interpolates.
#[derive(Clone, Copy)]
pub(crate) struct At {
    /// Camera-space position.
    pub pos: Vec3,
    /// The corners' camera-space positions and weights, for the
    /// per-vertex normalisation; `None` at a vertex.
    pub corners: Option<[(Vec3, f32); 3]>,
}

impl At {
    /// A vertex, or a fragment whose vectors are its own.
    pub(crate) fn point(pos: Vec3) -> Self {
        Self { pos, corners: None }
    }
}

impl Lights {
    /// The lighting of draw slot `slot` of a frame.
    pub(crate) fn from_frame(frame: &FrameData, slot: usize) -> Self {
        let ls = &frame.light_source;
        let m = frame.materials.get(slot).copied().unwrap_or_default();
        let vars = frame.vars.get(slot).copied().unwrap_or_default();
        let lights = (0..frame.light_count.min(ls.position.len()))
            .map(|j| LightIn {
                ambient: Vec4::from(ls.ambient[j]),
                diffuse: Vec4::from(ls.diffuse[j]),
                specular: Vec4::from(ls.specular[j]),
                camera: (frame.view * Vec4::from(ls.position[j])).truncate(),
                world: Vec4::from(ls.position[j]).truncate(),
                spot_world: Vec4::from(ls.spot_direction[j]).truncate(),
            })
            .collect();
        Self {
            lights,
            view3: Mat3::from_mat4(frame.view),
            emission: Vec4::from(m.emission),
            ambient: Vec4::from(m.ambient),
            diffuse: Vec4::from(m.diffuse),
            specular: Vec4::from(m.specular),
            shininess: m.shininess,
            model_ambient: Vec4::from(frame.light_model.ambient),
            blinn: vars.switches.blinn,
            spot: vars.switches.spot,
            direct3d: vars.switches.direct3d,
            exponent: ls.spot_exponent,
            angle_deg: ls.spot_angle_deg,
            attenuation: [
                ls.constant_attenuation,
                ls.linear_attenuation,
                ls.quadratic_attenuation,
            ],
        }
    }

    /// The direction from `pos` to light `j` as the variant takes it
    /// (world or camera space), not normalised.
    fn to_light(&self, v: &Variant, j: usize, pos: Vec3) -> Vec3 {
        let light = &self.lights[j];
        if v.is(Knob::LightSpace, 1) {
            light.world - pos
        } else {
            light.camera - pos
        }
    }

    /// The unit direction to light `j` at `at`.
    fn light_unit(&self, v: &Variant, j: usize, at: &At) -> Vec3 {
        match at.corners {
            Some(corners) if !v.is(Knob::LightVertexUnit, 0) => {
                let mixed = corners.iter().fold(Vec3::ZERO, |acc, &(p, w)| {
                    acc + normalize_or(self.to_light(v, j, p), Vec3::ZERO) * w
                });
                if v.is(Knob::LightVertexUnit, 1) {
                    normalize_or(mixed, Vec3::ZERO)
                } else {
                    mixed
                }
            }
            _ => normalize_or(self.to_light(v, j, at.pos), Vec3::ZERO),
        }
    }

    /// Light `j`'s spot factor at `pos` with normal `n`, the unit
    /// direction to the light being `l`.
    pub(crate) fn spot_factor(&self, v: &Variant, j: usize, l: Vec3, n: Vec3) -> f32 {
        let light = &self.lights[j];
        match v.get(Knob::SpotStyle) {
            2 => return 1.0,
            3 => return 0.0,
            _ => {}
        }
        let direct3d = match v.get(Knob::SpotStyle) {
            1 => !self.direct3d,
            4 => false,
            5 => true,
            _ => self.direct3d,
        };
        let raw_axis = match v.get(Knob::SpotAxis) {
            1 => self.view3 * light.spot_world,
            2 => -light.spot_world,
            _ => self.view3 * -light.spot_world,
        };
        let axis = if v.is(Knob::SpotAxisUnit, 1) {
            raw_axis
        } else {
            normalize_or(raw_axis, Vec3::ZERO)
        };
        if v.is(Knob::SpotBackCut, 1) && axis.dot(n) < 0.0 {
            return 0.0;
        }
        let cos_gamma = l.dot(axis);
        let angle = if v.is(Knob::SpotAngle, 1) {
            self.angle_deg
        } else {
            self.angle_deg.to_radians()
        };
        let cos_inner = angle.cos().max(0.0);
        let c = self.exponent.max(0.0);
        if direct3d {
            let exponent = if v.is(Knob::SpotOuter, 1) {
                (1.01 + c) / 2.0
            } else {
                1.01 + c / 2.0
            };
            let cos_outer = if cos_inner > 0.0 {
                cos_inner.powf(exponent)
            } else {
                0.0
            };
            let f = if cos_inner - cos_outer < lueur_shading::MIN_SMOOTHSTEP_WIDTH {
                if cos_gamma > cos_inner { 1.0 } else { 0.0 }
            } else if v.is(Knob::SpotEdges, 1) {
                smoothstep_any(cos_inner, cos_outer, cos_gamma)
            } else {
                smoothstep_any(cos_outer, cos_inner, cos_gamma)
            };
            if v.is(Knob::SpotExponent, 2) {
                f * cos_gamma.max(0.0).powf(c)
            } else {
                f
            }
        } else if cos_gamma > cos_inner {
            if v.is(Knob::SpotExponent, 1) {
                1.0
            } else {
                cos_gamma.max(0.0).powf(c)
            }
        } else {
            0.0
        }
    }

    /// Light `j`'s spot factor at a fragment as the reference sees it:
    /// the unit direction to the light (as the variant takes it) and the
    /// unit normal there.
    pub(crate) fn spot_factor_at(&self, v: &Variant, j: usize, at: &At, n: Vec3) -> f32 {
        let l = self.light_unit(v, j, at);
        self.spot_factor(v, j, l, normalize_or(n, Vec3::Z))
    }

    /// The lit colour at `at` with normal `n` (as the shader has it, unit
    /// or not), unclamped, as its ambient-and-diffuse part and its
    /// specular part.
    pub(crate) fn shade(&self, v: &Variant, at: &At, n: Vec3) -> (Vec4, Vec4) {
        let pos = at.pos;
        let o = match at.corners {
            _ if v.is(Knob::ViewVector, 1) => Vec3::Z,
            Some(corners) if !v.is(Knob::ViewVertexUnit, 0) => {
                let mixed = corners.iter().fold(Vec3::ZERO, |acc, &(p, w)| {
                    acc + normalize_or(-p, Vec3::Z) * w
                });
                if v.is(Knob::ViewVertexUnit, 1) {
                    normalize_or(mixed, Vec3::Z)
                } else {
                    mixed
                }
            }
            _ => normalize_or(-pos, Vec3::Z),
        };
        let mut lit = self.emission;
        if v.is(Knob::GlobalAmbient, 0) {
            lit += self.ambient * self.model_ambient;
        }
        let mut shine = Vec4::ZERO;
        let blinn = match v.get(Knob::SpecularModel) {
            1 => !self.blinn,
            2 => false,
            3 => true,
            _ => self.blinn,
        };
        for (j, light) in self.lights.iter().enumerate() {
            let to_light = self.to_light(v, j, pos);
            let unit = self.light_unit(v, j, at);
            let l = if v.is(Knob::LightUnit, 1) {
                to_light
            } else {
                unit
            };
            let ambient = if v.is(Knob::LightAmbient, 1) {
                Vec4::ZERO
            } else {
                self.ambient * light.ambient
            };
            let mut diffuse = Vec4::ZERO;
            let mut specular = Vec4::ZERO;
            let n_dot_l = n.dot(l);
            if n_dot_l > 0.0 {
                diffuse = self.diffuse * light.diffuse * n_dot_l;
            }
            if n_dot_l > 0.0 || v.is(Knob::SpecularGate, 1) {
                let s = if blinn {
                    let h = match v.get(Knob::HalfVector) {
                        1 => l + o,
                        2 => normalize_or(l - o, n),
                        _ => normalize_or(l + o, n),
                    };
                    h.dot(n)
                } else {
                    let incident = if v.is(Knob::ReflectSign, 1) { l } else { -l };
                    reflect(incident, n).dot(o)
                };
                if s > 0.0 {
                    specular = self.specular * light.specular * s.powf(self.shininess.max(0.0));
                }
            }
            let f = if self.spot {
                self.spot_factor(v, j, unit, normalize_or(n, Vec3::Z))
            } else {
                1.0
            };
            let [kc, kl, kq] = self.attenuation;
            let a = attenuation(kc, kl, kq, to_light.length());
            let ambient_f = if v.is(Knob::SpotAmbient, 1) { 1.0 } else { f };
            lit += (ambient * ambient_f + diffuse * f) * a;
            shine += specular * (f * a);
        }
        (lit, shine)
    }
}

fn rgb(t: [f32; 4]) -> Vec3 {
    Vec3::new(t[0], t[1], t[2])
}

/// The CPU reference of a model's untextured state under variants.
pub(crate) struct ModelReference<'a> {
    spec: &'a StateSpec,
    scene: &'a ModelScene,
    lights: Lights,
    normal_map: Option<&'a TextureData>,
}

impl<'a> ModelReference<'a> {
    /// The reference of `scene`, lit as draw slot 0 of `frame` is, with
    /// the normal map `normal_map` when the frame applies one.
    pub(crate) fn new(
        spec: &'a StateSpec,
        scene: &'a ModelScene,
        frame: &FrameData,
        normal_map: Option<&'a TextureData>,
    ) -> Self {
        let slot = frame.draws.first().map_or(0, |d| d.slot as usize);
        let applied = frame
            .vars
            .get(slot)
            .is_some_and(|v| v.switches.normal_texture);
        Self {
            spec,
            scene,
            lights: Lights::from_frame(frame, slot),
            normal_map: normal_map.filter(|_| applied),
        }
    }

    fn per_vertex(&self, v: &Variant) -> bool {
        self.spec.gouraud() != v.is(Knob::Interpolation, 1)
    }

    fn unit(v: &Variant, n: Vec3) -> Vec3 {
        if v.is(Knob::NormalUnit, 1) {
            n
        } else {
            normalize_or(n, Vec3::Z)
        }
    }

    fn flip(v: &Variant, front: bool) -> f32 {
        if !front && v.is(Knob::BackFaces, 1) {
            -1.0
        } else {
            1.0
        }
    }

    /// The normal a fragment is lit with: unit (unless the variant says
    /// otherwise), flipped on back faces where accepted, bumped by the
    /// normal map.
    fn fragment_normal(&self, v: &Variant, f: &Fragment) -> Vec3 {
        let flip = Self::flip(v, f.front);
        // Normalised at the corners only, then interpolated as it is.
        let per_vertex = || {
            f.corners.iter().fold(Vec3::ZERO, |acc, &(i, w)| {
                acc + normalize_or(self.scene.vertices[i as usize].normal, Vec3::Z) * w
            })
        };
        let unit = if v.is(Knob::NormalUnit, 2) {
            per_vertex()
        } else {
            Self::unit(v, f.normal)
        };
        let Some(map) = self.normal_map else {
            return unit * flip;
        };
        let texel = rgb(map.sample_bilinear(f.uv.x, f.uv.y));
        let raw = (texel - Vec3::splat(0.5)) * 2.0;
        if v.is(Knob::Bump, 5) {
            let n = f.normal * flip;
            return normalize_or(n + normalize_or(raw, Vec3::ZERO), n);
        }
        let n = unit * flip;
        match v.get(Knob::Bump) {
            1 => normalize_or(n + raw, n),
            2 => n + normalize_or(raw, Vec3::ZERO),
            3 => normalize_or(n + normalize_or(texel, Vec3::ZERO), n),
            4 => n,
            _ => normalize_or(n + normalize_or(raw, Vec3::ZERO), n),
        }
    }

    /// The colour of each vertex, front and back, for the per-vertex
    /// path: clamped at the vertex unless the variant interpolates it
    /// unclamped.
    fn vertex_colours(&self, v: &Variant) -> Vec<[Vec4; 2]> {
        self.scene
            .vertices
            .iter()
            .map(|vx| {
                let n = Self::unit(v, vx.normal);
                [n, n * Self::flip(v, false)].map(|n| {
                    let (lit, shine) = self.lights.shade(v, &At::point(vx.pos), n);
                    let total = lit + shine;
                    if v.is(Knob::VertexClamp, 1) {
                        total
                    } else {
                        total.clamp(Vec4::ZERO, Vec4::ONE)
                    }
                })
            })
            .collect()
    }

    fn fragment(&self, v: &Variant, f: &Fragment, colours: Option<&[[Vec4; 2]]>) -> Vec4 {
        let total = match colours {
            Some(colours) => {
                let side = usize::from(!f.front && v.is(Knob::BackFaces, 1));
                f.corners.iter().fold(Vec4::ZERO, |acc, &(i, w)| {
                    acc + colours[i as usize][side] * w
                })
            }
            None => {
                let n = self.fragment_normal(v, f);
                let corners = f
                    .corners
                    .map(|(i, w)| (self.scene.vertices[i as usize].pos, w));
                let at = At {
                    pos: f.pos,
                    corners: Some(corners),
                };
                let (lit, shine) = self.lights.shade(v, &at, n);
                lit + shine
            }
        };
        total.clamp(Vec4::ZERO, Vec4::ONE)
    }

    /// The picture under `v` and the pixels the model covers.
    pub(crate) fn picture(&self, v: &Variant) -> (Vec<[f32; 3]>, Vec<bool>) {
        let colours = self.per_vertex(v).then(|| self.vertex_colours(v));
        let back = background();
        self.scene
            .near
            .iter()
            .map(|near| match near {
                None => ([back.x, back.y, back.z], false),
                Some(f) => {
                    let c = self.fragment(v, f, colours.as_deref());
                    ([c.x, c.y, c.z], true)
                }
            })
            .unzip()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lueur_core::gpu::{GpuLightModel, GpuMaterial};
    use lueur_core::settings::Illumination;
    use lueur_core::switches::{DrawVars, Switches};

    fn frame(blinn: bool, spot: bool, direct3d: bool) -> FrameData {
        let mut f = FrameData::default();
        f.view = lueur_core::Camera::default().view();
        f.light_count = 3;
        f.materials = vec![GpuMaterial {
            emission: [0.0, 0.0, 0.0, 1.0],
            ambient: [0.3, 0.3, 0.3, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [1.0; 4],
            shininess: 90.0,
            _pad: [0.0; 3],
        }];
        f.vars = vec![DrawVars {
            switches: Switches {
                illumination: Illumination::Phong,
                blinn,
                spot,
                direct3d,
                ..Switches::default()
            },
            ..DrawVars::default()
        }];
        f.light_model = GpuLightModel {
            ambient: [0.2, 0.2, 0.2, 1.0],
            ..GpuLightModel::default()
        };
        for (j, (light, s)) in lueur_core::scene::tp_lights().iter().enumerate() {
            f.light_source.ambient[j] = light.ambient.to_array();
            f.light_source.diffuse[j] = light.diffuse.to_array();
            f.light_source.specular[j] = light.specular.to_array();
            f.light_source.position[j] = light.position.to_array();
            f.light_source.spot_direction[j] = s.direction.extend(0.0).to_array();
        }
        f
    }

    #[test]
    fn the_reference_variant_is_lueur_shading_s_formula() {
        let mut rng = 1u32;
        let mut next = || {
            rng = rng.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (rng >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
        };
        for (blinn, spot, direct3d) in [
            (false, false, false),
            (true, true, false),
            (false, true, true),
        ] {
            let f = frame(blinn, spot, direct3d);
            let ours = Lights::from_frame(&f, 0);
            let theirs = lueur_shading::Lighting::from_frame(&f, 0);
            for _ in 0..2000 {
                let pos = Vec3::new(next() * 6.0, next() * 6.0, -30.0 + next() * 6.0);
                let n = normalize_or(Vec3::new(next(), next(), next()), Vec3::Z);
                // lueur fades the specular term in over the last
                // GRAZING_FADE of N·L; the course's rule, which students
                // write and the grader expects, cuts it at N·L = 0.
                let grazing = ours.lights.iter().any(|l| {
                    let n_dot_l = n.dot(normalize_or(l.camera - pos, Vec3::ZERO));
                    n_dot_l > 0.0 && n_dot_l < lueur_shading::GRAZING_FADE
                });
                if grazing {
                    continue;
                }
                let (lit, shine) = ours.shade(&Variant::default(), &At::point(pos), n);
                let expected = theirs.shade_unclamped(pos, n);
                // Float rounding, relative to the unclamped sum (up to ~6).
                let tolerance = 1e-5 * expected.abs().max_element().max(1.0);
                assert!(
                    (lit + shine - expected).abs().max_element() < tolerance,
                    "{pos} {n}: {} vs {expected}",
                    lit + shine
                );
            }
        }
    }

    #[test]
    fn swapped_smoothstep_edges_invert_the_ramp() {
        assert_eq!(smoothstep_any(0.9, 0.95, 0.96), 1.0);
        assert_eq!(smoothstep_any(0.95, 0.9, 0.96), 0.0);
        assert!((smoothstep_any(0.95, 0.9, 0.925) - 0.5).abs() < 1e-6);
    }

    #[test]
    fn a_knob_changes_the_colour_it_names() {
        let f = frame(false, false, false);
        let l = Lights::from_frame(&f, 0);
        let at = At::point(Vec3::new(0.0, 0.0, -25.0));
        let n = normalize_or(Vec3::new(0.2, 0.3, 1.0), Vec3::Z);
        let base = l.shade(&Variant::default(), &at, n);
        let no_ambient = l.shade(&Variant::default().with(Knob::GlobalAmbient, 1), &at, n);
        let d = base.0 - no_ambient.0;
        assert!((d.x - 0.06).abs() < 1e-6, "0.3 × 0.2 missing: {d}");
        assert_eq!(base.1, no_ambient.1);
        let no_light_ambient = l.shade(&Variant::default().with(Knob::LightAmbient, 1), &at, n);
        let d = base.0 - no_light_ambient.0;
        assert!(
            (d.x - 0.3 * 0.5).abs() < 1e-6,
            "0.3 × (0.3 + 0.1 + 0.1): {d}"
        );
    }

    #[test]
    fn the_spot_stub_and_the_back_cut_darken_what_they_name() {
        let f = frame(false, true, false);
        let l = Lights::from_frame(&f, 0);
        let v = Variant::default();
        // D points from the lit surface back to the light, as L does.
        let axis = -(l.view3 * l.lights[0].spot_world).normalize();
        // On the spot's axis, facing the light: lit; facing away: cut.
        assert!(l.spot_factor(&v, 0, axis, axis) > 0.99);
        let cut = v.with(Knob::SpotBackCut, 1);
        assert_eq!(l.spot_factor(&cut, 0, axis, -axis), 0.0);
        assert!(l.spot_factor(&cut, 0, axis, axis) > 0.99);
        assert_eq!(
            l.spot_factor(&v.with(Knob::SpotStyle, 3), 0, axis, axis),
            0.0
        );
    }
}
