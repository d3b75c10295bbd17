//! A class's submissions, one entry per student, and the course folder
//! of each: the submissions are a folder or a zip, each entry in it a
//! folder or a zip (a zip's entries as folders), and the course folder
//! is the one that holds most of the course's file names (in any letter
//! case), wherever it sits, the shallowest of equals. Its files are
//! copied under the report's folder, where the grader reads them: what
//! the grader reads was checked here, and nothing outside the report's
//! folder is written.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use lueur_gl::renderer::course::COURSE_FILES;
use lueur_gl::shader::MAX_SHADER_FILE_BYTES;

use super::archive::{Archive, Listed};
use super::tree::{Item, Tree};

/// Files copied from a course folder: its eight, their near names, and
/// whatever else a student keeps beside them.
pub const MAX_FOLDER_FILES: usize = 64;

/// Where an entry's files are.
enum Source {
    /// A folder on disk.
    Folder(PathBuf),
    /// A zip on disk.
    Zip(PathBuf),
    /// A folder of the class's zip: its entries.
    InClassZip(Vec<Listed>),
    /// A zip inside the class's zip.
    ZipInClassZip(Listed),
    /// A file that is neither.
    Other,
}

/// One student's entry.
pub struct Entry {
    /// The identifier: the entry's name (a zip's without `.zip`).
    pub id: String,
    /// The name of its folder in the report: the identifier with
    /// anything but letters, digits, `-`, `_` and `.` made `_`.
    pub folder: String,
    source: Source,
}

/// What an entry held, once its course folder is copied.
pub struct Staged {
    /// Where the course folder is in the entry (`.` for the entry
    /// itself); `None` when there is none.
    pub found: Option<String>,
    /// The files copied, by name, with their bytes.
    pub files: Vec<(String, Vec<u8>)>,
    /// Links not followed, names refused, files too large.
    pub notes: Vec<String>,
    /// What the entry held, in a few words, when no course folder.
    pub held: String,
}

/// The entries of a class.
pub struct Class {
    /// Every entry, sorted by identifier.
    pub entries: Vec<Entry>,
    /// Names of the class's zip that were refused.
    pub notes: Vec<String>,
    zip: Option<Archive>,
    work: PathBuf,
}

fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

fn skipped(name: &str) -> bool {
    name.starts_with('.') || name == "__MACOSX"
}

fn strip_zip(name: &str) -> &str {
    if name.to_lowercase().ends_with(".zip") && name.len() > 4 {
        &name[..name.len() - 4]
    } else {
        name
    }
}

/// `id` as a folder name.
fn folder_name(id: &str) -> String {
    let mut s: String = id
        .chars()
        .take(100)
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with('.') {
        s.insert(0, '_');
    }
    s
}

impl Class {
    /// The entries of `submissions` (a folder or a `.zip`); zips inside
    /// zips are copied into `work` to be read.
    pub fn open(submissions: &Path, work: &Path) -> Result<Self, String> {
        let shown = submissions.display();
        let mut named: Vec<(String, Source)> = Vec::new();
        let mut notes = Vec::new();
        let mut zip = None;
        if submissions.is_dir() {
            let read = std::fs::read_dir(submissions)
                .map_err(|e| format!("{shown}: cannot be listed: {e}"))?;
            for e in read.filter_map(Result::ok) {
                let name = e.file_name().to_string_lossy().into_owned();
                if skipped(&name) {
                    continue;
                }
                let path = e.path();
                let source = if path.is_dir() {
                    Source::Folder(path)
                } else if strip_zip(&name) != name {
                    Source::Zip(path)
                } else {
                    Source::Other
                };
                named.push((name, source));
            }
        } else if submissions.is_file() {
            let archive = Archive::open(submissions, &shown.to_string())?;
            let (listed, refused) = archive.list();
            notes = refused;
            let mut groups: BTreeMap<String, Vec<Listed>> = BTreeMap::new();
            for l in listed {
                if !skipped(&l.path[0]) {
                    groups.entry(l.path[0].clone()).or_default().push(l);
                }
            }
            for (name, group) in groups {
                let single = group.len() == 1 && group[0].path.len() == 1 && !group[0].folder;
                let source = match (single, strip_zip(&name) != name) {
                    (true, true) => Source::ZipInClassZip(group[0].clone()),
                    (true, false) => Source::Other,
                    (false, _) => Source::InClassZip(group),
                };
                named.push((name, source));
            }
            zip = Some(archive);
        } else {
            return Err(format!("{shown}: no such folder or zip"));
        }
        named.sort_by(|a, b| a.0.cmp(&b.0));
        let stripped: Vec<String> = named
            .iter()
            .map(|(n, _)| strip_zip(n).to_string())
            .collect();
        let mut entries: Vec<Entry> = Vec::new();
        for (i, (name, source)) in named.into_iter().enumerate() {
            // `bob/` and `bob.zip` side by side keep their whole names.
            let clash = stripped.iter().filter(|s| **s == stripped[i]).count() > 1;
            let id = if clash { name } else { stripped[i].clone() };
            let base = folder_name(&id);
            let mut folder = base.clone();
            let mut n = 2;
            while entries.iter().any(|e| e.folder == folder) {
                folder = format!("{base}-{n}");
                n += 1;
            }
            entries.push(Entry { id, folder, source });
        }
        entries.sort_by(|a, b| a.id.cmp(&b.id));
        Ok(Self {
            entries,
            notes,
            zip,
            work: work.to_path_buf(),
        })
    }

