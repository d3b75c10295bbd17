//! World → frame data. Extraction reads the world once per frame and
//! copies what drawing needs into plain structs: camera matrices, the
//! uniform blocks, one draw item per mesh not marked [`Hidden`] and the
//! line overlay. It is read-only and allocation-free once the buffers have
//! grown; no GL call and no world query happen after it. It holds no
//! policy of any scene: what a scene hides, its systems mark.

use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4, UVec2, Vec3, Vec4};
use hecs::{Entity, World};

use crate::camera::Camera;
use crate::components::{
    Hidden, Light, Material, Mesh, Spot, Terrain, TextureId, TextureSet, TextureSlot, Transform,
};
use crate::gpu::{GpuLightModel, GpuLightSource, GpuMaterial, MAX_LIGHTS};
use crate::render_config::RenderConfig;
use crate::settings::{BumpMode, Settings, Specular, SpotStyle, TerrainMesh};
use crate::switches::{DrawVars, Switches, TextureNumbers};

/// The global lighting terms (the spec's `LightModel`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct LightModel {
    /// Global ambient light.
    pub ambient: Vec4,
    /// Light back faces with the flipped normal.
    pub two_side: bool,
}

impl Default for LightModel {
    /// The course's global ambient of 0.2.
    fn default() -> Self {
        Self {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            two_side: true,
        }
    }
}

/// One mesh to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawItem {
    /// The uploaded mesh.
    pub mesh: Mesh,
    /// Local → world (`matrModel`).
    pub model: Mat4,
    /// Inverse transpose of the upper 3×3 of `view × model`
    /// (`matrNormale`): normals go to camera space with it.
    pub normal_matrix: Mat3,
    /// Index of this draw's entries in `materials` and `vars`.
    pub slot: u32,
    /// `model` mirrors (its 3×3 has a negative determinant), which turns
    /// the triangles' winding around: their front faces are clockwise.
    pub mirrored: bool,
    /// Colour texture to bind, if any.
    pub color_texture: Option<TextureId>,
    /// Normal texture to bind, if any.
    pub normal_texture: Option<TextureId>,
    /// Night texture to bind, if any.
    pub night_texture: Option<TextureId>,
}

/// The terrain to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TerrainDraw {
    /// Local → world.
    pub model: Mat4,
    /// The terrain's parameters.
    pub terrain: Terrain,
    /// Index of its entries in `materials` and `vars`.
    pub slot: u32,
    /// Colour texture to bind when texturing is on.
    pub color_texture: Option<TextureId>,
    /// Lit (and textured) instead of coloured by height.
    pub lit: bool,
    /// Drawn by the tessellation shaders or from a grid built on the CPU.
    pub mesh: TerrainMesh,
}

/// A vertex of the unlit overlay (axes, spot directions).
// NOTE: must match the attributes of shaders/unlit.vert.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct LineVertex {
    /// World-space position.
    pub position: [f32; 3],
    /// RGBA colour.
    pub color: [f32; 4],
}

/// A small unlit sphere drawn at a light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightMarker {
    /// World-space position.
    pub position: Vec3,
    /// The light's diffuse colour.
    pub color: [f32; 4],
}

/// Everything one frame draws.
#[derive(Clone, Debug, Default)]
pub struct FrameData {
    /// Viewport in pixels.
    pub viewport: UVec2,
    /// Bottom-left corner of the viewport in the target, in pixels (a
    /// split view draws two frames side by side).
    pub origin: UVec2,
    /// World → camera (`matrVisu`).
    pub view: Mat4,
    /// Camera → clip (`matrProj`).
    pub projection: Mat4,
    /// Eye position in world space.
    pub eye: Vec3,
    /// Lights in the `LightSource` block (`NB_LUMIERES`).
    pub light_count: usize,
    /// `LightSource`, in world space as the spec has it.
    pub light_source: GpuLightSource<MAX_LIGHTS>,
    /// `LightModel`.
    pub light_model: GpuLightModel,
    /// `FrontMaterial` of each slot.
    pub materials: Vec<GpuMaterial>,
    /// The switches and the rest of `varsUnif` of each slot, typed: the
    /// renderer writes the block from them when it uploads.
    pub vars: Vec<DrawVars>,
    /// Meshes to draw.
    pub draws: Vec<DrawItem>,
    /// The terrain, when shown.
    pub terrain: Option<TerrainDraw>,
    /// Line overlay (pairs of vertices).
    pub lines: Vec<LineVertex>,
    /// Light markers.
    pub light_markers: Vec<LightMarker>,
    /// Background colour.
    pub clear_color: [f32; 4],
    /// How to draw it: the options extraction was handed, built from the
    /// settings and the application's choices ([`RenderConfig::new`]).
    pub config: RenderConfig,
    scratch_lights: Vec<(Entity, Light, Option<Spot>)>,
}

