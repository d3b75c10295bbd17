//! The window's panel, section by section: each draws its widgets and
//! sends what they change as the keys' commands.

use egui::{Color32, RichText, Slider};
use lueur_core::commands::KEY_TABLE;
use lueur_core::settings::{
    BumpMode, ColorSpace, ColorTexture, Illumination, ModelKind, NormalTexture, Projection,
    Specular, SpotStyle, TerrainMesh, TextureFilter,
};
use lueur_core::{Command, InputEvent, Material, SetValue, Spot, TextureSet};

use super::{SHOWN_MESSAGES, choice, list, noted, shown_key, toggle};
use crate::app::App;

/// The panel: its sections, a line between each.
pub(super) fn panel(ctx: &egui::Context, app: &App, frame_ms: f64, events: &mut Vec<InputEvent>) {
    egui::Window::new("lueur")
        .default_pos([8.0, 8.0])
        .default_open(true)
        .resizable(false)
        .show(ctx, |ui| {
            header(ui, ctx, app, frame_ms);
            ui.separator();
            lighting(ui, app, events);
            ui.separator();
            spots(ui, app, events);
            ui.separator();
            textures(ui, app, events);
            ui.separator();
            terrain(ui, app, events);
            ui.separator();
            view(ui, app, events);
            footer(ui, app);
        });
}

/// The frame time, where the keys go, and which shaders draw.
fn header(ui: &mut egui::Ui, ctx: &egui::Context, app: &App, frame_ms: f64) {
    ui.label(format!(
        "{frame_ms:.2} ms  ({:.0} fps)   F1: keys",
        if frame_ms > 0.0 { 1e3 / frame_ms } else { 0.0 }
    ));
    if ctx.text_edit_focused() {
        ui.label(
            RichText::new("keys: typing in a field (Escape leaves it)")
                .color(Color32::from_rgb(255, 210, 90)),
        );
    } else {
        ui.weak("keys: shortcuts of the view");
    }
    ui.label(app.shader_set_line());
}

/// The model (the TP's), the shading, the highlight and the shininess.
fn lighting(ui: &mut egui::Ui, app: &App, events: &mut Vec<InputEvent>) {
    let s = &app.res.settings;
    // The TP's catalog of models and textures; a scene's objects
    // have their own, which these keys do not change.
    let tp = app.res.catalog.is_some();
    if tp {
        list(
            ui,
            "model (m)",
            s.model,
            ModelKind::ALL,
            |m| m.label(),
            SetValue::Model,
            events,
        );
    } else {
        ui.weak("model, textures (m t e): the scene's own");
    }
    choice(
        ui,
        s.illumination,
        &[
            (Illumination::Gouraud, "Gouraud"),
            (Illumination::Phong, "Phong"),
        ],
        Command::CycleIllumination,
        events,
    );
    choice(
        ui,
        s.specular,
        &[
            (Specular::Phong, "Phong specular"),
            (Specular::Blinn, "Blinn"),
        ],
        Command::ToggleBlinn,
        events,
    );
    // The material `h`/`b` change: the selected object's, or with
    // nothing selected, every one (the first stands for them).
    let model_material = match app.model() {
        Some(e) => app.world.get::<&Material>(e).ok().map(|m| *m),
        None => app.world.query::<&Material>().iter().next().copied(),
    };
    if let Some(m) = model_material {
        let mut shininess = m.shininess;
        let (lo, hi) = lueur_core::settings::limits::SHININESS;
        if ui
            .add(
                Slider::new(&mut shininess, lo..=hi)
                    .logarithmic(true)
                    .text("shininess (h b)"),
            )
            .changed()
        {
            events.push(InputEvent::Set(SetValue::Shininess(shininess)));
        }
    }
}

