//! One state of the viewer, set in the app and drawn by the student's
//! programs, as one or more *shots*: the same state with what a
//! requirement's evidence needs changed (only some terms of the lighting,
//! one light, the spots or a texture off, a texture shifted on the CPU),
//! each read back with its depth. Also what the CPU reference needs to
//! draw a state again: the model's vertices in camera space and the
//! probe's layer (which triangle covers each pixel, where in it, and its
//! depth).

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

use glam::{Mat3, Vec2, Vec3, Vec4};
use hecs::Entity;
use lueur_core::extract::FrameData;
use lueur_core::settings::{ColorTexture, ModelKind, NormalTexture, Settings, Specular, SpotStyle};
use lueur_core::{Light, Material, Spot, TextureId, TextureSet};
use lueur_gl::{Faces, Offscreen, OffscreenSpec, Probe, ProbePixel, Target};
use lueur_mesh::{CubeUv, MeshData, TextureData};

pub(crate) use super::faults::Terms;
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

/// `texture` with its texels moved by `(dx, dy)`: what it samples at
/// `(u, v)` is what `texture` samples at `(u + dx / width, v + dy / height)`,
/// exactly, with the TP's repeating wrap.
pub(crate) fn rolled(texture: &TextureData, dx: i32, dy: i32) -> TextureData {
    let (w, h) = (texture.width as i64, texture.height as i64);
    let mut pixels = vec![0u8; texture.pixels.len()];
    for y in 0..h {
        for x in 0..w {
            let (sx, sy) = (
                (x + i64::from(dx)).rem_euclid(w),
                (y + i64::from(dy)).rem_euclid(h),
            );
            let from = ((sy * w + sx) * 4) as usize;
            let to = ((y * w + x) * 4) as usize;
            if let (Some(src), true) = (texture.pixels.get(from..from + 4), to + 4 <= pixels.len())
            {
                pixels[to..to + 4].copy_from_slice(src);
            }
        }
    }
    TextureData {
        width: texture.width,
        height: texture.height,
        pixels,
    }
}

/// The grader's own normal map, for states whose mistakes unit normals
/// hide: the encoded normals lean every way and are 0.4 to 0.8 long, as a
/// map a student paints may be, so a shader that does not normalise dN
/// (or decodes the texel wrongly) draws a visibly other relief.
pub(crate) fn short_normals() -> TextureData {
    const SIDE: u32 = 256;
    let tau = std::f32::consts::TAU;
    let mut pixels = Vec::with_capacity((SIDE * SIDE * 4) as usize);
    for y in 0..SIDE {
        for x in 0..SIDE {
            let (u, v) = (x as f32 / SIDE as f32, y as f32 / SIDE as f32);
            let lean = Vec3::new(
                0.7 * (tau * 3.0 * u).sin(),
                0.7 * (tau * 2.0 * v).cos(),
                1.0,
            );
            let length = 0.4 + 0.4 * (0.5 + 0.5 * (tau * 4.0 * (u + v)).sin());
            let n = lean.normalize() * length;
            for c in [n.x, n.y, n.z] {
                pixels.push(((0.5 + 0.5 * c) * 255.0).round().clamp(0.0, 255.0) as u8);
            }
            pixels.push(255);
        }
    }
    TextureData {
        width: SIDE,
        height: SIDE,
        pixels,
    }
}

/// What a shot changes of its state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Shot {
    /// The terms of the lighting kept.
    pub terms: Terms,
    /// Only this light shines (the others are black).
    pub only_light: Option<usize>,
    /// Spots on or off, instead of the state's.
    pub spots: Option<bool>,
    /// The specular model, instead of the state's.
    pub specular: Option<Specular>,
    /// The colour texture off.
    pub no_color: bool,
    /// The colour texture shifted by these texels on the CPU.
    pub rolled: Option<[i32; 2]>,
    /// The normal texture on or off, instead of the state's.
    pub normal: Option<bool>,
    /// `tempsGlissement`, instead of the state's.
    pub slide: Option<f64>,
    /// The spots turned to point the other way: what tells a cone that
    /// points away from the model from a spot factor of 0.
    pub reverse_spots: bool,
}

