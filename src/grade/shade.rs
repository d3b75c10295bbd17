//! The CPU reference of a lit model under a [`Variant`]: lueur-shading's
//! formulas (Appendix D) with each knob able to turn one decision the
//! way a student's shader might. With every knob at the reference it is
//! lueur-shading's `Lighting::shade` operation for operation (a test
//! holds the two together), and the per-vertex and per-fragment paths
//! interpolate with the weights the rasteriser used.

use glam::{Mat3, Vec2, Vec3, Vec4};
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
            blinn: vars.utilise_blinn != 0,
            spot: vars.utilise_spot != 0,
            direct3d: vars.utilise_direct != 0,
            exponent: ls.spot_exponent,
            angle_deg: ls.spot_angle_deg,
            attenuation: [
                ls.constant_attenuation,
                ls.linear_attenuation,
                ls.quadratic_attenuation,
            ],
        }
    }

    fn spot_factor(&self, v: &Variant, light: &LightIn, l: Vec3) -> f32 {
        if v.is(Knob::SpotStyle, 2) {
            return 1.0;
        }
        let direct3d = self.direct3d != v.is(Knob::SpotStyle, 1);
        let axis = match v.get(Knob::SpotAxis) {
            1 => self.view3 * light.spot_world,
            2 => -light.spot_world,
            _ => self.view3 * -light.spot_world,
        };
        let cos_gamma = l.dot(normalize_or(axis, Vec3::ZERO));
        let angle = if v.is(Knob::SpotAngle, 1) {
            self.angle_deg
        } else {
            self.angle_deg.to_radians()
        };
        let cos_inner = angle.cos().max(0.0);
        let c = self.exponent.max(0.0);
        if direct3d {
            let cos_outer = if cos_inner > 0.0 {
                cos_inner.powf(1.01 + c / 2.0)
            } else {
                0.0
            };
            if cos_inner - cos_outer < lueur_shading::MIN_SMOOTHSTEP_WIDTH {
                return if cos_gamma > cos_inner { 1.0 } else { 0.0 };
            }
            if v.is(Knob::SpotEdges, 1) {
                smoothstep_any(cos_inner, cos_outer, cos_gamma)
            } else {
                smoothstep_any(cos_outer, cos_inner, cos_gamma)
            }
        } else if cos_gamma > cos_inner {
            if v.is(Knob::SpotExponent, 1) {
                1.0
            } else {
                cos_gamma.powf(c)
            }
        } else {
            0.0
        }
    }

    /// The lit colour at camera-space `pos` with normal `n` (as the
    /// shader has it, unit or not), unclamped, as its ambient-and-diffuse
    /// part and its specular part.
    pub(crate) fn shade(&self, v: &Variant, pos: Vec3, n: Vec3) -> (Vec4, Vec4) {
        let o = if v.is(Knob::ViewVector, 1) {
            Vec3::Z
        } else {
            normalize_or(-pos, Vec3::Z)
        };
        let mut lit = self.emission;
        if v.is(Knob::GlobalAmbient, 0) {
            lit += self.ambient * self.model_ambient;
        }
        let mut shine = Vec4::ZERO;
        let blinn = self.blinn != v.is(Knob::SpecularModel, 1);
        for light in &self.lights {
            let to_light = if v.is(Knob::LightSpace, 1) {
                light.world
            } else {
                light.camera
            } - pos;
            let unit = normalize_or(to_light, Vec3::ZERO);
            let l = if v.is(Knob::LightUnit, 1) {
                to_light
            } else {
                unit
            };
            let ambient = self.ambient * light.ambient;
            let mut diffuse = Vec4::ZERO;
            let mut specular = Vec4::ZERO;
            let n_dot_l = n.dot(l);
            if n_dot_l > 0.0 {
                diffuse = self.diffuse * light.diffuse * n_dot_l;
            }
            if n_dot_l > 0.0 || v.is(Knob::SpecularGate, 1) {
                let s = if blinn {
                    let h = if v.is(Knob::HalfVector, 1) {
                        l + o
                    } else {
                        normalize_or(l + o, n)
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
                self.spot_factor(v, light, unit)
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

/// The textures a state samples.
pub(crate) struct Textures<'a> {
    /// `laTextureCoul`, when `iTexCoul` is not 0.
    pub color: Option<&'a TextureData>,
    /// `laTextureNorm`, when `iTexNorm` is not 0.
    pub normal: Option<&'a TextureData>,
}

fn rgb(t: [f32; 4]) -> Vec3 {
    Vec3::new(t[0], t[1], t[2])
}

/// A lit colour before the texture, as a vertex or a fragment gives it:
/// the sum the shader keeps, and its two parts for a shader that adds
/// the specular after the texture.
#[derive(Clone, Copy, Debug)]
struct Lit {
    total: Vec4,
    lit: Vec4,
    shine: Vec4,
}

impl Lit {
    fn new((lit, shine): (Vec4, Vec4)) -> Self {
        Self {
            total: lit + shine,
            lit,
            shine,
        }
    }

    /// As a Gouraud vertex shader passes it on: clamped, unless the
    /// variant interpolates it unclamped.
    fn at_vertex(self, v: &Variant) -> Self {
        if v.is(Knob::VertexClamp, 1) {
            return self;
        }
        Self {
            total: self.total.clamp(Vec4::ZERO, Vec4::ONE),
            ..self
        }
    }

    fn mix(a: [(Self, f32); 3]) -> Self {
        let zero = Self::new((Vec4::ZERO, Vec4::ZERO));
        a.iter().fold(zero, |acc, (l, w)| Self {
            total: acc.total + l.total * *w,
            lit: acc.lit + l.lit * *w,
            shine: acc.shine + l.shine * *w,
        })
    }
}

/// The CPU reference of a model's state under variants.
pub(crate) struct ModelReference<'a> {
    spec: &'a StateSpec,
    scene: &'a ModelScene,
    lights: Lights,
    textures: Textures<'a>,
    slide: f32,
}

impl<'a> ModelReference<'a> {
    /// The reference of `scene`, lit as draw slot 0 of `frame` is.
    pub(crate) fn new(
        spec: &'a StateSpec,
        scene: &'a ModelScene,
        frame: &FrameData,
        textures: Textures<'a>,
    ) -> Self {
        let slot = frame.draws.first().map_or(0, |d| d.slot as usize);
        Self {
            spec,
            scene,
            lights: Lights::from_frame(frame, slot),
            slide: frame.vars.get(slot).map_or(0.0, |v| v.temps_glissement),
            textures,
        }
    }

    fn slid(&self, v: &Variant, uv: Vec2) -> Vec2 {
        let o = self.slide;
        uv + match v.get(Knob::Slide) {
            1 => Vec2::new(o, 0.0),
            2 => Vec2::new(0.0, -o),
            3 => Vec2::new(0.0, o),
            4 => Vec2::ZERO,
            _ => Vec2::new(-o, 0.0),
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

    fn bumped(&self, v: &Variant, n: Vec3, texel: Vec3) -> Vec3 {
        if self.textures.color.is_some() && v.is(Knob::Combine, 2) {
            return n;
        }
        let raw = (texel - Vec3::splat(0.5)) * 2.0;
        match v.get(Knob::Bump) {
            1 => normalize_or(n + raw, n),
            2 => n + normalize_or(raw, Vec3::ZERO),
            3 => normalize_or(n + normalize_or(texel, Vec3::ZERO), n),
            4 => n,
            _ => normalize_or(n + normalize_or(raw, Vec3::ZERO), n),
        }
    }

    /// The lit colour of each vertex, front and back, for the per-vertex path.
    fn vertex_colours(&self, v: &Variant) -> Vec<[Lit; 2]> {
        self.scene
            .vertices
            .iter()
            .map(|vx| {
                let n = Self::unit(v, vx.normal);
                [n, n * Self::flip(v, false)]
                    .map(|n| Lit::new(self.lights.shade(v, vx.pos, n)).at_vertex(v))
            })
            .collect()
    }

    /// The colour of a fragment, or `None` where it is discarded.
    fn fragment(&self, v: &Variant, f: &Fragment, vertices: Option<&[[Lit; 2]]>) -> Option<Vec4> {
        let uv = self.slid(v, f.uv);
        let normal_texel = self
            .textures
            .normal
            .map(|t| rgb(t.sample_bilinear(uv.x, uv.y)));
        let mut texel = self.textures.color.map(|t| t.sample_bilinear(uv.x, uv.y));
        if let (Some(t), Some(n), true) = (&mut texel, normal_texel, v.is(Knob::Combine, 3)) {
            *t = (Vec4::from(*t) * n.extend(1.0)).to_array();
        }
        if let Some(t) = texel {
            let dark = rgb(t).length() < 0.5;
            let discarded = match v.get(Knob::Discard) {
                1 => false,
                2 => !dark,
                _ => dark,
            };
            if discarded {
                return None;
            }
        }
        let lit = match vertices {
            Some(colours) => {
                let side = usize::from(!f.front && v.is(Knob::BackFaces, 1));
                Lit::mix(f.corners.map(|(i, w)| (colours[i as usize][side], w)))
            }
            None => {
                let mut n = Self::unit(v, f.normal) * Self::flip(v, f.front);
                if let Some(t) = normal_texel {
                    n = self.bumped(v, n, t);
                }
                Lit::new(self.lights.shade(v, f.pos, n))
            }
        };
        let total = lit.total;
        let clamp = |c: Vec4| c.clamp(Vec4::ZERO, Vec4::ONE);
        let mut colour = match texel.map(Vec4::from) {
            None => clamp(total),
            Some(t) => match v.get(Knob::TextureLight) {
                1 => clamp(total * t),
                2 => clamp(clamp(lit.lit) * t + lit.shine),
                3 => t,
                4 => clamp(total),
                _ => clamp(clamp(total) * t),
            },
        };
        if let (Some(_), Some(n)) = (texel, normal_texel) {
            if v.is(Knob::Combine, 1) {
                colour = clamp(colour * n.extend(1.0));
            }
        }
        Some(colour)
    }

    /// The picture under `v` and the pixels the model covers.
    pub(crate) fn picture(&self, v: &Variant) -> (Vec<[f32; 3]>, Vec<bool>) {
        let colours = self.per_vertex(v).then(|| self.vertex_colours(v));
        let vertices = colours.as_deref();
        let back = background();
        let pixels = self.scene.near.iter().enumerate().map(|(i, near)| {
            let Some(f) = near else {
                return (back, false);
            };
            let c = self.fragment(v, f, vertices).or_else(|| {
                let behind = self.scene.behind.as_ref()?.get(i).copied().flatten()?;
                (f.front).then_some(())?;
                self.fragment(v, &behind, vertices)
            });
            (c.unwrap_or(back), true)
        });
        let (colours, covered): (Vec<Vec4>, Vec<bool>) = pixels.unzip();
        (colours.iter().map(|c| [c.x, c.y, c.z]).collect(), covered)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lueur_core::gpu::{GpuLightModel, GpuMaterial, GpuVarsUnif};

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
        f.vars = vec![GpuVarsUnif {
            type_illumination: 1,
            utilise_blinn: blinn.into(),
            utilise_spot: spot.into(),
            utilise_direct: direct3d.into(),
            ..GpuVarsUnif::default()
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
                let (lit, shine) = ours.shade(&Variant::default(), pos, n);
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
        let pos = Vec3::new(0.0, 0.0, -25.0);
        let n = normalize_or(Vec3::new(0.2, 0.3, 1.0), Vec3::Z);
        let base = l.shade(&Variant::default(), pos, n);
        let no_ambient = l.shade(&Variant::default().with(Knob::GlobalAmbient, 1), pos, n);
        let d = base.0 - no_ambient.0;
        assert!((d.x - 0.06).abs() < 1e-6, "0.3 × 0.2 missing: {d}");
        assert_eq!(base.1, no_ambient.1);
    }
}
