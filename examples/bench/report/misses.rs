//! Where each missed budget's time goes, from the floor section's rows:
//! the frame split into the empty frame (clear, axes, light markers, the
//! resolve with 4×, the present in a window), what the state's floor adds
//! to it (its triangles and texels) and what lueur's lighting adds to the
//! floor, with the part that would have to give for the budget.

use std::fmt::Write as _;

use super::Report;
use crate::row::{Row, Section};
use crate::sections::floor::EMPTY;

/// What keeps a frame over its budget.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cause {
    /// The frame with nothing to shade is over the budget by itself.
    Empty,
    /// The state's floor (no lighting) is over the budget.
    Floor,
    /// The floor fits; the lighting above it does not.
    Lighting,
}

impl Cause {
    /// Which part is over, from the frame's three levels.
    pub fn of(empty: f64, floor: f64, budget: f64) -> Self {
        if empty >= budget {
            Self::Empty
        } else if floor >= budget {
            Self::Floor
        } else {
            Self::Lighting
        }
    }
}

/// One missed budget, split.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Miss {
    pub state: &'static str,
    pub samples: u32,
    pub window: bool,
    pub frame: f64,
    pub budget: f64,
    pub empty: f64,
    pub floor: f64,
}

impl Miss {
    /// The floor and the empty frame as parts of this frame: measured
    /// apart, noise can put a floor above its frame (a Gouraud state's
    /// lighting is next to nothing), so each is capped by the level above.
    fn levels(&self) -> (f64, f64) {
        let floor = self.floor.min(self.frame);
        (self.empty.min(floor), floor)
    }

    pub fn cause(&self) -> Cause {
        let (empty, floor) = self.levels();
        Cause::of(empty, floor, self.budget)
    }

    /// What would have to give, in words, with the numbers.
    pub fn need(&self) -> String {
        let (empty, floor) = self.levels();
        let lighting = self.frame - floor;
        match self.cause() {
            Cause::Empty => format!(
                "the empty frame alone is {:.2} ms over ({})",
                empty - self.budget,
                if self.samples > 1 {
                    "clearing and resolving four samples a pixel"
                } else {
                    "clear, axes and present"
                }
            ),
            Cause::Floor => format!(
                "the floor alone is {:.2} ms over: its triangles and texels, before any lighting",
                floor - self.budget
            ),
            Cause::Lighting => {
                let room = self.budget - floor;
                format!(
                    "lighting in {room:.2} ms instead of {lighting:.2} ({:.1}× less)",
                    lighting / room
                )
            }
        }
    }
}

/// What each kind of miss would take next.
const NEXT_STEPS: &[(Cause, &str)] = &[
    (
        Cause::Empty,
        "Over with nothing to shade: with 4×, llvmpipe clears four samples a pixel and \
         resolves them in a full-screen draw that fetches all four, both bound by memory; \
         scissoring the clear and the resolve to the rectangle something is drawn in saves at \
         most the part of the frame outside it, which the TP's axes and light markers leave \
         small. A hardware resolve (a real GPU) is the next step.",
    ),
    (
        Cause::Floor,
        "Over with the floor alone: the state's triangles and texels drawn with a shader that \
         only samples already cost more than the budget; with 4×, llvmpipe shades every \
         rasterised fragment before its depth test, so what remains is the fragments drawn, \
         not their lighting.",
    ),
    (
        Cause::Lighting,
        "Over in the lighting: the fragment shaders' arithmetic (a `pow` per light and the \
         normalisations, with bump mapping a second texture and two more) and, for the states \
         that discard dark texels, the depth pass, which samples the colour texture once more. \
         The blocks are already read once per vertex (flat inputs) and a solid's depth pass \
         takes its front faces first; the next step would be sampling the colour texture once, \
         the depth pass keeping its texel for the shading pass in a target of its own.",
    ),
];

