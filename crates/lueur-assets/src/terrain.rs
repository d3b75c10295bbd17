//! The terrain heightmap: tileable fractal noise shaped into broad valleys
//! and ridged mountains, stretched over the full 8-bit range.
//!
//! The viewer displaces its tessellated terrain by 5 × the texel value, so the
//! darkest texel is the valley floor and the brightest the highest summit.

use crate::field::Field;
use crate::noise::{Fbm, smoothstep};
use crate::rng::sub_seed;

/// The height field in `[0, 1]`, minimum exactly 0 and maximum exactly 1.
pub(crate) fn height(seed: u64, size: usize) -> Field {
    let fbm = |tag, cells, octaves| Fbm {
        seed: sub_seed(seed, tag),
        px: cells,
        py: cells,
        octaves,
        gain: 0.5,
    };
    let ranges = fbm("terrain-ranges", 2, 3);
    let hills = fbm("terrain-hills", 4, 5);
    let ridges = fbm("terrain-ridges", 4, 5);
    let inv = 1.0 / size as f64;
    Field::from_fn(size, size, |x, y| {
        let (u, v) = (x as f64 * inv, y as f64 * inv);
        // A smooth mask says where mountain ranges stand; elsewhere rolling
        // hills and valleys.
        let uplift = smoothstep(-0.25, 0.35, ranges.sample(u, v));
        0.35 * hills.sample(u, v) + uplift * ridges.ridged(u, v)
    })
    .normalized()
}

/// The L8 pixels (row-major, top row first) of the heightmap.
pub(crate) fn heightmap(seed: u64, size: usize) -> Vec<u8> {
    let h = height(seed, size);
    let mut out = Vec::with_capacity(size * size);
    for y in 0..size {
        for x in 0..size {
            out.push((h.get(x, y) * 255.0).round() as u8);
        }
    }
    out
}