    /// Finds entry `i`'s course folder and copies its files into `to`
    /// (emptied first).
    pub fn stage(&mut self, i: usize, to: &Path) -> Result<Staged, String> {
        let _ = std::fs::remove_dir_all(to);
        std::fs::create_dir_all(to)
            .map_err(|e| format!("{}: the folder cannot be made: {e}", to.display()))?;
        let archives: Vec<Archive> = self.zip.take().into_iter().collect();
        let keep = archives.len();
        let in_class_zip = keep;
        let mut tree = Tree::new(&self.work, archives);
        let entry = &self.entries[i];
        let mut other = false;
        match &entry.source {
            Source::Folder(dir) => match std::fs::canonicalize(dir) {
                Ok(root) => tree.add_folder(dir, &[], &root, 0),
                Err(e) => tree.notes.push(format!("the entry cannot be read: {e}")),
            },
            Source::Zip(path) => match Archive::open(path, &file_name(path)) {
                Ok(a) => {
                    tree.archives.push(a);
                    let k = tree.archives.len() - 1;
                    tree.add_archive(k, &[], 1);
                }
                Err(e) => tree.notes.push(e),
            },
            Source::InClassZip(listed) => tree.add_listed(0, listed, &[], 1, in_class_zip),
            Source::ZipInClassZip(l) => match tree.open_nested(0, l.index, &l.path[0]) {
                Ok(k) => tree.add_archive(k, &[], in_class_zip + 1),
                Err(e) => tree.notes.push(e),
            },
            Source::Other => other = true,
        }
        let staged = copy_course_folder(&mut tree, to, other);
        self.zip = tree.finish(keep).pop();
        staged
    }
}

/// The folder holding the most course file names, the shallowest and
/// then the first by name among equals.
fn course_folder(items: &[Item]) -> Option<Vec<String>> {
    let mut counts: BTreeMap<Vec<String>, usize> = BTreeMap::new();
    for item in items {
        if item.path.iter().any(|c| c == "__MACOSX") {
            continue;
        }
        if COURSE_FILES.contains(&item.name().to_lowercase().as_str()) {
            let parent = item.path[..item.path.len() - 1].to_vec();
            *counts.entry(parent).or_default() += 1;
        }
    }
    counts
        .into_iter()
        .max_by(|a, b| {
            a.1.cmp(&b.1)
                .then(b.0.len().cmp(&a.0.len()))
                .then(b.0.cmp(&a.0))
        })
        .map(|(p, _)| p)
}

/// Whether a file left out of the copy is worth a note: one the grader
/// would have read or offered.
fn relevant(name: &str) -> bool {
    let lower = name.to_lowercase();
    lower.ends_with(".glsl") || COURSE_FILES.iter().any(|f| lower.starts_with(f))
}

