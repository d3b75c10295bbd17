//! The serde description of a scene file: one `*Desc` type per part, each
//! with the defaults a part may leave out (the course's values). Reading
//! only; what the values must respect is checked in `check.rs`.
//!
//! This file holds the whole scene, [`SceneDesc`]; its parts are in the
//! modules below, one concern each.

use std::collections::BTreeMap;

use serde::Deserialize;

mod camera;
mod lights;
mod modes;
mod objects;
mod terrain;

pub use camera::{CameraDesc, TargetDesc};
pub use lights::{LightDesc, LightModelDesc, SpotDesc};
pub use modes::ModesDesc;
pub use objects::{
    CubeUvDesc, GridDesc, MaterialDesc, MeshDesc, ObjectDesc, ScaleDesc, TexturesDesc,
};
pub use terrain::TerrainDesc;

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
