//! Screenshots: PNG files in the working directory named by the UTC time
//! they were taken, `lueur-YYYYMMDD-HHMMSS.png`, with `-2`, `-3`… added
//! when that name is taken.

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use jiff::Timestamp;

/// Writes RGBA8 pixels (top row first) as a PNG.
pub(crate) fn write_png(path: &Path, width: u32, height: u32, rgba: &[u8]) -> anyhow::Result<()> {
    image::save_buffer(path, rgba, width, height, image::ColorType::Rgba8)
        .with_context(|| format!("cannot write {}", path.display()))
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
    write_png(&path, width, height, rgba)?;
    eprintln!("viewer: screenshot written to {}", path.display());
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(unix_secs: i64) -> Timestamp {
        Timestamp::from_second(unix_secs).unwrap()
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
        let dir = std::env::temp_dir().join(format!("lueur-shots-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let t = at(1_781_273_045);
        let first = new_screenshot_path(&dir, t);
        assert_eq!(first, dir.join("lueur-20260612-140405.png"));
        write_png(&first, 1, 1, &[0, 0, 0, 255]).unwrap();
        let second = new_screenshot_path(&dir, t);
        assert_eq!(second, dir.join("lueur-20260612-140405-2.png"));
        write_png(&second, 1, 1, &[0, 0, 0, 255]).unwrap();
        assert_eq!(
            new_screenshot_path(&dir, t),
            dir.join("lueur-20260612-140405-3.png")
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