impl Shot {
    /// The state as it is.
    pub(crate) const AS_IS: Shot = Shot {
        terms: Terms::All,
        only_light: None,
        spots: None,
        specular: None,
        no_color: false,
        rolled: None,
        normal: None,
        slide: None,
        reverse_spots: false,
    };

    /// The state with only `terms` of its lighting.
    pub(crate) const fn terms(terms: Terms) -> Self {
        Shot {
            terms,
            ..Self::AS_IS
        }
    }
}

/// A shot as drawn.
pub(crate) struct Taken {
    /// The student's picture.
    pub actual: Picture,
    /// Its depth buffer, top row first (1 where nothing was drawn).
    pub depth: Vec<f32>,
    /// The frame as extracted (blocks, matrices).
    pub frame: FrameData,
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

/// The lights', the material's and the light model's values as the app
/// has them, restored before each shot.
struct Originals {
    lights: Vec<(Entity, Light, Option<Spot>)>,
    material: Option<Material>,
    ambient: Vec4,
}

/// The app drawing shots of the grader's states.
pub(crate) struct Camera<'a> {
    /// The viewer, with the course shaders in use.
    pub app: &'a mut App,
    /// The rasteriser as an instrument.
    pub probe: &'a Probe,
    /// The textures the CPU samples.
    pub assets: &'a Assets,
    /// Side of the pictures.
    pub size: u32,
    originals: Originals,
    rolled: HashMap<(ColorTexture, i32, i32), TextureId>,
    short_normals: Option<(TextureData, TextureId)>,
}

fn black() -> Vec4 {
    Vec4::new(0.0, 0.0, 0.0, 1.0)
}

impl<'a> Camera<'a> {
    /// Keeps the app's values to restore them before each shot.
    pub(crate) fn new(app: &'a mut App, probe: &'a Probe, assets: &'a Assets, size: u32) -> Self {
        let lights = app
            .scene
            .lights
            .iter()
            .filter_map(|&e| {
                let light = *app.world.get::<&Light>(e).ok()?;
                let spot = app.world.get::<&Spot>(e).ok().map(|s| *s);
                Some((e, light, spot))
            })
            .collect();
        let material = app
            .scene
            .model
            .and_then(|m| app.world.get::<&Material>(m).ok().map(|m| *m));
        let ambient = app.res.light_model.ambient;
        Self {
            app,
            probe,
            assets,
            size,
            originals: Originals {
                lights,
                material,
                ambient,
            },
            rolled: HashMap::new(),
            short_normals: None,
        }
    }

    /// How many lights the scene has.
    pub(crate) fn light_count(&self) -> usize {
        self.originals.lights.len()
    }

    /// The normal map a state applies, as the CPU samples it.
    pub(crate) fn normal_map(&self, spec: &StateSpec) -> Option<TextureData> {
        if spec.short_normals {
            return Some(short_normals());
        }
        self.assets.normal(spec.normal).cloned()
    }

    fn short_normals_id(&mut self) -> Result<TextureId, String> {
        if let Some((_, id)) = &self.short_normals {
            return Ok(*id);
        }
        let data = short_normals();
        let id = self.app.renderer.add_texture(&data)?;
        self.short_normals = Some((data, id));
        Ok(id)
    }

    /// The colour texture a state applies, as the CPU samples it.
    pub(crate) fn color_map(&self, spec: &StateSpec) -> Option<&TextureData> {
        self.assets.color(spec.color)
    }

    fn rolled_texture(&mut self, t: ColorTexture, [dx, dy]: [i32; 2]) -> Result<TextureId, String> {
        if let Some(id) = self.rolled.get(&(t, dx, dy)) {
            return Ok(*id);
        }
        let data = self
            .assets
            .color(t)
            .ok_or_else(|| format!("no {} texture", t.label()))?;
        let id = self.app.renderer.add_texture(&rolled(data, dx, dy))?;
        self.rolled.insert((t, dx, dy), id);
        Ok(id)
    }

