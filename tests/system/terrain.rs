//! Part 3a: the terrain tessellated from the heightmap. The triangle
//! count follows the quad-domain rules of equal spacing, every vertex the
//! evaluation shader emits sits at 5 × the heightmap on the plane, the
//! levels never leave [1, GL_MAX_TESS_GEN_LEVEL], the distance-driven grid
//! has no cracks, and pictures match stored references and, seen from
//! above, the heightmap itself. The counts, heights, levels and cracks are
//! checked on both meshes: the tessellation shaders' and the grid
//! subdivided on the CPU (F7, and a browser's only one).

use glam::Vec3;
use lueur::picture::{Limits, Picture, STEP};
use lueur_core::settings::{Projection, TerrainMesh};
use lueur_core::{GpuVarsUnif, Terrain};
use lueur_gl::{Offscreen, OffscreenSpec, Target};
use lueur_mesh::TextureData;

use crate::support::*;

fn heightmap() -> TextureData {
    lueur_mesh::load_texture(
        &lueur::assets::default_assets_dir().join(lueur::assets::HEIGHTMAP_FILE),
    )
    .expect("heightmap")
}

/// The heightmap bilinearly sampled with coordinates clamped to the edge,
/// as the terrain's texture is.
fn height_at(h: &TextureData, s: f32, t: f32) -> f32 {
    let (hs, ht) = (0.5 / h.width as f32, 0.5 / h.height as f32);
    h.sample_bilinear(s.clamp(hs, 1.0 - hs), t.clamp(ht, 1.0 - ht))[0]
}

fn terrain_app(ctx: &lueur_gl::Headless) -> lueur::App {
    let mut app = tp_app(ctx);
    app.res.settings.show_terrain = true;
    app.set_viewport(256, 256);
    app.step(0.0);
    app
}

/// Both ways of drawing the terrain.
const MESHES: [TerrainMesh; 2] = [TerrainMesh::Tessellation, TerrainMesh::Grid];

/// Triangles of one quad patch with equal spacing (OpenGL 4.5, 11.2.2.2):
/// all levels 1 is one quad; otherwise an inner level of 1 counts as 2,
/// the inner (i0−2)×(i1−2) quads give two triangles each, and the strip
/// between each outer edge (o segments) and the inner ring's edge
/// (i−2 segments) gives o + i − 2 triangles.
fn quad_triangles(inner: u32, outer: u32) -> u32 {
    if inner == 1 && outer == 1 {
        return 2;
    }
    let i = inner.max(2);
    2 * (i - 2) * (i - 2) + 4 * (outer + i - 2)
}

#[test]
fn triangle_counts_follow_the_equal_spacing_rules() {
    let ctx = context();
    let mut app = terrain_app(&ctx);
    let max = app.renderer.limits().max_tess_gen_level;
    for (mesh, (inner, outer)) in MESHES.into_iter().flat_map(|m| {
        [
            (1, 1),
            (1, 4),
            (4, 1),
            (2, 2),
            (2, 5),
            (3, 7),
            (8, 8),
            (25, 25),
            (60, 60),
            (max, max),
            (7, 3),
        ]
        .map(|levels| (m, levels))
    }) {
        app.res.settings.terrain_mesh = mesh;
        app.res.settings.tess_inner = inner.min(max);
        app.res.settings.tess_outer = outer.min(max);
        app.step(0.0);
        app.extract();
        let (primitives, vertices) = app.renderer.capture_terrain(&app.frame).expect("capture");
        assert_eq!(
            primitives,
            quad_triangles(inner.min(max), outer.min(max)),
            "{mesh:?}: inner {inner}, outer {outer}"
        );
        assert_eq!(vertices.len() as u32, primitives * 3);
    }
}

