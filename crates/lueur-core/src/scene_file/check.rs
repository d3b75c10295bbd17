//! What a scene description must respect beyond its syntax: finite values,
//! coordinates a float can transform, ranges, names that exist, and the
//! limits of the `LightSource` block and of the engine. Every message names the entry at fault
//! (`objects[3]: unknown material …`).

use super::desc::{GridDesc, LightDesc, MaterialDesc, MeshDesc, ObjectDesc, SceneDesc, TargetDesc};
use crate::gpu::MAX_LIGHTS;
use crate::systems::split_command;

/// Most entities a scene may ask for (objects plus grid cells).
pub const MAX_ENTITIES: usize = 100_000;

/// Largest segment count of a procedural mesh in a scene.
pub const MAX_SEGMENTS: u32 = 1024;

/// Largest subdivision count of a teapot in a scene.
const MAX_TEAPOT_SUBDIVISIONS: u32 = 64;

/// Most terrain patches per side.
const MAX_TERRAIN_PATCHES: u32 = 64;

/// Largest coordinate, scale or distance a scene may give: a float holds
/// 3.4·10³⁸, and the view and model matrices multiply and add a few of
/// these, which must stay finite.
pub const MAX_COORDINATE: f32 = 1e30;

/// Largest half size and height scale of a terrain: its shaders take
/// lengths of patch edges, whose squares must stay finite.
pub const MAX_TERRAIN_SIZE: f32 = 1e15;

