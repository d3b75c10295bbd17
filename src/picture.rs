//! Picture comparison: an actual picture against an expected one, pixel
//! by pixel, in linear RGB. The system tests, the bench and the shader
//! grader all measure pictures with it, so a bound means the same thing
//! everywhere.
//!
//! A [`Picture`] is what was drawn (from an RGBA8 read-back, a float
//! target or a PNG); an [`Expected`] is what should have been drawn, with
//! `None` where nothing is expected (outside a mask, pixels a CPU
//! reference does not model). [`compare`] gives a [`Comparison`]: the
//! mean, RMSE, 99th percentile and largest error over every R, G and B
//! sample, and how many pixels have a channel beyond a tolerance.
//! [`Limits`] states the bounds a test holds a comparison to, and
//! [`write_pngs`] writes the actual, expected and difference pictures to
//! look at when one fails. Pure Rust: no OpenGL here.

use std::path::{Path, PathBuf};

/// One 8-bit step of a channel in [0, 1].
pub const STEP: f32 = 1.0 / 255.0;

/// How much brighter the difference picture is than the error, so that a
/// few 8-bit steps are visible.
pub const DIFF_GAIN: f32 = 10.0;

/// Colour of the expected picture where nothing is expected.
const NOTHING_EXPECTED: [u8; 4] = [255, 0, 255, 255];

/// What can go wrong building, comparing or saving pictures.
#[derive(Debug, thiserror::Error)]
pub enum PictureError {
    /// The pixel list does not hold `width × height` pixels.
    #[error("{width}×{height} picture given {len} pixels")]
    Length {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
        /// Pixels given.
        len: usize,
    },
    /// The two pictures of a comparison differ in size.
    #[error("actual picture is {}×{}, expected {}×{}", actual.0, actual.1, expected.0, expected.1)]
    Size {
        /// Width and height of the actual picture.
        actual: (u32, u32),
        /// Width and height of the expected picture.
        expected: (u32, u32),
    },
    /// A mask that does not have one entry per pixel.
    #[error("mask of {len} entries for {pixels} pixels")]
    Mask {
        /// Entries in the mask.
        len: usize,
        /// Pixels in the picture.
        pixels: usize,
    },
    /// A picture file that cannot be read.
    #[error("cannot read {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// What the decoder said.
        source: image::ImageError,
    },
    /// A picture file that cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// What the encoder said.
        source: image::ImageError,
    },
}

/// A picture: linear RGB in [0, 1] (lueur lights the stored values
/// directly, so the framebuffer holds linear values), top row first.
#[derive(Clone, Debug, PartialEq)]
pub struct Picture {
    width: u32,
    height: u32,
    rgb: Vec<[f32; 3]>,
}

fn check_len(width: u32, height: u32, len: usize) -> Result<(), PictureError> {
    if len == width as usize * height as usize {
        Ok(())
    } else {
        Err(PictureError::Length { width, height, len })
    }
}

