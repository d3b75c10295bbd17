//! The Pareto plot: median frame time against error, one panel per knob.
//! Points that share a ground truth are compared with each other only;
//! among them, the ones no other point beats on both cost and error (the
//! Pareto front) are filled, the dominated ones hollow.

use std::path::Path;

use plotters::prelude::*;

use crate::row::{Row, Section};

struct Point {
    x: f64,
    y: f64,
    group: String,
    front: bool,
}

struct Series {
    name: String,
    points: Vec<Point>,
}

struct Panel {
    title: &'static str,
    y_desc: &'static str,
    series: Vec<Series>,
    /// Join each series' points (a sweep); otherwise points only.
    lines: bool,
}

/// Which rows go in a panel, how they are grouped into lines (`series`)
/// and which of them share a ground truth (`group`).
fn panel(
    rows: &[Row],
    section: Section,
    title: &'static str,
    y_desc: &'static str,
    series: impl Fn(&Row) -> String,
    group: impl Fn(&Row) -> String,
) -> Panel {
    let mut out: Vec<Series> = Vec::new();
    for r in rows.iter().filter(|r| r.section == Some(section)) {
        let (x, y) = (r.ms(), r.rmse());
        if !(x.is_finite() && y.is_finite() && y > 0.0) {
            continue;
        }
        let name = series(r);
        let p = Point {
            x,
            y,
            group: group(r),
            front: false,
        };
        match out.iter_mut().find(|s| s.name == name) {
            Some(s) => s.points.push(p),
            None => out.push(Series {
                name,
                points: vec![p],
            }),
        }
    }
    let all: Vec<(f64, f64, String)> = out
        .iter()
        .flat_map(|s| s.points.iter().map(|p| (p.x, p.y, p.group.clone())))
        .collect();
    for s in &mut out {
        for p in &mut s.points {
            p.front = !all
                .iter()
                .any(|(x, y, g)| *g == p.group && *x <= p.x && *y <= p.y && (*x < p.x || *y < p.y));
        }
    }
    Panel {
        title,
        y_desc,
        series: out,
        lines: true,
    }
}

fn panels(rows: &[Row]) -> Vec<Panel> {
    let scene = |r: &Row| r.scene.clone();
    vec![
        panel(
            rows,
            Section::Density,
            "Gouraud vs Phong, 8 → 256 segments",
            "RMSE (linear RGB)",
            |r| format!("{} {}", r.scene, r.variant),
            scene,
        ),
        panel(
            rows,
            Section::Specular,
            "Phong → Blinn same → Blinn matched exponent",
            "RMSE (linear RGB)",
            |r| format!("Phong exponent {}", r.param),
            |r| format!("{}", r.param),
        ),
        Panel {
            lines: false,
            ..panel(
                rows,
                Section::Bump,
                "Bump: simplified vs tangent space, 10 scenes",
                "RMSE (linear RGB)",
                |r| r.variant.clone(),
                scene,
            )
        },
        panel(
            rows,
            Section::Tessellation,
            "Terrain tessellation, level 1 → 64",
            "height RMSE (world units)",
            |r| r.variant.clone(),
            scene,
        ),
        panel(
            rows,
            Section::Filtering,
            "Texture filtering: nearest, linear, trilinear",
            "RMSE (linear RGB)",
            scene,
            scene,
        ),
        panel(
            rows,
            Section::Msaa,
            "MSAA off, 2×, 4×, 8×",
            "RMSE (linear RGB)",
            scene,
            scene,
        ),
    ]
}

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if lo.is_finite() { (lo, hi) } else { (0.1, 1.0) }
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

fn draw(path: &Path, rows: &[Row]) -> DrawResult {
    let root = SVGBackend::new(path, (1500, 1000)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((2, 3));
    for (area, p) in areas.iter().zip(panels(rows)) {
        let pts = || p.series.iter().flat_map(|s| s.points.iter());
        let (x0, x1) = bounds(pts().map(|q| q.x));
        let (y0, y1) = bounds(pts().map(|q| q.y));
        let pad = (x1 - x0).max(0.1) * 0.08;
        // At least a decade tall, with room above the points for the legend.
        let (y0, y1) = (y0 / 1.5, (y1 * 4.0).max(y0 * 10.0));
        let mut chart = ChartBuilder::on(area)
            .caption(p.title, ("sans-serif", 17))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(62)
            .build_cartesian_2d((x0 - pad).max(0.0)..x1 + pad, (y0..y1).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("median frame time, ms")
            .y_desc(p.y_desc)
            .y_labels(8)
            .y_label_formatter(&|v| {
                if *v >= 0.1 {
                    format!("{v:.2}")
                } else {
                    format!("{v:.1e}")
                }
            })
            .draw()?;
        for (i, s) in p.series.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            let line = if p.lines { s.points.len() } else { 0 };
            chart
                .draw_series(LineSeries::new(
                    s.points.iter().take(line).map(|q| (q.x, q.y)),
                    color.stroke_width(1),
                ))?
                .label(s.name.clone())
                .legend(move |(x, y)| Circle::new((x, y), 4, color.filled()));
            chart.draw_series(s.points.iter().map(|q| {
                let style = if q.front {
                    color.filled()
                } else {
                    color.stroke_width(1)
                };
                Circle::new((q.x, q.y), 4, style)
            }))?;
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 11))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
    }
    root.present()?;
    Ok(())
}

/// Writes the plot as SVG.
pub fn pareto(path: &Path, rows: &[Row]) -> anyhow::Result<()> {
    draw(path, rows).map_err(|e| anyhow::anyhow!("cannot draw {}: {e}", path.display()))
}
