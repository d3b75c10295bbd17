//! Wavefront OBJ loading (with its MTL materials) into [`MeshData`], one mesh
//! per object and material, through `tobj` (triangulated, single index).
//!
//! Anything in the file can be wrong, so nothing here panics: the OBJ is
//! scanned first for the face indices `tobj` would trip over, and `tobj`'s
//! output is checked again before a mesh is built. A broken OBJ is an error
//! naming the file; a missing or broken MTL is only a warning, and texture
//! files are resolved here but read (and reported) by whoever uses them.
//! Depends on `tobj` and the file system, never on GL.

use std::cell::RefCell;
use std::collections::BTreeSet;
use std::io::Cursor;
use std::path::{Path, PathBuf};

use glam::Vec3;

use crate::file::{FileError, read_file};
use crate::text;
use crate::{MeshData, MeshError, WrittenPath};

/// What a default material looks like: OpenGL's glMaterial defaults, used
/// for any colour the MTL leaves out.
const DEFAULT_AMBIENT: [f32; 3] = [0.2; 3];
const DEFAULT_DIFFUSE: [f32; 3] = [0.8; 3];
const DEFAULT_SPECULAR: [f32; 3] = [0.0; 3];
const DEFAULT_SHININESS: f32 = 0.0;

/// The name given to in-memory data in error messages.
const MEMORY: &str = "<memory>";

/// Every mesh of an OBJ file, with what was wrong but not fatal.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedModel {
    /// One entry per object (or group) and material, in file order.
    pub meshes: Vec<LoadedMesh>,
    /// Problems that did not stop the load (missing MTL, missing texture,
    /// ignored faces), each naming the file or line concerned.
    pub warnings: Vec<String>,
}

/// One object (or one material's part of it) of an OBJ file.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedMesh {
    /// The `o` or `g` name, `unnamed_object` when there is none.
    pub name: String,
    /// Validated geometry with normals (computed when the file has none)
    /// and tangents.
    pub data: MeshData,
    /// Its material, when the MTL loaded and defines the `usemtl` name.
    pub material: Option<ObjMaterial>,
}

/// The parts of an MTL material lueur uses. Colours the MTL omits take
/// OpenGL's glMaterial defaults (ambient 0.2, diffuse 0.8, specular 0,
/// shininess 0).
#[derive(Debug, Clone, PartialEq)]
pub struct ObjMaterial {
    /// `newmtl` name.
    pub name: String,
    /// `Ka`.
    pub ambient: [f32; 3],
    /// `Kd`.
    pub diffuse: [f32; 3],
    /// `Ks`.
    pub specular: [f32; 3],
    /// `Ns`, the Phong exponent as written (MTL allows 0–1000).
    pub shininess: f32,
    /// `map_Kd` file. From [`load_obj`] it is resolved against the OBJ's
    /// folder, written on any system (`textures\red.png`; one from another
    /// machine, `C:\Users\…\red.png`, is looked for by its file name
    /// there); from [`load_obj_from_bytes`] it is kept as written. Options
    /// before the file name (`-s 1 1 1 file.png`) are dropped; a value that
    /// names no file (`C:\`) is none, with a warning.
    pub diffuse_texture: Option<PathBuf>,
    /// `map_Bump`, `bump` or `norm` file, taken as a normal map, resolved
    /// like `diffuse_texture`.
    pub normal_texture: Option<PathBuf>,
}

/// Largest OBJ file read, in bytes (a model of ten million triangles
/// or so); parsing needs a few times as much memory.
pub const MAX_OBJ_FILE_BYTES: u64 = 512 << 20;

/// Largest MTL file read, in bytes: material libraries are small text.
pub const MAX_MTL_FILE_BYTES: u64 = 16 << 20;

/// Loads an OBJ file, its MTL libraries (looked up next to it) and resolves
/// texture paths against its folder, whichever system wrote them (see
/// [`WrittenPath`]). An absolute path that does not exist here is replaced
/// by its file name next to the OBJ, with a warning for a texture.
/// Only regular files are read, of at most [`MAX_OBJ_FILE_BYTES`] and
/// [`MAX_MTL_FILE_BYTES`].
pub fn load_obj(path: &Path) -> Result<LoadedModel, MeshError> {
    load_obj_with(path, read_file)
}

/// [`load_obj`] with the OBJ and its MTL libraries read by `read`, given
/// a path and the most bytes to accept (the disk's bounded reader, or a
/// browser's fetched files), with the same errors.
pub fn load_obj_with(
    path: &Path,
    read: impl Fn(&Path, u64) -> Result<Vec<u8>, FileError>,
) -> Result<LoadedModel, MeshError> {
    let bytes = read(path, MAX_OBJ_FILE_BYTES).map_err(|source| MeshError::ObjRead { source })?;
    let folder = path.parent().unwrap_or(Path::new(""));
    load(&bytes, path, Some(folder), |mtl| {
        read(mtl, MAX_MTL_FILE_BYTES).map_err(|e| e.problem.to_string())
    })
}

/// Loads OBJ data held in memory; `mtl`, when given, serves every `mtllib`
/// line. Errors name the file as `<memory>`.
pub fn load_obj_from_bytes(obj: &[u8], mtl: Option<&[u8]>) -> Result<LoadedModel, MeshError> {
    load(obj, Path::new(MEMORY), None, |_| {
        mtl.map(<[u8]>::to_vec)
            .ok_or_else(|| "no MTL data was given".to_owned())
    })
}