/// The spots: on or off, their style, angle and exponent.
fn spots(ui: &mut egui::Ui, app: &App, events: &mut Vec<InputEvent>) {
    let s = &app.res.settings;
    toggle(ui, s.spots, "spots", Command::ToggleSpots, events);
    choice(
        ui,
        s.spot_style,
        &[
            (SpotStyle::OpenGl, "OpenGL"),
            (SpotStyle::Direct3D, "Direct3D"),
        ],
        Command::ToggleSpotStyle,
        events,
    );
    let spot = app.world.query::<&Spot>().iter().next().copied();
    if let Some(spot) = spot {
        let mut angle = spot.angle_deg;
        if ui
            .add(
                Slider::new(&mut angle, 0.0..=90.0)
                    .suffix("°")
                    .text("angle (c f, wheel)"),
            )
            .changed()
        {
            events.push(InputEvent::Set(SetValue::SpotAngleDeg(angle)));
        }
        let mut exponent = spot.exponent;
        if ui
            .add(Slider::new(&mut exponent, 0.0..=100.0).text("exponent (w s)"))
            .changed()
        {
            events.push(InputEvent::Set(SetValue::SpotExponent(exponent)));
        }
    }
}

/// The textures, their filtering, multisampling, the colour space, the bump mode and the slide.
fn textures(ui: &mut egui::Ui, app: &App, events: &mut Vec<InputEvent>) {
    let s = &app.res.settings;
    let tp = app.res.catalog.is_some();
    if tp {
        list(
            ui,
            "colour texture (t)",
            s.color_texture,
            ColorTexture::ALL,
            |t| t.label(),
            SetValue::ColorTexture,
            events,
        );
        list(
            ui,
            "normal texture (e)",
            s.normal_texture,
            NormalTexture::ALL,
            |t| t.label(),
            SetValue::NormalTexture,
            events,
        );
    }
    list(
        ui,
        "filtering (F5)",
        s.texture_filter,
        TextureFilter::ALL,
        |t| t.label(),
        SetValue::TextureFilter,
        events,
    );
    // Off, then each sample count the driver takes.
    list(
        ui,
        "multisampling (F8)",
        s.msaa_samples,
        &s.msaa_choices(),
        |n| {
            if n <= 1 {
                "off".into()
            } else {
                format!("{n}×")
            }
        },
        SetValue::MsaaSamples,
        events,
    );
    noted(ui, &app.key_notes, Command::ToggleColorSpace, |ui| {
        choice(
            ui,
            s.color_space,
            &[
                (ColorSpace::Course, "course look"),
                (ColorSpace::Srgb, "sRGB-correct"),
            ],
            Command::ToggleColorSpace,
            events,
        );
    });
    if app.renderer.srgb_encoding() == Some(lueur_gl::SrgbEncoding::Shader) {
        ui.weak("(encoded by the shaders: this window has no sRGB framebuffer)");
    }
    choice(
        ui,
        s.bump_mode,
        &[
            (BumpMode::Simplified, "simplified bump"),
            (BumpMode::TangentSpace, "tangent space"),
        ],
        Command::ToggleBumpMode,
        events,
    );
    let slide = app
        .world
        .query::<&TextureSet>()
        .iter()
        .next()
        .map_or(0.0, |t| t.slide_offset);
    ui.horizontal(|ui| {
        toggle(ui, s.time_running, "time runs", Command::ToggleTime, events);
        if ui.button("reset (z)").clicked() {
            events.push(InputEvent::Command(Command::ResetTime));
        }
        ui.label(format!("slide {slide:.3}"));
    });
}

