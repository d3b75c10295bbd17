//! From a scene description to entities: meshes are generated or read
//! (OBJ), textures read, each once however many objects share it; every
//! file is looked for beside the scene file, then in the asset folder,
//! through [`Files`] (the disk, or a browser's files in memory). An OBJ's
//! MTL textures become its texture set. A file that cannot be read is
//! reported once and replaced (a fallback texture, a default material) or
//! skipped (a broken OBJ), never a panic.

use std::collections::HashMap;
use std::path::PathBuf;

use glam::{EulerRot, Quat, Vec3, Vec4};
use hecs::{Entity, World};
use lueur_core::scene_file::{CubeUvDesc, MeshDesc, SceneDesc, TexturesDesc};
use lueur_core::systems::Resources;
use lueur_core::{
    Camera, Light, LightRig, Material, Mesh, Selected, Spin, Spot, Terrain, TextureId, TextureSet,
    TextureSlot, Transform,
};
use lueur_gl::Renderer;
use lueur_mesh::{CubeUv, MeshData, ObjMaterial, WrittenPath};
use web_time::Instant;

use crate::files::Files;

/// The entities of a loaded scene that the viewer drives.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneEntities {
    /// The lights, in order.
    pub lights: Vec<Entity>,
    /// The terrain, if any.
    pub terrain: Option<Entity>,
    /// Why each model the scene names and could not be drawn was left
    /// out, one line each (also among the loading messages).
    pub left_out: Vec<String>,
}

/// Triangles above which loading a model prints its progress.
const BIG_MODEL_TRIANGLES: usize = 1_000_000;

struct Loader<'a> {
    renderer: &'a mut Renderer,
    files: &'a Files,
    dirs: Vec<PathBuf>,
    messages: &'a mut Vec<String>,
    left_out: Vec<String>,
    meshes: HashMap<String, Vec<(Mesh, Option<ObjMaterial>)>>,
    textures: HashMap<PathBuf, TextureId>,
}

fn rgb(c: [f32; 3]) -> Vec4 {
    Vec4::new(c[0], c[1], c[2], 1.0)
}

fn material_of(m: &lueur_core::scene_file::MaterialDesc) -> Material {
    Material {
        emission: rgb(m.emission),
        ambient: rgb(m.ambient),
        diffuse: rgb(m.diffuse),
        specular: rgb(m.specular),
        shininess: m.shininess,
    }
}

fn obj_material(m: &ObjMaterial) -> Material {
    Material {
        emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
        ambient: rgb(m.ambient),
        diffuse: rgb(m.diffuse),
        specular: rgb(m.specular),
        shininess: m.shininess,
    }
}

/// A saturated colour of hue `h` in [0, 1) (for grid cells).
fn hue(h: f32) -> [f32; 3] {
    let k = |n: f32| {
        let k = (n + h * 6.0) % 6.0;
        1.0 - k.min(4.0 - k).clamp(0.0, 1.0)
    };
    [k(5.0), k(3.0), k(1.0)]
}