fn obj_error(path: &Path, reason: String) -> MeshError {
    MeshError::Obj {
        path: path.to_owned(),
        reason,
    }
}

/// The shared loader: `folder` is where MTL and texture paths are resolved
/// (none for in-memory data) and `read_mtl` fetches an MTL library by its
/// resolved path.
fn load(
    obj: &[u8],
    path: &Path,
    folder: Option<&Path>,
    read_mtl: impl Fn(&Path) -> Result<Vec<u8>, String>,
) -> Result<LoadedModel, MeshError> {
    let (obj, note) = text::model_text(obj).map_err(|reason| obj_error(path, reason))?;
    let obj = &*obj;
    let scan = scan_obj(obj).map_err(|reason| obj_error(path, reason))?;
    let mut noted = scan.warnings;
    if let Some(note) = note {
        noted.insert(0, format!("{}: {note}", path.display()));
    }
    let warnings = RefCell::new(noted);
    let loader = |mtl: &Path| -> tobj::MTLLoadResult {
        let resolved = folder.map_or_else(|| mtl.to_owned(), |f| library_path(mtl, f));
        let written = mtl.display().to_string();
        let looked = resolved.display().to_string();
        let named = if looked.ends_with(&written) {
            looked
        } else {
            format!("{written} (looked for {looked})")
        };
        let warn = |reason: String| {
            warnings.borrow_mut().push(format!(
                "material library {named}: {reason}; the model loads without it"
            ));
        };
        let bytes = read_mtl(&resolved).map_err(|reason| {
            warn(reason);
            tobj::LoadError::OpenFileFailed
        })?;
        let bytes = match text::model_text(&bytes) {
            Ok((text, note)) => {
                if let Some(note) = note {
                    warnings
                        .borrow_mut()
                        .push(format!("material library {named}: {note}"));
                }
                text.into_owned()
            }
            Err(reason) => {
                warn(reason);
                return Err(tobj::LoadError::MaterialParseError);
            }
        };
        if let Err(reason) = check_mtl(&bytes) {
            warn(reason);
            return Err(tobj::LoadError::MaterialParseError);
        }
        let loaded =
            tobj::load_mtl_buf(&mut Cursor::new(bytes)).inspect_err(|e| warn(e.to_string()))?;
        if loaded.0.is_empty() {
            warn("it defines no material (no `newmtl` line)".into());
        }
        Ok(loaded)
    };
    // tobj's optional `merging` and `reordering` features add fields that
    // must stay off; another crate enabling them must not break this build.
    #[allow(clippy::needless_update)]
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    let (models, materials) = tobj::load_obj_buf(&mut Cursor::new(obj), &options, loader)
        .map_err(|e| obj_error(path, format!("cannot parse the OBJ data: {e}")))?;
    let mut warnings = warnings.into_inner();
    // A failed library was reported by the loader above.
    let materials = materials.unwrap_or_default();

    for name in &scan.material_names {
        if !materials.iter().any(|m| &m.name == name) {
            warnings.push(format!(
                "{}: material '{name}' is used but not defined by any loaded MTL",
                path.display()
            ));
        }
    }
    let materials: Vec<ObjMaterial> = materials
        .iter()
        .map(|m| convert_material(m, folder, &mut warnings))
        .collect();

    let mut meshes = Vec::new();
    for model in &models {
        let Some(data) = convert_mesh(&model.mesh, &model.name, &mut warnings)
            .map_err(|reason| obj_error(path, reason))?
        else {
            continue;
        };
        meshes.push(LoadedMesh {
            name: model.name.clone(),
            data,
            material: model
                .mesh
                .material_id
                .and_then(|id| materials.get(id))
                .cloned(),
        });
    }
    if meshes.is_empty() {
        return Err(obj_error(
            path,
            "contains no faces with three or more vertices: nothing to draw".to_owned(),
        ));
    }
    Ok(LoadedModel { meshes, warnings })
}

/// What the pre-scan learnt.
struct Scan {
    material_names: BTreeSet<String>,
    warnings: Vec<String>,
}

/// The kinds of vertex data a face refers to, in `v/vt/vn` order.
const ATTRIBUTES: [&str; 3] = ["position", "texture coordinate", "normal"];

