//! The one way lueur reads a file: only a regular file (not a folder, a
//! device such as `/dev/zero`, a FIFO or a socket, which could block or
//! never end), whose size is checked against a limit before anything is
//! read, and whose read is bounded by that limit even if the file grows
//! meanwhile. Each refusal is a [`FileError`] naming the file and the
//! reason. Depends on `std` only.

use std::fmt;
use std::fs::File;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Why a file was not read.
#[derive(Debug)]
pub enum FileProblem {
    /// Nothing exists at the path.
    NotFound,
    /// The path is a folder.
    Folder,
    /// The path is a device, a FIFO or a socket.
    NotRegular,
    /// The file is larger than the limit.
    TooLarge {
        /// Its size, in bytes.
        size: u64,
        /// The limit, in bytes.
        limit: u64,
    },
    /// The file grew past the limit while it was read.
    Grew {
        /// The limit, in bytes.
        limit: u64,
    },
    /// The file is not UTF-8 text where text is expected.
    NotText,
    /// The system refused (permissions, I/O error).
    Io(std::io::Error),
}

impl fmt::Display for FileProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFound => write!(f, "no such file"),
            Self::Folder => write!(f, "is a folder, not a file"),
            Self::NotRegular => write!(
                f,
                "is not a regular file (a device, a FIFO or a socket): only regular files are read"
            ),
            Self::TooLarge { size, limit } => write!(
                f,
                "is {}; at most {} is read from such a file",
                human_size(*size),
                human_size(*limit)
            ),
            Self::Grew { limit } => write!(
                f,
                "grew past {} while it was read; at most that is read from such a file",
                human_size(*limit)
            ),
            Self::NotText => write!(f, "is not UTF-8 text"),
            Self::Io(e) => write!(f, "cannot be read: {e}"),
        }
    }
}

/// A file that was not read, and why.
#[derive(Debug)]
pub struct FileError {
    /// The file, as given.
    pub path: PathBuf,
    /// Why.
    pub problem: FileProblem,
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.problem)
    }
}

impl std::error::Error for FileError {}

/// `bytes` for a message: `512 MiB`, `3.0 GiB`, `12 bytes`.
pub fn human_size(bytes: u64) -> String {
    const KIB: u64 = 1 << 10;
    const MIB: u64 = 1 << 20;
    const GIB: u64 = 1 << 30;
    let unit = |u: u64, name: &str| {
        if bytes % u == 0 {
            format!("{} {name}", bytes / u)
        } else {
            format!("{:.1} {name}", bytes as f64 / u as f64)
        }
    };
    match bytes {
        b if b >= GIB => unit(GIB, "GiB"),
        b if b >= MIB => unit(MIB, "MiB"),
        b if b >= KIB => unit(KIB, "KiB"),
        b => format!("{b} bytes"),
    }
}

fn error(path: &Path, problem: FileProblem) -> FileError {
    FileError {
        path: path.to_owned(),
        problem,
    }
}

fn io_problem(e: std::io::Error) -> FileProblem {
    if e.kind() == std::io::ErrorKind::NotFound {
        FileProblem::NotFound
    } else {
        FileProblem::Io(e)
    }
}

/// The kind of what `metadata` describes, as a problem if it is not a
/// regular file of at most `limit` bytes.
fn check_metadata(metadata: &std::fs::Metadata, limit: u64) -> Result<u64, FileProblem> {
    if metadata.is_dir() {
        return Err(FileProblem::Folder);
    }
    if !metadata.is_file() {
        return Err(FileProblem::NotRegular);
    }
    let size = metadata.len();
    if size > limit {
        return Err(FileProblem::TooLarge { size, limit });
    }
    Ok(size)
}

/// Checks, without opening it, that `path` is a regular file (links
/// followed) of at most `limit` bytes, and returns its size.
pub fn check_file(path: &Path, limit: u64) -> Result<u64, FileError> {
    let metadata = std::fs::metadata(path).map_err(|e| error(path, io_problem(e)))?;
    check_metadata(&metadata, limit).map_err(|p| error(path, p))
}

/// Reads at most `limit` bytes from `reader`; more is an error.
fn read_bounded(reader: impl Read, limit: u64, capacity: u64) -> Result<Vec<u8>, FileProblem> {
    let mut bytes = Vec::with_capacity(capacity.min(limit) as usize);
    reader
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(FileProblem::Io)?;
    if bytes.len() as u64 > limit {
        return Err(FileProblem::Grew { limit });
    }
    Ok(bytes)
}

