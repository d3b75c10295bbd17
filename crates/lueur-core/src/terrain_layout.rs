//! Where the terrain's patches lie and how finely distance LOD cuts them,
//! in one place: the patch corners lueur's tessellation shaders get, the
//! CPU grid that draws the same triangles without tessellation, and the
//! course's single patch all place their points with [`plane_point`]; the
//! tessellation control shader's distance constant is
//! [`LOD_REFERENCE_DISTANCE`], passed to it as `LUEUR_LOD_DISTANCE`, and
//! the CPU grid's levels come from [`lod_edge_level`], its expression.
//! Plain data and arithmetic, no GL.

use glam::Vec3;

/// The distance, in world units, at which an edge gets the uniform outer
/// level under distance LOD; an edge twice as far gets half the level.
pub const LOD_REFERENCE_DISTANCE: f32 = 20.0;

/// The point `(s, t)` of the terrain's square of half side `half_size`
/// in its plane `y = 0`: `s` runs along +x and `t` along −z, both from 0
/// to 1, as the heightmap's texture coordinates do.
pub fn plane_point(half_size: f32, s: f32, t: f32) -> Vec3 {
    Vec3::new(
        -half_size + 2.0 * half_size * s,
        0.0,
        half_size - 2.0 * half_size * t,
    )
}

/// The `(s, t)` of the point `(u, v)` (each in `[0, 1]`) of patch
/// `(i, j)` of an `n × n` grid; its corners are `(u, v)` in {0, 1}².
pub fn patch_st(n: u32, i: u32, j: u32, u: f32, v: f32) -> (f32, f32) {
    let n = n.max(1) as f32;
    ((i as f32 + u) / n, (j as f32 + v) / n)
}

/// The outer level distance LOD gives an edge whose midpoint is `distance`
/// from the eye, for the uniform outer level `outer`, before the driver's
/// clamping to its maximum: `terrain.tesc`'s expression, operation by
/// operation (a distance under 1e-3 counts as 1e-3, a level under 1 as 1).
pub fn lod_edge_level(outer: f32, distance: f32) -> f32 {
    (outer * LOD_REFERENCE_DISTANCE / distance.max(1e-3)).max(1.0)
}

/// [`LOD_REFERENCE_DISTANCE`] as a GLSL float literal, for its define.
pub fn lod_distance_glsl() -> String {
    format!("{LOD_REFERENCE_DISTANCE:?}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_span_the_square_with_s_along_x_and_t_along_minus_z() {
        assert_eq!(plane_point(10.0, 0.0, 0.0), Vec3::new(-10.0, 0.0, 10.0));
        assert_eq!(plane_point(10.0, 1.0, 1.0), Vec3::new(10.0, 0.0, -10.0));
        assert_eq!(plane_point(10.0, 0.5, 0.25), Vec3::new(0.0, 0.0, 5.0));
        // Neighbouring patches share their edge's points exactly.
        let right_of_first = patch_st(8, 0, 3, 1.0, 0.5);
        let left_of_second = patch_st(8, 1, 3, 0.0, 0.5);
        assert_eq!(right_of_first, left_of_second);
        assert_eq!(
            patch_st(0, 0, 0, 1.0, 1.0),
            (1.0, 1.0),
            "no division by zero"
        );
    }

    #[test]
    fn the_level_halves_with_twice_the_distance_and_stays_finite_and_at_least_one() {
        assert_eq!(lod_edge_level(16.0, LOD_REFERENCE_DISTANCE), 16.0);
        assert_eq!(lod_edge_level(16.0, 2.0 * LOD_REFERENCE_DISTANCE), 8.0);
        assert_eq!(lod_edge_level(16.0, 1e9), 1.0);
        assert!(lod_edge_level(64.0, 0.0).is_finite());
        assert_eq!(lod_distance_glsl(), "20.0");
    }
}
