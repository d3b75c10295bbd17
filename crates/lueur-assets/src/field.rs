//! A square-or-rectangular grid of `f64` samples that wraps around at its
//! edges, used for height fields and intermediate masks.
//!
//! Row 0 is the top of the image, as in PNG; the wrap-around reads make a
//! field behave as one period of an infinite, tiling pattern. Pure data: no
//! image encoding, no randomness.

/// A `width × height` grid of samples, row-major, row 0 at the top.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Field {
    width: usize,
    height: usize,
    data: Vec<f64>,
}

impl Field {
    /// A field whose sample at column `x`, row `y` is `f(x, y)`.
    pub(crate) fn from_fn(
        width: usize,
        height: usize,
        mut f: impl FnMut(usize, usize) -> f64,
    ) -> Self {
        let mut data = Vec::with_capacity(width * height);
        for y in 0..height {
            for x in 0..width {
                data.push(f(x, y));
            }
        }
        Self {
            width,
            height,
            data,
        }
    }

    /// A field filled with `value`.
    pub(crate) fn filled(width: usize, height: usize, value: f64) -> Self {
        Self {
            width,
            height,
            data: vec![value; width * height],
        }
    }

    /// Number of columns.
    pub(crate) fn width(&self) -> usize {
        self.width
    }

    /// Number of rows.
    pub(crate) fn height(&self) -> usize {
        self.height
    }

    /// The sample at column `x`, row `y` (both in range).
    pub(crate) fn get(&self, x: usize, y: usize) -> f64 {
        self.data[y * self.width + x]
    }

    /// A mutable reference to the sample at column `x`, row `y`, wrapped
    /// into range, so shapes can be splatted across the texture's edges.
    pub(crate) fn at_mut_wrapped(&mut self, x: i64, y: i64) -> &mut f64 {
        let xw = x.rem_euclid(self.width as i64) as usize;
        let yw = y.rem_euclid(self.height as i64) as usize;
        &mut self.data[yw * self.width + xw]
    }

    /// The sample at column `x`, row `y`, wrapped into range.
    pub(crate) fn get_wrapped(&self, x: i64, y: i64) -> f64 {
        let xw = x.rem_euclid(self.width as i64) as usize;
        let yw = y.rem_euclid(self.height as i64) as usize;
        self.data[yw * self.width + xw]
    }

    /// The smallest and largest sample.
    pub(crate) fn min_max(&self) -> (f64, f64) {
        self.data
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            })
    }

    /// The same field rescaled so its minimum is 0 and its maximum 1 (all
    /// zeros if it is constant).
    pub(crate) fn normalized(&self) -> Self {
        let (lo, hi) = self.min_max();
        let span = hi - lo;
        let data = if span > 0.0 {
            self.data.iter().map(|v| (v - lo) / span).collect()
        } else {
            vec![0.0; self.data.len()]
        };
        Self {
            width: self.width,
            height: self.height,
            data,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapped_reads_continue_the_field() {
        let f = Field::from_fn(4, 3, |x, y| (10 * y + x) as f64);
        assert_eq!(f.get_wrapped(-1, 0), 3.0);
        assert_eq!(f.get_wrapped(4, -1), 20.0);
        assert_eq!(f.get_wrapped(5, 7), 11.0);
    }

    #[test]
    fn normalized_spans_zero_to_one() {
        let f = Field::from_fn(8, 8, |x, y| x as f64 * 3.0 - y as f64).normalized();
        assert_eq!(f.min_max(), (0.0, 1.0));
        assert_eq!(Field::filled(2, 2, 5.0).normalized().min_max(), (0.0, 0.0));
    }
}
