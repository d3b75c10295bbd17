//! The zips of a class, read with the `zip` crate under lueur's limits:
//! an archive of at most [`MAX_ZIP_ENTRIES`] entries, a name that climbs
//! out with `..` or is absolute refused and named (never used as a path:
//! what is written takes the course's file names, checked again), an
//! entry read only up to its limit whatever its header says, and a link
//! stored in a zip never followed. Each problem is a sentence naming the
//! archive and the entry.

use std::fs::File;
use std::io::{Read, Write};
use std::path::Path;

use lueur_mesh::file::human_size;
use zip::ZipArchive;

/// Entries an archive may have: a student's whole TP with its build
/// folder has a few thousand; a class of 200 such, well under this.
pub const MAX_ZIP_ENTRIES: usize = 100_000;

/// Zips one inside another, the class's own counted: the class, the
/// student's TP, and two more levels of zips the student made.
pub const MAX_ZIP_DEPTH: usize = 4;

/// The largest zip inside a zip, uncompressed: it is copied out (under
/// the report's folder) to be read.
pub const MAX_NESTED_ZIP_BYTES: u64 = 1 << 30;

/// Bytes taken out of archives for one submission in all (its zips and
/// its shader files): what a zip of zips that each claim to be small can
/// make of itself is bounded here.
pub const MAX_SUBMISSION_BYTES: u64 = 2 << 30;

/// A name in an archive, checked: its path components, or why it is
/// refused.
pub fn entry_path(raw: &str) -> Result<Vec<String>, String> {
    // Windows tools store `\` between folders.
    let name = raw.replace('\\', "/");
    let drive =
        name.len() >= 2 && name.as_bytes()[1] == b':' && name.as_bytes()[0].is_ascii_alphabetic();
    if name.starts_with('/') || drive {
        return Err(format!("{raw}: an absolute name, refused"));
    }
    let mut parts = Vec::new();
    for part in name.split('/') {
        match part {
            "" | "." => {}
            ".." => return Err(format!("{raw}: the name climbs out with `..`, refused")),
            p if p.contains('\0') => return Err(format!("{raw}: a NUL in the name, refused")),
            p => parts.push(p.to_string()),
        }
    }
    Ok(parts)
}

/// One entry's name and kind, as the archive's directory lists it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Listed {
    /// Its index in the archive.
    pub index: usize,
    /// Its path components.
    pub path: Vec<String>,
    /// Whether it is a folder.
    pub folder: bool,
}

/// An open zip.
pub struct Archive {
    zip: ZipArchive<File>,
    /// How messages name it: its path in the submission.
    shown: String,
}

impl Archive {
    /// Opens the zip at `path`, named `shown` in messages.
    pub fn open(path: &Path, shown: &str) -> Result<Self, String> {
        let file = File::open(path).map_err(|e| format!("{shown}: cannot be opened: {e}"))?;
        let zip = ZipArchive::new(file)
            .map_err(|e| format!("{shown}: not a zip that can be read: {e}"))?;
        if zip.len() > MAX_ZIP_ENTRIES {
            return Err(format!(
                "{shown}: {} entries; at most {MAX_ZIP_ENTRIES} are read from a zip",
                zip.len()
            ));
        }
        Ok(Self {
            zip,
            shown: shown.to_string(),
        })
    }

    /// Every entry whose name is accepted, and a sentence for each that
    /// is refused, in the archive's order.
    pub fn list(&self) -> (Vec<Listed>, Vec<String>) {
        let mut listed = Vec::new();
        let mut refused = Vec::new();
        for index in 0..self.zip.len() {
            let Some(raw) = self.zip.name_for_index(index) else {
                continue;
            };
            match entry_path(raw) {
                Ok(path) if path.is_empty() => {}
                Ok(path) => listed.push(Listed {
                    index,
                    path,
                    folder: raw.ends_with('/') || raw.ends_with('\\'),
                }),
                Err(problem) => refused.push(format!("in {}: {problem}", self.shown)),
            }
        }
        (listed, refused)
    }

