//! Height field → tangent-space normal map, and the 8-bit encoding of unit
//! vectors that the shaders decode with `n = texel · 2 − 1`.
//!
//! Conventions (those of OpenGL-style normal maps): `x` points right, `y`
//! points *up* in texture space, `z` out of the surface. PNG rows go down, so
//! the `y` derivative is taken from the row above minus the row below.
//! Derivatives wrap around, so a tileable height field gives a tileable map.

use crate::field::Field;

/// Encodes a unit vector as `round((n · 0.5 + 0.5) · 255)` per component; the
/// flat normal `(0, 0, 1)` becomes exactly `(128, 128, 255)`.
pub(crate) fn encode(n: [f64; 3]) -> [u8; 3] {
    n.map(|c| ((c * 0.5 + 0.5).clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// The vector a shader reads back from an encoded texel: `texel / 255 · 2 − 1`.
#[cfg(test)]
pub(crate) fn decode(texel: [u8; 3]) -> [f64; 3] {
    texel.map(|c| f64::from(c) / 255.0 * 2.0 - 1.0)
}

/// The unit normal of height field `h` at column `x`, row `y`: the surface
/// normal `normalize(−s · ∂h/∂x, −s · ∂h/∂y, 1)` of `z = s · h(x, y)`, with `y`
/// up (towards row 0), central differences, heights and distances both in
/// pixels, and `strength` the factor `s`. A bump's normals thus point away
/// from its top on all four sides.
pub(crate) fn normal_at(h: &Field, strength: f64, x: usize, y: usize) -> [f64; 3] {
    let (xi, yi) = (x as i64, y as i64);
    let dh_dx = (h.get_wrapped(xi + 1, yi) - h.get_wrapped(xi - 1, yi)) * 0.5;
    // Row − 1 is one pixel up.
    let dh_dy = (h.get_wrapped(xi, yi - 1) - h.get_wrapped(xi, yi + 1)) * 0.5;
    let (nx, ny) = (-strength * dh_dx, -strength * dh_dy);
    let len = (nx * nx + ny * ny + 1.0).sqrt();
    [nx / len, ny / len, 1.0 / len]
}

/// The RGB8 pixels (row-major, top row first) of the normal map of `h`.
pub(crate) fn normal_map(h: &Field, strength: f64) -> Vec<u8> {
    let mut out = Vec::with_capacity(h.width() * h.height() * 3);
    for y in 0..h.height() {
        for x in 0..h.width() {
            out.extend_from_slice(&encode(normal_at(h, strength, x, y)));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_height_is_exactly_128_128_255() {
        let map = normal_map(&Field::filled(16, 16, 3.25), 4.0);
        assert!(
            map.chunks(3).all(|t| t == [128, 128, 255]),
            "{:?}",
            &map[..3]
        );
    }

    #[test]
    fn slopes_tilt_the_normal_downhill_with_y_up() {
        // Height rising to the right: the normal leans left (−x).
        let east = Field::from_fn(16, 16, |x, _| x as f64);
        let n = normal_at(&east, 1.0, 8, 8);
        let k = 1.0 / 2f64.sqrt();
        assert!((n[0] + k).abs() < 1e-12 && n[1].abs() < 1e-12 && (n[2] - k).abs() < 1e-12);
        // Height rising towards the top of the image (up in texture space):
        // the normal leans towards −y.
        let north = Field::from_fn(16, 16, |_, y| 16.0 - y as f64);
        let n = normal_at(&north, 1.0, 8, 8);
        assert!(n[0].abs() < 1e-12 && (n[1] + k).abs() < 1e-12);
        assert_eq!(encode(n)[1], 37);
    }

    #[test]
    fn a_bump_is_redder_on_its_right_and_greener_on_its_top() {
        // A cone centred on pixel (16, 16); row 10 is above the centre.
        let cone = Field::from_fn(32, 32, |x, y| {
            let (dx, dy) = (x as f64 - 16.0, y as f64 - 16.0);
            10.0 - (dx * dx + dy * dy).sqrt()
        });
        let map = normal_map(&cone, 1.0);
        let texel = |x: usize, y: usize| &map[(y * 32 + x) * 3..][..3];
        assert!(texel(22, 16)[0] > 128 && texel(10, 16)[0] < 128);
        assert!(texel(16, 10)[1] > 128 && texel(16, 22)[1] < 128);
    }

    #[test]
    fn decode_undoes_encode_within_quantisation() {
        for n in [[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [-0.48, 0.6, 0.64]] {
            let d = decode(encode(n));
            for (a, b) in d.iter().zip(n) {
                assert!((a - b).abs() <= 1.0 / 255.0 + 1e-12);
            }
        }
    }
}
