//! The terrain's geometry as the grader reasons about it: the
//! heightmap's value at a point, the symmetries of the square a lookup
//! may take, how a hypothesis lifts the patch, and a captured vertex put
//! back where it stands on the patch through the inverse of the matrices.

use std::collections::HashSet;

use glam::{Mat4, Vec2, Vec4};
use lueur_mesh::TextureData;

use crate::grade::faults::Kind;

/// The course's height for a texel of 1.
pub(super) const HEIGHT_SCALE: f32 = 5.0;

/// Vertices may be this far, in pixels, from where a hypothesis puts
/// them: float rounding of the transforms.
pub(super) const VERTEX_PIXELS: f32 = 0.75;

/// Vertices beyond [`VERTEX_PIXELS`] a matching hypothesis may leave.
pub(super) const VERTEX_SHARE: f64 = 0.02;

/// The heightmap's value at `(s, t)`, filtered bilinearly and clamped at
/// the edges as the renderer's heightmap texture is (its red channel).
pub(crate) fn height_at(map: &TextureData, s: f32, t: f32) -> f32 {
    let (w, h) = (map.width.max(1) as f32, map.height.max(1) as f32);
    let x = (s * w - 0.5).clamp(0.0, w - 1.0);
    let y = (t * h - 0.5).clamp(0.0, h - 1.0);
    let (x0, y0) = (x.floor(), y.floor());
    let (a, b) = (x - x0, y - y0);
    let texel = |i: f32, j: f32| {
        let i = (i as u32).min(map.width.saturating_sub(1));
        let j = (j as u32).min(map.height.saturating_sub(1));
        f32::from(map.texel(i, j)[0]) / 255.0
    };
    let (x1, y1) = ((x0 + 1.0).min(w - 1.0), (y0 + 1.0).min(h - 1.0));
    (1.0 - a) * (1.0 - b) * texel(x0, y0)
        + a * (1.0 - b) * texel(x1, y0)
        + (1.0 - a) * b * texel(x0, y1)
        + a * b * texel(x1, y1)
}

/// How each transformed heightmap lookup looks, by its index (see
/// [`lookup`]).
pub(super) const LOOKUP_NAMES: [&str; 8] = [
    "where it should be",
    "transposed",
    "mirrored left to right",
    "mirrored top to bottom",
    "turned half a turn",
    "turned a quarter turn",
    "turned a quarter turn the other way",
    "transposed across the other diagonal",
];

/// The texture coordinates a lookup variant reads instead of `(s, t)`:
/// the eight symmetries of the square, the identity first.
pub(crate) fn lookup(value: u8, s: f32, t: f32) -> (f32, f32) {
    match value {
        1 => (t, s),
        2 => (1.0 - s, t),
        3 => (s, 1.0 - t),
        4 => (1.0 - s, 1.0 - t),
        5 => (1.0 - t, s),
        6 => (t, 1.0 - s),
        7 => (1.0 - t, 1.0 - s),
        _ => (s, t),
    }
}

/// How the height lifts the terrain in a hypothesis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Lift {
    /// `y += 5 · height`: the spec's.
    Five,
    /// `y += 10 · height`.
    Ten,
    /// `y += height`.
    One,
    /// No lift at all.
    Flat,
    /// `gl_Position.y += 5 · height`, after the projection.
    Clip,
}

impl Lift {
    pub(super) const ALL: [Lift; 5] = [Lift::Five, Lift::Ten, Lift::One, Lift::Flat, Lift::Clip];

    /// The scale of a lift in the patch's space (none after the
    /// projection).
    pub(super) fn scale(self) -> f32 {
        match self {
            Lift::Five => HEIGHT_SCALE,
            Lift::Ten => 2.0 * HEIGHT_SCALE,
            Lift::One => 1.0,
            Lift::Flat | Lift::Clip => 0.0,
        }
    }
}

/// One hypothesis on the geometry.
pub(super) struct Geometry {
    pub(super) lookup: u8,
    pub(super) lift: Lift,
}

impl Geometry {
    pub(super) fn kind(&self) -> Kind {
        if self.lookup == 0 && self.lift == Lift::Five {
            Kind::Reference
        } else {
            Kind::Mistake
        }
    }