/// The terrain: shown, its mesh, its levels, its lighting and distance LOD.
fn terrain(ui: &mut egui::Ui, app: &App, events: &mut Vec<InputEvent>) {
    let s = &app.res.settings;
    let notes = &app.key_notes;
    noted(ui, notes, Command::ToggleTessellation, |ui| {
        toggle(
            ui,
            s.show_terrain,
            "terrain",
            Command::ToggleTessellation,
            events,
        );
    });
    noted(ui, notes, Command::ToggleTerrainMesh, |ui| {
        choice(
            ui,
            s.terrain_mesh,
            &[
                (TerrainMesh::Tessellation, "tessellation shaders"),
                (TerrainMesh::Grid, "CPU grid"),
            ],
            Command::ToggleTerrainMesh,
            events,
        );
    });
    let max = s.max_tess_level.max(1);
    let mut inner = s.tess_inner;
    if ui
        .add(Slider::new(&mut inner, 1..=max).text("inner (i k, u j)"))
        .changed()
    {
        events.push(InputEvent::Set(SetValue::TessInner(inner)));
    }
    let mut outer = s.tess_outer;
    if ui
        .add(Slider::new(&mut outer, 1..=max).text("outer (o l, u j)"))
        .changed()
    {
        events.push(InputEvent::Set(SetValue::TessOuter(outer)));
    }
    ui.horizontal(|ui| {
        toggle(
            ui,
            s.terrain_lit,
            "lit terrain",
            Command::ToggleTerrainLighting,
            events,
        );
        let lod = app
            .scene
            .terrain
            .and_then(|e| {
                app.world
                    .get::<&lueur_core::Terrain>(e)
                    .ok()
                    .map(|t| t.distance_lod)
            })
            .unwrap_or(false);
        toggle(ui, lod, "distance LOD", Command::ToggleTerrainLod, events);
    });
}

/// The projection, the camera, wireframe, normals, axes and rotation, and the buttons.
fn view(ui: &mut egui::Ui, app: &App, events: &mut Vec<InputEvent>) {
    let s = &app.res.settings;
    let notes = &app.key_notes;
    choice(
        ui,
        s.projection,
        &[
            (Projection::Perspective, "perspective"),
            (Projection::Orthographic, "orthographic"),
        ],
        Command::ToggleProjection,
        events,
    );
    let c = &app.res.camera;
    ui.label(format!(
        "camera θ {:.0}° φ {:.0}°, distance {:.1}, target ({:.1}, {:.1}, {:.1})",
        c.theta_deg, c.phi_deg, c.distance, c.target.x, c.target.y, c.target.z
    ));
    ui.weak("arrows, + −, Shift+drag, Ctrl+wheel");
    ui.horizontal(|ui| {
        noted(ui, notes, Command::ToggleWireframe, |ui| {
            toggle(
                ui,
                s.wireframe,
                "wireframe",
                Command::ToggleWireframe,
                events,
            );
        });
        toggle(
            ui,
            s.show_normals,
            "normals",
            Command::ToggleShowNormals,
            events,
        );
    });
    ui.horizontal(|ui| {
        toggle(ui, s.show_axes, "axes", Command::ToggleAxes, events);
        toggle(
            ui,
            s.auto_rotate,
            "rotate",
            Command::ToggleAutoRotate,
            events,
        );
        if ui.button("reset view (0)").clicked() {
            events.push(InputEvent::Command(Command::ResetView));
        }
    });
    ui.horizontal(|ui| {
        noted(ui, notes, Command::ReloadShaders, |ui| {
            if ui.button("reload shaders (v)").clicked() {
                events.push(InputEvent::Command(Command::ReloadShaders));
            }
        });
        noted(ui, notes, Command::Screenshot, |ui| {
            if ui.button("screenshot (F12)").clicked() {
                events.push(InputEvent::Command(Command::Screenshot));
            }
        });
    });
}

/// What a key does differently here, the last shader error and the recent messages.
fn footer(ui: &mut egui::Ui, app: &App) {
    let notes = &app.key_notes;
    let here: Vec<String> = KEY_TABLE
        .iter()
        .filter_map(|b| notes.get(b.command).map(|n| (b.key, n)))
        .map(|(key, n)| format!("{}: {}", shown_key(key), n.text))
        .collect();
    if !here.is_empty() {
        ui.separator();
        for line in here.iter().collect::<std::collections::BTreeSet<_>>() {
            ui.label(RichText::new(line).small().weak());
        }
    }
    if let Some(err) = app.renderer.last_error() {
        ui.separator();
        ui.label(
            RichText::new(err)
                .color(Color32::from_rgb(255, 110, 110))
                .monospace(),
        );
    }
    let recent = app
        .messages
        .iter()
        .rev()
        .take(SHOWN_MESSAGES)
        .collect::<Vec<_>>();
    if !recent.is_empty() {
        ui.separator();
        for m in recent.into_iter().rev() {
            ui.label(RichText::new(m).small());
        }
    }
}
