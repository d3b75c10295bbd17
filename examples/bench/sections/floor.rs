//! The budget states against their floor: each state drawn by lueur and
//! by its floor — the same meshes and colour textures with a fragment
//! shader that writes only the texel (`--floor`), and for the terrain the
//! same triangles from the CPU grid, without tessellation shaders
//! (`--terrain-mesh grid`) — without and with 4× multisampling, headless
//! and in the viewer's window under Xvfb, in the renderer's default
//! shader mode for this driver.

use anyhow::Context as _;
use lueur::stats::FrameStats;
use lueur_core::settings::TerrainMesh;

use crate::context::{Bench, set_model_scale, set_state};
use crate::measure::{Cost, measure, target};
use crate::plan::{BudgetState, SIZE, budget_states};
use crate::row::{Row, Section};
use crate::sections::window::{run_in_window, viewer_binary, xvfb_available};

/// One way a state is drawn here.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    /// The row's variant name.
    pub label: &'static str,
    /// Drawn by the floor rather than by lueur's lighting.
    pub floor: bool,
    /// Samples per pixel.
    pub samples: u32,
}

/// The four ways, lueur before its floor, without multisampling first.
pub const VARIANTS: [Variant; 4] = [
    Variant {
        label: "lueur",
        floor: false,
        samples: 1,
    },
    Variant {
        label: "floor",
        floor: true,
        samples: 1,
    },
    Variant {
        label: "lueur 4×",
        floor: false,
        samples: 4,
    },
    Variant {
        label: "floor 4×",
        floor: true,
        samples: 4,
    },
];

/// The viewer's arguments for `state` drawn as `v`.
fn viewer_args(state: &BudgetState, v: Variant) -> Vec<String> {
    let mut args = vec![
        "--no-hud".to_string(),
        "--msaa".into(),
        v.samples.to_string(),
    ];
    if v.floor {
        args.push("--floor".into());
        if state.is_terrain() {
            args.extend(["--terrain-mesh".into(), "grid".into()]);
        }
    }
    args
}

pub fn floor(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    let runs = b.plan.runs;
    let window = if !b.plan.window {
        None
    } else if !xvfb_available() {
        b.notes
            .push("Floor: window numbers skipped, `xvfb-run` is not installed.".into());
        None
    } else {
        let viewer = viewer_binary();
        if viewer.is_none() {
            b.notes
                .push("Floor: window numbers skipped, no viewer binary next to the bench.".into());
        }
        viewer
    };
    let frames = runs.warmup + runs.frames + 1;
    let limited = b.app.res.settings.max_samples < 4;
    if limited {
        b.notes.push(format!(
            "Floor: the driver allows {} samples, so the 4× rows draw with that many.",
            b.app.res.settings.max_samples
        ));
    }
    let states = budget_states();
    let rounds = b.plan.floor_rounds.max(1);
    // Each state and variant keeps its best median over the rounds,
    // headless and in the window separately; a round takes every state
    // once, so a passing disturbance of the machine spoils one round of
    // a few states, not both rounds of one.
    let mut best = vec![[Best::default(); VARIANTS.len()]; states.len()];
    for round in 1..=rounds {
        for (state, best) in states.iter().zip(&mut best) {
            let mut line = format!("{:<34}", state.name);
            for (v, best) in VARIANTS.into_iter().zip(best.iter_mut()) {
                set_state(&mut b.app, &state.keys)?;
                b.app.render.floor = v.floor;
                b.app.res.settings.msaa_samples = v.samples.min(b.app.res.settings.max_samples);
                if v.floor && state.is_terrain() {
                    b.app.res.settings.terrain_mesh = TerrainMesh::Grid;
                }
                let cost = measure(&mut b.app, &t, runs);
                let in_window = match &window {
                    Some(viewer) => {
                        let args = viewer_args(state, v);
                        let args: Vec<&str> = args.iter().map(String::as_str).collect();
                        match run_in_window(viewer, &state.keys, &args, frames)? {
                            Ok(s) => Some(s),
                            Err(e) => {
                                b.notes.push(format!(
                                    "Floor: the window run of `{}` ({}) gave no statistics: {e}",
                                    state.name, v.label
                                ));
                                None
                            }
                        }
                    }
                    None => None,
                };
                line.push_str(&format!(
                    "  {} {:.2}/{}",
                    v.label,
                    cost.frame_ms.median_ms,
                    in_window.map_or("–".into(), |s| format!("{:.2}", s.median_ms))
                ));
                best.keep(cost, in_window);
            }
            b.say(format!(
                "{line}  (ms, headless/window, round {round} of {rounds})"
            ));
            b.tick(state.name);
        }
    }
    for (state, best) in states.iter().zip(&best) {
        for (v, best) in VARIANTS.into_iter().zip(best) {
            b.rows.push(Row {
                keys: state.keys.clone(),
                size: SIZE,
                cost: best.cost,
                window: best.window,
                budget_ms: Some(if v.samples > 1 {
                    state.msaa_budget_ms
                } else {
                    state.budget_ms
                }),
                param: f64::from(v.samples),
                ..Row::new(Section::Floor, state.name, v.label)
            });
        }
        raise_budget_to_floor(b, state);
    }
    b.app.render.floor = false;
    if let Some(viewer) = &window {
        window_surface(b, viewer, &states, rounds, frames)?;
    }
    block_reads(b, &t, &states, &best)?;
    empty_frames(b, &t, window.as_deref(), rounds, frames)?;
    set_state(&mut b.app, "")?;
    t.delete(&b.gl());
    Ok(())
}

