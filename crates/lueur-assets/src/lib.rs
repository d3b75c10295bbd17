//! lueur's asset generator: the colour textures, tangent-space normal maps and
//! terrain heightmap under `assets/textures/`, computed from one seed.
//!
//! Output is a pure function of the seed: a hand-written SplitMix64 supplies
//! every random number, and the arithmetic avoids functions whose last bits
//! vary between platforms (only `+ − × ÷`, `floor` and `sqrt`, which IEEE 754
//! rounds exactly), so the same seed gives the same pixels on every machine.
//! The PNG bytes also depend on the `png` encoder and its deflate settings,
//! pinned by `Cargo.lock`; updating those crates may require regenerating the
//! files. Every texture tiles: noise lives on periodic lattices and shapes are
//! drawn modulo the texture size.
//!
//! This crate depends on nothing else in lueur, and nothing in lueur depends
//! on it: the engine only reads the files it writes.

#![forbid(unsafe_code)]

mod colour;
mod field;
mod layout;
mod noise;
mod normal;
mod relief;
mod rng;
mod terrain;

use field::Field;
use image::ExtendedColorType;
use image::ImageEncoder;
use image::codecs::png::{CompressionType, FilterType, PngEncoder};

/// The seed of the committed textures.
pub const DEFAULT_SEED: u64 = 2705;

/// Width and height of every generated texture, in pixels.
pub const SIZE: u32 = 512;

const SIZE_PX: usize = SIZE as usize;

/// One normal map: the height field it is derived from and its strength.
struct Relief {
    name: &'static str,
    height: fn(u64, usize) -> Field,
    /// The factor `s` of `normalize(−s·∂h/∂x, s·∂h/∂y, 1)`, chosen so the
    /// relief reads well while no normal tilts below `z ≈ 0.3`.
    strength: f64,
}

const RELIEFS: [Relief; 5] = [
    Relief {
        name: "stone-normal.png",
        height: relief::stone,
        strength: 1.3,
    },
    Relief {
        name: "bubbles-normal.png",
        height: relief::bubbles,
        strength: 1.5,
    },
    Relief {
        name: "wall-normal.png",
        height: relief::wall,
        strength: 1.2,
    },
    Relief {
        name: "brick-normal.png",
        height: relief::brick,
        strength: 1.4,
    },
    Relief {
        name: "circuit-normal.png",
        height: relief::circuit,
        strength: 1.5,
    },
];

/// Raw pixels of one texture, row-major, top row first.
enum Pixels {
    Rgb8(Vec<u8>),
    Luma8(Vec<u8>),
}

/// Generates every texture for `seed` and returns `(file name, PNG bytes)`
/// pairs: the colour textures in the viewer's cycling order, then the normal
/// maps, then the heightmap.
pub fn generate_all(seed: u64) -> Vec<(&'static str, Vec<u8>)> {
    let mut pixels = vec![
        (
            "checkerboard.png",
            Pixels::Rgb8(colour::checkerboard(SIZE_PX)),
        ),
        ("wall.png", Pixels::Rgb8(colour::wall(seed, SIZE_PX))),
        ("metal.png", Pixels::Rgb8(colour::metal(seed, SIZE_PX))),
        ("mosaic.png", Pixels::Rgb8(colour::mosaic(seed, SIZE_PX))),
    ];
    for r in &RELIEFS {
        let h = (r.height)(seed, SIZE_PX);
        pixels.push((r.name, Pixels::Rgb8(normal::normal_map(&h, r.strength))));
    }
    pixels.push((
        "heightmap.png",
        Pixels::Luma8(terrain::heightmap(seed, SIZE_PX)),
    ));
    pixels
        .into_iter()
        .map(|(name, p)| (name, encode_png(&p)))
        .collect()
}