/// What the tree holds, in a few words.
fn held(items: &[Item], other: bool) -> String {
    if other {
        return "a file, neither a folder nor a zip".into();
    }
    if items.is_empty() {
        return "the entry is empty".into();
    }
    let mut paths: Vec<&Vec<String>> = items.iter().map(|i| &i.path).collect();
    paths.sort_by(|a, b| a.len().cmp(&b.len()).then(a.cmp(b)));
    let shown: Vec<String> = paths.iter().take(5).map(|p| p.join("/")).collect();
    let more = if items.len() > shown.len() {
        ", …"
    } else {
        ""
    };
    let files = if items.len() == 1 { "file" } else { "files" };
    format!(
        "it holds {} {files}: {}{more}",
        items.len(),
        shown.join(", ")
    )
}

fn copy_course_folder(tree: &mut Tree, to: &Path, other: bool) -> Result<Staged, String> {
    let Some(folder) = course_folder(&tree.items) else {
        return Ok(Staged {
            found: None,
            files: Vec::new(),
            notes: std::mem::take(&mut tree.notes),
            held: held(&tree.items, other),
        });
    };
    let mut inside: Vec<Item> = tree
        .items
        .iter()
        .filter(|i| i.path.len() == folder.len() + 1 && i.path.starts_with(&folder))
        .cloned()
        .collect();
    inside.sort_by(|a, b| a.name().cmp(b.name()));
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    for item in inside {
        let name = item.name().to_string();
        if files.iter().any(|(n, _)| *n == name) {
            tree.notes.push(format!(
                "{}: twice in the zip, the first is graded",
                item.path.join("/")
            ));
            continue;
        }
        if files.len() == MAX_FOLDER_FILES {
            tree.notes.push(format!(
                "more than {MAX_FOLDER_FILES} files beside the shaders: the first {MAX_FOLDER_FILES} by name are graded"
            ));
            break;
        }
        match tree.read(&item, MAX_SHADER_FILE_BYTES) {
            Ok(bytes) => {
                std::fs::write(to.join(&name), &bytes)
                    .map_err(|e| format!("{}: cannot be written: {e}", to.join(&name).display()))?;
                files.push((name, bytes));
            }
            Err(e) if relevant(&name) => tree.notes.push(format!("{e}: not graded")),
            Err(_) => {}
        }
    }
    let found = if folder.is_empty() {
        ".".to_string()
    } else {
        folder.join("/")
    };
    Ok(Staged {
        found: Some(found),
        files,
        notes: std::mem::take(&mut tree.notes),
        held: String::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifiers_make_safe_folder_names() {
        assert_eq!(
            folder_name("Ada Lovelace_123_assignsubmission"),
            "Ada_Lovelace_123_assignsubmission"
        );
        assert_eq!(folder_name("../x"), "_.._x");
        assert_eq!(folder_name(".hidden"), "_.hidden");
        assert_eq!(folder_name("Élise"), "_lise");
        assert_eq!(strip_zip("bob.ZIP"), "bob");
        assert_eq!(strip_zip(".zip"), ".zip");
    }

    fn item(path: &str) -> Item {
        Item {
            path: path.split('/').map(String::from).collect(),
            at: super::super::tree::At::Disk(PathBuf::from(path)),
        }
    }

    #[test]
    fn the_course_folder_is_the_fullest_then_the_shallowest() {
        let items: Vec<Item> = [
            "notes.txt",
            "old/phong.sommets.glsl",
            "tp3/nuanceurs/phong.sommets.glsl",
            "tp3/nuanceurs/Phong.fragments.glsl",
            "copy/nuanceurs/phong.sommets.glsl",
            "copy/nuanceurs/phong.fragments.glsl",
            "__MACOSX/a/phong.sommets.glsl",
        ]
        .iter()
        .map(|p| item(p))
        .collect();
        assert_eq!(course_folder(&items).unwrap(), ["copy", "nuanceurs"]);
        assert_eq!(course_folder(&items[..3]).unwrap(), ["old"]);
        assert_eq!(course_folder(&items[..1]), None);
        assert_eq!(held(&items[..1], false), "it holds 1 file: notes.txt");
        assert_eq!(held(&[], false), "the entry is empty");
        let many: Vec<Item> = (0..7).map(|i| item(&format!("d/f{i}"))).collect();
        assert_eq!(
            held(&many, false),
            "it holds 7 files: d/f0, d/f1, d/f2, d/f3, d/f4, …"
        );
    }
}
