//! What an object is made of — its material, mesh, textures and scale —
//! then the object itself ([`ObjectDesc`]) and the grids of objects of the
//! stress scenes ([`GridDesc`]).

use serde::Deserialize;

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
