//! Terrain tessellation: uniform levels and distance LOD with the
//! tessellation shaders, and the uniform levels again on the grid
//! subdivided on the CPU (F7, and a browser's only terrain), with the cost
//! of rebuilding that grid when the levels change.

use anyhow::Context as _;
use lueur::app::App;
use lueur::assets::HEIGHTMAP_FILE;
use lueur::picture::Comparison;
use lueur_core::Terrain;
use lueur_core::settings::TerrainMesh;

use crate::context::{Bench, set_state};
use crate::measure::{Runs, measure, target};
use crate::plan::SIZE;
use crate::row::{Row, Section};
use crate::terrain;

/// The height error of captured terrain vertices against the heightmap,
/// seen from the app's camera in a viewport `viewport_height` pixels high.
fn captured_height_error(
    app: &App,
    vertices: &[lueur_gl::TerrainVertex],
    map: &lueur_mesh::TextureData,
    terrain: Terrain,
    viewport_height: u32,
    grid: usize,
) -> terrain::HeightError {
    let view = terrain::TerrainView {
        half_size: terrain.half_size,
        height_scale: terrain.height_scale,
        eye: app.frame.eye,
        fovy_deg: app.res.camera.fovy_deg,
        viewport_height,
    };
    terrain::height_error(vertices, map, view, grid)
}

fn set_terrain(app: &mut App, distance_lod: bool, patches: u32) -> anyhow::Result<Terrain> {
    let e = app.scene.terrain.context("the TP scene has no terrain")?;
    let t = app
        .world
        .query_one_mut::<&mut Terrain>(e)
        .map_err(|e| anyhow::anyhow!("the terrain: {e}"))?;
    t.distance_lod = distance_lod;
    t.patches = patches;
    Ok(*t)
}

/// The variant name of the CPU grid's rows.
pub const GRID_VARIANT: &str = "CPU grid, 1 patch";

/// Tessellation levels 1 to 64 on the course's single patch, then distance
/// LOD on 8×8 patches, then levels 1 to 64 on the CPU grid: frame cost,
/// triangles generated (transform feedback) and the height error against
/// the heightmap.
pub fn tessellation(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    let path = b.options.assets_dir.join(HEIGHTMAP_FILE);
    let map = lueur_mesh::load_texture(&path)
        .with_context(|| format!("cannot read {}", path.display()))?;
    let lod_patches = lueur_core::systems::LOD_PATCHES;
    let sweeps = [
        (false, 1, b.plan.levels.clone(), TerrainMesh::Tessellation),
        (
            true,
            lod_patches,
            b.plan.lod_levels.clone(),
            TerrainMesh::Tessellation,
        ),
        (false, 1, b.plan.levels.clone(), TerrainMesh::Grid),
    ];
    for (lod, patches, levels, mesh) in sweeps {
        let terrain = set_terrain(&mut b.app, lod, patches)?;
        let variant = match (lod, mesh) {
            (_, TerrainMesh::Grid) => GRID_VARIANT.to_string(),
            (true, _) => format!("distance LOD, {patches}×{patches} patches"),
            (false, _) => "uniform level, 1 patch".to_string(),
        };
        for level in levels {
            set_state(&mut b.app, "9 x")?;
            b.app.res.settings.terrain_mesh = mesh;
            b.app.res.settings.tess_inner = level;
            b.app.res.settings.tess_outer = level;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            let (triangles, vertices) = b.app.renderer.capture_terrain(&b.app.frame)?;
            let e = captured_height_error(&b.app, &vertices, &map, terrain, h, b.plan.terrain_grid);
            if e.uncovered > 0 {
                b.notes.push(format!(
                    "Terrain {variant} level {level}: {} of {} height samples fell between the captured triangles.",
                    e.uncovered,
                    b.plan.terrain_grid * b.plan.terrain_grid
                ));
            }
            let keys = match mesh {
                TerrainMesh::Grid => "9 x f7",
                TerrainMesh::Tessellation => "9 x",
            };
            b.rows.push(Row {
                param: f64::from(level),
                keys: keys.into(),
                size: SIZE,
                cost: Some(cost),
                error: Some(Comparison {
                    pixels: e.samples,
                    error: e.world,
                    ..Comparison::default()
                }),
                truth: format!(
                    "heightmap, bilinear, {g}×{g} samples; world units (height range {})",
                    terrain.height_scale,
                    g = b.plan.terrain_grid
                ),
                triangles: Some(u64::from(triangles)),
                value: Some(e.p99_px),
                note: "p99 of the height error projected to pixels".into(),
                ..Row::new(Section::Tessellation, "terrain", variant.clone())
            });
            b.tick(&format!("terrain {variant} {level}"));
        }
    }
    // Distance LOD at level 64 is probed, not swept: on llvmpipe one frame
    // takes over a second, and 70 of them would be a tenth of the bench.
    if !b.plan.lod_levels.contains(&64) && !b.plan.lod_levels.is_empty() {
        let terrain = set_terrain(&mut b.app, true, lod_patches)?;
        set_state(&mut b.app, "9 x")?;
        b.app.res.settings.tess_inner = 64;
        b.app.res.settings.tess_outer = 64;
        let one = measure(
            &mut b.app,
            &t,
            Runs {
                warmup: 1,
                frames: 1,
            },
        );
        let (triangles, vertices) = b.app.renderer.capture_terrain(&b.app.frame)?;
        let e = captured_height_error(&b.app, &vertices, &map, terrain, h, b.plan.terrain_grid);
        let grid = b.plan.terrain_grid * b.plan.terrain_grid;
        b.notes.push(format!(
            "Distance LOD at level 64 is left out of the sweep: it generates {triangles} triangles, \
             one frame took {:.0} ms, and the transform-feedback capture covered {:.0} % of the \
             terrain's height samples.",
            one.frame_ms.median_ms,
            100.0 * (grid - e.uncovered) as f64 / grid as f64
        ));
    }
    if b.plan.levels.contains(&64) {
        let ms = grid_rebuild_ms(b, &t)?;
        b.notes.push(format!(
            "CPU grid: the frame whose levels change rebuilds the grid; going from level 63 to 64 (8192 triangles) took {ms:.2} ms, median of 9."
        ));
    }
    set_terrain(&mut b.app, false, 1)?;
    t.delete(&b.gl());
    Ok(())
}

/// The median time of one frame that rebuilds the CPU grid (the level
/// going from 63 to 64), up to `glFinish`.
fn grid_rebuild_ms(b: &mut Bench, t: &lueur_gl::Offscreen) -> anyhow::Result<f64> {
    set_terrain(&mut b.app, false, 1)?;
    set_state(&mut b.app, "9 x")?;
    b.app.res.settings.terrain_mesh = TerrainMesh::Grid;
    let mut times = Vec::new();
    for _ in 0..9 {
        for level in [63, 64] {
            b.app.res.settings.tess_inner = level;
            b.app.res.settings.tess_outer = level;
            b.app.step(0.0);
            let start = std::time::Instant::now();
            b.app.render(lueur_gl::Target::Offscreen(t));
            lueur_gl::renderer::finish(&b.gl());
            if level == 64 {
                times.push(start.elapsed().as_secs_f64() * 1e3);
            }
        }
    }
    times.sort_by(f64::total_cmp);
    Ok(times[times.len() / 2])
}
