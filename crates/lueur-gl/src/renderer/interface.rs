//! What the programs and the passes agree on, as plain data: the uniform
//! blocks' binding points and sizes, the samplers' texture units, the
//! varyings transform feedback captures with their strides, and the
//! varyings main.vert hands main.frag. No GL here.

use lueur_core::gpu::declared_lights;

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

/// Vec4 slots main.vert hands main.frag without flat inputs (position,
/// normal, texture coordinates, tangent, the two Gouraud colours and the
/// cone), and per light (its position and its spot's direction).
const SLOTS: (usize, usize) = (7, 2);

/// Vec4 slots `LUEUR_FLAT_INPUTS` adds (background, settings, the scalars),
/// and per light (its three colour products).
const FLAT_SLOTS: (usize, usize) = (3, 3);

/// Whether main.vert's outputs with `LUEUR_FLAT_INPUTS` fit in
/// `max_components` for a scene of `lights` lights, counting a vec4 slot
/// for each output and each array element as a driver may pack them.
pub(crate) fn flat_inputs_fit(lights: usize, max_components: u32) -> bool {
    let n = declared_lights(lights);
    let slots = SLOTS.0 + FLAT_SLOTS.0 + n * (SLOTS.1 + FLAT_SLOTS.1);
    4 * slots <= max_components as usize
}
