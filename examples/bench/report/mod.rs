//! Turning the rows into the CSV, the Markdown tables, the budget lines
//! printed at the end, and the section of `docs/measurements.md` between
//! its markers, with the machine they were measured on.

mod class;
mod csv;
mod findings;
mod machine;
mod misses;
mod plot;
mod tables;

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Context as _;

use crate::plan::{FLOOR_MARGIN, budget_states};
use crate::profile::Profile;
use crate::row::{Row, Section};
use lueur::stats::FrameStats;

pub use csv::csv;
pub use machine::{CpuTicks, Machine, load_average};
pub use plot::pareto;

pub const FLOOR: &str = "clear + axes + light markers only";

/// CPU budget of the TP scene per frame (systems + extract + upload), µs.
const CPU_BUDGET_US: f64 = 20.0;

/// CPU budget per extra entity, µs.
const ENTITY_BUDGET_US: f64 = 1.0;

const START: &str = "<!-- bench:start -->";
const END: &str = "<!-- bench:end -->";

pub fn ms(s: &FrameStats) -> String {
    format!("{:.2} ({:.2}–{:.2})", s.median_ms, s.p25_ms, s.p75_ms)
}

pub fn cost_ms(r: &Row) -> String {
    r.cost.map_or("–".into(), |c| match c.gpu_ms {
        Some(g) => format!("{}, GPU {g:.2}", ms(&c.frame_ms)),
        None => ms(&c.frame_ms),
    })
}

pub fn err3(r: &Row) -> String {
    r.error.map_or("– | – | –".into(), |e| {
        format!(
            "{:.4} | {:.4} | {:.4}",
            e.error.rmse, e.error.p99, e.error.max
        )
    })
}

pub fn verdict(value: f64, budget: f64) -> &'static str {
    if value <= budget { "✅" } else { "❌" }
}

/// Everything the bench measured, ready to write.
pub struct Report<'a> {
    /// The machine.
    pub machine: &'a Machine,
    /// Every row.
    pub rows: &'a [Row],
    /// Things the reader must know (skipped parts, stale binaries).
    pub notes: &'a [String],
    /// A smoke run.
    pub quick: bool,
    /// The renderer's default on this driver is the specialised shaders.
    pub specialised_default: bool,
}

