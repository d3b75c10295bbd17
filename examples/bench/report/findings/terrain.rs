//! The findings on the terrain: uniform tessellation levels against the
//! height error, distance LOD against uniform levels, and the CPU grid
//! against the tessellation shaders.

use std::fmt::Write as _;

use super::of;
use crate::row::{Row, Section};

pub(super) fn tessellation(rows: &[Row], s: &mut String) {
    let uniform: Vec<&Row> = of(rows, Section::Tessellation)
        .filter(|r| r.variant.starts_with("uniform"))
        .collect();
    let (Some(first), Some(last)) = (uniform.first(), uniform.last()) else {
        return;
    };
    let sub_px = uniform
        .iter()
        .find(|r| r.value.is_some_and(|v| v < 1.0))
        .map_or("no level measured".to_string(), |r| {
            format!("level {}", r.param)
        });
    let _ = write!(
        s,
        "Terrain: from level {} to {} the triangles go from {} to {} and the frame from \
         {:.2} to {:.2} ms, while the height error falls from {:.3} to {:.3} world units \
         RMSE; {sub_px} keeps the 99th-percentile error under a pixel on screen. ",
        first.param,
        last.param,
        first.triangles.unwrap_or(0),
        last.triangles.unwrap_or(0),
        first.ms(),
        last.ms(),
        first.rmse(),
        last.rmse()
    );
    let lod: Vec<&Row> = of(rows, Section::Tessellation)
        .filter(|r| r.variant.starts_with("distance"))
        .collect();
    let beats: Vec<String> = lod
        .iter()
        .filter_map(|l| {
            let u = uniform
                .iter()
                .filter(|u| u.rmse() <= l.rmse())
                .min_by_key(|u| u.triangles)?;
            Some(format!(
                "LOD {} matches uniform level {} with {} instead of {} triangles ({:.2} vs {:.2} ms)",
                l.param,
                u.param,
                l.triangles.unwrap_or(0),
                u.triangles.unwrap_or(0),
                l.ms(),
                u.ms()
            ))
        })
        .collect();
    if !beats.is_empty() {
        let _ = write!(s, "Distance LOD on 8×8 patches: {}. ", beats.join("; "));
    }
    grid(rows, &uniform, s);
}

/// The CPU grid against the tessellation shaders, level by level.
fn grid(rows: &[Row], tessellated: &[&Row], s: &mut String) {
    let pairs: Vec<(&Row, &Row)> = of(rows, Section::Tessellation)
        .filter(|r| r.variant == crate::sections::GRID_VARIANT)
        .filter_map(|g| Some((*tessellated.iter().find(|u| u.param == g.param)?, g)))
        .collect();
    if pairs.is_empty() {
        return;
    }
    let ratio: Vec<f64> = pairs.iter().map(|(t, g)| g.ms() / t.ms()).collect();
    let same_triangles = pairs.iter().all(|(t, g)| t.triangles == g.triangles);
    let worst_gap = pairs
        .iter()
        .map(|(t, g)| (g.rmse() - t.rmse()).abs())
        .fold(0.0, f64::max);
    let at = |level: f64| pairs.iter().find(|(t, _)| t.param == level);
    let example = at(32.0)
        .or(pairs.last())
        .map(|(t, g)| {
            format!(
                "at level {} {:.2} ms against {:.2}",
                t.param,
                g.ms(),
                t.ms()
            )
        })
        .unwrap_or_default();
    let (lo, hi) = (
        ratio.iter().copied().fold(f64::INFINITY, f64::min),
        ratio.iter().copied().fold(0.0, f64::max),
    );
    let verdict = if hi < 0.95 {
        "the grid, rebuilt on the CPU only when the levels change, is the cheaper of the two on this driver"
    } else if lo > 1.05 {
        "the tessellator is the cheaper of the two on this driver"
    } else {
        "neither is clearly cheaper on this driver"
    };
    let _ = write!(
        s,
        "Without tessellation shaders (the grid a browser draws, F7 here), the same levels give {} triangles and \
         a height error within {worst_gap:.4} world units RMSE of the tessellated one, for {lo:.2}× to {hi:.2}× the frame time \
         ({example}): {verdict}. ",
        if same_triangles {
            "the same"
        } else {
            "different"
        },
    );
}