impl Loader<'_> {
    /// Where `file`, as the scene wrote it on any system, is: relative, in
    /// each folder; absolute, where it is, or by its file name in each
    /// folder (a path from another machine).
    fn find(&self, file: &str) -> Result<PathBuf, String> {
        let tried = WrittenPath::parse(file).candidates(&self.dirs);
        // The first that exists, whatever it is: the reader then says why a
        // folder or a device is not a texture.
        tried
            .iter()
            .find(|t| self.files.exists(t))
            .cloned()
            .ok_or_else(|| {
                if tried.is_empty() {
                    return format!("{file}: names no file");
                }
                let places: Vec<String> = tried.iter().map(|t| t.display().to_string()).collect();
                format!("{file}: not found (looked for {})", places.join(", "))
            })
    }

    fn texture(&mut self, file: &str, heightmap: bool) -> Result<TextureId, String> {
        match self.find(file) {
            Ok(path) => self.texture_at(path, heightmap),
            Err(e) => {
                self.messages
                    .push(format!("{e}; showing the fallback texture"));
                self.renderer.add_texture(&lueur_mesh::fallback_texture())
            }
        }
    }

    /// The texture of the file at `path`, read once however many objects use it.
    fn texture_at(&mut self, path: PathBuf, heightmap: bool) -> Result<TextureId, String> {
        if let Some(id) = self.textures.get(&path) {
            return Ok(*id);
        }
        let data = match self.files.texture(&path) {
            Ok(d) => d,
            Err(e) => {
                self.messages
                    .push(format!("{e}; showing the fallback texture"));
                lueur_mesh::fallback_texture()
            }
        };
        let id = if heightmap {
            self.renderer.add_heightmap(&data)?
        } else {
            self.renderer.add_texture(&data)?
        };
        self.textures.insert(path, id);
        Ok(id)
    }

    fn texture_set(&mut self, t: &TexturesDesc) -> Result<TextureSet, String> {
        let mut slot = |file: &Option<String>| -> Result<Option<TextureSlot>, String> {
            file.as_deref()
                .map(|f| {
                    self.texture(f, false)
                        .map(|id| TextureSlot { id, number: 1 })
                })
                .transpose()
        };
        Ok(TextureSet {
            color: slot(&t.color)?,
            normal: slot(&t.normal)?,
            night: slot(&t.night)?,
            discard_dark: t.discard_dark,
            slide_per_sec: t.slide_per_sec,
            slide_offset: 0.0,
        })
    }

    /// The textures an OBJ part's MTL names (`map_Kd`, and `map_Bump`,
    /// `bump` or `norm` as its normal map), under those the scene gives
    /// the object: a texture the scene names wins. A model's own texture
    /// is never punched through where it is dark: that rule is the TP's,
    /// for its Earth.
    fn with_mtl_textures(
        &mut self,
        scene: Option<TextureSet>,
        material: Option<&ObjMaterial>,
    ) -> Result<Option<TextureSet>, String> {
        let Some(m) = material else {
            return Ok(scene);
        };
        let mut slot = |file: &Option<PathBuf>| -> Result<Option<TextureSlot>, String> {
            file.clone()
                .map(|p| {
                    self.texture_at(p, false)
                        .map(|id| TextureSlot { id, number: 1 })
                })
                .transpose()
        };
        let (color, normal) = (slot(&m.diffuse_texture)?, slot(&m.normal_texture)?);
        if color.is_none() && normal.is_none() {
            return Ok(scene);
        }
        Ok(Some(match scene {
            Some(s) => TextureSet {
                color: s.color.or(color),
                normal: s.normal.or(normal),
                ..s
            },
            None => TextureSet {
                color,
                normal,
                discard_dark: false,
                ..TextureSet::default()
            },
        }))
    }

    fn mesh(&mut self, desc: &MeshDesc) -> Result<Vec<(Mesh, Option<ObjMaterial>)>, String> {
        let key = format!("{desc:?}");
        if let Some(m) = self.meshes.get(&key) {
            return Ok(m.clone());
        }
        let parts: Vec<(MeshData, Option<ObjMaterial>)> = match desc {
            MeshDesc::Cube { uv } => vec![(
                lueur_mesh::cube(match uv {
                    CubeUvDesc::Whole => CubeUv::Whole,
                    CubeUvDesc::WorldMap => CubeUv::WorldMap,
                }),
                None,
            )],
            MeshDesc::Sphere {
                radius,
                slices,
                stacks,
            } => vec![(lueur_mesh::sphere(*radius, *slices, *stacks), None)],
            MeshDesc::Torus {
                major_radius,
                minor_radius,
                major_segments,
                minor_segments,
            } => vec![(
                lueur_mesh::torus(
                    *major_radius,
                    *minor_radius,
                    *major_segments,
                    *minor_segments,
                ),
                None,
            )],
            MeshDesc::Cylinder {
                radius,
                height,
                slices,
                stacks,
            } => vec![(
                lueur_mesh::cylinder(*radius, *height, *slices, *stacks),
                None,
            )],
            MeshDesc::Cone {
                radius,
                height,
                slices,
                stacks,
            } => vec![(lueur_mesh::cone(*radius, *height, *slices, *stacks), None)],
            MeshDesc::Teapot { subdivisions } => vec![(lueur_mesh::teapot(*subdivisions), None)],
            MeshDesc::Plane {
                half_size,
                divisions,
            } => vec![(lueur_mesh::plane(*half_size, *divisions), None)],
            MeshDesc::Obj { path, fit } => self.obj(path, *fit)?,
        };
        let mut out = Vec::with_capacity(parts.len());
        for (data, material) in parts {
            out.push((self.renderer.add_mesh(&data)?, material));
        }
        self.meshes.insert(key, out.clone());
        Ok(out)
    }

    fn obj(
        &mut self,
        file: &str,
        fit: Option<f32>,
    ) -> Result<Vec<(MeshData, Option<ObjMaterial>)>, String> {
        let path = match self.find(file) {
            Ok(p) => p,
            Err(e) => return Ok(self.leave_out(e)),
        };
        let size_mb = self.files.len(&path).map_or(0.0, |n| n as f64 / 1e6);
        let start = Instant::now();
        // Said as it starts, since it may take a while; the time it took is
        // one of the messages.
        if size_mb > 20.0 {
            eprintln!("viewer: loading {} ({size_mb:.0} MB)…", path.display());
        }
        let model = match self.files.obj(&path) {
            Ok(m) => m,
            Err(e) => return Ok(self.leave_out(e.to_string())),
        };
        self.messages.extend(model.warnings.iter().cloned());
        let triangles: usize = model.meshes.iter().map(|m| m.data.triangle_count()).sum();
        if triangles >= BIG_MODEL_TRIANGLES || size_mb > 20.0 {
            self.messages.push(format!(
                "loaded {}: {triangles} triangles in {:.1} s",
                path.display(),
                start.elapsed().as_secs_f64()
            ));
        }
        let mut parts: Vec<(MeshData, Option<ObjMaterial>)> = model
            .meshes
            .into_iter()
            .map(|m| (m.data, m.material))
            .collect();
        if let Some(radius) = fit {
            fit_meshes(&mut parts, radius);
        }
        Ok(parts)
    }

    /// Says why a model is left out, and leaves it out.
    fn leave_out(&mut self, why: String) -> Vec<(MeshData, Option<ObjMaterial>)> {
        self.messages.push(format!("{why}; the object is left out"));
        self.left_out.push(why);
        Vec::new()
    }
}

