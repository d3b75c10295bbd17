//! The class section's table and lines: the wall time of the class and
//! of each submission graded, the peak memory of each process, at each
//! number of processes, and what a class of 200 would take.

use std::fmt::Write as _;

use super::Report;
use crate::row::{Row, Section};
use crate::sections::{CLASS_LIMITS, WHOLE};

/// The class the estimate is for.
const LARGE_CLASS: f64 = 200.0;

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn largest(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NAN, f64::max)
}

impl Report<'_> {
    /// The processes measured, each with its rows of submissions and its
    /// whole-class row.
    fn class_runs(&self) -> Vec<(u32, Vec<&Row>, &Row)> {
        let mut runs = Vec::new();
        for whole in self.of(Section::Class).filter(|r| r.scene == WHOLE) {
            let students = self
                .of(Section::Class)
                .filter(|r| r.scene != WHOLE && r.param == whole.param)
                .collect();
            runs.push((whole.param as u32, students, whole));
        }
        runs
    }

    /// What a class of 200 like this one takes at `processes`, minutes.
    fn large_class_minutes(&self, whole: &Row) -> Option<f64> {
        let n: f64 = whole.note.split_whitespace().next()?.parse().ok()?;
        Some(whole.value? * LARGE_CLASS / n / 60.0)
    }

    /// The class table, empty when the section did not run.
    pub fn class_table(&self) -> String {
        let runs = self.class_runs();
        if runs.is_empty() {
            return String::new();
        }
        let mut s = format!(
            "A generated class ({}) graded by the `check` binary, one process per submission, \
             Mesa's shader cache off in each (every student's shaders are new to the driver); \
             limits {:.0} s and {} MiB. Times are wall-clock seconds, memory the peak resident \
             set of each process.\n\n\
             | Processes | Class, s | Graded: per submission, median (max), s | Stopped at a limit | Peak memory per process, median (max), MiB | 200 students, min |\n\
             |---|---|---|---|---|---|\n",
            runs[0].2.note,
            CLASS_LIMITS.time.as_secs_f64(),
            CLASS_LIMITS.memory_bytes >> 20,
        );
        for (processes, students, whole) in &runs {
            let graded: Vec<f64> = students
                .iter()
                .filter(|r| r.note == "graded")
                .filter_map(|r| r.value)
                .collect();
            let stopped: Vec<String> = ["timed out", "out of memory", "crashed"]
                .iter()
                .map(|l| (l, students.iter().filter(|r| r.note == *l).count()))
                .filter(|(_, n)| *n > 0)
                .map(|(l, n)| format!("{n} {l}"))
                .collect();
            let peaks: Vec<f64> = students.iter().filter_map(|r| r.peak_mib).collect();
            let _ = writeln!(
                s,
                "| {processes} | {:.0} | {:.1} ({:.1}) | {} | {:.0} ({:.0}) | {} |",
                whole.value.unwrap_or(f64::NAN),
                median(graded.clone()),
                largest(&graded),
                if stopped.is_empty() {
                    "none".to_string()
                } else {
                    stopped.join(", ")
                },
                median(peaks.clone()),
                largest(&peaks),
                self.large_class_minutes(whole)
                    .map_or("–".into(), |m| format!("{m:.0}")),
            );
        }
        s
    }

    /// One line for the measurements page: the class at the most
    /// processes measured and what 200 students would take.
    pub fn class_line(&self) -> String {
        let runs = self.class_runs();
        let Some((processes, _, whole)) = runs.iter().max_by_key(|r| r.0) else {
            return String::new();
        };
        let minutes = self.large_class_minutes(whole).unwrap_or(f64::NAN);
        let one = runs
            .iter()
            .find(|r| r.0 == 1)
            .and_then(|r| r.2.value)
            .map_or(String::new(), |v| format!(" ({v:.0} s at 1)"));
        format!(
            "- A class of {} graded at {processes} processes in {:.0} s{one}; a class of 200 like it would take {minutes:.0} minutes on this machine.\n",
            whole.note,
            whole.value.unwrap_or(f64::NAN),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_median_and_the_largest_skip_nothing() {
        assert_eq!(median(vec![3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(vec![4.0, 1.0, 2.0, 3.0]), 2.5);
        assert!(median(vec![]).is_nan());
        assert_eq!(largest(&[1.0, 5.0, 2.0]), 5.0);
    }
}
