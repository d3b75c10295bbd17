//! std140 mirrors of the four uniform blocks of the spec: `LightSource`,
//! `FrontMaterial`, `LightModel` and `varsUnif`.
//!
//! Only `f32`, `i32`, `u32` and 16-byte arrays appear, a `vec3` is four
//! floats, a GLSL `bool` is a `u32`, and every offset is asserted at
//! compile time beside its struct; a GL test compares them with the
//! driver's `UNIFORM_OFFSET` and `UNIFORM_BLOCK_DATA_SIZE`.

use std::mem::{offset_of, size_of};

use bytemuck::{Pod, Zeroable};

/// The most lights a scene may declare (the TP scene has 3).
pub const MAX_LIGHTS: usize = 8;

/// The TP's number of lights.
pub const TP_LIGHTS: usize = 3;

/// `LightSource` with `N` lights.
// NOTE: must match the `LightSourceParameters` block in shaders/lighting.glsl,
// whose arrays are sized by the injected `NB_LUMIERES`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GpuLightSource<const N: usize = TP_LIGHTS> {
    /// `vec4 ambient[N]`.
    pub ambient: [[f32; 4]; N],
    /// `vec4 diffuse[N]`.
    pub diffuse: [[f32; 4]; N],
    /// `vec4 specular[N]`.
    pub specular: [[f32; 4]; N],
    /// `vec4 position[N]`, world space.
    pub position: [[f32; 4]; N],
    /// `vec3 spotDirection[N]`, world space; std140 pads each array
    /// element to 16 bytes, so the fourth float is padding.
    pub spot_direction: [[f32; 4]; N],
    /// `float spotExponent`.
    pub spot_exponent: f32,
    /// `float spotAngleOuverture`, degrees.
    pub spot_angle_deg: f32,
    /// `float constantAttenuation`.
    pub constant_attenuation: f32,
    /// `float linearAttenuation`.
    pub linear_attenuation: f32,
    /// `float quadraticAttenuation`.
    pub quadratic_attenuation: f32,
    /// The block's size is rounded up to a multiple of 16 bytes.
    pub _pad: [f32; 3],
}

const _: () = {
    type L = GpuLightSource<TP_LIGHTS>;
    assert!(offset_of!(L, ambient) == 0);
    assert!(offset_of!(L, diffuse) == 48);
    assert!(offset_of!(L, specular) == 96);
    assert!(offset_of!(L, position) == 144);
    assert!(offset_of!(L, spot_direction) == 192);
    assert!(offset_of!(L, spot_exponent) == 240);
    assert!(offset_of!(L, spot_angle_deg) == 244);
    assert!(offset_of!(L, constant_attenuation) == 248);
    assert!(offset_of!(L, linear_attenuation) == 252);
    assert!(offset_of!(L, quadratic_attenuation) == 256);
    assert!(size_of::<L>() == 272);
};

impl<const N: usize> Default for GpuLightSource<N> {
    fn default() -> Self {
        Self {
            ambient: [[0.0; 4]; N],
            diffuse: [[0.0; 4]; N],
            specular: [[0.0; 4]; N],
            position: [[0.0, 0.0, 0.0, 1.0]; N],
            spot_direction: [[0.0, 0.0, -1.0, 0.0]; N],
            spot_exponent: 1.0,
            spot_angle_deg: 20.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
            _pad: [0.0; 3],
        }
    }
}

/// `NB_LUMIERES` for a scene of `lights` lights: GLSL has no empty
/// arrays, so a scene without lights is drawn by the one-light program,
/// whose light is all zero and adds nothing.
pub const fn declared_lights(lights: usize) -> usize {
    if lights == 0 { 1 } else { lights }
}

impl<const N: usize> GpuLightSource<N> {
    /// Byte offset of `spotExponent` for `n` lights: five arrays of
    /// 16-byte elements come first.
    pub const fn scalars_offset(n: usize) -> usize {
        5 * 16 * n
    }

    /// Size of the block for `n` lights, rounded up to 16 bytes.
    pub const fn block_size(n: usize) -> usize {
        Self::scalars_offset(n) + 32
    }

