//! The systems: plain functions over the world and the resources they
//! name, called in a fixed order by [`update`]. Every motion is per
//! second of `Time::delta_secs`; every accumulated angle or offset is
//! wrapped in f64. What the user asks of the application itself (quit,
//! reload the shaders, a screenshot) is returned as [`Requests`].

use std::f64::consts::TAU;

use glam::{DQuat, DVec2, DVec3, Mat4, Quat, UVec2, Vec2, Vec3};
use hecs::World;

use crate::camera::Camera;
use crate::camera_control::{HeldKeys, apply_camera_input, drive_camera};
use crate::commands::{Command, InputEvent, KEY_TABLE, MouseButton, SetValue, binding};
use crate::components::{
    Light, LightRig, Material, Selected, Spin, Spot, Terrain, TextureSet, Transform,
};
use crate::extract::LightModel;
use crate::scene::{TpCatalog, update_tp_scene};
use crate::scene_file::MAX_COORDINATE;
use crate::settings::{Settings, limits};
use crate::time::{Time, wrap_add};

/// Patches per side of the terrain with distance-driven levels (F4).
pub const LOD_PATCHES: u32 = 8;

/// Input gathered since the previous frame.
#[derive(Clone, Debug, Default)]
pub struct Input {
    /// Commands and mouse actions, in the order they happened.
    pub events: Vec<InputEvent>,
    /// The viewport the mouse coordinates refer to, in pixels.
    pub viewport: UVec2,
    /// The camera keys down now (they move the camera every step).
    pub held: HeldKeys,
}

/// The resources hecs does not hold, passed to the systems explicitly.
#[derive(Clone, Debug, Default)]
pub struct Resources {
    /// Modes and knobs.
    pub settings: Settings,
    /// The camera.
    pub camera: Camera,
    /// The camera `0` restores: the scene's (the course's for the TP).
    pub camera_home: Camera,
    /// Frame time.
    pub time: Time,
    /// Pending input.
    pub input: Input,
    /// Global lighting terms.
    pub light_model: LightModel,
    /// The TP viewer's meshes and textures, when the scene is the TP's.
    pub catalog: Option<TpCatalog>,
}

/// What the input of a step asks of the application: the systems cannot
/// quit, reload shaders or read pixels, so they return the wish to the
/// caller of [`update`], which acts on it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Requests {
    /// Leave the viewer (`q`, Escape).
    pub quit: bool,
    /// Reload the shader files and rebuild the programs (`v`).
    pub reload_shaders: bool,
    /// Save a screenshot of the 3-D view (F12).
    pub screenshot: bool,
}

impl std::ops::BitOr for Requests {
    type Output = Self;

    /// Everything either asks for (the requests of several steps).
    fn bitor(self, other: Self) -> Self {
        Self {
            quit: self.quit || other.quit,
            reload_shaders: self.reload_shaders || other.reload_shaders,
            screenshot: self.screenshot || other.screenshot,
        }
    }
}

impl std::ops::BitOrAssign for Requests {
    fn bitor_assign(&mut self, other: Self) {
        *self = *self | other;
    }
}

/// One frame of simulation, `delta_secs` long, in the fixed order:
/// commands, the TP scene's systems (when the scene is the TP's), spins,
/// lights, textures, the camera keys, camera. Returns what the input
/// asked of the application.
pub fn update(world: &mut World, res: &mut Resources, delta_secs: f64) -> Requests {
    res.time.advance(delta_secs);
    if res.catalog.is_none() {
        res.input.events.retain(|e| !is_catalog_input(e));
    }
    let requests = apply_commands(world, res);
    if let Some(catalog) = &res.catalog {
        update_tp_scene(world, &res.settings, catalog);
    }
    spin_objects(world, &res.settings, &res.time);
    animate_lights(world, &res.settings, &res.time);
    slide_textures(world, &res.settings, &res.time);
    drive_camera(
        &mut res.camera,
        &res.camera_home,
        &mut res.input.held,
        res.settings.projection,
        res.time.delta_secs,
    );
    update_camera(&mut res.camera);
    requests
}

/// Whether `event` chooses among the TP catalog's models and textures
/// (`m`, `t`, `e`, the panel's lists). A scene file's objects have their
/// own meshes and textures, so without a catalog these do nothing, and the
/// settings never claim a model or texture the picture does not show.
pub fn is_catalog_input(event: &InputEvent) -> bool {
    matches!(
        event,
        InputEvent::Command(
            Command::CycleModel | Command::CycleColorTexture | Command::CycleNormalTexture
        ) | InputEvent::Set(
            SetValue::Model(_) | SetValue::ColorTexture(_) | SetValue::NormalTexture(_)
        )
    )
}

