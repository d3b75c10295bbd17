//! What the programs and the passes agree on, as plain data: the uniform
//! blocks' binding points and sizes, the samplers' texture units, and the
//! varyings transform feedback captures with their strides. No GL here.

use crate::shader::Bindings;

/// Binding points of `lighting.glsl`'s blocks, which the programs bind by
/// name ([`BINDINGS`]) and `blocks` binds its buffers to.
pub(crate) mod binding {
    pub const LIGHT_SOURCE: u32 = 0;
    pub const MATERIAL: u32 = 1;
    pub const LIGHT_MODEL: u32 = 2;
    pub const VARS: u32 = 3;
}

/// The texture unit of each sampler: `meshes` binds a draw's textures at
/// `COLOR`, `NORMAL` and `NIGHT` (in this order), `terrain` its heightmap
/// at `HEIGHT` and its colour at `COLOR`.
pub(crate) mod unit {
    pub const COLOR: u32 = 0;
    pub const NORMAL: u32 = 1;
    pub const HEIGHT: u32 = 2;
    pub const NIGHT: u32 = 3;
}

/// Where every program finds the blocks `blocks` binds and the textures
/// the passes bind, by the shaders' names.
pub(crate) const BINDINGS: Bindings = Bindings {
    blocks: &[
        ("LightSourceParameters", binding::LIGHT_SOURCE),
        ("MaterialParameters", binding::MATERIAL),
        ("LightModelParameters", binding::LIGHT_MODEL),
        ("varsUnif", binding::VARS),
    ],
    samplers: &[
        ("laTextureCoul", unit::COLOR),
        ("laTextureNorm", unit::NORMAL),
        ("laTextureHauteur", unit::HEIGHT),
        ("laTextureNuit", unit::NIGHT),
    ],
};

/// Sizes of the uniform blocks, as the driver reports them (0 for a
/// block the program does not use).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BlockSizes {
    /// `LightSourceParameters`.
    pub light_source: usize,
    /// `MaterialParameters`.
    pub material: usize,
    /// `LightModelParameters`.
    pub light_model: usize,
    /// `varsUnif`.
    pub vars: usize,
}

/// Varyings captured from the main vertex shader (Gouraud colours).
pub const GOURAUD_FEEDBACK: &[&str] = &["Attribs_couleur"];

/// Varyings captured from the terrain evaluation shader.
pub const TERRAIN_FEEDBACK: &[&str] = &["Attribs_pos", "Attribs_texCoord", "Attribs_hauteur"];

/// Bytes of one captured Gouraud colour (a `vec4`).
pub(crate) const GOURAUD_STRIDE: usize = 16;

/// Bytes of one captured terrain vertex: `vec3`, `vec2`, `float`.
pub(crate) const TERRAIN_STRIDE: usize = 24;
