//! Tileable noise: Perlin-style gradient noise on a periodic lattice, its
//! fractal sums, and Worley (cellular) cells with exact distances to the cell
//! borders.
//!
//! Coordinates are texture coordinates `u, v` in `[0, 1)`; every function here
//! has period 1 in both, so a texture sampled at `x / width, y / height` tiles
//! seamlessly. Only `+ − × ÷`, `floor` and `sqrt` are used, all of which IEEE 754
//! rounds exactly, so results are bit-identical on every platform (no `sin`,
//! `exp` or `powf`, whose last bits differ between C libraries).

use crate::rng::{hash2, mix, unit};

/// Hermite interpolation of `x` from 0 at `e0` to 1 at `e1`, flat at both ends.
pub(crate) fn smoothstep(e0: f64, e1: f64, x: f64) -> f64 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Linear interpolation from `a` at `t = 0` to `b` at `t = 1`.
pub(crate) fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

/// Perlin's quintic fade `6t⁵ − 15t⁴ + 10t³`: its second derivative vanishes
/// at the lattice lines, so the noise has no visible grid creases.
fn fade(t: f64) -> f64 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

/// The unit gradient at lattice point `(i, j)`, uniformly distributed in
/// direction: a point drawn in the square, kept if it falls in the unit disc
/// (and not too near its centre), then normalised.
fn lattice_gradient(seed: u64, i: u32, j: u32) -> (f64, f64) {
    let mut h = hash2(seed, i, j);
    loop {
        // Low and high 32 bits give the two coordinates.
        let a = unit(h << 32) * 2.0 - 1.0;
        let b = unit(h & 0xffff_ffff_0000_0000) * 2.0 - 1.0;
        let r2 = a * a + b * b;
        if (0.01..=1.0).contains(&r2) {
            let r = r2.sqrt();
            return (a / r, b / r);
        }
        h = mix(h);
    }
}

/// One octave of tileable gradient noise with `px × py` lattice cells over the
/// unit square. Values lie roughly in `[-1, 1]`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Gradient {
    /// Seed of the lattice gradients.
    pub(crate) seed: u64,
    /// Lattice cells across `u` (the period in cells).
    pub(crate) px: u32,
    /// Lattice cells across `v`.
    pub(crate) py: u32,
}

impl Gradient {
    /// The noise at texture coordinates `(u, v)`.
    pub(crate) fn sample(&self, u: f64, v: f64) -> f64 {
        let x = u * f64::from(self.px);
        let y = v * f64::from(self.py);
        let (xf, yf) = (x.floor(), y.floor());
        let (fx, fy) = (x - xf, y - yf);
        let i0 = (xf as i64).rem_euclid(i64::from(self.px)) as u32;
        let j0 = (yf as i64).rem_euclid(i64::from(self.py)) as u32;
        let i1 = (i0 + 1) % self.px;
        let j1 = (j0 + 1) % self.py;
        let dot = |i, j, dx: f64, dy: f64| {
            let (gx, gy) = lattice_gradient(self.seed, i, j);
            gx * dx + gy * dy
        };
        let n00 = dot(i0, j0, fx, fy);
        let n10 = dot(i1, j0, fx - 1.0, fy);
        let n01 = dot(i0, j1, fx, fy - 1.0);
        let n11 = dot(i1, j1, fx - 1.0, fy - 1.0);
        let (sx, sy) = (fade(fx), fade(fy));
        // 2-D gradient noise peaks at ±√½; scale it to about ±1.
        lerp(lerp(n00, n10, sx), lerp(n01, n11, sx), sy) * std::f64::consts::SQRT_2
    }
}

/// Fractal Brownian motion: octaves of [`Gradient`] noise, each with twice the
/// lattice cells of the previous one and `gain` times its amplitude,
/// normalised by the total amplitude so values stay roughly in `[-1, 1]`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fbm {
    /// Seed of the first octave; octave `k` uses a seed derived from it.
    pub(crate) seed: u64,
    /// Lattice cells across `u` of the first octave.
    pub(crate) px: u32,
    /// Lattice cells across `v` of the first octave.
    pub(crate) py: u32,
    /// Number of octaves.
    pub(crate) octaves: u32,
    /// Amplitude ratio between successive octaves.
    pub(crate) gain: f64,
}

impl Fbm {
    fn octave(&self, k: u32) -> Gradient {
        Gradient {
            seed: mix(self.seed ^ u64::from(k)),
            px: self.px << k,
            py: self.py << k,
        }
    }

    /// The sum at texture coordinates `(u, v)`.
    pub(crate) fn sample(&self, u: f64, v: f64) -> f64 {
        let (mut total, mut norm, mut amp) = (0.0, 0.0, 1.0);
        for k in 0..self.octaves {
            total += amp * self.octave(k).sample(u, v);
            norm += amp;
            amp *= self.gain;
        }
        total / norm
    }

    /// The ridged variant: each octave contributes `(1 − |n|)²`, which turns
    /// the zero crossings of the noise into sharp crests, weighted by the
    /// previous octave's contribution so that detail gathers on the crests
    /// and valleys stay smooth. Values lie in `[0, 1]`.
    pub(crate) fn ridged(&self, u: f64, v: f64) -> f64 {
        let (mut total, mut norm, mut amp, mut weight) = (0.0, 0.0, 1.0, 1.0);
        for k in 0..self.octaves {
            let r = 1.0 - self.octave(k).sample(u, v).abs().min(1.0);
            let r = r * r * weight;
            total += amp * r;
            norm += amp;
            amp *= self.gain;
            weight = (2.0 * r).min(1.0);
        }
        total / norm
    }
}

