//! Whether a mesh is the closed, outward-facing surface of a solid, and
//! its bounding sphere: what a renderer needs to know that the mesh's back
//! faces can never be seen from outside it, so that it may cull them.
//!
//! A ray from an eye outside a closed surface enters the solid (through a
//! front face) before it can leave it (through a back face), so every back
//! face is hidden by a nearer front face — unless the near plane cuts the
//! surface open, which the renderer checks against the sphere.

use std::collections::HashMap;

use glam::DVec3;

use crate::MeshData;

/// The sphere around a mesh, in its own coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingSphere {
    /// Centre (the centre of the bounding box).
    pub center: [f32; 3],
    /// Radius: the farthest vertex from the centre, rounded up.
    pub radius: f32,
}

/// The bounding sphere of `mesh`'s vertices, or `None` without vertices
/// or where a coordinate is not finite.
pub fn bounding_sphere(mesh: &MeshData) -> Option<BoundingSphere> {
    let first = DVec3::from(mesh.positions.first()?.map(f64::from));
    let (mut lo, mut hi) = (first, first);
    for p in &mesh.positions {
        let p = DVec3::from(p.map(f64::from));
        lo = lo.min(p);
        hi = hi.max(p);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let center = (lo + hi) * 0.5;
    // In f64 the squared distances of f32 coordinates cannot overflow.
    let radius = mesh
        .positions
        .iter()
        .map(|p| DVec3::from(p.map(f64::from)).distance(center))
        .fold(0.0, f64::max);
    // One part in a million outward, so the f32 sphere still holds every
    // vertex after rounding.
    let radius = (radius * (1.0 + 1e-6) + f64::from(f32::MIN_POSITIVE)) as f32;
    radius.is_finite().then_some(BoundingSphere {
        center: center.as_vec3().to_array(),
        radius,
    })
}

/// True when `mesh`'s triangles form closed surfaces wound
/// counter-clockwise seen from outside: once vertices at the same position
/// are taken as one (a cube's per-face vertices, a sphere's seam), every
/// edge of a triangle with an area is met once in each direction, and the
/// signed volume they enclose is positive. An open mesh (a plane, a cube
/// missing a face, a teapot whose lid does not meet its body), one with an
/// edge shared by three triangles, or one wound inwards is not.
pub fn encloses_volume(mesh: &MeshData) -> bool {
    // Positions welded by their exact bits, -0 taken as +0.
    let mut ids: HashMap<[u32; 3], u32> = HashMap::with_capacity(mesh.positions.len());
    let welded: Vec<u32> = mesh
        .positions
        .iter()
        .map(|p| {
            let key = p.map(|c| (c + 0.0).to_bits());
            let next = ids.len() as u32;
            *ids.entry(key).or_insert(next)
        })
        .collect();
    let mut edges: HashMap<(u32, u32), bool> = HashMap::with_capacity(mesh.indices.len());
    let mut volume = 0.0_f64;
    for tri in mesh.indices.chunks_exact(3) {
        let Some(corners) = tri
            .iter()
            .map(|&i| welded.get(i as usize).copied())
            .collect::<Option<Vec<u32>>>()
        else {
            return false;
        };
        let [a, b, c] = [corners[0], corners[1], corners[2]];
        // A triangle with two corners at one place has no area and no
        // edge of the surface (a sphere's pole).
        if a == b || b == c || c == a {
            continue;
        }
        for edge in [(a, b), (b, c), (c, a)] {
            if edges.insert(edge, true).is_some() {
                return false;
            }
        }
        let [p, q, r] = [tri[0], tri[1], tri[2]]
            .map(|i| DVec3::from(mesh.positions[i as usize].map(f64::from)));
        volume += p.dot(q.cross(r));
    }
    !edges.is_empty() && volume > 0.0 && edges.keys().all(|&(a, b)| edges.contains_key(&(b, a)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CubeUv, cube, sphere, torus};

    #[test]
    fn solids_enclose_a_volume() {
        assert!(encloses_volume(&cube(CubeUv::WorldMap)));
        assert!(encloses_volume(&sphere(1.0, 32, 16)));
        assert!(encloses_volume(&sphere(2.0, 3, 2)));
        assert!(encloses_volume(&torus(1.0, 0.3, 24, 12)));
    }

    #[test]
    fn open_inverted_or_tangled_meshes_do_not() {
        let mut open = cube(CubeUv::Whole);
        open.indices.truncate(30); // one face fewer
        assert!(!encloses_volume(&open));

        let mut inverted = cube(CubeUv::Whole);
        for tri in inverted.indices.chunks_exact_mut(3) {
            tri.swap(1, 2);
        }
        assert!(!encloses_volume(&inverted));

        let mut doubled = cube(CubeUv::Whole);
        let again = doubled.indices.clone();
        doubled.indices.extend(again);
        assert!(!encloses_volume(&doubled));

        let mut broken = cube(CubeUv::Whole);
        broken.indices[0] = 1000;
        assert!(!encloses_volume(&broken));

        assert!(!encloses_volume(&MeshData::default()));
        let flat = MeshData {
            positions: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            indices: vec![0, 1, 2],
            ..MeshData::default()
        };
        assert!(!encloses_volume(&flat));
    }

    #[test]
    fn the_bounding_sphere_holds_every_vertex() {
        let mesh = torus(1.0, 0.3, 24, 12);
        let s = bounding_sphere(&mesh).unwrap();
        assert!(s.center.iter().all(|c| c.abs() < 1e-6), "{s:?}");
        assert!((s.radius - 1.3).abs() < 1e-3, "{s:?}");
        for p in &mesh.positions {
            let d = glam::Vec3::from(*p).distance(glam::Vec3::from(s.center));
            assert!(d <= s.radius, "{p:?} {s:?}");
        }
        let far = MeshData {
            positions: vec![[1e30, 0.0, 0.0], [-1e30, 2e30, 0.0]],
            ..MeshData::default()
        };
        let s = bounding_sphere(&far).unwrap();
        assert!(s.radius.is_finite() && s.radius >= 1.4e30, "{s:?}");
        assert_eq!(bounding_sphere(&MeshData::default()), None);
    }
}
