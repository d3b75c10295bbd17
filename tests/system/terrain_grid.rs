//! The terrain without tessellation shaders: the grid subdivided on the
//! CPU (F7, `--terrain-mesh grid`, and a browser's only mesh) draws the
//! terrain the tessellation shaders draw, at every level and with
//! distance LOD, lit or coloured by height, filled or in wireframe; and
//! the state report says which mesh drew it. The two meshes have the same
//! vertices and the same triangle counts (`terrain.rs` checks both meshes);
//! how the strips between rings are cut is the implementation's choice in
//! OpenGL, so the bounds below say what a different cut may change.

use lueur::picture::{Expected, Limits, Picture, STEP};
use lueur_core::settings::TerrainMesh;
use lueur_gl::{Offscreen, OffscreenSpec, Target};

use crate::support::*;
use crate::viewer_cli::{run_viewer, state_of, temp_png};

/// Draws the terrain with `mesh` in the app's current state.
fn draw(app: &mut lueur::App, target: &Offscreen, mesh: TerrainMesh) -> Picture {
    let gl = std::sync::Arc::clone(app.renderer.gl());
    app.res.settings.terrain_mesh = mesh;
    app.step(0.0);
    app.render(Target::Offscreen(target));
    let (w, h) = (target.spec.width, target.spec.height);
    Picture::from_rgba8(w, h, &target.read_rgba8(&gl)).expect("a whole frame")
}

#[test]
fn the_grid_draws_the_terrain_the_tessellation_shaders_draw() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let gl = std::sync::Arc::clone(app.renderer.gl());
    let (w, h) = (320, 240);
    let target = Offscreen::new(&gl, OffscreenSpec::rgba8(w, h)).expect("target");
    app.set_viewport(w, h);
    app.res.settings.show_terrain = true;
    // At uniform levels the grid cuts every strip as Mesa's tessellator
    // does: the pictures agree to one 8-bit step on all but 0.1 % of the
    // pixels (rounding at a few edges). With distance LOD, the strips
    // between an edge of one level and an inner ring of another are cut
    // otherwise (OpenGL leaves it to the implementation): the shade moves
    // inside those triangles only, a mean of a quarter step at most.
    let uniform = Limits {
        tolerance: STEP,
        max_beyond_fraction: 1e-3,
        ..Limits::default()
    };
    let transition = Limits {
        max_mean: 0.25 * f64::from(STEP),
        max_p99: f64::from(STEP),
        ..Limits::default()
    };
    for (name, keys, level, lit, wireframe) in [
        ("grid-8", "", 8, false, false),
        ("grid-32", "", 32, false, false),
        ("grid-64", "", 64, false, false),
        ("grid-5-lit", "", 5, true, false),
        ("grid-lod-16", "f4", 16, true, false),
        ("grid-8-wireframe", "", 8, false, true),
    ] {
        press(&mut app, keys);
        app.res.settings.tess_inner = level;
        app.res.settings.tess_outer = level;
        app.res.settings.terrain_lit = lit;
        app.res.settings.wireframe = wireframe;
        let tessellated = draw(&mut app, &target, TerrainMesh::Tessellation);
        let grid = draw(&mut app, &target, TerrainMesh::Grid);
        let limits = if keys.is_empty() {
            &uniform
        } else {
            &transition
        };
        assert_picture(name, &grid, &Expected::all(&tessellated), limits);
        press(&mut app, keys);
    }
    target.delete(&gl);
}

#[test]
fn the_state_report_says_which_mesh_draws_the_terrain() {
    for (args, expected) in [
        (&["--keys", "9"][..], "Tessellation"),
        (&["--keys", "9 f7"][..], "Grid"),
        (&["--keys", "9", "--terrain-mesh", "grid"][..], "Grid"),
        (
            &["--keys", "9 f7", "--terrain-mesh", "grid"][..],
            "Tessellation",
        ),
    ] {
        let png = temp_png(&format!("mesh-{expected}"));
        let mut all = vec!["--headless", "--size", "64x48", "--print-state", "--out"];
        all.push(png.to_str().unwrap());
        all.extend_from_slice(args);
        let state = state_of(&run_viewer(&all));
        assert_eq!(
            state
                .pointer("/settings/terrain_mesh")
                .and_then(|v| v.as_str()),
            Some(expected),
            "{args:?}"
        );
        let _ = std::fs::remove_file(png);
    }
}

/// Sets the terrain's grid of patches and whether its levels follow the
/// eye, as a scene file can.
fn set_patches(app: &mut lueur::App, patches: u32, distance_lod: bool) {
    let e = app.scene.terrain.expect("the TP's terrain");
    let mut t = app
        .world
        .get::<&mut lueur_core::Terrain>(e)
        .expect("a terrain");
    t.patches = patches;
    t.distance_lod = distance_lod;
}

#[test]
fn the_tessellated_terrain_on_many_patches_is_the_grid_at_every_level() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let gl = std::sync::Arc::clone(app.renderer.gl());
    let (w, h) = (320, 240);
    let target = Offscreen::new(&gl, OffscreenSpec::rgba8(w, h)).expect("target");
    app.set_viewport(w, h);
    app.res.settings.show_terrain = true;
    let max = app.res.settings.max_tess_level;
    // A draw whose tessellation outgrows the driver's numbering is torn
    // into long triangles that cross the picture: thousands of pixels
    // off by most of the range. The cuts the two meshes may differ in
    // move the shade inside triangles and a ridge's outline by a pixel:
    // a mean of a quarter step, and a few pixels of the outline beyond 8
    // steps (0.02 % measured on llvmpipe; a torn draw is 1 % and more).
    let limits = Limits {
        tolerance: 8.0 * STEP,
        max_beyond_fraction: 1e-3,
        max_mean: 0.25 * f64::from(STEP),
        ..Limits::default()
    };
    for (patches, distance_lod) in [(8, true), (8, false)] {
        set_patches(&mut app, patches, distance_lod);
        for level in 1..=max {
            app.res.settings.tess_inner = level;
            app.res.settings.tess_outer = level;
            let tessellated = draw(&mut app, &target, TerrainMesh::Tessellation);
            let grid = draw(&mut app, &target, TerrainMesh::Grid);
            let name = format!("patches-{patches}-lod-{distance_lod}-level-{level}");
            assert_picture(&name, &tessellated, &Expected::all(&grid), &limits);
        }
    }
    target.delete(&gl);
}
