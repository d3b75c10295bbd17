//! A quad patch subdivided on the CPU as OpenGL's tessellator subdivides
//! it with `layout(quads, equal_spacing)` (OpenGL 4.6, section 11.2.2.2),
//! for contexts without tessellation shaders (WebGL2): the terrain is then
//! drawn at the same inner and outer levels, with the same vertices and
//! the same number of triangles, from a grid that the vertex shader lifts.
//!
//! All four outer levels and the inner level at 1 give one quad.
//! Otherwise an inner level of 1 counts as 2, and the domain is cut into
//! concentric rings `1/n` apart (`n` the inner level): the outer ring's
//! sides are cut into their outer levels' segments, each inner ring's into
//! `n − 2r`, down to a single point (even `n`) or a single quad (odd `n`).
//! Each strip between two rings is filled with triangles. How a strip is
//! cut is the implementation's choice in OpenGL; here, as Mesa's
//! tessellator does between rings of the same level, each step advances
//! along whichever ring's next vertex comes first, and where both come
//! together the diagonal leans towards the middle of the side; between an
//! outer edge of another level and the first ring a driver may cut the
//! strip otherwise.

/// A patch's subdivision: points of the domain `[0, 1]²` and triangles
/// counter-clockwise in (u, v).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PatchGrid {
    /// Domain coordinates (u, v) of each vertex.
    pub uv: Vec<[f32; 2]>,
    /// Triangle list.
    pub indices: Vec<u32>,
}

impl PatchGrid {
    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    fn push(&mut self, uv: [f32; 2]) -> u32 {
        self.uv.push(uv);
        self.uv.len() as u32 - 1
    }
}

/// A tessellation level as equal spacing uses it: clamped to `[1, max]`
/// (a level below 1 would discard the patch), then rounded up.
pub fn equal_spacing_level(level: f32, max: u32) -> u32 {
    let max = max.max(1) as f32;
    if level.is_nan() {
        return 1;
    }
    level.clamp(1.0, max).ceil() as u32
}

/// `k / n`, the one expression every point of an edge is computed with, so
/// two patches sharing an edge place its points on the same floats.
fn fraction(k: u32, n: u32) -> f32 {
    k as f32 / n.max(1) as f32
}

/// A point of a ring's side: its vertex, and how far along the side's
/// direction it lies, as the fraction `num / den` of the patch's edge.
#[derive(Clone, Copy, Debug)]
struct SidePoint {
    vertex: u32,
    num: u64,
    den: u64,
}

impl SidePoint {
    /// Whether this point lies before `other` along the side.
    fn before(&self, other: &SidePoint) -> bool {
        self.num * other.den < other.num * self.den
    }

    /// Whether this point lies before the middle of the side.
    fn before_middle(&self) -> bool {
        2 * self.num < self.den
    }
}

/// The domain point `along` the way down side `side` of the ring whose
/// sides are `offset` in from the patch's edges (both as fractions `k/n`):
/// sides 0 to 3 run counter-clockwise, v = 0 rightwards, u = 1 upwards,
/// v = 1 leftwards, u = 0 downwards.
fn side_uv(
    side: usize,
    (along, along_den): (u32, u32),
    (offset, offset_den): (u32, u32),
) -> [f32; 2] {
    let a = fraction(along, along_den);
    let back = fraction(along_den - along, along_den);
    let near = fraction(offset, offset_den);
    let far = fraction(offset_den - offset, offset_den);
    match side {
        0 => [a, near],
        1 => [far, a],
        2 => [back, far],
        _ => [near, back],
    }
}

