//! Procedural shapes: cube, UV sphere, torus, cylinder, cone and plane, each
//! with analytic normals and texture coordinates, ready to draw.
//!
//! Conventions shared by every shape: Y is up; triangles are
//! counter-clockwise seen from outside; uvs are never mirrored seen from
//! outside (u to the right, v up, so dP/du × dP/dv points along the outward
//! normal); seams and poles duplicate vertices rather than share them.
//! Parameters are clamped instead of rejected: lengths are made
//! non-negative and finite ([`MAX_LENGTH`], non-finite becomes 1) and segment
//! counts are kept between each shape's minimum and [`MAX_SEGMENTS`].
//! Pure geometry: no GL, no files.

use std::f32::consts::{PI, TAU};

use glam::{Vec2, Vec3};

use crate::MeshData;

/// Largest segment count any shape accepts; larger requests are clamped.
pub const MAX_SEGMENTS: u32 = 1024;
/// Largest length (radius, height, half-size) any shape accepts; larger
/// ones are clamped so that sums of them stay finite in f32.
pub const MAX_LENGTH: f32 = 1e15;

/// How the six faces of [`cube`] are mapped onto a texture.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CubeUv {
    /// Each face shows the whole texture, u and v over [0, 1].
    Whole,
    /// Each face shows a region of an equirectangular Earth map
    /// (u = (lon + 180) / 360, v = (lat + 90) / 180): the top repeats the
    /// world 3 × 3, the sides and the bottom show one continent each.
    WorldMap,
}

/// Outward normal, u axis and v axis of each cube face; u × v = normal.
const CUBE_FACES: [([i32; 3], Vec3, Vec3); 6] = [
    ([0, 0, 1], Vec3::X, Vec3::Y),
    ([1, 0, 0], Vec3::NEG_Z, Vec3::Y),
    ([0, 0, -1], Vec3::NEG_X, Vec3::Y),
    ([-1, 0, 0], Vec3::Z, Vec3::Y),
    ([0, 1, 0], Vec3::X, Vec3::NEG_Z),
    ([0, -1, 0], Vec3::X, Vec3::Z),
];

/// The `(min, max)` uv rectangle that [`cube`] maps onto the face whose
/// outward normal is `face_normal`.
///
/// A normal that is not one of the six axis directions is snapped to its
/// dominant axis (ties favour X, then Y); the zero vector gets the whole
/// [0, 1] square.
pub fn cube_face_uv_rect(uv: CubeUv, face_normal: [i32; 3]) -> ([f32; 2], [f32; 2]) {
    let Some(axis) = dominant_axis(face_normal) else {
        return ([0.0, 0.0], [1.0, 1.0]);
    };
    match uv {
        CubeUv::Whole => ([0.0, 0.0], [1.0, 1.0]),
        CubeUv::WorldMap => match axis {
            // The top tiles the whole world three times each way.
            [0, 1, 0] => ([0.0, 0.0], [3.0, 3.0]),
            // South America.
            [0, 0, -1] => ([0.2, 0.2], [0.45, 0.6]),
            // Africa and the Middle East.
            [1, 0, 0] => ([0.45, 0.3], [0.65, 0.7]),
            // Québec.
            [0, 0, 1] => ([0.275, 0.75], [0.35, 0.85]),
            // Europe.
            [-1, 0, 0] => ([0.45, 0.7], [0.55, 0.825]),
            // Australia, the only one left for the bottom.
            _ => ([0.8, 0.25], [0.95, 0.45]),
        },
    }
}

fn dominant_axis(n: [i32; 3]) -> Option<[i32; 3]> {
    let magnitudes = n.map(|c| c.unsigned_abs());
    let largest = *magnitudes.iter().max()?;
    if largest == 0 {
        return None;
    }
    let axis = magnitudes.iter().position(|&m| m == largest)?;
    let mut snapped = [0; 3];
    snapped[axis] = n[axis].signum();
    Some(snapped)
}