/// What the flat inputs save: each lit state drawn headless, without
/// multisampling, with its fragment shaders reading the blocks instead,
/// as many rounds as the floor took, against its best frame with them.
fn block_reads(
    b: &mut Bench,
    t: &lueur_gl::Offscreen,
    states: &[BudgetState],
    best: &[[Best; VARIANTS.len()]],
) -> anyhow::Result<()> {
    let lights = b.app.frame.light_count;
    if !(b.app.render.flat_inputs && b.app.renderer.flat_inputs_fit(lights)) {
        b.notes.push(format!(
            "Flat inputs: off on this driver for {lights} lights (its fragment shaders read the blocks)."
        ));
        return Ok(());
    }
    let mut parts = Vec::new();
    for (state, best) in states.iter().zip(best) {
        let Some(flat) = best[0].cost.map(|c| c.frame_ms.median_ms) else {
            continue;
        };
        set_state(&mut b.app, &state.keys)?;
        if b.app.res.settings.illumination != lueur_core::settings::Illumination::Phong
            || b.app.res.settings.show_terrain
        {
            continue;
        }
        b.app.res.settings.msaa_samples = 1;
        b.app.render.flat_inputs = false;
        let blocks = (0..b.plan.floor_rounds.max(1))
            .map(|_| measure(&mut b.app, t, b.plan.runs).frame_ms.median_ms)
            .fold(f64::INFINITY, f64::min);
        b.app.render.flat_inputs = true;
        parts.push(format!(
            "{} {blocks:.2} ms ({:+.0} % with them)",
            state.name,
            100.0 * (flat - blocks) / blocks
        ));
    }
    b.notes.push(format!(
        "Flat inputs: the Phong states headless with their fragment shaders reading the blocks instead: {}.",
        parts.join(", ")
    ));
    Ok(())
}

/// The row variant of a state drawn with 4× into the window's own
/// multisampled framebuffer (`--msaa-surface`), which the window system
/// resolves when the frame is shown, as the course's program draws.
pub const SURFACE: &str = "lueur 4× surface";

/// Each state in the window with 4× drawn into a multisampled window
/// framebuffer instead of lueur's buffer: rows `SURFACE`, window only,
/// the best median of the rounds.
fn window_surface(
    b: &mut Bench,
    viewer: &std::path::Path,
    states: &[BudgetState],
    rounds: usize,
    frames: usize,
) -> anyhow::Result<()> {
    let mut best = vec![Best::default(); states.len()];
    for _ in 0..rounds {
        for (state, best) in states.iter().zip(&mut best) {
            let args = ["--no-hud", "--msaa", "4", "--msaa-surface"];
            match run_in_window(viewer, &state.keys, &args, frames)? {
                Ok(s) => {
                    if best.window.is_none_or(|x| s.median_ms < x.median_ms) {
                        best.window = Some(s);
                    }
                }
                Err(e) => b.notes.push(format!(
                    "Floor: the window run of `{}` with --msaa-surface gave no statistics: {e}",
                    state.name
                )),
            }
            b.tick(state.name);
        }
    }
    for (state, best) in states.iter().zip(best) {
        b.rows.push(Row {
            keys: state.keys.clone(),
            size: SIZE,
            window: best.window,
            budget_ms: Some(state.msaa_budget_ms),
            param: 4.0,
            ..Row::new(Section::Floor, state.name, SURFACE)
        });
    }
    Ok(())
}

/// The best of a state's rounds in one variant.
#[derive(Clone, Copy, Debug, Default)]
struct Best {
    cost: Option<Cost>,
    window: Option<FrameStats>,
}

