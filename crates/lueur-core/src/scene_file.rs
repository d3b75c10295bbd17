//! Scene files: a RON description of what a scene contains — camera,
//! lights, materials, objects (procedural meshes with parameters, or OBJ
//! files), texture sets, spots, a terrain — and nothing else. Parsing is
//! pure and strict: unknown fields are errors, every error names the file
//! and the line and column (or the entry) at fault, and no input makes it
//! panic (it is fuzzed).
//!
//! Turning a description into entities, meshes and textures is the
//! application's job; this module only reads and checks.

use std::collections::BTreeMap;
use std::fmt;

use serde::Deserialize;

use crate::gpu::MAX_LIGHTS;

/// Most entities a scene may ask for (objects plus grid cells).
pub const MAX_ENTITIES: usize = 100_000;

/// Largest segment count of a procedural mesh in a scene.
pub const MAX_SEGMENTS: u32 = 1024;

/// Why a scene file was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// The file's name, as given.
    pub file: String,
    /// Line and column (1-based), when the syntax is at fault.
    pub position: Option<(usize, usize)>,
    /// What was wrong, and where in the scene when it is a value.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.position {
            Some((line, col)) => write!(f, "{}:{line}:{col}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for SceneError {}

fn three() -> [f32; 3] {
    [1.0, 1.0, 1.0]
}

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
    /// The point looked at.
    pub target: [f32; 3],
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
            target: c.target.to_array(),
            fovy_deg: c.fovy_deg,
            near: c.near,
            far: c.far,
        }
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
    #[serde(default = "one")]
    pub exponent: f32,
    /// Opening angle δ in degrees.
    #[serde(default = "twenty")]
    pub angle_deg: f32,
}

fn one() -> f32 {
    1.0
}

fn twenty() -> f32 {
    20.0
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
    #[serde(default = "three")]
    pub diffuse: [f32; 3],
    /// Specular intensity.
    #[serde(default = "three")]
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
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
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
    /// Turns with SPACE and left drags, at this speed (rad/s).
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
    #[serde(default = "ten")]
    pub half_size: f32,
    /// Patches per side.
    #[serde(default = "one_u32")]
    pub patches: u32,
    /// Height for a texel of 1.
    #[serde(default = "five")]
    pub height_scale: f32,
    /// Levels from the distance to the eye.
    #[serde(default)]
    pub distance_lod: bool,
    /// A colour texture, used when the terrain is lit.
    #[serde(default)]
    pub color: Option<String>,
}

fn ten() -> f32 {
    10.0
}

fn five() -> f32 {
    5.0
}

fn one_u32() -> u32 {
    1
}

/// The viewer's modes at start, by the names of the state report.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ModesDesc {
    /// `gouraud` or `phong`.
    pub illumination: Option<String>,
    /// `phong` or `blinn`.
    pub specular: Option<String>,
    /// Spots on.
    pub spots: Option<bool>,
    /// `opengl` or `direct3d`.
    pub spot_style: Option<String>,
    /// `simplified` or `tangent-space`.
    pub bump_mode: Option<String>,
    /// `perspective` or `orthographic`.
    pub projection: Option<String>,
    /// Axes and light markers.
    pub show_axes: Option<bool>,
    /// Terrain shown.
    pub show_terrain: Option<bool>,
    /// Terrain lit.
    pub terrain_lit: Option<bool>,
    /// Tessellation levels (inner, outer).
    pub tess_levels: Option<[u32; 2]>,
    /// Textures slide from the start.
    pub time_running: Option<bool>,
    /// Objects turn from the start.
    pub auto_rotate: Option<bool>,
}

/// A whole scene.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct SceneDesc {
    /// The camera.
    pub camera: CameraDesc,
    /// Global lighting.
    pub light_model: LightModelDesc,
    /// Modes at start.
    pub modes: ModesDesc,
    /// Lights, at most [`MAX_LIGHTS`].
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

fn finite(values: &[f32]) -> bool {
    values.iter().all(|v| v.is_finite())
}

impl SceneDesc {
    /// Objects and grid cells the scene asks for.
    pub fn entity_count(&self) -> usize {
        let cells = self.grids.iter().map(|g| {
            g.count
                .iter()
                .fold(1usize, |acc, &c| acc.saturating_mul(c as usize))
        });
        cells.fold(self.objects.len(), usize::saturating_add)
    }

