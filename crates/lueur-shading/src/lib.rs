//! The CPU reference of every lighting formula lueur's shaders use:
//! Phong and Blinn specular (Appendix D.1), the simplified and the
//! tangent-space bump (D.2), the OpenGL and Direct3D spots (D.3), with
//! the same guards as `shaders/lighting.glsl` against zero vectors,
//! `pow(0, 0)`, equal `smoothstep` edges, squared lengths that overflow,
//! and a specular term that would flip at grazing incidence.
//!
//! It computes `lighting.glsl`'s formulas with the same guards, in f32,
//! but it is written for reading, not as a line-by-line copy: the two
//! round differently here and there, so the picture tests compare a
//! rendered pixel with it at a tolerance of a couple of 8-bit steps, and
//! fail where the formulas part ways. Both looks are here: the course's, which lights the stored
//! 8-bit values, and sRGB-correct lighting, which decodes the colour
//! texels from sRGB, lights in linear space and encodes the result as the
//! sRGB framebuffer stores it ([`Lighting::shade_stored`]). It depends on
//! glam and on lueur-core's uniform-block mirrors and draw switches only:
//! no GL.
#![forbid(unsafe_code)]

use glam::{Mat3, Mat4, Vec3, Vec4};
use lueur_core::extract::FrameData;
use lueur_core::gpu::{GpuLightModel, GpuLightSource, GpuMaterial};
use lueur_core::settings::ColorSpace;
use lueur_core::switches::Switches;

/// Squared length under which a vector counts as zero
/// (`LUEUR_ZERO2` in the shaders).
pub const ZERO_LENGTH2: f32 = 1e-12;

/// Narrowest Direct3D soft edge, in cosine; narrower edges become a
/// hard step (`LUEUR_MIN_EDGE` in the shaders) since `smoothstep` with
/// equal edges is undefined.
pub const MIN_SMOOTHSTEP_WIDTH: f32 = 1e-6;

/// Width of the band of N·L above 0 over which a light's specular term
/// fades in (`LUEUR_GRAZING` in the shaders): at grazing incidence N·L is
/// zero give or take rounding, and a term that switched on at N·L > 0
/// would flip from pixel to pixel.
pub const GRAZING_FADE: f32 = 0.02;

/// The largest absolute component of `v`.
fn max_abs(v: Vec3) -> f32 {
    v.x.abs().max(v.y.abs()).max(v.z.abs())
}

/// `longueur`: `|v|` computed on `v` divided by its largest component, so
/// that a vector whose squared length overflows a float (a light 10²⁰
/// away) still has a length.
pub fn length_scaled(v: Vec3) -> f32 {
    let m = max_abs(v);
    if m > 0.0 {
        let u = v / m;
        m * u.dot(u).sqrt()
    } else {
        0.0
    }
}

/// `normaliserOu`: `v / |v|`, or `fallback` when `v` is (nearly) zero,
/// with `|v|` taken as [`length_scaled`] does.
pub fn normalize_or(v: Vec3, fallback: Vec3) -> Vec3 {
    let m = max_abs(v);
    if m > 0.0 {
        let u = v / m;
        let u2 = u.dot(u);
        // |v|² = m²·u², compared without forming m², which may overflow.
        if u2 > ZERO_LENGTH2 / m / m {
            return u * (1.0 / u2.sqrt());
        }
    }
    fallback
}

/// The factor of a light's specular term at `n_dot_l`: 0 at or below
/// grazing incidence, rising smoothly to 1 over [`GRAZING_FADE`].
pub fn grazing_factor(n_dot_l: f32) -> f32 {
    smoothstep(0.0, GRAZING_FADE, n_dot_l)
}

/// GLSL `reflect(i, n)`.
pub fn reflect(i: Vec3, n: Vec3) -> Vec3 {
    i - 2.0 * n.dot(i) * n
}

/// GLSL `smoothstep(e0, e1, x)` for `e0 < e1`.
pub fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A vector perpendicular to the unit vector `n`.
pub fn any_perpendicular(n: Vec3) -> Vec3 {
    let helper = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    normalize_or(n.cross(helper), Vec3::Z)
}

