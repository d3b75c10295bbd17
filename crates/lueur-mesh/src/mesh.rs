//! The triangle mesh shared by every generator and loader, with the checks
//! the renderer relies on (`validate`) and the attributes derived from the
//! geometry: smooth normals, per-vertex tangents, bounds and closedness.
//!
//! Plain data only: it must not depend on GL, files or the other modules of
//! this crate. Derived attributes are computed in f64 and every division or
//! normalisation is guarded, so no input makes them NaN.

use std::collections::HashMap;

use glam::{DVec2, DVec3};

use crate::MeshError;

/// Largest accepted deviation from 1 of the length of a normal or tangent.
pub const UNIT_TOLERANCE: f32 = 1e-3;
/// Largest accepted |dot(normal, tangent)|.
pub const ORTHOGONALITY_TOLERANCE: f32 = 1e-3;
/// Positions closer than this (in every axis) are one point for [`MeshData::is_closed`].
pub const WELD_TOLERANCE: f32 = 1e-5;

/// Two uv edges whose cross product is below this fraction of the product of
/// their (L1) lengths are taken as parallel: the triangle has no usable uv
/// orientation and contributes no tangent.
const UV_PARALLEL_RATIO: f64 = 1e-9;
/// A tangent that loses all but this fraction of its length when made
/// orthogonal to the normal was parallel to it, and its direction is noise.
const TANGENT_PARALLEL_RATIO: f64 = 1e-6;

/// An indexed triangle list with one normal, uv and tangent per position.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MeshData {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit vertex normals.
    pub normals: Vec<[f32; 3]>,
    /// Texture coordinates, v up (v = 0 is the bottom row of a texture).
    pub uvs: Vec<[f32; 2]>,
    /// xyz: unit tangent (direction of increasing u) orthogonal to the
    /// normal; w = ±1, so that the bitangent is `w · cross(normal, tangent)`.
    pub tangents: Vec<[f32; 4]>,
    /// Triangle list, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

impl MeshData {
    /// Number of vertices (positions).
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of whole triangles in the index list.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Checks everything the renderer assumes: equal attribute lengths,
    /// whole triangles with indices in range, finite values, unit normals and
    /// tangents, tangents orthogonal to the normals and handedness ±1.
    pub fn validate(&self) -> Result<(), MeshError> {
        let expected = self.positions.len();
        for (attribute, len) in [
            ("normals", self.normals.len()),
            ("uvs", self.uvs.len()),
            ("tangents", self.tangents.len()),
        ] {
            if len != expected {
                return Err(MeshError::LengthMismatch {
                    attribute,
                    len,
                    expected,
                });
            }
        }
        if self.indices.len() % 3 != 0 {
            return Err(MeshError::IndexCount {
                count: self.indices.len(),
            });
        }
        if let Some((at, &index)) = self
            .indices
            .iter()
            .enumerate()
            .find(|&(_, &index)| index as usize >= expected)
        {
            return Err(MeshError::IndexOutOfRange {
                at,
                index,
                vertex_count: expected,
            });
        }
        check_finite("positions", self.positions.iter().map(|p| p.as_slice()))?;
        check_finite("normals", self.normals.iter().map(|n| n.as_slice()))?;
        check_finite("uvs", self.uvs.iter().map(|uv| uv.as_slice()))?;
        check_finite("tangents", self.tangents.iter().map(|t| t.as_slice()))?;
        for (vertex, (n, t)) in self.normals.iter().zip(&self.tangents).enumerate() {
            let normal = glam::Vec3::from(*n);
            let tangent = glam::Vec3::new(t[0], t[1], t[2]);
            for (attribute, length) in
                [("normals", normal.length()), ("tangents", tangent.length())]
            {
                if (length - 1.0).abs() >= UNIT_TOLERANCE {
                    return Err(MeshError::NotUnit {
                        attribute,
                        vertex,
                        length,
                    });
                }
            }
            let dot = normal.dot(tangent);
            if dot.abs() >= ORTHOGONALITY_TOLERANCE {
                return Err(MeshError::NotOrthogonal { vertex, dot });
            }
            if t[3] != 1.0 && t[3] != -1.0 {
                return Err(MeshError::Handedness { vertex, w: t[3] });
            }
        }
        Ok(())
    }

