//! One state of the viewer, set in the app, drawn by the student's
//! programs, and what the CPU reference needs to draw it again: the
//! model's vertices in camera space, the probe's layers (which triangle
//! covers each pixel, and where in it), or the terrain's triangulation as
//! the driver's tessellator makes it.

use std::path::Path;
use std::sync::Arc;

use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use lueur_core::extract::FrameData;
use lueur_core::settings::{ColorTexture, ModelKind, NormalTexture, Settings, SpotStyle};
use lueur_core::{Material, TextureSet};
use lueur_gl::{Faces, Offscreen, OffscreenSpec, Probe, ProbePixel, Target};
use lueur_mesh::{CubeUv, MeshData, TextureData};

use super::plan::{StateSpec, Subject};
use crate::app::App;
use crate::assets::{
    HEIGHTMAP_FILE, MeshDetail, color_texture_file, load_or_fallback, model_mesh,
    normal_texture_file,
};
use crate::files::Files;
use crate::picture::Picture;

/// The textures as the CPU samples them.
pub(crate) struct Assets {
    colors: Vec<Option<TextureData>>,
    normals: Vec<Option<TextureData>>,
    /// The terrain's heightmap.
    pub heightmap: TextureData,
}

impl Assets {
    /// Reads what the TP catalog reads, with the same fallbacks.
    pub(crate) fn load(dir: &Path) -> Self {
        // The app loading the same files has reported any that is missing.
        let mut ignored = Vec::new();
        let disk = Files::disk();
        let mut read =
            |file: Option<&str>| file.map(|f| load_or_fallback(&disk, dir, f, &mut ignored));
        Self {
            colors: ColorTexture::ALL
                .iter()
                .map(|t| read(color_texture_file(*t)))
                .collect(),
            normals: NormalTexture::ALL
                .iter()
                .map(|t| read(normal_texture_file(*t)))
                .collect(),
            heightmap: load_or_fallback(&disk, dir, HEIGHTMAP_FILE, &mut ignored),
        }
    }

    /// The colour texture of a state.
    pub(crate) fn color(&self, t: ColorTexture) -> Option<&TextureData> {
        self.colors.get(t.index()).and_then(Option::as_ref)
    }

    /// The normal texture of a state.
    pub(crate) fn normal(&self, t: NormalTexture) -> Option<&TextureData> {
        self.normals.get(t.index()).and_then(Option::as_ref)
    }
}

/// A vertex as the student's vertex shader sees it, in camera space.
#[derive(Clone, Copy, Debug)]
pub(crate) struct VertexIn {
    /// `matrVisu · matrModel · Vertex`.
    pub pos: Vec3,
    /// `matrNormale · Normal`, not normalised.
    pub normal: Vec3,
    /// `TexCoord`.
    pub uv: Vec2,
}

/// A fragment as the student's fragment shader sees it: the vertex data
/// interpolated with the probe's weights.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fragment {
    /// Camera-space position.
    pub pos: Vec3,
    /// Camera-space normal, not normalised.
    pub normal: Vec3,
    /// Texture coordinates.
    pub uv: Vec2,
    /// `gl_FrontFacing`.
    pub front: bool,
    /// The triangle's vertices and their weights.
    pub corners: [(u32, f32); 3],
}

/// The model of a state, ready for the CPU reference.
pub(crate) struct ModelScene {
    /// Its vertices.
    pub vertices: Vec<VertexIn>,
    /// The nearest fragment of each pixel.
    pub near: Vec<Option<Fragment>>,
    /// The nearest back face of each pixel, where dark texels may be
    /// discarded (behind a convex model's front, its inside).
    pub behind: Option<Vec<Option<Fragment>>>,
}

/// The terrain of a state: the triangles the tessellator makes, as
/// texture coordinates, three per triangle.
pub(crate) struct TerrainScene {
    /// At the state's levels.
    pub triangles: Vec<[f32; 2]>,
    /// At level 8, what a shader ignoring the uniforms keeps.
    pub at_eight: Vec<[f32; 2]>,
    /// `matrProj · matrVisu · matrModel`.
    pub clip: Mat4,
    /// Half the side of the square.
    pub half_size: f32,
}

/// What a state looks like and what redraws it.
pub(crate) enum SceneKind {
    /// The TP's model.
    Model(ModelScene),
    /// The terrain.
    Terrain(TerrainScene),
}

/// A rendered state.
pub(crate) struct Rendered {
    /// The student's picture.
    pub actual: Picture,
    /// The frame as extracted (blocks, matrices).
    pub frame: FrameData,
    /// The model or the terrain.
    pub scene: SceneKind,
}

/// Sets the viewer to `spec`, everything else at its default.
fn apply(app: &mut App, spec: &StateSpec) {
    let max = app.res.settings.max_tess_level;
    let mut s = Settings {
        show_axes: false,
        max_tess_level: max,
        illumination: spec.illumination,
        specular: spec.specular,
        spots: spec.spots.is_some(),
        spot_style: spec.spots.unwrap_or(SpotStyle::OpenGl),
        color_texture: spec.color,
        normal_texture: spec.normal,
        ..Settings::default()
    };
    match spec.subject {
        Subject::Model(m) => s.model = m,
        Subject::Terrain { level } => {
            s.show_terrain = true;
            s.tess_inner = level;
            s.tess_outer = level;
        }
    }
    s.clamp_tess_levels();
    app.res.settings = s;
    app.step(0.0);
    if let Some(model) = app.scene.model {
        if let Ok(mut t) = app.world.get::<&mut TextureSet>(model) {
            t.slide_offset = spec.slide;
        }
        if let Ok(mut m) = app.world.get::<&mut Material>(model) {
            m.shininess = spec.shininess.unwrap_or(Material::default().shininess);
        }
    }
}

