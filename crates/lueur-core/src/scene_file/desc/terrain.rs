//! The terrain's description, [`TerrainDesc`]: its heightmap, size,
//! patches and levels, with the course's defaults.

use serde::Deserialize;

use crate::scene;

/// The terrain.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TerrainDesc {
    /// The grayscale heightmap file.
    pub heightmap: String,
    /// Half the side of the plane.
    #[serde(default = "default_terrain_half_size")]
    pub half_size: f32,
    /// Patches per side.
    #[serde(default = "single_patch")]
    pub patches: u32,
    /// Height for a texel of 1.
    #[serde(default = "default_terrain_height_scale")]
    pub height_scale: f32,
    /// Levels from the distance to the eye.
    #[serde(default)]
    pub distance_lod: bool,
    /// A colour texture, used when the terrain is lit.
    #[serde(default)]
    pub color: Option<String>,
}

fn default_terrain_half_size() -> f32 {
    scene::TERRAIN_HALF_SIZE
}

fn default_terrain_height_scale() -> f32 {
    scene::TERRAIN_HEIGHT_SCALE
}

/// The course's terrain is one patch.
fn single_patch() -> u32 {
    1
}
