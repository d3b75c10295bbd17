//! One state of the viewer, set in the app and drawn by the student's
//! programs, as one or more *shots*: the same state with what a
//! requirement's evidence needs changed (only some terms of the lighting,
//! one light, the spots or a texture off, a texture shifted on the CPU),
//! each read back with its depth. Also what the CPU reference needs to
//! draw a state again: the model's vertices in camera space and the
//! probe's layer (which triangle covers each pixel, where in it, and its
//! depth).

use std::collections::HashMap;
use std::sync::Arc;

use glam::Vec4;
use hecs::Entity;
use lueur_core::extract::FrameData;
use lueur_core::settings::{ColorTexture, NormalTexture, Settings, Specular, SpotStyle};
use lueur_core::{Light, Material, Spot, TextureId, TextureSet};
use lueur_gl::{Offscreen, OffscreenSpec, Probe, Target};
use lueur_mesh::TextureData;

pub(crate) use super::faults::Terms;
use super::model::model_scene;
pub(crate) use super::model::{Fragment, ModelScene};
use super::plan::{StateSpec, Subject};
pub(crate) use super::textures::Assets;
use super::textures::{rolled, short_normals, transparent};
use crate::app::App;
use crate::picture::Picture;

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
    /// The colour texture with every alpha at 0.
    pub transparent: bool,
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
        transparent: false,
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
    /// The colour textures the grader made: shifted, or transparent.
    made: HashMap<(ColorTexture, i32, i32, bool), TextureId>,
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
            .model()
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
            made: HashMap::new(),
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

    /// The colour texture `t` shifted by `[dx, dy]` texels, its alpha at 0
    /// when `clear`, uploaded once.
    fn made_texture(
        &mut self,
        t: ColorTexture,
        [dx, dy]: [i32; 2],
        clear: bool,
    ) -> Result<TextureId, String> {
        if let Some(id) = self.made.get(&(t, dx, dy, clear)) {
            return Ok(*id);
        }
        let data = self
            .assets
            .color(t)
            .ok_or_else(|| format!("no {} texture", t.label()))?;
        let mut made = rolled(data, dx, dy);
        if clear {
            made = transparent(&made);
        }
        let id = self.app.renderer.add_texture(&made)?;
        self.made.insert((t, dx, dy, clear), id);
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
        let made = shot.rolled.is_some() || shot.transparent;
        let rolled = if made && spec.color != ColorTexture::None && !shot.no_color {
            let by = shot.rolled.unwrap_or([0, 0]);
            Some(self.made_texture(spec.color, by, shot.transparent)?)
        } else {
            None
        };
        let short = if spec.short_normals && shot.normal != Some(false) {
            Some(self.short_normals_id()?)
        } else {
            None
        };
        let app = &mut *self.app;
        if let Some(model) = app.model() {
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

/// The background's colour.
pub(crate) fn background() -> Vec4 {
    Vec4::from(lueur_core::extract::CLEAR_COLOR)
}

/// Whether a pixel of a picture is the background.
pub(crate) fn is_background(p: &[f32; 3]) -> bool {
    let back = background();
    (0..3).all(|c| (p[c] - back[c]).abs() < 0.5 * crate::picture::STEP)
}
