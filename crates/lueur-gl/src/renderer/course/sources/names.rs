//! Where the course's files are in a folder as a student left it: a file
//! whose name differs only in letter case is the course's file (Windows,
//! where students work, finds it); an absent file's near names are
//! offered (`phong.sommet.glsl`, `phong.vert.glsl`, `phong.sommets.glsl.txt`);
//! and a folder that is not a course folder says why in one line, and
//! where the course's files are when they sit a level or two below.
//! Depends on `std` only: no GL.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::COURSE_FILES;

/// Largest edit distance between an absent file's name and a name
/// offered for it: a letter left out, swapped or doubled.
const CLOSE_EDITS: usize = 2;

/// Folders looked at per level below a folder without course files: the
/// hint is for a course's own tree, not for a home folder.
const FOLDERS_LOOKED_AT: usize = 100;

/// The names in `dir` that are not folders (UTF-8 names only: the
/// course's are ASCII), sorted; none when it cannot be listed.
pub(super) fn listing(dir: &Path) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut names: Vec<String> = entries
        .filter_map(Result::ok)
        .filter(|e| e.file_type().is_ok_and(|t| !t.is_dir()))
        .filter_map(|e| e.file_name().into_string().ok())
        .collect();
    names.sort();
    names
}

/// The name on disk of the course file `name` in `dir`, whose names are
/// `listing`: itself, or else a name differing only in letter case.
pub(super) fn locate(dir: &Path, name: &str, listing: &[String]) -> Option<String> {
    if listing.iter().any(|n| n == name) {
        return Some(name.to_string());
    }
    let lower = name.to_lowercase();
    if let Some(variant) = listing.iter().find(|n| n.to_lowercase() == lower) {
        return Some(variant.clone());
    }
    // Not listed but there: a folder of that name, refused when read.
    dir.join(name)
        .symlink_metadata()
        .is_ok()
        .then(|| name.to_string())
}

/// The names of `listing` a student may have meant for the absent course
/// file `name`: a close spelling, another `*.glsl` with the same first
/// word, or the name with an extension added (Windows hides `.txt`).
/// The course's own files are never offered for one another.
pub(super) fn similar(name: &str, listing: &[String]) -> Vec<String> {
    let lower = name.to_lowercase();
    let first_word = |n: &str| n.split('.').next().unwrap_or_default().to_string();
    listing
        .iter()
        .filter(|n| {
            let l = n.to_lowercase();
            if COURSE_FILES.iter().any(|f| *f == l) {
                return false;
            }
            edit_distance(&l, &lower) <= CLOSE_EDITS
                || (l.ends_with(".glsl") && first_word(&l) == first_word(&lower))
                || l.strip_prefix(&lower)
                    .is_some_and(|ext| ext.starts_with('.'))
        })
        .cloned()
        .collect()
}

/// Levenshtein distance, by characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (diagonal + usize::from(ca != *cb))
                .min(above + 1)
                .min(row[j] + 1);
            diagonal = above;
        }
    }
    row[b.len()]
}

fn holds_course_file(dir: &Path) -> bool {
    let names = listing(dir);
    COURSE_FILES
        .iter()
        .filter_map(|f| locate(dir, f, &names))
        .any(|n| !dir.join(n).is_dir())
}

/// The folders in `dir`, sorted, hidden ones left out.
fn subfolders(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut folders: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    folders.sort();
    folders.truncate(FOLDERS_LOOKED_AT);
    folders
}

/// The first folder one level below `dir`, or else two, that holds a
/// course file.
fn course_folder_below(dir: &Path) -> Option<PathBuf> {
    let children = subfolders(dir);
    if let Some(found) = children.iter().find(|c| holds_course_file(c)) {
        return Some(found.clone());
    }
    children
        .iter()
        .flat_map(|c| subfolders(c))
        .find(|g| holds_course_file(g))
}

