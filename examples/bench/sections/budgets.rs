//! The budget states, headless, in both shader modes, and what the
//! textured ones owe to their textures.

use lueur::app::App;
use lueur_core::ShaderMode;
use lueur_core::settings::TextureFilter;
use lueur_gl::{Offscreen, shader_mode_for_driver};

use crate::context::{Bench, frame_triangles, model_entity, set_model_scale, set_state};
use lueur::picture::{Expected, compare};

use crate::measure::{self, measure, read, target};
use crate::plan::{BudgetState, SIZE, budget_states};
use crate::row::{Row, Section};
use crate::{profile, report};

/// Seconds of `perf` sampling per profiled state.
const PROFILE_SECS: f64 = 1.5;

/// Samples the state's frames with perf (`None` if perf is unavailable).
fn profiled(app: &mut App, target: &Offscreen) -> Option<profile::Profile> {
    let mut rec = profile::start(&std::env::temp_dir(), PROFILE_SECS)?;
    std::thread::sleep(std::time::Duration::from_millis(50));
    let mut frames = 0;
    while rec.running() || frames == 0 {
        measure::frame(app, target);
        frames += 1;
    }
    rec.finish()
}

/// The budget states: uniform-branching shaders (what the viewer runs),
/// then the same state with specialised shaders, whose picture must be
/// the same to an 8-bit step.
pub fn budgets(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    let runs = b.plan.runs;
    for state in budget_states() {
        b.app.render.shader_mode = ShaderMode::Uniform;
        set_state(&mut b.app, &state.keys)?;
        let cost = measure(&mut b.app, &t, runs);
        let uniform = Expected::all(&read(&b.app, &t)?);
        let profile = if b.plan.profile {
            let p = profiled(&mut b.app, &t);
            if p.is_none() && b.notes.iter().all(|n| !n.contains("perf")) {
                b.notes
                    .push("No perf profile: `perf record` is missing or not allowed here.".into());
            }
            p
        } else {
            None
        };
        let triangles = if b.app.frame.terrain.is_some() {
            let (n, _) = b.app.renderer.capture_terrain(&b.app.frame)?;
            u64::from(n)
        } else {
            frame_triangles(&b.app)
        };
        let verdict = if cost.frame_ms.median_ms <= state.budget_ms {
            "ok"
        } else {
            "over"
        };
        b.say(format!(
            "{:<34} budget {:>5.1} ms   headless {:>6.2} ms  {verdict}",
            state.name, state.budget_ms, cost.frame_ms.median_ms
        ));
        b.rows.push(Row {
            keys: state.keys.clone(),
            size: SIZE,
            cost: Some(cost),
            budget_ms: Some(state.budget_ms),
            triangles: Some(triangles),
            profile,
            ..Row::new(Section::Budget, state.name, "uniform")
        });
        b.tick(state.name);

        b.app.render.shader_mode = ShaderMode::Specialized;
        set_state(&mut b.app, &state.keys)?;
        let cost = measure(&mut b.app, &t, runs);
        let steps = compare(&read(&b.app, &t)?, &uniform, 0.0)?.max_steps();
        let profile = if b.plan.profile {
            profiled(&mut b.app, &t)
        } else {
            None
        };
        b.rows.push(Row {
            keys: state.keys.clone(),
            size: SIZE,
            cost: Some(cost),
            budget_ms: Some(state.budget_ms),
            triangles: Some(triangles),
            value: Some(steps),
            profile,
            note: "largest channel difference from the uniform picture, 8-bit steps".into(),
            ..Row::new(Section::ShaderMode, state.name, "specialised")
        });
        b.tick(state.name);
        if state.keys.split_whitespace().any(|k| k == "t") {
            attribute_textures(b, &state, &t)?;
        }
    }
    // Everything after this runs in the renderer's default mode for this
    // driver, as the viewer does.
    b.app.render.shader_mode = shader_mode_for_driver(&b.ctx.driver);

    // The floor under every state: clear, axes, light markers, no model.
    set_state(&mut b.app, "")?;
    set_model_scale(&mut b.app, 0.0)?;
    let cost = measure(&mut b.app, &t, runs);
    set_model_scale(&mut b.app, lueur_core::scene::MODEL_SCALE)?;
    b.rows.push(Row {
        size: SIZE,
        cost: Some(cost),
        note: "clear + axes + light markers, model scaled to 0".into(),
        ..Row::new(Section::Budget, report::FLOOR, "uniform")
    });
    b.tick("floor");
    t.delete(&b.gl());
    Ok(())
}

/// What a textured state's frame owes to its textures, in the
/// renderer's default mode: the same state without the TP's discard of
/// dark texels (a different picture: the holes close), and with linear
/// instead of trilinear filtering. Measurements to explain a miss, not
/// candidate fixes.
fn attribute_textures(b: &mut Bench, state: &BudgetState, t: &Offscreen) -> anyhow::Result<()> {
    b.app.render.shader_mode = shader_mode_for_driver(&b.ctx.driver);
    let model = model_entity(&b.app)?;
    let cases = [
        (
            "without the discard of dark texels",
            false,
            TextureFilter::default(),
        ),
        (
            "trilinear instead of linear filtering",
            true,
            TextureFilter::Mipmapped,
        ),
    ];
    for (variant, discard, filter) in cases {
        set_state(&mut b.app, &state.keys)?;
        b.app.res.settings.texture_filter = filter;
        let set = b
            .app
            .world
            .query_one_mut::<&mut lueur_core::TextureSet>(model)
            .map_err(|e| anyhow::anyhow!("the TP model's textures: {e}"))?;
        set.discard_dark = discard;
        let cost = measure(&mut b.app, t, b.plan.runs);
        b.rows.push(Row {
            keys: state.keys.clone(),
            size: SIZE,
            cost: Some(cost),
            ..Row::new(Section::Cause, state.name, variant)
        });
        b.tick(&format!("{} {variant}", state.name));
    }
    let set = b
        .app
        .world
        .query_one_mut::<&mut lueur_core::TextureSet>(model)
        .map_err(|e| anyhow::anyhow!("the TP model's textures: {e}"))?;
    set.discard_dark = true;
    b.app.res.settings.texture_filter = TextureFilter::default();
    Ok(())
}