/// Reads the regular file `path` whole, if it has at most `limit` bytes.
/// Its kind and size are checked before it is opened, checked again on
/// the opened file, and the read stops at `limit` bytes whatever the file
/// does meanwhile.
pub fn read_file(path: &Path, limit: u64) -> Result<Vec<u8>, FileError> {
    check_file(path, limit)?;
    let file = File::open(path).map_err(|e| error(path, io_problem(e)))?;
    let metadata = file
        .metadata()
        .map_err(|e| error(path, FileProblem::Io(e)))?;
    let size = check_metadata(&metadata, limit).map_err(|p| error(path, p))?;
    read_bounded(file, limit, size).map_err(|p| error(path, p))
}

/// [`read_file`] for UTF-8 text.
pub fn read_text(path: &Path, limit: u64) -> Result<String, FileError> {
    String::from_utf8(read_file(path, limit)?).map_err(|_| error(path, FileProblem::NotText))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A folder of its own, removed on drop.
    struct Scratch(PathBuf);

    impl Scratch {
        fn new(tag: &str) -> Self {
            let p = std::env::temp_dir().join(format!("lueur-file-{}-{tag}", std::process::id()));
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

    #[test]
    fn a_small_regular_file_is_read_whole() {
        let s = Scratch::new("small");
        let p = s.0.join("a.txt");
        std::fs::write(&p, "hello").unwrap();
        assert_eq!(read_text(&p, 5).unwrap(), "hello");
        let e = read_file(&p, 4).unwrap_err();
        assert!(matches!(
            e.problem,
            FileProblem::TooLarge { size: 5, limit: 4 }
        ));
        assert!(
            e.to_string().contains("a.txt: is 5 bytes; at most 4 bytes"),
            "{e}"
        );
        std::fs::write(&p, [0xff, 0xfe]).unwrap();
        assert!(matches!(
            read_text(&p, 9).unwrap_err().problem,
            FileProblem::NotText
        ));
    }

    #[test]
    fn folders_devices_and_fifos_are_refused_without_reading() {
        let s = Scratch::new("kinds");
        let e = read_file(&s.0, 1 << 20).unwrap_err();
        assert!(matches!(e.problem, FileProblem::Folder), "{e}");
        for device in ["/dev/zero", "/dev/null"] {
            let e = read_file(Path::new(device), 1 << 20).unwrap_err();
            assert!(
                matches!(e.problem, FileProblem::NotRegular),
                "{device}: {e}"
            );
        }
        let fifo = s.0.join("pipe");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .is_ok_and(|st| st.success());
        assert!(made, "mkfifo");
        // Opening a FIFO that nobody writes to would block forever.
        let e = read_file(&fifo, 1 << 20).unwrap_err();
        assert!(matches!(e.problem, FileProblem::NotRegular), "{e}");
        assert!(e.to_string().contains("not a regular file"), "{e}");
        let e = read_file(&s.0.join("missing"), 1).unwrap_err();
        assert!(matches!(e.problem, FileProblem::NotFound), "{e}");
    }

    #[test]
    fn a_sparse_file_of_gigabytes_is_refused_by_its_size() {
        let s = Scratch::new("sparse");
        let p = s.0.join("big.obj");
        File::create(&p).unwrap().set_len(5 << 30).unwrap();
        let e = read_file(&p, 512 << 20).unwrap_err();
        assert!(
            e.to_string()
                .ends_with("is 5 GiB; at most 512 MiB is read from such a file"),
            "{e}"
        );
        assert_eq!(check_file(&p, 6 << 30).unwrap(), 5 << 30);
    }

    #[test]
    fn a_read_stops_at_the_limit_whatever_the_source_does() {
        let endless = std::io::repeat(7);
        assert!(matches!(
            read_bounded(endless, 1000, 0),
            Err(FileProblem::Grew { limit: 1000 })
        ));
        assert_eq!(read_bounded(&[1u8, 2, 3][..], 3, 3).unwrap(), [1, 2, 3]);
    }

    #[test]
    fn sizes_read_as_people_write_them() {
        assert_eq!(human_size(12), "12 bytes");
        assert_eq!(human_size(16 << 20), "16 MiB");
        assert_eq!(human_size(3 << 29), "1.5 GiB");
    }
}
