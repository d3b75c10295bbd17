//! The paragraph under the tables: what the measurements show, where a
//! trade is worth it and where not, written from the rows themselves so
//! that a rerun on another machine says what that machine measured.

use std::fmt::Write as _;

use crate::row::{Row, Section};

fn of(rows: &[Row], section: Section) -> impl Iterator<Item = &Row> + '_ {
    rows.iter().filter(move |r| r.section == Some(section))
}

fn pct(a: f64, b: f64) -> f64 {
    100.0 * (a - b) / b
}

fn density(rows: &[Row], s: &mut String) {
    let mut parts = Vec::new();
    let (mut compared, mut cheaper_phong) = (0, 0);
    let mut scenes: Vec<&str> = Vec::new();
    for r in of(rows, Section::Density) {
        if !scenes.contains(&r.scene.as_str()) {
            scenes.push(&r.scene);
        }
    }
    for scene in scenes {
        let pick = |v: &str| -> Vec<&Row> {
            let mut x: Vec<&Row> = of(rows, Section::Density)
                .filter(|r| r.scene == scene && r.variant == v)
                .collect();
            x.sort_by(|a, b| a.param.total_cmp(&b.param));
            x
        };
        let (g, p) = (pick("gouraud"), pick("phong"));
        let (Some(g_best), Some(p_best)) = (g.last(), p.last()) else {
            continue;
        };
        let unit = if g_best.note.contains("subdivisions") {
            " subdivisions"
        } else {
            " segments"
        };
        compared += 1;
        match p.iter().find(|r| r.rmse() <= g_best.rmse()) {
            Some(m) => {
                cheaper_phong += usize::from(m.ms() < g_best.ms());
                parts.push(format!(
                "on the {scene}, Phong at {}{unit} (RMSE {:.4}, {:.2} ms) is already as close to the truth as Gouraud at {}{unit} (RMSE {:.4}, {:.2} ms)",
                m.param,
                m.rmse(),
                m.ms(),
                g_best.param,
                g_best.rmse(),
                g_best.ms()
            ))
            }
            None => parts.push(format!(
                "on the {scene}, Gouraud at {}{unit} (RMSE {:.4}) stays ahead of Phong at any density measured (best {:.4})",
                g_best.param,
                g_best.rmse(),
                p_best.rmse()
            )),
        }
        let ratio: Vec<f64> = g.iter().zip(&p).map(|(a, b)| b.ms() / a.ms()).collect();
        if let (Some(lo), Some(hi)) = (
            ratio.iter().copied().reduce(f64::min),
            ratio.iter().copied().reduce(f64::max),
        ) {
            parts.push(format!(
                "Phong costs {lo:.1}–{hi:.1}× Gouraud's frame there"
            ));
        }
    }
    if !parts.is_empty() {
        let verdict = if cheaper_phong == compared && compared > 0 {
            "so per-fragment lighting is the better buy on every model: density fixes \
             Gouraud's highlights only slowly, and Phong's remaining error is the silhouette"
        } else if cheaper_phong > 0 {
            "so per-fragment lighting is the better buy on some models, not all"
        } else {
            "so on this machine Gouraud with a dense mesh is the cheaper way to a given error"
        };
        let _ = write!(s, "Gouraud vs Phong: {}; {verdict}. ", parts.join("; "));
    }
}