    fn check(&self) -> Result<(), String> {
        if self.lights.len() > MAX_LIGHTS {
            return Err(format!(
                "{} lights: at most {MAX_LIGHTS} are supported",
                self.lights.len()
            ));
        }
        let spots = self.lights.iter().filter(|l| l.spot.is_some()).count();
        if spots != 0 && spots != self.lights.len() {
            return Err("some lights have a spot and others do not: the LightSource block turns every light into a spot when spots are on, so give every light a spot (angle_deg: 90 lights a half-space) or none".into());
        }
        for (i, l) in self.lights.iter().enumerate() {
            let mut v = vec![];
            v.extend(l.position);
            v.extend(l.ambient);
            v.extend(l.diffuse);
            v.extend(l.specular);
            v.extend(l.attenuation);
            if !finite(&v) || !l.orbit_rad_per_sec.is_finite() {
                return Err(format!("lights[{i}]: every value must be a finite number"));
            }
            if l.attenuation.iter().any(|&a| a < 0.0) {
                return Err(format!("lights[{i}]: attenuation coefficients must be ≥ 0"));
            }
            if let Some(s) = &l.spot {
                if !finite(&s.direction) || !s.exponent.is_finite() || !s.angle_deg.is_finite() {
                    return Err(format!(
                        "lights[{i}].spot: every value must be a finite number"
                    ));
                }
                if !(0.0..=90.0).contains(&s.angle_deg) || s.exponent < 0.0 {
                    return Err(format!(
                        "lights[{i}].spot: angle_deg must be in [0, 90] and exponent ≥ 0"
                    ));
                }
            }
        }
        let mut shared = self.lights.iter().filter_map(|l| l.spot.as_ref());
        if let Some(first) = shared.next() {
            if shared.any(|s| s.exponent != first.exponent || s.angle_deg != first.angle_deg) {
                return Err("spots differ in exponent or angle: the LightSource block has one spotExponent and one spotAngleOuverture for every light".into());
            }
        }
        for (name, m) in &self.materials {
            let mut v = vec![m.shininess];
            v.extend(m.emission);
            v.extend(m.ambient);
            v.extend(m.diffuse);
            v.extend(m.specular);
            if !finite(&v) || m.shininess < 0.0 {
                return Err(format!(
                    "materials[\"{name}\"]: values must be finite and shininess ≥ 0"
                ));
            }
        }
        for (i, o) in self.objects.iter().enumerate() {
            let at = format!("objects[{i}]");
            check_mesh(&o.mesh).map_err(|e| format!("{at}.mesh: {e}"))?;
            if let Some(m) = &o.material {
                if !self.materials.contains_key(m) {
                    let known: Vec<&str> = self.materials.keys().map(String::as_str).collect();
                    return Err(format!(
                        "{at}: unknown material `{m}` (known: {})",
                        if known.is_empty() {
                            "none".to_string()
                        } else {
                            known.join(", ")
                        }
                    ));
                }
            }
            let mut v = vec![];
            v.extend(o.position);
            v.extend(o.rotation_deg);
            v.extend(o.scale.axes());
            if !finite(&v) || o.spin_rad_per_sec.is_some_and(|s| !s.is_finite()) {
                return Err(format!("{at}: every value must be a finite number"));
            }
            if let Some(t) = &o.textures {
                if !t.slide_per_sec.is_finite() {
                    return Err(format!("{at}.textures: slide_per_sec must be finite"));
                }
            }
        }
        for (i, g) in self.grids.iter().enumerate() {
            if g.meshes.is_empty() {
                return Err(format!("grids[{i}]: meshes is empty"));
            }
            for (k, m) in g.meshes.iter().enumerate() {
                check_mesh(m).map_err(|e| format!("grids[{i}].meshes[{k}]: {e}"))?;
            }
            if !g.spacing.is_finite() || !finite(&g.center) || !finite(&g.scale.axes()) {
                return Err(format!("grids[{i}]: every value must be a finite number"));
            }
        }
        if self.entity_count() > MAX_ENTITIES {
            return Err(format!(
                "{} objects: at most {MAX_ENTITIES} are supported",
                self.entity_count()
            ));
        }
        if let Some(t) = &self.terrain {
            if !t.half_size.is_finite() || !t.height_scale.is_finite() || t.half_size <= 0.0 {
                return Err("terrain: half_size must be > 0 and values finite".into());
            }
            if !(1..=64).contains(&t.patches) {
                return Err("terrain: patches must be in [1, 64]".into());
            }
        }
        let c = &self.camera;
        let v = [
            c.theta_deg,
            c.phi_deg,
            c.distance,
            c.fovy_deg,
            c.near,
            c.far,
        ];
        if !finite(&v) || !finite(&c.target) || c.near <= 0.0 || c.far <= c.near {
            return Err("camera: values must be finite, with 0 < near < far".into());
        }
        if !finite(&self.light_model.ambient) {
            return Err("light_model: ambient must be finite".into());
        }
        if let Some(k) = &self.split {
            split_command(k)?;
        }
        self.modes
            .apply(&mut crate::settings::Settings::default())?;
        Ok(())
    }
}