/// PNG bytes of a `SIZE × SIZE` texture, with fixed encoder settings so the
/// bytes are reproducible.
fn encode_png(pixels: &Pixels) -> Vec<u8> {
    let (data, colour) = match pixels {
        Pixels::Rgb8(d) => (d, ExtendedColorType::Rgb8),
        Pixels::Luma8(d) => (d, ExtendedColorType::L8),
    };
    let mut out = Vec::new();
    PngEncoder::new_with_quality(&mut out, CompressionType::Default, FilterType::Adaptive)
        .write_image(data, SIZE, SIZE, colour)
        // Writing a buffer of the right length into a Vec has no failure mode.
        .expect("PNG encoding into memory");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::OnceLock;

    fn default_output() -> &'static [(&'static str, Vec<u8>)] {
        static OUT: OnceLock<Vec<(&'static str, Vec<u8>)>> = OnceLock::new();
        OUT.get_or_init(|| generate_all(DEFAULT_SEED))
    }

    fn decoded(name: &str) -> image::DynamicImage {
        let (_, bytes) = default_output()
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("{name} is not generated"));
        image::load_from_memory(bytes).unwrap_or_else(|e| panic!("{name}: {e}"))
    }

    /// Checks that a `w × h` field continues across its right/left and
    /// bottom/top edges.
    ///
    /// For every pair of adjacent columns (the last and the first included) it
    /// takes the mean absolute difference over all rows, and likewise for rows.
    /// If the field tiles, the wrap-around pair is just another pair of
    /// neighbours, so its mean difference cannot stand out from the interior
    /// ones; it is allowed 1.5 × the largest interior one so that a seam
    /// that happens to fall on the roughest column is not mistaken for a
    /// break. A field that does not tile compares unrelated samples there,
    /// which for noise is many times any neighbour difference (see
    /// `seam_check_rejects_a_field_that_does_not_tile`). Sharp features on
    /// the seam itself (a checkerboard edge) pass because the same features
    /// appear inside.
    fn check_seams(
        name: &str,
        w: usize,
        h: usize,
        get: impl Fn(usize, usize) -> f64,
    ) -> Result<(), String> {
        let steps = |n: usize, m: usize, at: &dyn Fn(usize, usize) -> f64| -> Vec<f64> {
            (0..n)
                .map(|i| {
                    (0..m)
                        .map(|j| (at((i + 1) % n, j) - at(i, j)).abs())
                        .sum::<f64>()
                        / m as f64
                })
                .collect()
        };
        let columns = steps(w, h, &|x, y| get(x, y));
        let rows = steps(h, w, &|y, x| get(x, y));
        for (axis, s) in [("left/right", columns), ("top/bottom", rows)] {
            let (seam, interior) = s.split_last().expect("non-empty field");
            let worst = interior.iter().copied().fold(0.0, f64::max);
            if *seam > 1.5 * worst {
                return Err(format!(
                    "{name}: {axis} seam differs by {seam:.4} on average, neighbours by at most {worst:.4}"
                ));
            }
        }
        Ok(())
    }

    #[test]
    fn same_seed_gives_identical_bytes() {
        assert!(generate_all(DEFAULT_SEED) == default_output());
    }

    #[test]
    fn another_seed_changes_every_random_texture() {
        let other = generate_all(DEFAULT_SEED + 1);
        for ((name, a), (other_name, b)) in default_output().iter().zip(&other) {
            assert_eq!(name, other_name);
            if *name == "checkerboard.png" {
                assert_eq!(a, b, "the checkerboard uses no randomness");
            } else {
                assert_ne!(a, b, "{name} ignores the seed");
            }
        }
    }

    #[test]
    fn files_are_512_square_8_bit_png() {
        let names: Vec<&str> = default_output().iter().map(|(n, _)| *n).collect();
        assert_eq!(names.len(), 10);
        for name in names {
            let img = decoded(name);
            assert_eq!((img.width(), img.height()), (SIZE, SIZE), "{name}");
            let expected = if name == "heightmap.png" {
                image::ColorType::L8
            } else {
                image::ColorType::Rgb8
            };
            assert_eq!(img.color(), expected, "{name}");
        }
    }

    #[test]
    fn normal_maps_decode_to_unit_vectors_facing_out() {
        for r in &RELIEFS {
            let img = decoded(r.name).to_rgb8();
            let mut min_z = f64::INFINITY;
            let mut tilted = 0;
            for p in img.pixels() {
                let n = normal::decode(p.0);
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                // Each component is off by at most 1/255, so the length by at
                // most √3/255 ≈ 0.007.
                assert!(
                    (len - 1.0).abs() < 0.02,
                    "{}: {:?} has length {len}",
                    r.name,
                    p.0
                );
                assert!(n[2] > 0.0, "{}: {:?} faces into the surface", r.name, p.0);
                min_z = min_z.min(n[2]);
                tilted += usize::from(p.0 != [128, 128, 255]);
            }
            assert!(
                min_z >= 0.3 - 1.0 / 255.0,
                "{}: a normal tilts down to z = {min_z}",
                r.name
            );
            assert!(
                tilted * 10 > img.len() / 3,
                "{}: under a tenth of the map has relief",
                r.name
            );
        }
    }

    #[test]
    fn height_fields_tile() {
        for r in &RELIEFS {
            let h = (r.height)(DEFAULT_SEED, SIZE_PX);
            check_seams(r.name, h.width(), h.height(), |x, y| h.get(x, y)).unwrap();
        }
        let h = terrain::height(DEFAULT_SEED, SIZE_PX);
        check_seams("heightmap.png", h.width(), h.height(), |x, y| h.get(x, y)).unwrap();
    }

    #[test]
    fn every_image_tiles_in_every_channel() {
        for (name, _) in default_output() {
            let img = decoded(name).to_rgb8();
            for c in 0..3 {
                check_seams(name, img.width() as usize, img.height() as usize, |x, y| {
                    f64::from(img.get_pixel(x as u32, y as u32).0[c])
                })
                .unwrap();
            }
        }
    }

    #[test]
    fn seam_check_rejects_a_field_that_does_not_tile() {
        // The first 3/4 of a tiling field, in both directions, does not tile.
        let h = terrain::height(DEFAULT_SEED, SIZE_PX);
        let crop = SIZE_PX * 3 / 4;
        assert!(check_seams("cropped", crop, crop, |x, y| h.get(x, y)).is_err());
        let noise = (RELIEFS[2].height)(DEFAULT_SEED, SIZE_PX);
        assert!(check_seams("cropped wall", crop, SIZE_PX, |x, y| noise.get(x, y)).is_err());
    }

    #[test]
    fn heightmap_covers_the_full_range() {
        let img = decoded("heightmap.png").to_luma8();
        let mut seen = [false; 256];
        for p in img.pixels() {
            seen[usize::from(p.0[0])] = true;
        }
        assert!(seen[0] && seen[255], "heightmap must span 0..=255");
        let levels = seen.iter().filter(|&&s| s).count();
        assert!(levels >= 240, "only {levels} distinct heights");
    }

    #[test]
    fn checkerboard_is_8_by_8_pure_black_and_white() {
        let img = decoded("checkerboard.png").to_rgb8();
        for (x, y, p) in img.enumerate_pixels() {
            let white = (x / 64 + y / 64) % 2 == 0;
            assert_eq!(p.0, [if white { 255 } else { 0 }; 3], "at ({x}, {y})");
        }
    }

    #[test]
    fn opaque_textures_stay_above_the_viewer_discard_threshold() {
        for name in ["wall.png", "metal.png", "mosaic.png"] {
            let img = decoded(name).to_rgb8();
            for p in img.pixels() {
                let c = p.0.map(|v| f64::from(v) / 255.0);
                let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
                assert!(len >= 0.55, "{name}: texel {:?} would be discarded", p.0);
            }
        }
    }
}
