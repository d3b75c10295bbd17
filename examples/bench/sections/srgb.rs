//! sRGB-correct lighting against the course's look: what it costs per
//! budget state and how far its picture is from the course's.

use lueur::picture::{Expected, Picture, STEP, compare};
use lueur_core::extract::CLEAR_COLOR;
use lueur_core::settings::ColorSpace;

use crate::context::{Bench, set_state};
use crate::measure::{measure, read, target};
use crate::plan::{SIZE, budget_states};
use crate::row::{Row, Section};

/// Pixels that are not the background in either picture: the model,
/// the terrain, the axes and the markers.
fn drawn(a: &Picture, b: &Picture) -> Vec<bool> {
    let background = |c: &[f32; 3]| (0..3).all(|k| (c[k] - CLEAR_COLOR[k]).abs() < 0.5 * STEP);
    a.rgb()
        .iter()
        .zip(b.rgb())
        .map(|(x, y)| !background(x) || !background(y))
        .collect()
}

/// Each budget state in the course's look, then with sRGB-correct
/// lighting (the renderer's default shaders for this driver): the frame
/// time of both, and the error of the sRGB picture against the course's
/// over the pixels either draws.
pub fn srgb(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    for state in budget_states() {
        set_state(&mut b.app, &state.keys)?;
        let cost = measure(&mut b.app, &t, b.plan.runs);
        let course = read(&b.app, &t)?;
        b.rows.push(Row {
            keys: state.keys.clone(),
            size: SIZE,
            cost: Some(cost),
            ..Row::new(Section::Srgb, state.name, "course")
        });
        b.tick(&format!("{} course", state.name));

        set_state(&mut b.app, &state.keys)?;
        b.app.res.settings.color_space = ColorSpace::Srgb;
        let cost = measure(&mut b.app, &t, b.plan.runs);
        let srgb = read(&b.app, &t)?;
        let mask = drawn(&course, &srgb);
        let error = compare(&srgb, &Expected::masked(&course, &mask)?, 0.0)?;
        b.rows.push(Row {
            keys: format!("{} f6", state.keys).trim().to_string(),
            size: SIZE,
            cost: Some(cost),
            error: Some(error),
            truth: "the course's look of the same state, over the pixels either picture draws"
                .into(),
            ..Row::new(Section::Srgb, state.name, "srgb")
        });
        b.tick(&format!("{} srgb", state.name));
    }
    set_state(&mut b.app, "")?;
    t.delete(&b.gl());
    Ok(())
}