/// Centres the parts together and scales them so the half diagonal of
/// their bounding box is `radius`. Every step halves before it subtracts
/// and scales a length by its largest component before squaring it, so
/// coordinates up to the largest float fit without overflow.
fn fit_meshes(parts: &mut [(MeshData, Option<ObjMaterial>)], radius: f32) {
    let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
    for (m, _) in parts.iter() {
        let (a, b) = m.bounds();
        lo = lo.min(Vec3::from(a));
        hi = hi.max(Vec3::from(b));
    }
    let half_extent = hi * 0.5 - lo * 0.5;
    let half = lueur_shading::length_scaled(half_extent);
    let k = radius / half;
    if !half.is_finite() || half <= 0.0 || !k.is_finite() {
        return;
    }
    let centre = lo * 0.5 + hi * 0.5;
    for (m, _) in parts.iter_mut() {
        for p in &mut m.positions {
            // Half the offset, scaled, then doubled: the offset itself may
            // be twice the largest float.
            let half_offset = Vec3::from(*p) * 0.5 - centre * 0.5;
            *p = (half_offset * k * 2.0).to_array();
        }
    }
}

fn transform(position: [f32; 3], rotation_deg: [f32; 3], scale: [f32; 3]) -> Transform {
    let [x, y, z] = rotation_deg.map(f32::to_radians);
    Transform {
        translation: Vec3::from(position),
        rotation: Quat::from_euler(EulerRot::XYZ, x, y, z),
        scale: Vec3::from(scale),
    }
}