fn to_byte(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

fn save_rgba8(path: &Path, width: u32, height: u32, px: &[u8]) -> Result<(), PictureError> {
    image::save_buffer(path, px, width, height, image::ColorType::Rgba8).map_err(|source| {
        PictureError::Write {
            path: path.to_path_buf(),
            source,
        }
    })
}

impl Picture {
    /// A picture of `width × height` RGB pixels.
    pub fn new(width: u32, height: u32, rgb: Vec<[f32; 3]>) -> Result<Self, PictureError> {
        check_len(width, height, rgb.len())?;
        Ok(Self { width, height, rgb })
    }

    /// A picture from RGBA8 bytes (alpha ignored), as `glReadPixels` or
    /// a PNG gives them.
    pub fn from_rgba8(width: u32, height: u32, bytes: &[u8]) -> Result<Self, PictureError> {
        check_len(width, height, bytes.len() / 4)?;
        let rgb = bytes
            .chunks_exact(4)
            .map(|c| [c[0], c[1], c[2]].map(|v| f32::from(v) / 255.0))
            .collect();
        Self::new(width, height, rgb)
    }

    /// A picture from RGBA float pixels (alpha ignored), as a float
    /// target gives them.
    pub fn from_rgba_f32(width: u32, height: u32, px: &[[f32; 4]]) -> Result<Self, PictureError> {
        Self::new(
            width,
            height,
            px.iter().map(|p| [p[0], p[1], p[2]]).collect(),
        )
    }

    /// Reads a PNG (or any format the `image` crate was built with).
    pub fn load(path: &Path) -> Result<Self, PictureError> {
        let img = image::open(path)
            .map_err(|source| PictureError::Read {
                path: path.to_path_buf(),
                source,
            })?
            .to_rgba8();
        Self::from_rgba8(img.width(), img.height(), img.as_raw())
    }

    /// Writes the picture as an RGBA8 PNG, each channel rounded to the
    /// nearest 8-bit step.
    pub fn save(&self, path: &Path) -> Result<(), PictureError> {
        save_rgba8(path, self.width, self.height, &self.to_rgba8())
    }

    /// The picture as RGBA8 bytes, opaque.
    pub fn to_rgba8(&self) -> Vec<u8> {
        self.rgb
            .iter()
            .flat_map(|p| [to_byte(p[0]), to_byte(p[1]), to_byte(p[2]), 255])
            .collect()
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The pixels, top row first.
    pub fn rgb(&self) -> &[[f32; 3]] {
        &self.rgb
    }
}

/// What a picture should be: an expected colour per pixel, or `None`
/// where nothing is expected and the pixel is not compared.
#[derive(Clone, Debug, PartialEq)]
pub struct Expected {
    width: u32,
    height: u32,
    rgb: Vec<Option<[f32; 3]>>,
}

impl Expected {
    /// Expects every pixel of `picture`.
    pub fn all(picture: &Picture) -> Self {
        Self {
            width: picture.width,
            height: picture.height,
            rgb: picture.rgb.iter().copied().map(Some).collect(),
        }
    }

    /// Expects `picture` where `mask` is true (pixels an object covers,
    /// pixels off an edge).
    pub fn masked(picture: &Picture, mask: &[bool]) -> Result<Self, PictureError> {
        if mask.len() != picture.rgb.len() {
            return Err(PictureError::Mask {
                len: mask.len(),
                pixels: picture.rgb.len(),
            });
        }
        Ok(Self {
            width: picture.width,
            height: picture.height,
            rgb: picture
                .rgb
                .iter()
                .zip(mask)
                .map(|(&p, &m)| m.then_some(p))
                .collect(),
        })
    }

    /// An expected colour or `None` per pixel, top row first.
    pub fn new(width: u32, height: u32, rgb: Vec<Option<[f32; 3]>>) -> Result<Self, PictureError> {
        check_len(width, height, rgb.len())?;
        Ok(Self { width, height, rgb })
    }

    /// Like [`Expected::new`] from RGBA pixels (alpha ignored), as a CPU
    /// reference of a lighting formula gives them.
    pub fn from_rgba(
        width: u32,
        height: u32,
        px: &[Option<[f32; 4]>],
    ) -> Result<Self, PictureError> {
        let rgb = px.iter().map(|p| p.map(|p| [p[0], p[1], p[2]])).collect();
        Self::new(width, height, rgb)
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The expected pixels, top row first.
    pub fn rgb(&self) -> &[Option<[f32; 3]>] {
        &self.rgb
    }

    /// The expected picture as RGBA8 bytes, magenta where nothing is
    /// expected.
    pub fn to_rgba8(&self) -> Vec<u8> {
        self.rgb
            .iter()
            .flat_map(|p| match p {
                Some(p) => [to_byte(p[0]), to_byte(p[1]), to_byte(p[2]), 255],
                None => NOTHING_EXPECTED,
            })
            .collect()
    }
}

/// Statistics of absolute errors: of picture channels, or of any other
/// measured distance (the bench's terrain heights).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ErrorStats {
    /// Mean absolute error.
    pub mean: f64,
    /// Root of the mean squared error.
    pub rmse: f64,
    /// 99th percentile (nearest rank) of the absolute error.
    pub p99: f64,
    /// Largest absolute error.
    pub max: f64,
}

impl ErrorStats {
    /// The statistics of a list of absolute errors (all zero when empty).
    pub fn of(mut errors: Vec<f32>) -> Self {
        if errors.is_empty() {
            return Self::default();
        }
        let n = errors.len() as f64;
        let (sum, sq) = errors.iter().fold((0.0f64, 0.0f64), |(s, q), &e| {
            let e = f64::from(e);
            (s + e, q + e * e)
        });
        let rank = (errors.len() * 99).div_ceil(100).max(1) - 1;
        let (_, p99, _) = errors.select_nth_unstable_by(rank, f32::total_cmp);
        let p99 = f64::from(*p99);
        let max = errors.iter().copied().fold(0.0f32, f32::max);
        Self {
            mean: sum / n,
            rmse: (sq / n).sqrt(),
            p99,
            max: f64::from(max),
        }
    }
}

/// How far an actual picture is from the expected one.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Comparison {
    /// Pixels compared (those with an expected colour).
    pub pixels: usize,
    /// The error over each of R, G and B of each compared pixel.
    pub error: ErrorStats,
    /// The per-pixel tolerance [`Comparison::beyond`] counts against.
    pub tolerance: f32,
    /// Compared pixels with a channel error above the tolerance.
    pub beyond: usize,
}

impl Comparison {
    /// Fraction of the compared pixels beyond the tolerance (0 when none
    /// was compared: [`Limits::min_pixels`] catches that).
    pub fn beyond_fraction(&self) -> f64 {
        if self.pixels == 0 {
            0.0
        } else {
            self.beyond as f64 / self.pixels as f64
        }
    }

    /// The largest channel error, in 8-bit steps.
    pub fn max_steps(&self) -> f64 {
        self.error.max * 255.0
    }
}

impl std::fmt::Display for Comparison {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let e = &self.error;
        write!(
            f,
            "{} pixels, mean {:.2}, p99 {:.2}, max {:.2} (8-bit steps), {} ({:.3} %) beyond {:.2}",
            self.pixels,
            e.mean * 255.0,
            e.p99 * 255.0,
            e.max * 255.0,
            self.beyond,
            100.0 * self.beyond_fraction(),
            self.tolerance * 255.0,
        )
    }
}