    /// Replaces the normals by smooth, area-weighted ones: each vertex gets
    /// the normalised sum of the (unnormalised) face normals of the triangles
    /// that use it. Triangles with an out-of-range index or non-finite
    /// positions are skipped; a vertex left with a zero sum (unused, only in
    /// zero-area triangles, or between faces that cancel) gets +Y.
    pub fn compute_normals(&mut self) {
        let mut sums = vec![DVec3::ZERO; self.positions.len()];
        for triangle in self.indices.chunks_exact(3) {
            let Some(corners) = triangle_corners(&self.positions, triangle) else {
                continue;
            };
            let [a, b, c] = corners.map(|i| dvec3(self.positions[i]));
            // The cross product's length is twice the area: summing it
            // unnormalised is what weights each face by its area.
            let face = (b - a).cross(c - a);
            if !face.is_finite() {
                continue;
            }
            for i in corners {
                sums[i] += face;
            }
        }
        self.normals = sums
            .into_iter()
            .map(|sum| to_f32(sum.try_normalize().unwrap_or(DVec3::Y)))
            .collect();
    }

    /// Replaces the tangents by per-vertex ones derived from positions and
    /// uvs: each triangle's dP/du and dP/dv are summed per vertex, the
    /// dP/du sum is made orthogonal to the normal (Gram–Schmidt) and `w` is
    /// the sign that makes `w · cross(normal, tangent)` follow dP/dv.
    ///
    /// Where no direction can be derived (uvs of zero area, a tangent
    /// parallel to the normal, missing uvs) the tangent is some unit vector
    /// perpendicular to the normal with `w = +1`. A missing or zero normal is
    /// taken as +Y for this purpose; normals are never modified here.
    pub fn compute_tangents(&mut self) {
        let count = self.positions.len();
        let mut du_sums = vec![DVec3::ZERO; count];
        let mut dv_sums = vec![DVec3::ZERO; count];
        for triangle in self.indices.chunks_exact(3) {
            let Some(corners) = triangle_corners(&self.positions, triangle) else {
                continue;
            };
            let [p0, p1, p2] = corners.map(|i| dvec3(self.positions[i]));
            let [t0, t1, t2] =
                corners.map(|i| self.uvs.get(i).map_or(DVec2::ZERO, |uv| dvec2(*uv)));
            let (e1, e2) = (p1 - p0, p2 - p0);
            let (d1, d2) = (t1 - t0, t2 - t0);
            let det = d1.perp_dot(d2);
            let scale = (d1.x.abs() + d1.y.abs()) * (d2.x.abs() + d2.y.abs());
            let usable = det.is_finite() && det.abs() > UV_PARALLEL_RATIO * scale;
            if !usable {
                continue;
            }
            let du = (e1 * d2.y - e2 * d1.y) / det;
            let dv = (e2 * d1.x - e1 * d2.x) / det;
            if !(du.is_finite() && dv.is_finite()) {
                continue;
            }
            for i in corners {
                du_sums[i] += du;
                dv_sums[i] += dv;
            }
        }
        self.tangents = (0..count)
            .map(|i| {
                let normal = self
                    .normals
                    .get(i)
                    .and_then(|n| dvec3(*n).try_normalize())
                    .unwrap_or(DVec3::Y);
                tangent_frame(normal, du_sums[i], dv_sums[i])
            })
            .collect();
    }

    /// Axis-aligned bounding box `(min, max)` of the finite positions;
    /// `([0; 3], [0; 3])` when there are none.
    pub fn bounds(&self) -> ([f32; 3], [f32; 3]) {
        let mut finite = self
            .positions
            .iter()
            .filter(|p| p.iter().all(|c| c.is_finite()))
            .map(|p| glam::Vec3::from(*p));
        let Some(first) = finite.next() else {
            return ([0.0; 3], [0.0; 3]);
        };
        let (min, max) = finite.fold((first, first), |(min, max), p| (min.min(p), max.max(p)));
        (min.into(), max.into())
    }