/// Why `dir` cannot be graded or drawn with, in one line that starts with
/// it, or `None` when it is a folder holding at least one course file
/// (under its name or one differing in case). When the files are a level
/// or two below (`TP3/nuanceurs/`), the line names that folder.
pub fn course_folder_problem(dir: &Path) -> Option<String> {
    let shown = dir.display();
    match std::fs::metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Some(format!("{shown}: no such folder"));
        }
        Err(e) => return Some(format!("{shown}: cannot be read: {e}")),
        Ok(m) if !m.is_dir() => return Some(format!("{shown}: not a folder")),
        Ok(_) => {}
    }
    if holds_course_file(dir) {
        return None;
    }
    let mut problem = format!(
        "{shown}: no course shader there (expected {})",
        COURSE_FILES.join(", ")
    );
    if let Some(below) = course_folder_below(dir) {
        let _ = write!(
            problem,
            "; they are in {}: give that folder",
            below.display()
        );
    }
    Some(problem)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A folder of its own, removed on drop.
    struct Scratch(PathBuf);

    impl Scratch {
        fn new(tag: &str) -> Self {
            let p = std::env::temp_dir()
                .join(format!("lueur-course-names-{tag}-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&p);
            std::fs::create_dir_all(&p).unwrap();
            Self(p)
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn distances_count_letters() {
        assert_eq!(edit_distance("phong", "phong"), 0);
        assert_eq!(edit_distance("phong.sommet.glsl", "phong.sommets.glsl"), 1);
        assert_eq!(edit_distance("phnog", "phong"), 2);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("tess.ctrl.glsl", "tess.eval.glsl"), 3);
    }

    #[test]
    fn near_names_are_offered_and_the_course_files_never() {
        let listing = names(&[
            "Phong.sommet.glsl",
            "phong.vert.glsl",
            "phong.sommets.glsl.txt",
            "phong.fragments.glsl",
            "gouraud.sommets.glsl",
            "notes.txt",
        ]);
        assert_eq!(
            similar("phong.sommets.glsl", &listing),
            [
                "Phong.sommet.glsl",
                "phong.vert.glsl",
                "phong.sommets.glsl.txt"
            ]
        );
        assert!(similar("tess.eval.glsl", &listing).is_empty());
    }

    #[test]
    fn a_name_differing_in_case_is_located() {
        let listing = names(&["PHONG.Sommets.glsl"]);
        let dir = Path::new("/nonexistent");
        assert_eq!(
            locate(dir, "phong.sommets.glsl", &listing).as_deref(),
            Some("PHONG.Sommets.glsl")
        );
        assert_eq!(locate(dir, "gouraud.sommets.glsl", &listing), None);
        let both = names(&["Phong.sommets.glsl", "phong.sommets.glsl"]);
        assert_eq!(
            locate(dir, "phong.sommets.glsl", &both).as_deref(),
            Some("phong.sommets.glsl"),
            "the exact name first"
        );
    }

    #[test]
    fn a_course_folder_has_no_problem_and_others_say_why() {
        let s = Scratch::new("problems");
        let root = &s.0;
        let shown = root.display().to_string();
        assert_eq!(
            course_folder_problem(root).unwrap(),
            format!(
                "{shown}: no course shader there (expected gouraud.sommets.glsl, \
                 gouraud.fragments.glsl, phong.sommets.glsl, phong.fragments.glsl, \
                 tess.sommets.glsl, tess.ctrl.glsl, tess.eval.glsl, tess.fragments.glsl)"
            ),
            "an empty folder"
        );

        let gone = root.join("gone");
        assert_eq!(
            course_folder_problem(&gone).unwrap(),
            format!("{}: no such folder", gone.display())
        );
        let file = root.join("phong.sommets.glsl.zip");
        std::fs::write(&file, "PK").unwrap();
        assert_eq!(
            course_folder_problem(&file).unwrap(),
            format!("{}: not a folder", file.display())
        );

        // Two levels down, and a sibling without course files before it.
        let deep = root.join("TP3").join("nuanceurs");
        std::fs::create_dir_all(&deep).unwrap();
        std::fs::create_dir_all(root.join("A-images")).unwrap();
        std::fs::write(deep.join("tess.eval.glsl"), "").unwrap();
        let p = course_folder_problem(root).unwrap();
        assert!(
            p.ends_with(&format!(
                "; they are in {}: give that folder",
                deep.display()
            )),
            "{p}"
        );
        assert!(
            p.starts_with(&format!("{shown}: no course shader there")),
            "{p}"
        );
        assert_eq!(course_folder_problem(&deep), None);

        // One level down wins over two.
        let near = root.join("nuanceurs");
        std::fs::create_dir_all(&near).unwrap();
        std::fs::write(near.join("Gouraud.Sommets.glsl"), "#version 410\n").unwrap();
        let p = course_folder_problem(root).unwrap();
        assert!(
            p.ends_with(&format!(
                "; they are in {}: give that folder",
                near.display()
            )),
            "{p}"
        );
        assert_eq!(
            course_folder_problem(&near),
            None,
            "a name in another case counts"
        );

        // Three levels down is not looked for.
        let s3 = Scratch::new("three");
        let far = s3.0.join("a").join("b").join("c");
        std::fs::create_dir_all(&far).unwrap();
        std::fs::write(far.join("phong.sommets.glsl"), "").unwrap();
        assert!(
            !course_folder_problem(&s3.0)
                .unwrap()
                .contains("they are in")
        );
    }
}
