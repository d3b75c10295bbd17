//! Where the viewer's files come from: the disk, or, in a browser, which
//! has no file system, the files the page fetched from its server or the
//! user picked, held in memory. Loading the TP's textures and a scene's
//! files goes through [`Files`] alone, so both look for a file in the
//! same places and report the same errors.
//!
//! A read that misses in memory is remembered ([`Files::wanted`]): the
//! page fetches those files and loads again, until a load wants nothing
//! new. A file the page could not get is recorded as missing, so the next
//! load reports it exactly as the disk would.

use std::collections::{BTreeSet, HashMap};
use std::io;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use lueur_mesh::file::{read_file, read_text};
use lueur_mesh::{FileError, FileProblem, LoadedModel, MeshError, TextureData, TextureError};

/// The files in memory: their bytes, or `None` for a file known to be
/// missing.
#[derive(Debug, Default)]
struct Memory {
    files: HashMap<PathBuf, Option<Arc<[u8]>>>,
    folders: BTreeSet<PathBuf>,
    wanted: Mutex<BTreeSet<PathBuf>>,
}

/// A source of files: the disk, or files held in memory.
#[derive(Clone, Debug, Default)]
pub struct Files {
    memory: Option<Arc<Memory>>,
}

impl PartialEq for Files {
    fn eq(&self, other: &Self) -> bool {
        match (&self.memory, &other.memory) {
            (None, None) => true,
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

impl Eq for Files {}

impl Files {
    /// The disk.
    pub fn disk() -> Self {
        Self::default()
    }

    /// Files held in memory, by path: bytes, or `None` for a file known to
    /// be missing (a fetch that failed).
    pub fn in_memory(files: impl IntoIterator<Item = (PathBuf, Option<Arc<[u8]>>)>) -> Self {
        Self::in_memory_with_folders(files, [])
    }

    /// [`Self::in_memory`], with `folders` known to exist even before a
    /// file in them is held (a page's server has its asset folder however
    /// few of its files were fetched).
    pub fn in_memory_with_folders(
        files: impl IntoIterator<Item = (PathBuf, Option<Arc<[u8]>>)>,
        folders: impl IntoIterator<Item = PathBuf>,
    ) -> Self {
        Self {
            memory: Some(Arc::new(Memory {
                files: files.into_iter().collect(),
                folders: folders.into_iter().collect(),
                wanted: Mutex::default(),
            })),
        }
    }

    /// Whether these are files in memory.
    pub fn is_memory(&self) -> bool {
        self.memory.is_some()
    }

    fn lookup(&self, m: &Memory, path: &Path) -> Option<Option<Arc<[u8]>>> {
        let found = m.files.get(path).cloned();
        if found.is_none() {
            if let Ok(mut wanted) = m.wanted.lock() {
                wanted.insert(path.to_path_buf());
            }
        }
        found
    }

    /// A file's bytes; a missing file is an `io::ErrorKind::NotFound`.
    pub fn read(&self, path: &Path) -> io::Result<Vec<u8>> {
        match &self.memory {
            None => std::fs::read(path),
            Some(m) => match self.lookup(m, path) {
                Some(Some(bytes)) => Ok(bytes.to_vec()),
                _ => Err(io::Error::new(io::ErrorKind::NotFound, "no such file")),
            },
        }
    }

    /// A file's bytes if it has at most `limit` of them, with the disk's
    /// bounded reader's errors (see `lueur_mesh::file`).
    pub fn read_limited(&self, path: &Path, limit: u64) -> Result<Vec<u8>, FileError> {
        let Some(m) = &self.memory else {
            return read_file(path, limit);
        };
        let refuse = |problem| FileError {
            path: path.to_owned(),
            problem,
        };
        match self.lookup(m, path) {
            Some(Some(bytes)) if bytes.len() as u64 > limit => Err(refuse(FileProblem::TooLarge {
                size: bytes.len() as u64,
                limit,
            })),
            Some(Some(bytes)) => Ok(bytes.to_vec()),
            _ => Err(refuse(FileProblem::NotFound)),
        }
    }

    /// [`Self::read_limited`] for UTF-8 text.
    pub fn read_text(&self, path: &Path, limit: u64) -> Result<String, FileError> {
        if self.memory.is_none() {
            return read_text(path, limit);
        }
        String::from_utf8(self.read_limited(path, limit)?).map_err(|_| FileError {
            path: path.to_owned(),
            problem: FileProblem::NotText,
        })
    }

    /// Whether `path` is a file.
    pub fn is_file(&self, path: &Path) -> bool {
        match &self.memory {
            None => path.is_file(),
            Some(m) => matches!(self.lookup(m, path), Some(Some(_))),
        }
    }

    /// Whether `path` exists.
    pub fn exists(&self, path: &Path) -> bool {
        match &self.memory {
            None => path.exists(),
            Some(_) => self.is_file(path),
        }
    }

    /// Whether `path` is a folder; in memory, whether a file lies in it
    /// or it is a known folder (or the page's own folder, the empty path).
    pub fn is_dir(&self, path: &Path) -> bool {
        match &self.memory {
            None => path.is_dir(),
            Some(m) => {
                path.as_os_str().is_empty()
                    || m.folders.contains(path)
                    || m.files.keys().any(|f| f.starts_with(path))
            }
        }
    }

    /// A file's size in bytes, if it is there.
    pub fn len(&self, path: &Path) -> Option<u64> {
        match &self.memory {
            None => std::fs::metadata(path).ok().map(|m| m.len()),
            Some(m) => m.files.get(path).cloned().flatten().map(|b| b.len() as u64),
        }
    }

    /// Reads and decodes a texture, with `lueur_mesh::load_texture`'s errors.
    pub fn texture(&self, path: &Path) -> Result<TextureData, TextureError> {
        lueur_mesh::load_texture_with(path, |p, limit| self.read_limited(p, limit))
    }

    /// Loads an OBJ model and its MTL libraries, with
    /// `lueur_mesh::load_obj`'s errors.
    pub fn obj(&self, path: &Path) -> Result<LoadedModel, MeshError> {
        lueur_mesh::load_obj_with(path, |p, limit| self.read_limited(p, limit))
    }

    /// The paths read since these files were made that memory has no
    /// answer for (neither bytes nor a known absence), sorted.
    pub fn wanted(&self) -> Vec<PathBuf> {
        self.memory
            .as_ref()
            .and_then(|m| m.wanted.lock().ok().map(|w| w.iter().cloned().collect()))
            .unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bytes(b: &[u8]) -> Option<Arc<[u8]>> {
        Some(Arc::from(b))
    }

    #[test]
    fn memory_answers_what_it_holds_and_remembers_what_it_lacks() {
        let f = Files::in_memory([
            (PathBuf::from("assets/scenes/a.ron"), bytes(b"()")),
            (PathBuf::from("assets/scenes/gone.png"), None),
        ]);
        assert_eq!(f.read(Path::new("assets/scenes/a.ron")).unwrap(), b"()");
        assert!(f.is_file(Path::new("assets/scenes/a.ron")));
        assert!(f.is_dir(Path::new("assets")) && f.is_dir(Path::new("assets/scenes")));
        assert!(!f.is_dir(Path::new("shaders")));
        assert_eq!(f.len(Path::new("assets/scenes/a.ron")), Some(2));
        // Known to be missing: an error, and not wanted again.
        let e = f.read(Path::new("assets/scenes/gone.png")).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::NotFound);
        assert!(!f.exists(Path::new("assets/scenes/gone.png")));
        // Unknown: an error, and wanted.
        assert!(!f.is_file(Path::new("assets/textures/wall.png")));
        assert!(f.read(Path::new("b.obj")).is_err());
        assert_eq!(
            f.wanted(),
            [
                PathBuf::from("assets/textures/wall.png"),
                PathBuf::from("b.obj")
            ]
        );
        assert!(Files::disk().wanted().is_empty());
        let known = Files::in_memory_with_folders([], [PathBuf::from("assets")]);
        assert!(known.is_dir(Path::new("assets")) && !known.is_dir(Path::new("shaders")));
    }

    #[test]
    fn textures_in_memory_fail_as_on_disk() {
        let f = Files::in_memory([(PathBuf::from("empty.png"), bytes(b""))]);
        let on_disk = lueur_mesh::load_texture(Path::new("no/such/dir/x.png")).unwrap_err();
        let in_memory = f.texture(Path::new("no/such/dir/x.png")).unwrap_err();
        assert_eq!(in_memory.to_string(), on_disk.to_string());
        let e = f.texture(Path::new("empty.png")).unwrap_err().to_string();
        assert!(e.contains("empty.png") && e.contains("empty"), "{e}");
    }

    #[test]
    fn files_are_equal_when_they_are_the_same_source() {
        let a = Files::in_memory([]);
        assert_eq!(a, a.clone());
        assert_ne!(a, Files::in_memory([]));
        assert_eq!(Files::disk(), Files::default());
        assert_ne!(Files::disk(), a);
    }
}