/// The spot factor of Appendix D.3 for `cos γ = L · D`.
///
/// OpenGL: `(cos γ)^c` inside the cone `cos γ > cos δ`, 0 outside.
/// Direct3D: `smoothstep(cos θouter, cos θinner, cos γ)` with
/// `cos θinner = cos δ` and `cos θouter = (cos δ)^(1.01 + c/2)`.
/// Guards: `cos δ` is clamped to `[0, 1]` (so 90° gives 0, not −4e−8 and
/// a NaN from `pow`), `c` to ≥ 0, an edge narrower than
/// [`MIN_SMOOTHSTEP_WIDTH`] is a hard step at `cos δ`, and `pow` only
/// ever sees a positive base.
pub fn spot_factor(cos_gamma: f32, angle_deg: f32, exponent: f32, direct3d: bool) -> f32 {
    let cos_delta = angle_deg.to_radians().cos().max(0.0);
    let c = exponent.max(0.0);
    if direct3d {
        let cos_inner = cos_delta;
        let cos_outer = if cos_delta > 0.0 {
            cos_delta.powf(1.01 + c / 2.0)
        } else {
            0.0
        };
        if cos_inner - cos_outer < MIN_SMOOTHSTEP_WIDTH {
            return if cos_gamma > cos_inner { 1.0 } else { 0.0 };
        }
        smoothstep(cos_outer, cos_inner, cos_gamma)
    } else if cos_gamma > cos_delta {
        cos_gamma.powf(c)
    } else {
        0.0
    }
}

/// Distance attenuation `1 / (kc + kl·d + kq·d²)`, never above 1: a light
/// touching the surface, or coefficients below 1, cannot amplify it to
/// infinity.
pub fn attenuation(constant: f32, linear: f32, quadratic: f32, distance: f32) -> f32 {
    1.0 / (constant + linear * distance + quadratic * distance * distance).max(1.0)
}

/// The spec's simplified bump (Appendix D.2):
/// `dN = normalize((texel − 0.5) × 2)`, `N = normalize(N + dN)`.
/// A mid-grey texel (zero dN) and `dN = −N` (zero sum) both keep `N`.
pub fn bump_simplified(n: Vec3, texel: Vec3) -> Vec3 {
    let dn = normalize_or((texel - Vec3::splat(0.5)) * 2.0, Vec3::ZERO);
    normalize_or(n + dn, n)
}

/// Tangent-space normal mapping: the texel, decoded to `[-1, 1]`, is
/// expressed in the frame (T, B, N) with T made orthogonal to N
/// (Gram–Schmidt) and `B = sign · N × T`. A degenerate tangent falls back
/// to any perpendicular; a zero result keeps `N`.
pub fn bump_tangent_space(n: Vec3, tangent: Vec3, sign: f32, texel: Vec3) -> Vec3 {
    let t = normalize_or(tangent - n * n.dot(tangent), any_perpendicular(n));
    let b = n.cross(t) * if sign < 0.0 { -1.0 } else { 1.0 };
    let d = texel * 2.0 - Vec3::ONE;
    normalize_or(Mat3::from_cols(t, b, n) * d, n)
}

/// The sRGB transfer function's decoding (IEC 61966-2-1): a stored value
/// in `[0, 1]` to linear light, what `SRGB8_ALPHA8` sampling returns.
pub fn srgb_to_linear(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB transfer function's encoding: linear light in `[0, 1]` to the
/// value an sRGB framebuffer stores (`GL_FRAMEBUFFER_SRGB`). Its slope is
/// 12.92 near black, so a small error in linear light is a larger one
/// once encoded there.
pub fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// One light as the shaders see it, in camera space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraLight {
    /// Ambient intensity.
    pub ambient: Vec4,
    /// Diffuse intensity.
    pub diffuse: Vec4,
    /// Specular intensity.
    pub specular: Vec4,
    /// `(matrVisu · position).xyz`.
    pub position: Vec3,
    /// `normalize(mat3(matrVisu) · −spotDirection)`.
    pub spot_direction: Vec3,
}

/// Everything the lighting reads from the four uniform blocks.
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    /// The lights, in camera space.
    pub lights: Vec<CameraLight>,
    /// `FrontMaterial`.
    pub material: GpuMaterial,
    /// `LightModel.ambient`.
    pub model_ambient: Vec4,
    /// `utiliseBlinn`.
    pub blinn: bool,
    /// `utiliseSpot`.
    pub spot: bool,
    /// `utiliseDirect`.
    pub direct3d: bool,
    /// `spotExponent`.
    pub spot_exponent: f32,
    /// `spotAngleOuverture`, degrees.
    pub spot_angle_deg: f32,
    /// Attenuation coefficients (constant, linear, quadratic).
    pub attenuation: [f32; 3],
    /// The course's look, or sRGB-correct lighting (the frame's
    /// `RenderConfig::color_space`).
    pub color_space: ColorSpace,
}