#[test]
fn every_vertex_is_five_times_the_heightmap_on_the_plane() {
    let ctx = context();
    let mut app = terrain_app(&ctx);
    let h = heightmap();
    for (mesh, level) in MESHES
        .into_iter()
        .flat_map(|m| [1, 8, 25, 64].map(|l| (m, l)))
    {
        app.res.settings.terrain_mesh = mesh;
        app.res.settings.tess_inner = level;
        app.res.settings.tess_outer = level;
        app.step(0.0);
        app.extract();
        let (_, vertices) = app.renderer.capture_terrain(&app.frame).expect("capture");
        let world_from_camera = app.frame.view.inverse();
        let mut worst = 0.0f32;
        for v in &vertices {
            let p = world_from_camera.transform_point3(v.pos_camera);
            let [s, t] = v.st;
            let expected = 5.0 * height_at(&h, s, t);
            worst = worst.max((p.y - expected).abs());
            assert!(
                (p.x - (-10.0 + 20.0 * s)).abs() < 1e-4,
                "x {} at s {s}",
                p.x
            );
            assert!((p.z - (10.0 - 20.0 * t)).abs() < 1e-4, "z {} at t {t}", p.z);
            assert!((v.height * 5.0 - p.y).abs() < 1e-4);
        }
        assert!(
            worst < 1e-4,
            "{mesh:?} level {level}: worst height error {worst}"
        );
    }
}

#[test]
fn levels_stay_between_one_and_the_driver_maximum() {
    let ctx = context();
    let mut app = terrain_app(&ctx);
    let max = app.renderer.limits().max_tess_gen_level;
    assert_eq!(app.res.settings.max_tess_level, max);
    press(&mut app, &"u ".repeat(100));
    assert_eq!(
        (app.res.settings.tess_inner, app.res.settings.tess_outer),
        (max, max)
    );
    press(&mut app, "i o");
    assert_eq!(
        (app.res.settings.tess_inner, app.res.settings.tess_outer),
        (max, max)
    );
    app.extract();
    let vars =
        GpuVarsUnif::from(&app.frame.vars[app.frame.terrain.expect("terrain").slot as usize]);
    assert_eq!(
        (vars.tess_level_inner, vars.tess_level_outer),
        (max as f32, max as f32)
    );
    press(&mut app, &"j ".repeat(100));
    assert_eq!(
        (app.res.settings.tess_inner, app.res.settings.tess_outer),
        (1, 1)
    );
    press(&mut app, "k l");
    assert_eq!(
        (app.res.settings.tess_inner, app.res.settings.tess_outer),
        (1, 1)
    );
    press(&mut app, "i i o");
    assert_eq!(
        (app.res.settings.tess_inner, app.res.settings.tess_outer),
        (3, 2)
    );
    // Even a level set out of range by hand reaches the GPU clamped: a
    // level of 0 would discard the patch.
    app.res.settings.tess_inner = 0;
    app.res.settings.tess_outer = 1000;
    for mesh in MESHES {
        app.res.settings.terrain_mesh = mesh;
        app.extract();
        let (primitives, _) = app.renderer.capture_terrain(&app.frame).expect("capture");
        assert_eq!(primitives, quad_triangles(2, max), "{mesh:?}");
    }
}

#[test]
fn distance_lod_has_no_cracks_between_patches() {
    let ctx = context();
    let mut app = terrain_app(&ctx);
    press(&mut app, "f4");
    let t = *app
        .world
        .get::<&Terrain>(app.scene.terrain.expect("terrain"))
        .unwrap();
    assert!(t.distance_lod && t.patches == lueur_core::systems::LOD_PATCHES);
    app.res.settings.tess_outer = 16;
    for mesh in MESHES {
        app.res.settings.terrain_mesh = mesh;
        app.step(0.0);
        app.extract();
        let (_, vertices) = app.renderer.capture_terrain(&app.frame).expect("capture");
        assert_no_cracks(&vertices, &app, t.patches, mesh);
    }
}

