//! The systems: plain functions over the world and the resources they
//! name, called in a fixed order by [`update`]. Every motion is per
//! second of `Time::delta_secs`; every accumulated angle or offset is
//! wrapped in f64.

use std::f64::consts::TAU;

use glam::{DQuat, Mat4, Quat, UVec2, Vec2, Vec3};
use hecs::World;

use crate::camera::Camera;
use crate::commands::{Command, InputEvent, MouseButton};
use crate::components::{Light, LightRig, Material, Mesh, Model, Spot, TextureSet, Transform};
use crate::extract::LightModel;
use crate::scene::TpCatalog;
use crate::settings::{ColorTexture, Settings, limits};
use crate::time::{Time, wrap_add};

/// Input gathered since the previous frame.
#[derive(Clone, Debug, Default)]
pub struct Input {
    /// Commands and mouse actions, in the order they happened.
    pub events: Vec<InputEvent>,
    /// The viewport the mouse coordinates refer to, in pixels.
    pub viewport: UVec2,
}

/// The resources hecs does not hold, passed to the systems explicitly.
#[derive(Clone, Debug, Default)]
pub struct Resources {
    /// Modes and knobs.
    pub settings: Settings,
    /// The camera.
    pub camera: Camera,
    /// Frame time.
    pub time: Time,
    /// Pending input.
    pub input: Input,
    /// Global lighting terms.
    pub light_model: LightModel,
    /// The TP viewer's meshes and textures, when the scene is the TP's.
    pub catalog: Option<TpCatalog>,
}

/// One frame of simulation, `delta_secs` long, in the fixed order:
/// commands, model selection, model motion, lights, textures, camera.
pub fn update(world: &mut World, res: &mut Resources, delta_secs: f64) {
    res.time.advance(delta_secs);
    apply_commands(world, &mut res.settings, &mut res.camera, &mut res.input);
    if let Some(catalog) = &res.catalog {
        select_model(world, &res.settings, catalog);
    }
    animate_model(world, &res.settings, &res.time);
    animate_lights(world, &res.settings, &res.time);
    slide_textures(world, &res.settings, &res.time);
    update_camera(&mut res.camera);
}

/// Applies and drains the pending input.
pub fn apply_commands(
    world: &mut World,
    settings: &mut Settings,
    camera: &mut Camera,
    input: &mut Input,
) {
    let viewport = input.viewport;
    for event in input.events.drain(..) {
        match event {
            InputEvent::Command(c) => apply_command(world, settings, camera, c),
            InputEvent::Wheel(notches) => {
                step_spots(world, notches * limits::SPOT_ANGLE_STEP_DEG, 0.0);
            }
            InputEvent::Drag {
                button,
                dx,
                dy,
                from,
            } => {
                let from = from.map_or(viewport.as_vec2() * 0.5, |(x, y)| Vec2::new(x, y));
                let drag = Drag {
                    delta: Vec2::new(dx, dy),
                    from,
                    viewport,
                };
                match button {
                    MouseButton::Left => turn_model(world, camera, &drag),
                    MouseButton::Right => move_light(world, settings, camera, &drag),
                    MouseButton::Middle => turn_spot(world, settings, camera, &drag),
                }
            }
        }
    }
}