    /// Appends the std140 bytes of the block of a scene with `n` lights,
    /// as the program of [`declared_lights`]`(n)` declares it: the first
    /// `n` entries of each array (`n` capped at `N`), and for no lights
    /// one light of zero intensity, so that the scalars are where that
    /// program reads them. The struct is `repr(C)` with no implicit
    /// padding (16-byte arrays, then eight floats), so for `n == N` this
    /// is exactly its memory image.
    pub fn write_to(&self, n: usize, out: &mut Vec<u8>) {
        let n = n.min(N);
        let none = [[0.0f32; 4]];
        for array in [
            &self.ambient,
            &self.diffuse,
            &self.specular,
            &self.position,
            &self.spot_direction,
        ] {
            let entries = if n == 0 { &none[..] } else { &array[..n] };
            out.extend_from_slice(bytemuck::cast_slice(entries));
        }
        let scalars = [
            self.spot_exponent,
            self.spot_angle_deg,
            self.constant_attenuation,
            self.linear_attenuation,
            self.quadratic_attenuation,
            0.0,
            0.0,
            0.0,
        ];
        out.extend_from_slice(bytemuck::cast_slice(&scalars));
    }
}

/// `FrontMaterial`.
// NOTE: must match the `MaterialParameters` block in shaders/lighting.glsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuMaterial {
    /// `vec4 emission`.
    pub emission: [f32; 4],
    /// `vec4 ambient`.
    pub ambient: [f32; 4],
    /// `vec4 diffuse`.
    pub diffuse: [f32; 4],
    /// `vec4 specular`.
    pub specular: [f32; 4],
    /// `float shininess`.
    pub shininess: f32,
    /// The block's size is rounded up to a multiple of 16 bytes.
    pub _pad: [f32; 3],
}

const _: () = {
    assert!(offset_of!(GpuMaterial, emission) == 0);
    assert!(offset_of!(GpuMaterial, ambient) == 16);
    assert!(offset_of!(GpuMaterial, diffuse) == 32);
    assert!(offset_of!(GpuMaterial, specular) == 48);
    assert!(offset_of!(GpuMaterial, shininess) == 64);
    assert!(size_of::<GpuMaterial>() == 80);
};

/// `LightModel`.
// NOTE: must match the `LightModelParameters` block in shaders/lighting.glsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuLightModel {
    /// `vec4 ambient`, the global ambient light.
    pub ambient: [f32; 4],
    /// `bool twoSide` (a GLSL bool is 4 bytes in std140).
    pub two_side: u32,
    /// The block's size is rounded up to a multiple of 16 bytes.
    pub _pad: [u32; 3],
}

const _: () = {
    assert!(offset_of!(GpuLightModel, ambient) == 0);
    assert!(offset_of!(GpuLightModel, two_side) == 16);
    assert!(size_of::<GpuLightModel>() == 32);
};

/// `varsUnif`: the application's switches, then lueur's additions.
// NOTE: must match the `varsUnif` block in shaders/lighting.glsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuVarsUnif {
    /// `int typeIllumination`: 0 Gouraud, 1 Phong.
    pub type_illumination: i32,
    /// `bool utiliseBlinn`.
    pub utilise_blinn: u32,
    /// `bool utiliseSpot`.
    pub utilise_spot: u32,
    /// `bool utiliseDirect`: Direct3D-style spot.
    pub utilise_direct: u32,
    /// `bool afficheNormales`.
    pub affiche_normales: u32,
    /// `float tempsGlissement`, the slide offset in `[0, 1)`.
    pub temps_glissement: f32,
    /// `int iTexCoul`: 0 = none.
    pub i_tex_coul: i32,
    /// `int iTexNorm`: 0 = none.
    pub i_tex_norm: i32,
    /// `bool utiliseTangentes`: tangent-space bump mapping.
    pub utilise_tangentes: u32,
    /// `float TessLevelInner`.
    pub tess_level_inner: f32,
    /// `float TessLevelOuter`.
    pub tess_level_outer: f32,
    /// `int iTexNuit`: the night texture, 0 = none.
    pub i_tex_nuit: i32,
    /// `bool jeterFonces`: discard texels with `length(rgb) < 0.5`.
    pub jeter_fonces: u32,
    /// The block's size is rounded up to a multiple of 16 bytes.
    pub _pad: [u32; 3],
}

