//! The serde description of a scene file: one `*Desc` type per part, each
//! with the defaults a part may leave out (the course's values). Reading
//! only; what the values must respect is checked in `check.rs`.

use std::collections::BTreeMap;
use std::fmt;

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};

use crate::scene;
use crate::settings::{
    BumpMode, ColorSpace, Illumination, Projection, Settings, Specular, SpotStyle, TerrainMesh,
};

/// The camera (defaults: the course's).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct CameraDesc {
    /// Angle around the vertical axis, degrees.
    pub theta_deg: f32,
    /// Elevation, degrees.
    pub phi_deg: f32,
    /// Distance to the target.
    pub distance: f32,
    /// What is looked at: a point, or a named object.
    pub target: TargetDesc,
    /// Vertical field of view, degrees.
    pub fovy_deg: f32,
    /// Near plane.
    pub near: f32,
    /// Far plane.
    pub far: f32,
}

impl Default for CameraDesc {
    fn default() -> Self {
        let c = crate::camera::Camera::default();
        Self {
            theta_deg: c.theta_deg,
            phi_deg: c.phi_deg,
            distance: c.distance,
            target: TargetDesc::Point(c.target.to_array()),
            fovy_deg: c.fovy_deg,
            near: c.near,
            far: c.far,
        }
    }
}

/// What the camera looks at: a point `(x, y, z)`, or an object's name
/// (`"teapot"`), which stands for that object's position.
#[derive(Clone, Debug, PartialEq)]
pub enum TargetDesc {
    /// A point in world space.
    Point([f32; 3]),
    /// The position of the object of this `name`.
    Object(String),
}

impl Default for TargetDesc {
    /// The origin.
    fn default() -> Self {
        Self::Point([0.0; 3])
    }
}

/// Reads a target from a tuple of three numbers or a string.
struct TargetVisitor;

impl<'de> Visitor<'de> for TargetVisitor {
    type Value = TargetDesc;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a point (x, y, z) or an object's name")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<TargetDesc, E> {
        Ok(TargetDesc::Object(v.to_string()))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<TargetDesc, A::Error> {
        let mut p = [0.0f32; 3];
        for (i, v) in p.iter_mut().enumerate() {
            *v = seq
                .next_element()?
                .ok_or_else(|| de::Error::invalid_length(i, &self))?;
        }
        if seq.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::invalid_length(4, &self));
        }
        Ok(TargetDesc::Point(p))
    }
}

impl<'de> Deserialize<'de> for TargetDesc {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(TargetVisitor)
    }
}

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

/// A material (defaults: the course's).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct MaterialDesc {
    /// Emission.
    pub emission: [f32; 3],
    /// Ambient reflectance.
    pub ambient: [f32; 3],
    /// Diffuse reflectance.
    pub diffuse: [f32; 3],
    /// Specular reflectance.
    pub specular: [f32; 3],
    /// Specular exponent.
    pub shininess: f32,
}

impl Default for MaterialDesc {
    fn default() -> Self {
        Self {
            emission: [0.0; 3],
            ambient: [0.3; 3],
            diffuse: [0.8; 3],
            specular: [1.0; 3],
            shininess: 90.0,
        }
    }
}

/// How a cube's faces take a texture.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
pub enum CubeUvDesc {
    /// The whole texture on every face.
    #[default]
    Whole,
    /// The TP's world map layout.
    WorldMap,
}

/// A mesh: procedural with its parameters, or an OBJ file.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum MeshDesc {
    /// Side 2, centred.
    Cube {
        /// Texture layout.
        #[serde(default)]
        uv: CubeUvDesc,
    },
    /// A UV sphere.
    Sphere {
        /// Radius.
        radius: f32,
        /// Segments around.
        slices: u32,
        /// Segments from pole to pole.
        stacks: u32,
    },
    /// A torus around the vertical axis.
    Torus {
        /// Radius of the ring.
        major_radius: f32,
        /// Radius of the tube.
        minor_radius: f32,
        /// Segments around the ring.
        major_segments: u32,
        /// Segments around the tube.
        minor_segments: u32,
    },
    /// A capped cylinder.
    Cylinder {
        /// Radius.
        radius: f32,
        /// Height.
        height: f32,
        /// Segments around.
        slices: u32,
        /// Segments along.
        stacks: u32,
    },
    /// A capped cone.
    Cone {
        /// Base radius.
        radius: f32,
        /// Height.
        height: f32,
        /// Segments around.
        slices: u32,
        /// Segments along.
        stacks: u32,
    },
    /// Newell's teapot.
    Teapot {
        /// Subdivisions of each patch.
        subdivisions: u32,
    },
    /// A square in the XZ plane, facing +Y.
    Plane {
        /// Half the side.
        half_size: f32,
        /// Subdivisions per side.
        divisions: u32,
    },
    /// A Wavefront OBJ file (MTL optional), relative to the scene file.
    Obj {
        /// The file.
        path: String,
        /// Centre the model and scale it so its bounding box's half
        /// diagonal is this long (for models of unknown size).
        #[serde(default)]
        fit: Option<f32>,
    },
}

/// Textures of an object.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct TexturesDesc {
    /// Colour texture file.
    pub color: Option<String>,
    /// Normal texture file.
    pub normal: Option<String>,
    /// Second colour texture shown where the surface is unlit (day and
    /// night on the Earth).
    pub night: Option<String>,
    /// Slide speed, texture widths per second along s.
    pub slide_per_sec: f64,
    /// Discard texels with `length(rgb) < 0.5` (the TP's rule).
    pub discard_dark: bool,
}

