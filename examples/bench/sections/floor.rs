//! The budget states against their floor: each state drawn by lueur and
//! by its floor — the same meshes and colour textures with a fragment
//! shader that writes only the texel (`--floor`), and for the terrain the
//! same triangles from the CPU grid, without tessellation shaders
//! (`--terrain-mesh grid`) — without and with 4× multisampling, headless
//! and in the viewer's window under Xvfb, in the renderer's default
//! shader mode for this driver.

use lueur_core::settings::TerrainMesh;

use crate::context::{Bench, set_model_scale, set_state};
use crate::measure::{measure, target};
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
        if state.floor_sets_budget() {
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
    for state in budget_states() {
        let mut line = format!("{:<34}", state.name);
        for v in VARIANTS {
            set_state(&mut b.app, &state.keys)?;
            b.app.floor = v.floor;
            b.app.res.settings.msaa_samples = v.samples.min(b.app.res.settings.max_samples);
            if v.floor && state.floor_sets_budget() {
                b.app.res.settings.terrain_mesh = TerrainMesh::Grid;
            }
            let cost = measure(&mut b.app, &t, runs);
            let in_window = match &window {
                Some(viewer) => {
                    let args = viewer_args(&state, v);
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
            b.rows.push(Row {
                keys: state.keys.clone(),
                size: SIZE,
                cost: Some(cost),
                window: in_window,
                budget_ms: Some(if v.samples > 1 {
                    state.msaa_budget_ms
                } else {
                    state.budget_ms
                }),
                param: f64::from(v.samples),
                ..Row::new(Section::Floor, state.name, v.label)
            });
        }
        b.say(format!("{line}  (ms, headless/window)"));
        raise_terrain_budget(b, &state);
        b.tick(state.name);
    }
    b.app.floor = false;
    empty_frames(b, &t)?;
    set_state(&mut b.app, "")?;
    t.delete(&b.gl());
    Ok(())
}

/// What multisampling costs with nothing to shade: the TP scene with its
/// model scaled to nothing (clear, axes, light markers, the resolve),
/// headless at 1× and 4×, against the 4× budgets it already exceeds.
fn empty_frames(b: &mut Bench, t: &lueur_gl::Offscreen) -> anyhow::Result<()> {
    set_state(&mut b.app, "")?;
    set_model_scale(&mut b.app, 0.0)?;
    let mut ms = [0.0; 2];
    for (slot, samples) in ms.iter_mut().zip([1, 4]) {
        b.app.res.settings.msaa_samples = samples.min(b.app.res.settings.max_samples);
        *slot = measure(&mut b.app, t, b.plan.runs).frame_ms.median_ms;
    }
    b.app.res.settings.msaa_samples = 1;
    set_model_scale(&mut b.app, lueur_core::scene::MODEL_SCALE)?;
    let states = budget_states();
    let over = states.iter().filter(|s| s.msaa_budget_ms < ms[1]).count();
    b.notes.push(format!(
        "Floor: a frame with nothing to shade (the TP scene, model scaled to 0: clear, axes, light markers) takes {:.2} ms headless without multisampling and {:.2} ms with 4× (clearing and resolving the four-sample buffers); that alone is over the 4× budget of {over} of the {} states.",
        ms[0],
        ms[1],
        states.len()
    ));
    Ok(())
}

/// A terrain's budget rises to 1.1 × its headless floor: the budget
/// rows the budgets section wrote say so.
fn raise_terrain_budget(b: &mut Bench, state: &BudgetState) {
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
        let terrain = states.iter().find(|s| s.floor_sets_budget()).unwrap();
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
