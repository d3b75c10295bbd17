//! Newell's teapot: 32 bicubic Bézier patches read from JSON, evaluated on a
//! grid per patch and turned into a Y-up mesh about 3 units wide.
//!
//! The patch data is embedded at compile time from
//! `assets/models/teapot-bezier-patches.json`; arbitrary patch JSON goes
//! through [`BezierPatches::from_json`], which checks everything and never
//! panics. Pure maths: no GL, no file access at run time.
//!
//! Parameter convention: in each patch, `t` runs along a row of the 4 × 4
//! control net (index `row * 4 + column`) and `s` down the rows. Newell's
//! layout makes ∂P/∂t × ∂P/∂s point out of the teapot. Texture coordinates
//! are per patch, `(u, v) = (1 − t, 1 − s)` over [0, 1] as in GLUT's teapot:
//! this keeps them unmirrored seen from outside and makes v go up the body.

use glam::DVec3;
use serde::Deserialize;

use crate::MeshData;
use crate::MeshError;
use crate::mesh::to_f32;

/// The embedded data set (Z up, 32 patches, 290 control points).
const NEWELL_JSON: &str = include_str!("../../../assets/models/teapot-bezier-patches.json");

/// Subdivision counts outside this range are clamped.
pub const TEAPOT_SUBDIVISIONS: std::ops::RangeInclusive<u32> = 1..=256;
/// Half of the largest extent of the generated teapot.
pub const TEAPOT_HALF_EXTENT: f32 = 1.5;

/// Distances (in patch parameters) tried, in order, when the normal at a
/// grid point is degenerate: the limit normal is approached from inside.
const NUDGES: [f64; 3] = [1e-4, 1e-3, 1e-2];
/// A cross product of the partial derivatives below this fraction of the
/// patch size squared is a collapsed point.
const DEGENERATE_RATIO: f64 = 1e-12;

/// A set of bicubic Bézier patches sharing one array of control points.
#[derive(Debug, Clone, PartialEq)]
pub struct BezierPatches {
    /// Control points, Z up.
    pub control_points: Vec<[f32; 3]>,
    /// Per patch, 16 indices into `control_points`, row-major 4 × 4.
    pub patches: Vec<[u32; 16]>,
}

#[derive(Deserialize)]
struct PatchFile {
    control_points: Vec<[f32; 3]>,
    patches: Vec<[u32; 16]>,
}

impl BezierPatches {
    /// Parses patch JSON: an object with `control_points` (arrays of three
    /// numbers) and `patches` (arrays of 16 zero-based indices); other keys
    /// are ignored. Rejects empty sets, non-finite coordinates (numbers too
    /// large for f32 included) and indices out of range.
    pub fn from_json(text: &str) -> Result<BezierPatches, MeshError> {
        let file: PatchFile =
            serde_json::from_str(text).map_err(|source| MeshError::PatchJson { source })?;
        if file.patches.is_empty() {
            return Err(patch_error("there are no patches".to_owned()));
        }
        if let Some(i) = file
            .control_points
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            return Err(patch_error(format!(
                "control point {i} is not finite (or too large for f32)"
            )));
        }
        let count = file.control_points.len();
        for (patch, indices) in file.patches.iter().enumerate() {
            if let Some(&index) = indices.iter().find(|&&i| i as usize >= count) {
                return Err(patch_error(format!(
                    "patch {patch} uses control point {index}, but there are only {count}"
                )));
            }
        }
        Ok(BezierPatches {
            control_points: file.control_points,
            patches: file.patches,
        })
    }

    /// Newell's teapot as embedded in the binary (Z up).
    pub fn newell() -> BezierPatches {
        BezierPatches::from_json(NEWELL_JSON)
            .expect("the teapot JSON embedded at compile time is valid patch data")
    }
}

fn patch_error(reason: String) -> MeshError {
    MeshError::PatchData { reason }
}

/// Newell's teapot (see [`teapot_from`]).
pub fn teapot(subdivisions: u32) -> MeshData {
    teapot_from(&BezierPatches::newell(), subdivisions)
}

