//! The budget tables and lines: each state by shader mode against its
//! budget, each state against its floor (1× and 4×, headless and in the
//! window), and the lines printed on the terminal at the end.

use std::fmt::Write as _;

use super::{Report, cost_ms, verdict};
use crate::plan::{FLOOR_MARGIN, budget_states};
use crate::row::{Row, Section};

impl Report<'_> {
    fn mode_header(&self, specialised: bool) -> &'static str {
        if specialised == self.specialised_default {
            " (the renderer's default here)"
        } else {
            ""
        }
    }

    /// The budget table.
    pub(super) fn budget_table(&self) -> String {
        let mut s = format!(
            "| State | Keys | Budget, ms | Window (viewer, Xvfb, `--no-hud`), median (p95) | Window with the panel | Headless, uniform branching (the spec's way){}, median (p25–p75) | Headless, specialised shaders{} | Specialised = uniform picture |\n\
             |---|---|---|---|---|---|---|---|\n",
            self.mode_header(false),
            self.mode_header(true)
        );
        for r in self.of(Section::Budget).filter(|r| r.budget_ms.is_some()) {
            let budget = r.budget_ms.unwrap_or(f64::NAN);
            let window = r.window.map_or("–".into(), |w| {
                format!(
                    "{:.2} ({:.2}) {}",
                    w.median_ms,
                    w.p95_ms,
                    verdict(w.median_ms, budget)
                )
            });
            let hud = r
                .window_hud
                .map_or("–".into(), |w| format!("{:.2}", w.median_ms));
            let spec = self.specialised(&r.scene);
            let spec_ms = spec.map_or("–".into(), |x| {
                format!("{} {}", cost_ms(x), verdict(x.ms(), budget))
            });
            let same = spec.and_then(|x| x.value).map_or("–".into(), |v| {
                if v <= 1.0 {
                    format!("yes ({v:.0} step)")
                } else {
                    format!("**no** ({v:.0} steps)")
                }
            });
            let _ = writeln!(
                s,
                "| {} | `{}` | {:.1} | {} | {} | {} {} | {} | {} |",
                r.scene,
                if r.keys.is_empty() { " " } else { &r.keys },
                budget,
                window,
                hud,
                cost_ms(r),
                verdict(r.ms(), budget),
                spec_ms,
                same
            );
        }
        s
    }

    /// lueur's row and its floor's of a budget state in the floor section.
    fn floor_pair(&self, scene: &str, samples: u32) -> Option<(&Row, &Row)> {
        let suffix = if samples > 1 { " 4×" } else { "" };
        Some((
            self.find(Section::Floor, scene, &format!("lueur{suffix}"))?,
            self.find(Section::Floor, scene, &format!("floor{suffix}"))?,
        ))
    }

    /// Each budget state's verdicts against the floor: `(state, samples,
    /// window, frame ms, floor ms, budget ms)`, headless and window, 1×
    /// and 4×, where measured.
    pub(super) fn floor_verdicts(&self) -> Vec<(&'static str, u32, bool, f64, f64, f64)> {
        let mut v = Vec::new();
        for state in budget_states() {
            for samples in [1, 4] {
                let Some((lueur, floor)) = self.floor_pair(state.name, samples) else {
                    continue;
                };
                let in_window = |r: &Row| r.window.map(|w| w.median_ms);
                for (window, frame, under) in [
                    (false, Some(lueur.ms()), Some(floor.ms())),
                    (true, in_window(lueur), in_window(floor)),
                ] {
                    let (Some(frame), Some(under)) = (frame, under) else {
                        continue;
                    };
                    let budget = if samples > 1 {
                        state.msaa_budget_ms
                    } else {
                        state.budget_with_floor(Some(under))
                    };
                    v.push((state.name, samples, window, frame, under, budget));
                }
            }
        }
        v
    }

    /// The budget states against their floor and their budgets.
    pub(super) fn floor_table(&self) -> String {
        let verdicts = self.floor_verdicts();
        if verdicts.is_empty() {
            return String::new();
        }
        let mut s = format!(
            "Each state is drawn by lueur and by its floor: the same meshes and colour textures \
             with a fragment shader that writes only the texel (`--floor`), and for the terrain \
             the same triangles from the CPU grid, without tessellation shaders (`--terrain-mesh \
             grid`). Cells: lueur / floor, ms (median), the ratio, the verdict. Budgets without \
             multisampling: the larger of half the course program's frame with multisampling \
             refused and {FLOOR_MARGIN} × lueur's floor measured in the same place; with 4×, half \
             the course program's frame as it ships (4×), and the last columns give lueur's 4× \
             frame over the course program's (headless / window). The CPU column is systems + \
             extract + upload per frame, headless.\n\n\
             | State | Budget, ms | Headless | Window (Xvfb, `--no-hud`) | Budget 4×, ms | Headless 4× | Window 4× | 4× / course 4× | CPU, µs |\n\
             |---|---|---|---|---|---|---|---|---|\n"
        );
        let cell = |name: &str, samples: u32, window: bool| {
            verdicts
                .iter()
                .find(|x| x.0 == name && x.1 == samples && x.2 == window)
                .map_or("–".into(), |&(_, _, _, frame, under, budget)| {
                    format!(
                        "{frame:.2} / {under:.2} ({:.1}×) {}",
                        frame / under,
                        verdict(frame, budget)
                    )
                })
        };
        for state in budget_states() {
            let Some((lueur, _)) = self.floor_pair(state.name, 1) else {
                continue;
            };
            let budget = format!("{:.2} or {FLOOR_MARGIN} × floor", state.budget_ms);
            let ratio = |window: bool| {
                verdicts
                    .iter()
                    .find(|x| x.0 == state.name && x.1 == 4 && x.2 == window)
                    .map_or("–".into(), |x| {
                        format!("{:.2}", x.3 / state.course_msaa_ms)
                    })
            };
            let _ = writeln!(
                s,
                "| {} | {budget} | {} | {} | {:.2} | {} | {} | {} / {} | {:.1} |",
                state.name,
                cell(state.name, 1, false),
                cell(state.name, 1, true),
                state.msaa_budget_ms,
                cell(state.name, 4, false),
                cell(state.name, 4, true),
                ratio(false),
                ratio(true),
                lueur.cost.map_or(f64::NAN, |c| c.cpu_us)
            );
        }
        let count = |samples: u32, window: bool| {
            let of: Vec<_> = verdicts
                .iter()
                .filter(|x| x.1 == samples && x.2 == window)
                .collect();
            let met = of.iter().filter(|x| x.3 <= x.5).count();
            format!("{met} of {}", of.len())
        };
        let _ = writeln!(
            s,
            "\nWithin budget: headless {}, window {}; with 4× multisampling headless {}, window {}.",
            count(1, false),
            count(1, true),
            count(4, false),
            count(4, true)
        );
        s
    }

    /// One line per budget state, for the terminal: against the floor
    /// when the floor section ran.
    pub fn budget_lines(&self) -> String {
        let verdicts = self.floor_verdicts();
        if !verdicts.is_empty() {
            let mut s = String::from(
                "state                             samples  where      ms   floor  ratio  budget\n",
            );
            for (name, samples, window, frame, under, budget) in verdicts {
                let _ = writeln!(
                    s,
                    "{name:<34} {samples}×  {:<8} {frame:6.2} {under:6.2} {:5.1}× {budget:6.2}  {}",
                    if window { "window" } else { "headless" },
                    frame / under,
                    if frame <= budget { "ok" } else { "over" }
                );
            }
            return s;
        }
        let mut s = format!(
            "state                               budget   window  headless ({})\n",
            if self.specialised_default {
                "specialised, the default here"
            } else {
                "uniform, the default here"
            }
        );
        for r in self.of(Section::Budget).filter(|r| r.budget_ms.is_some()) {
            let b = r.budget_ms.unwrap_or(f64::NAN);
            let headless = self.default_mode(r).ms();
            let w = r
                .window
                .map_or("     –".to_string(), |w| format!("{:6.2}", w.median_ms));
            let _ = writeln!(
                s,
                "{:<34} {:>6.1} {} {:>9.2}  {}",
                r.scene,
                b,
                w,
                headless,
                if headless <= b && r.window.is_none_or(|w| w.median_ms <= b) {
                    "ok"
                } else {
                    "over"
                }
            );
        }
        s
    }
}
