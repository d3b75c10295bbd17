//! Texture images as RGBA8 rows stored bottom-up, ready for glTexImage2D, and
//! CPU samplers that reproduce GL_NEAREST and GL_LINEAR (no mipmaps) with
//! GL_REPEAT, used as the reference in GPU tests.
//!
//! Decoding goes through the `image` crate (PNG and JPEG only). This module
//! must not depend on GL; it reads files only in [`load_texture`], through
//! the bounded reader of [`crate::file`] (or the reader given to
//! [`load_texture_with`]). Every failure is a [`TextureError`] naming the
//! file and the reason, and the renderer shows [`fallback_texture`]
//! instead.

use std::io::Cursor;
use std::path::Path;

use image::{ImageError, ImageFormat, ImageReader, Limits};

use crate::file::{FileError, FileProblem, read_file};

/// Largest accepted width or height, in pixels.
pub const MAX_TEXTURE_SIDE: u32 = 16384;

/// Largest accepted image, in pixels (8192², 256 MB once decoded to
/// RGBA8): a small corrupt file may declare a huge image, and decoding it
/// would take seconds and hundreds of megabytes before failing.
pub const MAX_TEXTURE_PIXELS: u64 = 8192 * 8192;

/// An RGBA8 image, rows bottom-up: row 0 is the bottom of the picture
/// (v ≈ 0), so that v = 1 is its top, as OpenGL expects.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TextureData {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width · height · 4` bytes, RGBA, bottom row first.
    pub pixels: Vec<u8>,
}

/// Why a texture could not be loaded; each message names the file.
#[derive(Debug, thiserror::Error)]
pub enum TextureError {
    /// The file does not exist.
    #[error("texture {name}: file not found")]
    Missing {
        /// The file.
        name: String,
    },
    /// The file exists but is not read: not a regular file, too large,
    /// or refused by the system.
    #[error("texture {source}")]
    File {
        /// What the reader said, with the file's name.
        #[source]
        source: FileError,
    },
    /// The file has no bytes.
    #[error("texture {name}: the file is empty (0 bytes)")]
    Empty {
        /// The file.
        name: String,
    },
    /// Not a PNG or JPEG image.
    #[error("texture {name}: unsupported format ({reason}); use PNG or JPEG")]
    UnsupportedFormat {
        /// The file.
        name: String,
        /// What was found.
        reason: String,
    },
    /// The image data is truncated or corrupt.
    #[error("texture {name}: truncated or corrupt image data: {reason}")]
    Corrupt {
        /// The file.
        name: String,
        /// What the decoder said.
        reason: String,
    },
    /// The header declares a width or height of zero.
    #[error("texture {name}: the image is {width}×{height}, it has no pixels")]
    ZeroSize {
        /// The file.
        name: String,
        /// Declared width.
        width: u32,
        /// Declared height.
        height: u32,
    },
    /// A side exceeds [`MAX_TEXTURE_SIDE`], or decoding would need more
    /// memory than such an image.
    #[error(
        "texture {name}: the image is {width}×{height}; at most {MAX_TEXTURE_SIDE} pixels on a side and {MAX_TEXTURE_PIXELS} pixels in all are accepted"
    )]
    TooLarge {
        /// The file.
        name: String,
        /// Declared width.
        width: u32,
        /// Declared height.
        height: u32,
    },
}

/// Largest texture file read, in bytes: a PNG of the largest accepted
/// image stored without compression is 256 MiB.
pub const MAX_TEXTURE_FILE_BYTES: u64 = 256 << 20;

/// Reads (at most [`MAX_TEXTURE_FILE_BYTES`] of a regular file) and
/// decodes a PNG or JPEG file.
pub fn load_texture(path: &Path) -> Result<TextureData, TextureError> {
    load_texture_with(path, read_file)
}

