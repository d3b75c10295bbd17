//! The colour textures the viewer cycles through: checkerboard, stone wall,
//! brushed metal and mosaic, as RGB8 pixels (row-major, top row first).
//!
//! The viewer's fragment shader discards texels with `length(rgb) < 0.5`, so
//! the checkerboard's black squares become holes on purpose; every other
//! texture keeps its texels above [`MIN_LENGTH`] so that it stays opaque.

use crate::layout::WallPattern;
use crate::noise::{Cells, Fbm, lerp, smoothstep};
use crate::rng::{hash2, mix, sub_seed, unit};

/// The smallest `length(rgb)` (components in `[0, 1]`) of the opaque
/// textures: above the viewer's discard threshold of 0.5, with margin for
/// 8-bit rounding.
pub(crate) const MIN_LENGTH: f64 = 0.56;

/// Quantises `[0, 1]` colour channels to bytes.
fn to_rgb8(c: [f64; 3]) -> [u8; 3] {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// Brightens a colour darker than [`MIN_LENGTH`] just enough to reach it,
/// keeping its hue.
fn keep_opaque(c: [f64; 3]) -> [f64; 3] {
    let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    if len >= MIN_LENGTH {
        c
    } else if len > 0.0 {
        c.map(|v| v * MIN_LENGTH / len)
    } else {
        [MIN_LENGTH / 3f64.sqrt(); 3]
    }
}

/// An RGB8 image whose pixel `(x, y)` is `f(x, y)`, kept opaque.
fn opaque_image(size: usize, f: impl Fn(usize, usize) -> [f64; 3]) -> Vec<u8> {
    let mut out = Vec::with_capacity(size * size * 3);
    for y in 0..size {
        for x in 0..size {
            out.extend_from_slice(&to_rgb8(keep_opaque(f(x, y))));
        }
    }
    out
}

/// A hue/saturation/value colour (`h` in turns) as RGB.
fn hsv(h: f64, s: f64, v: f64) -> [f64; 3] {
    let h6 = (h - h.floor()) * 6.0;
    let sector = h6.floor();
    let f = h6 - sector;
    let (p, q, t) = (v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f)));
    match sector as u32 {
        0 => [v, t, p],
        1 => [q, v, p],
        2 => [p, v, t],
        3 => [p, q, v],
        4 => [t, p, v],
        _ => [v, p, q],
    }
}

/// 8 × 8 squares of pure black (0) and pure white (255), white at the top-left.
pub(crate) fn checkerboard(size: usize) -> Vec<u8> {
    let square = size / 8;
    let mut out = Vec::with_capacity(size * size * 3);
    for y in 0..size {
        for x in 0..size {
            let white = (x / square + y / square) % 2 == 0;
            out.extend_from_slice(&[if white { 255 } else { 0 }; 3]);
        }
    }
    out
}

/// An irregular wall of greyish-brown stone blocks with chipped edges, light
/// mortar and strong grain.
pub(crate) fn wall(seed: u64, size: usize) -> Vec<u8> {
    let pattern = WallPattern::new(seed, size);
    let grain = Fbm {
        seed: sub_seed(seed, "wall-grain"),
        px: 12,
        py: 12,
        octaves: 5,
        gain: 0.65,
    };
    let pits = Fbm {
        seed: sub_seed(seed, "wall-pits"),
        px: 48,
        py: 48,
        octaves: 2,
        gain: 0.5,
    };
    let stains = Fbm {
        seed: sub_seed(seed, "wall-stains"),
        px: 3,
        py: 3,
        octaves: 4,
        gain: 0.5,
    };
    let speckle_seed = sub_seed(seed, "wall-speckle");
    let tone_seed = sub_seed(seed, "wall-tone");
    let inv = 1.0 / size as f64;
    opaque_image(size, |x, y| {
        let (u, v) = (x as f64 * inv, y as f64 * inv);
        let hit = pattern.sample(x, y);
        let h = hash2(tone_seed, hit.id, 0);
        let bright = lerp(0.45, 0.74, unit(h));
        let warmth = unit(mix(h));
        // From a neutral grey to a sandy brown.
        let base = [
            bright * lerp(1.0, 1.08, warmth),
            bright * lerp(1.0, 0.93, warmth),
            bright * lerp(1.0, 0.78, warmth),
        ];
        let speckle = unit(hash2(speckle_seed, x as u32, y as u32)) - 0.5;
        let g = grain.sample(u, v);
        let pit = 1.0 - 0.3 * smoothstep(0.25, 0.55, pits.sample(u, v));
        let shade = (1.0 + 0.45 * g + 0.12 * speckle) * (1.0 + 0.12 * stains.sample(u, v)) * pit;
        // Edges of a block catch less light, as if rounded.
        let bevel = lerp(0.82, 1.0, smoothstep(2.0, 9.0, hit.edge));
        let stone = base.map(|c| c * shade * bevel);
        let m = 0.66 * (1.0 + 0.15 * g + 0.12 * speckle);
        let mortar = [m, m * 0.97, m * 0.9];
        let t = smoothstep(1.5, 3.0, hit.edge);
        [0, 1, 2].map(|i| lerp(mortar[i], stone[i], t))
    })
}