impl Lighting {
    /// Reads the blocks exactly as the shaders do, with `n` lights, and
    /// the draw's `switches`.
    pub fn from_blocks<const N: usize>(
        ls: &GpuLightSource<N>,
        n: usize,
        material: &GpuMaterial,
        light_model: &GpuLightModel,
        switches: &Switches,
        view: Mat4,
    ) -> Self {
        let view3 = Mat3::from_mat4(view);
        let lights = (0..n.min(N))
            .map(|j| CameraLight {
                ambient: Vec4::from(ls.ambient[j]),
                diffuse: Vec4::from(ls.diffuse[j]),
                specular: Vec4::from(ls.specular[j]),
                position: (view * Vec4::from(ls.position[j])).truncate(),
                spot_direction: normalize_or(
                    view3 * -Vec4::from(ls.spot_direction[j]).truncate(),
                    Vec3::ZERO,
                ),
            })
            .collect();
        Self {
            lights,
            material: *material,
            model_ambient: Vec4::from(light_model.ambient),
            blinn: switches.blinn,
            spot: switches.spot,
            direct3d: switches.direct3d,
            spot_exponent: ls.spot_exponent,
            spot_angle_deg: ls.spot_angle_deg,
            attenuation: [
                ls.constant_attenuation,
                ls.linear_attenuation,
                ls.quadratic_attenuation,
            ],
            color_space: ColorSpace::Course,
        }
    }

    /// The lighting of draw slot `slot` of an extracted frame: what its
    /// program reads from the uniform blocks, in the frame's colour space.
    pub fn from_frame(frame: &FrameData, slot: usize) -> Self {
        Self {
            color_space: frame.config.color_space,
            ..Self::from_blocks(
                &frame.light_source,
                frame.light_count,
                &frame.materials[slot],
                &frame.light_model,
                &frame.vars[slot].switches,
                frame.view,
            )
        }
    }

    /// A stored colour (a colour texel, or a pixel as an 8-bit target
    /// holds it) as linear light: decoded from sRGB in sRGB-correct
    /// lighting (alpha stays as stored), as stored in the course's look.
    /// Normal texels are data and never decoded.
    pub fn decode(&self, stored: Vec4) -> Vec4 {
        match self.color_space {
            ColorSpace::Course => stored,
            ColorSpace::Srgb => Vec4::new(
                srgb_to_linear(stored.x),
                srgb_to_linear(stored.y),
                srgb_to_linear(stored.z),
                stored.w,
            ),
        }
    }

    /// A lit colour as the target stores it: encoded to sRGB in
    /// sRGB-correct lighting (alpha stays linear), as computed in the
    /// course's look.
    pub fn encode(&self, lit: Vec4) -> Vec4 {
        match self.color_space {
            ColorSpace::Course => lit,
            ColorSpace::Srgb => Vec4::new(
                linear_to_srgb(lit.x),
                linear_to_srgb(lit.y),
                linear_to_srgb(lit.z),
                lit.w,
            ),
        }
    }

    /// The stored colour of a lit, textured pixel: the texel (stored)
    /// decoded, times the clamped lighting at `pos` with unit normal `n`,
    /// encoded. Without a texture the texel is white.
    pub fn shade_stored(&self, pos: Vec3, n: Vec3, stored_texel: Option<Vec4>) -> Vec4 {
        let texel = stored_texel.map_or(Vec4::ONE, |t| self.decode(t));
        self.encode(self.shade(pos, n) * texel)
    }

    /// The same lighting with only light `j` (for the additivity test).
    pub fn only_light(&self, j: usize) -> Self {
        Self {
            lights: self.lights.get(j).copied().into_iter().collect(),
            ..self.clone()
        }
    }

    /// Emission plus the global ambient term, which every light adds to.
    pub fn base(&self) -> Vec4 {
        Vec4::from(self.material.emission) + Vec4::from(self.material.ambient) * self.model_ambient
    }

