//! The state report printed by `--print-state`: every mode and value the
//! keys change, and the matrices of the selected object, so that tools
//! outside the viewer can check a picture against the numbers.

use glam::{Mat4, UVec2};
use hecs::World;
use serde::Serialize;

use crate::components::{Light, Material, Selected, Spin, Spot, Terrain, TextureSet, Transform};
use crate::systems::Resources;

/// One light, in world and camera space.
#[derive(Clone, Debug, Serialize)]
pub struct LightReport {
    /// World-space position.
    pub position_world: [f32; 3],
    /// Camera-space position.
    pub position_camera: [f32; 3],
    /// World-space spot direction (absent for a point light).
    pub spot_direction_world: Option<[f32; 3]>,
    /// Camera-space spot direction as the shaders use it
    /// (`mat3(matrVisu) · −spotDirection`, normalised).
    pub spot_direction_camera: Option<[f32; 3]>,
    /// Spot exponent.
    pub spot_exponent: Option<f32>,
    /// Spot opening angle in degrees.
    pub spot_angle_deg: Option<f32>,
    /// Diffuse intensity.
    pub diffuse: [f32; 4],
}

/// The selected object (the TP's model).
#[derive(Clone, Debug, Serialize)]
pub struct ModelReport {
    /// Its material.
    pub material: Material,
    /// `matrModel`, column-major.
    pub model_matrix: [f32; 16],
    /// Slide offset sent as `tempsGlissement`.
    pub slide_offset: f64,
    /// `iTexCoul`.
    pub i_tex_coul: i32,
    /// `iTexNorm`.
    pub i_tex_norm: i32,
    /// Automatic rotation angle (0 for an object that does not spin).
    pub spin_rad: f64,
}

/// Everything `--print-state` prints.
#[derive(Clone, Debug, Serialize)]
pub struct StateReport {
    /// Modes and knobs.
    pub settings: crate::settings::Settings,
    /// Viewport in pixels.
    pub viewport: [u32; 2],
    /// The camera: its angles, distance, target and planes.
    pub camera: crate::camera::Camera,
    /// Eye position.
    pub camera_eye: [f32; 3],
    /// Target position.
    pub camera_target: [f32; 3],
    /// `matrVisu`, column-major.
    pub view_matrix: [f32; 16],
    /// `matrProj`, column-major.
    pub projection_matrix: [f32; 16],
    /// The first selected object, when the scene has one.
    pub model: Option<ModelReport>,
    /// The lights, in the order of the `LightSource` block.
    pub lights: Vec<LightReport>,
    /// The terrain, when the scene has one.
    pub terrain: Option<Terrain>,
    /// Frames stepped.
    pub frame: u64,
    /// Simulated seconds.
    pub elapsed_secs: f64,
}

fn mat(m: Mat4) -> [f32; 16] {
    m.to_cols_array()
}

/// Builds the report for the current state.
pub fn report(world: &World, res: &Resources, viewport: UVec2) -> StateReport {
    let view = res.camera.view();
    let model = world
        .query::<(
            &Selected,
            &Transform,
            Option<&Spin>,
            Option<&Material>,
            Option<&TextureSet>,
        )>()
        .iter()
        .next()
        .map(|(_, t, spin, mat_, tex)| ModelReport {
            material: mat_.copied().unwrap_or_default(),
            model_matrix: mat(t.matrix()),
            slide_offset: tex.map_or(0.0, |t| t.slide_offset),
            i_tex_coul: tex.and_then(|t| t.color).map_or(0, |s| s.number),
            i_tex_norm: tex.and_then(|t| t.normal).map_or(0, |s| s.number),
            spin_rad: spin.map_or(0.0, |s| s.angle_rad),
        });
    let mut lights: Vec<_> = world
        .query::<(hecs::Entity, &Light, Option<&Spot>)>()
        .iter()
        .map(|(e, l, s)| (e.id(), *l, s.copied()))
        .collect();
    lights.sort_by_key(|(id, _, _)| *id);
    let lights = lights
        .into_iter()
        .map(|(_, l, s)| LightReport {
            position_world: l.position.truncate().to_array(),
            position_camera: view.transform_point3(l.position.truncate()).to_array(),
            spot_direction_world: s.map(|s| s.direction.to_array()),
            spot_direction_camera: s.map(|s| {
                view.transform_vector3(-s.direction)
                    .normalize_or_zero()
                    .to_array()
            }),
            spot_exponent: s.map(|s| s.exponent),
            spot_angle_deg: s.map(|s| s.angle_deg),
            diffuse: l.diffuse.to_array(),
        })
        .collect();
    StateReport {
        settings: res.settings.clone(),
        viewport: viewport.to_array(),
        camera: res.camera,
        camera_eye: res.camera.eye().to_array(),
        camera_target: res.camera.target.to_array(),
        view_matrix: mat(view),
        projection_matrix: mat(res.camera.projection(
            res.settings.projection,
            viewport.x,
            viewport.y,
        )),
        model,
        lights,
        terrain: world.query::<&Terrain>().iter().next().copied(),
        frame: res.time.frame,
        elapsed_secs: res.time.elapsed_secs,
    }
}
