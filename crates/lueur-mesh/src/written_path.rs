//! Paths as written inside the files users hand in (an MTL's texture
//! names, a scene file's textures, models and heightmaps), read the same
//! way whatever system wrote them and whatever system reads them: `/` and
//! `\` both separate, and `/…`, `\…`, a drive (`C:`, `C:\…`, `C:/…`) and a
//! share (`\\server\share\…`) are absolute. Plain text handling: it never
//! touches the file system, and its callers decide where to look.

use std::path::{Path, PathBuf};

/// A path read from a file, understood whichever system wrote it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum WrittenPath {
    /// Relative to the file that names it, with this system's separators
    /// (`textures\red.png` is `textures/red.png` on Unix). `..` is kept:
    /// it climbs as `../` does.
    Relative(PathBuf),
    /// Absolute, written on this machine or on another one.
    Absolute {
        /// The path as this system reads it, when it means something here:
        /// one from the root (`/home/…`) on Unix, one with a drive or a
        /// share (`C:\…`, `\\server\share\…`) on Windows.
        here: Option<PathBuf>,
        /// Its last component, to look for beside the file that names it;
        /// `None` when it names no file (`C:\`, `\\`, `/`, `…\..`).
        file_name: Option<PathBuf>,
    },
}

impl WrittenPath {
    /// Parses `text` as written in a file (never fails: every text is a
    /// path, if perhaps one that names nothing).
    pub fn parse(text: &str) -> WrittenPath {
        let bytes = text.as_bytes();
        let drive = bytes.len() >= 2 && bytes[0].is_ascii_alphabetic() && bytes[1] == b':';
        let from_root = text.starts_with(['/', '\\']);
        let rest = if drive { &text[2..] } else { text };
        let parts: Vec<&str> = rest
            .split(['/', '\\'])
            .filter(|p| !p.is_empty() && *p != ".")
            .collect();
        if !drive && !from_root {
            return WrittenPath::Relative(parts.iter().collect());
        }
        let here = if cfg!(windows) {
            Path::new(text).is_absolute().then(|| PathBuf::from(text))
        } else {
            // A leading `\` is the root of a Windows drive or share.
            text.starts_with('/')
                .then(|| std::iter::once("/").chain(parts.iter().copied()).collect())
        };
        let file_name = parts
            .last()
            .filter(|p| **p != "..")
            .map(|p| PathBuf::from(*p));
        WrittenPath::Absolute { here, file_name }
    }