/// Every edge shared by two patches has the same vertices on both sides,
/// and the levels differ from edge to edge.
fn assert_no_cracks(
    vertices: &[lueur_gl::TerrainVertex],
    app: &lueur::App,
    patches: u32,
    mesh: TerrainMesh,
) {
    let n = patches as f32;
    let world_from_camera = app.frame.view.inverse();
    let mut edge_counts = std::collections::BTreeSet::new();
    for k in 1..patches {
        let line = k as f32 / n;
        for axis in 0..2 {
            for row in 0..patches {
                let (lo, hi) = (row as f32 / n, (row + 1) as f32 / n);
                let mut sides: [Vec<(f32, Vec3)>; 2] = [Vec::new(), Vec::new()];
                for tri in vertices.chunks_exact(3) {
                    let c = |v: &lueur_gl::TerrainVertex| v.st[axis];
                    let o = |v: &lueur_gl::TerrainVertex| v.st[1 - axis];
                    let side = if tri.iter().all(|v| c(v) <= line + 1e-6) {
                        0
                    } else if tri.iter().all(|v| c(v) >= line - 1e-6) {
                        1
                    } else {
                        continue;
                    };
                    if !tri.iter().all(|v| o(v) >= lo - 1e-6 && o(v) <= hi + 1e-6) {
                        continue;
                    }
                    for v in tri.iter().filter(|v| (c(v) - line).abs() < 1e-6) {
                        sides[side].push((o(v), world_from_camera.transform_point3(v.pos_camera)));
                    }
                }
                for s in &mut sides {
                    s.sort_by(|a, b| a.0.total_cmp(&b.0));
                    s.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-6);
                }
                assert_eq!(
                    sides[0].len(),
                    sides[1].len(),
                    "{mesh:?} edge {axis}/{k}/{row}: {} vs {} vertices",
                    sides[0].len(),
                    sides[1].len()
                );
                for (a, b) in sides[0].iter().zip(&sides[1]) {
                    assert!(
                        (a.1 - b.1).length() < 1e-4,
                        "{mesh:?} edge {axis}/{k}/{row}: crack between {} and {}",
                        a.1,
                        b.1
                    );
                }
                edge_counts.insert(sides[0].len());
            }
        }
    }
    assert!(
        edge_counts.len() > 2,
        "{mesh:?}: distance LOD should give edges different levels: {edge_counts:?}"
    );
}

#[test]
fn seen_from_above_the_terrain_is_the_heightmap() {
    let ctx = context();
    let mut app = terrain_app(&ctx);
    app.res.settings.show_axes = false;
    app.res.settings.projection = Projection::Orthographic;
    app.res.camera.phi_deg = 89.0;
    app.res.camera.theta_deg = 0.0;
    app.res.camera.ortho_half_height = 10.0;
    app.res.settings.tess_inner = 64;
    app.res.settings.tess_outer = 64;
    app.step(0.0);
    let h = heightmap();
    let px = render_rgba8(&mut app, 256, 256);
    // Pixel → (s, t) on the plane, through the camera's inverse.
    let clip_to_world = (app.frame.projection * app.frame.view).inverse();
    let mut errors = Vec::new();
    for y in (8..248).step_by(3) {
        for x in (8..248).step_by(3) {
            let ndc = glam::Vec4::new(
                (x as f32 + 0.5) / 128.0 - 1.0,
                1.0 - (y as f32 + 0.5) / 128.0,
                0.0,
                1.0,
            );
            let near = clip_to_world * ndc.with_z(-1.0);
            let far = clip_to_world * ndc.with_z(1.0);
            let (a, b) = (near.truncate() / near.w, far.truncate() / far.w);
            // Walk down the ray to the heightfield surface (y = 5·h).
            let mut p = a;
            let steps = 400;
            for i in 0..=steps {
                p = a + (b - a) * (i as f32 / steps as f32);
                let (s, t) = ((p.x + 10.0) / 20.0, (10.0 - p.z) / 20.0);
                if p.y <= 5.0 * height_at(&h, s, t) {
                    break;
                }
            }
            let (s, t) = ((p.x + 10.0) / 20.0, (10.0 - p.z) / 20.0);
            if !(0.0..1.0).contains(&s) || !(0.0..1.0).contains(&t) {
                continue;
            }
            let expected = height_at(&h, s, t);
            let got = px[((y * 256 + x) * 4) as usize] as f32 / 255.0;
            errors.push((got - expected).abs());
        }
    }
    errors.sort_by(f32::total_cmp);
    let p90 = errors[errors.len() * 9 / 10];
    let mean = errors.iter().sum::<f32>() / errors.len() as f32;
    // At level 64 a triangle spans 512/64 = 8 texels: the interpolated
    // height misses the map's finer detail by a few 8-bit steps.
    assert!(errors.len() > 5_000, "{} samples", errors.len());
    assert!(mean < 0.02 && p90 < 0.05, "mean {mean}, p90 {p90}");
}

