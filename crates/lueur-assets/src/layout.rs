//! Block layouts for walls: courses (rows) of blocks separated by mortar
//! joints, either a regular running bond of bricks or an irregular stone wall.
//!
//! A layout answers, for any pixel, which block it is in and how far it is
//! from the nearest joint. Both the colour wall and the wall normal map sample
//! the same [`WallPattern`], so the two line up when used together. Courses fill
//! the texture height exactly and each course's joints are laid out on a circle
//! of the texture's width, so every layout tiles.

use crate::noise::Fbm;
use crate::rng::{SplitMix64, sub_seed};

/// One row of blocks.
#[derive(Clone, Debug)]
struct Course {
    /// Top edge, in pixels from the top of the texture.
    top: f64,
    /// Height in pixels.
    height: f64,
    /// Horizontal offset of the course's first joint, in pixels.
    shift: f64,
    /// Left edges of the blocks before `shift` is applied, ascending from 0;
    /// the last block ends at the texture width.
    starts: Vec<f64>,
}

/// Where a pixel falls in a layout.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BlockHit {
    /// A number unique to the block within its layout.
    pub(crate) id: u32,
    /// Distance in pixels from the nearest joint's centre line (0 on the
    /// joint, the block's half-size in its middle).
    pub(crate) edge: f64,
}

/// Courses of blocks that exactly cover a `size × size` texture.
#[derive(Clone, Debug)]
pub(crate) struct Layout {
    size: f64,
    courses: Vec<Course>,
}

impl Layout {
    /// Bricks of `brick_w × brick_h` pixels in running bond: each course is
    /// shifted by half a brick from the one above. `size` must be a multiple of
    /// both and hold an even number of courses.
    pub(crate) fn running_bond(size: f64, brick_w: f64, brick_h: f64) -> Self {
        let rows = (size / brick_h).round() as usize;
        let per_row = (size / brick_w).round() as usize;
        let courses = (0..rows)
            .map(|r| Course {
                top: r as f64 * brick_h,
                height: brick_h,
                shift: if r % 2 == 0 { 0.0 } else { brick_w * 0.5 },
                starts: (0..per_row).map(|k| k as f64 * brick_w).collect(),
            })
            .collect();
        Self { size, courses }
    }

    /// An irregular wall: `rows` courses of random heights, each with 4 to 7
    /// blocks of random widths and a random shift.
    pub(crate) fn irregular(rng: &mut SplitMix64, size: f64, rows: usize) -> Self {
        let heights = random_partition(rng, rows, 0.65, 1.35, size);
        let mut top = 0.0;
        let mut courses = Vec::with_capacity(rows);
        for height in heights {
            let blocks = 4 + rng.below(4) as usize;
            let widths = random_partition(rng, blocks, 0.5, 1.5, size);
            let mut starts = Vec::with_capacity(blocks);
            let mut x = 0.0;
            for w in widths {
                starts.push(x);
                x += w;
            }
            courses.push(Course {
                top,
                height,
                shift: rng.range(0.0, size),
                starts,
            });
            top += height;
        }
        Self { size, courses }
    }

    /// The block containing point `(x, y)` in pixels (any values: the layout
    /// repeats with period `size`).
    pub(crate) fn locate(&self, x: f64, y: f64) -> BlockHit {
        let y = y.rem_euclid(self.size);
        let row = self.courses.iter().rposition(|c| c.top <= y).unwrap_or(0);
        let course = &self.courses[row];
        let dy = (y - course.top).min(course.top + course.height - y);
        let xs = (x - course.shift).rem_euclid(self.size);
        let col = course.starts.iter().rposition(|&s| s <= xs).unwrap_or(0);
        let left = course.starts[col];
        let right = course.starts.get(col + 1).copied().unwrap_or(self.size);
        let dx = (xs - left).min(right - xs);
        BlockHit {
            id: (row * 64 + col) as u32,
            edge: dx.min(dy).max(0.0),
        }
    }
}

