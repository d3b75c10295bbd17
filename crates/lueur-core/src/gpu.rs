//! std140 mirrors of the four uniform blocks of the spec: `LightSource`,
//! `FrontMaterial`, `LightModel` and `varsUnif`.
//!
//! Only `f32`, `i32`, `u32` and 16-byte arrays appear, a `vec3` is four
//! floats, a GLSL `bool` is a `u32`. Each struct is declared through
//! [`std140_block!`](crate::std140_block) with the GLSL name and std140
//! offset of every member: the macro asserts each offset and the block's
//! size at compile time beside the struct, and gives the same table to
//! the GL test that compares it with the driver's `UNIFORM_OFFSET` and
//! `UNIFORM_BLOCK_DATA_SIZE`. Pure data: no OpenGL here.

use bytemuck::{Pod, Zeroable};

/// The most lights a scene may declare (the TP scene has 3).
pub const MAX_LIGHTS: usize = 8;

/// The TP's number of lights.
pub const TP_LIGHTS: usize = 3;

/// One member of a uniform block: its name as the driver reports it
/// (`glGetUniformIndices`) and its std140 byte offset.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Std140Member {
    /// Name as the driver reports it.
    pub glsl: &'static str,
    /// Byte offset from the start of the block.
    pub offset: usize,
}

/// A uniform block as its Rust mirror lays it out.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Std140Block {
    /// The block's name in GLSL.
    pub name: &'static str,
    /// `UNIFORM_BLOCK_DATA_SIZE`: the size rounded up to 16 bytes.
    pub size: usize,
    /// Every member the shaders declare, in order.
    pub members: Vec<Std140Member>,
}