/// Applies and drains the pending input; returns what it asked of the
/// application.
pub fn apply_commands(world: &mut World, res: &mut Resources) -> Requests {
    let Resources {
        settings,
        camera,
        camera_home,
        input,
        ..
    } = res;
    let mut requests = Requests::default();
    if input.events.is_empty() {
        return requests;
    }
    let viewport = input.viewport;
    for event in input.events.drain(..) {
        match event {
            InputEvent::Command(c) => {
                requests |= apply_command(world, settings, (camera, camera_home), c);
            }
            InputEvent::Camera(c) => {
                apply_camera_input(
                    camera,
                    camera_home,
                    &mut input.held,
                    c,
                    settings.projection,
                    viewport,
                );
            }
            InputEvent::Wheel(notches) => {
                step_spots(world, notches * limits::SPOT_ANGLE_STEP_DEG, 0.0);
            }
            InputEvent::Set(value) => set_value(world, settings, value),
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
                    MouseButton::Left => turn_selected(world, camera, &drag),
                    MouseButton::Right => move_light(world, settings, camera, &drag),
                    MouseButton::Middle => turn_spot(world, settings, camera, &drag),
                }
            }
        }
    }
    requests
}

/// Applies a command that only changes how the same scene is drawn;
/// returns false for any other command. These are the commands a split
/// view compares: [`is_mode_command`] and [`split_command`] read this
/// function, so the keys and the modes cannot disagree.
pub fn toggle_mode(s: &mut Settings, command: Command) -> bool {
    match command {
        Command::CycleIllumination => s.illumination = s.illumination.next(),
        Command::ToggleBlinn => s.specular = s.specular.next(),
        Command::ToggleSpots => s.spots = !s.spots,
        Command::ToggleSpotStyle => s.spot_style = s.spot_style.next(),
        Command::ToggleShowNormals => s.show_normals = !s.show_normals,
        Command::ToggleWireframe => s.wireframe = !s.wireframe,
        Command::ToggleBumpMode => s.bump_mode = s.bump_mode.next(),
        Command::ToggleProjection => s.projection = s.projection.next(),
        Command::ToggleTerrainLighting => s.terrain_lit = !s.terrain_lit,
        Command::ToggleColorSpace => s.color_space = s.color_space.next(),
        Command::ToggleTerrainMesh => s.terrain_mesh = s.terrain_mesh.next(),
        Command::CycleMsaa => s.msaa_samples = s.next_msaa_samples(),
        _ => return false,
    }
    true
}

/// Whether `command` only changes how the scene is drawn (see [`toggle_mode`]).
pub fn is_mode_command(command: Command) -> bool {
    toggle_mode(&mut Settings::default(), command)
}

/// The command of a split-view key (a scene's `split`, `--split`), if it
/// is one a split can compare; the error lists the keys that are.
pub fn split_command(key: &str) -> Result<Command, String> {
    match binding(key) {
        Some(b) if is_mode_command(b.command) => Ok(b.command),
        _ => {
            let keys: Vec<&str> = KEY_TABLE
                .iter()
                .filter(|b| is_mode_command(b.command))
                .map(|b| b.key)
                .collect();
            Err(format!(
                "split: `{key}` is not one of the keys a split view compares: {}",
                keys.join(" ")
            ))
        }
    }
}

/// `camera` is the camera and the home `0` restores.
fn apply_command(
    world: &mut World,
    settings: &mut Settings,
    camera: (&mut Camera, &Camera),
    command: Command,
) -> Requests {
    let mut requests = Requests::default();
    if toggle_mode(settings, command) {
        return requests;
    }
    let s = settings;
    match command {
        Command::Quit => requests.quit = true,
        Command::ToggleAxes => s.show_axes = !s.show_axes,
        Command::ToggleTessellation => s.show_terrain = !s.show_terrain,
        Command::ReloadShaders => requests.reload_shaders = true,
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
        Command::ResetTime => {
            for t in world.query_mut::<&mut TextureSet>() {
                t.slide_offset = 0.0;
            }
        }
        Command::ResetView => reset_view(world, camera.0, camera.1),
        Command::ToggleTime => s.time_running = !s.time_running,
        Command::ToggleAutoRotate => s.auto_rotate = !s.auto_rotate,
        Command::ToggleHelp => s.show_help = !s.show_help,
        Command::ToggleTerrainLod => {
            for t in world.query_mut::<&mut Terrain>() {
                t.distance_lod = !t.distance_lod;
                t.patches = if t.distance_lod { LOD_PATCHES } else { 1 };
            }
        }
        Command::CycleTextureFilter => s.texture_filter = s.texture_filter.next(),
        Command::Screenshot => requests.screenshot = true,
        Command::CycleCompare => s.compare = s.compare.next(),
        // Handled by toggle_mode above.
        _ => {}
    }
    requests
}

