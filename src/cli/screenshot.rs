//! Screenshots: PNG files named by the UTC time they were taken, in the
//! working directory.

use std::path::{Path, PathBuf};

use anyhow::Context as _;

/// Writes RGBA8 pixels (top row first) as a PNG.
pub fn write_png(path: &Path, width: u32, height: u32, rgba: &[u8]) -> anyhow::Result<()> {
    image::save_buffer(path, rgba, width, height, image::ColorType::Rgba8)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// The civil date (year, month, day; proleptic Gregorian, UTC) of a
/// Unix time.
pub fn civil_date(unix_secs: u64) -> (i64, i64, i64) {
    let z = (unix_secs / 86_400) as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

/// `lueur-YYYYMMDD-HHMMSS.png` in UTC, for screenshots.
pub fn screenshot_name(unix_secs: u64) -> String {
    let (y, m, d) = civil_date(unix_secs);
    let secs = unix_secs % 86_400;
    format!(
        "lueur-{y:04}{m:02}{d:02}-{:02}{:02}{:02}.png",
        secs / 3600,
        secs / 60 % 60,
        secs % 60
    )
}

/// A screenshot path in the working directory that does not exist yet.
pub(crate) fn new_screenshot_path() -> PathBuf {
    let name = screenshot_name(now_secs());
    let first = PathBuf::from(&name);
    if !first.exists() {
        return first;
    }
    let stem = name.trim_end_matches(".png");
    (2..)
        .map(|n| PathBuf::from(format!("{stem}-{n}.png")))
        .find(|p| !p.exists())
        .unwrap_or(first)
}

fn now_secs() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn screenshot_names_are_utc_timestamps() {
        assert_eq!(screenshot_name(0), "lueur-19700101-000000.png");
        assert_eq!(screenshot_name(1_781_273_045), "lueur-20260612-140405.png");
    }
}
