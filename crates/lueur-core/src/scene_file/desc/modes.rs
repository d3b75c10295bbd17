//! The viewer's modes at start, [`ModesDesc`], and how they are set in
//! the [`Settings`].

use serde::Deserialize;

use crate::settings::{
    BumpMode, ColorSpace, Illumination, Projection, Settings, Specular, SpotStyle, TerrainMesh,
};

/// The viewer's modes at start; a mode is written by its label
/// (`"gouraud"`, `"tangent-space"`).
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ModesDesc {
    /// `"gouraud"` or `"phong"`.
    pub illumination: Option<Illumination>,
    /// `"phong"` or `"blinn"`.
    pub specular: Option<Specular>,
    /// Spots on.
    pub spots: Option<bool>,
    /// `"opengl"` or `"direct3d"`.
    pub spot_style: Option<SpotStyle>,
    /// `"simplified"` or `"tangent-space"`.
    pub bump_mode: Option<BumpMode>,
    /// `"perspective"` or `"orthographic"`.
    pub projection: Option<Projection>,
    /// `"course"` (the course's look) or `"srgb"` (sRGB-correct lighting).
    pub color_space: Option<ColorSpace>,
    /// Axes and light markers.
    pub show_axes: Option<bool>,
    /// Terrain shown.
    pub show_terrain: Option<bool>,
    /// Terrain lit.
    pub terrain_lit: Option<bool>,
    /// `"tessellation"` or `"grid"`.
    pub terrain_mesh: Option<TerrainMesh>,
    /// Tessellation levels (inner, outer).
    pub tess_levels: Option<[u32; 2]>,
    /// Textures slide from the start.
    pub time_running: Option<bool>,
    /// Objects turn from the start.
    pub auto_rotate: Option<bool>,
}

impl ModesDesc {
    /// Sets the modes the scene names in `settings`, the others untouched.
    pub fn apply(&self, settings: &mut Settings) {
        fn set<T>(value: Option<T>, mode: &mut T) {
            if let Some(v) = value {
                *mode = v;
            }
        }
        let s = settings;
        set(self.illumination, &mut s.illumination);
        set(self.specular, &mut s.specular);
        set(self.spot_style, &mut s.spot_style);
        set(self.bump_mode, &mut s.bump_mode);
        set(self.projection, &mut s.projection);
        set(self.color_space, &mut s.color_space);
        set(self.terrain_mesh, &mut s.terrain_mesh);
        for (value, flag) in [
            (self.spots, &mut s.spots),
            (self.show_axes, &mut s.show_axes),
            (self.show_terrain, &mut s.show_terrain),
            (self.terrain_lit, &mut s.terrain_lit),
            (self.time_running, &mut s.time_running),
            (self.auto_rotate, &mut s.auto_rotate),
        ] {
            set(value, flag);
        }
        if let Some([inner, outer]) = self.tess_levels {
            s.tess_inner = s.step_tess_level(inner, 0);
            s.tess_outer = s.step_tess_level(outer, 0);
        }
    }
}