/// Subdivides a quad patch at integer levels: `inner` in both directions,
/// `outer` for the edges u = 0, v = 0, u = 1 and v = 1, in the order of
/// `gl_TessLevelOuter`. Levels of 0 count as 1.
pub fn subdivide_quad(inner: u32, outer: [u32; 4]) -> PatchGrid {
    let outer = outer.map(|o| o.max(1));
    let mut grid = PatchGrid::default();
    if inner <= 1 && outer == [1; 4] {
        grid.uv = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        grid.indices = vec![0, 1, 3, 1, 2, 3];
        return grid;
    }
    let n = inner.max(2);
    // The ring sides run counter-clockwise from (0, 0): v = 0, u = 1,
    // v = 1, u = 0; gl_TessLevelOuter lists u = 0 first.
    let side_levels = [outer[1], outer[2], outer[3], outer[0]];

    // Each ring's four sides, each with both its corners (a side's last
    // point is the next side's first).
    let mut rings: Vec<[Vec<SidePoint>; 4]> = Vec::new();
    let mut r = 0;
    while n >= 2 * r {
        let segments: [u32; 4] = if r == 0 { side_levels } else { [n - 2 * r; 4] };
        if segments[0] == 0 {
            let centre = grid.push([0.5, 0.5]);
            let p = SidePoint {
                vertex: centre,
                num: 1,
                den: 2,
            };
            rings.push([vec![p], vec![p], vec![p], vec![p]]);
            break;
        }
        let mut sides: [Vec<SidePoint>; 4] = Default::default();
        for (side, &m) in segments.iter().enumerate() {
            for k in 0..m {
                // Ring 0 is cut into m segments of its edge; ring r into
                // n − 2r segments of 1/n, starting r/n along.
                let (along, den) = if r == 0 { (k, m) } else { (r + k, n) };
                let vertex = grid.push(side_uv(side, (along, den), (r, n)));
                sides[side].push(SidePoint {
                    vertex,
                    num: u64::from(along),
                    den: u64::from(den),
                });
            }
        }
        for side in 0..4 {
            let first = sides[(side + 1) % 4][0];
            let den = if r == 0 {
                u64::from(segments[side])
            } else {
                u64::from(n)
            };
            let num = if r == 0 { den } else { u64::from(n - r) };
            sides[side].push(SidePoint {
                vertex: first.vertex,
                num,
                den,
            });
        }
        rings.push(sides);
        r += 1;
    }

    for pair in rings.windows(2) {
        for (outer_side, inner_side) in pair[0].iter().zip(&pair[1]) {
            stitch(&mut grid, outer_side, inner_side);
        }
    }
    // An odd level leaves a single quad in the middle.
    if let Some(last) = rings.last() {
        if last[0].len() == 2 {
            let [a, b] = [last[0][0].vertex, last[0][1].vertex];
            let [c, d] = [last[2][0].vertex, last[2][1].vertex];
            grid.indices.extend_from_slice(&[d, a, b, d, b, c]);
        }
    }
    grid
}