/// The commands a split view can compare: those that only change how the
/// same scene is drawn.
pub const SPLIT_COMMANDS: &[crate::commands::Command] = {
    use crate::commands::Command::*;
    &[
        CycleIllumination,
        ToggleBlinn,
        ToggleSpots,
        ToggleSpotStyle,
        ToggleShowNormals,
        ToggleWireframe,
        ToggleBumpMode,
        ToggleProjection,
        ToggleTerrainLighting,
    ]
};

/// The command of a split-view key, if it is one a split can compare.
pub fn split_command(key: &str) -> Result<crate::commands::Command, String> {
    let keys = || {
        crate::commands::KEY_TABLE
            .iter()
            .filter(|b| SPLIT_COMMANDS.contains(&b.command))
            .map(|b| b.key)
            .collect::<Vec<_>>()
            .join(" ")
    };
    match crate::commands::binding(key) {
        Some(b) if SPLIT_COMMANDS.contains(&b.command) => Ok(b.command),
        _ => Err(format!(
            "split: `{key}` is not one of the keys a split view compares: {}",
            keys()
        )),
    }
}

impl ModesDesc {
    /// Applies the modes to `settings`; a name that is not a mode is an error.
    pub fn apply(&self, settings: &mut crate::settings::Settings) -> Result<(), String> {
        use crate::settings::{BumpMode, Illumination, Projection, Specular, SpotStyle};
        fn pick<T: Copy>(
            field: &str,
            value: &Option<String>,
            parse: fn(&str) -> Option<T>,
            all: &[T],
            label: fn(T) -> &'static str,
        ) -> Result<Option<T>, String> {
            match value {
                None => Ok(None),
                Some(v) => parse(v).map(Some).ok_or_else(|| {
                    let names: Vec<&str> = all.iter().map(|t| label(*t)).collect();
                    format!("modes.{field}: `{v}` is not one of {}", names.join(", "))
                }),
            }
        }
        let s = settings;
        if let Some(v) = pick(
            "illumination",
            &self.illumination,
            Illumination::from_label,
            Illumination::ALL,
            Illumination::label,
        )? {
            s.illumination = v;
        }
        if let Some(v) = pick(
            "specular",
            &self.specular,
            Specular::from_label,
            Specular::ALL,
            Specular::label,
        )? {
            s.specular = v;
        }
        if let Some(v) = pick(
            "spot_style",
            &self.spot_style,
            SpotStyle::from_label,
            SpotStyle::ALL,
            SpotStyle::label,
        )? {
            s.spot_style = v;
        }
        if let Some(v) = pick(
            "bump_mode",
            &self.bump_mode,
            BumpMode::from_label,
            BumpMode::ALL,
            BumpMode::label,
        )? {
            s.bump_mode = v;
        }
        if let Some(v) = pick(
            "projection",
            &self.projection,
            Projection::from_label,
            Projection::ALL,
            Projection::label,
        )? {
            s.projection = v;
        }
        let flags = [
            (self.spots, &mut s.spots),
            (self.show_axes, &mut s.show_axes),
            (self.show_terrain, &mut s.show_terrain),
            (self.terrain_lit, &mut s.terrain_lit),
            (self.time_running, &mut s.time_running),
            (self.auto_rotate, &mut s.auto_rotate),
        ];
        for (value, flag) in flags {
            if let Some(v) = value {
                *flag = v;
            }
        }
        if let Some([inner, outer]) = self.tess_levels {
            s.tess_inner = s.step_tess_level(inner, 0);
            s.tess_outer = s.step_tess_level(outer, 0);
        }
        Ok(())
    }
}

fn check_mesh(m: &MeshDesc) -> Result<(), String> {
    let segs = |n: u32| n <= MAX_SEGMENTS;
    let len = |v: f32| v.is_finite() && v >= 0.0;
    let ok = match m {
        MeshDesc::Cube { .. } => true,
        MeshDesc::Sphere {
            radius,
            slices,
            stacks,
        } => len(*radius) && segs(*slices) && segs(*stacks),
        MeshDesc::Torus {
            major_radius,
            minor_radius,
            major_segments,
            minor_segments,
        } => {
            len(*major_radius)
                && len(*minor_radius)
                && segs(*major_segments)
                && segs(*minor_segments)
        }
        MeshDesc::Cylinder {
            radius,
            height,
            slices,
            stacks,
        }
        | MeshDesc::Cone {
            radius,
            height,
            slices,
            stacks,
        } => len(*radius) && len(*height) && segs(*slices) && segs(*stacks),
        MeshDesc::Teapot { subdivisions } => *subdivisions <= 64,
        MeshDesc::Plane {
            half_size,
            divisions,
        } => len(*half_size) && segs(*divisions),
        MeshDesc::Obj { path, fit } => {
            !path.is_empty() && fit.is_none_or(|f| f.is_finite() && f > 0.0)
        }
    };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "parameters out of range (lengths finite and ≥ 0, segments ≤ {MAX_SEGMENTS}, teapot subdivisions ≤ 64, a path): {m:?}"
        ))
    }
}