/// An axis-aligned cube of half-size 1 centred at the origin: 24 vertices
/// (4 per face, flat normals exactly ±X, ±Y, ±Z) and 12 triangles.
///
/// Face uv axes, right-handed with the outward normal: +Z u→+X v→+Y;
/// +X u→−Z v→+Y; −Z u→−X v→+Y; −X u→+Z v→+Y; +Y u→+X v→−Z; −Y u→+X v→+Z.
/// The uv range of each face is [`cube_face_uv_rect`].
pub fn cube(uv: CubeUv) -> MeshData {
    let mut b = Builder::default();
    for (normal, u_axis, v_axis) in CUBE_FACES {
        let n = Vec3::new(normal[0] as f32, normal[1] as f32, normal[2] as f32);
        let (min, max) = cube_face_uv_rect(uv, normal);
        let (min, max) = (Vec2::from(min), Vec2::from(max));
        let corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(s, t)| {
            let p = n + u_axis * (2.0 * s - 1.0) + v_axis * (2.0 * t - 1.0);
            b.vertex(p, n, min + (max - min) * Vec2::new(s, t))
        });
        b.quad(corners[0], corners[1], corners[2], corners[3]);
    }
    b.finish()
}

/// A UV sphere of `radius` centred at the origin.
///
/// position = r·(cos lat·sin lon, sin lat, cos lat·cos lon) with lon in
/// [−π, π] over `slices` columns and lat in [−π/2, π/2] over `stacks` rows;
/// u = (lon + π) / 2π, v = (lat + π/2) / π. So Greenwich (u = 0.5) faces
/// +Z and east is towards +X, as an equirectangular map expects. The seam
/// (u = 0 and u = 1) and both poles are rows of duplicated vertices; normals
/// are the analytic position / r. `slices ≥ 3`, `stacks ≥ 2`.
pub fn sphere(radius: f32, slices: u32, stacks: u32) -> MeshData {
    let r = clamp_length(radius);
    let slices = slices.clamp(3, MAX_SEGMENTS);
    let stacks = stacks.clamp(2, MAX_SEGMENTS);
    let ring = unit_ring(slices);
    let mut b = Builder::default();
    let columns = slices + 1;
    for i in 0..=stacks {
        let v = i as f32 / stacks as f32;
        // The poles are set exactly so that their rows collapse to one point.
        let (sin_lat, cos_lat) = match i {
            0 => (-1.0, 0.0),
            _ if i == stacks => (1.0, 0.0),
            _ => (v * PI - PI / 2.0).sin_cos(),
        };
        for j in 0..columns {
            let (sin_lon, cos_lon) = ring[j as usize];
            let n = Vec3::new(cos_lat * sin_lon, sin_lat, cos_lat * cos_lon);
            b.vertex(n * r, n, Vec2::new(j as f32 / slices as f32, v));
        }
    }
    let at = |i: u32, j: u32| i * columns + j;
    for i in 0..stacks {
        for j in 0..slices {
            let (a, bb, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
            // At a pole one triangle of the quad has two corners on the
            // pole: it would have no area, so only the other one is kept.
            if i != 0 {
                b.triangle(a, bb, c);
            }
            if i != stacks - 1 {
                b.triangle(a, c, d);
            }
        }
    }
    b.finish()
}

/// A torus around the Y axis: the tube of radius `minor_radius` follows a
/// circle of radius `major_radius` in the XZ plane.
///
/// u goes once around the major circle (starting and ending at −Z, u = 0.5
/// faces +Z, increasing towards +X there), v once around the tube (starting
/// on the inner equator, going down, out, up: v increases upwards on the
/// outside). Analytic normals; seams duplicated. Segment counts ≥ 3.
pub fn torus(
    major_radius: f32,
    minor_radius: f32,
    major_segments: u32,
    minor_segments: u32,
) -> MeshData {
    let major = clamp_length(major_radius);
    let minor = clamp_length(minor_radius);
    let columns = major_segments.clamp(3, MAX_SEGMENTS);
    let rows = minor_segments.clamp(3, MAX_SEGMENTS);
    let around = unit_ring(columns);
    let tube = unit_ring(rows);
    let mut b = Builder::default();
    for i in 0..=rows {
        let (sin_phi, cos_phi) = tube[i as usize];
        for j in 0..=columns {
            let (sin_theta, cos_theta) = around[j as usize];
            let radial = Vec3::new(sin_theta, 0.0, cos_theta);
            let n = radial * cos_phi + Vec3::Y * sin_phi;
            let p = radial * (major + minor * cos_phi) + Vec3::Y * (minor * sin_phi);
            b.vertex(
                p,
                n,
                Vec2::new(j as f32 / columns as f32, i as f32 / rows as f32),
            );
        }
    }
    b.grid_quads(0, columns, rows);
    b.finish()
}

/// A closed cylinder of axis Y, centred at the origin (y in [−h/2, h/2]).
///
/// The side has u around (from −Z, u = 0.5 facing +Z and increasing towards
/// +X there) and v up, over `slices` × `stacks` quads. The flat caps have
/// their own vertices with normals ±Y and planar uvs: x and z mapped to
/// [0, 1], unmirrored seen from outside (top: u→+X v→−Z; bottom: u→+X
/// v→+Z). `slices ≥ 3`, `stacks ≥ 1`.
pub fn cylinder(radius: f32, height: f32, slices: u32, stacks: u32) -> MeshData {
    let r = clamp_length(radius);
    let half = clamp_length(height) / 2.0;
    let slices = slices.clamp(3, MAX_SEGMENTS);
    let stacks = stacks.clamp(1, MAX_SEGMENTS);
    let ring = unit_ring(slices);
    let mut b = Builder::default();
    for i in 0..=stacks {
        let t = i as f32 / stacks as f32;
        let y = lerp(-half, half, t);
        for j in 0..=slices {
            let (sin, cos) = ring[j as usize];
            b.vertex(
                Vec3::new(r * sin, y, r * cos),
                Vec3::new(sin, 0.0, cos),
                Vec2::new(j as f32 / slices as f32, t),
            );
        }
    }
    b.grid_quads(0, slices, stacks);
    b.cap(&ring[..slices as usize], r, half, true);
    b.cap(&ring[..slices as usize], r, -half, false);
    b.finish()
}

/// A closed cone of axis Y: base of `radius` at y = −h/2, apex at +h/2.
///
/// Side uvs as for [`cylinder`] (v = 1 at the apex); side normals are the
/// analytic slant normal. The apex is one vertex per slice, with the normal
/// and u of the middle of that slice, so no normal there is zero or
/// averaged away. Flat base cap as the cylinder's bottom.
/// `slices ≥ 3`, `stacks ≥ 1`.
pub fn cone(radius: f32, height: f32, slices: u32, stacks: u32) -> MeshData {
    let r = clamp_length(radius);
    let h = clamp_length(height);
    let half = h / 2.0;
    let slices = slices.clamp(3, MAX_SEGMENTS);
    let stacks = stacks.clamp(1, MAX_SEGMENTS);
    let ring = unit_ring(slices);
    // The generator line runs from (r, −h/2) to (0, h/2) in (radius, y):
    // (h, r) is perpendicular to it, pointing out.
    let slant = |sin: f32, cos: f32| {
        Vec3::new(h * sin, r, h * cos)
            .try_normalize()
            .unwrap_or(Vec3::new(sin, 0.0, cos))
    };
    let mut b = Builder::default();
    for i in 0..stacks {
        let t = i as f32 / stacks as f32;
        let y = lerp(-half, half, t);
        let rho = r * (1.0 - t);
        for j in 0..=slices {
            let (sin, cos) = ring[j as usize];
            b.vertex(
                Vec3::new(rho * sin, y, rho * cos),
                slant(sin, cos),
                Vec2::new(j as f32 / slices as f32, t),
            );
        }
    }
    b.grid_quads(0, slices, stacks - 1);
    let top_row = (stacks - 1) * (slices + 1);
    for j in 0..slices {
        let middle = (j as f32 + 0.5) / slices as f32;
        let (sin, cos) = (middle * TAU - PI).sin_cos();
        let apex = b.vertex(
            Vec3::new(0.0, half, 0.0),
            slant(sin, cos),
            Vec2::new(middle, 1.0),
        );
        b.triangle(top_row + j, top_row + j + 1, apex);
    }
    b.cap(&ring[..slices as usize], r, -half, false);
    b.finish()
}

/// A square in the XZ plane at y = 0 facing +Y, from −`half_size` to
/// +`half_size` on both axes, split into `divisions` × `divisions` quads
/// (`divisions ≥ 1`). uv over [0, 1] with u→+X and v→−Z.
pub fn plane(half_size: f32, divisions: u32) -> MeshData {
    let half = clamp_length(half_size);
    let divisions = divisions.clamp(1, MAX_SEGMENTS);
    let mut b = Builder::default();
    for i in 0..=divisions {
        let v = i as f32 / divisions as f32;
        for j in 0..=divisions {
            let u = j as f32 / divisions as f32;
            b.vertex(
                Vec3::new(lerp(-half, half, u), 0.0, lerp(half, -half, v)),
                Vec3::Y,
                Vec2::new(u, v),
            );
        }
    }
    b.grid_quads(0, divisions, divisions);
    b.finish()
}

fn clamp_length(length: f32) -> f32 {
    if length.is_finite() {
        length.abs().min(MAX_LENGTH)
    } else {
        1.0
    }
}

/// Exact at both ends, so rows meant to meet (caps, apex) share positions.
fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a * (1.0 - t) + b * t
}

