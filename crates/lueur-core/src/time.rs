//! Frame time as a value. Systems read `delta_secs`; the front doors set
//! it from a clock (window) or from `--dt` (headless, tests), so every
//! motion is per second and never per frame.

use serde::Serialize;

/// Time of the current frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Time {
    /// Seconds since the previous frame.
    pub delta_secs: f64,
    /// Seconds since the start, for reports only (never sent to a shader).
    pub elapsed_secs: f64,
    /// Frames stepped so far.
    pub frame: u64,
}

/// The longest step, in seconds (about 32 years): every rate times a
/// step, and the elapsed time of a million of them, stay finite.
pub const MAX_STEP_SECS: f64 = 1e9;

impl Time {
    /// Starts a new frame that lasts `delta_secs`. Negative or non-finite
    /// steps (a clock going backwards, a bad `--dt`) count as zero, longer
    /// ones as [`MAX_STEP_SECS`].
    pub fn advance(&mut self, delta_secs: f64) {
        let dt = if delta_secs.is_finite() {
            delta_secs.clamp(0.0, MAX_STEP_SECS)
        } else {
            0.0
        };
        self.delta_secs = dt;
        self.elapsed_secs += dt;
        self.frame += 1;
    }
}

/// Adds `rate × dt` to a periodic quantity kept in `[0, period)`.
///
/// Accumulating in f64 and wrapping every step keeps the value small, so a
/// run of 10⁹ seconds is exactly as precise as the first second.
pub fn wrap_add(value: f64, rate: f64, dt: f64, period: f64) -> f64 {
    let next = (value + rate * dt).rem_euclid(period);
    // rem_euclid may round up to exactly `period` for tiny negative inputs.
    if next >= period { 0.0 } else { next }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_steps_count_as_zero() {
        let mut t = Time::default();
        t.advance(f64::NAN);
        t.advance(-1.0);
        t.advance(f64::INFINITY);
        assert_eq!(t.elapsed_secs, 0.0);
        assert_eq!(t.frame, 3);
    }

    #[test]
    fn a_huge_step_counts_as_the_longest_and_time_stays_finite() {
        let mut t = Time::default();
        for _ in 0..1000 {
            t.advance(1e308);
        }
        assert_eq!(t.delta_secs, MAX_STEP_SECS);
        assert_eq!(t.elapsed_secs, 1000.0 * MAX_STEP_SECS);
        let angle = wrap_add(0.0, 1e6, t.delta_secs, std::f64::consts::TAU);
        assert!((0.0..std::f64::consts::TAU).contains(&angle));
    }

    #[test]
    fn wrap_add_stays_in_range() {
        assert_eq!(wrap_add(0.9, 0.2, 1.0, 1.0), 0.10000000000000009);
        assert_eq!(wrap_add(0.0, 0.1, 1e9, 1.0), 0.0);
        let v = wrap_add(0.0, -1e-17, 1.0, 1.0);
        assert!((0.0..1.0).contains(&v));
        let big = wrap_add(0.25, 0.1, 1e7 + 0.5, 1.0);
        assert!((big - 0.3).abs() < 1e-6, "{big}");
    }
}
