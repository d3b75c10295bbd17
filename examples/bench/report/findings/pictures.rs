//! The findings on how near the truth a picture is drawn and at what
//! cost: texture filtering, MSAA 4× and sRGB-correct lighting.

use std::fmt::Write as _;

use super::{of, pct};
use crate::row::{Row, Section};

pub(super) fn filtering(rows: &[Row], s: &mut String) {
    let mut parts = Vec::new();
    let mut scenes: Vec<(&str, f64)> = Vec::new();
    for r in of(rows, Section::Filtering) {
        if !scenes.iter().any(|(n, _)| *n == r.scene) {
            scenes.push((&r.scene, r.param));
        }
    }
    let (mut near_mip, mut far_mip, mut near, mut far) = (0, 0, 0, 0);
    let mut extra: Vec<f64> = Vec::new();
    for &(scene, scale) in &scenes {
        let pick =
            |v: &str| of(rows, Section::Filtering).find(|r| r.scene == scene && r.variant == v);
        let (Some(n), Some(l), Some(m)) = (pick("nearest"), pick("linear"), pick("mipmapped"))
        else {
            continue;
        };
        parts.push(format!(
            "{scene}: nearest / linear / trilinear {:.4} / {:.4} / {:.4}",
            n.rmse(),
            l.rmse(),
            m.rmse()
        ));
        extra.push(pct(m.ms(), l.ms()));
        let mip_best = m.rmse() < n.rmse().min(l.rmse());
        if scale < f64::from(lueur_core::scene::MODEL_SCALE) {
            far += 1;
            far_mip += usize::from(mip_best);
        } else {
            near += 1;
            near_mip += usize::from(mip_best);
        }
    }
    if parts.is_empty() {
        return;
    }
    let verdict = if far > 0 && far_mip == far && near_mip == 0 {
        "trilinear filtering pays off only where the texture is minified (the far \
         models); close up it over-blurs, and linear is both cheaper and closer"
    } else if far_mip + near_mip == far + near {
        "trilinear filtering is the closest everywhere measured"
    } else if far_mip + near_mip == 0 {
        "trilinear filtering is never the closest here: the TP's textures are seen \
         close to 1:1, where its blur costs more accuracy than it saves from aliasing"
    } else {
        "which filter is closest depends on the scene"
    };
    let _ = write!(
        s,
        "Texture filtering, RMSE against a supersampled truth ({}): {verdict}; \
         trilinear costs {:+.0} to {:+.0} % against linear. ",
        parts.join("; "),
        extra.iter().copied().fold(f64::INFINITY, f64::min),
        extra.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    );
}

pub(super) fn msaa(rows: &[Row], s: &mut String) {
    let mut parts = Vec::new();
    let mut worst = 0.0f64;
    let mut scenes: Vec<&str> = Vec::new();
    for r in of(rows, Section::Msaa) {
        if !scenes.contains(&r.scene.as_str()) {
            scenes.push(&r.scene);
        }
    }
    for scene in scenes {
        let pick = |v: &str| of(rows, Section::Msaa).find(|r| r.scene == scene && r.variant == v);
        if let (Some(off), Some(x4)) = (pick("off"), pick("4×")) {
            worst = worst.max(pct(x4.ms(), off.ms()));
            parts.push(format!(
                "{scene} {:+.0} % time for RMSE {:.4} → {:.4}",
                pct(x4.ms(), off.ms()),
                off.rmse(),
                x4.rmse()
            ));
        }
    }
    if !parts.is_empty() {
        let verdict = if worst < 25.0 {
            "cheap enough to leave on"
        } else {
            "it only helps the edges, so on a software rasteriser it is worth it for \
             stills and teaching pictures, not for frame rate"
        };
        let _ = write!(s, "MSAA 4×: {}; {verdict}. ", parts.join("; "));
    }
}

pub(super) fn srgb(rows: &[Row], s: &mut String) {
    let pairs: Vec<(&Row, &Row)> = of(rows, Section::Srgb)
        .filter(|r| r.variant == "course")
        .filter_map(|c| {
            let x = of(rows, Section::Srgb).find(|r| r.scene == c.scene && r.variant == "srgb")?;
            Some((c, x))
        })
        .collect();
    if pairs.is_empty() {
        return;
    }
    let costs: Vec<f64> = pairs.iter().map(|(c, x)| pct(x.ms(), c.ms())).collect();
    let fold = |v: &[f64], f: fn(f64, f64) -> f64, init| v.iter().copied().fold(init, f);
    let (lo, hi) = (
        fold(&costs, f64::min, f64::INFINITY),
        fold(&costs, f64::max, f64::NEG_INFINITY),
    );
    let (least, most) = pairs
        .iter()
        .fold((pairs[0].1, pairs[0].1), |(a, b), (_, x)| {
            (
                if x.rmse() < a.rmse() { x } else { a },
                if x.rmse() > b.rmse() { x } else { b },
            )
        });
    let _ = write!(
        s,
        "sRGB-correct lighting costs {lo:+.0} to {hi:+.0} % of the frame against the course's \
         look, and moves the picture by an RMSE of {:.4} ({}) to {:.4} ({}) over the pixels \
         drawn: the mid-tones of a partly lit surface come out lighter once encoded, which \
         is the look a student's numbers give on a display that expects sRGB. ",
        least.rmse(),
        least.scene,
        most.rmse(),
        most.scene
    );
}
