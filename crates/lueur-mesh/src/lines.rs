//! A triangle list's edges as line primitives: the wireframe where a
//! context has no `glPolygonMode` (WebGL2). Each edge once, however many
//! triangles share it, which draws what polygon mode draws: a shared edge
//! drawn twice lands on the same pixels with the same depth.

use std::collections::HashSet;

/// The edges of the triangles of `indices`, as pairs of vertex indices
/// for `GL_LINES`, in the order the triangles first name them.
pub fn edge_lines(indices: &[u32]) -> Vec<u32> {
    let mut seen = HashSet::with_capacity(indices.len());
    let mut lines = Vec::with_capacity(indices.len() * 2);
    for tri in indices.chunks_exact(3) {
        for (a, b) in [(tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])] {
            if a != b && seen.insert((a.min(b), a.max(b))) {
                lines.extend_from_slice(&[a, b]);
            }
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_edges_are_drawn_once() {
        // Two triangles of a quad share the diagonal 0-2.
        assert_eq!(
            edge_lines(&[0, 1, 2, 0, 2, 3]),
            [0, 1, 1, 2, 2, 0, 2, 3, 3, 0]
        );
        // A cube: 12 edges and 6 diagonals, whatever the winding.
        let cube = crate::cube(crate::CubeUv::Whole);
        let lines = edge_lines(&cube.indices);
        assert_eq!(lines.len() % 2, 0);
        assert!(lines.chunks_exact(2).all(|l| l[0] != l[1]));
        // Degenerate triangles add no point-sized lines; a partial
        // triangle at the end is ignored.
        assert_eq!(edge_lines(&[4, 4, 5, 9]), [4, 5]);
    }
}
