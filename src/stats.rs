//! Frame-time statistics: the viewer's `--stats` line and the bench's
//! timings.

/// Frame-time statistics in milliseconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameStats {
    /// Frames measured.
    pub frames: usize,
    /// Median.
    pub median_ms: f64,
    /// 95th percentile.
    pub p95_ms: f64,
    /// Maximum.
    pub max_ms: f64,
}

impl FrameStats {
    /// Statistics of a list of durations in seconds (`None` if empty).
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
            p95_ms: pick(0.95),
            max_ms: v[v.len() - 1],
        })
    }
}

impl std::fmt::Display for FrameStats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "frames: {}  median: {:.3} ms  p95: {:.3} ms  max: {:.3} ms",
            self.frames, self.median_ms, self.p95_ms, self.max_ms
        )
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
        assert!((s.max_ms - 10.0).abs() < 1e-9);
        assert!(FrameStats::of(&[]).is_none());
    }
}
