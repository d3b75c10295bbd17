//! The TP scene: one model at the origin, three coloured positional
//! lights and the terrain, with the course's default values, and the
//! systems that only this scene runs (the model the keys choose, hidden
//! while the terrain shows). The meshes and textures come from a
//! [`TpCatalog`] of handles that the application uploaded, so this module
//! stays free of GL and files.

use glam::{Quat, Vec3, Vec4};
use hecs::{Entity, World};

use crate::components::{
    Hidden, Light, LightRig, Material, Mesh, Selected, Spin, Spot, Terrain, TextureId, TextureSet,
    TextureSlot, TpModel, Transform,
};
use crate::settings::{ColorTexture, ModelKind, NormalTexture, Settings};

/// Handles of everything the TP viewer can show.
#[derive(Clone, Debug, PartialEq)]
pub struct TpCatalog {
    /// One mesh per [`ModelKind`], in its order.
    pub meshes: [Mesh; 6],
    /// The cube with world-map texture coordinates, used with the Earth.
    pub cube_world_map: Mesh,
    /// One texture per [`ColorTexture`] (index 0, "none", is `None`; a
    /// texture that failed to load holds the fallback texture).
    pub colors: [Option<TextureId>; 6],
    /// One texture per [`NormalTexture`], likewise.
    pub normals: [Option<TextureId>; 6],
    /// The terrain's heightmap.
    pub heightmap: Option<TextureId>,
}

impl TpCatalog {
    /// Handles numbered in order (meshes 0–6, colours 1–5, normals
    /// 11–15, heightmap 20) standing for nothing uploaded: for tests and
    /// benchmarks of the pure crates, which never look behind a handle.
    pub fn placeholder() -> Self {
        Self {
            meshes: std::array::from_fn(|i| Mesh(i as u32)),
            cube_world_map: Mesh(6),
            colors: std::array::from_fn(|i| (i > 0).then_some(TextureId(i as u32))),
            normals: std::array::from_fn(|i| (i > 0).then_some(TextureId(10 + i as u32))),
            heightmap: Some(TextureId(20)),
        }
    }

    /// The mesh for a model, with the world-map cube for the Earth.
    pub fn mesh(&self, kind: ModelKind, earth: bool) -> Mesh {
        if kind == ModelKind::Cube && earth {
            self.cube_world_map
        } else {
            self.meshes[kind.index()]
        }
    }

    /// The colour texture slot; its number is the spec's `iTexCoul`.
    pub fn color(&self, t: ColorTexture) -> Option<TextureSlot> {
        self.colors[t.index()].map(|id| TextureSlot {
            id,
            number: t.index() as i32,
        })
    }

    /// The normal texture slot; its number is the spec's `iTexNorm`.
    pub fn normal(&self, t: NormalTexture) -> Option<TextureSlot> {
        self.normals[t.index()].map(|id| TextureSlot {
            id,
            number: t.index() as i32,
        })
    }
}

/// The entities of the TP scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TpScene {
    /// The displayed model.
    pub model: Entity,
    /// The three lights.
    pub lights: [Entity; 3],
    /// The terrain, when a heightmap exists.
    pub terrain: Option<Entity>,
}

/// The model's scale: the meshes are about 2 units across.
pub const MODEL_SCALE: f32 = 5.0;

/// Speed of the model's automatic rotation.
pub const MODEL_SPIN_RAD_PER_SEC: f64 = 0.5;

/// Speed of the lights' orbit.
pub const LIGHT_ORBIT_RAD_PER_SEC: f64 = 0.4;

/// The course's spot exponent `c`.
pub const SPOT_EXPONENT: f32 = 1.0;

/// The course's spot opening angle δ, in degrees.
pub const SPOT_ANGLE_DEG: f32 = 20.0;

/// Half the side of the course's terrain.
pub const TERRAIN_HALF_SIZE: f32 = 10.0;

/// Height of the course's terrain for a heightmap texel of 1.
pub const TERRAIN_HEIGHT_SCALE: f32 = 5.0;

/// Texture slide speed, in texture widths per second: the Earth turns
/// once every 20 seconds.
pub const SLIDE_PER_SEC: f64 = 0.05;

