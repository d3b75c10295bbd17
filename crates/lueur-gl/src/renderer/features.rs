//! The shader switches a specialised program compiles in (the values of
//! `varsUnif` it was built for, as `#define`s), and which way of reading
//! them a driver runs best. Plain data and the driver's name: no GL call.

use lueur_core::gpu::GpuVarsUnif;
use lueur_core::render_config::ShaderMode;

use crate::context::DriverInfo;

/// The shader switches fixed at compile time in a specialised program
/// (the values of `varsUnif` it was built for).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Features {
    /// `typeIllumination`.
    pub illumination: i32,
    /// `utiliseBlinn`.
    pub blinn: bool,
    /// `utiliseSpot`.
    pub spot: bool,
    /// `utiliseDirect`.
    pub direct: bool,
    /// `afficheNormales`.
    pub normals: bool,
    /// A colour texture is used.
    pub color_texture: bool,
    /// A normal texture is used.
    pub normal_texture: bool,
    /// `utiliseTangentes`.
    pub tangents: bool,
    /// A night texture is used.
    pub night_texture: bool,
    /// `jeterFonces`.
    pub discard_dark: bool,
}

impl Features {
    /// The features a draw's `varsUnif` switches on.
    pub fn of(vars: &GpuVarsUnif) -> Self {
        Self {
            illumination: vars.type_illumination,
            blinn: vars.utilise_blinn != 0,
            spot: vars.utilise_spot != 0,
            direct: vars.utilise_direct != 0,
            normals: vars.affiche_normales != 0,
            color_texture: vars.i_tex_coul != 0,
            normal_texture: vars.i_tex_norm != 0,
            tangents: vars.utilise_tangentes != 0,
            night_texture: vars.i_tex_nuit != 0,
            discard_dark: vars.jeter_fonces != 0,
        }
    }

    /// The switches as `#define`s, under the names `lighting.glsl` gives
    /// their uniforms' macros.
    pub(crate) fn defines(&self) -> Vec<(String, String)> {
        let b = |v: bool| v.to_string();
        let n = |v: bool| i32::from(v).to_string();
        [
            ("TYPE_ILLUMINATION", self.illumination.to_string()),
            ("UTILISE_BLINN", b(self.blinn)),
            ("UTILISE_SPOT", b(self.spot)),
            ("UTILISE_DIRECT", b(self.direct)),
            ("AFFICHE_NORMALES", b(self.normals)),
            ("ITEXCOUL", n(self.color_texture)),
            ("ITEXNORM", n(self.normal_texture)),
            ("UTILISE_TANGENTES", b(self.tangents)),
            ("ITEXNUIT", n(self.night_texture)),
            ("JETER_FONCES", b(self.discard_dark)),
        ]
        .into_iter()
        .map(|(name, value)| (name.to_string(), value))
        .collect()
    }
}

/// The shader mode a driver runs best: specialised on a software
/// rasteriser, which runs both sides of every branch on a uniform (the
/// bench measures the same picture at a third to a sixth of the frame time
/// on llvmpipe), the spec's uniform branching on a GPU.
pub fn shader_mode_for_driver(driver: &DriverInfo) -> ShaderMode {
    if driver.is_software() {
        ShaderMode::Specialized
    } else {
        ShaderMode::Uniform
    }
}
