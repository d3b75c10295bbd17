//! The lights' descriptions: the global terms ([`LightModelDesc`]), each
//! positional light ([`LightDesc`]) and its optional spot ([`SpotDesc`]),
//! with the course's defaults.

use serde::Deserialize;

use crate::scene;

/// The global lighting terms.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct LightModelDesc {
    /// Global ambient light.
    pub ambient: [f32; 3],
    /// Light back faces with the flipped normal.
    pub two_side: bool,
}

impl Default for LightModelDesc {
    fn default() -> Self {
        Self {
            ambient: [0.2; 3],
            two_side: true,
        }
    }
}

/// A spot on a light.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SpotDesc {
    /// Axis of the cone, from the light outwards (world space).
    pub direction: [f32; 3],
    /// Exponent `c`.
    #[serde(default = "default_spot_exponent")]
    pub exponent: f32,
    /// Opening angle δ in degrees.
    #[serde(default = "default_spot_angle_deg")]
    pub angle_deg: f32,
}

fn default_spot_exponent() -> f32 {
    scene::SPOT_EXPONENT
}

fn default_spot_angle_deg() -> f32 {
    scene::SPOT_ANGLE_DEG
}

/// A positional light.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LightDesc {
    /// World-space position.
    pub position: [f32; 3],
    /// Ambient intensity.
    #[serde(default)]
    pub ambient: [f32; 3],
    /// Diffuse intensity.
    #[serde(default = "full_intensity")]
    pub diffuse: [f32; 3],
    /// Specular intensity.
    #[serde(default = "full_intensity")]
    pub specular: [f32; 3],
    /// Constant, linear and quadratic attenuation.
    #[serde(default = "no_attenuation")]
    pub attenuation: [f32; 3],
    /// Makes it a spot.
    #[serde(default)]
    pub spot: Option<SpotDesc>,
    /// Orbit speed about the vertical axis while SPACE is on.
    #[serde(default)]
    pub orbit_rad_per_sec: f64,
}

impl LightDesc {
    /// The course's three coloured lights, as point lights orbiting at the
    /// TP's speed under SPACE.
    pub fn tp_lights() -> Vec<LightDesc> {
        scene::tp_lights()
            .iter()
            .map(|(l, _)| LightDesc {
                position: l.position.truncate().to_array(),
                ambient: l.ambient.truncate().to_array(),
                diffuse: l.diffuse.truncate().to_array(),
                specular: l.specular.truncate().to_array(),
                attenuation: [
                    l.constant_attenuation,
                    l.linear_attenuation,
                    l.quadratic_attenuation,
                ],
                spot: None,
                orbit_rad_per_sec: scene::LIGHT_ORBIT_RAD_PER_SEC,
            })
            .collect()
    }
}

/// White light at full strength.
fn full_intensity() -> [f32; 3] {
    [1.0; 3]
}

/// Constant attenuation 1, no fall-off with distance.
fn no_attenuation() -> [f32; 3] {
    [1.0, 0.0, 0.0]
}