/// `(sin, cos)` of `segments + 1` angles from −π to π; the last entry is a
/// copy of the first so that seam vertices have bit-identical positions.
fn unit_ring(segments: u32) -> Vec<(f32, f32)> {
    let mut ring: Vec<(f32, f32)> = (0..segments)
        .map(|j| (j as f32 / segments as f32 * TAU - PI).sin_cos())
        .collect();
    if let Some(&first) = ring.first() {
        ring.push(first);
    }
    ring
}

#[derive(Default)]
struct Builder {
    mesh: MeshData,
}

impl Builder {
    fn vertex(&mut self, position: Vec3, normal: Vec3, uv: Vec2) -> u32 {
        let index = self.mesh.positions.len() as u32;
        self.mesh.positions.push(position.to_array());
        self.mesh.normals.push(normal.to_array());
        self.mesh.uvs.push(uv.to_array());
        index
    }

    fn triangle(&mut self, a: u32, b: u32, c: u32) {
        self.mesh.indices.extend_from_slice(&[a, b, c]);
    }

    /// Corners in counter-clockwise uv order: (u0,v0), (u1,v0), (u1,v1), (u0,v1).
    fn quad(&mut self, a: u32, b: u32, c: u32, d: u32) {
        self.triangle(a, b, c);
        self.triangle(a, c, d);
    }