/// Checks every face index before `tobj` sees it: its own bounds checks do
/// arithmetic that overflows on huge or far-negative indices. Also collects
/// `usemtl` names and counts the faces `tobj` would silently drop.
fn scan_obj(obj: &[u8]) -> Result<Scan, String> {
    let mut counts = [0usize; 3];
    // Largest positive index per attribute and its line: positive indices
    // may refer forward, so they are checked once the totals are known.
    let mut largest: [Option<(usize, usize)>; 3] = [None; 3];
    let mut material_names = BTreeSet::new();
    let mut short_faces = 0usize;
    let mut first_short_face = 0;
    for (number, line) in obj.split(|&b| b == b'\n').enumerate() {
        let number = number + 1;
        let line = std::str::from_utf8(line)
            .map_err(|_| format!("line {number} is not valid UTF-8 text"))?;
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => counts[0] += 1,
            Some("vt") => counts[1] += 1,
            Some("vn") => counts[2] += 1,
            Some(keyword @ ("f" | "l")) => {
                let mut corners = 0;
                for word in words {
                    corners += 1;
                    for (k, part) in word.split('/').enumerate() {
                        if k >= 3 {
                            return Err(format!(
                                "line {number}: face vertex '{word}' has more than v/vt/vn"
                            ));
                        }
                        if part.is_empty() {
                            continue;
                        }
                        let index: isize = part.parse().map_err(|_| {
                            format!("line {number}: face vertex '{word}' is not made of indices")
                        })?;
                        if index == 0 {
                            return Err(format!(
                                "line {number}: face vertex '{word}' uses index 0 (OBJ counts from 1)"
                            ));
                        }
                        if index < 0 {
                            if index.unsigned_abs() > counts[k] {
                                return Err(format!(
                                    "line {number}: relative {} index {index} reaches before the first one ({} defined so far)",
                                    ATTRIBUTES[k], counts[k]
                                ));
                            }
                        } else if largest[k].is_none_or(|(max, _)| index.unsigned_abs() > max) {
                            largest[k] = Some((index.unsigned_abs(), number));
                        }
                    }
                }
                if keyword == "f" && corners < 3 {
                    short_faces += 1;
                    if short_faces == 1 {
                        first_short_face = number;
                    }
                }
            }
            Some("usemtl") => {
                let name = line.split_once(' ').unwrap_or_default().1.trim();
                if !name.is_empty() {
                    material_names.insert(name.to_owned());
                }
            }
            _ => {}
        }
    }
    for (k, largest) in largest.iter().enumerate() {
        if let Some((index, number)) = *largest {
            if index > counts[k] {
                return Err(format!(
                    "line {number}: {} index {index} is out of range (the file defines {})",
                    ATTRIBUTES[k], counts[k]
                ));
            }
        }
    }
    let mut warnings = Vec::new();
    if short_faces > 0 {
        warnings.push(format!(
            "{short_faces} face(s) with fewer than 3 vertices ignored, the first at line {first_short_face}"
        ));
    }
    Ok(Scan {
        material_names,
        warnings,
    })
}

/// `tobj`'s MTL parser panics on a colour line with fewer than three
/// values, so those are refused here.
fn check_mtl(mtl: &[u8]) -> Result<(), String> {
    for (number, line) in mtl.split(|&b| b == b'\n').enumerate() {
        let Ok(line) = std::str::from_utf8(line) else {
            continue;
        };
        let mut words = line.split_whitespace();
        if let Some(keyword @ ("Ka" | "Kd" | "Ks" | "Ke")) = words.next() {
            if words.count() < 3 {
                return Err(format!("line {}: {keyword} needs three values", number + 1));
            }
        }
    }
    Ok(())
}

/// Builds a validated mesh from `tobj`'s output; `None` for a mesh without
/// triangles. Errors name the mesh.
fn convert_mesh(
    mesh: &tobj::Mesh,
    name: &str,
    warnings: &mut Vec<String>,
) -> Result<Option<MeshData>, String> {
    if mesh.indices.is_empty() {
        return Ok(None);
    }
    let count = mesh.positions.len() / 3;
    if mesh.positions.len() % 3 != 0 || mesh.indices.len() % 3 != 0 {
        return Err(format!(
            "mesh '{name}': inconsistent position or index count"
        ));
    }
    if let Some(&index) = mesh.indices.iter().find(|&&i| i as usize >= count) {
        return Err(format!(
            "mesh '{name}': index {index} is out of range for {count} vertices"
        ));
    }
    let mut data = MeshData {
        positions: triples(&mesh.positions),
        indices: mesh.indices.clone(),
        ..MeshData::default()
    };
    if let Some(vertex) = data.positions.iter().position(|p| !all_finite(p)) {
        return Err(format!(
            "mesh '{name}': vertex {vertex} has a non-finite position"
        ));
    }

    data.uvs = if mesh.texcoords.len() == 2 * count {
        let uvs: Vec<[f32; 2]> = mesh
            .texcoords
            .chunks_exact(2)
            .map(|c| [c[0], c[1]])
            .collect();
        if let Some(vertex) = uvs.iter().position(|uv| !all_finite(uv)) {
            return Err(format!(
                "mesh '{name}': vertex {vertex} has non-finite texture coordinates"
            ));
        }
        uvs
    } else {
        if !mesh.texcoords.is_empty() {
            warnings.push(format!(
                "mesh '{name}': only some vertices have texture coordinates; all are set to 0"
            ));
        }
        vec![[0.0; 2]; count]
    };

    if mesh.normals.len() == 3 * count {
        let given = triples(&mesh.normals);
        if let Some(vertex) = given.iter().position(|n| !all_finite(n)) {
            return Err(format!(
                "mesh '{name}': vertex {vertex} has a non-finite normal"
            ));
        }
        // Zero normals in the file are replaced by computed ones.
        data.compute_normals();
        for (normal, file) in data.normals.iter_mut().zip(given) {
            if let Some(unit) = Vec3::from(file).try_normalize() {
                *normal = unit.to_array();
            }
        }
    } else {
        if !mesh.normals.is_empty() {
            warnings.push(format!(
                "mesh '{name}': only some vertices have normals; all are computed"
            ));
        }
        data.compute_normals();
    }
    data.compute_tangents();
    data.validate().map_err(|e| format!("mesh '{name}': {e}"))?;
    Ok(Some(data))
}