const _: () = {
    assert!(offset_of!(GpuVarsUnif, type_illumination) == 0);
    assert!(offset_of!(GpuVarsUnif, utilise_blinn) == 4);
    assert!(offset_of!(GpuVarsUnif, utilise_spot) == 8);
    assert!(offset_of!(GpuVarsUnif, utilise_direct) == 12);
    assert!(offset_of!(GpuVarsUnif, affiche_normales) == 16);
    assert!(offset_of!(GpuVarsUnif, temps_glissement) == 20);
    assert!(offset_of!(GpuVarsUnif, i_tex_coul) == 24);
    assert!(offset_of!(GpuVarsUnif, i_tex_norm) == 28);
    assert!(offset_of!(GpuVarsUnif, utilise_tangentes) == 32);
    assert!(offset_of!(GpuVarsUnif, tess_level_inner) == 36);
    assert!(offset_of!(GpuVarsUnif, tess_level_outer) == 40);
    assert!(offset_of!(GpuVarsUnif, i_tex_nuit) == 44);
    assert!(offset_of!(GpuVarsUnif, jeter_fonces) == 48);
    assert!(size_of::<GpuVarsUnif>() == 64);
};

/// The members of each block with their Rust offsets, in the names the
/// driver reports, for the layout test against `UNIFORM_OFFSET`.
pub fn expected_offsets(n_lights: usize) -> Vec<(&'static str, &'static str, usize)> {
    let s = GpuLightSource::<TP_LIGHTS>::scalars_offset(n_lights);
    let a = 16 * n_lights;
    vec![
        (
            "LightSourceParameters",
            "LightSourceParameters.ambient[0]",
            0,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.diffuse[0]",
            a,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.specular[0]",
            2 * a,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.position[0]",
            3 * a,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.spotDirection[0]",
            4 * a,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.spotExponent",
            s,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.spotAngleOuverture",
            s + 4,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.constantAttenuation",
            s + 8,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.linearAttenuation",
            s + 12,
        ),
        (
            "LightSourceParameters",
            "LightSourceParameters.quadraticAttenuation",
            s + 16,
        ),
        (
            "MaterialParameters",
            "MaterialParameters.emission",
            offset_of!(GpuMaterial, emission),
        ),
        (
            "MaterialParameters",
            "MaterialParameters.ambient",
            offset_of!(GpuMaterial, ambient),
        ),
        (
            "MaterialParameters",
            "MaterialParameters.diffuse",
            offset_of!(GpuMaterial, diffuse),
        ),
        (
            "MaterialParameters",
            "MaterialParameters.specular",
            offset_of!(GpuMaterial, specular),
        ),
        (
            "MaterialParameters",
            "MaterialParameters.shininess",
            offset_of!(GpuMaterial, shininess),
        ),
        (
            "LightModelParameters",
            "LightModelParameters.ambient",
            offset_of!(GpuLightModel, ambient),
        ),
        (
            "LightModelParameters",
            "LightModelParameters.twoSide",
            offset_of!(GpuLightModel, two_side),
        ),
        (
            "varsUnif",
            "typeIllumination",
            offset_of!(GpuVarsUnif, type_illumination),
        ),
        (
            "varsUnif",
            "utiliseBlinn",
            offset_of!(GpuVarsUnif, utilise_blinn),
        ),
        (
            "varsUnif",
            "utiliseSpot",
            offset_of!(GpuVarsUnif, utilise_spot),
        ),
        (
            "varsUnif",
            "utiliseDirect",
            offset_of!(GpuVarsUnif, utilise_direct),
        ),
        (
            "varsUnif",
            "afficheNormales",
            offset_of!(GpuVarsUnif, affiche_normales),
        ),
        (
            "varsUnif",
            "tempsGlissement",
            offset_of!(GpuVarsUnif, temps_glissement),
        ),
        ("varsUnif", "iTexCoul", offset_of!(GpuVarsUnif, i_tex_coul)),
        ("varsUnif", "iTexNorm", offset_of!(GpuVarsUnif, i_tex_norm)),
        (
            "varsUnif",
            "utiliseTangentes",
            offset_of!(GpuVarsUnif, utilise_tangentes),
        ),
        (
            "varsUnif",
            "TessLevelInner",
            offset_of!(GpuVarsUnif, tess_level_inner),
        ),
        (
            "varsUnif",
            "TessLevelOuter",
            offset_of!(GpuVarsUnif, tess_level_outer),
        ),
    ]
}