/// Evaluates every patch on a `(n + 1) × (n + 1)` grid (`n` = `subdivisions`
/// clamped to [`TEAPOT_SUBDIVISIONS`]), giving `2 n²` triangles per patch,
/// counter-clockwise seen from outside. Vertices are not welded between
/// patches.
///
/// The data is turned from Z up to Y up by (x, y, z) → (x, z, −y), a
/// rotation, then centred on its bounding box and scaled so that its
/// largest half-extent is [`TEAPOT_HALF_EXTENT`]. Normals are ∂P/∂t × ∂P/∂s
/// (see the module header); where a patch edge collapses to a point (the lid
/// knob, the bottom centre) the normal is taken a little inside the patch,
/// which is the limit normal, so every normal is unit and finite. If the
/// normals point inward on average (data laid out the other way round from
/// Newell's), normals and winding are flipped together.
///
/// Patches with an index out of range or a non-finite control point are
/// skipped; [`BezierPatches::from_json`] never produces them.
pub fn teapot_from(patches: &BezierPatches, subdivisions: u32) -> MeshData {
    let nets: Vec<[DVec3; 16]> = patches
        .patches
        .iter()
        .filter_map(|indices| control_net(&patches.control_points, indices))
        .collect();
    let n = subdivisions.clamp(*TEAPOT_SUBDIVISIONS.start(), *TEAPOT_SUBDIVISIONS.end());
    // Keep the vertex count addressable by u32 however many patches come in.
    let n = n.min(max_subdivisions_for(nets.len()));
    let side = n + 1;

    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    let mut indices = Vec::new();
    for net in &nets {
        let base = positions.len() as u32;
        let size = net_size(net);
        for i in 0..side {
            let s = f64::from(i) / f64::from(n);
            for j in 0..side {
                let t = f64::from(j) / f64::from(n);
                positions.push(evaluate(net, s, t).0);
                normals.push(patch_normal(net, s, t, size));
                uvs.push([1.0 - t as f32, 1.0 - s as f32]);
            }
        }
        let at = |i: u32, j: u32| base + i * side + j;
        for i in 0..n {
            for j in 0..n {
                // (i, j) → (i, j + 1) is +t and (i, j) → (i + 1, j) is +s:
                // counter-clockwise about ∂P/∂t × ∂P/∂s.
                indices.extend_from_slice(&[at(i, j), at(i, j + 1), at(i + 1, j + 1)]);
                indices.extend_from_slice(&[at(i, j), at(i + 1, j + 1), at(i + 1, j)]);
            }
        }
    }

    let z_up_to_y_up = |v: DVec3| DVec3::new(v.x, v.z, -v.y);
    let positions: Vec<DVec3> = positions.into_iter().map(z_up_to_y_up).collect();
    let mut normals: Vec<DVec3> = normals.into_iter().map(z_up_to_y_up).collect();
    let (centre, scale) = fit(&positions);

    let outward: f64 = positions
        .iter()
        .zip(&normals)
        .map(|(p, n)| n.dot(*p - centre))
        .sum();
    if outward < 0.0 {
        for n in &mut normals {
            *n = -*n;
        }
        for triangle in indices.chunks_exact_mut(3) {
            triangle.swap(1, 2);
        }
    }

    let mut mesh = MeshData {
        positions: positions
            .iter()
            .map(|p| to_f32((*p - centre) * scale))
            .collect(),
        normals: normals.into_iter().map(to_f32).collect(),
        uvs,
        tangents: Vec::new(),
        indices,
    };
    mesh.compute_tangents();
    debug_assert!(
        mesh.validate().is_ok(),
        "teapot mesh is invalid: {:?}",
        mesh.validate()
    );
    mesh
}

/// The 16 control points of a patch, or `None` if any is missing or not finite.
fn control_net(points: &[[f32; 3]], indices: &[u32; 16]) -> Option<[DVec3; 16]> {
    let mut net = [DVec3::ZERO; 16];
    for (slot, &i) in net.iter_mut().zip(indices) {
        let p = crate::mesh::dvec3(*points.get(i as usize)?);
        if !p.is_finite() {
            return None;
        }
        *slot = p;
    }
    Some(net)
}

/// Largest `n` for which `patches · (n + 1)²` vertices fit in u32 indices.
fn max_subdivisions_for(patches: usize) -> u32 {
    let per_patch = u32::MAX as f64 / patches.max(1) as f64;
    (per_patch.sqrt() as u32).saturating_sub(1).max(1)
}

/// Diagonal of the bounding box of a control net.
fn net_size(net: &[DVec3; 16]) -> f64 {
    let (min, max) = net
        .iter()
        .fold((net[0], net[0]), |(min, max), p| (min.min(*p), max.max(*p)));
    (max - min).length()
}

fn bernstein(t: f64) -> [f64; 4] {
    let u = 1.0 - t;
    [u * u * u, 3.0 * t * u * u, 3.0 * t * t * u, t * t * t]
}

fn bernstein_derivative(t: f64) -> [f64; 4] {
    let u = 1.0 - t;
    [
        -3.0 * u * u,
        3.0 * u * u - 6.0 * t * u,
        6.0 * t * u - 3.0 * t * t,
        3.0 * t * t,
    ]
}

