//! The CSV: one line per row, every measured number.

use crate::row::Row;

fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| format!("{v:.6}"))
}

/// One line per row.
pub fn csv(rows: &[Row]) -> String {
    let mut s = String::from(
        "section,scene,variant,param,width,height,keys,frames,median_ms,p25_ms,p75_ms,p95_ms,\
         max_ms,gpu_ms,systems_us,extract_us,upload_us,cpu_us,submit_us,draw_calls,triangles,\
         budget_ms,window_median_ms,window_p95_ms,window_hud_median_ms,rmse,p99,max_error,pixels,truth,value,note,\
         perf_fragment_pct,perf_raster_other_pct,perf_vertex_pct,perf_driver_pct,perf_lueur_pct\n",
    );
    for r in rows {
        let c = r.cost;
        let e = r.error;
        let fields = [
            r.section.map_or("", |s| s.label()).to_string(),
            quote(&r.scene),
            quote(&r.variant),
            format!("{}", r.param),
            r.size.0.to_string(),
            r.size.1.to_string(),
            quote(&r.keys),
            c.map_or(String::new(), |c| c.frame_ms.frames.to_string()),
            opt(c.map(|c| c.frame_ms.median_ms)),
            opt(c.map(|c| c.frame_ms.p25_ms)),
            opt(c.map(|c| c.frame_ms.p75_ms)),
            opt(c.map(|c| c.frame_ms.p95_ms)),
            opt(c.map(|c| c.frame_ms.max_ms)),
            opt(c.and_then(|c| c.gpu_ms)),
            opt(c.map(|c| c.systems_us)),
            opt(c.map(|c| c.extract_us)),
            opt(c.map(|c| c.upload_us)),
            opt(c.map(|c| c.cpu_us)),
            opt(c.map(|c| c.submit_us)),
            c.map_or(String::new(), |c| c.draw_calls.to_string()),
            r.triangles.map_or(String::new(), |t| t.to_string()),
            opt(r.budget_ms),
            opt(r.window.map(|w| w.median_ms)),
            opt(r.window.map(|w| w.p95_ms)),
            opt(r.window_hud.map(|w| w.median_ms)),
            opt(e.map(|e| e.rmse)),
            opt(e.map(|e| e.p99)),
            opt(e.map(|e| e.max)),
            e.map_or(String::new(), |e| e.pixels.to_string()),
            quote(&r.truth),
            opt(r.value),
            quote(&r.note),
            opt(r.profile.map(|p| p.fragment)),
            opt(r.profile.map(|p| p.raster_other)),
            opt(r.profile.map(|p| p.vertex)),
            opt(r.profile.map(|p| p.driver)),
            opt(r.profile.map(|p| p.app)),
        ];
        s.push_str(&fields.join(","));
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quotes() {
        assert_eq!(quote("a,b"), "\"a,b\"");
        assert_eq!(quote("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(quote("plain"), "plain");
    }
}