/// Expected `UNIFORM_BLOCK_DATA_SIZE` of each block for `n_lights`.
pub fn expected_block_sizes(n_lights: usize) -> [(&'static str, usize); 4] {
    [
        (
            "LightSourceParameters",
            GpuLightSource::<TP_LIGHTS>::block_size(n_lights),
        ),
        ("MaterialParameters", size_of::<GpuMaterial>()),
        ("LightModelParameters", size_of::<GpuLightModel>()),
        ("varsUnif", size_of::<GpuVarsUnif>()),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_source_bytes_are_its_memory_layout() {
        let mut l = GpuLightSource::<TP_LIGHTS>::default();
        l.diffuse[2] = [1.0, 2.0, 3.0, 4.0];
        l.spot_direction[1] = [5.0, 6.0, 7.0, 0.0];
        l.quadratic_attenuation = 9.0;
        let mut bytes = Vec::new();
        l.write_to(TP_LIGHTS, &mut bytes);
        assert_eq!(bytes.len(), size_of::<GpuLightSource<TP_LIGHTS>>());
        let at = |off: usize| f32::from_ne_bytes(bytes[off..off + 4].try_into().unwrap());
        assert_eq!(at(offset_of!(GpuLightSource<3>, diffuse) + 32), 1.0);
        assert_eq!(
            at(offset_of!(GpuLightSource<3>, spot_direction) + 16 + 8),
            7.0
        );
        assert_eq!(
            at(offset_of!(GpuLightSource<3>, quadratic_attenuation)),
            9.0
        );
    }

    #[test]
    fn block_size_formula_matches_struct_for_other_counts() {
        assert_eq!(
            GpuLightSource::<1>::block_size(1),
            size_of::<GpuLightSource<1>>()
        );
        assert_eq!(
            GpuLightSource::<8>::block_size(8),
            size_of::<GpuLightSource<8>>()
        );
        let mut bytes = Vec::new();
        GpuLightSource::<MAX_LIGHTS>::default().write_to(MAX_LIGHTS, &mut bytes);
        assert_eq!(bytes.len(), size_of::<GpuLightSource<MAX_LIGHTS>>());
        // Fewer lights than the struct holds: the block of that count.
        let mut l = GpuLightSource::<MAX_LIGHTS>::default();
        l.position[1] = [1.0, 2.0, 3.0, 1.0];
        l.spot_exponent = 42.0;
        let mut short = Vec::new();
        l.write_to(2, &mut short);
        assert_eq!(short.len(), GpuLightSource::<MAX_LIGHTS>::block_size(2));
        let at = |off: usize| f32::from_ne_bytes(short[off..off + 4].try_into().unwrap());
        assert_eq!(at(3 * 32 + 16 + 4), 2.0);
        assert_eq!(at(GpuLightSource::<MAX_LIGHTS>::scalars_offset(2)), 42.0);
    }

    #[test]
    fn no_lights_is_the_one_light_block_with_a_light_of_nothing() {
        let mut l = GpuLightSource::<MAX_LIGHTS>::default();
        // Whatever the unused entries hold, none of it reaches the block.
        l.ambient[0] = [1.0; 4];
        l.diffuse[0] = [1.0; 4];
        l.spot_exponent = 7.0;
        let mut bytes = Vec::new();
        l.write_to(0, &mut bytes);
        assert_eq!(declared_lights(0), 1);
        assert_eq!(bytes.len(), GpuLightSource::<MAX_LIGHTS>::block_size(1));
        let at = |off: usize| f32::from_ne_bytes(bytes[off..off + 4].try_into().unwrap());
        // ambient[0], diffuse[0] and specular[0]: zero.
        assert!((0..48).step_by(4).all(|off| at(off) == 0.0));
        assert_eq!(at(GpuLightSource::<MAX_LIGHTS>::scalars_offset(1)), 7.0);
    }
}