    /// Quads over a row-major grid of `(rows + 1) × (columns + 1)` vertices
    /// starting at `base`, u along a row and v across rows.
    fn grid_quads(&mut self, base: u32, columns: u32, rows: u32) {
        let at = |i: u32, j: u32| base + i * (columns + 1) + j;
        for i in 0..rows {
            for j in 0..columns {
                self.quad(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
            }
        }
    }

    /// A flat disc at height `y` over `ring` (without the seam copy), facing
    /// +Y when `top`, else −Y, with planar uvs unmirrored from outside.
    fn cap(&mut self, ring: &[(f32, f32)], radius: f32, y: f32, top: bool) {
        let (normal, v_sign) = if top {
            (Vec3::Y, -1.0)
        } else {
            (Vec3::NEG_Y, 1.0)
        };
        let centre = self.vertex(Vec3::new(0.0, y, 0.0), normal, Vec2::splat(0.5));
        let first = centre + 1;
        for &(sin, cos) in ring {
            self.vertex(
                Vec3::new(radius * sin, y, radius * cos),
                normal,
                Vec2::new((sin + 1.0) / 2.0, (v_sign * cos + 1.0) / 2.0),
            );
        }
        let count = ring.len() as u32;
        for j in 0..count {
            let (a, b) = (first + j, first + (j + 1) % count);
            // The ring turns counter-clockwise seen from +Y.
            if top {
                self.triangle(centre, a, b);
            } else {
                self.triangle(centre, b, a);
            }
        }
    }

    fn finish(mut self) -> MeshData {
        self.mesh.compute_tangents();
        debug_assert!(
            self.mesh.validate().is_ok(),
            "generated mesh is invalid: {:?}",
            self.mesh.validate()
        );
        self.mesh
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Every shape the module makes, with ordinary parameters.
    fn all_shapes() -> Vec<(&'static str, MeshData)> {
        vec![
            ("cube whole", cube(CubeUv::Whole)),
            ("cube world", cube(CubeUv::WorldMap)),
            ("sphere", sphere(1.5, 24, 12)),
            ("torus", torus(1.0, 0.3, 32, 16)),
            ("cylinder", cylinder(0.7, 2.0, 20, 3)),
            ("cone", cone(0.8, 1.6, 20, 4)),
            ("plane", plane(2.0, 4)),
        ]
    }

    /// Asserts unit normals and tangents, orthogonal, finite: validate()
    /// plus a direct check so a broken validate cannot hide a bad mesh.
    pub(crate) fn assert_sound(name: &str, mesh: &MeshData) {
        mesh.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
        for (i, (n, t)) in mesh.normals.iter().zip(&mesh.tangents).enumerate() {
            let n = Vec3::from(*n);
            let tv = Vec3::new(t[0], t[1], t[2]);
            assert!((n.length() - 1.0).abs() < 1e-5, "{name} normal {i}: {n}");
            assert!((tv.length() - 1.0).abs() < 1e-5, "{name} tangent {i}: {tv}");
            assert!(n.dot(tv).abs() < 1e-5, "{name} tangent {i} not orthogonal");
            assert!(t[3] == 1.0 || t[3] == -1.0, "{name} handedness {i}");
        }
    }

    /// Each edge is used once in each direction: the winding is consistent
    /// (after welding, as `is_closed` does), ignoring collapsed triangles.
    pub(crate) fn assert_consistent_winding(name: &str, mesh: &MeshData) {
        let key = |i: u32| mesh.positions[i as usize].map(|c| (c * 1e4).round() as i64);
        let mut directed = std::collections::HashMap::new();
        for t in mesh.indices.chunks_exact(3) {
            let [a, b, c] = [key(t[0]), key(t[1]), key(t[2])];
            if a == b || b == c || c == a {
                continue;
            }
            for (x, y) in [(a, b), (b, c), (c, a)] {
                *directed.entry((x, y)).or_insert(0) += 1;
            }
        }
        for (&(x, y), &count) in &directed {
            assert_eq!(count, 1, "{name}: edge {x:?}->{y:?} used {count} times");
        }
    }

    /// Every non-degenerate triangle faces the way its vertex normals do,
    /// and (for uv-mapped shapes) its uv orientation is unmirrored:
    /// (dP/du × dP/dv) · n > 0.
    fn assert_facing_and_unmirrored(name: &str, mesh: &MeshData) {
        for t in mesh.indices.chunks_exact(3) {
            let t: [u32; 3] = t.try_into().unwrap();
            let p = t.map(|i| Vec3::from(mesh.positions[i as usize]));
            let uv = t.map(|i| Vec2::from(mesh.uvs[i as usize]));
            let n = t
                .iter()
                .map(|&i| Vec3::from(mesh.normals[i as usize]))
                .sum::<Vec3>();
            let face = (p[1] - p[0]).cross(p[2] - p[0]);
            if face.length() < 1e-9 {
                continue;
            }
            assert!(face.dot(n) > 0.0, "{name}: triangle {t:?} faces inward");
            let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
            let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
            let det = d1.perp_dot(d2);
            if det.abs() < 1e-9 {
                continue;
            }
            let dpdu = (e1 * d2.y - e2 * d1.y) / det;
            let dpdv = (e2 * d1.x - e1 * d2.x) / det;
            assert!(
                dpdu.cross(dpdv).dot(n) > 0.0,
                "{name}: triangle {t:?} has mirrored uvs"
            );
        }
    }

    #[test]
    fn every_shape_is_sound_faces_out_and_is_unmirrored() {
        for (name, mesh) in all_shapes() {
            assert_sound(name, &mesh);
            assert_facing_and_unmirrored(name, &mesh);
            assert_consistent_winding(name, &mesh);
        }
    }

    #[test]
    fn closed_shapes_are_closed_and_the_plane_is_not() {
        for (name, mesh) in all_shapes() {
            assert_eq!(mesh.is_closed(), name != "plane", "{name}");
        }
        assert!(cone(1.0, 1.0, 3, 1).is_closed());
        assert!(sphere(1.0, 3, 2).is_closed());
    }

    #[test]
    fn cube_faces_normals_and_uv_axes() {
        let mesh = cube(CubeUv::Whole);
        assert_eq!(mesh.vertex_count(), 24);
        assert_eq!(mesh.triangle_count(), 12);
        assert_eq!(mesh.bounds(), ([-1.0; 3], [1.0; 3]));
        // The specified (u, v) axes of each face, written out independently
        // of CUBE_FACES.
        let specified = [
            ([0, 0, 1], Vec3::X, Vec3::Y),
            ([1, 0, 0], Vec3::NEG_Z, Vec3::Y),
            ([0, 0, -1], Vec3::NEG_X, Vec3::Y),
            ([-1, 0, 0], Vec3::Z, Vec3::Y),
            ([0, 1, 0], Vec3::X, Vec3::NEG_Z),
            ([0, -1, 0], Vec3::X, Vec3::Z),
        ];
        for (normal, u_axis, v_axis) in specified {
            let n = [normal[0] as f32, normal[1] as f32, normal[2] as f32];
            let face = (0..6).find(|&f| mesh.normals[f * 4] == n).unwrap();
            let vertices = face * 4..face * 4 + 4;
            for i in vertices.clone() {
                assert_eq!(mesh.normals[i], n);
                // The tangent is dP/du, the face's u axis, not mirrored.
                assert_eq!(mesh.tangents[i], [u_axis.x, u_axis.y, u_axis.z, 1.0]);
                assert_eq!(Vec3::from(mesh.positions[i]).dot(Vec3::from(n)), 1.0);
            }
            assert_eq!(u_axis.cross(v_axis), Vec3::from(n), "face {normal:?}");
            // Walking along u and v from the (0,0) corner moves along the
            // face's axes.
            let corner = |uv: [f32; 2]| {
                vertices
                    .clone()
                    .find(|&i| mesh.uvs[i] == uv)
                    .map(|i| Vec3::from(mesh.positions[i]))
                    .unwrap()
            };
            let origin = corner([0.0, 0.0]);
            assert_eq!(corner([1.0, 0.0]) - origin, u_axis * 2.0);
            assert_eq!(corner([0.0, 1.0]) - origin, v_axis * 2.0);
        }
        let normals: std::collections::HashSet<[i32; 3]> =
            mesh.normals.iter().map(|n| n.map(|c| c as i32)).collect();
        assert_eq!(normals.len(), 6);
    }

    #[test]
    fn world_map_cube_shows_the_continents() {
        let mesh = cube(CubeUv::WorldMap);
        let expected = [
            ([0, 1, 0], ([0.0, 0.0], [3.0, 3.0])),
            ([0, 0, -1], ([0.2, 0.2], [0.45, 0.6])),
            ([1, 0, 0], ([0.45, 0.3], [0.65, 0.7])),
            ([0, 0, 1], ([0.275, 0.75], [0.35, 0.85])),
            ([-1, 0, 0], ([0.45, 0.7], [0.55, 0.825])),
            ([0, -1, 0], ([0.8, 0.25], [0.95, 0.45])),
        ];
        for (normal, rect) in expected {
            assert_eq!(cube_face_uv_rect(CubeUv::WorldMap, normal), rect);
            assert_eq!(
                cube_face_uv_rect(CubeUv::Whole, normal),
                ([0.0; 2], [1.0; 2])
            );
            let n = normal.map(|c| c as f32);
            let face_uvs: Vec<[f32; 2]> = (0..24)
                .filter(|&i| mesh.normals[i] == n)
                .map(|i| mesh.uvs[i])
                .collect();
            assert_eq!(face_uvs.len(), 4);
            for uv in face_uvs {
                assert!(
                    uv[0] == rect.0[0] || uv[0] == rect.1[0],
                    "{normal:?} {uv:?}"
                );
                assert!(
                    uv[1] == rect.0[1] || uv[1] == rect.1[1],
                    "{normal:?} {uv:?}"
                );
            }
        }
        // Snapping and the zero vector.
        assert_eq!(
            cube_face_uv_rect(CubeUv::WorldMap, [5, -2, 1]),
            cube_face_uv_rect(CubeUv::WorldMap, [1, 0, 0])
        );
        assert_eq!(
            cube_face_uv_rect(CubeUv::WorldMap, [0, 0, 0]),
            ([0.0; 2], [1.0; 2])
        );
    }

    #[test]
    fn sphere_normals_are_positions_over_radius_and_uv_matches_the_map() {
        let r = 2.5;
        let mesh = sphere(r, 16, 8);
        assert_eq!(mesh.vertex_count(), 17 * 9);
        assert_eq!(mesh.triangle_count(), 16 * (2 * 8 - 2));
        for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
            let expected = Vec3::from(*p) / r;
            assert!((Vec3::from(*n) - expected).length() < 1e-6);
        }
        for (p, uv) in mesh.positions.iter().zip(&mesh.uvs) {
            let p = Vec3::from(*p) / r;
            let lat = p.y.clamp(-1.0, 1.0).asin();
            assert!((uv[1] - (lat + PI / 2.0) / PI).abs() < 1e-5);
            if p.x.hypot(p.z) > 1e-3 && uv[0] > 0.0 && uv[0] < 1.0 {
                let lon = p.x.atan2(p.z);
                assert!((uv[0] - (lon + PI) / TAU).abs() < 1e-5, "{p} {uv:?}");
            }
        }
        // Greenwich on the equator faces +Z; a quarter turn east is +X.
        let find = |uv: [f32; 2]| {
            let i = mesh.uvs.iter().position(|&x| x == uv).unwrap();
            Vec3::from(mesh.positions[i])
        };
        assert!((find([0.5, 0.5]) - Vec3::new(0.0, 0.0, r)).length() < 1e-5);
        assert!((find([0.75, 0.5]) - Vec3::new(r, 0.0, 0.0)).length() < 1e-5);
        assert!((find([0.5, 1.0]) - Vec3::new(0.0, r, 0.0)).length() < 1e-6);
        // The seam columns coincide exactly.
        assert_eq!(find([0.0, 0.25]), find([1.0, 0.25]));
    }

    #[test]
    fn torus_geometry() {
        let (major, minor) = (2.0, 0.5);
        let mesh = torus(major, minor, 24, 12);
        assert_eq!(mesh.vertex_count(), 25 * 13);
        assert_eq!(mesh.triangle_count(), 24 * 12 * 2);
        for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
            let p = Vec3::from(*p);
            let centre = Vec3::new(p.x, 0.0, p.z).normalize() * major;
            let expected = (p - centre) / minor;
            assert!((Vec3::from(*n) - expected).length() < 1e-5);
        }
        let (min, max) = mesh.bounds();
        assert!((max[0] - 2.5).abs() < 1e-5 && (min[1] + 0.5).abs() < 1e-5);
    }