/// Fills the strip between a ring's side and the side of the ring inside
/// it, both from the same corner onwards, counter-clockwise: the outer
/// side lies to the right.
fn stitch(grid: &mut PatchGrid, outer: &[SidePoint], inner: &[SidePoint]) {
    let (mut k, mut j) = (0, 0);
    while k + 1 < outer.len() || j + 1 < inner.len() {
        let advance_outer = if k + 1 == outer.len() {
            false
        } else if j + 1 == inner.len() || outer[k + 1].before(&inner[j + 1]) {
            true
        } else if inner[j + 1].before(&outer[k + 1]) {
            false
        } else {
            // Both next points face each other: the diagonal's inner end
            // is the one nearer the middle of the side.
            !outer[k].before_middle()
        };
        let (o, i) = (outer[k].vertex, inner[j].vertex);
        if advance_outer {
            grid.indices.extend_from_slice(&[o, outer[k + 1].vertex, i]);
            k += 1;
        } else {
            grid.indices.extend_from_slice(&[i, o, inner[j + 1].vertex]);
            j += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The triangles OpenGL's quad tessellation makes (see the module doc).
    fn expected_triangles(inner: u32, outer: [u32; 4]) -> usize {
        if inner == 1 && outer == [1; 4] {
            return 2;
        }
        let n = inner.max(2) as usize;
        2 * (n - 2) * (n - 2) + outer.iter().map(|&o| o as usize + n - 2).sum::<usize>()
    }

    fn signed_area(g: &PatchGrid, tri: &[u32]) -> f32 {
        let p = |i: u32| g.uv[i as usize];
        let (a, b, c) = (p(tri[0]), p(tri[1]), p(tri[2]));
        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))
    }

    const CASES: &[(u32, [u32; 4])] = &[
        (1, [1, 1, 1, 1]),
        (1, [4, 4, 4, 4]),
        (4, [1, 1, 1, 1]),
        (2, [2, 2, 2, 2]),
        (2, [5, 5, 5, 5]),
        (3, [7, 7, 7, 7]),
        (5, [5, 5, 5, 5]),
        (8, [8, 8, 8, 8]),
        (7, [3, 3, 3, 3]),
        (64, [64, 64, 64, 64]),
        (5, [1, 3, 6, 2]),
        (9, [2, 16, 5, 9]),
    ];

    #[test]
    fn triangle_counts_follow_the_equal_spacing_rules() {
        for &(inner, outer) in CASES {
            let g = subdivide_quad(inner, outer);
            assert_eq!(
                g.triangle_count(),
                expected_triangles(inner, outer),
                "{inner:?} {outer:?}"
            );
        }
        assert_eq!(subdivide_quad(8, [8; 4]).triangle_count(), 2 * 8 * 8);
    }

    #[test]
    fn triangles_are_counter_clockwise_and_tile_the_square() {
        for &(inner, outer) in CASES {
            let g = subdivide_quad(inner, outer);
            let mut total = 0.0f64;
            for tri in g.indices.chunks_exact(3) {
                let a = signed_area(&g, tri);
                assert!(a > 0.0, "{inner:?} {outer:?}: {tri:?} has area {a}");
                total += f64::from(a);
            }
            assert!((total - 1.0).abs() < 1e-5, "{inner:?} {outer:?}: {total}");
            assert!(g.indices.iter().all(|&i| (i as usize) < g.uv.len()));
        }
    }

    #[test]
    fn each_outer_edge_has_its_level_s_points_at_k_over_the_level() {
        let outer = [3, 5, 7, 2];
        let g = subdivide_quad(6, outer);
        let on = |axis: usize, value: f32| -> Vec<f32> {
            let mut v: Vec<f32> =
                g.uv.iter()
                    .filter(|p| p[axis] == value)
                    .map(|p| p[1 - axis])
                    .collect();
            v.sort_by(f32::total_cmp);
            v
        };
        let expected = |o: u32| (0..=o).map(|k| fraction(k, o)).collect::<Vec<_>>();
        assert_eq!(on(0, 0.0), expected(outer[0]));
        assert_eq!(on(1, 0.0), expected(outer[1]));
        assert_eq!(on(0, 1.0), expected(outer[2]));
        assert_eq!(on(1, 1.0), expected(outer[3]));
    }

    /// Mesa's tessellator at level 4 cuts the first ring's strips with
    /// diagonals towards each side's middle; the cuts here are the same.
    #[test]
    fn strips_between_rings_lean_towards_the_middle_of_each_side() {
        let g = subdivide_quad(4, [4; 4]);
        let has_edge = |a: [f32; 2], b: [f32; 2]| {
            let at = |p: [f32; 2]| g.uv.iter().position(|q| *q == p).unwrap() as u32;
            let (a, b) = (at(a), at(b));
            g.indices
                .chunks_exact(3)
                .any(|t| t.contains(&a) && t.contains(&b))
        };
        // Side u = 0 between v = 0.75 and 0.5, and between 0.5 and 0.25.
        assert!(has_edge([0.0, 0.75], [0.25, 0.5]));
        assert!(has_edge([0.0, 0.25], [0.25, 0.5]));
        assert!(!has_edge([0.0, 0.5], [0.25, 0.75]));
        // Level 4 ends in a fan around the centre; level 5 in a quad cut
        // from its top-left to its bottom-right corner.
        assert!(has_edge([0.25, 0.25], [0.5, 0.5]));
        let g5 = subdivide_quad(5, [5; 4]);
        let at = |p: [f32; 2]| g5.uv.iter().position(|q| *q == p).unwrap() as u32;
        let (tl, br) = (at([0.4, 0.6]), at([0.6, 0.4]));
        assert!(
            g5.indices
                .chunks_exact(3)
                .filter(|t| t.contains(&tl) && t.contains(&br))
                .count()
                == 2
        );
    }

    #[test]
    fn levels_are_clamped_and_rounded_up() {
        assert_eq!(equal_spacing_level(0.0, 64), 1);
        assert_eq!(equal_spacing_level(-3.0, 64), 1);
        assert_eq!(equal_spacing_level(2.01, 64), 3);
        assert_eq!(equal_spacing_level(8.0, 64), 8);
        assert_eq!(equal_spacing_level(1000.0, 64), 64);
        assert_eq!(equal_spacing_level(f32::NAN, 64), 1);
        assert_eq!(equal_spacing_level(f32::INFINITY, 64), 64);
        assert_eq!(equal_spacing_level(5.0, 0), 1);
    }
}