fn apply_command(
    world: &mut World,
    settings: &mut Settings,
    camera: &mut Camera,
    command: Command,
) {
    let s = settings;
    match command {
        Command::Quit => s.quit_requested = true,
        Command::ToggleAxes => s.show_axes = !s.show_axes,
        Command::ToggleTessellation => s.show_terrain = !s.show_terrain,
        Command::ReloadShaders => s.reload_requested = true,
        Command::CycleIllumination => s.illumination = s.illumination.next(),
        Command::ToggleSpots => s.spots = !s.spots,
        Command::ToggleBlinn => s.specular = s.specular.next(),
        Command::ToggleSpotStyle => s.spot_style = s.spot_style.next(),
        Command::ShininessUp => scale_shininess(world, limits::SHININESS_FACTOR),
        Command::ShininessDown => scale_shininess(world, 1.0 / limits::SHININESS_FACTOR),
        Command::SpotAngleUp => step_spots(world, limits::SPOT_ANGLE_STEP_DEG, 0.0),
        Command::SpotAngleDown => step_spots(world, -limits::SPOT_ANGLE_STEP_DEG, 0.0),
        Command::SpotExponentUp => step_spots(world, 0.0, limits::SPOT_EXPONENT_STEP),
        Command::SpotExponentDown => step_spots(world, 0.0, -limits::SPOT_EXPONENT_STEP),
        Command::CycleModel => s.model = s.model.next(),
        Command::CycleColorTexture => s.color_texture = s.color_texture.next(),
        Command::CycleNormalTexture => s.normal_texture = s.normal_texture.next(),
        Command::InnerUp => s.tess_inner = s.step_tess_level(s.tess_inner, 1),
        Command::InnerDown => s.tess_inner = s.step_tess_level(s.tess_inner, -1),
        Command::OuterUp => s.tess_outer = s.step_tess_level(s.tess_outer, 1),
        Command::OuterDown => s.tess_outer = s.step_tess_level(s.tess_outer, -1),
        Command::BothUp => {
            s.tess_inner = s.step_tess_level(s.tess_inner, 1);
            s.tess_outer = s.step_tess_level(s.tess_outer, 1);
        }
        Command::BothDown => {
            s.tess_inner = s.step_tess_level(s.tess_inner, -1);
            s.tess_outer = s.step_tess_level(s.tess_outer, -1);
        }
        Command::ToggleProjection => s.projection = s.projection.next(),
        Command::ToggleWireframe => s.wireframe = !s.wireframe,
        Command::ToggleShowNormals => s.show_normals = !s.show_normals,
        Command::ResetView => reset_view(world, camera),
        Command::ResetTime => {
            for t in world.query_mut::<&mut TextureSet>() {
                t.slide_offset = 0.0;
            }
        }
        Command::ToggleTime => s.time_running = !s.time_running,
        Command::ToggleAutoRotate => s.auto_rotate = !s.auto_rotate,
        Command::ToggleBumpMode => s.bump_mode = s.bump_mode.next(),
        Command::ToggleHelp => s.show_help = !s.show_help,
        Command::Screenshot => s.screenshot_requested = true,
    }
}

/// `h`/`b` act on the displayed model's material, or on every material
/// when the scene has no model.
fn scale_shininess(world: &mut World, factor: f32) {
    let has_model = world
        .query_mut::<(&Model, &Material)>()
        .into_iter()
        .next()
        .is_some();
    let (lo, hi) = limits::SHININESS;
    for (m, model) in world.query_mut::<(&mut Material, Option<&Model>)>() {
        if model.is_some() || !has_model {
            m.shininess = (m.shininess * factor).clamp(lo, hi);
        }
    }
}

fn step_spots(world: &mut World, angle_deg: f32, exponent: f32) {
    let (alo, ahi) = limits::SPOT_ANGLE_DEG;
    let (elo, ehi) = limits::SPOT_EXPONENT;
    for spot in world.query_mut::<&mut Spot>() {
        spot.angle_deg = (spot.angle_deg + angle_deg).clamp(alo, ahi);
        spot.exponent = (spot.exponent + exponent).clamp(elo, ehi);
    }
}

fn reset_view(world: &mut World, camera: &mut Camera) {
    *camera = Camera::default();
    for rig in world.query_mut::<&mut LightRig>() {
        rig.home = rig.initial;
        rig.home_spot_direction = rig.initial_spot_direction;
        rig.orbit_rad = 0.0;
    }
    for model in world.query_mut::<&mut Model>() {
        model.user_rotation = Quat::IDENTITY;
        model.spin_rad = 0.0;
    }
}

/// A mouse drag, in pixels.
struct Drag {
    delta: Vec2,
    from: Vec2,
    viewport: UVec2,
}

impl Drag {
    /// Radians for this drag: a drag across the whole viewport height is
    /// half a turn, whatever the window's size.
    fn angles(&self) -> Vec2 {
        let h = self.viewport.y.max(1) as f32;
        self.delta / h * std::f32::consts::PI
    }
}

/// Camera right and up axes in world space.
fn camera_axes(camera: &Camera) -> (Vec3, Vec3) {
    let inv = camera.view().inverse();
    (inv.x_axis.truncate(), inv.y_axis.truncate())
}

fn drag_rotation(camera: &Camera, drag: &Drag) -> Quat {
    let (right, up) = camera_axes(camera);
    let a = drag.angles();
    Quat::from_axis_angle(up, a.x) * Quat::from_axis_angle(right, a.y)
}

fn turn_model(world: &mut World, camera: &Camera, drag: &Drag) {
    let q = drag_rotation(camera, drag);
    for model in world.query_mut::<&mut Model>() {
        model.user_rotation = (q * model.user_rotation).normalize();
    }
}

fn orbit(rig: &LightRig) -> Quat {
    DQuat::from_rotation_y(rig.orbit_rad).as_quat()
}

