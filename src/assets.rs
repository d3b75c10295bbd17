//! Finding and loading the TP's assets: the meshes are generated, the
//! textures are read from the asset folder (through [`Files`]: the disk,
//! or a browser's files in memory). A texture that cannot be read is
//! replaced by a visible fallback and reported, never a panic.

use std::path::{Path, PathBuf};

use lueur_core::scene::TpCatalog;
use lueur_core::settings::{ColorTexture, ModelKind, NormalTexture};
use lueur_gl::Renderer;
use lueur_mesh::{CubeUv, MeshData, TextureData};

use crate::files::Files;

/// The asset folder of the source tree, used when none is given.
pub fn default_assets_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets")
}

/// The shader folder of the source tree, used when none is given.
pub fn default_shader_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders")
}

/// Mesh resolution of the TP's models (a bench knob).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshDetail {
    /// Segments around the sphere, torus, cylinder and cone.
    pub segments: u32,
    /// Subdivisions of each teapot patch.
    pub teapot: u32,
}

impl Default for MeshDetail {
    fn default() -> Self {
        Self {
            segments: 48,
            teapot: 10,
        }
    }
}

/// The mesh of a model at a given detail, in the TP's sizes (about two
/// units across, scaled ×5 by the scene).
pub fn model_mesh(kind: ModelKind, detail: MeshDetail) -> MeshData {
    let n = detail.segments.max(3);
    match kind {
        ModelKind::Cube => lueur_mesh::cube(CubeUv::Whole),
        ModelKind::Torus => lueur_mesh::torus(0.75, 0.35, n, (n / 2).max(3)),
        ModelKind::Sphere => lueur_mesh::sphere(1.0, n, (n / 2).max(2)),
        ModelKind::Teapot => lueur_mesh::teapot(detail.teapot),
        ModelKind::Cylinder => lueur_mesh::cylinder(0.6, 2.0, n, (n / 4).max(1)),
        ModelKind::Cone => lueur_mesh::cone(0.8, 2.0, n, (n / 4).max(1)),
    }
}

/// File of each colour texture (index 0, none, has no file).
pub fn color_texture_file(t: ColorTexture) -> Option<&'static str> {
    match t {
        ColorTexture::None => None,
        ColorTexture::Earth => Some("textures/earth-day.jpg"),
        ColorTexture::Checkerboard => Some("textures/checkerboard.png"),
        ColorTexture::Wall => Some("textures/wall.png"),
        ColorTexture::Metal => Some("textures/metal.png"),
        ColorTexture::Mosaic => Some("textures/mosaic.png"),
    }
}

/// File of each normal texture.
pub fn normal_texture_file(t: NormalTexture) -> Option<&'static str> {
    match t {
        NormalTexture::None => None,
        NormalTexture::Stone => Some("textures/stone-normal.png"),
        NormalTexture::Bubbles => Some("textures/bubbles-normal.png"),
        NormalTexture::Wall => Some("textures/wall-normal.png"),
        NormalTexture::Brick => Some("textures/brick-normal.png"),
        NormalTexture::Circuit => Some("textures/circuit-normal.png"),
    }
}

/// The heightmap's file.
pub const HEIGHTMAP_FILE: &str = "textures/heightmap.png";

/// Every file of the TP scene, relative to the asset folder: its colour
/// and normal textures and the heightmap (a browser fetches them first).
pub fn tp_files() -> Vec<&'static str> {
    let colors = ColorTexture::ALL
        .iter()
        .filter_map(|t| color_texture_file(*t));
    let normals = NormalTexture::ALL
        .iter()
        .filter_map(|t| normal_texture_file(*t));
    colors.chain(normals).chain([HEIGHTMAP_FILE]).collect()
}

/// Reads a texture, or returns the fallback and a message saying why.
pub fn load_or_fallback(
    files: &Files,
    dir: &Path,
    file: &str,
    messages: &mut Vec<String>,
) -> TextureData {
    match files.texture(&dir.join(file)) {
        Ok(t) => t,
        Err(e) => {
            let m = format!("{e}; showing the fallback texture");
            log::warn!("{m}");
            messages.push(m);
            lueur_mesh::fallback_texture()
        }
    }
}

/// Uploads every TP mesh and texture and returns their handles.
pub fn load_catalog(
    renderer: &mut Renderer,
    files: &Files,
    dir: &Path,
    detail: MeshDetail,
    messages: &mut Vec<String>,
) -> Result<TpCatalog, String> {
    let mut meshes = Vec::with_capacity(ModelKind::ALL.len());
    for kind in ModelKind::ALL {
        meshes.push(renderer.add_mesh(&model_mesh(*kind, detail))?);
    }
    let meshes: [lueur_core::Mesh; 6] = meshes
        .try_into()
        .map_err(|_| "the model list changed size".to_string())?;
    let cube_world_map = renderer.add_mesh(&lueur_mesh::cube(CubeUv::WorldMap))?;
    let mut colors = [None; 6];
    for t in ColorTexture::ALL {
        if let Some(file) = color_texture_file(*t) {
            let data = load_or_fallback(files, dir, file, messages);
            colors[t.index()] = Some(renderer.add_texture(&data)?);
        }
    }
    let mut normals = [None; 6];
    for t in NormalTexture::ALL {
        if let Some(file) = normal_texture_file(*t) {
            normals[t.index()] =
                Some(renderer.add_texture(&load_or_fallback(files, dir, file, messages))?);
        }
    }
    let heightmap =
        Some(renderer.add_heightmap(&load_or_fallback(files, dir, HEIGHTMAP_FILE, messages))?);
    Ok(TpCatalog {
        meshes,
        cube_world_map,
        colors,
        normals,
        heightmap,
    })
}