/// `n` random positive parts of `total`, each drawn in `[lo, hi)` before all are
/// scaled to sum to `total`.
fn random_partition(rng: &mut SplitMix64, n: usize, lo: f64, hi: f64, total: f64) -> Vec<f64> {
    let weights: Vec<f64> = (0..n).map(|_| rng.range(lo, hi)).collect();
    let sum: f64 = weights.iter().sum();
    weights.iter().map(|w| w / sum * total).collect()
}

/// The irregular stone wall shared by `wall.png` and `wall-normal.png`: an
/// irregular [`Layout`] seen through a low-frequency warp (so joints wander)
/// with noise added to the joint distance (so block edges look chipped).
#[derive(Clone, Debug)]
pub(crate) struct WallPattern {
    size: f64,
    layout: Layout,
    warp_x: Fbm,
    warp_y: Fbm,
    chips: Fbm,
}

impl WallPattern {
    /// How far joints wander from straight lines, in pixels.
    const WARP_PX: f64 = 4.5;
    /// How much chipping moves a block's outline, in pixels.
    const CHIP_PX: f64 = 2.5;

    /// The wall for `seed` on a `size × size` texture.
    pub(crate) fn new(seed: u64, size: usize) -> Self {
        let mut rng = SplitMix64::new(sub_seed(seed, "wall-layout"));
        let fbm = |tag, px, octaves| Fbm {
            seed: sub_seed(seed, tag),
            px,
            py: px,
            octaves,
            gain: 0.5,
        };
        Self {
            size: size as f64,
            layout: Layout::irregular(&mut rng, size as f64, 9),
            warp_x: fbm("wall-warp-x", 4, 3),
            warp_y: fbm("wall-warp-y", 4, 3),
            chips: fbm("wall-chips", 24, 3),
        }
    }

    /// The block at pixel `(x, y)`; its `edge` may be negative where chipping
    /// eats into the block, which reads as wider mortar.
    pub(crate) fn sample(&self, x: usize, y: usize) -> BlockHit {
        let (u, v) = (x as f64 / self.size, y as f64 / self.size);
        let wx = Self::WARP_PX * self.warp_x.sample(u, v);
        let wy = Self::WARP_PX * self.warp_y.sample(u, v);
        let mut hit = self.layout.locate(x as f64 + 0.5 + wx, y as f64 + 0.5 + wy);
        hit.edge += Self::CHIP_PX * self.chips.sample(u, v);
        hit
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn running_bond_staggers_joints_by_half_a_brick() {
        let bond = Layout::running_bond(512.0, 64.0, 32.0);
        // A head joint of the first course, and the middle of a brick below it.
        assert_eq!(bond.locate(64.0, 16.0).edge, 0.0);
        assert_eq!(bond.locate(64.0, 48.0).edge, 16.0);
        // Bed joints lie every 32 pixels, including the texture's edge.
        assert_eq!(bond.locate(40.0, 0.0).edge, 0.0);
        assert_eq!(bond.locate(40.0, 32.0).edge, 0.0);
    }

    #[test]
    fn irregular_courses_fill_the_texture() {
        let mut rng = SplitMix64::new(4);
        let wall = Layout::irregular(&mut rng, 512.0, 9);
        let last = wall.courses.last().expect("nine courses");
        assert!((last.top + last.height - 512.0).abs() < 1e-9);
        for c in &wall.courses {
            assert!(c.starts.len() >= 4 && c.starts[0] == 0.0);
            assert!(c.starts.windows(2).all(|w| w[0] < w[1]));
        }
    }

    #[test]
    fn blocks_repeat_with_the_texture() {
        let mut rng = SplitMix64::new(8);
        let wall = Layout::irregular(&mut rng, 512.0, 9);
        for &(x, y) in &[(3.5, 7.5), (300.25, 100.0), (511.5, 511.5)] {
            let a = wall.locate(x, y);
            let b = wall.locate(x + 512.0, y - 512.0);
            assert_eq!(a.id, b.id);
            assert!((a.edge - b.edge).abs() < 1e-9);
        }
    }
}