    /// Each mistake of the hypothesis: its code and what it means.
    pub(super) fn named(&self) -> Vec<(&'static str, String)> {
        let mut out = Vec::new();
        match self.lift {
            Lift::Five => {}
            Lift::Ten => out.push((
                "heights-times-ten",
                "heights scaled ×10 instead of ×5".into(),
            )),
            Lift::One => out.push(("heights-not-scaled", "heights not scaled ×5".into())),
            Lift::Flat => out.push((
                "no-height",
                "the heightmap does not lift the terrain".into(),
            )),
            Lift::Clip => out.push((
                "height-in-clip-space",
                "the height is added in clip space, after the projection".into(),
            )),
        }
        if self.lookup != 0 {
            out.push((
                "heightmap-read-elsewhere",
                format!(
                    "the heightmap is read {} (gl_TessCoord instead of the interpolated texture \
                     coordinate?)",
                    LOOKUP_NAMES[usize::from(self.lookup)]
                ),
            ));
        }
        out
    }

    /// What the hypothesis's mistakes mean, in one sentence.
    pub(super) fn sentence(&self) -> String {
        self.named()
            .into_iter()
            .map(|(_, s)| s)
            .collect::<Vec<_>>()
            .join("; ")
    }
}

/// A captured vertex put back on the patch.
#[derive(Clone, Copy, Debug)]
pub(super) struct Placed {
    /// Texture coordinates of where it stands.
    pub(super) st: Vec2,
    /// Its clip position as captured.
    pub(super) clip: Vec4,
}

/// The window position, in pixels, of a clip position.
pub(super) fn window(c: Vec4, size: f32) -> Vec2 {
    if c.w.abs() < 1e-12 || !c.is_finite() {
        return Vec2::splat(f32::INFINITY);
    }
    Vec2::new(c.x / c.w, c.y / c.w) * 0.5 * size
}

/// Where a vertex stands on the patch, from its clip position under a
/// lift: in the patch's space through the inverse transform, or (height
/// added in clip space) from the components the lift leaves alone.
pub(super) fn stand(clip_of: &Mat4, inverse: &Mat4, half: f32, c: Vec4, lift: Lift) -> (f32, f32) {
    let (x, z) = match lift {
        Lift::Five | Lift::Ten | Lift::One | Lift::Flat => {
            let p = *inverse * c;
            if p.w.abs() < 1e-12 {
                return (f32::NAN, f32::NAN);
            }
            (p.x / p.w, p.z / p.w)
        }
        Lift::Clip => {
            // c.x, c.z and c.w are rows 0, 2, 3 of clip_of · (x, 0, z, 1):
            // least squares in x and z.
            let (a, b, d) = (clip_of.x_axis, clip_of.z_axis, clip_of.w_axis);
            let rows = [
                (a.x, b.x, c.x - d.x),
                (a.z, b.z, c.z - d.z),
                (a.w, b.w, c.w - d.w),
            ];
            let (mut aa, mut ab, mut bb, mut ar, mut br) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for (p, q, r) in rows {
                aa += p * p;
                ab += p * q;
                bb += q * q;
                ar += p * r;
                br += q * r;
            }
            let det = aa * bb - ab * ab;
            if det.abs() < 1e-12 {
                return (f32::NAN, f32::NAN);
            }
            ((ar * bb - br * ab) / det, (aa * br - ab * ar) / det)
        }
    };
    ((x + half) / (2.0 * half), (half - z) / (2.0 * half))
}

/// Where a hypothesis puts the vertex standing at `(s, t)`.
pub(super) fn predict(
    clip_of: &Mat4,
    half: f32,
    map: &TextureData,
    g: &Geometry,
    s: f32,
    t: f32,
) -> Vec4 {
    let (ls, lt) = lookup(g.lookup, s, t);
    let h = height_at(map, ls, lt);
    let (x, z) = (-half + 2.0 * half * s, half - 2.0 * half * t);
    match g.lift {
        Lift::Clip => {
            *clip_of * Vec4::new(x, 0.0, z, 1.0) + Vec4::new(0.0, HEIGHT_SCALE * h, 0.0, 0.0)
        }
        lift => *clip_of * Vec4::new(x, lift.scale() * h, z, 1.0),
    }
}