/// Brushed metal: a light grey-blue with fine horizontal streaks.
pub(crate) fn metal(seed: u64, size: usize) -> Vec<u8> {
    // Few lattice cells across and many down: the noise is stretched along x.
    let streaks = Fbm {
        seed: sub_seed(seed, "metal-streaks"),
        px: 1,
        py: 32,
        octaves: 4,
        gain: 0.7,
    };
    let fine = Fbm {
        seed: sub_seed(seed, "metal-fine"),
        px: 4,
        py: 256,
        octaves: 1,
        gain: 0.5,
    };
    let sheen = Fbm {
        seed: sub_seed(seed, "metal-sheen"),
        px: 2,
        py: 2,
        octaves: 3,
        gain: 0.5,
    };
    let row_seed = sub_seed(seed, "metal-rows");
    let inv = 1.0 / size as f64;
    opaque_image(size, |x, y| {
        let (u, v) = (x as f64 * inv, y as f64 * inv);
        let row = unit(hash2(row_seed, y as u32, 0)) - 0.5;
        let k = 1.0
            + 0.07 * streaks.sample(u, v)
            + 0.035 * fine.sample(u, v)
            + 0.025 * row
            + 0.05 * sheen.sample(u, v);
        [0.70 * k, 0.735 * k, 0.79 * k]
    })
}

/// A mosaic of Voronoi tiles in varied saturated colours, set in dark grout.
pub(crate) fn mosaic(seed: u64, size: usize) -> Vec<u8> {
    let cells = Cells::new(sub_seed(seed, "mosaic-cells"), 16, 0.9);
    let colour_seed = sub_seed(seed, "mosaic-colours");
    let grain = Fbm {
        seed: sub_seed(seed, "mosaic-grain"),
        px: 32,
        py: 32,
        octaves: 3,
        gain: 0.5,
    };
    let inv = 1.0 / size as f64;
    let px = size as f64;
    opaque_image(size, |x, y| {
        let (u, v) = ((x as f64 + 0.5) * inv, (y as f64 + 0.5) * inv);
        let hit = cells.locate(u, v);
        let edge_px = hit.edge_dist * px;
        let h = hash2(colour_seed, hit.id, 0);
        let tile = hsv(
            unit(h),
            lerp(0.65, 0.95, unit(mix(h))),
            lerp(0.68, 0.95, unit(mix(mix(h)))),
        );
        let shade =
            (1.0 + 0.05 * grain.sample(u, v)) * lerp(0.85, 1.0, smoothstep(1.5, 5.0, edge_px));
        let g = 0.32 * (1.0 + 0.1 * grain.sample(v, u));
        let grout = [g, g * 0.97, g * 0.93];
        let t = smoothstep(1.2, 2.4, edge_px);
        [0, 1, 2].map(|i| lerp(grout[i], tile[i] * shade, t))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hsv_primaries() {
        assert_eq!(hsv(0.0, 1.0, 1.0), [1.0, 0.0, 0.0]);
        assert_eq!(hsv(1.0 / 3.0, 1.0, 1.0), [0.0, 1.0, 0.0]);
        assert_eq!(hsv(0.5, 0.0, 0.5), [0.5, 0.5, 0.5]);
    }

    #[test]
    fn keep_opaque_lifts_only_dark_colours() {
        assert_eq!(keep_opaque([0.9, 0.1, 0.1]), [0.9, 0.1, 0.1]);
        let lifted = keep_opaque([0.1, 0.2, 0.0]);
        let len = lifted.iter().map(|c| c * c).sum::<f64>().sqrt();
        assert!((len - MIN_LENGTH).abs() < 1e-12);
        assert!((lifted[1] / lifted[0] - 2.0).abs() < 1e-12);
    }
}