/// Spawns `desc` into `world`, sets the camera and the modes, and uploads
/// what it needs. Files are looked for in `dirs`, in order, in `files`.
pub fn load_scene(
    world: &mut World,
    res: &mut Resources,
    renderer: &mut Renderer,
    desc: &SceneDesc,
    files: &Files,
    dirs: Vec<PathBuf>,
    messages: &mut Vec<String>,
) -> Result<SceneEntities, String> {
    let mut l = Loader {
        renderer,
        files,
        dirs,
        messages,
        left_out: Vec::new(),
        meshes: HashMap::new(),
        textures: HashMap::new(),
    };
    let c = &desc.camera;
    res.camera = Camera {
        theta_deg: c.theta_deg,
        phi_deg: c.phi_deg,
        distance: c.distance,
        target: Vec3::from(desc.camera_target()),
        fovy_deg: c.fovy_deg,
        near: c.near,
        far: c.far,
        ..Camera::default()
    };
    res.camera_home = res.camera;
    res.light_model.ambient = rgb(desc.light_model.ambient);
    res.light_model.two_side = desc.light_model.two_side;
    desc.modes.apply(&mut res.settings);

    let mut entities = SceneEntities::default();
    for light in &desc.lights {
        let home = Vec3::from(light.position);
        let spot_dir = light
            .spot
            .as_ref()
            .map_or(Vec3::NEG_Z, |s| Vec3::from(s.direction));
        let [kc, kl, kq] = light.attenuation;
        let components = (
            Light {
                ambient: rgb(light.ambient),
                diffuse: rgb(light.diffuse),
                specular: rgb(light.specular),
                position: home.extend(1.0),
                constant_attenuation: kc,
                linear_attenuation: kl,
                quadratic_attenuation: kq,
            },
            LightRig {
                home,
                home_spot_direction: spot_dir,
                initial: home,
                initial_spot_direction: spot_dir,
                orbit_rad: 0.0,
                orbit_rad_per_sec: light.orbit_rad_per_sec,
            },
        );
        let e = world.spawn(components);
        if let Some(s) = &light.spot {
            let _ = world.insert_one(
                e,
                Spot {
                    direction: spot_dir,
                    exponent: s.exponent,
                    angle_deg: s.angle_deg,
                },
            );
        }
        entities.lights.push(e);
    }

    let materials: HashMap<&str, Material> = desc
        .materials
        .iter()
        .map(|(k, v)| (k.as_str(), material_of(v)))
        .collect();
    for o in &desc.objects {
        let named = o
            .material
            .as_deref()
            .and_then(|m| materials.get(m))
            .copied();
        let scene_textures = o.textures.as_ref().map(|t| l.texture_set(t)).transpose()?;
        for (mesh, obj_mat) in l.mesh(&o.mesh)? {
            let material = named
                .or(obj_mat.as_ref().map(obj_material))
                .unwrap_or_default();
            let textures = l.with_mtl_textures(scene_textures, obj_mat.as_ref())?;
            let t = transform(o.position, o.rotation_deg, o.scale.axes());
            let e = world.spawn((mesh, t, material));
            if let Some(ts) = textures {
                let _ = world.insert_one(e, ts);
            }
            // An object that spins is the one the object keys act on.
            if let Some(speed) = o.spin_rad_per_sec {
                let spin = Spin {
                    rest: t.rotation,
                    angle_rad: 0.0,
                    rad_per_sec: speed,
                };
                let _ = world.insert(e, (spin, Selected::default()));
            }
        }
    }

    for g in &desc.grids {
        let mut meshes = Vec::with_capacity(g.meshes.len());
        for m in &g.meshes {
            meshes.push(l.mesh(m)?.first().map(|(m, _)| *m));
        }
        let [nx, ny, nz] = g.count;
        let total = (nx * ny * nz).max(1);
        let extent = Vec3::new(nx as f32 - 1.0, ny as f32 - 1.0, nz as f32 - 1.0) * g.spacing * 0.5;
        let mut cells = Vec::with_capacity(total as usize);
        let mut i = 0u32;
        for z in 0..nz {
            for y in 0..ny {
                for x in 0..nx {
                    let Some(mesh) = meshes[i as usize % meshes.len()] else {
                        i += 1;
                        continue;
                    };
                    let p = Vec3::new(x as f32, y as f32, z as f32) * g.spacing - extent
                        + Vec3::from(g.center);
                    let c = hue(i as f32 / total as f32);
                    let material = Material {
                        diffuse: Vec4::new(c[0], c[1], c[2], 1.0),
                        ambient: Vec4::new(c[0], c[1], c[2], 1.0) * 0.3,
                        shininess: 20.0 + (i % 7) as f32 * 15.0,
                        ..Material::default()
                    };
                    let angle = (i as f32 * 0.618_034).fract() * std::f32::consts::TAU;
                    let t = Transform {
                        translation: p,
                        rotation: Quat::from_rotation_y(angle),
                        scale: Vec3::from(g.scale.axes()),
                    };
                    cells.push((mesh, t, material));
                    i += 1;
                }
            }
        }
        world.spawn_batch(cells);
    }

    if let Some(t) = &desc.terrain {
        let heightmap = l.texture(&t.heightmap, true)?;
        let color = t
            .color
            .as_deref()
            .map(|f| l.texture(f, false))
            .transpose()?;
        let e = world.spawn((
            Terrain {
                half_size: t.half_size,
                patches: t.patches,
                height_scale: t.height_scale,
                heightmap,
                distance_lod: t.distance_lod,
            },
            Transform::default(),
            Material::default(),
            TextureSet {
                color: color.map(|id| TextureSlot { id, number: 1 }),
                ..TextureSet::default()
            },
        ));
        entities.terrain = Some(e);
    }
    entities.left_out = l.left_out;
    Ok(entities)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hues_are_saturated_colours() {
        assert_eq!(hue(0.0), [1.0, 0.0, 0.0]);
        let g = hue(1.0 / 3.0);
        assert!(g[1] > 0.99 && g[0] < 0.01 && g[2] < 0.01, "{g:?}");
        for i in 0..100 {
            let c = hue(i as f32 / 100.0);
            assert!(c.iter().all(|v| (0.0..=1.0).contains(v)));
            assert!(c.iter().cloned().fold(0.0, f32::max) > 0.99);
        }
    }
}
