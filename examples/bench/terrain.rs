//! The terrain's ground truth is the heightmap itself: the surface
//! `y = scale · h(s, t)` with `h` the bilinear interpolation of the
//! heightmap's texels, clamped to the edge as the renderer samples it. The tessellated surface is the captured triangles
//! (transform feedback), linear between their vertices. The error is the
//! vertical distance between the two, sampled on a regular grid in (s, t)
//! finer than the heightmap, in world units, and that distance projected
//! to pixels at each sample's distance from the eye.

use glam::{Vec2, Vec3};
use lueur_gl::TerrainVertex;
use lueur_mesh::TextureData;

use lueur::picture::ErrorStats;

/// Where the terrain lies and how it is seen.
#[derive(Clone, Copy, Debug)]
pub struct TerrainView {
    /// Half the side of the square, world units.
    pub half_size: f32,
    /// World height of a heightmap value of 1.
    pub height_scale: f32,
    /// Eye position, world space (the terrain's transform is the identity).
    pub eye: Vec3,
    /// Vertical field of view, degrees.
    pub fovy_deg: f32,
    /// Viewport height, pixels.
    pub viewport_height: u32,
}

/// Height error of a tessellation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeightError {
    /// In world units.
    pub world: ErrorStats,
    /// Grid samples a captured triangle covered.
    pub samples: usize,
    /// 99th percentile of the error projected to pixels.
    pub p99_px: f64,
    /// Grid samples no captured triangle covered (should be 0).
    pub uncovered: usize,
}

/// The heightmap bilinearly interpolated, clamped to the edge.
fn height_at(map: &TextureData, s: f32, t: f32) -> f32 {
    let (hs, ht) = (0.5 / map.width as f32, 0.5 / map.height as f32);
    map.sample_bilinear(s.clamp(hs, 1.0 - hs), t.clamp(ht, 1.0 - ht))[0]
}

/// Compares the captured triangles with the heightmap on a `grid × grid`
/// sample grid.
pub fn height_error(
    vertices: &[TerrainVertex],
    map: &TextureData,
    view: TerrainView,
    grid: usize,
) -> HeightError {
    let mut surface: Vec<Option<f32>> = vec![None; grid * grid];
    let g = grid as f32;
    for tri in vertices.chunks_exact(3) {
        let p = [tri[0], tri[1], tri[2]].map(|v| Vec2::from(v.st) * g - Vec2::splat(0.5));
        let h = [tri[0].height, tri[1].height, tri[2].height];
        let area = (p[1] - p[0]).perp_dot(p[2] - p[0]);
        if area.abs() < 1e-12 {
            continue;
        }
        let lo = p[0].min(p[1]).min(p[2]).floor().max(Vec2::ZERO);
        let hi = p[0].max(p[1]).max(p[2]).ceil().min(Vec2::splat(g - 1.0));
        for j in lo.y as usize..=hi.y as usize {
            for i in lo.x as usize..=hi.x as usize {
                let k = j * grid + i;
                if surface[k].is_some() {
                    continue;
                }
                let q = Vec2::new(i as f32, j as f32);
                let w0 = (p[1] - q).perp_dot(p[2] - q) / area;
                let w1 = (p[2] - q).perp_dot(p[0] - q) / area;
                let w2 = 1.0 - w0 - w1;
                const EDGE: f32 = -1e-5;
                if w0 >= EDGE && w1 >= EDGE && w2 >= EDGE {
                    surface[k] = Some(w0 * h[0] + w1 * h[1] + w2 * h[2]);
                }
            }
        }
    }
    let tan = (view.fovy_deg.to_radians() * 0.5).tan();
    let mut errors = Vec::with_capacity(grid * grid);
    let mut pixels = Vec::with_capacity(grid * grid);
    let mut uncovered = 0;
    for (k, tess) in surface.iter().enumerate() {
        let Some(tess) = tess else {
            uncovered += 1;
            continue;
        };
        let (s, t) = (((k % grid) as f32 + 0.5) / g, ((k / grid) as f32 + 0.5) / g);
        let truth = height_at(map, s, t);
        let e = (tess - truth).abs() * view.height_scale;
        let world = Vec3::new(
            -view.half_size + 2.0 * view.half_size * s,
            truth * view.height_scale,
            view.half_size - 2.0 * view.half_size * t,
        );
        let d = world.distance(view.eye).max(1e-3);
        errors.push(e);
        pixels.push(e * view.viewport_height as f32 / (2.0 * d * tan));
    }
    HeightError {
        samples: errors.len(),
        world: ErrorStats::of(errors),
        p99_px: ErrorStats::of(pixels).p99,
        uncovered,
    }
}