fn set_value(world: &mut World, s: &mut Settings, value: SetValue) {
    match value {
        SetValue::Shininess(v) => {
            let (lo, hi) = limits::SHININESS;
            for_selected_materials(world, |m| m.shininess = v.clamp(lo, hi));
        }
        SetValue::SpotAngleDeg(v) => {
            let (lo, hi) = limits::SPOT_ANGLE_DEG;
            for spot in world.query_mut::<&mut Spot>() {
                spot.angle_deg = v.clamp(lo, hi);
            }
        }
        SetValue::SpotExponent(v) => {
            let (lo, hi) = limits::SPOT_EXPONENT;
            for spot in world.query_mut::<&mut Spot>() {
                spot.exponent = v.clamp(lo, hi);
            }
        }
        SetValue::TessInner(v) => s.tess_inner = s.step_tess_level(v, 0),
        SetValue::TessOuter(v) => s.tess_outer = s.step_tess_level(v, 0),
        SetValue::Model(m) => s.model = m,
        SetValue::ColorTexture(t) => s.color_texture = t,
        SetValue::NormalTexture(t) => s.normal_texture = t,
        SetValue::TextureFilter(f) => s.texture_filter = f,
        SetValue::MsaaSamples(n) => {
            if let Ok(n) = s.check_msaa(n) {
                s.msaa_samples = n;
            }
        }
        SetValue::Compare(v) => s.compare = v,
        SetValue::CompareSplit(f) => {
            if f.is_finite() {
                s.compare_split = f.clamp(0.0, 1.0);
            }
        }
    }
}

/// Applies `f` to the selected entities' materials, or to every material
/// when nothing with a material is selected.
fn for_selected_materials(world: &mut World, mut f: impl FnMut(&mut Material)) {
    let any_selected = world
        .query_mut::<(&Selected, &Material)>()
        .into_iter()
        .next()
        .is_some();
    for (m, selected) in world.query_mut::<(&mut Material, Option<&Selected>)>() {
        if selected.is_some() || !any_selected {
            f(m);
        }
    }
}

/// `h`/`b`.
fn scale_shininess(world: &mut World, factor: f32) {
    let (lo, hi) = limits::SHININESS;
    for_selected_materials(world, |m| {
        m.shininess = (m.shininess * factor).clamp(lo, hi)
    });
}

fn step_spots(world: &mut World, angle_deg: f32, exponent: f32) {
    let (alo, ahi) = limits::SPOT_ANGLE_DEG;
    let (elo, ehi) = limits::SPOT_EXPONENT;
    for spot in world.query_mut::<&mut Spot>() {
        spot.angle_deg = (spot.angle_deg + angle_deg).clamp(alo, ahi);
        spot.exponent = (spot.exponent + exponent).clamp(elo, ehi);
    }
}