/// The course's three lights: position, ambient, diffuse, specular and
/// spot direction (the course also normalises its w = 1 into these
/// directions; lueur uses the 3-D vectors).
pub fn tp_lights() -> [(Light, Spot); 3] {
    let positions = [
        Vec3::new(-7.3, -6.8, 5.0),
        Vec3::new(7.5, 5.5, 14.0),
        Vec3::new(0.3, 5.8, -12.0),
    ];
    let ambient = [
        Vec4::new(0.3, 0.1, 0.1, 1.0),
        Vec4::new(0.1, 0.3, 0.1, 1.0),
        Vec4::new(0.1, 0.1, 0.3, 1.0),
    ];
    let diffuse = [
        Vec4::new(1.0, 0.3, 0.3, 1.0),
        Vec4::new(0.3, 1.0, 0.3, 1.0),
        Vec4::new(0.3, 0.3, 1.0, 1.0),
    ];
    let specular = [
        Vec4::new(1.0, 0.5, 0.5, 1.0),
        Vec4::new(0.5, 1.0, 0.5, 1.0),
        Vec4::new(0.5, 0.5, 1.0, 1.0),
    ];
    let directions = [
        Vec3::new(2.5, 2.6, -1.6),
        Vec3::new(-1.6, -1.2, -3.4),
        Vec3::new(-0.2, -1.6, 3.6),
    ];
    std::array::from_fn(|i| {
        (
            Light {
                ambient: ambient[i],
                diffuse: diffuse[i],
                specular: specular[i],
                position: positions[i].extend(1.0),
                constant_attenuation: 1.0,
                linear_attenuation: 0.0,
                quadratic_attenuation: 0.0,
            },
            Spot {
                direction: 4.0 * directions[i].normalize(),
                exponent: SPOT_EXPONENT,
                angle_deg: SPOT_ANGLE_DEG,
            },
        )
    })
}

/// Spawns the TP scene into `world`.
pub fn spawn_tp_scene(world: &mut World, catalog: &TpCatalog) -> TpScene {
    let model = world.spawn((
        catalog.mesh(ModelKind::Cube, false),
        Transform::from_scale(MODEL_SCALE),
        Material::default(),
        TextureSet {
            slide_per_sec: SLIDE_PER_SEC,
            ..TextureSet::default()
        },
        Spin {
            rest: Quat::IDENTITY,
            angle_rad: 0.0,
            rad_per_sec: MODEL_SPIN_RAD_PER_SEC,
        },
        Selected::default(),
        TpModel,
    ));
    let lights = tp_lights().map(|(light, spot)| {
        let home = light.position.truncate();
        world.spawn((
            light,
            spot,
            LightRig {
                home,
                home_spot_direction: spot.direction,
                initial: home,
                initial_spot_direction: spot.direction,
                orbit_rad: 0.0,
                orbit_rad_per_sec: LIGHT_ORBIT_RAD_PER_SEC,
            },
        ))
    });
    let terrain = catalog.heightmap.map(|heightmap| {
        world.spawn((
            Terrain {
                half_size: TERRAIN_HALF_SIZE,
                patches: 1,
                height_scale: TERRAIN_HEIGHT_SCALE,
                heightmap,
                distance_lod: false,
            },
            Transform::default(),
            Material::default(),
            TextureSet::default(),
        ))
    });
    TpScene {
        model,
        lights,
        terrain,
    }
}

/// The TP scene's own systems, in one pass over the TP model: it shows
/// the catalog entry the settings name (the cube with the world-map
/// coordinates when the texture is the Earth), then hides it while the
/// terrain is shown (`9`): the TP shows one or the other. Only a change of
/// visibility moves the entity, so a steady state costs one query and no
/// allocation.
pub fn update_tp_scene(world: &mut World, settings: &Settings, catalog: &TpCatalog) {
    let earth = settings.color_texture == ColorTexture::Earth;
    let mesh = catalog.mesh(settings.model, earth);
    let color = catalog.color(settings.color_texture);
    let normal = catalog.normal(settings.normal_texture);
    let hide = settings.show_terrain;
    let mut changed: Vec<Entity> = Vec::new();
    for (e, _, m, textures, hidden) in world.query_mut::<(
        Entity,
        &TpModel,
        Option<&mut Mesh>,
        Option<&mut TextureSet>,
        Option<&Hidden>,
    )>() {
        if let (Some(m), Some(textures)) = (m, textures) {
            *m = mesh;
            textures.color = color;
            textures.normal = normal;
        }
        if hidden.is_some() != hide {
            changed.push(e);
        }
    }
    for e in changed {
        // The entities come from the query above, so they exist.
        if hide {
            let _ = world.insert_one(e, Hidden);
        } else {
            let _ = world.remove_one::<Hidden>(e);
        }
    }
}