/// The course's background grey.
pub const CLEAR_COLOR: [f32; 4] = [0.2, 0.2, 0.2, 1.0];

/// Length of each drawn axis, in world units.
pub const AXIS_LENGTH: f32 = 12.0;

/// `matrNormale` for `view × model`: the inverse transpose of its upper
/// 3×3. A singular matrix (a zero scale) keeps the plain 3×3, whose
/// normals the shaders renormalise with a guard, rather than NaN.
pub fn normal_matrix(view_model: Mat4) -> Mat3 {
    let m = Mat3::from_mat4(view_model);
    if m.determinant().abs() > 1e-12 {
        m.inverse().transpose()
    } else {
        m
    }
}

fn vec4(v: Vec4) -> [f32; 4] {
    v.to_array()
}

/// The per-frame switches and levels, before the per-draw textures.
fn global_vars(settings: &Settings, spots_present: bool) -> DrawVars {
    DrawVars {
        switches: Switches {
            illumination: settings.illumination,
            blinn: settings.specular == Specular::Blinn,
            spot: settings.spots && spots_present,
            direct3d: settings.spot_style == SpotStyle::Direct3D,
            show_normals: settings.show_normals,
            tangents: settings.bump_mode == BumpMode::TangentSpace,
            discard_dark: true,
            color_texture: false,
            normal_texture: false,
            night_texture: false,
        },
        slide: 0.0,
        tess_inner: settings.tess_inner as f32,
        tess_outer: settings.tess_outer as f32,
        texture_numbers: TextureNumbers::default(),
    }
}

fn gpu_material(m: &Material) -> GpuMaterial {
    GpuMaterial {
        emission: vec4(m.emission),
        ambient: vec4(m.ambient),
        diffuse: vec4(m.diffuse),
        specular: vec4(m.specular),
        shininess: m.shininess,
        _pad: [0.0; 3],
    }
}

/// `x` wrapped into [0, 1), with no division when it is there already
/// (the systems keep the slide offset in range).
fn wrap_unit(x: f64) -> f64 {
    if (0.0..1.0).contains(&x) {
        x
    } else {
        x.rem_euclid(1.0)
    }
}

fn textured_vars(base: DrawVars, textures: Option<&TextureSet>) -> DrawVars {
    let Some(t) = textures else { return base };
    // The spec's number 0 is "no texture".
    let numbered = |slot: Option<TextureSlot>| slot.map(|s| s.number).filter(|&n| n != 0);
    let (color, normal, night) = (numbered(t.color), numbered(t.normal), numbered(t.night));
    let fallback = TextureNumbers::default();
    DrawVars {
        switches: Switches {
            color_texture: color.is_some(),
            normal_texture: normal.is_some(),
            night_texture: night.is_some(),
            discard_dark: t.discard_dark,
            ..base.switches
        },
        // Wrapped on the CPU in f64, so the f32 the shader gets is in [0, 1).
        slide: wrap_unit(t.slide_offset) as f32 % 1.0,
        texture_numbers: TextureNumbers {
            color: color.unwrap_or(fallback.color),
            normal: normal.unwrap_or(fallback.normal),
            night: night.unwrap_or(fallback.night),
        },
        ..base
    }
}

