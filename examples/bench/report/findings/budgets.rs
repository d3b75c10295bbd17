//! The findings on the budgets: what specialised shaders save over the
//! spec's uniform branching, and how many states are within budget, with
//! what keeps the others over.

use std::fmt::Write as _;

use super::{of, pct};
use crate::row::{Row, Section};

pub(super) fn shaders(rows: &[Row], s: &mut String) {
    let spec: Vec<&Row> = of(rows, Section::ShaderMode).collect();
    if spec.is_empty() {
        return;
    }
    let steps = spec.iter().filter_map(|r| r.value).fold(0.0f64, f64::max);
    let savings: Vec<f64> = spec
        .iter()
        .filter_map(|x| {
            let u = of(rows, Section::Budget).find(|r| r.scene == x.scene)?;
            Some(-pct(x.ms(), u.ms()))
        })
        .collect();
    let (lo, hi) = (
        savings.iter().copied().fold(f64::INFINITY, f64::min),
        savings.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let gaining = savings.iter().filter(|&&v| v > 10.0).count();
    let _ = write!(
        s,
        "Specialised shaders draw the same picture as the spec's uniform branching \
         (at most {steps:.0} 8-bit step apart over every budget state) and take up to \
         {hi:.0} % off the frame ({gaining} of {} states gain more than 10 %, the least \
         {lo:.0} %): on a software rasteriser a branch on a uniform is not free, both \
         sides of it run. ",
        savings.len()
    );
}

pub(super) fn budgets(
    rows: &[Row],
    floor: Option<f64>,
    per_entity: Option<f64>,
    specialised_default: bool,
    s: &mut String,
) {
    let states: Vec<&Row> = of(rows, Section::Budget)
        .filter(|r| r.budget_ms.is_some())
        .collect();
    let within = |f: &dyn Fn(&Row) -> Option<f64>| {
        states
            .iter()
            .filter(|r| f(r).is_some_and(|v| v <= r.budget_ms.unwrap_or(0.0)))
            .count()
    };
    let headless = within(&|r| Some(r.ms()));
    let window = within(&|r| r.window.map(|w| w.median_ms));
    let spec = within(&|r| {
        of(rows, Section::ShaderMode)
            .find(|x| x.scene == r.scene)
            .map(Row::ms)
    });
    let default = if specialised_default {
        "the specialised shaders"
    } else {
        "uniform branching"
    };
    let _ = write!(
        s,
        "Budgets: {headless} of {n} states are within budget headless with the spec's \
         uniform branching, {spec} of {n} with specialised shaders (the renderer's \
         default on this driver is {default})",
        n = states.len()
    );
    if states.iter().any(|r| r.window.is_some()) {
        let _ = write!(s, ", {window} of {n} in the window", n = states.len());
    }
    let chosen = |r: &Row| -> Option<Row> {
        if specialised_default {
            of(rows, Section::ShaderMode)
                .find(|x| x.scene == r.scene)
                .cloned()
        } else {
            Some(r.clone())
        }
    };
    let missed: Vec<Row> = states
        .iter()
        .filter_map(|r| chosen(r))
        .filter(|r| r.ms() > r.budget_ms.unwrap_or(f64::INFINITY))
        .collect();
    if !missed.is_empty() {
        let names: Vec<String> = missed
            .iter()
            .map(|r| {
                format!(
                    "{} {:.1} ms for {:.1}",
                    r.scene,
                    r.ms(),
                    r.budget_ms.unwrap_or(f64::NAN)
                )
            })
            .collect();
        let shares: Vec<f64> = missed
            .iter()
            .filter_map(|r| r.profile.map(|p| p.fragment))
            .collect();
        let _ = write!(s, "; still over in the default mode: {}", names.join(", "));
        if let (Some(lo), Some(hi)) = (
            shares.iter().copied().reduce(f64::min),
            shares.iter().copied().reduce(f64::max),
        ) {
            let _ = write!(
                s,
                ", which spend {lo:.0}–{hi:.0} % of their CPU samples in llvmpipe's \
                 fragment shaders"
            );
        }
        let causes: Vec<(String, f64)> = missed
            .iter()
            .filter_map(|r| {
                let d = of(rows, Section::Cause)
                    .find(|x| x.scene == r.scene && x.variant.starts_with("without the discard"))?;
                Some((
                    format!("{} {:.1} ms without it", r.scene, d.ms()),
                    (r.ms() - d.ms()) / r.ms(),
                ))
            })
            .collect();
        if !causes.is_empty() {
            let share = causes.iter().map(|c| c.1).fold(0.0f64, f64::max);
            let list: Vec<String> = causes.into_iter().map(|c| c.0).collect();
            let _ = write!(
                s,
                "; {} of the textured states' time goes to the TP's discard of dark \
                 texels, which lets the inside of the cube show through and so is part of \
                 the picture ({})",
                if share >= 0.25 {
                    "a large share"
                } else {
                    "only a small part"
                },
                list.join(", ")
            );
        }
    }
    if let Some(f) = floor {
        let _ = write!(
            s,
            "; clearing the 900×600 frame and drawing the axes and light markers alone \
             takes {f:.2} ms"
        );
    }
    if let Some(p) = per_entity {
        let _ = write!(s, "; an extra entity costs {p:.3} µs of CPU");
    }
    s.push('.');
}
