//! What one submission holds, wherever its files are: a folder on disk,
//! a folder of the class's zip, a zip (on disk or inside the class's),
//! and the zips inside those, listed as one tree of paths in which a zip
//! is a folder of its own name. The walk never leaves the submission: a
//! link on disk is followed only to a file inside it, a link stored in a
//! zip never, and each link not followed is said. Bounded: at most
//! [`MAX_ITEMS`] paths, [`MAX_FOLDER_DEPTH`] folders deep, the zips'
//! limits of [`super::archive`]; a zip inside a zip is copied out, under
//! the report's own scratch folder, to be read.

use std::fs::File;
use std::path::{Path, PathBuf};

use lueur_mesh::file::{human_size, read_file};

use super::archive::{Archive, Listed, MAX_NESTED_ZIP_BYTES, MAX_SUBMISSION_BYTES, MAX_ZIP_DEPTH};

/// Paths listed in one submission: a TP with its build folder has a few
/// thousand.
pub const MAX_ITEMS: usize = 100_000;

/// Folders one inside another that the walk goes down.
pub const MAX_FOLDER_DEPTH: usize = 32;

/// Where a file of the tree is.
#[derive(Clone, Debug)]
pub enum At {
    /// On disk (a link already checked to stay inside).
    Disk(PathBuf),
    /// Entry `index` of archive `archive` of the walk.
    Zip {
        /// Which archive of [`Tree::archives`].
        archive: usize,
        /// Its index in that archive.
        index: usize,
    },
}

/// A file of the tree.
#[derive(Clone, Debug)]
pub struct Item {
    /// Its path in the submission, a zip counting as a folder.
    pub path: Vec<String>,
    /// Where its bytes are.
    pub at: At,
}

impl Item {
    /// Its name.
    pub fn name(&self) -> &str {
        self.path.last().map_or("", String::as_str)
    }
}

/// One submission's files, and what the walk noticed.
pub struct Tree {
    /// Every file, in the walk's order (names sorted on disk, the
    /// archive's order in a zip).
    pub items: Vec<Item>,
    /// Links not followed, names refused, zips not read, limits reached.
    pub notes: Vec<String>,
    /// The archives the items of [`At::Zip`] are in.
    pub archives: Vec<Archive>,
    /// The scratch folder where zips inside zips are copied.
    work: PathBuf,
    /// The copies made there, removed by [`Tree::finish`].
    copies: Vec<PathBuf>,
    /// Bytes taken out of archives so far.
    taken: u64,
}

fn is_zip(name: &str) -> bool {
    name.to_lowercase().ends_with(".zip")
}

impl Tree {
    /// An empty tree whose nested zips are copied into `work`, with
    /// `archives` open already (the class's zip, when the submission is
    /// in it).
    pub fn new(work: &Path, archives: Vec<Archive>) -> Self {
        Self {
            items: Vec::new(),
            notes: Vec::new(),
            archives,
            work: work.to_path_buf(),
            copies: Vec::new(),
            taken: 0,
        }
    }

    fn full(&mut self) -> bool {
        if self.items.len() < MAX_ITEMS {
            return false;
        }
        let note = format!("listing stopped after {MAX_ITEMS} files");
        if !self.notes.contains(&note) {
            self.notes.push(note);
        }
        true
    }

    /// Adds the folder `dir` on disk at `path`, everything in it that
    /// stays inside `root` (canonical).
    pub fn add_folder(&mut self, dir: &Path, path: &[String], root: &Path, zips: usize) {
        if path.len() > MAX_FOLDER_DEPTH {
            self.notes.push(format!(
                "{}: more than {MAX_FOLDER_DEPTH} folders deep, not listed",
                path.join("/")
            ));
            return;
        }
        let Ok(read) = std::fs::read_dir(dir) else {
            self.notes
                .push(format!("{}: cannot be listed", shown(path)));
            return;
        };
        let mut names: Vec<(String, PathBuf)> = read
            .filter_map(Result::ok)
            .map(|e| (e.file_name().to_string_lossy().into_owned(), e.path()))
            .collect();
        names.sort();
        for (name, at) in names {
            if self.full() {
                return;
            }
            let mut here = path.to_vec();
            here.push(name.clone());
            let Ok(meta) = at.symlink_metadata() else {
                continue;
            };
            if meta.is_dir() {
                self.add_folder(&at, &here, root, zips);
                continue;
            }
            if meta.file_type().is_symlink() {
                match std::fs::canonicalize(&at) {
                    Ok(target) if !target.starts_with(root) => {
                        self.notes.push(format!(
                            "{}: a link out of the submission (to {}), not followed",
                            here.join("/"),
                            target.display()
                        ));
                        continue;
                    }
                    // A folder inside: listed where it is.
                    Ok(target) if target.is_dir() => continue,
                    Ok(_) => {}
                    Err(_) => {
                        self.notes
                            .push(format!("{}: a link to nothing", here.join("/")));
                        continue;
                    }
                }
            }
            if is_zip(&name) && zips < MAX_ZIP_DEPTH {
                match Archive::open(&at, &here.join("/")) {
                    Ok(a) => {
                        self.archives.push(a);
                        let k = self.archives.len() - 1;
                        self.add_archive(k, &here, zips + 1);
                        continue;
                    }
                    Err(e) => self.notes.push(e),
                }
            }
            self.items.push(Item {
                path: here,
                at: At::Disk(at),
            });
        }
    }