    #[test]
    fn cylinder_and_cone_geometry() {
        let mesh = cylinder(1.0, 3.0, 8, 2);
        assert_eq!(mesh.bounds(), ([-1.0, -1.5, -1.0], [1.0, 1.5, 1.0]));
        let caps: Vec<usize> = (0..mesh.vertex_count())
            .filter(|&i| mesh.normals[i][1] != 0.0)
            .collect();
        assert_eq!(caps.len(), 2 * 9);
        for i in caps {
            let [x, y, z] = mesh.positions[i];
            assert_eq!(mesh.normals[i], [0.0, y.signum(), 0.0]);
            let uv = mesh.uvs[i];
            assert!((uv[0] - (x + 1.0) / 2.0).abs() < 1e-6);
            let v = if y > 0.0 {
                (1.0 - z) / 2.0
            } else {
                (z + 1.0) / 2.0
            };
            assert!((uv[1] - v).abs() < 1e-6);
        }

        let (r, h) = (1.0, 2.0);
        let mesh = cone(r, h, 12, 3);
        let slant = Vec2::new(h, r).normalize();
        let apexes: Vec<usize> = (0..mesh.vertex_count())
            .filter(|&i| mesh.positions[i] == [0.0, 1.0, 0.0])
            .collect();
        assert_eq!(apexes.len(), 12);
        for i in 0..mesh.vertex_count() {
            let n = Vec3::from(mesh.normals[i]);
            if n.y != -1.0 {
                // Not on the base: the slant normal.
                assert!((n.y - slant.y).abs() < 1e-6, "{i} {n}");
                let radial = Vec2::new(n.x, n.z).length();
                assert!((radial - slant.x).abs() < 1e-6, "{i} {n}");
            }
        }
        // Each apex normal points at the middle of its slice.
        let apex_u: Vec<f32> = apexes.iter().map(|&i| mesh.uvs[i][0]).collect();
        for (k, u) in apex_u.iter().enumerate() {
            assert!((u - (k as f32 + 0.5) / 12.0).abs() < 1e-6);
        }
    }

