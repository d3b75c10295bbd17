//! Pictures written to files: `--out`, PNG or JPEG by its extension,
//! checked before any work, and F12's screenshots, PNG files in the
//! working directory named by the UTC time they were taken,
//! `lueur-YYYYMMDD-HHMMSS.png`, with `-2`, `-3`… added when that name is
//! taken. A picture is encoded into a temporary file beside its target and
//! renamed into place, so a failed write never leaves an empty or partial
//! file.

use std::path::{Path, PathBuf};

use anyhow::{Context as _, bail};
use image::{ColorType, ImageFormat};
use jiff::Timestamp;

/// The format a picture's name asks for: `.png`, or `.jpg`/`.jpeg` (the
/// alpha channel dropped), in any case.
fn format_of(path: &Path) -> anyhow::Result<ImageFormat> {
    let Some(ext) = path.extension().and_then(|e| e.to_str()) else {
        bail!(
            "--out {}: no extension; name a .png or .jpg file",
            path.display()
        );
    };
    match ext.to_ascii_lowercase().as_str() {
        "png" => Ok(ImageFormat::Png),
        "jpg" | "jpeg" => Ok(ImageFormat::Jpeg),
        _ => bail!(
            "--out {}: `.{ext}` is not a format the viewer writes; name a .png or .jpg file",
            path.display()
        ),
    }
}

/// Checks, before anything is rendered, that `path` names a format the
/// viewer writes, in a folder that exists, and is not itself a folder.
pub(crate) fn check_output(path: &Path) -> anyhow::Result<()> {
    format_of(path)?;
    if path.is_dir() {
        bail!("--out {}: is a folder", path.display());
    }
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => {
            bail!("--out {}: no such folder {}", path.display(), dir.display())
        }
        _ => Ok(()),
    }
}

/// Writes RGBA8 pixels (top row first) to `path` in the format its
/// extension names, through a temporary file beside it.
pub(crate) fn write_image(path: &Path, width: u32, height: u32, rgba: &[u8]) -> anyhow::Result<()> {
    let format = format_of(path)?;
    let name = path
        .file_name()
        .map_or_else(|| "picture".into(), |n| n.to_string_lossy().into_owned());
    let temporary = path.with_file_name(format!(".{name}.{}.part", std::process::id()));
    let written = match format {
        ImageFormat::Jpeg => {
            let rgb: Vec<u8> = rgba
                .chunks_exact(4)
                .flat_map(|p| [p[0], p[1], p[2]])
                .collect();
            image::save_buffer_with_format(&temporary, &rgb, width, height, ColorType::Rgb8, format)
        }
        _ => image::save_buffer_with_format(
            &temporary,
            rgba,
            width,
            height,
            ColorType::Rgba8,
            format,
        ),
    }
    .map_err(anyhow::Error::from)
    .and_then(|()| std::fs::rename(&temporary, path).map_err(anyhow::Error::from));
    if written.is_err() {
        let _ = std::fs::remove_file(&temporary);
    }
    written.with_context(|| format!("cannot write {}", path.display()))
}

/// `lueur-YYYYMMDD-HHMMSS.png`, the UTC time `at`, for a screenshot.
fn screenshot_name(at: Timestamp) -> String {
    at.strftime("lueur-%Y%m%d-%H%M%S.png").to_string()
}

/// A path in `dir` for a screenshot taken at `at` that does not exist yet.
fn new_screenshot_path(dir: &Path, at: Timestamp) -> PathBuf {
    let name = screenshot_name(at);
    let first = dir.join(&name);
    if !first.exists() {
        return first;
    }
    let stem = name.trim_end_matches(".png");
    (2..)
        .map(|n| dir.join(format!("{stem}-{n}.png")))
        .find(|p| !p.exists())
        .unwrap_or(first)
}