fn specular(rows: &[Row], s: &mut String) {
    let matches: Vec<&Row> = of(rows, Section::BlinnMatch).collect();
    if matches.is_empty() {
        return;
    }
    let ratios: Vec<String> = matches
        .iter()
        .map(|m| format!("{}→{:.0}", m.param, m.value.unwrap_or(f64::NAN)))
        .collect();
    let costs: Vec<f64> = matches
        .iter()
        .filter_map(|m| {
            let pick = |v: &str| {
                of(rows, Section::Specular).find(|x| x.param == m.param && x.variant == v)
            };
            Some(pct(pick("blinn, same exponent")?.ms(), pick("phong")?.ms()))
        })
        .collect();
    let (lo, hi) = (
        costs.iter().copied().fold(f64::INFINITY, f64::min),
        costs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let at90 = matches
        .iter()
        .min_by(|a, b| (a.param - 90.0).abs().total_cmp(&(b.param - 90.0).abs()));
    let detail = at90.map_or(String::new(), |m| {
        let pick =
            |v: &str| of(rows, Section::Specular).find(|x| x.param == m.param && x.variant == v);
        match (
            pick("phong"),
            pick("blinn, same exponent"),
            pick("blinn, matched exponent"),
        ) {
            (Some(p), Some(bs), Some(bm)) => format!(
                " At exponent {}, Blinn with the same exponent is {:.4} RMSE from the truth \
                 against Phong's {:.4}; with the matched exponent it is {:.4}.",
                m.param,
                bs.rmse(),
                p.rmse(),
                bm.rmse()
            ),
            _ => String::new(),
        }
    });
    let mean_ratio = matches
        .iter()
        .filter_map(|m| Some(m.value? / m.param))
        .sum::<f64>()
        / matches.len() as f64;
    let textbook = if (mean_ratio - 4.0).abs() > 0.6 {
        format!(
            ", {mean_ratio:.1}× on average rather than the textbook 4× (which assumes a \
             distant light and eye; the TP's are near)"
        )
    } else {
        format!(", {mean_ratio:.1}× on average, close to the textbook 4×")
    };
    let cost = if lo.abs() < 5.0 && hi.abs() < 5.0 {
        "within 5 % of Phong's, so the choice is about the look, not the cost".to_string()
    } else {
        format!("{lo:+.0} to {hi:+.0} % against Phong's")
    };
    let _ = write!(
        s,
        "Phong vs Blinn: the Blinn exponents whose picture is nearest Phong's are {} \
         (Phong→Blinn){textbook}; Blinn's frame time is {cost}, and swapping one for the \
         other keeps the look only if the exponent is changed too.{detail} ",
        ratios.join(", ")
    );
}

fn bump(rows: &[Row], s: &mut String) {
    let mean = |v: &str, f: &dyn Fn(&Row) -> f64| {
        let x: Vec<f64> = of(rows, Section::Bump)
            .filter(|r| r.variant == v)
            .map(f)
            .collect();
        x.iter().sum::<f64>() / x.len().max(1) as f64
    };
    let (se, te) = (
        mean("simplified", &Row::rmse),
        mean("tangent-space", &Row::rmse),
    );
    let (sm, tm) = (
        mean("simplified", &Row::ms),
        mean("tangent-space", &Row::ms),
    );
    if se.is_nan() || te.is_nan() || sm == 0.0 {
        return;
    }
    let worst = of(rows, Section::Bump)
        .filter(|r| r.variant == "simplified")
        .max_by(|a, b| a.rmse().total_cmp(&b.rmse()));
    let extra = pct(tm, sm);
    let verdict = if extra < 10.0 && se > 5.0 * te {
        "the correct version is worth its cost"
    } else if se > 5.0 * te {
        "the correct version is much closer, at a cost to weigh"
    } else {
        "the simplification is close enough here"
    };
    let _ = write!(
        s,
        "Bump: the spec's simplification is {se:.4} RMSE from the tangent-space \
         reference on average (worst {} at {:.4}), tangent space {te:.4} (8-bit \
         rounding), for {extra:+.0} % frame time; {verdict}. ",
        worst.map_or("–", |w| w.scene.as_str()),
        worst.map_or(f64::NAN, Row::rmse)
    );
}

fn tessellation(rows: &[Row], s: &mut String) {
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
}

fn filtering(rows: &[Row], s: &mut String) {
    let mut parts = Vec::new();
    let mut scenes: Vec<&str> = Vec::new();
    for r in of(rows, Section::Filtering) {
        if !scenes.contains(&r.scene.as_str()) {
            scenes.push(&r.scene);
        }
    }
    for scene in scenes {
        let pick =
            |v: &str| of(rows, Section::Filtering).find(|r| r.scene == scene && r.variant == v);
        if let (Some(n), Some(l), Some(m)) = (pick("nearest"), pick("linear"), pick("mipmapped")) {
            parts.push(format!(
                "{scene}: nearest {:.4} / linear {:.4} / trilinear {:.4} RMSE at {:.2} / {:.2} / {:.2} ms",
                n.rmse(),
                l.rmse(),
                m.rmse(),
                n.ms(),
                l.ms(),
                m.ms()
            ));
        }
    }
    if !parts.is_empty() {
        let _ = write!(
            s,
            "Texture filtering against a supersampled truth ({}): the best filter is \
             the one the minification asks for, and trilinear over-blurs where the \
             texture is not minified. ",
            parts.join("; ")
        );
    }
}

fn msaa(rows: &[Row], s: &mut String) {
    let mut parts = Vec::new();
    let mut scenes: Vec<&str> = Vec::new();
    for r in of(rows, Section::Msaa) {
        if !scenes.contains(&r.scene.as_str()) {
            scenes.push(&r.scene);
        }
    }
    for scene in scenes {
        let pick = |v: &str| of(rows, Section::Msaa).find(|r| r.scene == scene && r.variant == v);
        if let (Some(off), Some(x4)) = (pick("off"), pick("4×")) {
            parts.push(format!(
                "{scene} {:+.0} % time for RMSE {:.4} → {:.4}",
                pct(x4.ms(), off.ms()),
                off.rmse(),
                x4.rmse()
            ));
        }
    }
    if !parts.is_empty() {
        let _ = write!(
            s,
            "MSAA 4× on a software rasteriser: {}; it only helps the edges (footprint \
             RMSE), so it is worth it for stills and teaching pictures, not for frame rate. ",
            parts.join("; ")
        );
    }
}

fn shaders(rows: &[Row], s: &mut String) {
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
    let _ = write!(
        s,
        "Specialised shaders draw the same picture as the spec's uniform branching \
         (at most {steps:.0} 8-bit step apart over every budget state) and take \
         {lo:.0} to {hi:.0} % off the frame: on a software rasteriser a branch on a \
         uniform is not free, both sides of it run. "
    );
}

fn budgets(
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
    let window = within(&|r| r.window.map(|w| w.median));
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
         uniform branching, {spec} of {n} with specialised shaders, and {window} of {n} \
         in the window, which runs the renderer's default on this driver, {default}",
        n = states.len()
    );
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

/// The paragraph.
pub fn paragraph(
    rows: &[Row],
    floor: Option<f64>,
    per_entity: Option<f64>,
    specialised_default: bool,
) -> String {
    let mut s = String::new();
    density(rows, &mut s);
    specular(rows, &mut s);
    bump(rows, &mut s);
    tessellation(rows, &mut s);
    filtering(rows, &mut s);
    msaa(rows, &mut s);
    shaders(rows, &mut s);
    budgets(rows, floor, per_entity, specialised_default, &mut s);
    s
}