/// Fills `out` with what the frame draws, to be drawn with `config`.
pub fn extract_frame(
    world: &World,
    settings: &Settings,
    camera: &Camera,
    light_model: &LightModel,
    viewport: UVec2,
    config: RenderConfig,
    out: &mut FrameData,
) {
    out.viewport = viewport;
    out.origin = UVec2::ZERO;
    out.eye = camera.eye();
    out.view = camera.view_from(out.eye);
    out.projection = camera.projection(settings.projection, viewport.x, viewport.y);
    out.clear_color = CLEAR_COLOR;
    out.config = config;
    out.light_model = GpuLightModel {
        ambient: vec4(light_model.ambient),
        two_side: light_model.two_side as u32,
        _pad: [0; 3],
    };

    extract_lights(world, out);
    let spots_present = out.scratch_lights.iter().any(|(_, _, s)| s.is_some());
    let base = global_vars(settings, spots_present);

    out.materials.clear();
    out.vars.clear();
    out.draws.clear();
    for (mesh, transform, material, textures) in world
        .query::<(&Mesh, &Transform, Option<&Material>, Option<&TextureSet>)>()
        .without::<&Hidden>()
        .iter()
    {
        let slot = out.materials.len() as u32;
        out.materials
            .push(gpu_material(&material.copied().unwrap_or_default()));
        out.vars.push(textured_vars(base, textures));
        let m = transform.matrix();
        out.draws.push(DrawItem {
            mesh: *mesh,
            model: m,
            normal_matrix: normal_matrix(out.view * m),
            slot,
            mirrored: Mat3::from_mat4(m).determinant() < 0.0,
            color_texture: textures.and_then(|t| t.color.map(|s| s.id)),
            normal_texture: textures.and_then(|t| t.normal.map(|s| s.id)),
            night_texture: textures.and_then(|t| t.night.map(|s| s.id)),
        });
    }

    out.terrain = None;
    if settings.show_terrain {
        let mut q = world.query::<(&Terrain, &Transform, Option<&Material>, Option<&TextureSet>)>();
        if let Some((terrain, transform, material, textures)) = q.iter().next() {
            let slot = out.materials.len() as u32;
            out.materials
                .push(gpu_material(&material.copied().unwrap_or_default()));
            out.vars.push(textured_vars(base, textures));
            out.terrain = Some(TerrainDraw {
                model: transform.matrix(),
                terrain: *terrain,
                slot,
                color_texture: textures.and_then(|t| t.color.map(|s| s.id)),
                lit: settings.terrain_lit,
                mesh: settings.terrain_mesh,
            });
        }
    }

    extract_overlay(settings, out);
}

fn extract_lights(world: &World, out: &mut FrameData) {
    out.scratch_lights.clear();
    out.scratch_lights.extend(
        world
            .query::<(Entity, &Light, Option<&Spot>)>()
            .iter()
            .map(|(e, l, s)| (e, *l, s.copied())),
    );
    // Archetype order changes when a component is added; entity order does not.
    out.scratch_lights.sort_by_key(|(e, _, _)| e.id());
    out.scratch_lights.truncate(MAX_LIGHTS);
    out.light_count = out.scratch_lights.len();

    // Filled in place: the block is larger than the rest of the frame's header.
    let ls = &mut out.light_source;
    *ls = GpuLightSource::<MAX_LIGHTS>::default();
    for (i, (_, light, spot)) in out.scratch_lights.iter().enumerate() {
        ls.ambient[i] = vec4(light.ambient);
        ls.diffuse[i] = vec4(light.diffuse);
        ls.specular[i] = vec4(light.specular);
        ls.position[i] = vec4(light.position);
        ls.spot_direction[i] = spot.map_or([0.0, 0.0, -1.0, 0.0], |s| {
            s.direction.extend(0.0).to_array()
        });
    }
    // The spec's block has one exponent, angle and attenuation for all
    // lights: they come from the first light (the TP's lights share them).
    if let Some(spot) = out.scratch_lights.iter().find_map(|(_, _, s)| *s) {
        ls.spot_exponent = spot.exponent;
        ls.spot_angle_deg = spot.angle_deg;
    }
    if let Some((_, first, _)) = out.scratch_lights.first() {
        ls.constant_attenuation = first.constant_attenuation;
        ls.linear_attenuation = first.linear_attenuation;
        ls.quadratic_attenuation = first.quadratic_attenuation;
    }
}