/// Reads a PNG or JPEG file with `read`, given the path and the most
/// bytes to accept (the disk's bounded reader, or a browser's fetched
/// files), and decodes it, with the errors of [`load_texture`].
pub fn load_texture_with(
    path: &Path,
    read: impl FnOnce(&Path, u64) -> Result<Vec<u8>, FileError>,
) -> Result<TextureData, TextureError> {
    let name = path.display().to_string();
    let bytes = read(path, MAX_TEXTURE_FILE_BYTES).map_err(|source| match source.problem {
        FileProblem::NotFound => TextureError::Missing { name: name.clone() },
        _ => TextureError::File { source },
    })?;
    decode_texture(&bytes, &name)
}

/// Decodes PNG or JPEG bytes; `name` is used in error messages.
pub fn decode_texture(bytes: &[u8], name: &str) -> Result<TextureData, TextureError> {
    let name = name.to_owned();
    if bytes.is_empty() {
        return Err(TextureError::Empty { name });
    }
    let format = match image::guess_format(bytes) {
        Ok(format @ (ImageFormat::Png | ImageFormat::Jpeg)) => format,
        Ok(other) => {
            return Err(TextureError::UnsupportedFormat {
                name,
                reason: format!("{other:?}"),
            });
        }
        Err(_) => {
            return Err(TextureError::UnsupportedFormat {
                name,
                reason: "not a recognised image signature".to_owned(),
            });
        }
    };
    let reader = || {
        let mut reader = ImageReader::with_format(Cursor::new(bytes), format);
        reader.limits(decode_limits());
        reader
    };
    // The size is read from the header and checked before decoding, so
    // that a huge declared size is refused without allocating for it.
    let (width, height) = reader()
        .into_dimensions()
        .map_err(|error| decode_error(&name, error, (0, 0)))?;
    check_dimensions(&name, width, height)?;
    let image = reader()
        .decode()
        .map_err(|error| decode_error(&name, error, (width, height)))?;
    let rgba = image.into_rgba8();
    let row = width as usize * 4;
    // Image files store the top row first; GL wants the bottom row first.
    let pixels = rgba
        .as_raw()
        .rchunks_exact(row)
        .flatten()
        .copied()
        .collect();
    Ok(TextureData {
        width,
        height,
        pixels,
    })
}

/// What reading one image may allocate: an image of
/// [`MAX_TEXTURE_PIXELS`] at up to 8 bytes a pixel (16-bit RGBA).
fn decode_limits() -> Limits {
    let mut limits = Limits::default();
    limits.max_alloc = Some(MAX_TEXTURE_PIXELS * 8);
    limits
}

/// The texture error of a decoder error; `declared` is the size the
/// header gave, when it was read.
fn decode_error(name: &str, error: ImageError, declared: (u32, u32)) -> TextureError {
    let name = name.to_owned();
    match error {
        ImageError::Unsupported(e) => TextureError::UnsupportedFormat {
            name,
            reason: e.to_string(),
        },
        ImageError::Limits(_) => TextureError::TooLarge {
            name,
            width: declared.0,
            height: declared.1,
        },
        other => TextureError::Corrupt {
            name,
            reason: other.to_string(),
        },
    }
}

/// Refuses a size with no pixels or too many. The decoders refuse a zero
/// side already; it is checked here too because the rows of an image
/// without pixels cannot be flipped.
fn check_dimensions(name: &str, width: u32, height: u32) -> Result<(), TextureError> {
    let name = name.to_owned();
    if width == 0 || height == 0 {
        Err(TextureError::ZeroSize {
            name,
            width,
            height,
        })
    } else if width > MAX_TEXTURE_SIDE
        || height > MAX_TEXTURE_SIDE
        || u64::from(width) * u64::from(height) > MAX_TEXTURE_PIXELS
    {
        Err(TextureError::TooLarge {
            name,
            width,
            height,
        })
    } else {
        Ok(())
    }
}

/// A 64 × 64 magenta and black checkerboard (8 × 8 squares) that no real
/// texture looks like, shown where a texture failed to load.
pub fn fallback_texture() -> TextureData {
    const SIDE: u32 = 64;
    const SQUARE: u32 = 8;
    let pixels = (0..SIDE)
        .flat_map(|y| (0..SIDE).map(move |x| (x, y)))
        .flat_map(|(x, y)| {
            if (x / SQUARE + y / SQUARE) % 2 == 0 {
                [255, 0, 255, 255]
            } else {
                [0, 0, 0, 255]
            }
        })
        .collect();
    TextureData {
        width: SIDE,
        height: SIDE,
        pixels,
    }
}