/// Compares `actual` with `expected` wherever a colour is expected,
/// counting pixels whose largest channel error is above `tolerance`.
pub fn compare(
    actual: &Picture,
    expected: &Expected,
    tolerance: f32,
) -> Result<Comparison, PictureError> {
    if (actual.width, actual.height) != (expected.width, expected.height) {
        return Err(PictureError::Size {
            actual: (actual.width, actual.height),
            expected: (expected.width, expected.height),
        });
    }
    let mut errors = Vec::with_capacity(3 * actual.rgb.len());
    let mut beyond = 0;
    for (a, e) in actual.rgb.iter().zip(&expected.rgb) {
        let Some(e) = e else { continue };
        let d = [0, 1, 2].map(|c| (a[c] - e[c]).abs());
        if d.iter().any(|&d| d > tolerance) {
            beyond += 1;
        }
        errors.extend(d);
    }
    Ok(Comparison {
        pixels: errors.len() / 3,
        error: ErrorStats::of(errors),
        tolerance,
        beyond,
    })
}

/// The bounds a comparison must stay within. Each test states its own,
/// with a comment saying what bounds them; the defaults bound nothing but
/// require a pixel to be compared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Per-pixel tolerance on the largest channel error.
    pub tolerance: f32,
    /// Largest fraction of the compared pixels beyond the tolerance.
    pub max_beyond_fraction: f64,
    /// Largest mean channel error.
    pub max_mean: f64,
    /// Largest 99th percentile of the channel error.
    pub max_p99: f64,
    /// Largest channel error.
    pub max_error: f64,
    /// Fewest pixels compared (more than this many).
    pub min_pixels: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            tolerance: 0.0,
            max_beyond_fraction: 1.0,
            max_mean: f64::INFINITY,
            max_p99: f64::INFINITY,
            max_error: f64::INFINITY,
            min_pixels: 0,
        }
    }
}

impl Limits {
    /// Every compared pixel identical.
    pub fn exact() -> Self {
        Self {
            max_beyond_fraction: 0.0,
            max_error: 0.0,
            ..Self::default()
        }
    }

