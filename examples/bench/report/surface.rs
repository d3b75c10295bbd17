//! 4× in the window both ways, lueur's multisampled buffer against the
//! window's multisampled surface, and which of the two the viewer should
//! keep on this driver.

use std::fmt::Write as _;

use super::Report;
use crate::plan::budget_states;
use crate::row::Section;

impl Report<'_> {
    /// 4× in the window both ways: lueur's multisampled buffer resolved
    /// into the window (the default), and the window's own multisampled
    /// framebuffer resolved by the window system (`--msaa-surface`).
    pub(super) fn surface_table(&self) -> String {
        let mut s = String::from(
            "4× in the window both ways: lueur's multisampled buffer resolved into the window \
             (what the viewer does by default) and a multisampled window framebuffer that the \
             window system resolves when it shows the frame (`--msaa-surface`, the way the \
             course's program draws). Median ms, best of the rounds.\n\n\
             | State | lueur's buffer | window's surface | faster |\n|---|---|---|---|\n",
        );
        let mut faster = [0usize; 2];
        let mut changes = Vec::new();
        for state in budget_states() {
            let Some(buffer) = self
                .find(Section::Floor, state.name, "lueur 4×")
                .and_then(|r| r.window)
            else {
                continue;
            };
            let Some(surface) = self
                .find(Section::Floor, state.name, crate::sections::floor::SURFACE)
                .and_then(|r| r.window)
            else {
                continue;
            };
            let surface_wins = surface.median_ms < buffer.median_ms;
            faster[usize::from(surface_wins)] += 1;
            changes.push((surface.median_ms - buffer.median_ms) / buffer.median_ms);
            let _ = writeln!(
                s,
                "| {} | {:.2} | {:.2} | {} ({:+.0} %) |",
                state.name,
                buffer.median_ms,
                surface.median_ms,
                if surface_wins { "surface" } else { "buffer" },
                100.0 * (surface.median_ms - buffer.median_ms) / buffer.median_ms
            );
        }
        if faster == [0, 0] {
            return String::new();
        }
        changes.sort_by(f64::total_cmp);
        let median = changes[changes.len() / 2];
        let _ = writeln!(
            s,
            "\nlueur's buffer is faster in {} of {} states and the window's surface in {}, by a median of {:+.0} % for the surface; {}",
            faster[0],
            faster[0] + faster[1],
            faster[1],
            100.0 * median,
            surface_verdict(median)
        );
        s
    }
}

/// Which way of drawing 4× into a window the viewer should keep, given the
/// median relative change of the window's surface against lueur's buffer:
/// a change within the run-to-run noise of two cores under llvmpipe
/// (±10 %) keeps the buffer, which draws the headless picture and lets F8
/// change the samples.
fn surface_verdict(median: f64) -> &'static str {
    if median <= -SURFACE_NOISE {
        "the surface is the faster here: pass `--msaa-surface` on this driver."
    } else if median < SURFACE_NOISE {
        "that is within this machine's run-to-run noise, so the viewer keeps its buffer, which draws the headless picture and lets F8 change the samples."
    } else {
        "the viewer's buffer (its default) is the faster here."
    }
}

/// Run-to-run spread of a frame's median on two cores under llvmpipe.
const SURFACE_NOISE: f64 = 0.10;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_s_surface_is_kept_only_when_it_is_faster_beyond_the_noise() {
        assert!(surface_verdict(-0.25).contains("pass `--msaa-surface`"));
        assert!(surface_verdict(-0.08).contains("keeps its buffer"));
        assert!(surface_verdict(0.0).contains("keeps its buffer"));
        assert!(surface_verdict(0.09).contains("keeps its buffer"));
        assert!(surface_verdict(0.3).contains("is the faster here"));
        assert!(!surface_verdict(0.3).contains("--msaa-surface"));
    }
}