impl TextureData {
    /// The RGBA of texel (x, y), y counted from the bottom row. Coordinates
    /// wrap around (like GL_REPEAT); an image without pixels gives zeros.
    pub fn texel(&self, x: u32, y: u32) -> [u8; 4] {
        if self.width == 0 || self.height == 0 {
            return [0; 4];
        }
        self.texel_wrapped(i64::from(x), i64::from(y))
    }

    /// GL_NEAREST with GL_REPEAT: the texel `floor(u·w), floor(v·h)`,
    /// wrapped; values in [0, 1]. Non-finite coordinates count as 0.
    pub fn sample_nearest(&self, u: f32, v: f32) -> [f32; 4] {
        if self.width == 0 || self.height == 0 {
            return [0.0; 4];
        }
        let x = (finite_or_zero(u) * f64::from(self.width)).floor() as i64;
        let y = (finite_or_zero(v) * f64::from(self.height)).floor() as i64;
        self.texel_wrapped(x, y).map(|c| f32::from(c) / 255.0)
    }

    /// GL_LINEAR without mipmaps, with GL_REPEAT: texel centres are at
    /// (i + 0.5) / w, so with `x = u·w − 0.5` the four texels are
    /// `floor(x)` and `floor(x) + 1` (wrapped with `rem_euclid`), weighted
    /// by `frac(x)`; likewise in v. Values in [0, 1]. Non-finite
    /// coordinates count as 0.
    pub fn sample_bilinear(&self, u: f32, v: f32) -> [f32; 4] {
        if self.width == 0 || self.height == 0 {
            return [0.0; 4];
        }
        let x = finite_or_zero(u) * f64::from(self.width) - 0.5;
        let y = finite_or_zero(v) * f64::from(self.height) - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (a, b) = (x - x0, y - y0);
        let (i, j) = (x0 as i64, y0 as i64);
        let texel = |di: i64, dj: i64| {
            self.texel_wrapped(i.saturating_add(di), j.saturating_add(dj))
                .map(f64::from)
        };
        let (t00, t10, t01, t11) = (texel(0, 0), texel(1, 0), texel(0, 1), texel(1, 1));
        std::array::from_fn(|c| {
            let value = (1.0 - a) * (1.0 - b) * t00[c]
                + a * (1.0 - b) * t10[c]
                + (1.0 - a) * b * t01[c]
                + a * b * t11[c];
            (value / 255.0) as f32
        })
    }

    /// Texel at (x, y) after wrapping; zeros if `pixels` is too short.
    fn texel_wrapped(&self, x: i64, y: i64) -> [u8; 4] {
        let x = x.rem_euclid(i64::from(self.width)) as usize;
        let y = y.rem_euclid(i64::from(self.height)) as usize;
        let at = (y * self.width as usize + x) * 4;
        self.pixels
            .get(at..at + 4)
            .and_then(|p| p.try_into().ok())
            .unwrap_or([0; 4])
    }
}

