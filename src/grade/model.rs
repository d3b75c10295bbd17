//! A model's state as the probe sees it: its vertices in camera space
//! as the student's vertex shader gets them, and for each pixel the
//! nearest fragment (which triangle, where in it, at what depth) and the
//! nearest back face's depth, which tell from a student's depth buffer
//! which fragments it kept.

use glam::{Mat3, Vec2, Vec3};
use lueur_core::extract::FrameData;
use lueur_core::settings::{ColorTexture, ModelKind};
use lueur_gl::{Faces, Probe, ProbePixel};
use lueur_mesh::{CubeUv, MeshData};

use super::plan::StateSpec;
use crate::assets::{MeshDetail, model_mesh};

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
    /// The depth of the nearest fragment (1 where none).
    pub near_depth: Vec<f32>,
    /// The depth of the nearest back face (1 where none): what a
    /// discarded front fragment of a convex model shows.
    pub back_depth: Vec<f32>,
}

impl ModelScene {
    /// The pixels the model covers.
    pub(crate) fn covered(&self) -> Vec<bool> {
        self.near.iter().map(Option::is_some).collect()
    }

    /// For each pixel the model covers, whether `depth` (a shot's) holds
    /// the nearest fragment (the student's shader kept it) or something
    /// behind it (discarded); `None` where it cannot tell: outside the
    /// model, and where what lies behind is as near as the rounding of
    /// the transforms (a silhouette, a cube's edge).
    pub(crate) fn kept(&self, depth: &[f32]) -> Vec<Option<bool>> {
        (0..self.near.len())
            .map(|i| {
                self.near[i]?;
                let (front, d) = (self.near_depth[i], *depth.get(i)?);
                let behind = self.back_depth.get(i).copied().unwrap_or(1.0).max(front);
                let gap = behind - front;
                if (d - front).abs() <= DEPTH_MATCH && gap > 4.0 * DEPTH_MATCH {
                    Some(true)
                } else if d > front + 0.5 * gap.max(4.0 * DEPTH_MATCH) {
                    Some(false)
                } else {
                    None
                }
            })
            .collect()
    }
}

/// How far a student's depth may be from the probe's for the same
/// fragment: the same triangles rasterised twice differ only by the
/// rounding of their transforms, far less than any model's thickness.
const DEPTH_MATCH: f32 = 1e-4;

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

pub(crate) fn model_scene(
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
    let (near, near_depth) = probe.rasterise_with_depth(&clip, size, size, Faces::Both)?;
    // Drawn mirrored, the back faces are the other winding.
    let (_, back_depth) = probe.rasterise_with_depth(&clip, size, size, Faces::Back)?;
    Ok(ModelScene {
        near: fragments(&near, &triangles, &front, &vertices),
        near_depth,
        back_depth,
        vertices,
    })
}