impl Default for TexturesDesc {
    fn default() -> Self {
        Self {
            color: None,
            normal: None,
            night: None,
            slide_per_sec: 0.0,
            discard_dark: true,
        }
    }
}

/// A scale: one number for every axis, or three.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ScaleDesc {
    /// The same on every axis.
    Uniform(f32),
    /// Per axis.
    Axes([f32; 3]),
}

impl Default for ScaleDesc {
    fn default() -> Self {
        ScaleDesc::Uniform(1.0)
    }
}

/// Reads a number or a sequence of exactly three, and otherwise says
/// which forms a scale takes.
struct ScaleVisitor;

impl<'de> serde::de::Visitor<'de> for ScaleVisitor {
    type Value = ScaleDesc;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a scale: one number for every axis (`scale: 2`) or three (`scale: (1, 2, 3)`)")
    }

    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<ScaleDesc, E> {
        Ok(ScaleDesc::Uniform(v as f32))
    }

    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<ScaleDesc, E> {
        Ok(ScaleDesc::Uniform(v as f32))
    }

    fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<ScaleDesc, E> {
        Ok(ScaleDesc::Uniform(v as f32))
    }

    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<ScaleDesc, A::Error> {
        let mut axes = [0.0f32; 3];
        for (i, axis) in axes.iter_mut().enumerate() {
            *axis = seq
                .next_element()?
                .ok_or_else(|| serde::de::Error::invalid_length(i, &self))?;
        }
        let mut extra = 0;
        while seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
            extra += 1;
        }
        if extra > 0 {
            return Err(serde::de::Error::invalid_length(3 + extra, &self));
        }
        Ok(ScaleDesc::Axes(axes))
    }
}

impl<'de> Deserialize<'de> for ScaleDesc {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ScaleVisitor)
    }
}

impl ScaleDesc {
    /// As three factors.
    pub fn axes(self) -> [f32; 3] {
        match self {
            ScaleDesc::Uniform(s) => [s; 3],
            ScaleDesc::Axes(a) => a,
        }
    }
}

/// One object.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObjectDesc {
    /// A name, unique in the scene, for the camera's `target`.
    #[serde(default)]
    pub name: Option<String>,
    /// Its mesh.
    pub mesh: MeshDesc,
    /// A name from `materials`; the course's material when absent.
    #[serde(default)]
    pub material: Option<String>,
    /// Position.
    #[serde(default)]
    pub position: [f32; 3],
    /// Rotation about X, then Y, then Z, in degrees.
    #[serde(default)]
    pub rotation_deg: [f32; 3],
    /// Scale.
    #[serde(default)]
    pub scale: ScaleDesc,
    /// Textures.
    #[serde(default)]
    pub textures: Option<TexturesDesc>,
    /// Turns with SPACE at this speed (rad/s), and is selected: left drags
    /// turn it and `h`/`b` change its shininess.
    #[serde(default)]
    pub spin_rad_per_sec: Option<f64>,
}

/// A grid of objects, for stress scenes: cell `i` uses `meshes[i % n]`
/// and a material of its own hue.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GridDesc {
    /// The meshes, used in turn.
    pub meshes: Vec<MeshDesc>,
    /// Cells along x, y and z.
    pub count: [u32; 3],
    /// Distance between cell centres.
    pub spacing: f32,
    /// Scale of every object.
    #[serde(default)]
    pub scale: ScaleDesc,
    /// Centre of the grid.
    #[serde(default)]
    pub center: [f32; 3],
}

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

/// A whole scene.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct SceneDesc {
    /// The camera.
    pub camera: CameraDesc,
    /// Global lighting.
    pub light_model: LightModelDesc,
    /// Modes at start.
    pub modes: ModesDesc,
    /// Lights, at most [`crate::gpu::MAX_LIGHTS`]; the TP's three
    /// ([`LightDesc::tp_lights`]) when the file leaves them out, none for
    /// `lights: []`.
    pub lights: Vec<LightDesc>,
    /// Named materials.
    pub materials: BTreeMap<String, MaterialDesc>,
    /// Objects.
    pub objects: Vec<ObjectDesc>,
    /// Grids of objects.
    pub grids: Vec<GridDesc>,
    /// The terrain.
    pub terrain: Option<TerrainDesc>,
    /// A key whose mode the right half of the view shows, against the
    /// left half without it (e.g. `"d"` compares the spot styles).
    pub split: Option<String>,
}

impl Default for SceneDesc {
    /// Nothing to see, under the TP's three lights.
    fn default() -> Self {
        Self {
            camera: CameraDesc::default(),
            light_model: LightModelDesc::default(),
            modes: ModesDesc::default(),
            lights: LightDesc::tp_lights(),
            materials: BTreeMap::new(),
            objects: Vec::new(),
            grids: Vec::new(),
            terrain: None,
            split: None,
        }
    }
}

impl SceneDesc {
    /// The point the camera looks at: its `target` point, or the position
    /// of the object it names (the origin if none has the name, which
    /// the checks refuse).
    pub fn camera_target(&self) -> [f32; 3] {
        match &self.camera.target {
            TargetDesc::Point(p) => *p,
            TargetDesc::Object(name) => self
                .objects
                .iter()
                .find(|o| o.name.as_deref() == Some(name.as_str()))
                .map_or([0.0; 3], |o| o.position),
        }
    }

    /// Objects and grid cells the scene asks for.
    pub fn entity_count(&self) -> usize {
        let cells = self.grids.iter().map(|g| {
            g.count
                .iter()
                .fold(1usize, |acc, &c| acc.saturating_mul(c as usize))
        });
        cells.fold(self.objects.len(), usize::saturating_add)
    }
}