    /// Adds the entries of archive `k` under `path`.
    pub fn add_archive(&mut self, k: usize, path: &[String], zips: usize) {
        let (listed, refused) = self.archives[k].list();
        self.notes.extend(refused);
        self.add_listed(k, &listed, path, 0, zips);
    }

    /// Adds `listed`, entries of archive `k` whose first `skip` path
    /// components are left out, under `path`.
    pub fn add_listed(
        &mut self,
        k: usize,
        listed: &[Listed],
        path: &[String],
        skip: usize,
        zips: usize,
    ) {
        for l in listed {
            if l.folder || l.path.len() <= skip {
                continue;
            }
            if self.full() {
                return;
            }
            let mut here = path.to_vec();
            here.extend(l.path[skip..].iter().cloned());
            if here.len() > MAX_FOLDER_DEPTH + 1 {
                self.notes.push(format!(
                    "{}: more than {MAX_FOLDER_DEPTH} folders deep, not listed",
                    here.join("/")
                ));
                continue;
            }
            let name = here.last().cloned().unwrap_or_default();
            if is_zip(&name) && zips < MAX_ZIP_DEPTH {
                match self.open_nested(k, l.index, &here.join("/")) {
                    Ok(n) => {
                        self.add_archive(n, &here, zips + 1);
                        continue;
                    }
                    Err(e) => self.notes.push(e),
                }
            }
            self.items.push(Item {
                path: here,
                at: At::Zip {
                    archive: k,
                    index: l.index,
                },
            });
        }
    }

    /// Copies entry `index` of archive `k`, a zip that messages name
    /// `shown`, into the scratch folder and opens it: the index of the
    /// archive it is then.
    pub fn open_nested(&mut self, k: usize, index: usize, shown: &str) -> Result<usize, String> {
        let copy = self.work.join(format!("{}.zip", self.copies.len()));
        let limit = MAX_NESTED_ZIP_BYTES.min(self.budget()?);
        let mut file = File::create(&copy)
            .map_err(|e| format!("{}: cannot be copied out to be read: {e}", copy.display()))?;
        self.copies.push(copy.clone());
        let copied = self.archives[k].copy(index, limit, &mut file)?;
        self.taken += copied;
        drop(file);
        let a = Archive::open(&copy, shown)?;
        self.archives.push(a);
        Ok(self.archives.len() - 1)
    }

    /// What may still be taken out of archives.
    fn budget(&self) -> Result<u64, String> {
        let left = MAX_SUBMISSION_BYTES.saturating_sub(self.taken);
        if left == 0 {
            return Err(format!(
                "more than {} taken out of its zips: the rest is not read",
                human_size(MAX_SUBMISSION_BYTES)
            ));
        }
        Ok(left)
    }

    /// The bytes of `item`, at most `limit` of them.
    pub fn read(&mut self, item: &Item, limit: u64) -> Result<Vec<u8>, String> {
        match &item.at {
            At::Disk(path) => read_file(path, limit)
                .map_err(|e| format!("{}: {}", item.path.join("/"), e.problem)),
            At::Zip { archive, index } => {
                let limit = limit.min(self.budget()?);
                let bytes = self.archives[*archive].read(*index, limit)?;
                self.taken += bytes.len() as u64;
                Ok(bytes)
            }
        }
    }

    /// Gives back the archives it was made with (the class's zip first),
    /// closing the others and removing their copies.
    pub fn finish(mut self, keep: usize) -> Vec<Archive> {
        let rest = self.archives.split_off(keep.min(self.archives.len()));
        drop(rest);
        for c in &self.copies {
            let _ = std::fs::remove_file(c);
        }
        self.archives
    }
}

fn shown(path: &[String]) -> String {
    if path.is_empty() {
        "the entry".into()
    } else {
        path.join("/")
    }
}