fn finite_or_zero(x: f32) -> f64 {
    if x.is_finite() { f64::from(x) } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    use image::{ImageBuffer, Rgba, RgbaImage};

    use super::*;

    const RED: [u8; 4] = [255, 0, 0, 255];
    const BLUE: [u8; 4] = [0, 0, 255, 255];

    /// A file under the temp dir, unique to this process and `tag`, removed on drop.
    struct TempFile(PathBuf);

    impl TempFile {
        fn new(tag: &str, bytes: &[u8]) -> TempFile {
            let path = std::env::temp_dir()
                .join(format!("lueur-mesh-texture-{}-{tag}", std::process::id()));
            std::fs::write(&path, bytes).unwrap();
            TempFile(path)
        }
    }

    impl Drop for TempFile {
        fn drop(&mut self) {
            let _ = std::fs::remove_file(&self.0);
        }
    }

    fn encode(image: &RgbaImage, format: ImageFormat) -> Vec<u8> {
        let mut bytes = Cursor::new(Vec::new());
        if format == ImageFormat::Jpeg {
            image::DynamicImage::ImageRgba8(image.clone())
                .into_rgb8()
                .write_to(&mut bytes, format)
                .unwrap();
        } else {
            image.write_to(&mut bytes, format).unwrap();
        }
        bytes.into_inner()
    }

    /// 1 wide, 2 high: red on top, blue at the bottom (as stored in the file).
    fn red_over_blue() -> Vec<u8> {
        let image = ImageBuffer::from_fn(1, 2, |_, y| Rgba(if y == 0 { RED } else { BLUE }));
        encode(&image, ImageFormat::Png)
    }

    #[test]
    fn rows_are_stored_bottom_up() {
        let file = TempFile::new("red-over-blue.png", &red_over_blue());
        let texture = load_texture(&file.0).unwrap();
        assert_eq!((texture.width, texture.height), (1, 2));
        assert_eq!(texture.texel(0, 1), RED);
        assert_eq!(texture.texel(0, 0), BLUE);
        assert_eq!(texture.pixels, [BLUE, RED].concat());
        // v = 1 is the top of the picture.
        assert_eq!(texture.sample_nearest(0.5, 0.9), [1.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn jpeg_non_power_of_two_and_one_pixel_images_load() {
        let image = ImageBuffer::from_pixel(3, 5, Rgba([10, 200, 30, 255]));
        let texture = decode_texture(&encode(&image, ImageFormat::Jpeg), "odd.jpg").unwrap();
        assert_eq!((texture.width, texture.height), (3, 5));
        assert_eq!(texture.pixels.len(), 3 * 5 * 4);
        let [r, g, b, a] = texture.texel(1, 2);
        assert!(r.abs_diff(10) < 8 && g.abs_diff(200) < 8 && b.abs_diff(30) < 8 && a == 255);
        let one = decode_texture(
            &encode(&ImageBuffer::from_pixel(1, 1, Rgba(RED)), ImageFormat::Png),
            "one.png",
        )
        .unwrap();
        assert_eq!(one.sample_bilinear(0.3, 0.7), [1.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn missing_file() {
        let path =
            std::env::temp_dir().join(format!("lueur-mesh-no-such-{}.png", std::process::id()));
        let error = load_texture(&path).unwrap_err();
        assert!(matches!(error, TextureError::Missing { .. }));
        let message = error.to_string();
        assert!(
            message.contains(&path.display().to_string()) && message.contains("not found"),
            "{message}"
        );
    }

    #[test]
    fn empty_file() {
        let file = TempFile::new("empty.png", b"");
        let error = load_texture(&file.0).unwrap_err();
        assert!(matches!(error, TextureError::Empty { .. }), "{error}");
        assert!(error.to_string().contains(&file.0.display().to_string()));
    }

    #[test]
    fn truncated_and_corrupt_data() {
        let png = encode(
            &ImageBuffer::from_pixel(16, 16, Rgba(RED)),
            ImageFormat::Png,
        );
        let file = TempFile::new("truncated.png", &png[..png.len() / 2]);
        let error = load_texture(&file.0).unwrap_err();
        assert!(matches!(error, TextureError::Corrupt { .. }), "{error}");
        assert!(error.to_string().contains("truncated.png"));
        let mut garbage = png.clone();
        for byte in &mut garbage[33..] {
            *byte ^= 0x5A;
        }
        let error = decode_texture(&garbage, "garbage.png").unwrap_err();
        assert!(matches!(error, TextureError::Corrupt { .. }), "{error}");
        let jpeg = encode(
            &ImageBuffer::from_pixel(16, 16, Rgba(RED)),
            ImageFormat::Jpeg,
        );
        let error = decode_texture(&jpeg[..20], "cut.jpg").unwrap_err();
        assert!(matches!(error, TextureError::Corrupt { .. }), "{error}");
    }

    #[test]
    fn unsupported_format() {
        let file = TempFile::new("text.png", b"this is not an image at all");
        let error = load_texture(&file.0).unwrap_err();
        assert!(
            matches!(error, TextureError::UnsupportedFormat { .. }),
            "{error}"
        );
        assert!(error.to_string().contains("text.png"));
        // A real format that is not enabled: a BMP signature.
        let error =
            decode_texture(b"BM\x3a\x00\x00\x00\x00\x00\x00\x00\x36\x00", "x.bmp").unwrap_err();
        assert!(
            matches!(error, TextureError::UnsupportedFormat { .. }),
            "{error}"
        );
    }

    /// The PNG of `red_over_blue` with its IHDR width and height replaced
    /// (and the chunk's CRC with them, so that only the size is wrong).
    fn png_with_size(width: u32, height: u32) -> Vec<u8> {
        let mut png = red_over_blue();
        png[16..20].copy_from_slice(&width.to_be_bytes());
        png[20..24].copy_from_slice(&height.to_be_bytes());
        // Chunk type and the 13 bytes of IHDR data, then their CRC.
        let crc = crc32fast::hash(&png[12..29]);
        png[29..33].copy_from_slice(&crc.to_be_bytes());
        png
    }

    #[test]
    fn zero_size_image() {
        // The decoders refuse a zero side in the header themselves.
        let error = decode_texture(&png_with_size(0, 2), "zero.png").unwrap_err();
        assert!(matches!(error, TextureError::Corrupt { .. }), "{error}");
        assert!(
            error.to_string().contains("zero.png") && error.to_string().contains("dimensions"),
            "{error}"
        );
        let mut jpeg = encode(&ImageBuffer::from_pixel(8, 8, Rgba(RED)), ImageFormat::Jpeg);
        let sof = jpeg.windows(2).position(|w| w == [0xFF, 0xC0]).unwrap();
        jpeg[sof + 5..sof + 7].copy_from_slice(&[0, 0]);
        let error = decode_texture(&jpeg, "zero.jpg").unwrap_err();
        assert!(matches!(error, TextureError::Corrupt { .. }), "{error}");
        assert!(
            error.to_string().contains("zero.jpg") && error.to_string().contains("zero"),
            "{error}"
        );
    }

    #[test]
    fn too_large_image() {
        let error = decode_texture(&png_with_size(16385, 4), "wide.png").unwrap_err();
        assert!(
            matches!(
                error,
                TextureError::TooLarge {
                    width: 16385,
                    height: 4,
                    ..
                }
            ),
            "{error}"
        );
        assert!(error.to_string().contains("wide.png"));
        // Both sides in range, but 101 million pixels: refused from the
        // header, before any decoding (the fuzzer's slow input).
        let error = decode_texture(&png_with_size(8217, 12296), "huge.png").unwrap_err();
        assert!(
            matches!(error, TextureError::TooLarge { width: 8217, .. }),
            "{error}"
        );
        // The same from a JPEG's frame header: height, then width.
        let mut jpeg = encode(&ImageBuffer::from_pixel(8, 8, Rgba(RED)), ImageFormat::Jpeg);
        let sof = jpeg.windows(2).position(|w| w == [0xFF, 0xC0]).unwrap();
        jpeg[sof + 5..sof + 9].copy_from_slice(&[0x23, 0x28, 0x2A, 0xF8]);
        let error = decode_texture(&jpeg, "huge.jpg").unwrap_err();
        assert!(
            matches!(
                error,
                TextureError::TooLarge {
                    width: 11_000,
                    height: 9_000,
                    ..
                }
            ),
            "{error}"
        );
    }

    #[test]
    fn fallback_is_a_magenta_black_checker() {
        let t = fallback_texture();
        assert_eq!((t.width, t.height, t.pixels.len()), (64, 64, 64 * 64 * 4));
        assert_eq!(t.texel(0, 0), [255, 0, 255, 255]);
        assert_eq!(t.texel(8, 0), [0, 0, 0, 255]);
        assert_eq!(t.texel(8, 8), [255, 0, 255, 255]);
        assert_eq!(t.texel(63, 0), [0, 0, 0, 255]);
    }

    /// 4 × 2 with distinct texels, rows bottom-up.
    fn grid() -> TextureData {
        let pixels = (0..8u8)
            .flat_map(|i| [i * 30, 255 - i * 30, i, 255])
            .collect();
        TextureData {
            width: 4,
            height: 2,
            pixels,
        }
    }

    fn unit(texel: [u8; 4]) -> [f32; 4] {
        texel.map(|c| f32::from(c) / 255.0)
    }

    fn close(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    #[test]
    fn bilinear_at_texel_centres_is_the_texel() {
        let t = grid();
        for y in 0..2 {
            for x in 0..4 {
                let (u, v) = ((x as f32 + 0.5) / 4.0, (y as f32 + 0.5) / 2.0);
                assert!(
                    close(t.sample_bilinear(u, v), unit(t.texel(x, y))),
                    "{x} {y}"
                );
                assert_eq!(t.sample_nearest(u, v), unit(t.texel(x, y)));
            }
        }
    }

    #[test]
    fn bilinear_blends_and_wraps() {
        let t = grid();
        // Halfway between texel centres (0,0) and (1,0).
        let mid = t.sample_bilinear(0.25, 0.25);
        let expected: [f32; 4] =
            std::array::from_fn(|c| (unit(t.texel(0, 0))[c] + unit(t.texel(1, 0))[c]) / 2.0);
        assert!(close(mid, expected), "{mid:?}");
        // u = 0 lies halfway between the last and first columns.
        let edge = t.sample_bilinear(0.0, 0.25);
        let expected: [f32; 4] =
            std::array::from_fn(|c| (unit(t.texel(3, 0))[c] + unit(t.texel(0, 0))[c]) / 2.0);
        assert!(close(edge, expected), "{edge:?}");
        // A quarter of the way from the centre of the top row (v = 0.75) to
        // the wrapped bottom row's centre (v = 1.25).
        let v = t.sample_bilinear(0.125, 0.875);
        let expected: [f32; 4] =
            std::array::from_fn(|c| 0.75 * unit(t.texel(0, 1))[c] + 0.25 * unit(t.texel(0, 0))[c]);
        assert!(close(v, expected), "{v:?}");
        // Whole periods, negative ones included, change nothing.
        for (du, dv) in [(1.0, 0.0), (-3.0, 2.0), (5.0, -7.0)] {
            assert!(close(
                t.sample_bilinear(0.3 + du, 0.6 + dv),
                t.sample_bilinear(0.3, 0.6)
            ));
            assert_eq!(
                t.sample_nearest(0.3 + du, 0.6 + dv),
                t.sample_nearest(0.3, 0.6)
            );
        }
    }

    #[test]
    fn nearest_picks_floor_and_wraps() {
        let t = grid();
        assert_eq!(t.sample_nearest(0.0, 0.0), unit(t.texel(0, 0)));
        assert_eq!(t.sample_nearest(0.2499, 0.0), unit(t.texel(0, 0)));
        assert_eq!(t.sample_nearest(0.25, 0.0), unit(t.texel(1, 0)));
        assert_eq!(t.sample_nearest(-0.01, -0.01), unit(t.texel(3, 1)));
        assert_eq!(t.sample_nearest(1.0, 1.0), unit(t.texel(0, 0)));
        assert_eq!(t.texel(5, 3), t.texel(1, 1));
    }

    #[test]
    fn samplers_never_fail_on_odd_input() {
        let t = grid();
        for (u, v) in [
            (f32::NAN, 0.5),
            (f32::INFINITY, f32::NEG_INFINITY),
            (1e30, -1e30),
        ] {
            assert!(
                t.sample_bilinear(u, v)
                    .iter()
                    .all(|c| (0.0..=1.0).contains(c))
            );
            assert!(
                t.sample_nearest(u, v)
                    .iter()
                    .all(|c| (0.0..=1.0).contains(c))
            );
        }
        let empty = TextureData {
            width: 0,
            height: 0,
            pixels: Vec::new(),
        };
        assert_eq!(empty.sample_bilinear(0.5, 0.5), [0.0; 4]);
        assert_eq!(empty.texel(0, 0), [0; 4]);
        let short = TextureData {
            width: 2,
            height: 2,
            pixels: vec![9; 4],
        };
        assert_eq!(short.texel(1, 1), [0; 4]);
        assert_eq!(short.texel(0, 0), [9; 4]);
    }
}