fn triples(values: &[f32]) -> Vec<[f32; 3]> {
    values.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
}

fn all_finite(values: &[f32]) -> bool {
    values.iter().all(|c| c.is_finite())
}

fn convert_material(
    material: &tobj::Material,
    folder: Option<&Path>,
    warnings: &mut Vec<String>,
) -> ObjMaterial {
    let name = &material.name;
    let mut colour = |value: Option<[f32; 3]>, default: [f32; 3], what: &str| match value {
        Some(c) if all_finite(&c) => c,
        Some(_) => {
            warnings.push(format!(
                "material '{name}': {what} is not finite; the default is used"
            ));
            default
        }
        None => default,
    };
    let ambient = colour(material.ambient, DEFAULT_AMBIENT, "Ka");
    let diffuse = colour(material.diffuse, DEFAULT_DIFFUSE, "Kd");
    let specular = colour(material.specular, DEFAULT_SPECULAR, "Ks");
    let shininess = match material.shininess {
        Some(ns) if ns.is_finite() => ns.max(0.0),
        Some(_) => {
            warnings.push(format!(
                "material '{name}': Ns is not finite; the default is used"
            ));
            DEFAULT_SHININESS
        }
        None => DEFAULT_SHININESS,
    };
    let diffuse_texture = material
        .diffuse_texture
        .as_deref()
        .and_then(|raw| resolve_texture(raw, folder, name, warnings));
    // tobj reads `map_Bump` and `bump` as the normal texture and leaves
    // `norm` among the parameters it does not know.
    let normal_texture = material
        .normal_texture
        .as_deref()
        .or(material.unknown_param.get("norm").map(String::as_str))
        .and_then(|raw| resolve_texture(raw, folder, name, warnings));
    ObjMaterial {
        name: name.clone(),
        ambient,
        diffuse,
        specular,
        shininess,
        diffuse_texture,
        normal_texture,
    }
}

/// Where an `mtllib` library is read: relative to the OBJ's `folder`,
/// written on any system (see [`WrittenPath`]); an absolute path that is
/// not there, by its file name in `folder`.
fn library_path(mtl: &Path, folder: &Path) -> PathBuf {
    let tried = WrittenPath::parse(&mtl.to_string_lossy()).candidates(&[folder.to_owned()]);
    tried
        .iter()
        .find(|t| t.exists())
        .or(tried.last())
        .cloned()
        .unwrap_or_else(|| folder.join(mtl))
}