    /// `calculerReflexion`: light `j`'s contribution at a point whose
    /// vector towards the light is `light_vec` (not normalised), for the
    /// unit normal `n` and the unit vector `o` towards the eye.
    pub fn light_term(&self, j: usize, light_vec: Vec3, n: Vec3, o: Vec3) -> Vec4 {
        let light = &self.lights[j];
        let m = &self.material;
        let l = normalize_or(light_vec, Vec3::ZERO);
        let mut color = Vec4::from(m.ambient) * light.ambient;
        let n_dot_l = n.dot(l);
        color += Vec4::from(m.diffuse) * light.diffuse * n_dot_l.max(0.0);
        let s = if self.blinn {
            normalize_or(l + o, n).dot(n)
        } else {
            reflect(-l, n).dot(o)
        };
        // s > 0 keeps pow away from pow(0, 0) and negative bases.
        if s > 0.0 {
            color += Vec4::from(m.specular)
                * light.specular
                * (s.powf(m.shininess.max(0.0)) * grazing_factor(n_dot_l));
        }
        let spot = if self.spot {
            spot_factor(
                l.dot(light.spot_direction),
                self.spot_angle_deg,
                self.spot_exponent,
                self.direct3d,
            )
        } else {
            1.0
        };
        let [kc, kl, kq] = self.attenuation;
        color * (spot * attenuation(kc, kl, kq, length_scaled(light_vec)))
    }

    /// `eclairage` before clamping, at camera-space `pos` with unit
    /// normal `n`.
    pub fn shade_unclamped(&self, pos: Vec3, n: Vec3) -> Vec4 {
        let o = normalize_or(-pos, Vec3::Z);
        let mut color = self.base();
        for (j, light) in self.lights.iter().enumerate() {
            color += self.light_term(j, light.position - pos, n, o);
        }
        color
    }

