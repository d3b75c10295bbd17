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

/// The rows no cheaper row beats on error, cheapest first.
fn front(mut points: Vec<&Row>) -> Vec<&Row> {
    points.retain(|r| r.ms().is_finite() && r.rmse().is_finite());
    points.sort_by(|a, b| a.ms().total_cmp(&b.ms()));
    let mut best = f64::INFINITY;
    points
        .into_iter()
        .filter(|r| {
            let keep = r.rmse() < best;
            best = best.min(r.rmse());
            keep
        })
        .collect()
}

fn density(rows: &[Row], s: &mut String) {
    let mut parts = Vec::new();
    let mut scenes: Vec<&str> = Vec::new();
    for r in of(rows, Section::Density) {
        if !scenes.contains(&r.scene.as_str()) {
            scenes.push(&r.scene);
        }
    }
    let (mut gouraud_then_phong, mut phong_only, mut models) = (0, 0, 0);
    for scene in scenes {
        let f = front(
            of(rows, Section::Density)
                .filter(|r| r.scene == scene)
                .collect(),
        );
        let Some(first) = f.first() else { continue };
        let unit = if first.note.contains("subdivisions") {
            "subdivisions"
        } else {
            "segments"
        };
        // Runs of the same shading along the front.
        let mut runs: Vec<Vec<&Row>> = Vec::new();
        for r in f {
            match runs.last_mut() {
                Some(run) if run[0].variant == r.variant => run.push(r),
                _ => runs.push(vec![r]),
            }
        }
        let text: Vec<String> = runs
            .iter()
            .map(|run| {
                let (a, b) = (run[0], run[run.len() - 1]);
                let name = if a.variant == "gouraud" {
                    "Gouraud"
                } else {
                    "Phong"
                };
                if run.len() == 1 {
                    format!(
                        "{name} at {} {unit} ({:.1} ms, RMSE {:.4})",
                        a.param,
                        a.ms(),
                        a.rmse()
                    )
                } else {
                    format!(
                        "{name} at {}–{} {unit} ({:.1}–{:.1} ms, RMSE {:.4}–{:.4})",
                        a.param,
                        b.param,
                        a.ms(),
                        b.ms(),
                        a.rmse(),
                        b.rmse()
                    )
                }
            })
            .collect();
        models += 1;
        let kinds: Vec<&str> = runs.iter().map(|r| r[0].variant.as_str()).collect();
        if kinds == ["gouraud", "phong"] {
            gouraud_then_phong += 1;
        }
        if kinds == ["phong"] {
            phong_only += 1;
        }
        parts.push(format!("on the {scene}, {}", text.join(", then ")));
    }
    if parts.is_empty() {
        return;
    }
    let verdict = if gouraud_then_phong == models {
        "so on this rasteriser a denser Gouraud mesh is the cheaper way to moderate \
         accuracy, and per-fragment lighting is worth its cost only for the last factor"
    } else if phong_only == models {
        "so per-fragment lighting is the better buy at every cost"
    } else {
        "so which shading is the better buy depends on the model and the accuracy wanted"
    };
    let _ = write!(
        s,
        "Gouraud vs Phong, the cheapest way to each error (the Pareto front): {}; {verdict}. ",
        parts.join("; ")
    );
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

fn filtering(rows: &[Row], s: &mut String) {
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

fn msaa(rows: &[Row], s: &mut String) {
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

fn srgb(rows: &[Row], s: &mut String) {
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
    srgb(rows, &mut s);
    shaders(rows, &mut s);
    budgets(rows, floor, per_entity, specialised_default, &mut s);
    s
}