    /// What `c` breaks of these limits, one line each (empty when within
    /// them all).
    pub fn violations(&self, c: &Comparison) -> Vec<String> {
        let mut out = Vec::new();
        let steps = |v: f64| v * 255.0;
        if c.pixels <= self.min_pixels {
            out.push(format!(
                "{} pixels compared, more than {} needed",
                c.pixels, self.min_pixels
            ));
        }
        if c.tolerance != self.tolerance {
            out.push(format!(
                "compared at tolerance {}, the limits are for {}",
                c.tolerance, self.tolerance
            ));
        }
        if c.beyond_fraction() > self.max_beyond_fraction {
            out.push(format!(
                "{:.3} % of the pixels beyond {:.2} steps, at most {:.3} % allowed",
                100.0 * c.beyond_fraction(),
                steps(f64::from(self.tolerance)),
                100.0 * self.max_beyond_fraction
            ));
        }
        for (what, value, bound) in [
            ("mean", c.error.mean, self.max_mean),
            ("p99", c.error.p99, self.max_p99),
            ("max", c.error.max, self.max_error),
        ] {
            if value > bound {
                out.push(format!(
                    "{what} error {:.3} steps, at most {:.3} allowed",
                    steps(value),
                    steps(bound)
                ));
            }
        }
        out
    }

    /// Compares `actual` with `expected` at these limits' tolerance.
    pub fn compare(
        &self,
        actual: &Picture,
        expected: &Expected,
    ) -> Result<Comparison, PictureError> {
        compare(actual, expected, self.tolerance)
    }
}

/// The three pictures [`write_pngs`] wrote.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Written {
    /// What was drawn.
    pub actual: PathBuf,
    /// What was expected, magenta where nothing was.
    pub expected: PathBuf,
    /// The channel error times [`DIFF_GAIN`], black where nothing was
    /// expected.
    pub diff: PathBuf,
}