    /// Where to look for it, in order, given the folders the file that
    /// names it is looked for in: a relative path in each folder; an
    /// absolute one where it is, when it means something here, then its
    /// file name in each folder. Empty for an absolute path that names no
    /// file and means nothing here.
    pub fn candidates(&self, dirs: &[PathBuf]) -> Vec<PathBuf> {
        match self {
            WrittenPath::Relative(path) => dirs.iter().map(|d| d.join(path)).collect(),
            WrittenPath::Absolute { here, file_name } => here
                .iter()
                .cloned()
                .chain(
                    file_name
                        .iter()
                        .flat_map(|name| dirs.iter().map(move |d| d.join(name))),
                )
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn relative(text: &str) -> PathBuf {
        match WrittenPath::parse(text) {
            WrittenPath::Relative(p) => p,
            other => panic!("{text:?} should be relative: {other:?}"),
        }
    }

    /// `(here, file_name)` of an absolute path.
    fn absolute(text: &str) -> (Option<PathBuf>, Option<PathBuf>) {
        match WrittenPath::parse(text) {
            WrittenPath::Absolute { here, file_name } => (here, file_name),
            other => panic!("{text:?} should be absolute: {other:?}"),
        }
    }

    fn name(text: &str) -> Option<PathBuf> {
        absolute(text).1
    }

    #[test]
    fn backslashes_separate_relative_paths() {
        assert_eq!(relative(r"textures\red.png"), Path::new("textures/red.png"));
        assert_eq!(relative("textures/red.png"), Path::new("textures/red.png"));
        assert_eq!(relative(r"a/b\c.png"), Path::new("a/b/c.png"));
        assert_eq!(relative(r"a\\b//c.png"), Path::new("a/b/c.png"));
        assert_eq!(relative(r".\tex\.\red.png"), Path::new("tex/red.png"));
        assert_eq!(relative("red.png"), Path::new("red.png"));
        assert_eq!(relative("my red.png"), Path::new("my red.png"));
        assert_eq!(
            relative(r"étudiant\tp3\rouge.png"),
            Path::new("étudiant/tp3/rouge.png")
        );
    }

    #[test]
    fn climbing_out_is_kept_as_written() {
        assert_eq!(relative(r"..\..\x.png"), Path::new("../../x.png"));
        assert_eq!(relative(r"..\..\x.png"), relative("../../x.png"));
        assert_eq!(relative(r"tex\..\x.png"), Path::new("tex/../x.png"));
    }

    #[test]
    fn a_trailing_separator_or_nothing_at_all_is_a_relative_folder() {
        assert_eq!(relative(r"textures\"), Path::new("textures"));
        assert_eq!(relative(""), Path::new(""));
        assert_eq!(relative("."), Path::new(""));
        // A colon after more than one letter is no drive.
        assert_eq!(relative("ab:c.png"), Path::new("ab:c.png"));
        assert_eq!(relative("1:x.png"), Path::new("1:x.png"));
    }

    #[test]
    fn drives_and_shares_are_absolute_and_keep_their_file_name() {
        for text in [
            r"C:\Users\étudiant\tp3\red.png",
            "C:/Users/x/red.png",
            r"c:\Users/x\red.png",
            r"\\server\share\tp3\red.png",
            "//server/share/red.png",
            r"\Users\x\red.png",
            "C:red.png",
            "/home/someone/red.png",
            r"/home/someone\red.png",
        ] {
            assert_eq!(name(text), Some(PathBuf::from("red.png")), "{text}");
        }
        assert_eq!(name(r"C:\tp3\textures\"), Some(PathBuf::from("textures")));
    }

    #[test]
    fn absolute_paths_that_name_no_file() {
        for text in ["C:", r"C:\", "C:/", r"\\", r"\", "/", r"C:\tp\..", r"\\.\"] {
            assert_eq!(name(text), None, "{text}");
        }
    }

    #[test]
    fn only_paths_meaningful_here_are_kept_as_given() {
        if cfg!(windows) {
            assert!(absolute(r"C:\x\red.png").0.is_some());
            assert!(absolute(r"\\server\share\red.png").0.is_some());
            assert_eq!(absolute("/home/x/red.png").0, None);
        } else {
            assert_eq!(
                absolute("/home/x/red.png").0,
                Some(PathBuf::from("/home/x/red.png"))
            );
            assert_eq!(
                absolute(r"/home/x\tp\red.png").0,
                Some(PathBuf::from("/home/x/tp/red.png"))
            );
            assert_eq!(absolute("/").0, Some(PathBuf::from("/")));
            for text in [
                r"C:\x\red.png",
                "C:/x/red.png",
                r"\\server\share\red.png",
                r"\x",
            ] {
                assert_eq!(absolute(text).0, None, "{text}");
            }
        }
    }

    #[test]
    fn candidates_follow_the_folders_in_order() {
        let dirs = [PathBuf::from("scene"), PathBuf::from("assets")];
        assert_eq!(
            WrittenPath::parse(r"textures\checkerboard.png").candidates(&dirs),
            [
                PathBuf::from("scene/textures/checkerboard.png"),
                PathBuf::from("assets/textures/checkerboard.png")
            ]
        );
        if !cfg!(windows) {
            assert_eq!(
                WrittenPath::parse(r"C:\Users\x\red.png").candidates(&dirs),
                [
                    PathBuf::from("scene/red.png"),
                    PathBuf::from("assets/red.png")
                ]
            );
            assert!(WrittenPath::parse(r"C:\").candidates(&dirs).is_empty());
            assert_eq!(
                WrittenPath::parse("/home/x/red.png").candidates(&dirs[..1]),
                [
                    PathBuf::from("/home/x/red.png"),
                    PathBuf::from("scene/red.png")
                ]
            );
        }
    }
}