/// The share of vertices a hypothesis misplaces, and its vertices put
/// back on the patch.
pub(super) fn misplaced(
    clip: &[[f32; 4]],
    clip_of: &Mat4,
    half: f32,
    map: &TextureData,
    g: &Geometry,
    size: f32,
) -> (f64, Vec<Placed>) {
    let inverse = clip_of.inverse();
    let mut off = 0usize;
    let placed: Vec<Placed> = clip
        .iter()
        .map(|c| {
            let c = Vec4::from(*c);
            let (s, t) = stand(clip_of, &inverse, half, c, g.lift);
            let inside = (-0.01..=1.01).contains(&s) && (-0.01..=1.01).contains(&t);
            let p = predict(clip_of, half, map, g, s.clamp(0.0, 1.0), t.clamp(0.0, 1.0));
            if !inside || window(p, size).distance(window(c, size)) > VERTEX_PIXELS {
                off += 1;
            }
            Placed {
                st: Vec2::new(s, t),
                clip: c,
            }
        })
        .collect();
    let share = if clip.is_empty() {
        1.0
    } else {
        off as f64 / clip.len() as f64
    };
    (share, placed)
}

pub(super) fn key(st: Vec2) -> (i32, i32) {
    (
        (st.x * 2048.0).round() as i32,
        (st.y * 2048.0).round() as i32,
    )
}

/// The points of a tessellation, as a set.
pub(super) fn points(st: impl Iterator<Item = Vec2>) -> HashSet<(i32, i32)> {
    st.map(key).collect()
}

/// Whether two point sets are the same, up to rounding at a cell's edge.
pub(super) fn same_points(a: &HashSet<(i32, i32)>, b: &HashSet<(i32, i32)>) -> bool {
    let near = |p: &(i32, i32), set: &HashSet<(i32, i32)>| {
        (-1..=1).any(|dx| (-1..=1).any(|dy| set.contains(&(p.0 + dx, p.1 + dy))))
    };
    let missing =
        a.iter().filter(|p| !near(p, b)).count() + b.iter().filter(|p| !near(p, a)).count();
    missing as f64 <= 0.01 * (a.len() + b.len()) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heights_are_bilinear_and_clamped_at_the_edges() {
        let map = TextureData {
            width: 2,
            height: 1,
            pixels: vec![0, 0, 0, 255, 255, 255, 255, 255],
        };
        assert_eq!(height_at(&map, 0.0, 0.5), 0.0, "clamped, not wrapped");
        assert_eq!(height_at(&map, 1.0, 0.5), 1.0);
        assert!((height_at(&map, 0.5, 0.5) - 0.5).abs() < 1e-6);
        assert!((height_at(&map, 0.375, 0.0) - 0.25).abs() < 1e-6);
    }

    #[test]
    fn the_lookups_are_the_eight_symmetries_of_the_square() {
        let corners = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.25, 0.0)];
        let mut images: Vec<Vec<(f32, f32)>> = (0..8)
            .map(|v| corners.iter().map(|&(s, t)| lookup(v, s, t)).collect())
            .collect();
        assert_eq!(images[0], corners);
        images.sort_by(|a, b| a.partial_cmp(b).unwrap());
        images.dedup();
        assert_eq!(images.len(), 8, "all distinct");
    }

    #[test]
    fn a_vertex_is_put_back_where_it_stands_under_either_lift() {
        let camera = lueur_core::Camera::default();
        let clip_of = camera.projection(lueur_core::settings::Projection::Perspective, 100, 100)
            * camera.view();
        let inverse = clip_of.inverse();
        let (s, t, half) = (0.3f32, 0.8f32, 10.0f32);
        let (x, z) = (-half + 2.0 * half * s, half - 2.0 * half * t);
        let lifted = clip_of * Vec4::new(x, 2.5, z, 1.0);
        let (a, b) = stand(&clip_of, &inverse, half, lifted, Lift::Five);
        assert!((a - s).abs() < 1e-4 && (b - t).abs() < 1e-4, "{a} {b}");
        let clipped = clip_of * Vec4::new(x, 0.0, z, 1.0) + Vec4::new(0.0, 2.5, 0.0, 0.0);
        let (a, b) = stand(&clip_of, &inverse, half, clipped, Lift::Clip);
        assert!((a - s).abs() < 1e-4 && (b - t).abs() < 1e-4, "{a} {b}");
        let p: HashSet<(i32, i32)> = points([Vec2::new(0.5, 0.25)].into_iter());
        let q: HashSet<(i32, i32)> = points([Vec2::new(0.50001, 0.25)].into_iter());
        assert!(same_points(&p, &q));
    }
}