impl Report<'_> {
    /// The empty frame measured where `window` says, at `samples`.
    fn empty_ms(&self, samples: u32, window: bool) -> Option<f64> {
        let label = if samples > 1 { "lueur 4×" } else { "lueur" };
        let r: &Row = self.find(Section::Floor, EMPTY, label)?;
        if window {
            r.window.map(|w| w.median_ms)
        } else {
            r.cost.map(|c| c.frame_ms.median_ms)
        }
    }

    /// Every missed budget of the floor section, split.
    pub fn misses(&self) -> Vec<Miss> {
        self.floor_verdicts()
            .into_iter()
            .filter(|v| v.3 > v.5)
            .filter_map(|(state, samples, window, frame, floor, budget)| {
                Some(Miss {
                    state,
                    samples,
                    window,
                    frame,
                    budget,
                    empty: self.empty_ms(samples, window)?,
                    floor,
                })
            })
            .collect()
    }

    /// The table of the missed budgets and what each would need.
    pub fn miss_table(&self) -> String {
        let misses = self.misses();
        if misses.is_empty() {
            return String::new();
        }
        let mut s = String::from(
            "Each missed budget of the table above, split: the empty frame (clear, axes, light \
             markers; with 4× the clear and resolve of the four-sample buffers; in a window the \
             present), what the state's floor adds to it (its triangles and texels) and what \
             lueur's lighting adds to the floor; the fragment share is perf's, headless, for the \
             state's specialised shaders.\n\n\
             | State | Where | Frame / budget, ms | Empty frame, ms | Floor adds, ms | Lighting adds, ms | perf: fragment shaders | What would have to give |\n\
             |---|---|---|---|---|---|---|---|\n",
        );
        for m in &misses {
            let share = self
                .specialised(m.state)
                .and_then(|r| r.profile)
                .map_or("–".into(), |p| format!("{:.0} %", p.fragment));
            let (empty, floor) = m.levels();
            let _ = writeln!(
                s,
                "| {} | {}{} | {:.2} / {:.2} | {:.2} | {:.2} | {:.2} | {share} | {} |",
                m.state,
                if m.window { "window" } else { "headless" },
                if m.samples > 1 { ", 4×" } else { "" },
                m.frame,
                m.budget,
                empty,
                floor - empty,
                m.frame - floor,
                m.need()
            );
        }
        let count = |c: Cause| misses.iter().filter(|m| m.cause() == c).count();
        let _ = writeln!(
            s,
            "\nOf {} misses, {} are over with nothing to shade, {} with the floor alone, and {} in \
             the lighting above a floor that fits.",
            misses.len(),
            count(Cause::Empty),
            count(Cause::Floor),
            count(Cause::Lighting)
        );
        for (cause, next) in NEXT_STEPS {
            if count(*cause) > 0 {
                let _ = writeln!(s, "\n- {next}");
            }
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn miss(frame: f64, budget: f64, empty: f64, floor: f64, samples: u32) -> Miss {
        Miss {
            state: "s",
            samples,
            window: false,
            frame,
            budget,
            empty,
            floor,
        }
    }

    #[test]
    fn a_miss_names_the_part_over_its_budget() {
        assert_eq!(Cause::of(3.7, 5.0, 3.4), Cause::Empty);
        assert_eq!(Cause::of(0.5, 2.0, 1.1), Cause::Floor);
        assert_eq!(Cause::of(0.5, 1.2, 4.0), Cause::Lighting);
        let m = miss(6.0, 4.0, 0.5, 1.5, 1);
        assert_eq!(m.need(), "lighting in 2.50 ms instead of 4.50 (1.8× less)");
        let m = miss(9.0, 3.36, 3.7, 6.0, 4);
        assert_eq!(
            m.need(),
            "the empty frame alone is 0.34 ms over (clearing and resolving four samples a pixel)"
        );
        let m = miss(2.5, 2.38, 1.0, 2.4, 4);
        assert_eq!(
            m.need(),
            "the floor alone is 0.02 ms over: its triangles and texels, before any lighting"
        );
        // A floor measured above its frame counts as the frame.
        let m = miss(1.35, 1.3, 0.79, 1.71, 1);
        assert_eq!(m.levels(), (0.79, 1.35));
        assert_eq!(m.cause(), Cause::Floor);
    }
}