fn finite(values: &[f32]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// An error naming `at` and the first of `values` beyond `±limit`.
fn within(values: &[f32], limit: f32, at: &str) -> Result<(), String> {
    match values.iter().find(|v| v.abs() > limit) {
        Some(v) => Err(format!(
            "{at}: {v:e} is beyond ±{limit:e}, the largest value lueur draws"
        )),
        None => Ok(()),
    }
}

/// Checks every part of `scene`; the first fault found is the error.
pub(super) fn check_scene(scene: &SceneDesc) -> Result<(), String> {
    check_lights(&scene.lights)?;
    for (name, m) in &scene.materials {
        check_material(m).map_err(|e| format!("materials[\"{name}\"]: {e}"))?;
    }
    for (i, o) in scene.objects.iter().enumerate() {
        check_object(scene, o, &format!("objects[{i}]"))?;
        check_name(scene, i)?;
    }
    for (i, g) in scene.grids.iter().enumerate() {
        check_grid(g, &format!("grids[{i}]"))?;
    }
    if scene.entity_count() > MAX_ENTITIES {
        return Err(format!(
            "{} objects: at most {MAX_ENTITIES} are supported",
            scene.entity_count()
        ));
    }
    if let Some(t) = &scene.terrain {
        if !t.half_size.is_finite() || !t.height_scale.is_finite() || t.half_size <= 0.0 {
            return Err("terrain: half_size must be > 0 and values finite".into());
        }
        within(&[t.half_size, t.height_scale], MAX_TERRAIN_SIZE, "terrain")?;
        if !(1..=MAX_TERRAIN_PATCHES).contains(&t.patches) {
            return Err(format!(
                "terrain: patches must be in [1, {MAX_TERRAIN_PATCHES}]"
            ));
        }
    }
    let c = &scene.camera;
    let v = [
        c.theta_deg,
        c.phi_deg,
        c.distance,
        c.fovy_deg,
        c.near,
        c.far,
    ];
    if !finite(&v) || !finite(&scene.camera_target()) || c.near <= 0.0 || c.far <= c.near {
        return Err("camera: values must be finite, with 0 < near < far".into());
    }
    within(&scene.camera_target(), MAX_COORDINATE, "camera.target")?;
    within(&[c.distance, c.far], MAX_COORDINATE, "camera")?;
    if let TargetDesc::Object(name) = &c.target {
        let named = || scene.objects.iter().filter_map(|o| o.name.as_deref());
        if !named().any(|n| n == name) {
            let known: Vec<&str> = named().collect();
            return Err(format!(
                "camera.target: no object is named `{name}` (named objects: {})",
                if known.is_empty() {
                    "none".to_string()
                } else {
                    known.join(", ")
                }
            ));
        }
    }
    if !finite(&scene.light_model.ambient) {
        return Err("light_model: ambient must be finite".into());
    }
    if let Some(k) = &scene.split {
        split_command(k)?;
    }
    Ok(())
}

fn check_lights(lights: &[LightDesc]) -> Result<(), String> {
    if lights.len() > MAX_LIGHTS {
        return Err(format!(
            "{} lights: at most {MAX_LIGHTS} are supported",
            lights.len()
        ));
    }
    let spots = lights.iter().filter(|l| l.spot.is_some()).count();
    if spots != 0 && spots != lights.len() {
        return Err("some lights have a spot and others do not: the LightSource block turns every light into a spot when spots are on, so give every light a spot (angle_deg: 90 lights a half-space) or none".into());
    }
    for (i, l) in lights.iter().enumerate() {
        let v = [l.position, l.ambient, l.diffuse, l.specular, l.attenuation];
        if !finite(v.as_flattened()) || !l.orbit_rad_per_sec.is_finite() {
            return Err(format!("lights[{i}]: every value must be a finite number"));
        }
        within(
            &l.position,
            MAX_COORDINATE,
            &format!("lights[{i}].position"),
        )?;
        if l.attenuation.iter().any(|&a| a < 0.0) {
            return Err(format!("lights[{i}]: attenuation coefficients must be ≥ 0"));
        }
        if let Some(s) = &l.spot {
            if !finite(&s.direction) || !s.exponent.is_finite() || !s.angle_deg.is_finite() {
                return Err(format!(
                    "lights[{i}].spot: every value must be a finite number"
                ));
            }
            if !(0.0..=90.0).contains(&s.angle_deg) || s.exponent < 0.0 {
                return Err(format!(
                    "lights[{i}].spot: angle_deg must be in [0, 90] and exponent ≥ 0"
                ));
            }
        }
    }
    let mut shared = lights.iter().filter_map(|l| l.spot.as_ref());
    if let Some(first) = shared.next() {
        if shared.any(|s| s.exponent != first.exponent || s.angle_deg != first.angle_deg) {
            return Err("spots differ in exponent or angle: the LightSource block has one spotExponent and one spotAngleOuverture for every light".into());
        }
    }
    Ok(())
}

fn check_material(m: &MaterialDesc) -> Result<(), String> {
    let v = [m.emission, m.ambient, m.diffuse, m.specular];
    if !finite(v.as_flattened()) || !m.shininess.is_finite() || m.shininess < 0.0 {
        return Err("values must be finite and shininess ≥ 0".into());
    }
    Ok(())
}

/// `at` names the object in the messages.
fn check_object(scene: &SceneDesc, o: &ObjectDesc, at: &str) -> Result<(), String> {
    check_mesh(&o.mesh).map_err(|e| format!("{at}.mesh: {e}"))?;
    if let Some(m) = &o.material {
        if !scene.materials.contains_key(m) {
            let known: Vec<&str> = scene.materials.keys().map(String::as_str).collect();
            return Err(format!(
                "{at}: unknown material `{m}` (known: {})",
                if known.is_empty() {
                    "none".to_string()
                } else {
                    known.join(", ")
                }
            ));
        }
    }
    let v = [o.position, o.rotation_deg, o.scale.axes()];
    if !finite(v.as_flattened()) || o.spin_rad_per_sec.is_some_and(|s| !s.is_finite()) {
        return Err(format!("{at}: every value must be a finite number"));
    }
    within(&o.position, MAX_COORDINATE, &format!("{at}.position"))?;
    within(&o.scale.axes(), MAX_COORDINATE, &format!("{at}.scale"))?;
    if let Some(t) = &o.textures {
        if !t.slide_per_sec.is_finite() {
            return Err(format!("{at}.textures: slide_per_sec must be finite"));
        }
    }
    Ok(())
}

/// Object `i`'s name, if it has one, is not empty and no earlier object's.
fn check_name(scene: &SceneDesc, i: usize) -> Result<(), String> {
    let Some(name) = scene.objects[i].name.as_deref() else {
        return Ok(());
    };
    if name.is_empty() {
        return Err(format!("objects[{i}]: the name is empty"));
    }
    match scene.objects[..i]
        .iter()
        .position(|o| o.name.as_deref() == Some(name))
    {
        Some(j) => Err(format!(
            "objects[{i}]: the name `{name}` is already objects[{j}]'s"
        )),
        None => Ok(()),
    }
}

/// `at` names the grid in the messages.
fn check_grid(g: &GridDesc, at: &str) -> Result<(), String> {
    if g.meshes.is_empty() {
        return Err(format!("{at}: meshes is empty"));
    }
    for (k, m) in g.meshes.iter().enumerate() {
        check_mesh(m).map_err(|e| format!("{at}.meshes[{k}]: {e}"))?;
    }
    if !g.spacing.is_finite() || !finite(&g.center) || !finite(&g.scale.axes()) {
        return Err(format!("{at}: every value must be a finite number"));
    }
    within(&g.center, MAX_COORDINATE, &format!("{at}.center"))?;
    within(&g.scale.axes(), MAX_COORDINATE, &format!("{at}.scale"))?;
    // The farthest cell is count × spacing from the centre.
    let reach = g.count.iter().map(|&c| c as f32 * g.spacing.abs());
    within(
        &reach.collect::<Vec<_>>(),
        MAX_COORDINATE,
        &format!("{at}.spacing × count"),
    )?;
    Ok(())
}

fn check_mesh(m: &MeshDesc) -> Result<(), String> {
    let segs = |n: u32| n <= MAX_SEGMENTS;
    let len = |v: f32| v.is_finite() && v >= 0.0;
    let ok = match m {
        MeshDesc::Cube { .. } => true,
        MeshDesc::Sphere {
            radius,
            slices,
            stacks,
        } => len(*radius) && segs(*slices) && segs(*stacks),
        MeshDesc::Torus {
            major_radius,
            minor_radius,
            major_segments,
            minor_segments,
        } => {
            len(*major_radius)
                && len(*minor_radius)
                && segs(*major_segments)
                && segs(*minor_segments)
        }
        MeshDesc::Cylinder {
            radius,
            height,
            slices,
            stacks,
        }
        | MeshDesc::Cone {
            radius,
            height,
            slices,
            stacks,
        } => len(*radius) && len(*height) && segs(*slices) && segs(*stacks),
        MeshDesc::Teapot { subdivisions } => *subdivisions <= MAX_TEAPOT_SUBDIVISIONS,
        MeshDesc::Plane {
            half_size,
            divisions,
        } => len(*half_size) && segs(*divisions),
        MeshDesc::Obj { path, fit } => {
            !path.is_empty() && fit.is_none_or(|f| f.is_finite() && f > 0.0)
        }
    };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "parameters out of range (lengths finite and ≥ 0, segments ≤ {MAX_SEGMENTS}, teapot subdivisions ≤ {MAX_TEAPOT_SUBDIVISIONS}, a path): {m:?}"
        ))
    }
}