/// Parses and checks a scene. `file` names the source in messages.
pub fn parse_scene(text: &str, file: &str) -> Result<SceneDesc, SceneError> {
    let desc: SceneDesc = ron::Options::default()
        .from_str(text)
        .map_err(|e| SceneError {
            file: file.to_string(),
            position: Some((e.position.line, e.position.col)),
            message: e.code.to_string(),
        })?;
    desc.check().map_err(|message| SceneError {
        file: file.to_string(),
        position: None,
        message,
    })?;
    Ok(desc)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = r#"
(
    lights: [(position: (0, 5, 10), diffuse: (1, 1, 1))],
    materials: { "gold": (diffuse: (0.8, 0.6, 0.2), shininess: 40) },
    objects: [
        (mesh: Sphere(radius: 1, slices: 32, stacks: 16), material: Some("gold"), scale: 5),
        (mesh: Cube(), position: (6, 0, 0), scale: (1, 2, 3), textures: Some((color: Some("textures/wall.png")))),
    ],
)
"#;

    #[test]
    fn a_small_scene_parses_with_defaults() {
        let s = parse_scene(SMALL, "small.ron").unwrap();
        assert_eq!(s.lights.len(), 1);
        assert_eq!(s.lights[0].attenuation, [1.0, 0.0, 0.0]);
        assert_eq!(s.objects[0].scale.axes(), [5.0; 3]);
        assert_eq!(s.objects[1].scale.axes(), [1.0, 2.0, 3.0]);
        assert_eq!(s.materials["gold"].ambient, [0.3; 3]);
        assert!(s.objects[1].textures.as_ref().unwrap().discard_dark);
        assert_eq!(s.camera, CameraDesc::default());
    }

    #[test]
    fn syntax_errors_give_line_and_column() {
        let bad = "(\n    lights: [(position: (0, 5, 10)],\n)";
        let e = parse_scene(bad, "bad.ron").unwrap_err();
        assert_eq!(e.position.map(|p| p.0), Some(2));
        assert!(e.to_string().starts_with("bad.ron:2:"), "{e}");
    }

    #[test]
    fn unknown_fields_are_errors() {
        let e =
            parse_scene("(lights: [(position: (0,0,0), colour: (1,1,1))])", "f.ron").unwrap_err();
        assert!(e.message.contains("colour"), "{e}");
        let e = parse_scene("(objectz: [])", "f.ron").unwrap_err();
        assert!(e.message.contains("objectz"), "{e}");
    }

    #[test]
    fn meaning_errors_name_the_entry() {
        let cases = [
            (
                "(objects: [(mesh: Cube(), material: Some(\"gld\"))])",
                "objects[0]: unknown material `gld`",
            ),
            (
                "(objects: [(mesh: Sphere(radius: 1, slices: 5000, stacks: 3))])",
                "objects[0].mesh",
            ),
            (
                "(lights: [(position: (0,0,0), spot: Some((direction: (0,0,-1)))), (position: (1,1,1))])",
                "some lights have a spot",
            ),
            (
                "(grids: [(meshes: [Cube()], count: (1000, 1000, 1), spacing: 1)])",
                "at most 100000",
            ),
            ("(split: Some(\"zz\"))", "split"),
            ("(camera: (near: 0))", "camera"),
        ];
        for (text, want) in cases {
            let e = parse_scene(text, "s.ron").unwrap_err().to_string();
            assert!(e.contains(want), "{text}: {e}");
        }
        let nine = format!("(lights: [{}])", "(position: (0,0,0)),".repeat(9));
        assert!(
            parse_scene(&nine, "s.ron")
                .unwrap_err()
                .message
                .contains("at most 8")
        );
    }

    #[test]
    fn garbage_never_panics() {
        let mut seed = 12345u64;
        let alphabet = b"()[]{}:,\"0123456789.-eE abcdefghijklmnopqrstuvwxyzSCTO_\n";
        for _ in 0..2000 {
            let len = (seed % 200) as usize;
            let text: String = (0..len)
                .map(|_| {
                    seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    alphabet[(seed >> 33) as usize % alphabet.len()] as char
                })
                .collect();
            let _ = parse_scene(&text, "fuzz.ron");
        }
    }
}
