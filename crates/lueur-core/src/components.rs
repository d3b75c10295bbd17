//! The components an entity may carry. A scene declares which entities
//! have which, and the extraction only looks at what is there: an entity
//! without a `TextureSet` is untextured, a light without a `Spot` is a
//! point light.

use glam::{Mat4, Quat, Vec3, Vec4};
use serde::Serialize;

/// Placement of an entity in the world.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Transform {
    /// Position.
    pub translation: Vec3,
    /// Orientation.
    pub rotation: Quat,
    /// Scale along the local axes (may be non-uniform).
    pub scale: Vec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self {
            translation: Vec3::ZERO,
            rotation: Quat::IDENTITY,
            scale: Vec3::ONE,
        }
    }
}

impl Transform {
    /// A uniform scale at the origin.
    pub fn from_scale(scale: f32) -> Self {
        Self {
            scale: Vec3::splat(scale),
            ..Self::default()
        }
    }

    /// Local → world matrix (`matrModel`).
    pub fn matrix(&self) -> Mat4 {
        Mat4::from_scale_rotation_translation(self.scale, self.rotation, self.translation)
    }
}

/// A handle to mesh data that the renderer has uploaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct Mesh(pub u32);

/// A handle to a texture that the renderer has uploaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct TextureId(pub u32);

/// Surface reflectance (the spec's `FrontMaterial`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Material {
    /// Light emitted by the surface itself.
    pub emission: Vec4,
    /// Reflectance of ambient light.
    pub ambient: Vec4,
    /// Lambertian reflectance.
    pub diffuse: Vec4,
    /// Specular reflectance.
    pub specular: Vec4,
    /// Specular exponent.
    pub shininess: f32,
}

impl Default for Material {
    /// The course's material: emission 0, ambient 0.3, diffuse 0.8,
    /// specular 1, shininess 90.
    fn default() -> Self {
        Self {
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            ambient: Vec4::new(0.3, 0.3, 0.3, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(1.0, 1.0, 1.0, 1.0),
            shininess: 90.0,
        }
    }
}

/// A positional light source (one entry of the spec's `LightSource`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Light {
    /// Ambient intensity.
    pub ambient: Vec4,
    /// Diffuse intensity.
    pub diffuse: Vec4,
    /// Specular intensity.
    pub specular: Vec4,
    /// World-space position, w = 1.
    pub position: Vec4,
    /// Constant attenuation coefficient.
    pub constant_attenuation: f32,
    /// Linear attenuation coefficient.
    pub linear_attenuation: f32,
    /// Quadratic attenuation coefficient.
    pub quadratic_attenuation: f32,
}

/// Turns a light into a spot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Spot {
    /// World-space direction of the cone's axis, from the light outwards.
    /// Its length is only used to draw the marker line.
    pub direction: Vec3,
    /// Exponent `c` of Appendix D.3.
    pub exponent: f32,
    /// Opening angle δ in degrees.
    pub angle_deg: f32,
}

/// Where a light goes back to on `0`, and how it orbits under SPACE.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LightRig {
    /// Position before the orbit rotation (moved by right drags).
    pub home: Vec3,
    /// Spot direction before the orbit rotation (turned by middle drags).
    pub home_spot_direction: Vec3,
    /// The position restored by `0`.
    pub initial: Vec3,
    /// The spot direction restored by `0`.
    pub initial_spot_direction: Vec3,
    /// Current orbit angle about the vertical axis, in `[0, 2π)`.
    pub orbit_rad: f64,
    /// Orbit speed while SPACE is on.
    pub orbit_rad_per_sec: f64,
}

/// Colour and normal textures, and how they slide.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TextureSet {
    /// Colour texture and its `iTexCoul` number.
    pub color: Option<TextureSlot>,
    /// Normal texture and its `iTexNorm` number.
    pub normal: Option<TextureSlot>,
    /// Texture shown where the surface is unlit (`iTexNuit`).
    pub night: Option<TextureSlot>,
    /// Discard colour texels with `length(rgb) < 0.5` (the TP's rule).
    pub discard_dark: bool,
    /// Slide speed in texture widths per second along `s`.
    pub slide_per_sec: f64,
    /// Current slide offset, wrapped to `[0, 1)` (`tempsGlissement`).
    pub slide_offset: f64,
}

impl Default for TextureSet {
    fn default() -> Self {
        Self {
            color: None,
            normal: None,
            night: None,
            discard_dark: true,
            slide_per_sec: 0.0,
            slide_offset: 0.0,
        }
    }
}

/// A texture bound to a texture set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct TextureSlot {
    /// The uploaded texture.
    pub id: TextureId,
    /// The number the shaders see (non-zero).
    pub number: i32,
}

/// A terrain displaced by a heightmap in the tessellation shaders.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Terrain {
    /// Half the side of the square plane (the course uses 10).
    pub half_size: f32,
    /// Patches along each side (1 is the course's single patch).
    pub patches: u32,
    /// Height added for a texel of 1 (the course uses 5).
    pub height_scale: f32,
    /// The grayscale heightmap.
    pub heightmap: TextureId,
    /// Levels from the distance to the eye instead of the uniforms.
    pub distance_lod: bool,
}

/// Turns an entity about its local vertical axis while SPACE is on.
/// [`crate::systems::spin_objects`] writes its `Transform::rotation`: the
/// drags' rotation (when it is [`Selected`]), then `rest`, then the spin.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Spin {
    /// Orientation at angle 0, the one the scene placed it in.
    pub rest: Quat,
    /// Current angle, in `[0, 2π)`.
    pub angle_rad: f64,
    /// Speed while SPACE is on.
    pub rad_per_sec: f64,
}

/// An entity the object keys act on: left drags turn it, `h`/`b` and the
/// panel change its shininess, and the state report describes it. The TP
/// selects its model; a scene file selects the objects that spin. With
/// nothing selected, `h`/`b` change every material and left drags do
/// nothing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Selected {
    /// Rotation added by left drags, in world space (the identity at
    /// first and after `0`). It turns the entity through its [`Spin`]: a
    /// selected entity without one keeps its transform.
    pub user_rotation: Quat,
}

impl Default for Selected {
    fn default() -> Self {
        Self {
            user_rotation: Quat::IDENTITY,
        }
    }
}

/// The TP's catalog model: `m`, `t` and `e` swap its mesh and textures,
/// and the TP hides it while the terrain is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct TpModel;

/// Not drawn. Set and cleared by the systems of the scene that hides it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Hidden;

/// Draw both faces, lighting back faces with the flipped normal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct TwoSided;