/// The bounds of the terrain pictures against their references: mean
/// absolute error ≤ 1/255 and 99th percentile ≤ 24/255 (llvmpipe is
/// deterministic, the slack is for another driver's rasterisation of
/// edges).
fn terrain_limits() -> Limits {
    Limits {
        max_mean: f64::from(STEP),
        max_p99: 24.0 * f64::from(STEP),
        ..Limits::default()
    }
}

#[test]
fn terrain_pictures_at_levels_8_25_60_and_wireframe_match_their_references() {
    let ctx = context();
    let mut app = terrain_app(&ctx);
    let gl = std::sync::Arc::clone(app.renderer.gl());
    let (w, h) = (320, 240);
    let target = Offscreen::new(&gl, OffscreenSpec::rgba8(w, h)).expect("target");
    app.set_viewport(w, h);
    for (name, level, wire) in [
        ("terrain-8", 8, false),
        ("terrain-25", 25, false),
        ("terrain-60", 60, false),
        ("terrain-8-wireframe", 8, true),
    ] {
        app.res.settings.tess_inner = level;
        app.res.settings.tess_outer = level;
        app.res.settings.wireframe = wire;
        app.step(0.0);
        app.render(Target::Offscreen(&target));
        let px = Picture::from_rgba8(w, h, &target.read_rgba8(&gl)).expect("a whole frame");
        assert_matches_reference(name, &px, &terrain_limits());
    }
    target.delete(&gl);
}

/// Pixels that differ from the background grey.
fn drawn(px: &[u8]) -> Vec<bool> {
    px.chunks_exact(4)
        .map(|p| p[..3].iter().any(|&c| c.abs_diff(51) > 2))
        .collect()
}

#[test]
fn wireframe_after_filled_frames_stays_on_the_surface() {
    let ctx = context();
    let mut app = terrain_app(&ctx);
    app.res.settings.show_axes = false;
    for terrain in [true, false] {
        app.res.settings.show_terrain = terrain;
        app.res.settings.wireframe = false;
        app.step(0.0);
        let filled = drawn(&render_rgba8(&mut app, 160, 120));
        let _ = render_rgba8(&mut app, 160, 120);
        app.res.settings.wireframe = true;
        app.step(0.0);
        let wire = drawn(&render_rgba8(&mut app, 160, 120));
        let near_filled = |i: usize| {
            let (x, y) = ((i % 160) as i32, (i / 160) as i32);
            (-1..=1).any(|dy| {
                (-1..=1).any(|dx| {
                    let (nx, ny) = (x + dx, y + dy);
                    (0..160).contains(&nx)
                        && (0..120).contains(&ny)
                        && filled[(ny * 160 + nx) as usize]
                })
            })
        };
        let lines = wire.iter().filter(|&&d| d).count();
        let stray = (0..wire.len())
            .filter(|&i| wire[i] && !near_filled(i))
            .count();
        assert!(lines > 200, "terrain {terrain}: {lines} line pixels");
        assert_eq!(
            stray, 0,
            "terrain {terrain}: {stray} wireframe pixels off the surface"
        );
    }
}