fn draw(app: &mut App, size: u32) -> Result<Picture, String> {
    let gl = Arc::clone(app.renderer.gl());
    let target = Offscreen::new(&gl, OffscreenSpec::rgba8(size, size))?;
    app.set_viewport(size, size);
    app.render(Target::Offscreen(&target));
    let bytes = target.read_rgba8(&gl);
    target.delete(&gl);
    Picture::from_rgba8(size, size, &bytes).map_err(|e| e.to_string())
}

/// The mesh the TP draws for a model: the world-map cube with the Earth.
fn mesh_of(model: ModelKind, color: ColorTexture) -> MeshData {
    if model == ModelKind::Cube && color == ColorTexture::Earth {
        lueur_mesh::cube(CubeUv::WorldMap)
    } else {
        model_mesh(model, MeshDetail::default())
    }
}

fn fragments(
    layer: &[Option<ProbePixel>],
    triangles: &[[u32; 3]],
    front: &[bool],
    vertices: &[VertexIn],
) -> Vec<Option<Fragment>> {
    layer
        .iter()
        .map(|p| {
            let p = (*p)?;
            let t = *triangles.get(p.triangle as usize)?;
            let corners = [0, 1, 2].map(|k| (t[k], p.weights[k]));
            let mix = |f: &dyn Fn(&VertexIn) -> Vec3| {
                corners.iter().fold(Vec3::ZERO, |acc, &(i, w)| {
                    acc + f(&vertices[i as usize]) * w
                })
            };
            Some(Fragment {
                pos: mix(&|v| v.pos),
                normal: mix(&|v| v.normal),
                uv: mix(&|v| v.uv.extend(0.0)).truncate(),
                front: front[p.triangle as usize],
                corners,
            })
        })
        .collect()
}

fn model_scene(
    probe: &Probe,
    frame: &FrameData,
    spec: &StateSpec,
    model: ModelKind,
    size: u32,
) -> Result<ModelScene, String> {
    let draw = frame
        .draws
        .first()
        .ok_or("the TP's model is not in the frame")?;
    let mesh = mesh_of(model, spec.color);
    let view_model = frame.view * draw.model;
    let clip_of = frame.projection * view_model;
    let normal: Mat3 = draw.normal_matrix;
    let vertices: Vec<VertexIn> = (0..mesh.positions.len())
        .map(|i| VertexIn {
            pos: view_model.transform_point3(Vec3::from(mesh.positions[i])),
            normal: normal * Vec3::from(mesh.normals.get(i).copied().unwrap_or([0.0, 0.0, 1.0])),
            uv: Vec2::from(mesh.uvs.get(i).copied().unwrap_or([0.0, 0.0])),
        })
        .collect();
    let triangles: Vec<[u32; 3]> = mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    let clip: Vec<[f32; 4]> = triangles
        .iter()
        .flatten()
        .map(|&i| (clip_of * Vec3::from(mesh.positions[i as usize]).extend(1.0)).to_array())
        .collect();
    // Counter-clockwise in normalised device coordinates is the front.
    let front: Vec<bool> = clip
        .chunks_exact(3)
        .map(|c| {
            let ndc = |p: &[f32; 4]| Vec2::new(p[0], p[1]) / p[3];
            let (a, b, c) = (ndc(&c[0]), ndc(&c[1]), ndc(&c[2]));
            (b - a).perp_dot(c - a) > 0.0
        })
        .collect();
    let near = probe.rasterise(&clip, size, size, Faces::Both)?;
    let behind = match spec.color {
        ColorTexture::None => None,
        _ => Some(probe.rasterise(&clip, size, size, Faces::Back)?),
    };
    Ok(ModelScene {
        near: fragments(&near, &triangles, &front, &vertices),
        behind: behind.map(|b| fragments(&b, &triangles, &front, &vertices)),
        vertices,
    })
}

fn tessellation(app: &mut App) -> Result<Vec<[f32; 2]>, String> {
    app.extract();
    let (_, vertices) = app
        .renderer
        .capture_terrain(&app.frame)
        .map_err(|e| e.to_string())?;
    Ok(vertices.iter().map(|v| v.st).collect())
}

fn terrain_scene(app: &mut App, frame: &FrameData, level: u32) -> Result<TerrainScene, String> {
    let t = frame.terrain.ok_or("the terrain is not in the frame")?;
    let triangles = tessellation(app)?;
    let at_eight = if level == 8 {
        triangles.clone()
    } else {
        let (inner, outer) = (app.res.settings.tess_inner, app.res.settings.tess_outer);
        app.res.settings.tess_inner = 8;
        app.res.settings.tess_outer = 8;
        let eight = tessellation(app);
        app.res.settings.tess_inner = inner;
        app.res.settings.tess_outer = outer;
        eight?
    };
    Ok(TerrainScene {
        triangles,
        at_eight,
        clip: frame.projection * frame.view * t.model,
        half_size: t.terrain.half_size,
    })
}

/// Sets `spec`, draws it with the student's programs into a `size`²
/// picture and gathers what the CPU reference needs.
pub(crate) fn render(
    app: &mut App,
    probe: &Probe,
    spec: &StateSpec,
    size: u32,
) -> Result<Rendered, String> {
    apply(app, spec);
    let actual = draw(app, size)?;
    let frame = app.frame.clone();
    let scene = match spec.subject {
        Subject::Model(m) => SceneKind::Model(model_scene(probe, &frame, spec, m, size)?),
        Subject::Terrain { level } => SceneKind::Terrain(terrain_scene(app, &frame, level)?),
    };
    Ok(Rendered {
        actual,
        frame,
        scene,
    })
}

/// The background's colour.
pub(crate) fn background() -> Vec4 {
    Vec4::from(lueur_core::extract::CLEAR_COLOR)
}