    /// True when the surface has no boundary: after welding positions closer
    /// than [`WELD_TOLERANCE`], every edge is shared by exactly two
    /// triangles. Triangles that collapse to a segment or a point after
    /// welding (a sphere's pole fan, a cone's apex) enclose nothing and are
    /// ignored. An empty mesh, or one with invalid indices or non-finite
    /// positions, is not closed.
    pub fn is_closed(&self) -> bool {
        if self.indices.is_empty() || self.indices.len() % 3 != 0 {
            return false;
        }
        let Some(weld) = weld_positions(&self.positions, WELD_TOLERANCE) else {
            return false;
        };
        let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
        let mut any_triangle = false;
        for triangle in self.indices.chunks_exact(3) {
            let Some(corners) = triangle_corners(&self.positions, triangle) else {
                return false;
            };
            let [a, b, c] = corners.map(|i| weld[i]);
            if a == b || b == c || c == a {
                continue;
            }
            any_triangle = true;
            for (x, y) in [(a, b), (b, c), (c, a)] {
                *edges.entry((x.min(y), x.max(y))).or_insert(0) += 1;
            }
        }
        any_triangle && edges.values().all(|&uses| uses == 2)
    }
}

/// The three vertex indices of a triangle when all are in range.
fn triangle_corners(positions: &[[f32; 3]], triangle: &[u32]) -> Option<[usize; 3]> {
    let corners = [
        *triangle.first()? as usize,
        *triangle.get(1)? as usize,
        *triangle.get(2)? as usize,
    ];
    corners
        .iter()
        .all(|&i| i < positions.len())
        .then_some(corners)
}

/// Tangent and handedness of one vertex from its summed dP/du and dP/dv.
fn tangent_frame(normal: DVec3, du: DVec3, dv: DVec3) -> [f32; 4] {
    let projected = du - normal * normal.dot(du);
    let length = projected.length();
    if length.is_finite() && length > TANGENT_PARALLEL_RATIO * du.length() && length > 0.0 {
        let tangent = projected / length;
        let w = if normal.cross(tangent).dot(dv) < 0.0 {
            -1.0
        } else {
            1.0
        };
        let t = to_f32(tangent);
        [t[0], t[1], t[2], w]
    } else {
        let t = to_f32(any_perpendicular(normal));
        [t[0], t[1], t[2], 1.0]
    }
}

/// A unit vector perpendicular to the unit vector `n`.
pub(crate) fn any_perpendicular(n: DVec3) -> DVec3 {
    // Crossing with the axis least aligned with n keeps the product's length
    // above sqrt(1 - 0.9²) ≈ 0.44, far from zero.
    let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    n.cross(helper).try_normalize().unwrap_or(DVec3::Z)
}

/// For each position, the index of the first earlier position within
/// `tolerance` in every axis (itself when there is none). `None` when a
/// position is not finite.
///
/// Positions are hashed into cells of side `tolerance`, so a match can only
/// be in the same or an adjacent cell: expected linear time.
fn weld_positions(positions: &[[f32; 3]], tolerance: f32) -> Option<Vec<u32>> {
    let tolerance = f64::from(tolerance);
    let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let mut representative = Vec::with_capacity(positions.len());
    for (index, p) in positions.iter().enumerate() {
        let p = dvec3(*p);
        if !p.is_finite() {
            return None;
        }
        // Float-to-int casts saturate, so huge coordinates share edge cells
        // instead of overflowing.
        let cell = (p / tolerance).floor().to_array().map(|c| c as i64);
        let mut found = None;
        'search: for dx in -1..=1_i64 {
            for dy in -1..=1_i64 {
                for dz in -1..=1_i64 {
                    let key = [
                        cell[0].saturating_add(dx),
                        cell[1].saturating_add(dy),
                        cell[2].saturating_add(dz),
                    ];
                    let Some(candidates) = cells.get(&key) else {
                        continue;
                    };
                    if let Some(&r) = candidates.iter().find(|&&r| {
                        (dvec3(positions[r as usize]) - p).abs().max_element() <= tolerance
                    }) {
                        found = Some(r);
                        break 'search;
                    }
                }
            }
        }
        let r = match found {
            Some(r) => r,
            None => {
                let r = u32::try_from(index).ok()?;
                cells.entry(cell).or_default().push(r);
                r
            }
        };
        representative.push(r);
    }
    Some(representative)
}