fn reset_view(world: &mut World, camera: &mut Camera, home: &Camera) {
    *camera = *home;
    for rig in world.query_mut::<&mut LightRig>() {
        rig.home = rig.initial;
        rig.home_spot_direction = rig.initial_spot_direction;
        rig.orbit_rad = 0.0;
    }
    for selected in world.query_mut::<&mut Selected>() {
        selected.user_rotation = Quat::IDENTITY;
    }
    for spin in world.query_mut::<&mut Spin>() {
        spin.angle_rad = 0.0;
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
    /// half a turn, whatever the window's size. Taken in f64 and wrapped
    /// to a turn, so a drag of any length is a finite angle.
    fn angles(&self) -> Vec2 {
        let h = f64::from(self.viewport.y.max(1));
        let angle = |px: f32| (f64::from(px) / h * std::f64::consts::PI).rem_euclid(TAU) as f32;
        Vec2::new(angle(self.delta.x), angle(self.delta.y))
    }
}

fn drag_rotation(camera: &Camera, drag: &Drag) -> Quat {
    let (right, up) = camera.axes();
    let a = drag.angles();
    Quat::from_axis_angle(up, a.x) * Quat::from_axis_angle(right, a.y)
}

fn turn_selected(world: &mut World, camera: &Camera, drag: &Drag) {
    let q = drag_rotation(camera, drag);
    for selected in world.query_mut::<&mut Selected>() {
        selected.user_rotation = (q * selected.user_rotation).normalize();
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
    let (right, up) = camera.axes();
    // World units per pixel at the light's depth, so the light follows the cursor.
    let depth = (light.position.truncate() - camera.eye()).dot(-camera_forward(camera));
    let world_per_px = camera.units_per_pixel(settings.projection, depth, drag.viewport.y);
    // In f64, where no drag overflows, then held within the scene files'
    // range, as the orbit turns it: a height of ±MAX_COORDINATE and as
    // far from the axis (a light a scene put beyond is not pulled in).
    let delta = (right.as_dvec3() * f64::from(drag.delta.x)
        - up.as_dvec3() * f64::from(drag.delta.y))
        * f64::from(world_per_px);
    let home = rig.home.as_dvec3() + DQuat::from_rotation_y(rig.orbit_rad).inverse() * delta;
    if !home.is_finite() {
        return;
    }
    let max = f64::from(MAX_COORDINATE);
    let y_max = max.max(f64::from(rig.home.y.abs()));
    let axis_max = max.max(f64::from(rig.home.x.hypot(rig.home.z)));
    let around = DVec2::new(home.x, home.z).clamp_length_max(axis_max);
    rig.home = DVec3::new(around.x, home.y.clamp(-y_max, y_max), around.y).as_vec3();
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

/// Turns what spins (SPACE) and writes its rotation: the drags' rotation
/// of a selected entity, then its rest orientation, then the spin.
pub fn spin_objects(world: &mut World, settings: &Settings, time: &Time) {
    for (spin, selected, transform) in
        world.query_mut::<(&mut Spin, Option<&Selected>, &mut Transform)>()
    {
        if settings.auto_rotate {
            spin.angle_rad = wrap_add(spin.angle_rad, spin.rad_per_sec, time.delta_secs, TAU);
        }
        let turned = spin.rest * DQuat::from_rotation_y(spin.angle_rad).as_quat();
        let user = selected.map_or(Quat::IDENTITY, |s| s.user_rotation);
        transform.rotation = (user * turned).normalize();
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera_control::CameraInput;
    use crate::commands::{KEY_TABLE, parse_input_sequence};
    use crate::components::Hidden;
    use crate::scene::{TpScene, spawn_tp_scene};
    use crate::settings::{
        ColorTexture, Illumination, ModelKind, NormalTexture, Projection, Specular, SpotStyle,
    };
    use crate::{Mesh, Spot};
    use glam::Vec4;

    fn tp() -> (World, Resources, TpScene) {
        let mut world = World::new();
        let c = TpCatalog::placeholder();
        let scene = spawn_tp_scene(&mut world, &c);
        let res = Resources {
            catalog: Some(c),
            input: Input {
                viewport: UVec2::new(900, 600),
                ..Input::default()
            },
            ..Resources::default()
        };
        (world, res, scene)
    }

    fn press(world: &mut World, res: &mut Resources, keys: &str) -> Requests {
        res.input.events.extend(parse_input_sequence(keys).unwrap());
        update(world, res, 0.0)
    }

    fn model_rotation(world: &World, scene: &TpScene) -> Quat {
        world.get::<&Transform>(scene.model).unwrap().rotation
    }

    #[test]
    fn rotation_per_second_does_not_depend_on_the_frame_count() {
        let run = |frames: u32| {
            let (mut world, mut res, scene) = tp();
            res.settings.auto_rotate = true;
            let dt = 2.0 / frames as f64;
            for _ in 0..frames {
                update(&mut world, &mut res, dt);
            }
            let light = world.get::<&Light>(scene.lights[0]).unwrap().position;
            (model_rotation(&world, &scene), light)
        };
        let (q10, l10) = run(10);
        let (q1000, l1000) = run(1000);
        assert!(q10.angle_between(q1000) < 1e-4);
        assert!((l10 - l1000).length() < 1e-3);
        let expected = Quat::from_rotation_y((2.0 * crate::scene::MODEL_SPIN_RAD_PER_SEC) as f32);
        assert!(q10.angle_between(expected) < 1e-4);
    }

    #[test]
    fn every_part_one_key_changes_what_it_should() {
        let (mut world, mut res, scene) = tp();
        let s0 = res.settings.clone();
        press(&mut world, &mut res, "p");
        assert_eq!(res.settings.illumination, Illumination::Gouraud);
        press(&mut world, &mut res, "r");
        assert_eq!(res.settings.specular, Specular::Blinn);
        press(&mut world, &mut res, "x g n slash");
        assert_eq!(res.settings.show_axes, !s0.show_axes);
        assert!(res.settings.wireframe && res.settings.show_normals);
        assert_eq!(res.settings.projection, Projection::Orthographic);
        press(&mut world, &mut res, "m m");
        assert_eq!(res.settings.model, ModelKind::Sphere);
        assert_eq!(*world.get::<&Mesh>(scene.model).unwrap(), Mesh(2));
        let shininess = |w: &World| w.get::<&Material>(scene.model).unwrap().shininess;
        press(&mut world, &mut res, "h h");
        assert!((shininess(&world) - 90.0 * 1.21).abs() < 1e-3);
        press(&mut world, &mut res, "b");
        assert!((shininess(&world) - 90.0 * 1.1).abs() < 1e-3);
        press(&mut world, &mut res, "space");
        assert!(res.settings.auto_rotate);
        update(&mut world, &mut res, 1.0);
        assert!(model_rotation(&world, &scene).angle_between(Quat::IDENTITY) > 0.1);
        press(&mut world, &mut res, "y d c w");
        assert!(res.settings.spots);
        assert_eq!(res.settings.spot_style, SpotStyle::Direct3D);
        let spot = *world.get::<&Spot>(scene.lights[1]).unwrap();
        assert_eq!((spot.angle_deg, spot.exponent), (21.0, 2.0));
        press(&mut world, &mut res, "f f s s s");
        let spot = *world.get::<&Spot>(scene.lights[1]).unwrap();
        assert_eq!(
            (spot.angle_deg, spot.exponent),
            (19.0, 0.0),
            "the exponent stops at 0"
        );
    }

    #[test]
    fn without_a_catalog_the_model_and_texture_keys_change_nothing() {
        let (mut world, mut res, _) = tp();
        res.catalog = None;
        press(&mut world, &mut res, "m t t e p");
        let s = &res.settings;
        assert_eq!(
            (s.model, s.color_texture, s.normal_texture),
            (ModelKind::Cube, ColorTexture::None, NormalTexture::None)
        );
        assert_eq!(
            s.illumination,
            Illumination::Gouraud,
            "other keys still act"
        );
    }

    #[test]
    fn requests_are_returned_by_the_step_that_asked_and_only_by_it() {
        let (mut world, mut res, _) = tp();
        let asked = |quit, reload_shaders, screenshot| Requests {
            quit,
            reload_shaders,
            screenshot,
        };
        assert_eq!(press(&mut world, &mut res, "q"), asked(true, false, false));
        assert_eq!(press(&mut world, &mut res, "m"), Requests::default());
        assert_eq!(press(&mut world, &mut res, "v"), asked(false, true, false));
        assert_eq!(
            press(&mut world, &mut res, "f12 escape"),
            asked(true, false, true)
        );
        assert_eq!(update(&mut world, &mut res, 0.1), Requests::default());
    }

    #[test]
    fn the_split_keys_are_the_keys_of_the_mode_commands() {
        for b in KEY_TABLE {
            let mut s = Settings::default();
            let toggled = toggle_mode(&mut s, b.command);
            assert_eq!(toggled, s != Settings::default(), "{}", b.key);
            assert_eq!(split_command(b.key).is_ok(), toggled, "{}", b.key);
        }
        assert_eq!(split_command("d"), Ok(Command::ToggleSpotStyle));
        let e = split_command("m").unwrap_err();
        assert!(
            e.contains("`m`") && e.contains(" d ") && !e.contains("f5"),
            "{e}"
        );
    }

    #[test]
    fn drags_turn_the_model_and_move_the_nearest_light_and_zero_restores_them() {
        let (mut world, mut res, scene) = tp();
        press(&mut world, &mut res, "lmb:300,0");
        let q = model_rotation(&world, &scene);
        // 300 px of a 600 px-high viewport is a quarter turn.
        assert!((q.angle_between(Quat::IDENTITY) - std::f32::consts::FRAC_PI_2).abs() < 1e-3);
        let before: Vec<Vec3> = scene
            .lights
            .iter()
            .map(|e| world.get::<&Light>(*e).unwrap().position.truncate())
            .collect();
        // Start the drag on the first light's marker.
        let clip = res.camera.projection(res.settings.projection, 900, 600)
            * res.camera.view()
            * before[0].extend(1.0);
        let ndc = clip.truncate() / clip.w;
        let (x, y) = ((ndc.x + 1.0) * 450.0, (1.0 - ndc.y) * 300.0);
        press(&mut world, &mut res, &format!("rmb:50,0@{x},{y}"));
        let after: Vec<Vec3> = scene
            .lights
            .iter()
            .map(|e| world.get::<&Light>(*e).unwrap().position.truncate())
            .collect();
        assert!(
            (after[0] - before[0]).length() > 0.5,
            "the light under the cursor moved"
        );
        assert_eq!(after[1], before[1]);
        assert_eq!(after[2], before[2]);
        // It moved along the screen: its projection moved right.
        let clip2 = res.camera.projection(res.settings.projection, 900, 600)
            * res.camera.view()
            * after[0].extend(1.0);
        assert!(clip2.x / clip2.w > ndc.x + 0.05);
        let dir_before = world.get::<&Spot>(scene.lights[0]).unwrap().direction;
        press(&mut world, &mut res, &format!("mmb:0,100@{x},{y}"));
        let dir_after = world.get::<&Spot>(scene.lights[0]).unwrap().direction;
        assert!(dir_before.angle_between(dir_after) > 0.3);
        assert!((dir_before.length() - dir_after.length()).abs() < 1e-4);
        press(&mut world, &mut res, "wheel:3");
        assert_eq!(world.get::<&Spot>(scene.lights[2]).unwrap().angle_deg, 23.0);
        press(&mut world, &mut res, "0");
        assert_eq!(model_rotation(&world, &scene), Quat::IDENTITY);
        let reset = world
            .get::<&Light>(scene.lights[0])
            .unwrap()
            .position
            .truncate();
        assert!((reset - before[0]).length() < 1e-5);
        assert!(
            world
                .get::<&Spot>(scene.lights[0])
                .unwrap()
                .direction
                .angle_between(dir_before)
                < 1e-5
        );
    }

    #[test]
    fn drags_feel_the_same_in_any_window_size() {
        let angle = |h: u32| {
            let (mut world, mut res, scene) = tp();
            res.input.viewport = UVec2::new(h * 3 / 2, h);
            press(&mut world, &mut res, &format!("lmb:{},0", h / 4));
            model_rotation(&world, &scene).angle_between(Quat::IDENTITY)
        };
        assert!((angle(400) - angle(1200)).abs() < 1e-4);
    }

    /// Draws of the frame extracted from `world` now.
    fn drawn(world: &World, res: &Resources) -> Vec<Mesh> {
        let mut frame = crate::extract::FrameData::default();
        crate::extract::extract_frame(
            world,
            &res.settings,
            &res.camera,
            &res.light_model,
            UVec2::new(900, 600),
            crate::RenderConfig::default(),
            &mut frame,
        );
        frame.draws.iter().map(|d| d.mesh).collect()
    }

    /// An object placed as a scene file places it, turned about x.
    fn scene_object(world: &mut World, mesh: Mesh, spin: Option<f64>) -> hecs::Entity {
        let rest = Quat::from_rotation_x(1.0);
        let e = world.spawn((
            mesh,
            Transform {
                rotation: rest,
                ..Transform::default()
            },
            Material::default(),
        ));
        if let Some(rad_per_sec) = spin {
            let spin = Spin {
                rest,
                angle_rad: 0.0,
                rad_per_sec,
            };
            world.insert(e, (spin, Selected::default())).unwrap();
        }
        e
    }

    #[test]
    fn nine_hides_the_tp_model_while_the_terrain_shows_and_nothing_else() {
        let (mut world, mut res, scene) = tp();
        let other = scene_object(&mut world, Mesh(40), Some(0.5));
        let model_mesh = *world.get::<&Mesh>(scene.model).unwrap();
        assert_eq!(drawn(&world, &res).len(), 2);
        press(&mut world, &mut res, "9");
        assert_eq!(drawn(&world, &res), [Mesh(40)]);
        press(&mut world, &mut res, "m 9");
        let mut shown = drawn(&world, &res);
        shown.sort_by_key(|m| m.0);
        assert_eq!(shown, [Mesh(model_mesh.0 + 1), Mesh(40)]);
        assert!(world.get::<&crate::Hidden>(other).is_err());
    }

    #[test]
    fn nine_in_a_scene_without_the_tp_model_hides_nothing() {
        let mut world = World::new();
        let mut res = Resources::default();
        scene_object(&mut world, Mesh(1), Some(0.5));
        scene_object(&mut world, Mesh(2), None);
        press(&mut world, &mut res, "9");
        assert!(res.settings.show_terrain);
        assert_eq!(drawn(&world, &res).len(), 2);
    }

    #[test]
    fn a_spin_turns_from_the_rest_orientation_and_zero_keeps_it() {
        let mut world = World::new();
        let mut res = Resources {
            input: Input {
                viewport: UVec2::new(900, 600),
                ..Input::default()
            },
            ..Resources::default()
        };
        let e = scene_object(&mut world, Mesh(1), Some(1.0));
        let rest = Quat::from_rotation_x(1.0);
        let rotation = |w: &World| w.get::<&Transform>(e).unwrap().rotation;
        press(&mut world, &mut res, "space");
        update(&mut world, &mut res, 0.5);
        let expected = rest * Quat::from_rotation_y(0.5);
        assert!(rotation(&world).angle_between(expected) < 1e-5);
        press(&mut world, &mut res, "space lmb:150,0");
        assert!(rotation(&world).angle_between(expected) > 0.5);
        press(&mut world, &mut res, "0");
        assert!(rotation(&world).angle_between(rest) < 1e-5);
    }

    #[test]
    fn shininess_keys_change_the_selected_materials_or_every_one() {
        let shininess = |w: &World, e| w.get::<&Material>(e).unwrap().shininess;
        let mut world = World::new();
        let mut res = Resources::default();
        let a = scene_object(&mut world, Mesh(1), None);
        let b = scene_object(&mut world, Mesh(2), None);
        press(&mut world, &mut res, "h");
        assert!((shininess(&world, a) - 99.0).abs() < 1e-3);
        assert!((shininess(&world, b) - 99.0).abs() < 1e-3);
        let c = scene_object(&mut world, Mesh(3), Some(0.5));
        press(&mut world, &mut res, "b");
        assert!((shininess(&world, a) - 99.0).abs() < 1e-3);
        assert!((shininess(&world, c) - 90.0 / 1.1).abs() < 1e-3);
    }

    /// Holds the camera key `key` for `secs` in `steps` equal steps.
    fn hold(world: &mut World, res: &mut Resources, key: &str, secs: f64, steps: u32) {
        let motion = crate::camera_control::camera_motion(key).unwrap();
        let event = |down| InputEvent::Camera(CameraInput::Hold { motion, down });
        res.input.events.push(event(true));
        for _ in 0..steps {
            update(world, res, secs / steps as f64);
        }
        res.input.events.push(event(false));
        update(world, res, 0.0);
    }

    #[test]
    fn held_camera_keys_move_per_second_whatever_the_frame_rate() {
        let run = |steps: u32| {
            let (mut world, mut res, _) = tp();
            hold(&mut world, &mut res, "left", 0.5, steps);
            hold(&mut world, &mut res, "up", 0.2, steps);
            hold(&mut world, &mut res, "plus", 1.0, steps);
            hold(&mut world, &mut res, "shift+right", 0.4, steps);
            res.camera
        };
        let (few, many) = (run(5), run(500));
        assert!((few.theta_deg - 345.0).abs() < 1e-3, "{}", few.theta_deg);
        assert!((few.phi_deg - 38.0).abs() < 1e-3, "{}", few.phi_deg);
        assert!((few.distance - 15.0).abs() < 1e-3, "{}", few.distance);
        assert!((few.theta_deg - many.theta_deg).abs() < 1e-3);
        assert!((few.phi_deg - many.phi_deg).abs() < 1e-3);
        assert!((few.distance - many.distance).abs() < 1e-3);
        assert!((few.target - many.target).length() < 1e-3);
        // 0.4 s of panning moves a fifth of the visible height, to the right.
        let visible = 2.0 * 15.0 * (17.5f32).to_radians().tan();
        assert!((few.target.length() - 0.2 * visible).abs() < 1e-3);
        let (right, _) = few.axes();
        assert!(few.target.normalize().dot(right) > 0.999);
        // A key word of `--keys` is one step of its motion.
        let (mut world, mut res, _) = tp();
        res.input
            .events
            .extend(parse_input_sequence("right right").unwrap());
        update(&mut world, &mut res, 0.1);
        assert!((res.camera.theta_deg - 48.0).abs() < 1e-4);
        update(&mut world, &mut res, 0.1);
        assert!((res.camera.theta_deg - 48.0).abs() < 1e-4);
    }

    #[test]
    fn modifier_drags_and_ctrl_wheel_move_the_camera_and_nothing_else() {
        let (mut world, mut res, scene) = tp();
        let lights = |w: &World| -> Vec<Vec4> {
            scene
                .lights
                .iter()
                .map(|e| w.get::<&Light>(*e).unwrap().position)
                .collect()
        };
        let before = lights(&world);
        // 300 px of a 600 px-high viewport is a quarter turn: the eye goes left.
        press(&mut world, &mut res, "shift+lmb:300,0 shift+lmb:0,-60");
        assert!(
            (res.camera.theta_deg - 300.0).abs() < 1e-3,
            "{}",
            res.camera.theta_deg
        );
        assert!(
            (res.camera.phi_deg - 2.0).abs() < 1e-3,
            "{}",
            res.camera.phi_deg
        );
        assert_eq!(model_rotation(&world, &scene), Quat::IDENTITY);
        assert_eq!(lights(&world), before);
        // A pan drag carries the point under the cursor with it.
        let project = |res: &Resources, p: Vec3| {
            let clip = res.camera.projection(res.settings.projection, 900, 600)
                * res.camera.view()
                * p.extend(1.0);
            Vec2::new(
                (clip.x / clip.w + 1.0) * 450.0,
                (1.0 - clip.y / clip.w) * 300.0,
            )
        };
        let point = res.camera.target;
        let at = project(&res, point);
        press(&mut world, &mut res, "shift+rmb:40,-25");
        let moved = project(&res, point) - at;
        assert!((moved - Vec2::new(40.0, -25.0)).length() < 0.05, "{moved}");
        press(&mut world, &mut res, "ctrl+wheel:2");
        assert!((res.camera.distance - 30.0 / 1.21).abs() < 1e-3);
        let spot = world.get::<&Spot>(scene.lights[0]).unwrap().angle_deg;
        assert_eq!(
            spot,
            crate::scene::SPOT_ANGLE_DEG,
            "ctrl + wheel left the spots"
        );
        let zoomed = res.camera;
        press(&mut world, &mut res, "wheel:1");
        assert_eq!(res.camera, zoomed, "the plain wheel left the camera");
        // A drag across the window height is the same turn in any window.
        let turn = |h: u32| {
            let (mut world, mut res, _) = tp();
            res.input.viewport = UVec2::new(h * 3 / 2, h);
            press(&mut world, &mut res, &format!("shift+lmb:{},0", h / 3));
            res.camera.theta_deg
        };
        assert!((turn(300) - turn(1200)).abs() < 1e-3);
    }

    #[test]
    fn the_camera_stops_at_its_limits_and_zero_restores_the_scene_camera() {
        let (mut world, mut res, _) = tp();
        let home = Camera {
            theta_deg: 10.0,
            distance: 12.0,
            target: Vec3::new(1.0, 2.0, 3.0),
            ..Camera::default()
        };
        res.camera = home;
        res.camera_home = home;
        hold(&mut world, &mut res, "plus", 100.0, 50);
        assert_eq!(res.camera.distance, res.camera.min_distance());
        let in_view = |c: &Camera| {
            let clip =
                c.projection(Projection::Perspective, 900, 600) * c.view() * c.target.extend(1.0);
            clip.w > 0.0 && (clip.z / clip.w).abs() < 1.0
        };
        assert!(
            in_view(&res.camera),
            "the target is in front of the near plane"
        );
        hold(&mut world, &mut res, "minus", 100.0, 50);
        assert_eq!(res.camera.distance, res.camera.max_distance());
        assert!(in_view(&res.camera), "the target is short of the far plane");
        hold(&mut world, &mut res, "up", 10.0, 7);
        assert_eq!(res.camera.phi_deg, crate::camera::MAX_PHI_DEG);
        // Short of the pole the view is still upright: no flip.
        let (_, up) = res.camera.axes();
        assert!(up.y > 0.0 && res.camera.view().is_finite());
        hold(&mut world, &mut res, "down", 100.0, 7);
        assert_eq!(res.camera.phi_deg, -crate::camera::MAX_PHI_DEG);
        press(&mut world, &mut res, "shift+rmb:100,100 0");
        assert_eq!(res.camera, home);
    }

    /// Asserts every value of the camera, the lights and the model that
    /// reaches a frame is finite, and the lights within the range a scene
    /// file may place them in.
    fn assert_finite_state(world: &World, res: &Resources, scene: &TpScene, what: &str) {
        let c = &res.camera;
        let view = c.view();
        let finite = [c.theta_deg, c.phi_deg, c.distance, c.ortho_half_height]
            .iter()
            .all(|v| v.is_finite());
        assert!(
            finite && c.target.is_finite() && c.eye().is_finite() && view.is_finite(),
            "{what}: the camera {c:?}"
        );
        assert!(
            c.projection(res.settings.projection, 900, 600).is_finite(),
            "{what}: the projection"
        );
        assert!(
            c.target.distance(res.camera_home.target) <= c.max_pan() * 1.0001,
            "{what}: the target panned to {}",
            c.target
        );
        for e in &scene.lights {
            let p = world.get::<&Light>(*e).unwrap().position;
            assert!(
                p.is_finite() && p.abs().max_element() <= MAX_COORDINATE,
                "{what}: a light at {p}"
            );
            assert!((view * p).is_finite(), "{what}: a light in camera space");
            if let Ok(spot) = world.get::<&Spot>(*e) {
                assert!(spot.direction.is_finite(), "{what}: a spot {spot:?}");
            }
        }
        let r = model_rotation(world, scene);
        assert!(
            r.is_finite() && (r.length() - 1.0).abs() < 1e-3,
            "{what}: {r}"
        );
    }

    #[test]
    fn every_held_key_and_drag_of_any_length_leaves_the_state_finite() {
        let (mut world, mut res, scene) = tp();
        press(&mut world, &mut res, "y");
        for key in crate::camera_control::CAMERA_KEYS {
            for (secs, steps) in [(1e15, 1), (1e9, 3), (f64::from(f32::MAX), 1)] {
                hold(&mut world, &mut res, key.key, secs, steps);
                assert_finite_state(&world, &res, &scene, &format!("{} {secs}", key.key));
            }
        }
        let huge = format!("{:e}", f32::MAX);
        let minus_huge = format!("-{huge}");
        let lengths = ["1e20", "-1e20", huge.as_str(), minus_huge.as_str()];
        for button in ["lmb", "mmb", "rmb", "shift+lmb", "shift+rmb"] {
            for d in lengths {
                for (dx, dy) in [(d, "0"), ("0", d), (d, d)] {
                    for at in ["", "@450,300", "@-1e30,1e30"] {
                        let drag = format!("{button}:{dx},{dy}{at}");
                        press(&mut world, &mut res, &drag);
                        assert_finite_state(&world, &res, &scene, &drag);
                    }
                }
            }
        }
        for wheel in ["wheel", "ctrl+wheel"] {
            for d in lengths {
                let turn = format!("{wheel}:{d}");
                press(&mut world, &mut res, &turn);
                assert_finite_state(&world, &res, &scene, &turn);
            }
        }
        // Lights that orbit stay in range wherever they were dragged.
        press(&mut world, &mut res, "space");
        for _ in 0..8 {
            update(&mut world, &mut res, 0.37);
            press(&mut world, &mut res, &format!("rmb:{huge},{huge}"));
            assert_finite_state(&world, &res, &scene, "an orbiting light dragged");
        }
        // And `0` brings everything back.
        press(&mut world, &mut res, "space 0");
        assert_eq!(res.camera, res.camera_home);
    }

    /// Everything a key can change: the modes, the camera, what the step
    /// asked of the application, and each entity's components.
    fn observe(world: &World, res: &Resources, asked: Requests) -> String {
        let mut out = format!("{:?} {:?} {asked:?}", res.settings, res.camera);
        let mut query = world.query::<(
            Option<&Transform>,
            Option<&Material>,
            Option<&Light>,
            Option<&Spot>,
            Option<&LightRig>,
            Option<&TextureSet>,
            Option<&Mesh>,
            Option<&Selected>,
            Option<&Hidden>,
            Option<&Terrain>,
            Option<&Spin>,
        )>();
        for components in query.iter() {
            out.push_str(&format!("\n{components:?}"));
        }
        out
    }

    #[test]
    fn the_key_table_drives_every_command() {
        // Each bound key, pressed on the TP's start, changes what it sees:
        // a key whose command were lost or sent elsewhere would not. `0`
        // restores the camera and the drags' turns, so it is pressed after
        // a camera key and a drag have moved them; `z` puts the slide and
        // the turns back at zero, so it is pressed after a second of both.
        for b in KEY_TABLE {
            let (mut world, mut res, _) = tp();
            match b.key {
                "0" => {
                    press(&mut world, &mut res, "left lmb:300,0");
                }
                "z" => {
                    press(&mut world, &mut res, "a space");
                    update(&mut world, &mut res, 1.0);
                }
                _ => {}
            }
            let before = observe(&world, &res, Requests::default());
            let asked = press(&mut world, &mut res, b.key);
            assert!(
                observe(&world, &res, asked) != before,
                "`{}` ({:?}) changed nothing",
                b.key,
                b.command
            );
        }
    }
}