    /// Writes entry `index` to `out`, at most `limit` bytes of it (more
    /// is an error whatever the entry's header claimed), and returns the
    /// bytes written. A link stored in the zip is refused.
    pub fn copy(&mut self, index: usize, limit: u64, out: &mut impl Write) -> Result<u64, String> {
        let shown = self.shown.clone();
        let mut entry = self
            .zip
            .by_index(index)
            .map_err(|e| format!("in {shown}: entry {index} cannot be read: {e}"))?;
        let name = entry.name().to_string();
        let at = |what: String| format!("in {shown}: {name}: {what}");
        if entry.is_symlink() {
            return Err(at("a link, not followed".into()));
        }
        if entry.size() > limit {
            return Err(at(format!(
                "{} uncompressed, over the limit of {}",
                human_size(entry.size()),
                human_size(limit)
            )));
        }
        let copied = std::io::copy(&mut (&mut entry).take(limit + 1), out)
            .map_err(|e| at(format!("cannot be read: {e}")))?;
        if copied > limit {
            return Err(at(format!(
                "more than the limit of {} uncompressed (its header said {})",
                human_size(limit),
                human_size(entry.size())
            )));
        }
        Ok(copied)
    }

    /// Entry `index`, whole, if it has at most `limit` bytes.
    pub fn read(&mut self, index: usize, limit: u64) -> Result<Vec<u8>, String> {
        let mut bytes = Vec::new();
        self.copy(index, limit, &mut bytes)?;
        Ok(bytes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use zip::write::SimpleFileOptions;

    #[test]
    fn names_that_climb_out_or_are_absolute_are_refused() {
        assert_eq!(entry_path("a/b/c.glsl").unwrap(), ["a", "b", "c.glsl"]);
        assert_eq!(entry_path("a\\.\\b.glsl").unwrap(), ["a", "b.glsl"]);
        assert_eq!(entry_path("a/").unwrap(), ["a"]);
        for (name, word) in [
            ("../x.glsl", "climbs out"),
            ("a/../../x", "climbs out"),
            ("a\\..\\..\\x", "climbs out"),
            ("/etc/passwd", "absolute"),
            ("C:\\Windows\\x", "absolute"),
            ("c:x", "absolute"),
        ] {
            let e = entry_path(name).unwrap_err();
            assert!(e.starts_with(name) && e.contains(word), "{name}: {e}");
        }
    }

    #[test]
    fn entries_are_read_up_to_their_limit_and_refused_names_listed() {
        let dir = std::env::temp_dir().join(format!("lueur-archive-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.zip");
        let mut w = zip::ZipWriter::new(File::create(&path).unwrap());
        let options = SimpleFileOptions::default();
        w.add_directory("tp/", options).unwrap();
        w.start_file("tp/a.glsl", options).unwrap();
        w.write_all(&[b'x'; 100]).unwrap();
        w.start_file("../evil.glsl", options).unwrap();
        w.write_all(b"x").unwrap();
        w.finish().unwrap();

        let mut a = Archive::open(&path, "class.zip").unwrap();
        let (listed, refused) = a.list();
        assert_eq!(
            listed
                .iter()
                .map(|l| (l.path.join("/"), l.folder))
                .collect::<Vec<_>>(),
            [("tp".to_string(), true), ("tp/a.glsl".to_string(), false)]
        );
        assert_eq!(
            refused,
            ["in class.zip: ../evil.glsl: the name climbs out with `..`, refused"]
        );
        assert_eq!(a.read(listed[1].index, 100).unwrap().len(), 100);
        let e = a.read(listed[1].index, 99).unwrap_err();
        assert_eq!(
            e,
            "in class.zip: tp/a.glsl: 100 bytes uncompressed, over the limit of 99 bytes"
        );
        std::fs::write(dir.join("b.zip"), b"not a zip").unwrap();
        let e = Archive::open(&dir.join("b.zip"), "b.zip").err().unwrap();
        assert!(e.starts_with("b.zip: not a zip"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
