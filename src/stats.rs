//! Frame-time statistics: the line the viewer prints for `--stats`, the
//! same numbers in `--print-state`'s `frame_times`, and the line read
//! back. The bench times its frames with this type and reads the viewer's
//! from its state report, so the two cannot disagree on a percentile.

use std::fmt;
use std::str::FromStr;

/// Frame-time statistics in milliseconds (all zero: nothing measured).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FrameStats {
    /// Frames measured.
    pub frames: usize,
    /// Median.
    pub median_ms: f64,
    /// 25th percentile.
    pub p25_ms: f64,
    /// 75th percentile.
    pub p75_ms: f64,
    /// 95th percentile.
    pub p95_ms: f64,
    /// Maximum.
    pub max_ms: f64,
}

impl FrameStats {
    /// Statistics of a list of durations in seconds (`None` if empty).
    /// A percentile is the sample nearest its rank, not an interpolation.
    pub fn of(samples_secs: &[f64]) -> Option<Self> {
        if samples_secs.is_empty() {
            return None;
        }
        let mut v: Vec<f64> = samples_secs.iter().map(|s| s * 1e3).collect();
        v.sort_by(f64::total_cmp);
        let pick = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
        Some(Self {
            frames: v.len(),
            median_ms: pick(0.5),
            p25_ms: pick(0.25),
            p75_ms: pick(0.75),
            p95_ms: pick(0.95),
            max_ms: v[v.len() - 1],
        })
    }
}

/// The names of the printed fields, in order.
const FIELDS: [&str; 6] = ["frames:", "median:", "p25:", "p75:", "p95:", "max:"];

impl fmt::Display for FrameStats {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "frames: {}  median: {:.3} ms  p25: {:.3} ms  p75: {:.3} ms  p95: {:.3} ms  max: {:.3} ms",
            self.frames, self.median_ms, self.p25_ms, self.p75_ms, self.p95_ms, self.max_ms
        )
    }
}

impl FromStr for FrameStats {
    type Err = String;

    /// Reads the line [`Display`](fmt::Display) writes.
    fn from_str(line: &str) -> Result<Self, String> {
        let field = |name: &str| -> Result<f64, String> {
            let at = line
                .find(name)
                .ok_or_else(|| format!("`{line}`: no `{name}`"))?;
            let value = line[at + name.len()..].split_whitespace().next();
            value
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| format!("`{line}`: `{name}` is not followed by a number"))
        };
        let [frames, median_ms, p25_ms, p75_ms, p95_ms, max_ms] = FIELDS.map(field);
        let frames = frames?;
        if frames < 1.0 || frames.fract() != 0.0 {
            return Err(format!("`{line}`: {frames} frames"));
        }
        Ok(Self {
            frames: frames as usize,
            median_ms: median_ms?,
            p25_ms: p25_ms?,
            p75_ms: p75_ms?,
            p95_ms: p95_ms?,
            max_ms: max_ms?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_pick_percentiles() {
        let s = FrameStats::of(&[0.001, 0.002, 0.003, 0.004, 0.010]).unwrap();
        assert_eq!(s.frames, 5);
        assert!((s.median_ms - 3.0).abs() < 1e-9);
        assert!((s.p25_ms - 2.0).abs() < 1e-9 && (s.p75_ms - 4.0).abs() < 1e-9);
        assert!((s.max_ms - 10.0).abs() < 1e-9);
        assert!(FrameStats::of(&[]).is_none());
    }

    #[test]
    fn the_printed_line_reads_back() {
        let s = FrameStats::of(&[0.0125, 0.0131, 0.0129, 0.0258, 0.0439]).unwrap();
        let line = s.to_string();
        assert!(line.starts_with("frames: 5  median: 13.100 ms"), "{line}");
        let back: FrameStats = format!("viewer: {line}").parse().unwrap();
        assert_eq!(back.frames, 5);
        for (a, b) in [
            (back.median_ms, s.median_ms),
            (back.p25_ms, s.p25_ms),
            (back.p75_ms, s.p75_ms),
            (back.p95_ms, s.p95_ms),
            (back.max_ms, s.max_ms),
        ] {
            assert!((a - b).abs() <= 5e-4, "{a} {b}");
        }
        let e = "frames: 5  median: 1.0 ms"
            .parse::<FrameStats>()
            .unwrap_err();
        assert!(e.contains("p25:"), "{e}");
        assert!("viewer: error: no display".parse::<FrameStats>().is_err());
    }
}
