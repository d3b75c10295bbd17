//! The height fields behind the normal maps: stones, bubbles, a rough wall,
//! bricks and a circuit board. Heights are in pixels, like the distances the
//! normal map differentiates over, so a slope of 1 is 45° before the map's
//! strength factor.
//!
//! Shapes that are splatted (bubbles, traces, pads) are drawn at every
//! position modulo the texture size, so each field tiles.

use crate::field::Field;
use crate::layout::{Layout, WallPattern};
use crate::noise::{Cells, Fbm, smoothstep};
use crate::rng::{SplitMix64, hash2, sub_seed, unit};

/// Fractal noise with the same lattice size across and down.
fn fbm(seed: u64, tag: &str, cells: u32, octaves: u32, gain: f64) -> Fbm {
    Fbm {
        seed: sub_seed(seed, tag),
        px: cells,
        py: cells,
        octaves,
        gain,
    }
}

/// The field `f(u, v)` sampled at pixel corners, `u = x / size`.
fn sampled(size: usize, f: impl Fn(usize, usize, f64, f64) -> f64) -> Field {
    let inv = 1.0 / size as f64;
    Field::from_fn(size, size, |x, y| f(x, y, x as f64 * inv, y as f64 * inv))
}

/// Paving stones: Worley cells raised above narrow grooves, with bevelled
/// borders and a slightly rough top.
pub(crate) fn stone(seed: u64, size: usize) -> Field {
    let cells = Cells::new(sub_seed(seed, "stone-cells"), 8, 0.85);
    let rough = fbm(seed, "stone-rough", 16, 4, 0.5);
    let lift_seed = sub_seed(seed, "stone-lift");
    let px = size as f64;
    sampled(size, |_, _, u, v| {
        let hit = cells.locate(u + 0.5 / px, v + 0.5 / px);
        let edge = hit.edge_dist * px;
        let top = 6.0 + 2.0 * unit(hash2(lift_seed, hit.id, 0));
        let bevel = smoothstep(2.0, 12.0, edge);
        bevel * (top + 0.6 * rough.sample(u, v))
    })
}

/// Overlapping bubbles of many sizes: the maximum of spherical caps.
///
/// Each cap is the top of a sphere of radius `1.25 r` cut at its footprint of
/// radius `r`: a full hemisphere would meet the background vertically, which
/// no 8-bit normal map (nor the lighting) can show without aliasing.
pub(crate) fn bubbles(seed: u64, size: usize) -> Field {
    let mut rng = SplitMix64::new(sub_seed(seed, "bubbles"));
    let mut field = Field::filled(size, size, 0.0);
    for _ in 0..140 {
        let (cx, cy) = (rng.range(0.0, size as f64), rng.range(0.0, size as f64));
        let t = rng.next_f64();
        let r = 8.0 + 40.0 * t * t * t;
        let big_r2 = (1.25 * r) * (1.25 * r);
        let base = (big_r2 - r * r).sqrt();
        let (x0, x1) = ((cx - r).floor() as i64, (cx + r).ceil() as i64);
        let (y0, y1) = ((cy - r).floor() as i64, (cy + r).ceil() as i64);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (dx, dy) = (x as f64 + 0.5 - cx, y as f64 + 0.5 - cy);
                let d2 = dx * dx + dy * dy;
                if d2 < r * r {
                    let h = (big_r2 - d2).sqrt() - base;
                    let cell = field.at_mut_wrapped(x, y);
                    *cell = cell.max(h);
                }
            }
        }
    }
    field
}

/// The stone wall of `wall.png` in relief: blocks of uneven height with
/// rounded edges and a strongly rough face, sunk mortar joints.
pub(crate) fn wall(seed: u64, size: usize) -> Field {
    let pattern = WallPattern::new(seed, size);
    let rough = fbm(seed, "wall-relief-rough", 8, 5, 0.55);
    let grit = fbm(seed, "wall-relief-grit", 64, 2, 0.5);
    let lift_seed = sub_seed(seed, "wall-relief-lift");
    sampled(size, |x, y, u, v| {
        let hit = pattern.sample(x, y);
        let top = 4.0 + 2.5 * unit(hash2(lift_seed, hit.id, 0));
        let t = smoothstep(1.0, 8.0, hit.edge);
        let face = top + 2.2 * rough.sample(u, v) + 0.35 * grit.sample(u, v);
        let mortar = 0.4 * grit.sample(u, v);
        mortar + t * (face - mortar)
    })
}

/// Bricks of 64 × 32 pixels in running bond, with rounded edges, mortar
/// grooves and a faint surface grain.
pub(crate) fn brick(seed: u64, size: usize) -> Field {
    let bond = Layout::running_bond(size as f64, 64.0, 32.0);
    let grain = fbm(seed, "brick-grain", 32, 3, 0.5);
    let lift_seed = sub_seed(seed, "brick-lift");
    sampled(size, |x, y, u, v| {
        let hit = bond.locate(x as f64 + 0.5, y as f64 + 0.5);
        let top = 4.0 + 0.8 * unit(hash2(lift_seed, hit.id, 0));
        let t = smoothstep(2.0, 6.0, hit.edge);
        let mortar = 0.5 + 0.15 * grain.sample(v, u);
        mortar + t * (top + 0.25 * grain.sample(u, v) - mortar)
    })
}

