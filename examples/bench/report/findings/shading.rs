//! The findings on the lighting models: Gouraud against Phong along mesh
//! density (the Pareto front of cost and error), Phong against Blinn
//! specular, and the spec's bump simplification against tangent space.

use std::fmt::Write as _;

use super::{of, pct};
use crate::row::{Row, Section};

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

pub(super) fn density(rows: &[Row], s: &mut String) {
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

pub(super) fn specular(rows: &[Row], s: &mut String) {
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

pub(super) fn bump(rows: &[Row], s: &mut String) {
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