/// The light whose marker is nearest `at` on the screen.
fn nearest_light(
    world: &mut World,
    settings: &Settings,
    camera: &Camera,
    drag: &Drag,
) -> Option<hecs::Entity> {
    let vp = drag.viewport.max(UVec2::ONE).as_vec2();
    let clip_from_world: Mat4 =
        camera.projection(settings.projection, drag.viewport.x, drag.viewport.y) * camera.view();
    world
        .query_mut::<(hecs::Entity, &Light, &LightRig)>()
        .into_iter()
        .filter_map(|(e, light, _)| {
            let clip = clip_from_world * light.position;
            (clip.w > 1e-6).then(|| {
                let ndc = clip.truncate() / clip.w;
                let px = Vec2::new((ndc.x + 1.0) * 0.5 * vp.x, (1.0 - ndc.y) * 0.5 * vp.y);
                (e, px.distance_squared(drag.from))
            })
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(e, _)| e)
}

fn move_light(world: &mut World, settings: &Settings, camera: &Camera, drag: &Drag) {
    let Some(entity) = nearest_light(world, settings, camera, drag) else {
        return;
    };
    let Ok((light, rig)) = world.query_one_mut::<(&Light, &mut LightRig)>(entity) else {
        return;
    };
    let (right, up) = camera_axes(camera);
    let h = drag.viewport.y.max(1) as f32;
    // World units per pixel at the light's depth, so the light follows the cursor.
    let world_per_px = match settings.projection {
        crate::settings::Projection::Perspective => {
            let depth = (light.position.truncate() - camera.eye())
                .dot(-camera_forward(camera))
                .max(camera.near);
            2.0 * depth * (camera.fovy_deg.to_radians() * 0.5).tan() / h
        }
        crate::settings::Projection::Orthographic => 2.0 * camera.ortho_half_height / h,
    };
    let delta = (right * drag.delta.x - up * drag.delta.y) * world_per_px;
    rig.home += orbit(rig).inverse() * delta;
}

fn camera_forward(camera: &Camera) -> Vec3 {
    (camera.eye() - camera.target).normalize_or(Vec3::Z)
}

fn turn_spot(world: &mut World, settings: &Settings, camera: &Camera, drag: &Drag) {
    let Some(entity) = nearest_light(world, settings, camera, drag) else {
        return;
    };
    let Ok(rig) = world.query_one_mut::<&mut LightRig>(entity) else {
        return;
    };
    let q = drag_rotation(camera, drag);
    let r = orbit(rig);
    rig.home_spot_direction = r.inverse() * (q * (r * rig.home_spot_direction));
}

/// Shows the catalog entry the settings name on the TP model: the cube
/// with the world-map coordinates when the texture is the Earth.
pub fn select_model(world: &mut World, settings: &Settings, catalog: &TpCatalog) {
    let earth = settings.color_texture == ColorTexture::Earth;
    let mesh = catalog.mesh(settings.model, earth);
    let color = catalog.color(settings.color_texture);
    let normal = catalog.normal(settings.normal_texture);
    for (m, textures, _) in world.query_mut::<(&mut Mesh, &mut TextureSet, &Model)>() {
        *m = mesh;
        textures.color = color;
        textures.normal = normal;
    }
}

/// Turns the model (SPACE) and writes its transform.
pub fn animate_model(world: &mut World, settings: &Settings, time: &Time) {
    for (model, transform) in world.query_mut::<(&mut Model, &mut Transform)>() {
        if settings.auto_rotate {
            model.spin_rad = wrap_add(model.spin_rad, model.spin_rad_per_sec, time.delta_secs, TAU);
        }
        let spin = DQuat::from_rotation_y(model.spin_rad).as_quat();
        transform.rotation = (model.user_rotation * spin).normalize();
        transform.scale = Vec3::splat(model.scale);
    }
}

/// Orbits the lights about the vertical axis (SPACE) and writes their
/// positions and spot directions from their rigs.
pub fn animate_lights(world: &mut World, settings: &Settings, time: &Time) {
    for (light, rig, spot) in world.query_mut::<(&mut Light, &mut LightRig, Option<&mut Spot>)>() {
        if settings.auto_rotate {
            rig.orbit_rad = wrap_add(rig.orbit_rad, rig.orbit_rad_per_sec, time.delta_secs, TAU);
        }
        let r = orbit(rig);
        light.position = (r * rig.home).extend(1.0);
        if let Some(spot) = spot {
            spot.direction = r * rig.home_spot_direction;
        }
    }
}

/// Slides the textures while time runs (`a`).
pub fn slide_textures(world: &mut World, settings: &Settings, time: &Time) {
    if !settings.time_running {
        return;
    }
    for t in world.query_mut::<&mut TextureSet>() {
        t.slide_offset = wrap_add(t.slide_offset, t.slide_per_sec, time.delta_secs, 1.0);
    }
}

/// Keeps the camera valid after any edit.
pub fn update_camera(camera: &mut Camera) {
    camera.sanitize();
}