    #[test]
    fn plane_faces_up_with_v_towards_minus_z() {
        let mesh = plane(3.0, 2);
        assert_eq!(mesh.vertex_count(), 9);
        assert_eq!(mesh.triangle_count(), 8);
        assert_eq!(mesh.bounds(), ([-3.0, 0.0, -3.0], [3.0, 0.0, 3.0]));
        for ((p, uv), n) in mesh.positions.iter().zip(&mesh.uvs).zip(&mesh.normals) {
            assert_eq!(*n, [0.0, 1.0, 0.0]);
            assert!((uv[0] - (p[0] + 3.0) / 6.0).abs() < 1e-6);
            assert!((uv[1] - (3.0 - p[2]) / 6.0).abs() < 1e-6);
        }
        for t in &mesh.tangents {
            assert_eq!(*t, [1.0, 0.0, 0.0, 1.0]);
        }
    }

    #[test]
    fn silly_parameters_are_clamped_without_nan() {
        let cases = [
            ("sphere 0", sphere(1.0, 0, 0)),
            ("sphere r=0", sphere(0.0, 8, 4)),
            ("sphere nan", sphere(f32::NAN, 8, 4)),
            ("sphere -2", sphere(-2.0, 8, 4)),
            ("sphere huge", sphere(f32::MAX, 3, 2)),
            ("torus 0", torus(0.0, 0.0, 0, 0)),
            ("torus spindle", torus(0.2, 1.0, 5, 5)),
            ("torus inf", torus(f32::INFINITY, f32::NEG_INFINITY, 3, 3)),
            ("cylinder 0", cylinder(0.0, 0.0, 0, 0)),
            ("cylinder flat", cylinder(1.0, 0.0, 4, 1)),
            ("cone 0", cone(0.0, 0.0, 0, 0)),
            ("cone needle", cone(0.0, 1.0, 3, 1)),
            ("cone disc", cone(1.0, 0.0, 3, 1)),
            ("plane 0", plane(0.0, 0)),
            ("plane nan", plane(f32::NAN, 1)),
        ];
        for (name, mesh) in &cases {
            assert_sound(name, mesh);
            assert!(mesh.triangle_count() > 0, "{name}");
        }
        assert_eq!(cases[0].1.vertex_count(), 4 * 3);
        assert_eq!(cases[0].1.triangle_count(), 3 * 2);
        assert_eq!(cases[13].1.vertex_count(), 4);
        assert!(sphere(1.0, 0, 0).is_closed());
        let (min, max) = cases[2].1.bounds();
        assert_eq!((min[1], max[1]), (-1.0, 1.0), "NaN radius becomes 1");
        let (min, _) = cases[3].1.bounds();
        assert_eq!(min[1], -2.0, "negative radius is its absolute value");
    }

    #[test]
    fn segment_counts_are_capped() {
        let mesh = plane(1.0, u32::MAX);
        let side = (MAX_SEGMENTS + 1) as usize;
        assert_eq!(mesh.vertex_count(), side * side);
        assert_eq!(sphere(1.0, u32::MAX, 2).vertex_count(), side * 3);
    }
}