/// Writes `NAME-actual.png`, `NAME-expected.png` and `NAME-diff.png`
/// into `dir` (created if missing, with any folder `name` holds).
pub fn write_pngs(
    dir: &Path,
    name: &str,
    actual: &Picture,
    expected: &Expected,
) -> Result<Written, PictureError> {
    if (actual.width, actual.height) != (expected.width, expected.height) {
        return Err(PictureError::Size {
            actual: (actual.width, actual.height),
            expected: (expected.width, expected.height),
        });
    }
    let written = Written {
        actual: dir.join(format!("{name}-actual.png")),
        expected: dir.join(format!("{name}-expected.png")),
        diff: dir.join(format!("{name}-diff.png")),
    };
    // `name` may hold a folder of its own (`budget/phong-cube`).
    let folder = written.actual.parent().unwrap_or(dir);
    std::fs::create_dir_all(folder).map_err(|e| PictureError::Write {
        path: folder.to_path_buf(),
        source: image::ImageError::IoError(e),
    })?;
    let diff: Vec<u8> = actual
        .rgb
        .iter()
        .zip(&expected.rgb)
        .flat_map(|(a, e)| match e {
            Some(e) => {
                let d = [0, 1, 2].map(|c| to_byte((a[c] - e[c]).abs() * DIFF_GAIN));
                [d[0], d[1], d[2], 255]
            }
            None => [0, 0, 0, 255],
        })
        .collect();
    let (w, h) = (actual.width, actual.height);
    actual.save(&written.actual)?;
    save_rgba8(&written.expected, w, h, &expected.to_rgba8())?;
    save_rgba8(&written.diff, w, h, &diff)?;
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(width: u32, height: u32, v: f32) -> Picture {
        Picture::new(width, height, vec![[v; 3]; (width * height) as usize]).unwrap()
    }

    #[test]
    fn identical_pictures_compare_equal() {
        let p = flat(4, 3, 0.25);
        let c = compare(&p, &Expected::all(&p), 0.0).unwrap();
        assert_eq!(c.pixels, 12);
        assert_eq!(c.beyond, 0);
        assert_eq!(c.error, ErrorStats::default());
        assert!(Limits::exact().violations(&c).is_empty());
    }

    #[test]
    fn statistics_of_known_errors() {
        let e = ErrorStats::of(vec![0.0, 0.0, 0.3, 0.4]);
        assert!((e.mean - 0.175).abs() < 1e-6);
        assert!((e.rmse - 0.25).abs() < 1e-6);
        assert!((e.max - 0.4).abs() < 1e-6);
        assert!((e.p99 - 0.4).abs() < 1e-6);
        // Of 200 errors, the 99th percentile is the 198th smallest.
        let e = ErrorStats::of((0..200).map(|i| i as f32).collect());
        assert_eq!(e.p99, 197.0);
        assert_eq!(e.max, 199.0);
    }

    #[test]
    fn only_expected_pixels_are_compared_and_counted_beyond() {
        let actual = Picture::new(3, 1, vec![[0.5; 3], [0.0, 0.0, 0.1], [1.0; 3]]).unwrap();
        let expected = Expected::new(3, 1, vec![Some([0.5; 3]), Some([0.0; 3]), None]).unwrap();
        let c = compare(&actual, &expected, 2.0 * STEP).unwrap();
        assert_eq!(c.pixels, 2);
        assert_eq!(c.beyond, 1);
        assert_eq!(c.beyond_fraction(), 0.5);
        assert!((c.error.max - 0.1).abs() < 1e-6);
        let masked = Expected::masked(&flat(3, 1, 0.5), &[true, false, false]).unwrap();
        let c = compare(&actual, &masked, 0.0).unwrap();
        assert_eq!((c.pixels, c.beyond), (1, 0));
    }

    #[test]
    fn eight_bit_pictures_differ_by_whole_steps() {
        let a = Picture::from_rgba8(2, 1, &[10, 20, 30, 255, 0, 0, 0, 0]).unwrap();
        let b = Picture::from_rgba8(2, 1, &[11, 20, 30, 0, 0, 0, 0, 255]).unwrap();
        let c = compare(&a, &Expected::all(&b), 0.5 * STEP).unwrap();
        assert!((c.max_steps() - 1.0).abs() < 1e-4);
        assert_eq!(c.beyond, 1);
        assert_eq!(a.to_rgba8(), vec![10, 20, 30, 255, 0, 0, 0, 255]);
    }

    #[test]
    fn limits_name_what_they_catch() {
        let c = Comparison {
            pixels: 100,
            error: ErrorStats {
                mean: 0.5 * f64::from(STEP),
                rmse: 0.0,
                p99: 3.0 * f64::from(STEP),
                max: 10.0 * f64::from(STEP),
            },
            tolerance: 2.0 * STEP,
            beyond: 2,
        };
        let limits = Limits {
            tolerance: 2.0 * STEP,
            max_beyond_fraction: 0.01,
            max_p99: 2.0 * f64::from(STEP),
            min_pixels: 50,
            ..Limits::default()
        };
        let v = limits.violations(&c);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(v[0].contains("beyond") && v[1].contains("p99"), "{v:?}");
        let none = Comparison::default();
        assert!(Limits::default().violations(&none)[0].contains("0 pixels"));
    }

    #[test]
    fn wrong_sizes_are_errors() {
        let a = flat(2, 2, 0.0);
        let b = flat(2, 1, 0.0);
        assert!(matches!(
            compare(&a, &Expected::all(&b), 0.0),
            Err(PictureError::Size { .. })
        ));
        assert!(matches!(
            Picture::new(2, 2, vec![[0.0; 3]; 3]),
            Err(PictureError::Length { len: 3, .. })
        ));
        assert!(matches!(
            Expected::masked(&a, &[true]),
            Err(PictureError::Mask { len: 1, pixels: 4 })
        ));
        let missing = Path::new("no/such/picture.png");
        let err = Picture::load(missing).unwrap_err().to_string();
        assert!(err.contains("no/such/picture.png"), "{err}");
    }

    #[test]
    fn failure_pictures_round_trip() {
        let dir = std::env::temp_dir().join(format!("lueur-picture-{}", std::process::id()));
        let actual = Picture::from_rgba8(2, 1, &[100, 100, 100, 255, 50, 50, 50, 255]).unwrap();
        let expected = Expected::new(2, 1, vec![Some([100.0 / 255.0; 3]), None]).unwrap();
        let w = write_pngs(&dir, "sub/case", &actual, &expected).unwrap();
        assert_eq!(w.actual, dir.join("sub").join("case-actual.png"));
        assert_eq!(Picture::load(&w.actual).unwrap(), actual);
        let exp = Picture::load(&w.expected).unwrap().to_rgba8();
        assert_eq!(exp, vec![100, 100, 100, 255, 255, 0, 255, 255]);
        let diff = Picture::load(&w.diff).unwrap().to_rgba8();
        assert_eq!(diff, vec![0, 0, 0, 255, 0, 0, 0, 255]);
        let _ = std::fs::remove_dir_all(dir);
    }
}