fn check_finite<'a>(
    attribute: &'static str,
    values: impl Iterator<Item = &'a [f32]>,
) -> Result<(), MeshError> {
    for (vertex, value) in values.enumerate() {
        if !value.iter().all(|c| c.is_finite()) {
            return Err(MeshError::NonFinite { attribute, vertex });
        }
    }
    Ok(())
}

pub(crate) fn dvec3(v: [f32; 3]) -> DVec3 {
    DVec3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))
}

fn dvec2(v: [f32; 2]) -> DVec2 {
    DVec2::new(f64::from(v[0]), f64::from(v[1]))
}

pub(crate) fn to_f32(v: DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit quad in XY facing +Z, uv = xy.
    fn quad() -> MeshData {
        let mut mesh = MeshData {
            positions: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ],
            uvs: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
            indices: vec![0, 1, 2, 0, 2, 3],
            ..MeshData::default()
        };
        mesh.compute_normals();
        mesh.compute_tangents();
        mesh
    }

    /// A tetrahedron, outward winding, no uvs.
    fn tetrahedron() -> MeshData {
        let mut mesh = MeshData {
            positions: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            uvs: vec![[0.0; 2]; 4],
            indices: vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3],
            ..MeshData::default()
        };
        mesh.compute_normals();
        mesh.compute_tangents();
        mesh
    }

    #[test]
    fn quad_normals_and_tangents_follow_uv() {
        let mesh = quad();
        mesh.validate().unwrap();
        for (n, t) in mesh.normals.iter().zip(&mesh.tangents) {
            assert_eq!(*n, [0.0, 0.0, 1.0]);
            assert_eq!(*t, [1.0, 0.0, 0.0, 1.0]);
        }
        assert_eq!(mesh.vertex_count(), 4);
        assert_eq!(mesh.triangle_count(), 2);
    }

    #[test]
    fn mirrored_uv_gives_negative_handedness() {
        let mut mesh = quad();
        for uv in &mut mesh.uvs {
            uv[0] = 1.0 - uv[0];
        }
        mesh.compute_tangents();
        mesh.validate().unwrap();
        for t in &mesh.tangents {
            assert_eq!(*t, [-1.0, 0.0, 0.0, -1.0]);
        }
    }

    #[test]
    fn normals_are_area_weighted() {
        // Vertex 0 is shared by a large triangle facing +Z and a small one
        // facing +X: the sum leans towards +Z by the area ratio (4:1).
        let mut mesh = MeshData {
            positions: vec![
                [0.0, 0.0, 0.0],
                [2.0, 0.0, 0.0],
                [0.0, 2.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            indices: vec![0, 1, 2, 0, 3, 4],
            ..MeshData::default()
        };
        mesh.compute_normals();
        let n = glam::Vec3::from(mesh.normals[0]);
        let expected = glam::Vec3::new(1.0, 0.0, 4.0).normalize();
        assert!((n - expected).length() < 1e-6, "{n}");
    }

    #[test]
    fn degenerate_triangles_never_give_nan() {
        let mut mesh = MeshData {
            positions: vec![[1.0, 1.0, 1.0]; 3],
            uvs: vec![[0.5, 0.5]; 3],
            indices: vec![0, 1, 2, 2, 1, 0],
            ..MeshData::default()
        };
        mesh.compute_normals();
        mesh.compute_tangents();
        mesh.validate().unwrap();
        assert_eq!(mesh.normals[0], [0.0, 1.0, 0.0]);
        // Collinear positions with valid uvs: zero-area in space.
        mesh.positions = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        mesh.uvs = vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
        mesh.compute_normals();
        mesh.compute_tangents();
        mesh.validate().unwrap();
    }

    #[test]
    fn tangent_parallel_to_normal_falls_back() {
        // The uv gradient points along +Z, which is the normal.
        let mut mesh = quad();
        mesh.positions = vec![
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 1.0, 1.0],
            [0.0, 1.0, 0.0],
        ];
        mesh.normals = vec![[0.0, 0.0, 1.0]; 4];
        mesh.compute_tangents();
        mesh.validate().unwrap();
        assert!(mesh.tangents.iter().all(|t| t[3] == 1.0));
    }

    #[test]
    fn tangents_survive_missing_normals_and_uvs() {
        let mut mesh = quad();
        mesh.normals.clear();
        mesh.uvs.clear();
        mesh.compute_tangents();
        assert_eq!(mesh.tangents.len(), 4);
        let t = glam::Vec4::from(mesh.tangents[0]).truncate();
        assert!((t.length() - 1.0).abs() < 1e-6);
        assert!(t.dot(glam::Vec3::Y).abs() < 1e-6);
    }

    #[test]
    fn validate_reports_each_problem() {
        let good = quad();
        let mut m = good.clone();
        m.uvs.pop();
        assert!(matches!(
            m.validate(),
            Err(MeshError::LengthMismatch {
                attribute: "uvs",
                len: 3,
                expected: 4
            })
        ));
        let mut m = good.clone();
        m.indices.push(0);
        assert!(matches!(
            m.validate(),
            Err(MeshError::IndexCount { count: 7 })
        ));
        let mut m = good.clone();
        m.indices[4] = 4;
        assert!(matches!(
            m.validate(),
            Err(MeshError::IndexOutOfRange {
                at: 4,
                index: 4,
                vertex_count: 4
            })
        ));
        let mut m = good.clone();
        m.uvs[2][1] = f32::NAN;
        assert!(matches!(
            m.validate(),
            Err(MeshError::NonFinite {
                attribute: "uvs",
                vertex: 2
            })
        ));
        let mut m = good.clone();
        m.normals[1] = [0.0, 0.0, 1.01];
        assert!(matches!(
            m.validate(),
            Err(MeshError::NotUnit {
                attribute: "normals",
                vertex: 1,
                ..
            })
        ));
        let mut m = good.clone();
        m.tangents[3] = [0.0, 0.6, 0.8, 1.0];
        assert!(matches!(
            m.validate(),
            Err(MeshError::NotOrthogonal { vertex: 3, .. })
        ));
        let mut m = good.clone();
        m.tangents[0][3] = 0.5;
        assert!(matches!(
            m.validate(),
            Err(MeshError::Handedness { vertex: 0, .. })
        ));
        let mut m = good.clone();
        m.uvs[0][0] = f32::INFINITY;
        let message = m.validate().unwrap_err().to_string();
        assert!(message.contains("uvs of vertex 0"), "{message}");
        good.validate().unwrap();
    }

    #[test]
    fn bounds_of_empty_and_quad() {
        assert_eq!(MeshData::default().bounds(), ([0.0; 3], [0.0; 3]));
        assert_eq!(quad().bounds(), ([0.0, 0.0, 0.0], [1.0, 1.0, 0.0]));
    }

    #[test]
    fn closedness() {
        assert!(tetrahedron().is_closed());
        tetrahedron().validate().unwrap();
        assert!(!quad().is_closed());
        assert!(!MeshData::default().is_closed());
        let mut open = tetrahedron();
        open.indices.truncate(9);
        assert!(!open.is_closed());
        let mut doubled = tetrahedron();
        doubled.indices.extend_from_slice(&[0, 2, 1]);
        assert!(!doubled.is_closed());
    }

    #[test]
    fn closedness_welds_split_vertices_across_cell_boundaries() {
        // Each corner of the tetrahedron is duplicated per face, nudged by
        // less than the tolerance but across a hashing cell boundary.
        let base = tetrahedron();
        let mut split = MeshData::default();
        for (k, &i) in base.indices.iter().enumerate() {
            let mut p = base.positions[i as usize];
            let nudge = if k % 2 == 0 { 4e-6 } else { -4e-6 };
            p[0] += nudge;
            split.positions.push(p);
            split.uvs.push([0.0; 2]);
            split.indices.push(k as u32);
        }
        split.compute_normals();
        split.compute_tangents();
        split.validate().unwrap();
        assert!(split.is_closed());
        split.positions[0][1] += 1e-3;
        assert!(!split.is_closed());
    }

    #[test]
    fn closedness_rejects_bad_data() {
        let mut m = tetrahedron();
        m.positions[0][0] = f32::NAN;
        assert!(!m.is_closed());
        let mut m = tetrahedron();
        m.indices[0] = 99;
        assert!(!m.is_closed());
    }
}
