//! The bench's shared state (the context, the app the knob sections
//! share, the rows so far) and the edits the sections make to the app.

use std::sync::Arc;

use anyhow::Context as _;
use glam::Vec3;
use indicatif::ProgressBar;
use lueur::app::{App, AppOptions};
use lueur::assets::model_mesh;
use lueur_core::commands::parse_input_sequence;
use lueur_core::settings::{ModelKind, Settings};
use lueur_core::{Camera, Material, Mesh, Transform};
use lueur_gl::Headless;

use crate::plan::{DENSE, Plan};
use crate::row::Row;

/// The context, the app every knob section shares, and the rows so far.
/// Fields drop in order: the app (and its GL objects) before the context.
pub struct Bench {
    pub app: App,
    pub options: AppOptions,
    pub plan: Plan,
    pub progress: ProgressBar,
    pub rows: Vec<Row>,
    pub dense: Vec<(ModelKind, Mesh)>,
    pub notes: Vec<String>,
    pub ctx: Headless,
}

impl Bench {
    pub fn tick(&self, what: &str) {
        self.progress.set_message(what.to_string());
        self.progress.inc(1);
    }

    pub fn say(&self, line: String) {
        if self.progress.is_hidden() {
            eprintln!("{line}");
        } else {
            self.progress.println(line);
        }
    }

    pub fn gl(&self) -> Arc<glow::Context> {
        Arc::clone(&self.ctx.gl)
    }

    /// The dense mesh of a model, uploaded once.
    pub fn dense_mesh(&mut self, model: ModelKind) -> anyhow::Result<Mesh> {
        if let Some((_, m)) = self.dense.iter().find(|(k, _)| *k == model) {
            return Ok(*m);
        }
        let m = self
            .app
            .renderer
            .add_mesh(&model_mesh(model, DENSE))
            .map_err(anyhow::Error::msg)?;
        self.dense.push((model, m));
        Ok(m)
    }
}

/// Puts the app back to the viewer's start and types `keys`.
pub fn set_state(app: &mut App, keys: &str) -> anyhow::Result<()> {
    let (max_tess_level, max_samples) = (
        app.res.settings.max_tess_level,
        app.res.settings.max_samples,
    );
    app.res.settings = Settings {
        max_tess_level,
        max_samples,
        ..Settings::default()
    };
    app.res.camera = Camera::default();
    for e in parse_input_sequence(keys).with_context(|| format!("keys `{keys}`"))? {
        app.push_input(e);
    }
    app.step(0.0);
    Ok(())
}

/// Points the catalog's entry for `model` at `mesh`, returning the old one.
pub fn swap_mesh(app: &mut App, model: ModelKind, mesh: Mesh) -> anyhow::Result<Mesh> {
    let catalog = app.res.catalog.as_mut().context("the TP catalog")?;
    Ok(std::mem::replace(&mut catalog.meshes[model.index()], mesh))
}

/// The TP model's entity.
pub fn model_entity(app: &App) -> anyhow::Result<hecs::Entity> {
    app.model().context("the scene has no model")
}

pub fn set_model_scale(app: &mut App, scale: f32) -> anyhow::Result<()> {
    let e = model_entity(app)?;
    let transform = app
        .world
        .query_one_mut::<&mut Transform>(e)
        .map_err(|e| anyhow::anyhow!("the TP model: {e}"))?;
    transform.scale = Vec3::splat(scale);
    Ok(())
}

pub fn set_shininess(app: &mut App, shininess: f32) -> anyhow::Result<()> {
    let e = model_entity(app)?;
    let m = app
        .world
        .query_one_mut::<&mut Material>(e)
        .map_err(|e| anyhow::anyhow!("the TP model's material: {e}"))?;
    m.shininess = shininess;
    Ok(())
}

/// Triangles the frame's meshes hold.
pub fn frame_triangles(app: &App) -> u64 {
    app.frame
        .draws
        .iter()
        .filter_map(|d| app.renderer.mesh_counts(d.mesh))
        .map(|(_, indices)| u64::from(indices / 3))
        .sum()
}

/// A fresh app on the bench's context, for the sections that add or
/// remove entities.
pub fn fresh_app(b: &Bench) -> anyhow::Result<App> {
    Ok(App::new(b.gl(), &b.options)?)
}