    /// Sets the viewer to `spec` changed by `shot`, everything else at its
    /// default.
    fn apply(&mut self, spec: &StateSpec, shot: &Shot) -> Result<(), String> {
        let app = &mut *self.app;
        for (e, light, spot) in &self.originals.lights {
            if let Ok(mut l) = app.world.get::<&mut Light>(*e) {
                *l = *light;
            }
            if let (Some(s), Ok(mut now)) = (spot, app.world.get::<&mut Spot>(*e)) {
                *now = *s;
            }
        }
        app.res.light_model.ambient = self.originals.ambient;
        let max = app.res.settings.max_tess_level;
        let spots = shot.spots.unwrap_or(spec.spots.is_some());
        let mut s = Settings {
            show_axes: false,
            max_tess_level: max,
            illumination: spec.illumination,
            specular: shot.specular.unwrap_or(spec.specular),
            spots,
            spot_style: spec.spots.unwrap_or(SpotStyle::OpenGl),
            color_texture: if shot.no_color {
                ColorTexture::None
            } else {
                spec.color
            },
            normal_texture: match shot.normal {
                Some(false) => NormalTexture::None,
                _ => spec.normal,
            },
            ..Settings::default()
        };
        match spec.subject {
            Subject::Model(m) => s.model = m,
            Subject::Terrain { inner, outer } => {
                s.show_terrain = true;
                s.tess_inner = inner;
                s.tess_outer = outer;
            }
        }
        s.clamp_tess_levels();
        app.res.settings = s;
        app.step(0.0);
        let rolled = match shot.rolled {
            Some(by) if spec.color != ColorTexture::None && !shot.no_color => {
                Some(self.rolled_texture(spec.color, by)?)
            }
            _ => None,
        };
        let short = if spec.short_normals && shot.normal != Some(false) {
            Some(self.short_normals_id()?)
        } else {
            None
        };
        let app = &mut *self.app;
        if let Some(model) = app.scene.model {
            if let Ok(mut t) = app.world.get::<&mut TextureSet>(model) {
                t.slide_offset = shot.slide.unwrap_or(spec.slide);
                if let (Some(id), Some(slot)) = (rolled, t.color.as_mut()) {
                    slot.id = id;
                }
                if let (Some(id), Some(slot)) = (short, t.normal.as_mut()) {
                    slot.id = id;
                }
            }
            if let Ok(mut m) = app.world.get::<&mut Material>(model) {
                let mut material = self.originals.material.unwrap_or_default();
                material.shininess = spec.shininess.unwrap_or(material.shininess);
                match shot.terms {
                    Terms::All => {}
                    Terms::NoSpecular => material.specular = black(),
                    Terms::SpecularOnly => {
                        material.emission = black();
                        material.ambient = black();
                        material.diffuse = black();
                    }
                    Terms::Direct => {
                        material.emission = black();
                        material.ambient = black();
                    }
                }
                *m = material;
            }
        }
        if matches!(shot.terms, Terms::SpecularOnly | Terms::Direct) {
            app.res.light_model.ambient = black();
        }
        for (i, (e, _, _)) in self.originals.lights.iter().enumerate() {
            if let Ok(mut l) = app.world.get::<&mut Light>(*e) {
                let dark = shot.only_light.is_some_and(|j| j != i);
                if dark || matches!(shot.terms, Terms::SpecularOnly | Terms::Direct) {
                    l.ambient = black();
                }
                if dark || shot.terms == Terms::SpecularOnly {
                    l.diffuse = black();
                }
                if dark || shot.terms == Terms::NoSpecular {
                    l.specular = black();
                }
            }
            if let Ok(mut sp) = app.world.get::<&mut Spot>(*e) {
                sp.angle_deg = spec.spot_angle_deg.unwrap_or(sp.angle_deg);
                sp.exponent = spec.spot_exponent.unwrap_or(sp.exponent);
                if shot.reverse_spots {
                    sp.direction = -sp.direction;
                }
            }
        }
        Ok(())
    }