/// Distance from `(px, py)` to the segment `a → b`.
fn segment_distance(px: f64, py: f64, a: (f64, f64), b: (f64, f64)) -> f64 {
    let (ex, ey) = (b.0 - a.0, b.1 - a.1);
    let (wx, wy) = (px - a.0, py - a.1);
    let len2 = ex * ex + ey * ey;
    let t = if len2 > 0.0 {
        ((wx * ex + wy * ey) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (wx - t * ex, wy - t * ey);
    (dx * dx + dy * dy).sqrt()
}

/// A circuit board: traces that random-walk between the nodes of a 32-pixel
/// grid in the 8 directions, ending in round drilled pads; a few lone pads
/// (vias) sit on other nodes.
pub(crate) fn circuit(seed: u64, size: usize) -> Field {
    const PITCH: f64 = 32.0;
    const TRACE_HALF_WIDTH: f64 = 3.0;
    const TRACE_HEIGHT: f64 = 1.6;
    const PAD_RADIUS: f64 = 8.0;
    const HOLE_RADIUS: f64 = 3.0;
    const PAD_HEIGHT: f64 = 2.2;
    const DIRS: [(i64, i64); 8] = [
        (1, 0),
        (1, 1),
        (0, 1),
        (-1, 1),
        (-1, 0),
        (-1, -1),
        (0, -1),
        (1, -1),
    ];

    let mut rng = SplitMix64::new(sub_seed(seed, "circuit"));
    let nodes = (size as f64 / PITCH) as u32;
    let mut segments = Vec::new();
    let mut pads = Vec::new();
    for _ in 0..40 {
        let (mut i, mut j) = (i64::from(rng.below(nodes)), i64::from(rng.below(nodes)));
        let mut dir = rng.below(8) as usize;
        pads.push((i, j));
        for _ in 0..3 + rng.below(7) {
            match rng.below(10) {
                0 | 1 => dir = (dir + 1) % 8,
                2 | 3 => dir = (dir + 7) % 8,
                _ => {}
            }
            let (di, dj) = DIRS[dir];
            segments.push(((i, j), (i + di, j + dj)));
            i += di;
            j += dj;
        }
        pads.push((i, j));
    }
    for _ in 0..16 {
        pads.push((i64::from(rng.below(nodes)), i64::from(rng.below(nodes))));
    }

    let node = |(i, j): (i64, i64)| ((i as f64 + 0.5) * PITCH, (j as f64 + 0.5) * PITCH);
    let mut field = Field::filled(size, size, 0.0);
    let mut raise = |x0: f64, y0: f64, x1: f64, y1: f64, height: &dyn Fn(f64, f64) -> f64| {
        for y in y0.floor() as i64..=y1.ceil() as i64 {
            for x in x0.floor() as i64..=x1.ceil() as i64 {
                let h = height(x as f64 + 0.5, y as f64 + 0.5);
                let cell = field.at_mut_wrapped(x, y);
                *cell = cell.max(h);
            }
        }
    };
    let reach = TRACE_HALF_WIDTH + 1.0;
    for &(a, b) in &segments {
        let (pa, pb) = (node(a), node(b));
        raise(
            pa.0.min(pb.0) - reach,
            pa.1.min(pb.1) - reach,
            pa.0.max(pb.0) + reach,
            pa.1.max(pb.1) + reach,
            &|x, y| {
                let inside = TRACE_HALF_WIDTH - segment_distance(x, y, pa, pb);
                TRACE_HEIGHT * smoothstep(-1.0, 1.0, inside)
            },
        );
    }
    let reach = PAD_RADIUS + 1.0;
    for &p in &pads {
        let c = node(p);
        raise(
            c.0 - reach,
            c.1 - reach,
            c.0 + reach,
            c.1 + reach,
            &|x, y| {
                let d = ((x - c.0) * (x - c.0) + (y - c.1) * (y - c.1)).sqrt();
                let inside = (PAD_RADIUS - d).min(d - HOLE_RADIUS);
                PAD_HEIGHT * smoothstep(-1.0, 1.2, inside)
            },
        );
    }
    field
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_distance_measures_to_the_nearest_point() {
        assert_eq!(segment_distance(5.0, 3.0, (0.0, 0.0), (10.0, 0.0)), 3.0);
        assert_eq!(segment_distance(13.0, 4.0, (0.0, 0.0), (10.0, 0.0)), 5.0);
        assert_eq!(segment_distance(1.0, 1.0, (1.0, 1.0), (1.0, 1.0)), 0.0);
    }
}