impl Best {
    /// Keeps whichever median is lower, headless and window apart.
    fn keep(&mut self, cost: Cost, window: Option<FrameStats>) {
        if self
            .cost
            .is_none_or(|c| cost.frame_ms.median_ms < c.frame_ms.median_ms)
        {
            self.cost = Some(cost);
        }
        if let Some(w) = window {
            if self.window.is_none_or(|x| w.median_ms < x.median_ms) {
                self.window = Some(w);
            }
        }
    }
}

/// The row name of a frame with nothing to shade.
pub const EMPTY: &str = "empty frame";

/// A scene file with no object: the TP's lights, their markers and the
/// axes, for the window's empty frame.
const EMPTY_SCENE: &str = "(objects: [])\n";

/// What a frame with nothing to shade costs, without and with 4×: the
/// TP scene with its model scaled to nothing headless (clear, axes, light
/// markers, the resolve), and a scene file without objects in the window
/// (the same, plus the present). Rows `EMPTY` / `lueur` and `lueur 4×`.
fn empty_frames(
    b: &mut Bench,
    t: &lueur_gl::Offscreen,
    viewer: Option<&std::path::Path>,
    rounds: usize,
    frames: usize,
) -> anyhow::Result<()> {
    set_state(&mut b.app, "")?;
    set_model_scale(&mut b.app, 0.0)?;
    let scene = std::env::temp_dir().join(format!("lueur-bench-empty-{}.ron", std::process::id()));
    if viewer.is_some() {
        std::fs::write(&scene, EMPTY_SCENE)
            .with_context(|| format!("cannot write {}", scene.display()))?;
    }
    let mut best = [Best::default(); 2];
    for _ in 0..rounds {
        for (best, samples) in best.iter_mut().zip([1u32, 4]) {
            b.app.res.settings.msaa_samples = samples.min(b.app.res.settings.max_samples);
            let cost = measure(&mut b.app, t, b.plan.runs);
            let in_window = match viewer {
                Some(viewer) => {
                    let msaa = samples.to_string();
                    let path = scene.to_string_lossy();
                    let args = ["--no-hud", "--msaa", &msaa, "--scene", &path];
                    run_in_window(viewer, "", &args, frames)?.ok()
                }
                None => None,
            };
            best.keep(cost, in_window);
        }
    }
    if viewer.is_some() {
        let _ = std::fs::remove_file(&scene);
    }
    b.app.res.settings.msaa_samples = 1;
    set_model_scale(&mut b.app, lueur_core::scene::MODEL_SCALE)?;
    for (best, label) in best.iter().zip(["lueur", "lueur 4×"]) {
        b.rows.push(Row {
            size: SIZE,
            cost: best.cost,
            window: best.window,
            param: if label == "lueur" { 1.0 } else { 4.0 },
            ..Row::new(Section::Floor, EMPTY, label)
        });
    }
    let ms = |i: usize| best[i].cost.map_or(f64::NAN, |c| c.frame_ms.median_ms);
    let states = budget_states();
    let over = states.iter().filter(|s| s.msaa_budget_ms < ms(1)).count();
    b.notes.push(format!(
        "Floor: a frame with nothing to shade (the TP scene, model scaled to 0: clear, axes, light markers) takes {:.2} ms headless without multisampling and {:.2} ms with 4× (clearing and resolving the four-sample buffers); that alone is over the 4× budget of {over} of the {} states.",
        ms(0),
        ms(1),
        states.len()
    ));
    Ok(())
}

/// A state's budget rises to 1.1 × its headless floor where that is
/// more: the budget rows the budgets section wrote say so.
fn raise_budget_to_floor(b: &mut Bench, state: &BudgetState) {
    let floor = b
        .rows
        .iter()
        .find(|r| {
            r.section == Some(Section::Floor) && r.scene == state.name && r.variant == "floor"
        })
        .map(Row::ms);
    let budget = state.budget_with_floor(floor);
    for r in b.rows.iter_mut().filter(|r| {
        matches!(r.section, Some(Section::Budget | Section::ShaderMode)) && r.scene == state.name
    }) {
        r.budget_ms = Some(budget);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_terrain_s_floor_is_the_grid_and_every_run_names_its_samples() {
        let states = budget_states();
        let cube = &states[0];
        let terrain = states.iter().find(|s| s.is_terrain()).unwrap();
        assert_eq!(viewer_args(cube, VARIANTS[0]), ["--no-hud", "--msaa", "1"]);
        assert_eq!(
            viewer_args(cube, VARIANTS[3]),
            ["--no-hud", "--msaa", "4", "--floor"]
        );
        assert_eq!(
            viewer_args(terrain, VARIANTS[1]),
            [
                "--no-hud",
                "--msaa",
                "1",
                "--floor",
                "--terrain-mesh",
                "grid"
            ]
        );
    }
}