/// Position, ∂P/∂s and ∂P/∂t of a patch (`s` down the rows, `t` along them).
fn evaluate(net: &[DVec3; 16], s: f64, t: f64) -> (DVec3, DVec3, DVec3) {
    let (bs, dbs) = (bernstein(s), bernstein_derivative(s));
    let (bt, dbt) = (bernstein(t), bernstein_derivative(t));
    let mut p = DVec3::ZERO;
    let mut dp_ds = DVec3::ZERO;
    let mut dp_dt = DVec3::ZERO;
    for row in 0..4 {
        for column in 0..4 {
            let c = net[row * 4 + column];
            p += c * (bs[row] * bt[column]);
            dp_ds += c * (dbs[row] * bt[column]);
            dp_dt += c * (bs[row] * dbt[column]);
        }
    }
    (p, dp_ds, dp_dt)
}

/// Unit ∂P/∂t × ∂P/∂s at (s, t), or the limit normal approached from
/// inside the patch where it is degenerate; the patch's centre normal, then
/// +Z, when the whole patch is flat to a point.
fn patch_normal(net: &[DVec3; 16], s: f64, t: f64, size: f64) -> DVec3 {
    let inward = |x: f64, d: f64| x + (0.5 - x) * 2.0 * d;
    let candidates = std::iter::once((s, t))
        .chain(NUDGES.iter().map(|&d| (inward(s, d), inward(t, d))))
        .chain(std::iter::once((0.5, 0.5)));
    for (s, t) in candidates {
        let (_, dp_ds, dp_dt) = evaluate(net, s, t);
        let n = dp_dt.cross(dp_ds);
        if n.length() > DEGENERATE_RATIO * size * size {
            if let Some(unit) = n.try_normalize() {
                return unit;
            }
        }
    }
    DVec3::Z
}