impl Report<'_> {
    pub fn of(&self, section: Section) -> impl Iterator<Item = &Row> + '_ {
        self.rows.iter().filter(move |r| r.section == Some(section))
    }

    pub fn find(&self, section: Section, scene: &str, variant: &str) -> Option<&Row> {
        self.of(section)
            .find(|r| r.scene == scene && r.variant == variant)
    }

    fn floor_ms(&self) -> Option<f64> {
        self.of(Section::Budget)
            .find(|r| r.scene == FLOOR)
            .map(Row::ms)
    }

    fn specialised(&self, scene: &str) -> Option<&Row> {
        self.of(Section::ShaderMode).find(|r| r.scene == scene)
    }

    /// The headless row of a budget state in the renderer's default mode.
    fn default_mode<'r>(&'r self, uniform: &'r Row) -> &'r Row {
        if self.specialised_default {
            self.specialised(&uniform.scene).unwrap_or(uniform)
        } else {
            uniform
        }
    }

    fn mode_header(&self, specialised: bool) -> &'static str {
        if specialised == self.specialised_default {
            " (the renderer's default here)"
        } else {
            ""
        }
    }

    /// The budget table.
    fn budget_table(&self) -> String {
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
    fn floor_verdicts(&self) -> Vec<(&'static str, u32, bool, f64, f64, f64)> {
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
    fn floor_table(&self) -> String {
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

    /// 4× in the window both ways: lueur's multisampled buffer resolved
    /// into the window (the default), and the window's own multisampled
    /// framebuffer resolved by the window system (`--msaa-surface`).
    fn surface_table(&self) -> String {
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

    /// Where each budget state's headless frame goes.
    fn breakdown_table(&self) -> String {
        let floor = self.floor_ms().unwrap_or(f64::NAN);
        let mut s = format!(
            "Floor of every state (clear, axes, light markers, no model): {floor:.2} ms. \
             The perf columns are shares of the CPU samples taken while the state was drawn \
             (uniform shaders / specialised shaders); llvmpipe shades fragments in JIT code on \
             its rasteriser threads and runs vertex and tessellation shaders, also JIT, on the \
             calling thread.\n\n\
             | State | Headless, ms | Triangles | systems / extract / upload, µs | draw submission, µs | perf: fragment shaders | perf: rasteriser, other | perf: vertex + tessellation shaders | perf: GL driver | perf: lueur | Saved by specialised shaders, ms |\n\
             |---|---|---|---|---|---|---|---|---|---|---|\n"
        );
        let pct = |u: Option<&Row>, s: Option<&Row>, f: fn(&Profile) -> f64| {
            let v = |r: Option<&Row>| {
                r.and_then(|r| r.profile)
                    .map_or("–".to_string(), |p| format!("{:.0} %", f(&p)))
            };
            format!("{} / {}", v(u), v(s))
        };
        for r in self.of(Section::Budget).filter(|r| r.budget_ms.is_some()) {
            let Some(c) = r.cost else { continue };
            let spec = self.specialised(&r.scene);
            let saved = spec.map_or("–".into(), |x| {
                let d = r.ms() - x.ms();
                format!("{d:.2} ({:.0} %)", 100.0 * d / r.ms())
            });
            let _ = writeln!(
                s,
                "| {} | {:.2} | {} | {:.1} / {:.1} / {:.1} | {:.0} | {} | {} | {} | {} | {} | {} |",
                r.scene,
                c.frame_ms.median_ms,
                r.triangles.unwrap_or(0),
                c.systems_us,
                c.extract_us,
                c.upload_us,
                c.submit_us,
                pct(Some(r), spec, |p| p.fragment),
                pct(Some(r), spec, |p| p.raster_other),
                pct(Some(r), spec, |p| p.vertex),
                pct(Some(r), spec, |p| p.driver),
                pct(Some(r), spec, |p| p.app),
                saved
            );
        }
        s
    }

    /// What the textured states owe to their textures.
    fn cause_table(&self) -> String {
        let mut s = String::from(
            "| State | Default mode, ms | Without the discard of dark texels (a different picture), ms | Trilinear instead of linear filtering, ms |\n|---|---|---|---|\n",
        );
        let mut any = false;
        for r in self.of(Section::Budget).filter(|r| r.budget_ms.is_some()) {
            let pick = |v: &str| self.find(Section::Cause, &r.scene, v);
            let (Some(d), Some(f)) = (
                pick("without the discard of dark texels"),
                pick("trilinear instead of linear filtering"),
            ) else {
                continue;
            };
            any = true;
            let base = self.default_mode(r).ms();
            let delta = |x: &Row| format!("{:.2} ({:+.2})", x.ms(), x.ms() - base);
            let _ = writeln!(
                s,
                "| {} | {base:.2} | {} | {} |",
                r.scene,
                delta(d),
                delta(f)
            );
        }
        if any { s } else { String::new() }
    }

    fn cpu_lines(&self) -> String {
        let mut s = String::new();
        if let Some(c) = self
            .find(Section::Budget, "Phong cube", "uniform")
            .and_then(|r| r.cost)
        {
            let _ = writeln!(
                s,
                "- CPU per frame of the TP scene (Phong cube): systems {:.1} µs + extract {:.1} µs + upload {:.1} µs = {:.1} µs (median of the per-frame sum), budget {CPU_BUDGET_US:.0} µs {}; handing the draws to the driver takes another {:.0} µs.",
                c.systems_us,
                c.extract_us,
                c.upload_us,
                c.cpu_us,
                verdict(c.cpu_us, CPU_BUDGET_US),
                c.submit_us
            );
        }
        if let Some(per) = self.per_entity_us() {
            let _ = writeln!(
                s,
                "- CPU per extra entity (systems + extract + upload, 1 → {} entities): {:.3} µs, budget {ENTITY_BUDGET_US:.0} µs {}; every entity's material and switches go up in one buffer write, in the frames where they change, bound by range per draw.",
                self.max_entities(),
                per,
                verdict(per, ENTITY_BUDGET_US)
            );
        }
        s
    }

    fn max_entities(&self) -> usize {
        self.of(Section::Entities)
            .map(|r| r.param as usize)
            .max()
            .unwrap_or(0)
    }

    fn per_entity_us(&self) -> Option<f64> {
        let e: Vec<&Row> = self.of(Section::Entities).collect();
        let first = e.iter().min_by(|a, b| a.param.total_cmp(&b.param))?;
        let last = e.iter().max_by(|a, b| a.param.total_cmp(&b.param))?;
        let (a, b) = (first.cost?, last.cost?);
        (last.param > first.param).then(|| (b.cpu_us - a.cpu_us) / (last.param - first.param))
    }

    fn notes_md(&self) -> String {
        let mut seen: Vec<&str> = Vec::new();
        for n in self.notes {
            if !seen.contains(&n.as_str()) {
                seen.push(n);
            }
        }
        seen.iter().map(|n| format!("- {n}\n")).collect()
    }

    /// Every table.
    pub fn markdown(&self) -> String {
        let mut s = String::from("# lueur bench results\n\n");
        if self.quick {
            s.push_str(
                "**Smoke run (`--quick`): few frames and short sweeps; not for quoting.**\n\n",
            );
        }
        s.push_str("Generated by `cargo run --release --example bench`; see the header of `examples/bench/main.rs` for what is measured and how.\n\n");
        s.push_str(&self.machine.markdown());
        let _ = writeln!(
            s,
            "- The knob and scaling sections run the renderer's default shaders on this driver: {}.",
            if self.specialised_default {
                "specialised variants"
            } else {
                "uniform branching"
            }
        );
        s.push_str(&self.notes_md());
        let sections = [
            (
                "Budgets against the floor (900×600, vsync off)",
                self.floor_table(),
            ),
            (
                "4× in the window: lueur's buffer or the window's",
                self.surface_table(),
            ),
            ("What the missed budgets would need", self.miss_table()),
            (
                "Budgets by shader mode (900×600, vsync off)",
                self.budget_table(),
            ),
            ("Where the time goes (headless)", self.breakdown_table()),
            (
                "What the textured states owe to their textures",
                self.cause_table(),
            ),
            ("CPU per frame", self.cpu_lines()),
            ("Gouraud vs Phong across mesh density", self.density_table()),
            ("Phong vs Blinn specular (TP sphere)", self.specular_table()),
            (
                "Bump mapping: the spec's simplification vs tangent space",
                self.pair_table(Section::Bump, "simplified", "tangent-space", "Scene"),
            ),
            ("Terrain tessellation", self.tess_table()),
            (
                "Texture filtering",
                self.list_table(Section::Filtering, "Filter"),
            ),
            ("MSAA", self.list_table(Section::Msaa, "Samples")),
            (
                "sRGB-correct lighting against the course's look",
                self.srgb_table(),
            ),
            ("Scaling: entities (cube grid)", self.entities_table()),
            ("Scaling: resolution", self.resolution_table()),
            ("Scaling: lights", self.lights_table()),
            ("Grading a class", self.class_table()),
        ];
        for (title, table) in sections {
            let _ = write!(s, "\n## {title}\n\n{table}");
        }
        let _ = write!(s, "\n## What it shows\n\n{}\n", self.findings());
        let truths = self
            .rows
            .iter()
            .filter_map(|r| Some((r.section?.label(), r.truth.as_str())))
            .filter(|(_, t)| !t.is_empty())
            .fold(Vec::<(&str, &str)>::new(), |mut v, x| {
                if !v.contains(&x) {
                    v.push(x);
                }
                v
            });
        s.push_str("\n## Ground truths\n\n");
        for (section, truth) in truths {
            let _ = writeln!(s, "- {section}: {truth}");
        }
        s
    }

    /// The measurements page's section: machine, budgets, summary, plot,
    /// findings. `out` is named as given, from the repository's root; the
    /// links climb out of `docs/` first.
    pub fn readme_section(&self, out: &Path) -> String {
        let dir = out.display().to_string();
        let dir = dir.trim_end_matches('/');
        let link = Path::new("..").join(dir).display().to_string();
        let mut s = String::new();
        let _ = write!(
            s,
            "Regenerated by `cargo build --release --examples && cargo run --release --example bench` \
             ({:.0} minutes on this machine); every table is in ",
            self.machine.elapsed.as_secs_f64() / 60.0
        );
        let _ = writeln!(
            s,
            "[`{dir}/results.md`]({link}/results.md), every number in [`{dir}/results.csv`]({link}/results.csv).\n"
        );
        s.push_str(&self.machine.markdown());
        s.push_str(&self.notes_md());
        let _ = write!(
            s,
            "\n{}\n{}\n{}\n{}\n{}{}\n![Cost against error, one panel per knob; filled points are on the Pareto front]({link}/pareto.svg)\n\n{}\n",
            self.floor_table(),
            self.surface_table(),
            self.miss_table(),
            self.budget_table(),
            self.cpu_lines(),
            self.class_line(),
            self.findings()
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

    /// What the numbers say, from the numbers.
    fn findings(&self) -> String {
        findings::paragraph(
            self.rows,
            self.floor_ms(),
            self.per_entity_us(),
            self.specialised_default,
        )
    }
}

/// Replaces the measurements page's text between the bench markers
/// (adding a `## Measurements` section at the end if they are missing).
pub fn update_readme(path: &Path, section: &str) -> anyhow::Result<()> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let body = format!("{START}\n{section}{END}");
    let new = match (text.find(START), text.find(END)) {
        (Some(a), Some(b)) if a < b => format!("{}{body}{}", &text[..a], &text[b + END.len()..]),
        _ => format!("{}\n## Measurements\n\n{body}\n", text.trim_end()),
    };
    std::fs::write(path, new).with_context(|| format!("cannot write {}", path.display()))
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