fn extract_overlay(settings: &Settings, out: &mut FrameData) {
    out.lines.clear();
    out.light_markers.clear();
    if !settings.show_axes {
        return;
    }
    let axes = [
        (Vec3::X, [1.0, 0.0, 0.0, 1.0]),
        (Vec3::Y, [0.0, 1.0, 0.0, 1.0]),
        (Vec3::Z, [0.0, 0.0, 1.0, 1.0]),
    ];
    for (axis, color) in axes {
        out.lines.push(LineVertex {
            position: [0.0; 3],
            color,
        });
        out.lines.push(LineVertex {
            position: (axis * AXIS_LENGTH).to_array(),
            color,
        });
    }
    for (_, light, spot) in &out.scratch_lights {
        let p = light.position.truncate();
        out.light_markers.push(LightMarker {
            position: p,
            color: vec4(light.diffuse),
        });
        if let Some(s) = spot {
            let color = [1.0, 1.0, 0.6, 1.0];
            out.lines.push(LineVertex {
                position: p.to_array(),
                color,
            });
            out.lines.push(LineVertex {
                position: (p + s.direction).to_array(),
                color,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render_config::RenderChoices;
    use glam::Quat;

    /// The frame extracted from `world` with `settings`, the default
    /// camera, light model and choices, into a one-pixel viewport.
    fn extracted(world: &World, settings: &Settings) -> FrameData {
        let mut frame = FrameData::default();
        let config = RenderConfig::new(settings, RenderChoices::default());
        let (camera, model) = (Camera::default(), LightModel::default());
        extract_frame(
            world,
            settings,
            &camera,
            &model,
            UVec2::ONE,
            config,
            &mut frame,
        );
        frame
    }

    #[test]
    fn normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale() {
        let model = Mat4::from_scale_rotation_translation(
            Vec3::new(3.0, 1.0, 0.5),
            Quat::from_rotation_z(0.7),
            Vec3::new(1.0, 2.0, 3.0),
        );
        let view = Camera::default().view();
        let vm = view * model;
        let nm = normal_matrix(vm);
        // A tangent of the plane x + y = 0 and that plane's normal.
        let t = Vec3::new(1.0, -1.0, 0.0);
        let n = Vec3::new(1.0, 1.0, 0.0);
        let t_cam = Mat3::from_mat4(vm) * t;
        let n_cam = nm * n;
        assert!(t_cam.dot(n_cam).abs() < 1e-4);
    }

    #[test]
    fn a_negative_scale_on_one_or_three_axes_mirrors_and_on_two_does_not() {
        let mut world = World::new();
        for scale in [
            Vec3::splat(3.0),
            Vec3::new(-3.0, 3.0, 3.0),
            Vec3::splat(-3.0),
            Vec3::new(-3.0, -3.0, 3.0),
            Vec3::new(3.0, 3.0, 0.0),
        ] {
            let transform = Transform {
                scale,
                ..Transform::default()
            };
            world.spawn((Mesh(0), transform));
        }
        let frame = extracted(&world, &Settings::default());
        let mut mirrored: Vec<(f32, bool)> = frame
            .draws
            .iter()
            .map(|d| {
                (
                    d.model.x_axis.x * d.model.y_axis.y * d.model.z_axis.z,
                    d.mirrored,
                )
            })
            .collect();
        mirrored.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(
            mirrored,
            [
                (-27.0, true),
                (-27.0, true),
                (0.0, false),
                (27.0, false),
                (27.0, false)
            ]
        );
    }

    #[test]
    fn a_draw_sends_its_textures_numbers_and_the_frame_its_switches() {
        use crate::gpu::GpuVarsUnif;
        use crate::settings::Illumination;

        let mut world = World::new();
        let slot = |number| {
            Some(TextureSlot {
                id: TextureId(7),
                number,
            })
        };
        let textured = TextureSet {
            color: slot(2),
            night: slot(3),
            slide_offset: 1.25,
            ..TextureSet::default()
        };
        // A number of 0 is the spec's "no texture".
        let unnumbered = TextureSet {
            color: slot(0),
            discard_dark: false,
            ..TextureSet::default()
        };
        world.spawn((Mesh(0), Transform::default(), textured));
        world.spawn((Mesh(1), Transform::default(), unnumbered));
        let settings = Settings {
            illumination: Illumination::Phong,
            specular: Specular::Blinn,
            tess_inner: 5,
            tess_outer: 9,
            ..Settings::default()
        };
        let frame = extracted(&world, &settings);
        let block = |mesh: Mesh| {
            let d = frame.draws.iter().find(|d| d.mesh == mesh).expect("drawn");
            GpuVarsUnif::from(&frame.vars[d.slot as usize])
        };
        let frame_wide = GpuVarsUnif {
            type_illumination: 1,
            utilise_blinn: 1,
            tess_level_inner: 5.0,
            tess_level_outer: 9.0,
            ..GpuVarsUnif::default()
        };
        assert_eq!(
            block(Mesh(0)),
            GpuVarsUnif {
                temps_glissement: 0.25,
                i_tex_coul: 2,
                i_tex_nuit: 3,
                jeter_fonces: 1,
                ..frame_wide
            }
        );
        assert_eq!(block(Mesh(1)), frame_wide);
    }

    #[test]
    fn singular_model_gives_finite_normal_matrix() {
        let nm = normal_matrix(Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0)));
        assert!(nm.to_cols_array().iter().all(|v| v.is_finite()));
    }
}