/// Declares a std140 mirror struct together with the GLSL name and the
/// offset of each member (`field: Type => "glslName" @ offset`; padding
/// fields have neither). It emits the struct, a compile-time assert of
/// every offset and of the size, and a `layout` function returning them
/// as a [`Std140Block`]. A block whose arrays are sized by the number of
/// lights is generic over `const N`, names the count in its offsets and
/// size (`lights n`), and is asserted for each count listed.
#[macro_export]
macro_rules! std140_block {
    // The asserts of a declared type: each member's offset, then the size.
    (@check $t:ty, $size:expr; $( $field:ident $glsl:literal $off:expr; )*) => {
        $( assert!(::core::mem::offset_of!($t, $field) == $off, $glsl); )*
        assert!(::core::mem::size_of::<$t>() == $size);
    };
    // The table the driver's answers are compared with.
    (@table $block:literal, $size:expr; $( $glsl:literal $off:expr; )*) => {
        $crate::gpu::Std140Block {
            name: $block,
            size: $size,
            members: ::std::vec![ $( $crate::gpu::Std140Member { glsl: $glsl, offset: $off }, )* ],
        }
    };
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident<const $N:ident: usize = $default:tt>;
        block $block:literal, lights $n:ident in [$($count:expr),* $(,)?], size $size:expr;
        {
            $(
                $(#[$fmeta:meta])*
                $fvis:vis $field:ident: $ty:ty $(=> $glsl:literal @ $off:expr)?
            ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        $vis struct $name<const $N: usize = $default> {
            $( $(#[$fmeta])* $fvis $field: $ty, )*
        }

        const _: () = {
            #[allow(unused_variables)]
            const fn check<const $N: usize>() {
                let $n = $N;
                $crate::std140_block!(@check $name<$N>, $size; $( $( $field $glsl $off; )? )*);
            }
            $( check::<{ $count }>(); )*
        };

        impl<const $N: usize> $name<$N> {
            /// The block's members and size as declared with `lights`
            /// lights.
            #[allow(unused_variables)]
            pub fn layout(lights: usize) -> $crate::gpu::Std140Block {
                let $n = lights;
                $crate::std140_block!(@table $block, $size; $( $( $glsl $off; )? )*)
            }
        }
    };
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident;
        block $block:literal, size $size:expr;
        {
            $(
                $(#[$fmeta:meta])*
                $fvis:vis $field:ident: $ty:ty $(=> $glsl:literal @ $off:expr)?
            ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        $vis struct $name {
            $( $(#[$fmeta])* $fvis $field: $ty, )*
        }

        const _: () = {
            $crate::std140_block!(@check $name, $size; $( $( $field $glsl $off; )? )*);
        };

        impl $name {
            /// The block's members and size.
            pub fn layout() -> $crate::gpu::Std140Block {
                $crate::std140_block!(@table $block, $size; $( $( $glsl $off; )? )*)
            }
        }
    };
}

std140_block! {
    /// `LightSource` with `N` lights.
    // NOTE: must match the `LightSourceParameters` block in shaders/lighting.glsl,
    // whose arrays are sized by the injected `NB_LUMIERES`.
    #[repr(C)]
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct GpuLightSource<const N: usize = TP_LIGHTS>;
    block "LightSourceParameters", lights n in [1, TP_LIGHTS, MAX_LIGHTS], size 80 * n + 32;
    {
        /// `vec4 ambient[N]`.
        pub ambient: [[f32; 4]; N] => "LightSourceParameters.ambient[0]" @ 0,
        /// `vec4 diffuse[N]`.
        pub diffuse: [[f32; 4]; N] => "LightSourceParameters.diffuse[0]" @ 16 * n,
        /// `vec4 specular[N]`.
        pub specular: [[f32; 4]; N] => "LightSourceParameters.specular[0]" @ 32 * n,
        /// `vec4 position[N]`, world space.
        pub position: [[f32; 4]; N] => "LightSourceParameters.position[0]" @ 48 * n,
        /// `vec3 spotDirection[N]`, world space; std140 pads each array
        /// element to 16 bytes, so the fourth float is padding.
        pub spot_direction: [[f32; 4]; N] => "LightSourceParameters.spotDirection[0]" @ 64 * n,
        /// `float spotExponent`.
        pub spot_exponent: f32 => "LightSourceParameters.spotExponent" @ 80 * n,
        /// `float spotAngleOuverture`, degrees.
        pub spot_angle_deg: f32 => "LightSourceParameters.spotAngleOuverture" @ 80 * n + 4,
        /// `float constantAttenuation`.
        pub constant_attenuation: f32 => "LightSourceParameters.constantAttenuation" @ 80 * n + 8,
        /// `float linearAttenuation`.
        pub linear_attenuation: f32 => "LightSourceParameters.linearAttenuation" @ 80 * n + 12,
        /// `float quadraticAttenuation`.
        pub quadratic_attenuation: f32 => "LightSourceParameters.quadraticAttenuation" @ 80 * n + 16,
        /// The block's size is rounded up to a multiple of 16 bytes.
        pub _pad: [f32; 3],
    }
}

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

std140_block! {
    /// `FrontMaterial`.
    // NOTE: must match the `MaterialParameters` block in shaders/lighting.glsl.
    #[repr(C)]
    #[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
    pub struct GpuMaterial;
    block "MaterialParameters", size 80;
    {
        /// `vec4 emission`.
        pub emission: [f32; 4] => "MaterialParameters.emission" @ 0,
        /// `vec4 ambient`.
        pub ambient: [f32; 4] => "MaterialParameters.ambient" @ 16,
        /// `vec4 diffuse`.
        pub diffuse: [f32; 4] => "MaterialParameters.diffuse" @ 32,
        /// `vec4 specular`.
        pub specular: [f32; 4] => "MaterialParameters.specular" @ 48,
        /// `float shininess`.
        pub shininess: f32 => "MaterialParameters.shininess" @ 64,
        /// The block's size is rounded up to a multiple of 16 bytes.
        pub _pad: [f32; 3],
    }
}

std140_block! {
    /// `LightModel`.
    // NOTE: must match the `LightModelParameters` block in shaders/lighting.glsl.
    #[repr(C)]
    #[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
    pub struct GpuLightModel;
    block "LightModelParameters", size 32;
    {
        /// `vec4 ambient`, the global ambient light.
        pub ambient: [f32; 4] => "LightModelParameters.ambient" @ 0,
        /// `bool twoSide` (a GLSL bool is 4 bytes in std140).
        pub two_side: u32 => "LightModelParameters.twoSide" @ 16,
        /// The block's size is rounded up to a multiple of 16 bytes.
        pub _pad: [u32; 3],
    }
}

std140_block! {
    /// `varsUnif`: the application's switches, then lueur's additions.
    /// The block has no instance name, so the driver names its members
    /// without a prefix.
    // NOTE: must match the `varsUnif` block in shaders/lighting.glsl.
    #[repr(C)]
    #[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
    pub struct GpuVarsUnif;
    block "varsUnif", size 64;
    {
        /// `int typeIllumination`: 0 Gouraud, 1 Phong.
        pub type_illumination: i32 => "typeIllumination" @ 0,
        /// `bool utiliseBlinn`.
        pub utilise_blinn: u32 => "utiliseBlinn" @ 4,
        /// `bool utiliseSpot`.
        pub utilise_spot: u32 => "utiliseSpot" @ 8,
        /// `bool utiliseDirect`: Direct3D-style spot.
        pub utilise_direct: u32 => "utiliseDirect" @ 12,
        /// `bool afficheNormales`.
        pub affiche_normales: u32 => "afficheNormales" @ 16,
        /// `float tempsGlissement`, the slide offset in `[0, 1)`.
        pub temps_glissement: f32 => "tempsGlissement" @ 20,
        /// `int iTexCoul`: 0 = none.
        pub i_tex_coul: i32 => "iTexCoul" @ 24,
        /// `int iTexNorm`: 0 = none.
        pub i_tex_norm: i32 => "iTexNorm" @ 28,
        /// `bool utiliseTangentes`: tangent-space bump mapping.
        pub utilise_tangentes: u32 => "utiliseTangentes" @ 32,
        /// `float TessLevelInner`.
        pub tess_level_inner: f32 => "TessLevelInner" @ 36,
        /// `float TessLevelOuter`.
        pub tess_level_outer: f32 => "TessLevelOuter" @ 40,
        /// `int iTexNuit`: the night texture, 0 = none.
        pub i_tex_nuit: i32 => "iTexNuit" @ 44,
        /// `bool jeterFonces`: discard texels with `length(rgb) < 0.5`.
        pub jeter_fonces: u32 => "jeterFonces" @ 48,
        /// The block's size is rounded up to a multiple of 16 bytes.
        pub _pad: [u32; 3],
    }
}

/// The four blocks as declared with `lights` lights, in binding order,
/// for the layout test against the driver.
pub fn std140_blocks(lights: usize) -> [Std140Block; 4] {
    [
        GpuLightSource::<TP_LIGHTS>::layout(lights),
        GpuMaterial::layout(),
        GpuLightModel::layout(),
        GpuVarsUnif::layout(),
    ]
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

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
    fn written_bytes_follow_the_declared_layout_for_any_count() {
        let mut bytes = Vec::new();
        GpuLightSource::<MAX_LIGHTS>::default().write_to(MAX_LIGHTS, &mut bytes);
        assert_eq!(bytes.len(), size_of::<GpuLightSource<MAX_LIGHTS>>());
        // Fewer lights than the struct holds: the block of that count.
        let mut l = GpuLightSource::<MAX_LIGHTS>::default();
        l.position[1] = [1.0, 2.0, 3.0, 1.0];
        l.spot_exponent = 42.0;
        let mut short = Vec::new();
        l.write_to(2, &mut short);
        let layout = GpuLightSource::<MAX_LIGHTS>::layout(2);
        assert_eq!(short.len(), layout.size);
        let at = |off: usize| f32::from_ne_bytes(short[off..off + 4].try_into().unwrap());
        let offset = |name: &str| {
            layout
                .members
                .iter()
                .find(|m| m.glsl == name)
                .expect("a member")
                .offset
        };
        assert_eq!(
            at(offset("LightSourceParameters.position[0]") + 16 + 4),
            2.0
        );
        assert_eq!(at(offset("LightSourceParameters.spotExponent")), 42.0);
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
        let layout = GpuLightSource::<MAX_LIGHTS>::layout(1);
        assert_eq!(bytes.len(), layout.size);
        let at = |off: usize| f32::from_ne_bytes(bytes[off..off + 4].try_into().unwrap());
        // ambient[0], diffuse[0] and specular[0]: zero.
        assert!((0..48).step_by(4).all(|off| at(off) == 0.0));
        let exponent = layout
            .members
            .iter()
            .find(|m| m.glsl == "LightSourceParameters.spotExponent")
            .expect("a member")
            .offset;
        assert_eq!(at(exponent), 7.0);
    }
}