/// The Worley cell a point falls in.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CellHit {
    /// Index of the cell (`row · cells + column` of its feature point's cell).
    pub(crate) id: u32,
    /// Distance to the nearest border with another cell, in texture units.
    pub(crate) edge_dist: f64,
}

/// A tileable Voronoi diagram: one jittered feature point in each of
/// `cells × cells` grid squares, with distances measured on the torus.
#[derive(Clone, Debug)]
pub(crate) struct Cells {
    cells: u32,
    /// Feature points in grid units, each inside its own square.
    points: Vec<(f64, f64)>,
}

impl Cells {
    /// A diagram with `cells × cells` feature points; `jitter` in `[0, 1]` is
    /// how far from its square's centre a point may wander (1: anywhere).
    pub(crate) fn new(seed: u64, cells: u32, jitter: f64) -> Self {
        let mut points = Vec::with_capacity((cells * cells) as usize);
        for j in 0..cells {
            for i in 0..cells {
                let h = hash2(seed, i, j);
                let jx = (unit(h) - 0.5) * jitter;
                let jy = (unit(mix(h)) - 0.5) * jitter;
                points.push((f64::from(i) + 0.5 + jx, f64::from(j) + 0.5 + jy));
            }
        }
        Self { cells, points }
    }

    /// Which cell `(u, v)` lies in, and how far it is from the cell's point and
    /// border.
    pub(crate) fn locate(&self, u: f64, v: f64) -> CellHit {
        let n = f64::from(self.cells);
        let (x, y) = (u * n, v * n);
        let (ci, cj) = (x.floor() as i64, y.floor() as i64);
        // A 5 × 5 neighbourhood is enough for every point whose bisector with
        // the nearest point can be the closest border.
        let mut near = [(0u32, 0.0f64, 0.0f64); 25];
        let mut count = 0;
        for dj in -2..=2 {
            for di in -2..=2 {
                let (gi, gj) = (ci + di, cj + dj);
                let wi = gi.rem_euclid(i64::from(self.cells));
                let wj = gj.rem_euclid(i64::from(self.cells));
                let id = (wj * i64::from(self.cells) + wi) as u32;
                let (px, py) = self.points[id as usize];
                // The point's copy in the neighbouring period, unwrapped.
                let ox = px + (gi - wi) as f64;
                let oy = py + (gj - wj) as f64;
                near[count] = (id, ox, oy);
                count += 1;
            }
        }
        let d2 = |p: &(u32, f64, f64)| (p.1 - x) * (p.1 - x) + (p.2 - y) * (p.2 - y);
        let mut best = 0;
        for k in 1..count {
            if d2(&near[k]) < d2(&near[best]) {
                best = k;
            }
        }
        let (id, ax, ay) = near[best];
        let mut edge = f64::INFINITY;
        for (k, &(_, bx, by)) in near.iter().enumerate().take(count) {
            if k == best {
                continue;
            }
            // Distance from (x, y) to the bisector of a and b, on a's side.
            let (nx, ny) = (ax - bx, ay - by);
            let len = (nx * nx + ny * ny).sqrt();
            let (mx, my) = ((ax + bx) * 0.5, (ay + by) * 0.5);
            edge = edge.min(((x - mx) * nx + (y - my) * ny) / len);
        }
        CellHit {
            id,
            edge_dist: edge / n,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gradient_noise_has_period_one() {
        let g = Gradient {
            seed: 3,
            px: 4,
            py: 6,
        };
        for &(u, v) in &[(0.1, 0.2), (0.73, 0.05), (0.5, 0.99)] {
            let a = g.sample(u, v);
            assert!((a - g.sample(u + 1.0, v)).abs() < 1e-12);
            assert!((a - g.sample(u, v + 1.0)).abs() < 1e-12);
            assert!((a - g.sample(u - 1.0, v - 1.0)).abs() < 1e-12);
        }
    }

    #[test]
    fn gradient_noise_is_zero_on_the_lattice_and_bounded() {
        let g = Gradient {
            seed: 9,
            px: 8,
            py: 8,
        };
        assert_eq!(g.sample(0.25, 0.5), 0.0);
        let mut rng = crate::rng::SplitMix64::new(1);
        for _ in 0..5_000 {
            let n = g.sample(rng.next_f64(), rng.next_f64());
            assert!(n.abs() <= 1.0 + 1e-9, "{n}");
        }
    }

    #[test]
    fn cells_are_continuous_across_the_wrap() {
        let cells = Cells::new(5, 6, 1.0);
        for k in 0..50 {
            let v = f64::from(k) / 50.0;
            let a = cells.locate(0.0, v);
            let b = cells.locate(1.0 - 1e-9, v);
            assert!(a.edge_dist >= 0.0);
            assert!((a.edge_dist - b.edge_dist).abs() < 1e-6 || a.id != b.id);
            assert_eq!(a.id, cells.locate(1.0, v).id);
        }
    }

    #[test]
    fn edge_distance_is_half_the_gap_on_a_regular_grid() {
        // With no jitter the cells are squares of side 1/4: a point a quarter of
        // the way across its square is 1/16 from the nearest border.
        let cells = Cells::new(1, 4, 0.0);
        let hit = cells.locate(1.0 / 16.0, 1.0 / 8.0);
        assert!((hit.edge_dist - 1.0 / 16.0).abs() < 1e-12);
        assert_eq!(hit.id, 0);
    }
}