    /// `eclairage`: the lit colour, clamped to `[0, 1]` as the shaders do.
    pub fn shade(&self, pos: Vec3, n: Vec3) -> Vec4 {
        self.shade_unclamped(pos, n).clamp(Vec4::ZERO, Vec4::ONE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn setup() -> Lighting {
        Lighting {
            lights: vec![CameraLight {
                ambient: Vec4::splat(0.1),
                diffuse: Vec4::ONE,
                specular: Vec4::ONE,
                position: Vec3::new(0.0, 0.0, 10.0),
                spot_direction: Vec3::Z,
            }],
            material: GpuMaterial {
                emission: [0.0; 4],
                ambient: [0.3; 4],
                diffuse: [0.8; 4],
                specular: [1.0; 4],
                shininess: 90.0,
                _pad: [0.0; 3],
            },
            model_ambient: Vec4::splat(0.2),
            blinn: false,
            spot: false,
            direct3d: false,
            spot_exponent: 1.0,
            spot_angle_deg: 20.0,
            attenuation: [1.0, 0.0, 0.0],
            color_space: ColorSpace::Course,
        }
    }

    #[test]
    fn the_srgb_curve_decodes_and_encodes_both_ways() {
        assert!((srgb_to_linear(0.5) - 0.214_041).abs() < 1e-5);
        assert!((linear_to_srgb(0.5) - 0.735_357).abs() < 1e-5);
        assert_eq!(srgb_to_linear(0.0), 0.0);
        assert_eq!(linear_to_srgb(0.0), 0.0);
        assert!((srgb_to_linear(1.0) - 1.0).abs() < 1e-6);
        assert!((linear_to_srgb(1.0) - 1.0).abs() < 1e-6);
        let mut last = -1.0;
        for i in 0..=255 {
            let v = i as f32 / 255.0;
            let back = linear_to_srgb(srgb_to_linear(v));
            assert!((back - v).abs() < 1e-5, "{i}: {back}");
            assert!(srgb_to_linear(v) > last, "{i}: not increasing");
            last = srgb_to_linear(v);
        }
        // The two pieces meet: no jump where the curve changes formula.
        let (lo, hi) = (srgb_to_linear(0.04045), srgb_to_linear(0.040_451));
        assert!((hi - lo).abs() < 1e-6);
    }

    #[test]
    fn the_course_look_lights_the_stored_texel_and_srgb_the_decoded_one() {
        let mut l = setup();
        let (p, n) = (Vec3::new(1.0, 0.0, -20.0), Vec3::new(0.0, 0.6, 0.8));
        let texel = Vec4::new(0.5, 0.25, 1.0, 1.0);
        let lit = l.shade(p, n);
        assert!(lit.x < 0.99, "unclamped, so the test sees the texel: {lit}");
        assert_eq!(l.shade_stored(p, n, Some(texel)), lit * texel);
        assert_eq!(l.shade_stored(p, n, None), lit);
        l.color_space = ColorSpace::Srgb;
        let srgb = l.shade_stored(p, n, Some(texel));
        let expected = linear_to_srgb(lit.x * srgb_to_linear(0.5));
        assert!((srgb.x - expected).abs() < 1e-6);
        // Lighting in linear space and encoding brightens the mid-tones.
        assert!(srgb.x > lit.x * 0.5 && srgb.y > lit.y * 0.25);
        assert_eq!(srgb.w, lit.w * texel.w, "alpha is not encoded");
    }

    #[test]
    fn head_on_light_gives_ambient_diffuse_and_full_specular() {
        let l = setup();
        let c = l.shade_unclamped(Vec3::ZERO, Vec3::Z);
        // 0.3·0.2 + 0.3·0.1 + 0.8 + 1.0
        assert!((c.x - 1.89).abs() < 1e-5, "{c}");
    }

    #[test]
    fn phong_and_blinn_differ_off_axis() {
        let mut l = setup();
        l.lights[0].position = Vec3::new(5.0, 0.0, 10.0);
        let p = Vec3::new(0.0, 0.0, -20.0);
        let phong = l.shade_unclamped(p, Vec3::Z);
        l.blinn = true;
        let blinn = l.shade_unclamped(p, Vec3::Z);
        assert!(
            blinn.x > phong.x + 1e-3,
            "Blinn's lobe is wider: {blinn} vs {phong}"
        );
    }

    #[test]
    fn light_on_the_surface_gives_ambient_only() {
        let l = setup();
        let p = l.lights[0].position;
        let c = l.shade_unclamped(p, Vec3::Z);
        assert!(c.is_finite());
        assert!((c.x - (0.06 + 0.03)).abs() < 1e-6);
    }

    #[test]
    fn spot_guards_at_the_extremes() {
        for &angle in &[0.0, 0.001, 45.0, 89.9, 90.0] {
            for &c in &[0.0, 1.0, 100.0, 1e4] {
                for &cos_gamma in &[-1.0, -1e-7, 0.0, 1e-7, 0.5, 0.999_999, 1.0] {
                    for direct3d in [false, true] {
                        let f = spot_factor(cos_gamma, angle, c, direct3d);
                        assert!(
                            f.is_finite() && (0.0..=1.0).contains(&f),
                            "{angle} {c} {cos_gamma} {direct3d}: {f}"
                        );
                    }
                }
            }
        }
        // δ = 0: nothing off the axis is lit, in both styles.
        assert_eq!(spot_factor(0.99, 0.0, 1.0, false), 0.0);
        assert_eq!(spot_factor(0.99, 0.0, 1.0, true), 0.0);
        // δ = 90°: the front half-space is lit, the back is not.
        assert!(spot_factor(0.1, 90.0, 0.0, false) == 1.0);
        assert!(spot_factor(0.1, 90.0, 0.0, true) == 1.0);
        assert_eq!(spot_factor(-0.1, 90.0, 0.0, true), 0.0);
        // c = 0 (OpenGL): a flat disc of full intensity.
        assert_eq!(spot_factor(0.95, 20.0, 0.0, false), 1.0);
        // Direct3D is soft just outside δ, OpenGL is hard.
        let just_out = (20.5f32).to_radians().cos();
        assert_eq!(spot_factor(just_out, 20.0, 30.0, false), 0.0);
        assert!(spot_factor(just_out, 20.0, 30.0, true) > 0.0);
    }

    #[test]
    fn bump_guards() {
        let n = Vec3::Z;
        assert_eq!(bump_simplified(n, Vec3::splat(0.5)), n);
        assert_eq!(
            bump_simplified(n, Vec3::new(0.5, 0.5, 0.0)),
            n,
            "dN = −N keeps N"
        );
        let flat = bump_simplified(n, Vec3::new(0.5, 0.5, 1.0));
        assert!((flat - n).length() < 1e-6);
        let tilted = bump_tangent_space(n, Vec3::X, 1.0, Vec3::new(1.0, 0.5, 0.5));
        assert!((tilted - Vec3::X).length() < 1e-6);
        let degenerate = bump_tangent_space(n, Vec3::Z, 1.0, Vec3::new(0.7, 0.2, 0.9));
        assert!(degenerate.is_finite() && (degenerate.length() - 1.0).abs() < 1e-5);
        let zero = bump_tangent_space(n, Vec3::X, 1.0, Vec3::splat(0.5));
        assert_eq!(zero, n);
    }

    #[test]
    fn shininess_extremes_are_finite() {
        let mut l = setup();
        for s in [0.0, 1e-6, 1e6] {
            l.material.shininess = s;
            let c = l.shade_unclamped(Vec3::new(1.0, 2.0, -20.0), Vec3::new(0.0, 0.6, 0.8));
            assert!(c.is_finite(), "{s}: {c}");
        }
    }

    #[test]
    fn a_light_in_the_plane_of_the_surface_adds_only_its_ambient_whatever_the_rounding() {
        let mut l = setup();
        l.material.shininess = 2.0;
        let p = Vec3::new(0.0, 0.0, -20.0);
        let ambient = l.base() + Vec4::from(l.material.ambient) * l.lights[0].ambient;
        for blinn in [false, true] {
            l.blinn = blinn;
            // N·L of ±1e-7: the light exactly in the plane, after rounding.
            for z in [-2e-6, -1e-6, 0.0, 1e-6, 2e-6] {
                l.lights[0].position = Vec3::new(10.0, 0.0, -20.0 + z);
                let c = l.shade_unclamped(p, Vec3::Z);
                assert!((c - ambient).abs().max_element() < 1e-4, "{blinn} {z}: {c}");
            }
            // Moving the light out of the plane fades the highlight in
            // without a jump: no step between neighbours exceeds the slope.
            let mut last = ambient;
            for k in 1..=400 {
                let z = k as f32 * 0.001;
                l.lights[0].position = Vec3::new(10.0, 0.0, -20.0 + z);
                let c = l.shade_unclamped(p, Vec3::Z);
                assert!(
                    (c - last).abs().max_element() < 0.05,
                    "{blinn} {z}: {last} → {c}"
                );
                last = c;
            }
        }
        assert_eq!(grazing_factor(-1e-7), 0.0);
        assert_eq!(grazing_factor(GRAZING_FADE), 1.0);
        assert!(grazing_factor(1e-7) < 1e-9);
    }

    #[test]
    fn lengths_and_directions_survive_vectors_whose_square_overflows() {
        let huge = Vec3::new(0.0, 2e19, 0.0);
        assert!(huge.dot(huge).is_infinite(), "the case this guards against");
        assert_eq!(normalize_or(huge, Vec3::ZERO), Vec3::Y);
        assert!((length_scaled(Vec3::new(3e30, 4e30, 0.0)) / 5e30 - 1.0).abs() < 1e-6);
        assert_eq!(length_scaled(Vec3::ZERO), 0.0);
        assert_eq!(normalize_or(Vec3::splat(1e-7), Vec3::X), Vec3::X);
        assert_eq!(normalize_or(Vec3::new(1e-30, 0.0, 0.0), Vec3::X), Vec3::X);
        let just = normalize_or(Vec3::new(2e-6, 0.0, 0.0), Vec3::X * 7.0);
        assert!((just - Vec3::X).length() < 1e-6);
        // A light far above lights a face towards it as a light near above.
        let mut l = setup();
        let p = Vec3::new(0.0, 0.0, -20.0);
        l.lights[0].position = Vec3::new(0.0, 1e3, -20.0);
        let near = l.shade_unclamped(p, Vec3::Y);
        for y in [1e18, 2e19, 1e30] {
            l.lights[0].position = Vec3::new(0.0, y, -20.0);
            let far = l.shade_unclamped(p, Vec3::Y);
            assert!(
                (far - near).abs().max_element() < 1e-3,
                "{y}: {far} vs {near}"
            );
        }
    }

    #[test]
    fn attenuation_never_amplifies() {
        assert_eq!(attenuation(0.0, 0.0, 1.0, 0.0), 1.0);
        assert!((attenuation(1.0, 0.0, 1.0, 3.0) - 0.1).abs() < 1e-7);
    }
}