/// Centre of the bounding box and the scale that brings its largest
/// half-extent to [`TEAPOT_HALF_EXTENT`] (1 when the box is a point).
fn fit(positions: &[DVec3]) -> (DVec3, f64) {
    let Some(&first) = positions.first() else {
        return (DVec3::ZERO, 1.0);
    };
    let (min, max) = positions
        .iter()
        .fold((first, first), |(min, max), p| (min.min(*p), max.max(*p)));
    let half = ((max - min) / 2.0).max_element();
    let scale = f64::from(TEAPOT_HALF_EXTENT) / half;
    let scale = if scale.is_finite() && half > 0.0 {
        scale
    } else {
        1.0
    };
    ((min + max) / 2.0, scale)
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::*;
    use crate::shapes::tests::assert_sound;

    fn one_patch(points: [[f32; 3]; 16]) -> BezierPatches {
        BezierPatches {
            control_points: points.to_vec(),
            patches: vec![std::array::from_fn(|i| i as u32)],
        }
    }

    /// A flat square patch in z = 0; ∂P/∂t = +X, ∂P/∂s = +Y, so it faces +Z.
    fn flat_patch() -> BezierPatches {
        one_patch(std::array::from_fn(|i| {
            let (row, column) = (i / 4, i % 4);
            [column as f32, row as f32, 0.0]
        }))
    }

    #[test]
    fn newell_data_loads_with_its_signs() {
        let set = BezierPatches::newell();
        assert_eq!(set.patches.len(), 32);
        assert_eq!(set.control_points.len(), 290);
        let xs = || set.control_points.iter().map(|p| p[0]);
        let ys = || set.control_points.iter().map(|p| p[1]);
        assert!(xs().any(|x| x < 0.0) && ys().any(|y| y < 0.0));
        // The teapot is symmetric about y = 0.
        for p in &set.control_points {
            let mirror = [p[0], -p[1], p[2]];
            assert!(set.control_points.contains(&mirror), "{p:?} has no mirror");
        }
        // Handle (patches 12–15) at −X, spout (16–19) at +X.
        for (patch, indices) in set.patches.iter().enumerate() {
            let x: Vec<f32> = indices
                .iter()
                .map(|&i| set.control_points[i as usize][0])
                .collect();
            match patch {
                12..=15 => assert!(x.iter().all(|&x| x < 0.0), "handle {patch}"),
                16..=19 => assert!(x.iter().all(|&x| x > 0.0), "spout {patch}"),
                _ => {}
            }
        }
    }

    #[test]
    fn teapot_is_sound_sized_and_counted() {
        let s = 6;
        let mesh = teapot(s);
        assert_sound("teapot", &mesh);
        assert_eq!(mesh.triangle_count(), 32 * 2 * (s * s) as usize);
        assert_eq!(mesh.vertex_count(), 32 * ((s + 1) * (s + 1)) as usize);
        let (min, max) = mesh.bounds();
        let (min, max) = (Vec3::from(min), Vec3::from(max));
        assert!(((min + max) / 2.0).length() < 1e-5, "{min} {max}");
        let half = (max - min) / 2.0;
        assert!((half.max_element() - 1.5).abs() < 1e-5, "{half}");
        // Handle to spout tip, along X, is the largest extent.
        assert_eq!(half.max_element(), half.x);
        assert!(half.y < half.x && half.z < half.x);
    }

    #[test]
    fn knob_top_and_bottom_centre_normals_are_vertical() {
        let mesh = teapot(8);
        let (min, max) = mesh.bounds();
        let at_height = |y: f32| -> Vec<usize> {
            (0..mesh.vertex_count())
                .filter(|&i| mesh.positions[i][1] == y)
                .collect()
        };
        let knob = at_height(max[1]);
        let base = at_height(min[1]);
        // Each of the 4 lid-top and 4 bottom patches collapses a whole edge
        // (9 grid vertices) onto the axis.
        assert_eq!(knob.len(), 4 * 9);
        assert_eq!(base.len(), 4 * 9);
        // All on the vertical axis, which the knob and the base share.
        let axis = |i: usize| [mesh.positions[i][0], mesh.positions[i][2]];
        assert!(knob.iter().chain(&base).all(|&i| axis(i) == axis(knob[0])));
        for i in knob {
            assert!(
                mesh.normals[i][1] > 0.9999,
                "knob normal {:?}",
                mesh.normals[i]
            );
        }
        for i in base {
            assert!(
                mesh.normals[i][1] < -0.9999,
                "base normal {:?}",
                mesh.normals[i]
            );
        }
    }

    #[test]
    fn teapot_faces_outward() {
        let mesh = teapot(8);
        let mean = mesh
            .positions
            .iter()
            .zip(&mesh.normals)
            .map(|(p, n)| Vec3::from(*p).dot(Vec3::from(*n)))
            .sum::<f32>()
            / mesh.vertex_count() as f32;
        // About 0.47 for Newell's data (−0.47 if it faced inward).
        assert!(mean > 0.4, "mean outward dot {mean}");
        // The body (patches 4–11) faces away from the vertical axis
        // everywhere; the axis passes through the knob's top (the first
        // vertex of lid patch 20), which is off centre because the spout
        // sticks out further than the handle.
        let per_patch = 81;
        let knob = Vec3::from(mesh.positions[20 * per_patch]);
        for patch in 4..12 {
            for i in patch * per_patch..(patch + 1) * per_patch {
                let p = Vec3::from(mesh.positions[i]) - knob;
                let n = Vec3::from(mesh.normals[i]);
                assert!(
                    n.dot(Vec3::new(p.x, 0.0, p.z)) > 0.0,
                    "patch {patch} vertex {i}"
                );
            }
        }
        // Triangles wind the way their normals point.
        let mut agreeing = 0;
        let mut total = 0;
        for t in mesh.indices.chunks_exact(3) {
            let t: [u32; 3] = t.try_into().unwrap();
            let p = t.map(|i| Vec3::from(mesh.positions[i as usize]));
            let face = (p[1] - p[0]).cross(p[2] - p[0]);
            if face.length() < 1e-7 {
                continue;
            }
            let n: Vec3 = t
                .iter()
                .map(|&i| Vec3::from(mesh.normals[i as usize]))
                .sum();
            total += 1;
            if face.dot(n) > 0.0 {
                agreeing += 1;
            }
        }
        assert_eq!(agreeing, total);
    }

    #[test]
    fn teapot_uvs_are_per_patch_and_unmirrored() {
        let mesh = teapot(4);
        assert!(
            mesh.uvs
                .iter()
                .all(|uv| (0.0..=1.0).contains(&uv[0]) && (0.0..=1.0).contains(&uv[1]))
        );
        // Unmirrored means the tangent frame is right-handed everywhere
        // the uvs define one.
        let body = 4 * 25..12 * 25;
        assert!(mesh.tangents[body].iter().all(|t| t[3] == 1.0));
    }

    #[test]
    fn subdivisions_are_clamped() {
        assert_eq!(teapot(0).triangle_count(), 32 * 2);
        let big = teapot_from(&flat_patch(), u32::MAX);
        assert_eq!(big.vertex_count(), 257 * 257);
    }

    #[test]
    fn flat_patch_faces_plus_z_then_plus_y() {
        let mesh = teapot_from(&flat_patch(), 3);
        assert_sound("flat", &mesh);
        // Z up (0, 0, 1) becomes Y up.
        assert!(mesh.normals.iter().all(|n| *n == [0.0, 1.0, 0.0]));
        assert_eq!(mesh.bounds(), ([-1.5, 0.0, -1.5], [1.5, 0.0, 1.5]));
    }

    #[test]
    fn inward_data_is_turned_outward() {
        // A dome facing -Z (inward for a cap above its centre) in the
        // patch's own orientation: the mesh flips it.
        let mut set = flat_patch();
        for (i, p) in set.control_points.iter_mut().enumerate() {
            let (row, column) = ((i / 4) as f32 - 1.5, (i % 4) as f32 - 1.5);
            p[2] = 2.0 - 0.3 * (row * row + column * column);
        }
        set.control_points.iter_mut().for_each(|p| p[1] = -p[1]);
        let mesh = teapot_from(&set, 4);
        assert_sound("dome", &mesh);
        let centre_vertex = 2 * 5 + 2;
        assert!(
            mesh.normals[centre_vertex][1] > 0.99,
            "{:?}",
            mesh.normals[centre_vertex]
        );
    }

    #[test]
    fn fully_collapsed_patch_still_has_unit_normals() {
        let mesh = teapot_from(&one_patch([[1.0, 2.0, 3.0]; 16]), 2);
        assert_sound("point", &mesh);
        let line = one_patch(std::array::from_fn(|i| [(i % 4) as f32, 0.0, 0.0]));
        assert_sound("line", &teapot_from(&line, 2));
    }

    #[test]
    fn bad_patches_are_skipped_not_panicked_on() {
        let mut set = flat_patch();
        set.patches.push([999; 16]);
        set.control_points[0][0] = f32::NAN;
        let mesh = teapot_from(&set, 2);
        assert_eq!(mesh.triangle_count(), 0);
        mesh.validate().unwrap();
    }

    #[test]
    fn from_json_accepts_a_minimal_set() {
        let points: Vec<String> = (0..16).map(|i| format!("[{i}, 0, 1.5e0]")).collect();
        let indices: Vec<String> = (0..16).map(|i| i.to_string()).collect();
        let text = format!(
            r#"{{"extra": true, "control_points": [{}], "patches": [[{}]]}}"#,
            points.join(","),
            indices.join(",")
        );
        let set = BezierPatches::from_json(&text).unwrap();
        assert_eq!(set.patches, vec![std::array::from_fn(|i| i as u32)]);
        assert_eq!(set.control_points[3], [3.0, 0.0, 1.5]);
    }

    #[test]
    fn from_json_rejects_bad_input() {
        let sixteen = (0..16).map(|i| i.to_string()).collect::<Vec<_>>().join(",");
        let point = "[0,0,0]";
        let cases = [
            ("", "not valid patch JSON"),
            ("{", "not valid patch JSON"),
            ("[]", "not valid patch JSON"),
            ("\u{0}\u{ff}", "not valid patch JSON"),
            (r#"{"patches": []}"#, "not valid patch JSON"),
            (r#"{"control_points": [], "patches": []}"#, "no patches"),
            (
                r#"{"control_points": [[0,0]], "patches": [[0]]}"#,
                "not valid patch JSON",
            ),
            (
                r#"{"control_points": [[0,0,0]], "patches": [[0,1]]}"#,
                "not valid patch JSON",
            ),
        ];
        for (text, expected) in cases {
            let message = BezierPatches::from_json(text).unwrap_err().to_string();
            assert!(message.contains(expected), "{text:?}: {message}");
        }
        let out_of_range = format!(r#"{{"control_points": [{point}], "patches": [[{sixteen}]]}}"#);
        let message = BezierPatches::from_json(&out_of_range)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("patch 0 uses control point 1, but there are only 1"),
            "{message}"
        );
        let negative = format!(
            r#"{{"control_points": [{point}], "patches": [[-1,{}]]}}"#,
            vec!["0"; 15].join(",")
        );
        assert!(BezierPatches::from_json(&negative).is_err());
        let huge =
            r#"{"control_points": [[1e300,0,0]], "patches": [[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0]]}"#;
        let message = BezierPatches::from_json(huge).unwrap_err().to_string();
        assert!(
            message.contains("control point 0 is not finite"),
            "{message}"
        );
        let deep = "[".repeat(100_000);
        assert!(BezierPatches::from_json(&deep).is_err());
    }
}