    /// Draws `spec` changed by `shot` with the student's programs.
    pub(crate) fn shoot(&mut self, spec: &StateSpec, shot: &Shot) -> Result<Taken, String> {
        self.apply(spec, shot)?;
        let size = self.size;
        let gl = Arc::clone(self.app.renderer.gl());
        let target = Offscreen::new(&gl, OffscreenSpec::rgba8(size, size))?;
        self.app.set_viewport(size, size);
        self.app.render(Target::Offscreen(&target));
        let bytes = target.read_rgba8(&gl);
        let depth = target.read_depth(&gl);
        target.delete(&gl);
        Ok(Taken {
            actual: Picture::from_rgba8(size, size, &bytes).map_err(|e| e.to_string())?,
            depth,
            frame: self.app.frame.clone(),
        })
    }

    /// The model of a state as the probe sees it, from one of its shots.
    pub(crate) fn model_scene(
        &self,
        spec: &StateSpec,
        frame: &FrameData,
    ) -> Result<ModelScene, String> {
        let Subject::Model(model) = spec.subject else {
            return Err("not a model".into());
        };
        model_scene(self.probe, frame, spec, model, self.size)
    }

    /// Draws `spec` and captures what the student's terrain program emits.
    pub(crate) fn capture_terrain(
        &mut self,
        spec: &StateSpec,
    ) -> Result<lueur_gl::CourseTerrainCapture, String> {
        self.apply(spec, &Shot::AS_IS)?;
        let size = self.size;
        self.app.set_viewport(size, size);
        self.app.extract();
        let frame = self.app.frame.clone();
        self.app
            .renderer
            .capture_course_terrain(&frame)
            .map_err(|e| e.to_string())
    }

    /// lueur's own tessellation of the terrain at `inner` and `outer`: the
    /// texture coordinates of each triangle's corners, three a triangle.
    pub(crate) fn tessellation(&mut self, inner: u32, outer: u32) -> Result<Vec<[f32; 2]>, String> {
        let app = &mut *self.app;
        let (i, o) = (app.res.settings.tess_inner, app.res.settings.tess_outer);
        app.res.settings.tess_inner = inner;
        app.res.settings.tess_outer = outer;
        app.res.settings.clamp_tess_levels();
        app.extract();
        let captured = app
            .renderer
            .capture_terrain(&app.frame)
            .map_err(|e| e.to_string());
        app.res.settings.tess_inner = i;
        app.res.settings.tess_outer = o;
        let (_, vertices) = captured?;
        Ok(vertices.iter().map(|v| v.st).collect())
    }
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

/// The background's colour.
pub(crate) fn background() -> Vec4 {
    Vec4::from(lueur_core::extract::CLEAR_COLOR)
}

/// Whether a pixel of a picture is the background.
pub(crate) fn is_background(p: &[f32; 3]) -> bool {
    let back = background();
    (0..3).all(|c| (p[c] - back[c]).abs() < 0.5 * crate::picture::STEP)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rolled_texture_samples_as_the_original_slid() {
        let t = TextureData {
            width: 4,
            height: 2,
            pixels: (0..32).map(|i| (i * 7 % 251) as u8).collect(),
        };
        let r = rolled(&t, 1, -1);
        for (u, v) in [(0.1f32, 0.2f32), (0.6, 0.9), (0.95, 0.05)] {
            let a = r.sample_bilinear(u, v);
            let b = t.sample_bilinear(u + 1.0 / 4.0, v - 1.0 / 2.0);
            for c in 0..4 {
                assert!((a[c] - b[c]).abs() < 1e-5, "{u} {v}: {a:?} {b:?}");
            }
        }
        assert_eq!(rolled(&t, 4, 2).pixels, t.pixels, "a whole turn");
    }
}
