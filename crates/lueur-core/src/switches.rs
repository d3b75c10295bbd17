//! The shader switches of a draw, typed: which illumination model, which
//! specular and spot formulas, which textures, whether dark texels are
//! discarded. Extraction emits them with the values `varsUnif` holds
//! beside them (the slide offset, the tessellation levels, the textures'
//! numbers); the renderer keys its programs on the switches and turns
//! both into the std140 [`GpuVarsUnif`] only when it uploads the block.
//! Pure data: no OpenGL and no shader text here.

use crate::gpu::GpuVarsUnif;
use crate::settings::Illumination;

/// The switches of one draw: what its lit shaders branch on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Switches {
    /// Where the lighting is evaluated (`typeIllumination`).
    pub illumination: Illumination,
    /// Blinn rather than Phong specular (`utiliseBlinn`).
    pub blinn: bool,
    /// Spots rather than point lights (`utiliseSpot`).
    pub spot: bool,
    /// Direct3D rather than OpenGL spot edge (`utiliseDirect`).
    pub direct3d: bool,
    /// Normals as colours (`afficheNormales`).
    pub show_normals: bool,
    /// Tangent-space rather than simplified bump mapping
    /// (`utiliseTangentes`).
    pub tangents: bool,
    /// Dark colour texels are discarded, where a colour texture is used
    /// (`jeterFonces`).
    pub discard_dark: bool,
    /// A colour texture is used (`iTexCoul` non-zero).
    pub color_texture: bool,
    /// A normal texture is used (`iTexNorm` non-zero).
    pub normal_texture: bool,
    /// A night texture is used (`iTexNuit` non-zero).
    pub night_texture: bool,
}

impl Default for Switches {
    /// Everything off, Gouraud: the all-zero `varsUnif`.
    fn default() -> Self {
        Self {
            illumination: Illumination::Gouraud,
            blinn: false,
            spot: false,
            direct3d: false,
            show_normals: false,
            tangents: false,
            discard_dark: false,
            color_texture: false,
            normal_texture: false,
            night_texture: false,
        }
    }
}

impl Switches {
    /// Whether the TP's rule discards dark texels of this draw: a colour
    /// texture is sampled and its dark texels are thrown away. The one
    /// test of it; whether a program acts on it is the program's concern
    /// (the cost floor's never discards).
    pub fn discards_dark_texels(&self) -> bool {
        self.color_texture && self.discard_dark
    }

    /// `typeIllumination`: 0 Gouraud, 1 Phong.
    pub fn type_illumination(&self) -> i32 {
        self.illumination.index() as i32
    }
}

/// The number each texture's `iTex*` member carries while its switch is
/// on. The spec gives the texture's number (0 means none), so a number is
/// never 0 here: a texture numbered 0 is extraction's "not used".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureNumbers {
    /// `iTexCoul` while a colour texture is used.
    pub color: i32,
    /// `iTexNorm` while a normal texture is used.
    pub normal: i32,
    /// `iTexNuit` while a night texture is used.
    pub night: i32,
}

impl Default for TextureNumbers {
    /// The TP numbers its textures from 1.
    fn default() -> Self {
        Self {
            color: 1,
            normal: 1,
            night: 1,
        }
    }
}

/// Everything one draw slot's `varsUnif` holds, typed: the switches, and
/// the values beside them that are no switch.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DrawVars {
    /// What the shaders branch on.
    pub switches: Switches,
    /// The texture slide offset in `[0, 1)` (`tempsGlissement`).
    pub slide: f32,
    /// `TessLevelInner`.
    pub tess_inner: f32,
    /// `TessLevelOuter`.
    pub tess_outer: f32,
    /// The textures' numbers, sent while their switches are on.
    pub texture_numbers: TextureNumbers,
}

impl DrawVars {
    /// `iTexCoul`: the colour texture's number, 0 when none is used.
    pub fn i_tex_coul(&self) -> i32 {
        number(self.switches.color_texture, self.texture_numbers.color)
    }

    /// `iTexNorm`: the normal texture's number, 0 when none is used.
    pub fn i_tex_norm(&self) -> i32 {
        number(self.switches.normal_texture, self.texture_numbers.normal)
    }

    /// `iTexNuit`: the night texture's number, 0 when none is used.
    pub fn i_tex_nuit(&self) -> i32 {
        number(self.switches.night_texture, self.texture_numbers.night)
    }
}

fn number(used: bool, number: i32) -> i32 {
    if used { number } else { 0 }
}

impl From<&DrawVars> for GpuVarsUnif {
    /// The block's std140 bytes: a GLSL `bool` is a `u32` of 0 or 1.
    fn from(v: &DrawVars) -> Self {
        let s = &v.switches;
        GpuVarsUnif {
            type_illumination: s.type_illumination(),
            utilise_blinn: u32::from(s.blinn),
            utilise_spot: u32::from(s.spot),
            utilise_direct: u32::from(s.direct3d),
            affiche_normales: u32::from(s.show_normals),
            temps_glissement: v.slide,
            i_tex_coul: v.i_tex_coul(),
            i_tex_norm: v.i_tex_norm(),
            utilise_tangentes: u32::from(s.tangents),
            tess_level_inner: v.tess_inner,
            tess_level_outer: v.tess_outer,
            i_tex_nuit: v.i_tex_nuit(),
            jeter_fonces: u32::from(s.discard_dark),
            _pad: [0; 3],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_the_all_zero_block() {
        assert_eq!(
            GpuVarsUnif::from(&DrawVars::default()),
            GpuVarsUnif::default()
        );
    }

    #[test]
    fn the_block_is_what_extraction_used_to_write() {
        // The TP's start: Phong, one spot, a colour texture numbered 2 slid
        // to 0.25, dark texels discarded, the terrain's default levels.
        let vars = DrawVars {
            switches: Switches {
                illumination: Illumination::Phong,
                spot: true,
                discard_dark: true,
                color_texture: true,
                ..Switches::default()
            },
            slide: 0.25,
            tess_inner: 8.0,
            tess_outer: 3.0,
            texture_numbers: TextureNumbers {
                color: 2,
                ..TextureNumbers::default()
            },
        };
        assert_eq!(
            GpuVarsUnif::from(&vars),
            GpuVarsUnif {
                type_illumination: 1,
                utilise_spot: 1,
                temps_glissement: 0.25,
                i_tex_coul: 2,
                tess_level_inner: 8.0,
                tess_level_outer: 3.0,
                jeter_fonces: 1,
                ..GpuVarsUnif::default()
            }
        );
        // Every other switch on, no texture: the numbers stay unsent, and
        // the rule is kept but discards nothing.
        let vars = DrawVars {
            switches: Switches {
                illumination: Illumination::Gouraud,
                blinn: true,
                direct3d: true,
                show_normals: true,
                tangents: true,
                discard_dark: true,
                normal_texture: true,
                night_texture: true,
                ..Switches::default()
            },
            texture_numbers: TextureNumbers {
                color: 5,
                normal: 3,
                night: 4,
            },
            ..DrawVars::default()
        };
        assert!(!vars.switches.discards_dark_texels());
        assert_eq!(
            GpuVarsUnif::from(&vars),
            GpuVarsUnif {
                utilise_blinn: 1,
                utilise_direct: 1,
                affiche_normales: 1,
                i_tex_norm: 3,
                utilise_tangentes: 1,
                i_tex_nuit: 4,
                jeter_fonces: 1,
                ..GpuVarsUnif::default()
            }
        );
    }
}