/// The file named by a texture value (`map_Kd`, `map_Bump`…), found
/// relative to `folder`, written on any system (see [`WrittenPath`]);
/// `None`, with a warning, for a value that names no file (`C:\`).
fn resolve_texture(
    raw: &str,
    folder: Option<&Path>,
    material: &str,
    warnings: &mut Vec<String>,
) -> Option<PathBuf> {
    // Options (`-s 1 1 1`, `-bm 0.5`) come first; the file name is last.
    let file = if raw.starts_with('-') {
        raw.split_whitespace().last().unwrap_or(raw)
    } else {
        raw
    };
    let Some(folder) = folder else {
        return Some(PathBuf::from(file));
    };
    // Whether the file exists is said by whoever reads it, once.
    let (here, file_name) = match WrittenPath::parse(file) {
        WrittenPath::Relative(path) => return Some(folder.join(path)),
        WrittenPath::Absolute { here, file_name } => (here, file_name),
    };
    if let Some(here) = here.as_ref().filter(|h| h.exists()) {
        return Some(here.clone());
    }
    let Some(file_name) = file_name else {
        warnings.push(format!(
            "material '{material}': texture {file} names no file"
        ));
        return None;
    };
    let beside = folder.join(file_name);
    let why = if here.is_some() {
        "does not exist"
    } else {
        "is a path on another system"
    };
    warnings.push(format!(
        "material '{material}': texture {file} {why}; trying {} next to the OBJ",
        beside.display()
    ));
    Some(beside)
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUAD: &str = "\
o quad
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1 4/4/1
";

    const BARE_QUAD: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

    /// A folder under the temp dir unique to this process and `tag`,
    /// removed on drop.
    struct TempDir(PathBuf);

    impl TempDir {
        fn new(tag: &str) -> TempDir {
            let path =
                std::env::temp_dir().join(format!("lueur-mesh-obj-{}-{tag}", std::process::id()));
            let _ = std::fs::remove_dir_all(&path);
            std::fs::create_dir_all(&path).unwrap();
            TempDir(path)
        }

        fn write(&self, name: &str, text: &str) -> PathBuf {
            let path = self.0.join(name);
            std::fs::write(&path, text).unwrap();
            path
        }
    }

    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    fn load_str(obj: &str) -> Result<LoadedModel, MeshError> {
        load_obj_from_bytes(obj.as_bytes(), None)
    }

    fn error_of(obj: &str) -> String {
        load_str(obj).unwrap_err().to_string()
    }

    #[test]
    fn quad_with_normals_and_uvs() {
        let model = load_str(QUAD).unwrap();
        assert!(model.warnings.is_empty(), "{:?}", model.warnings);
        assert_eq!(model.meshes.len(), 1);
        let mesh = &model.meshes[0];
        assert_eq!(mesh.name, "quad");
        assert!(mesh.material.is_none());
        let data = &mesh.data;
        data.validate().unwrap();
        assert_eq!((data.vertex_count(), data.triangle_count()), (4, 2));
        assert_eq!(data.uvs[2], [1.0, 1.0]);
        assert!(data.normals.iter().all(|n| *n == [0.0, 0.0, 1.0]));
        assert!(data.tangents.iter().all(|t| *t == [1.0, 0.0, 0.0, 1.0]));
    }

    #[test]
    fn quad_without_normals_or_uvs() {
        let model = load_str(BARE_QUAD).unwrap();
        let data = &model.meshes[0].data;
        data.validate().unwrap();
        assert_eq!(data.triangle_count(), 2);
        assert!(
            data.normals.iter().all(|n| *n == [0.0, 0.0, 1.0]),
            "{:?}",
            data.normals
        );
        assert!(data.uvs.iter().all(|uv| *uv == [0.0, 0.0]));
        assert!(data.tangents.iter().all(|t| t[3] == 1.0));
    }

    #[test]
    fn file_normals_are_normalised_and_zero_ones_recomputed() {
        let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 5\nvn 0 0 0\nf 1//1 2//1 3//2\n";
        let data = &load_str(obj).unwrap().meshes[0].data;
        assert!(
            data.normals.iter().all(|n| *n == [0.0, 0.0, 1.0]),
            "{:?}",
            data.normals
        );
    }

    #[test]
    fn relative_indices_and_polygons() {
        let obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf -5 -4 -3 -2 -1\n";
        let data = &load_str(obj).unwrap().meshes[0].data;
        assert_eq!(data.triangle_count(), 3);
    }

    #[test]
    fn broken_faces_are_errors_naming_the_line() {
        let base = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
        let cases = [
            ("f 1 2 9\n", "line 4: position index 9 is out of range"),
            (
                "f 1 2 x\n",
                "line 4: face vertex 'x' is not made of indices",
            ),
            ("f 0 1 2\n", "line 4: face vertex '0' uses index 0"),
            ("f -4 1 2\n", "line 4: relative position index -4"),
            (
                "f 1/5 2/1 3/1\nvt 0 0\n",
                "texture coordinate index 5 is out of range",
            ),
            ("f 1//-1 2 3\n", "relative normal index -1"),
            ("f 1/1/1/1 2 3\n", "more than v/vt/vn"),
            ("f 99999999999999999999999 1 2\n", "is not made of indices"),
            (&format!("f {} 1 2\n", isize::MAX), "out of range"),
            (
                &format!("f {} 1 2\n", isize::MIN),
                "reaches before the first",
            ),
        ];
        for (face, expected) in cases {
            let message = error_of(&format!("{base}{face}"));
            assert!(message.contains(expected), "{face:?}: {message}");
            assert!(message.starts_with("OBJ <memory>:"), "{message}");
        }
    }

    #[test]
    fn non_finite_data_is_an_error() {
        let message = error_of("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        assert!(
            message.contains("vertex 0 has a non-finite position"),
            "{message}"
        );
        let message = error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt inf 0\nf 1/1 2/1 3/1\n");
        assert!(
            message.contains("non-finite texture coordinates"),
            "{message}"
        );
        let message = error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn NaN 0 1\nf 1//1 2//1 3//1\n");
        assert!(message.contains("non-finite normal"), "{message}");
    }

    #[test]
    fn empty_and_garbage_input_are_errors() {
        for obj in [
            "",
            "\n\n",
            "# only a comment\n",
            "v 0 0 0\nv 1 0 0\n",
            "f 1 2\nv 0 0 0\nv 1 0 0\n",
        ] {
            let message = error_of(obj);
            assert!(message.contains("no faces"), "{obj:?}: {message}");
        }
        let garbage = [0xFF_u8, 0xFE, 0x00, 0x9C, b'\n', b'f', b' ', 0xC3];
        let message = load_obj_from_bytes(&garbage, None).unwrap_err().to_string();
        assert!(message.contains("line 1 is not valid UTF-8"), "{message}");
        let message = error_of("v 1 2\n");
        assert!(message.contains("cannot parse"), "{message}");
    }

    #[test]
    fn short_faces_are_reported() {
        let model = load_str(&format!("{BARE_QUAD}f 1 2\n")).unwrap();
        assert_eq!(model.meshes[0].data.triangle_count(), 2);
        assert!(
            model.warnings.iter().any(|w| w.contains("first at line 6")),
            "{:?}",
            model.warnings
        );
    }

    #[test]
    fn partial_uvs_are_dropped_with_a_warning() {
        let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 2 4 3\n";
        let model = load_str(obj).unwrap();
        assert!(
            model
                .warnings
                .iter()
                .any(|w| w.contains("texture coordinates"))
        );
        let data = &model.meshes[0].data;
        data.validate().unwrap();
        assert!(data.uvs.iter().all(|uv| *uv == [0.0, 0.0]));
    }

    #[test]
    fn materials_from_memory() {
        let obj = format!("mtllib box.mtl\nusemtl red\n{QUAD}usemtl nowhere\nf 1 3 4\n");
        let mtl = b"newmtl red\nKa 0.1 0 0\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 32\nmap_Kd -s 1 1 1 tex/red.png\n";
        let model = load_obj_from_bytes(obj.as_bytes(), Some(mtl)).unwrap();
        assert_eq!(model.meshes.len(), 2);
        let material = model.meshes[0].material.as_ref().unwrap();
        assert_eq!(material.name, "red");
        assert_eq!(material.ambient, [0.1, 0.0, 0.0]);
        assert_eq!(material.diffuse, [1.0, 0.0, 0.0]);
        assert_eq!(material.specular, [0.5; 3]);
        assert_eq!(material.shininess, 32.0);
        assert_eq!(material.diffuse_texture, Some(PathBuf::from("tex/red.png")));
        assert!(model.meshes[1].material.is_none());
        assert!(
            model.warnings.iter().any(|w| w.contains("'nowhere'")),
            "{:?}",
            model.warnings
        );
    }

    #[test]
    fn every_normal_map_keyword_names_the_normal_texture() {
        for line in [
            "map_Bump -bm 0.5 n.png",
            "map_bump n.png",
            "bump n.png",
            "norm n.png",
        ] {
            let mtl = format!("newmtl m\nmap_Kd c.png\n{line}\n");
            let obj = format!("mtllib m.mtl\nusemtl m\n{QUAD}");
            let model = load_obj_from_bytes(obj.as_bytes(), Some(mtl.as_bytes())).unwrap();
            let m = model.meshes[0].material.as_ref().unwrap();
            assert_eq!(m.normal_texture, Some(PathBuf::from("n.png")), "{line}");
            assert_eq!(m.diffuse_texture, Some(PathBuf::from("c.png")), "{line}");
        }
    }

    #[test]
    fn an_obj_that_is_not_a_regular_file_is_refused_by_name() {
        let dir = TempDir::new("not-regular");
        for path in [dir.0.clone(), PathBuf::from("/dev/zero")] {
            let e = load_obj(&path).unwrap_err().to_string();
            assert!(e.starts_with(&format!("OBJ {}: ", path.display())), "{e}");
        }
        let sparse = dir.0.join("big.obj");
        std::fs::File::create(&sparse)
            .unwrap()
            .set_len(MAX_OBJ_FILE_BYTES + 1)
            .unwrap();
        assert!(
            load_obj(&sparse)
                .unwrap_err()
                .to_string()
                .contains("at most 512 MiB")
        );
        let big_mtl = dir.0.join("big.mtl");
        std::fs::File::create(&big_mtl)
            .unwrap()
            .set_len(MAX_MTL_FILE_BYTES + 1)
            .unwrap();
        let obj = dir.write("m.obj", &format!("mtllib big.mtl\n{QUAD}"));
        let model = load_obj(&obj).unwrap();
        assert!(
            model
                .warnings
                .iter()
                .any(|w| w.contains("big.mtl") && w.contains("at most 16 MiB")),
            "{:?}",
            model.warnings
        );
    }

    #[test]
    fn defaults_for_missing_colours() {
        let obj = format!("mtllib m.mtl\nusemtl plain\n{BARE_QUAD}");
        let model = load_obj_from_bytes(obj.as_bytes(), Some(b"newmtl plain\n")).unwrap();
        let material = model.meshes[0].material.as_ref().unwrap();
        assert_eq!(
            (
                material.ambient,
                material.diffuse,
                material.specular,
                material.shininess
            ),
            (
                DEFAULT_AMBIENT,
                DEFAULT_DIFFUSE,
                DEFAULT_SPECULAR,
                DEFAULT_SHININESS
            )
        );
        assert_eq!(material.diffuse_texture, None);
    }

    #[test]
    fn missing_mtl_is_a_warning_naming_it() {
        let dir = TempDir::new("missing-mtl");
        let obj = dir.write("m.obj", &format!("mtllib nothere.mtl\nusemtl red\n{QUAD}"));
        let model = load_obj(&obj).unwrap();
        assert_eq!(model.meshes.len(), 1);
        assert!(model.meshes[0].material.is_none());
        let expected = dir.0.join("nothere.mtl").display().to_string();
        assert!(
            model.warnings.iter().any(|w| w.contains(&expected)),
            "{:?}",
            model.warnings
        );
        let from_memory = load_str(&format!("mtllib x.mtl\n{QUAD}")).unwrap();
        assert!(from_memory.warnings.iter().any(|w| w.contains("x.mtl")));
    }

    #[test]
    fn broken_mtl_is_a_warning() {
        for mtl in [
            &b"newmtl red\nKd 1\n"[..],
            b"newmtl red\nKs\n",
            b"newmtl red\nNs\n",
            b"newmtl\n",
            b"newmtl red\nKd a b c\n",
            b"\xff\xfe\n",
            // UTF-16, as Notepad's "Unicode" saves it: not read.
            b"\xff\xfen\x00e\x00w\x00",
        ] {
            let obj = format!("mtllib bad.mtl\nusemtl red\n{QUAD}");
            let model = load_obj_from_bytes(obj.as_bytes(), Some(mtl)).unwrap();
            assert!(model.meshes[0].material.is_none(), "{mtl:?}");
            assert!(
                model.warnings.iter().any(|w| w.contains("bad.mtl")),
                "{mtl:?}: {:?}",
                model.warnings
            );
        }
    }

    #[test]
    fn texture_paths_resolve_next_to_the_obj() {
        let dir = TempDir::new("textures");
        std::fs::create_dir_all(dir.0.join("tex")).unwrap();
        dir.write("tex/wood.png", "not really a png");
        dir.write("stone.jpg", "not really a jpeg");
        let gone = std::env::temp_dir().join(format!("lueur-mesh-gone-{}", std::process::id()));
        let mtl = format!(
            "newmtl wood\nmap_Kd tex/wood.png\nnewmtl stone\nmap_Kd {}\nnewmtl lost\nmap_Kd lost.png\n",
            gone.join("stone.jpg").display()
        );
        dir.write("m.mtl", &mtl);
        let obj = dir.write(
            "m.obj",
            &format!(
                "mtllib m.mtl\nusemtl wood\n{QUAD}usemtl stone\nf 1 2 3\nusemtl lost\nf 1 3 4\n"
            ),
        );
        let model = load_obj(&obj).unwrap();
        let texture = |i: usize| {
            model.meshes[i]
                .material
                .as_ref()
                .unwrap()
                .diffuse_texture
                .clone()
                .unwrap()
        };
        assert_eq!(texture(0), dir.0.join("tex/wood.png"));
        assert_eq!(texture(1), dir.0.join("stone.jpg"));
        assert_eq!(texture(2), dir.0.join("lost.png"));
        let joined = model.warnings.join("\n");
        assert!(joined.contains("does not exist; trying"), "{joined}");
        // Whoever reads lost.png says it is missing, once.
        assert!(!joined.contains("lost.png"), "{joined}");
        assert!(!joined.contains("wood"), "{joined}");
    }

    #[test]
    fn files_saved_in_latin1_on_windows_load_with_their_accents() {
        // An OBJ and its MTL as a Windows editor saves them: Windows-1252
        // accents in comments, in names and in a texture's file name; CRLF.
        let dir = TempDir::new("latin1");
        std::fs::create_dir_all(dir.0.join("textures")).unwrap();
        dir.write("textures/théière.png", "not really a png");
        std::fs::write(
            dir.0.join("modèle.mtl"),
            b"# mat\xe9riau de l'\xe9tudiant\r\nnewmtl rouge\xe9\r\nKd 0.9 0.1 0.1\r\n\
              map_Kd textures\\th\xe9i\xe8re.png\r\n",
        )
        .unwrap();
        let obj = dir.0.join("modèle.obj");
        let bytes = [
            &b"# mod\xe8le\r\nmtllib mod\xe8le.mtl\r\nusemtl rouge\xe9\r\n"[..],
            QUAD.as_bytes(),
        ]
        .concat();
        std::fs::write(&obj, bytes).unwrap();
        // The OBJ names its MTL `mod\xe8le.mtl`: decoded, the name finds
        // the file on disk, whose name is UTF-8.
        let model = load_obj(&obj).unwrap();
        let material = model.meshes[0].material.as_ref().expect("the material");
        assert!((material.diffuse[0] - 0.9).abs() < 1e-6);
        assert_eq!(
            material.diffuse_texture.as_deref(),
            Some(&*dir.0.join("textures").join("théière.png"))
        );
        let joined = model.warnings.join("\n");
        assert_eq!(
            joined.matches(text::READ_AS_WINDOWS_1252).count(),
            2,
            "{joined}"
        );
        assert!(joined.contains("modèle.mtl"), "{joined}");
    }

    #[test]
    fn texture_paths_written_on_windows_resolve_next_to_the_obj() {
        let dir = TempDir::new("windows-textures");
        std::fs::create_dir_all(dir.0.join("textures")).unwrap();
        dir.write("textures/red.png", "not really a png");
        dir.write("red.png", "not really a png");
        dir.write(
            "m.mtl",
            "newmtl relative\nmap_Kd textures\\red.png\nmap_Bump -bm 0.5 textures\\red.png\n\
             newmtl drive\r\nmap_Kd C:\\Users\\étudiant\\tp3\\red.png\r\n\
             newmtl mixed\nmap_Kd -s 1 1 1 C:/Users\\x/red.png\nnorm \\\\serveur\\tp3\\red.png\n\
             newmtl none\nmap_Kd C:\\\n",
        );
        let obj = dir.write(
            "m.obj",
            &format!(
                "mtllib m.mtl\nusemtl relative\n{QUAD}usemtl drive\nf 1 2 3\n\
                 usemtl mixed\nf 1 3 4\nusemtl none\nf 2 3 4\n"
            ),
        );
        let model = load_obj(&obj).unwrap();
        let material = |i: usize| model.meshes[i].material.clone().unwrap();
        let (relative, drive, mixed) = (material(0), material(1), material(2));
        let in_textures = dir.0.join("textures/red.png");
        let beside = dir.0.join("red.png");
        assert_eq!(relative.diffuse_texture.as_ref(), Some(&in_textures));
        assert_eq!(relative.normal_texture.as_ref(), Some(&in_textures));
        assert_eq!(drive.diffuse_texture.as_ref(), Some(&beside));
        assert_eq!(mixed.diffuse_texture.as_ref(), Some(&beside));
        assert_eq!(mixed.normal_texture.as_ref(), Some(&beside));
        // What was written and what is tried instead, for each.
        let joined = model.warnings.join("\n");
        for written in [
            "C:\\Users\\étudiant\\tp3\\red.png",
            "C:/Users\\x/red.png",
            "\\\\serveur\\tp3\\red.png",
        ] {
            assert!(
                joined.contains(&format!("texture {written} ")),
                "{written}: {joined}"
            );
        }
        assert!(joined.contains(&beside.display().to_string()), "{joined}");
        assert!(joined.contains("texture C:\\ names no file"), "{joined}");
        assert!(!joined.contains("relative"), "{joined}");
    }

    #[test]
    fn material_libraries_written_on_windows_are_found() {
        let dir = TempDir::new("windows-mtllib");
        std::fs::create_dir_all(dir.0.join("materials")).unwrap();
        dir.write("materials/m.mtl", "newmtl in_folder\nKd 1 0 0\n");
        dir.write("beside.mtl", "newmtl beside\nKd 0 1 0\n");
        let obj = dir.write(
            "m.obj",
            &format!(
                "mtllib materials\\m.mtl\nmtllib C:\\Users\\x\\beside.mtl\n\
                 mtllib D:\\gone.mtl\nusemtl in_folder\n{QUAD}usemtl beside\nf 1 2 3\n"
            ),
        );
        let model = load_obj(&obj).unwrap();
        let names: Vec<Option<&str>> = model
            .meshes
            .iter()
            .map(|m| m.material.as_ref().map(|m| m.name.as_str()))
            .collect();
        assert_eq!(names, [Some("in_folder"), Some("beside")]);
        let joined = model.warnings.join("\n");
        let gone = dir.0.join("gone.mtl").display().to_string();
        assert!(
            joined.contains(&format!(
                "material library D:\\gone.mtl (looked for {gone})"
            )),
            "{joined}"
        );
    }

    #[test]
    fn missing_obj_file_names_the_path() {
        let path = std::env::temp_dir().join(format!("lueur-mesh-none-{}.obj", std::process::id()));
        let error = load_obj(&path).unwrap_err();
        assert!(matches!(error, MeshError::ObjRead { .. }));
        assert!(error.to_string().contains(&path.display().to_string()));
    }

    #[test]
    fn several_objects() {
        let obj = format!("{QUAD}o second\nf 1 2 3\ng third\nf 2 3 4\n");
        let model = load_str(&obj).unwrap();
        let names: Vec<&str> = model.meshes.iter().map(|m| m.name.as_str()).collect();
        assert_eq!(names, ["quad", "second", "third"]);
        assert!(model.meshes.iter().all(|m| m.data.validate().is_ok()));
    }

    #[test]
    fn a_large_grid_loads() {
        let n = 150;
        let mut obj = String::new();
        for i in 0..=n {
            for j in 0..=n {
                obj.push_str(&format!("v {j} {i} 0\n"));
            }
        }
        for i in 0..n {
            for j in 0..n {
                let a = i * (n + 1) + j + 1;
                obj.push_str(&format!("f {a} {} {} {}\n", a + 1, a + n + 2, a + n + 1));
            }
        }
        let model = load_str(&obj).unwrap();
        assert_eq!(model.meshes[0].data.triangle_count(), 2 * n * n);
    }

    /// A tiny deterministic generator so the soup is the same on every run.
    fn xorshift(state: &mut u64) -> u64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        *state
    }

    #[test]
    fn random_input_gives_valid_meshes_or_errors_naming_the_source() {
        const WORDS: [&str; 16] = [
            "v", "vt", "vn", "f", "l", "o", "g", "usemtl", "mtllib", "1", "-1", "2/2", "3//1",
            "0.5", "nan", "\n",
        ];
        let mut state = 0x9E37_79B9_7F4A_7C15;
        let (mut loaded, mut refused) = (0, 0);
        let mut check = |result: Result<LoadedModel, MeshError>| match result {
            Ok(model) => {
                loaded += 1;
                for m in &model.meshes {
                    assert!(m.data.validate().is_ok(), "{}: {:?}", m.name, m.data);
                }
            }
            Err(e) => {
                refused += 1;
                let message = e.to_string();
                assert!(message.contains(MEMORY), "{message}");
            }
        };
        for _ in 0..500 {
            let len = xorshift(&mut state) % 60;
            let mut soup = String::new();
            for _ in 0..len {
                soup.push_str(WORDS[(xorshift(&mut state) % 16) as usize]);
                soup.push(' ');
            }
            check(load_obj_from_bytes(soup.as_bytes(), Some(soup.as_bytes())));
            // Lines of the right shape with numbers and indices that may be
            // out of range, negative or not numbers at all.
            let mut lines = String::new();
            for _ in 0..len {
                let r = xorshift(&mut state);
                let num = |k: u64| ["0", "1", "-1", "0.5", "2", "nan", "1e30"][(k % 7) as usize];
                let idx =
                    |k: u64| ["1", "2", "3", "4", "-1", "0", "9", "2/1", "3//1"][(k % 9) as usize];
                let line = match r % 4 {
                    0 | 1 => format!("v {} {} {}", num(r >> 8), num(r >> 16), num(r >> 24)),
                    2 => format!("f {} {} {}", idx(r >> 8), idx(r >> 16), idx(r >> 24)),
                    _ => format!("vt {} {}", num(r >> 8), num(r >> 16)),
                };
                lines.push_str(&line);
                lines.push('\n');
            }
            check(load_obj_from_bytes(lines.as_bytes(), None));
            let bytes: Vec<u8> = (0..len).map(|_| xorshift(&mut state) as u8).collect();
            check(load_obj_from_bytes(&bytes, Some(&bytes)));
        }
        // The soup reaches both outcomes, so both kinds of check ran.
        assert!(
            loaded > 0 && refused > 0,
            "{loaded} loaded, {refused} refused"
        );
    }
}
