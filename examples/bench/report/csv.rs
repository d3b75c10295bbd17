//! The CSV: one line per row, every measured number; an unmeasured value
//! is an empty cell, and the other numbers have six decimals.

use anyhow::Context as _;
use serde::{Serialize, Serializer};

use crate::row::Row;

/// A value printed with six decimals, or an empty cell.
struct Fixed(Option<f64>);

impl Serialize for Fixed {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            Some(v) => s.serialize_str(&format!("{v:.6}")),
            None => s.serialize_none(),
        }
    }
}

/// One line of the CSV; the field names are its header.
#[derive(Serialize)]
struct Line<'a> {
    section: &'a str,
    scene: &'a str,
    variant: &'a str,
    param: String,
    width: u32,
    height: u32,
    keys: &'a str,
    frames: Option<usize>,
    median_ms: Fixed,
    p25_ms: Fixed,
    p75_ms: Fixed,
    p95_ms: Fixed,
    max_ms: Fixed,
    gpu_ms: Fixed,
    systems_us: Fixed,
    extract_us: Fixed,
    upload_us: Fixed,
    cpu_us: Fixed,
    submit_us: Fixed,
    draw_calls: Option<u32>,
    triangles: Option<u64>,
    budget_ms: Fixed,
    window_median_ms: Fixed,
    window_p95_ms: Fixed,
    window_hud_median_ms: Fixed,
    rmse: Fixed,
    p99: Fixed,
    max_error: Fixed,
    pixels: Option<usize>,
    truth: &'a str,
    value: Fixed,
    note: &'a str,
    perf_fragment_pct: Fixed,
    perf_raster_other_pct: Fixed,
    perf_vertex_pct: Fixed,
    perf_driver_pct: Fixed,
    perf_lueur_pct: Fixed,
    peak_mib: Fixed,
}

impl<'a> Line<'a> {
    fn of(r: &'a Row) -> Self {
        let (c, e, p) = (r.cost, r.error, r.profile);
        let cost = |f: fn(&crate::measure::Cost) -> f64| Fixed(c.as_ref().map(f));
        let perf = |f: fn(&crate::profile::Profile) -> f64| Fixed(p.as_ref().map(f));
        Self {
            section: r.section.map_or("", |s| s.label()),
            scene: &r.scene,
            variant: &r.variant,
            param: r.param.to_string(),
            width: r.size.0,
            height: r.size.1,
            keys: &r.keys,
            frames: c.map(|c| c.frame_ms.frames),
            median_ms: cost(|c| c.frame_ms.median_ms),
            p25_ms: cost(|c| c.frame_ms.p25_ms),
            p75_ms: cost(|c| c.frame_ms.p75_ms),
            p95_ms: cost(|c| c.frame_ms.p95_ms),
            max_ms: cost(|c| c.frame_ms.max_ms),
            gpu_ms: Fixed(c.and_then(|c| c.gpu_ms)),
            systems_us: cost(|c| c.systems_us),
            extract_us: cost(|c| c.extract_us),
            upload_us: cost(|c| c.upload_us),
            cpu_us: cost(|c| c.cpu_us),
            submit_us: cost(|c| c.submit_us),
            draw_calls: c.map(|c| c.draw_calls),
            triangles: r.triangles,
            budget_ms: Fixed(r.budget_ms),
            window_median_ms: Fixed(r.window.map(|w| w.median_ms)),
            window_p95_ms: Fixed(r.window.map(|w| w.p95_ms)),
            window_hud_median_ms: Fixed(r.window_hud.map(|w| w.median_ms)),
            rmse: Fixed(e.map(|e| e.error.rmse)),
            p99: Fixed(e.map(|e| e.error.p99)),
            max_error: Fixed(e.map(|e| e.error.max)),
            pixels: e.map(|e| e.pixels),
            truth: &r.truth,
            value: Fixed(r.value),
            note: &r.note,
            perf_fragment_pct: perf(|p| p.fragment),
            perf_raster_other_pct: perf(|p| p.raster_other),
            perf_vertex_pct: perf(|p| p.vertex),
            perf_driver_pct: perf(|p| p.driver),
            perf_lueur_pct: perf(|p| p.app),
            peak_mib: Fixed(r.peak_mib),
        }
    }
}

/// A header line, then one line per row.
pub fn csv(rows: &[Row]) -> anyhow::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(Line::of(r)).context("CSV line")?;
    }
    let bytes = w.into_inner().context("CSV")?;
    String::from_utf8(bytes).context("CSV text")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::row::Section;

    #[test]
    fn rows_read_back_with_their_quotes_and_empty_cells() {
        let rows = [
            Row {
                keys: "m m".into(),
                value: Some(1.5),
                note: "say \"x\", then y".into(),
                ..Row::new(Section::Density, "sphere, dense", "phong")
            },
            Row::new(Section::Lights, "plain", "8 lights"),
        ];
        let text = csv(&rows).unwrap();
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let header = reader.headers().unwrap().clone();
        assert_eq!(header.len(), 38);
        assert_eq!(&header[0], "section");
        assert_eq!(&header[36], "perf_lueur_pct");
        assert_eq!(&header[37], "peak_mib");
        let lines: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
        assert_eq!(lines.len(), 2);
        let cell = |line: &csv::StringRecord, name: &str| {
            let at = header.iter().position(|h| h == name).unwrap();
            line[at].to_string()
        };
        assert_eq!(cell(&lines[0], "section"), "density");
        assert_eq!(cell(&lines[0], "scene"), "sphere, dense");
        assert_eq!(cell(&lines[0], "note"), "say \"x\", then y");
        assert_eq!(cell(&lines[0], "value"), "1.500000");
        assert_eq!(cell(&lines[0], "median_ms"), "");
        assert_eq!(cell(&lines[1], "frames"), "");
        assert_eq!(cell(&lines[1], "param"), "0");
    }
}