/// Writes RGBA8 pixels (top row first) as a new screenshot in the working
/// directory, says so on stderr, and returns its path.
pub(crate) fn save_screenshot(width: u32, height: u32, rgba: &[u8]) -> anyhow::Result<PathBuf> {
    let path = new_screenshot_path(Path::new(""), Timestamp::now());
    write_image(&path, width, height, rgba)?;
    eprintln!("viewer: screenshot written to {}", path.display());
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(unix_secs: i64) -> Timestamp {
        Timestamp::from_second(unix_secs).unwrap()
    }

    /// A folder of its own, removed on drop.
    struct Scratch(PathBuf);

    impl Scratch {
        fn new(tag: &str) -> Self {
            let dir =
                std::env::temp_dir().join(format!("lueur-shots-{}-{tag}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).unwrap();
            Self(dir)
        }

        fn names(&self) -> Vec<String> {
            let mut v: Vec<String> = std::fs::read_dir(&self.0)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            v.sort();
            v
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn screenshot_names_are_utc_timestamps() {
        assert_eq!(screenshot_name(at(0)), "lueur-19700101-000000.png");
        assert_eq!(
            screenshot_name(at(1_781_273_045)),
            "lueur-20260612-140405.png"
        );
    }

    #[test]
    fn a_taken_name_gets_a_number() {
        let dir = Scratch::new("numbers");
        let t = at(1_781_273_045);
        let first = new_screenshot_path(&dir.0, t);
        assert_eq!(first, dir.0.join("lueur-20260612-140405.png"));
        write_image(&first, 1, 1, &[0, 0, 0, 255]).unwrap();
        let second = new_screenshot_path(&dir.0, t);
        assert_eq!(second, dir.0.join("lueur-20260612-140405-2.png"));
        write_image(&second, 1, 1, &[0, 0, 0, 255]).unwrap();
        assert_eq!(
            new_screenshot_path(&dir.0, t),
            dir.0.join("lueur-20260612-140405-3.png")
        );
    }

    #[test]
    fn png_and_jpeg_are_written_whatever_the_case_of_their_extension() {
        let dir = Scratch::new("formats");
        let rgba = [200, 10, 10, 255].repeat(16 * 8);
        for name in ["a.png", "b.PNG", "c.jpg", "d.JPEG"] {
            write_image(&dir.0.join(name), 16, 8, &rgba).unwrap();
            let img = image::open(dir.0.join(name)).unwrap().to_rgb8();
            assert_eq!(img.dimensions(), (16, 8), "{name}");
            assert!(img.get_pixel(3, 3).0[0] > 150, "{name}");
        }
        assert_eq!(dir.names(), ["a.png", "b.PNG", "c.jpg", "d.JPEG"]);
    }

    #[test]
    fn unknown_formats_and_missing_folders_are_refused_before_any_work() {
        for (path, want) in [
            ("x.bmp", "`.bmp` is not a format"),
            ("x", "no extension"),
            ("/no/such/folder/x.png", "no such folder /no/such/folder"),
            ("/", "no extension"),
        ] {
            let e = check_output(Path::new(path)).unwrap_err().to_string();
            assert!(e.contains(want), "{path}: {e}");
        }
        let dir = Scratch::new("folder-target");
        let taken = dir.0.join("taken.png");
        std::fs::create_dir_all(&taken).unwrap();
        let e = check_output(&taken).unwrap_err().to_string();
        assert!(e.contains("is a folder"), "{e}");
        check_output(&dir.0.join("fine.jpg")).unwrap();
    }

    #[test]
    fn a_failed_write_leaves_no_file_behind() {
        let dir = Scratch::new("failed");
        // The rename onto a folder fails after the picture was encoded.
        let taken = dir.0.join("taken.png");
        std::fs::create_dir_all(taken.join("inside")).unwrap();
        assert!(write_image(&taken, 4, 4, &[0; 64]).is_err());
        assert_eq!(dir.names(), ["taken.png"]);
    }
}
