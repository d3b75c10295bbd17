//! What the application starts with: the TP's scene, built from the
//! assets' catalog, or a scene file's or an OBJ model's entities, spawned
//! into the world with their meshes and textures on the renderer.

use std::path::Path;

use hecs::World;
use lueur_core::scene::spawn_tp_scene;
use lueur_core::scene_file::{
    MAX_SCENE_FILE_BYTES, MeshDesc, ObjectDesc, ScaleDesc, SceneDesc, parse_scene,
};
use lueur_core::systems::Resources;
use lueur_gl::Renderer;

use super::{AppError, AppOptions, SceneSource};
use crate::assets::load_catalog;
use crate::scene_load::{SceneEntities, load_scene};

/// Radius the `--obj` model is fitted to (the TP's model is about this big).
const OBJ_FIT_RADIUS: f32 = 7.0;

/// The scene of `--obj`: the model under the TP's three lights (a
/// scene's default). Its object names the file relative to the file's
/// own folder, the folder a scene's files are looked for in first, so a
/// path is found where it was given (`obj/model.obj`, `../x/model.obj`).
fn obj_scene(path: &Path) -> SceneDesc {
    let file = path.file_name().unwrap_or(path.as_os_str());
    SceneDesc {
        objects: vec![ObjectDesc {
            name: None,
            // Named from its own folder, the scene's: the folder is not
            // named twice (`assets/models/assets/models/x.obj`).
            mesh: MeshDesc::Obj {
                path: Path::new(file).display().to_string(),
                fit: Some(OBJ_FIT_RADIUS),
            },
            material: None,
            position: [0.0; 3],
            rotation_deg: [0.0; 3],
            scale: ScaleDesc::Uniform(1.0),
            textures: None,
            spin_rad_per_sec: Some(lueur_core::scene::MODEL_SPIN_RAD_PER_SEC),
        }],
        ..SceneDesc::default()
    }
}

/// The first [`Selected`](lueur_core::Selected) entity spawned: the TP's
/// model, or a scene's first object that spins.
pub(super) fn first_selected(world: &World) -> Option<hecs::Entity> {
    world
        .query::<(hecs::Entity, &lueur_core::Selected)>()
        .iter()
        .map(|(e, _)| e)
        .min_by_key(|e| e.id())
}

/// What the world was loaded with.
pub(super) struct Loaded {
    /// The entities the viewer drives.
    pub entities: SceneEntities,
    /// The scene file's `split` key, if any.
    pub split: Option<String>,
    /// A scene file or a model was loaded (not the TP's scene).
    pub scene_file: bool,
}

/// Spawns what `options` names into `world`: the TP's scene, or a scene
/// file's or a model's objects, their meshes and textures added to
/// `renderer`; loading messages go to `messages`.
pub(super) fn load_world(
    options: &AppOptions,
    renderer: &mut Renderer,
    world: &mut World,
    res: &mut Resources,
    messages: &mut Vec<String>,
) -> Result<Loaded, AppError> {
    let mut split = None;
    let entities = match &options.scene {
        None => {
            options.activity.set(format!(
                "loading the TP's models and textures from {}",
                options.assets_dir.display()
            ));
            let catalog = load_catalog(
                renderer,
                &options.files,
                &options.assets_dir,
                options.detail,
                messages,
            )
            .map_err(AppError::Gl)?;
            let tp = spawn_tp_scene(world, &catalog);
            res.catalog = Some(catalog);
            SceneEntities {
                lights: tp.lights.to_vec(),
                terrain: tp.terrain,
                left_out: Vec::new(),
            }
        }
        Some(source) => {
            let (SceneSource::File(named) | SceneSource::Obj(named)) = source;
            options.activity.set(format!("loading {}", named.display()));
            let (desc, path) = match source {
                SceneSource::File(path) => {
                    let text = options
                        .files
                        .read_text(path, MAX_SCENE_FILE_BYTES)
                        .map_err(|e| AppError::Scene(e.to_string()))?;
                    let desc = parse_scene(&text, &path.display().to_string())
                        .map_err(|e| AppError::Scene(e.to_string()))?;
                    (desc, path)
                }
                SceneSource::Obj(path) => (obj_scene(path), path),
            };
            let scene_dir = path
                .parent()
                .map(std::path::Path::to_path_buf)
                .unwrap_or_default();
            // A scene's files are its own first, then the assets'; a
            // model named by itself is only where it was named.
            let dirs = match source {
                SceneSource::File(_) => vec![scene_dir, options.assets_dir.clone()],
                SceneSource::Obj(_) => vec![scene_dir],
            };
            split = desc.split.clone();
            let entities = load_scene(world, res, renderer, &desc, &options.files, dirs, messages)
                .map_err(|e| AppError::Scene(format!("{}: {e}", path.display())))?;
            // The model was all that was asked for: without it there
            // is nothing to show, and saying why is the answer.
            if let (SceneSource::Obj(_), None) = (source, first_selected(world)) {
                let why = match entities.left_out.is_empty() {
                    true => format!("{}: nothing to draw", path.display()),
                    false => entities.left_out.join("; "),
                };
                return Err(AppError::Scene(why));
            }
            entities
        }
    };
    Ok(Loaded {
        entities,
        split,
        scene_file: options.scene.is_some(),
    })
}
