//! Turning the rows into the CSV, the Markdown tables, the budget lines
//! printed at the end, and the README section between its markers, with
//! the machine they were measured on.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Duration;

use anyhow::Context as _;
use lueur_gl::DriverInfo;

use crate::measure::{Runs, Spread};
use crate::profile::Profile;
use crate::row::{Row, Section};

/// Scene name of the floor row (clear + overlay, no model).
pub const FLOOR: &str = "clear + axes + light markers only";

/// CPU budget of the TP scene per frame (systems + extract + upload), µs.
const CPU_BUDGET_US: f64 = 20.0;

/// CPU budget per extra entity, µs.
const ENTITY_BUDGET_US: f64 = 1.0;

const START: &str = "<!-- bench:start -->";
const END: &str = "<!-- bench:end -->";

/// Where the numbers were measured.
pub struct Machine {
    /// CPU model.
    pub cpu: String,
    /// Logical cores.
    pub cores: usize,
    /// Memory, GiB.
    pub memory_gib: f64,
    /// GL renderer and version strings.
    pub gl: String,
    /// Kernel release.
    pub kernel: String,
    /// UTC date of the run.
    pub date: String,
    /// Frames per configuration.
    pub runs: Runs,
    /// Wall time of the whole bench.
    pub elapsed: Duration,
    /// One-minute load average before the run.
    pub load_before: f64,
    /// Share of the CPU other processes took during the run.
    pub others: f64,
}

/// The one-minute load average (0 where /proc has none).
pub fn load_average() -> f64 {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse().ok())
        .unwrap_or(0.0)
}

/// CPU time used so far, in clock ticks: by the whole machine, and by
/// this process with its waited-for children (the viewer, perf).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CpuTicks {
    machine_busy: u64,
    own: u64,
}

impl CpuTicks {
    /// Reads /proc (zeros where it is missing).
    pub fn now() -> Self {
        let stat = std::fs::read_to_string("/proc/stat").unwrap_or_default();
        let machine_busy = stat
            .lines()
            .next()
            .map(|l| {
                // user nice system idle iowait irq softirq steal
                let v: Vec<u64> = l
                    .split_whitespace()
                    .skip(1)
                    .filter_map(|x| x.parse().ok())
                    .collect();
                [0, 1, 2, 5, 6, 7].iter().filter_map(|&i| v.get(i)).sum()
            })
            .unwrap_or(0);
        let me = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
        // Fields after the command name's closing parenthesis; utime,
        // stime, cutime, cstime are the 14th to 17th fields overall.
        let own = me
            .rsplit_once(')')
            .map(|(_, rest)| {
                rest.split_whitespace()
                    .skip(11)
                    .take(4)
                    .filter_map(|x| x.parse::<u64>().ok())
                    .sum()
            })
            .unwrap_or(0);
        Self { machine_busy, own }
    }

    /// Share of the machine's CPU that other processes used between
    /// `start` and `self`, over `secs` seconds on `cores` cores.
    pub fn others_since(self, start: Self, secs: f64, cores: usize) -> f64 {
        const TICKS_PER_SEC: f64 = 100.0;
        let busy = self.machine_busy.saturating_sub(start.machine_busy) as f64;
        let own = self.own.saturating_sub(start.own) as f64;
        ((busy - own) / (secs * TICKS_PER_SEC * cores.max(1) as f64)).clamp(0.0, 1.0)
    }
}

fn civil_date(unix_secs: u64) -> String {
    let (y, m, d) = lueur::cli::civil_date(unix_secs);
    format!("{y:04}-{m:02}-{d:02}")
}

impl Machine {
    /// Reads /proc and the driver's strings.
    pub fn probe(
        driver: &DriverInfo,
        runs: Runs,
        elapsed: Duration,
        load_before: f64,
        cpu_at_start: CpuTicks,
    ) -> Self {
        let read = |p: &str| std::fs::read_to_string(p).unwrap_or_default();
        let cpuinfo = read("/proc/cpuinfo");
        let cpu = cpuinfo
            .lines()
            .find(|l| l.starts_with("model name"))
            .and_then(|l| l.split_once(':'))
            .map_or("unknown CPU".to_string(), |(_, v)| v.trim().to_string());
        let memory_gib = read("/proc/meminfo")
            .lines()
            .find(|l| l.starts_with("MemTotal:"))
            .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
            .map_or(0.0, |kib| kib / 1024.0 / 1024.0);
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let others = CpuTicks::now().others_since(cpu_at_start, elapsed.as_secs_f64(), cores);
        Self {
            cpu,
            cores,
            memory_gib,
            gl: format!("{}, OpenGL {}", driver.renderer, driver.version),
            kernel: read("/proc/sys/kernel/osrelease").trim().to_string(),
            date: civil_date(now),
            runs,
            elapsed,
            load_before,
            others,
        }
    }

    fn markdown(&self) -> String {
        format!(
            "- CPU: {} ({} logical cores), {:.0} GiB, Linux {}\n\
             - GL: {}\n\
             - Run: {} (UTC), {} frames timed after {} of warm-up per configuration, \
             the whole bench took {:.1} min; load average {:.2} before it, and other \
             processes took {:.0} % of the CPU while it ran{}\n",
            self.cpu,
            self.cores,
            self.memory_gib,
            self.kernel,
            self.gl,
            self.date,
            self.runs.frames,
            self.runs.warmup,
            self.elapsed.as_secs_f64() / 60.0,
            self.load_before,
            100.0 * self.others,
            if self.others > 0.1 {
                " (**the timings are inflated by that contention: rerun on a quiet machine**)"
            } else {
                ""
            }
        )
    }
}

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
            c.map_or(String::new(), |c| c.frames.to_string()),
            opt(c.map(|c| c.frame_ms.median)),
            opt(c.map(|c| c.frame_ms.p25)),
            opt(c.map(|c| c.frame_ms.p75)),
            opt(c.map(|c| c.frame_ms.p95)),
            opt(c.map(|c| c.frame_ms.max)),
            opt(c.and_then(|c| c.gpu_ms)),
            opt(c.map(|c| c.systems_us)),
            opt(c.map(|c| c.extract_us)),
            opt(c.map(|c| c.upload_us)),
            opt(c.map(|c| c.cpu_us)),
            opt(c.map(|c| c.submit_us)),
            c.map_or(String::new(), |c| c.draw_calls.to_string()),
            r.triangles.map_or(String::new(), |t| t.to_string()),
            opt(r.budget_ms),
            opt(r.window.map(|w| w.median)),
            opt(r.window.map(|w| w.p95)),
            opt(r.window_hud.map(|w| w.median)),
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

fn ms(s: &Spread) -> String {
    format!("{:.2} ({:.2}–{:.2})", s.median, s.p25, s.p75)
}

fn cost_ms(r: &Row) -> String {
    r.cost.map_or("–".into(), |c| match c.gpu_ms {
        Some(g) => format!("{}, GPU {g:.2}", ms(&c.frame_ms)),
        None => ms(&c.frame_ms),
    })
}

fn err3(r: &Row) -> String {
    r.error.map_or("– | – | –".into(), |e| {
        format!("{:.4} | {:.4} | {:.4}", e.rmse, e.p99, e.max)
    })
}

fn verdict(value: f64, budget: f64) -> &'static str {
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
    fn of(&self, section: Section) -> impl Iterator<Item = &Row> + '_ {
        self.rows.iter().filter(move |r| r.section == Some(section))
    }

    fn find(&self, section: Section, scene: &str, variant: &str) -> Option<&Row> {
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
                    w.median,
                    w.p95,
                    verdict(w.median, budget)
                )
            });
            let hud = r
                .window_hud
                .map_or("–".into(), |w| format!("{:.2}", w.median));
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
                c.frame_ms.median,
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
                "- CPU per extra entity (systems + extract + upload, 1 → {} entities): {:.3} µs, budget {ENTITY_BUDGET_US:.0} µs {}; every entity's material and switches go up in one buffer write per frame, bound by range per draw.",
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

    fn density_table(&self) -> String {
        let mut s = String::from(
            "| Model | Segments | Triangles | Gouraud, ms | Gouraud RMSE | p99 | max | Phong, ms | Phong RMSE | p99 | max |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
        );
        let mut seen: Vec<(String, u64)> = Vec::new();
        for r in self.of(Section::Density) {
            let key = (r.scene.clone(), r.param as u64);
            if seen.contains(&key) {
                continue;
            }
            seen.push(key);
            let pick = |v: &str| {
                self.of(Section::Density)
                    .find(|x| x.scene == r.scene && x.param == r.param && x.variant == v)
            };
            let (Some(g), Some(p)) = (pick("gouraud"), pick("phong")) else {
                continue;
            };
            let label = if r.note.contains("subdivisions") {
                format!("{} /patch", r.param)
            } else {
                format!("{}", r.param)
            };
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} |",
                r.scene,
                label,
                r.triangles.unwrap_or(0),
                cost_ms(g),
                err3(g),
                cost_ms(p),
                err3(p)
            );
        }
        s
    }

    fn specular_table(&self) -> String {
        let mut s = String::from(
            "| Phong exponent | Phong, ms | RMSE | Blinn same exponent, ms | RMSE | Best-matching Blinn exponent | ratio | Blinn matched, ms | RMSE | Blinn↔Phong RMSE at the match / same exponent |\n|---|---|---|---|---|---|---|---|---|---|\n",
        );
        for m in self.of(Section::BlinnMatch) {
            let pick = |v: &str| {
                self.of(Section::Specular)
                    .find(|x| x.param == m.param && x.variant == v)
            };
            let (Some(p), Some(bs), Some(bm)) = (
                pick("phong"),
                pick("blinn, same exponent"),
                pick("blinn, matched exponent"),
            ) else {
                continue;
            };
            let best = m.value.unwrap_or(f64::NAN);
            let same = m
                .note
                .rsplit(", ")
                .next()
                .and_then(|t| t.split_whitespace().next())
                .unwrap_or("–");
            let _ = writeln!(
                s,
                "| {} | {} | {:.4} | {} | {:.4} | {:.0} | {:.2} | {} | {:.4} | {:.4} / {} |",
                m.param,
                cost_ms(p),
                p.rmse(),
                cost_ms(bs),
                bs.rmse(),
                best,
                best / m.param,
                cost_ms(bm),
                bm.rmse(),
                m.rmse(),
                same
            );
        }
        s
    }

    fn pair_table(&self, section: Section, a: &str, b: &str, head: &str) -> String {
        let mut s = format!(
            "| {head} | {a}, ms | RMSE | p99 | max | {b}, ms | RMSE | p99 | max |\n|---|---|---|---|---|---|---|---|---|\n"
        );
        let mut scenes: Vec<&str> = Vec::new();
        for r in self.of(section) {
            if !scenes.contains(&r.scene.as_str()) {
                scenes.push(&r.scene);
            }
        }
        for scene in scenes {
            let (Some(x), Some(y)) = (self.find(section, scene, a), self.find(section, scene, b))
            else {
                continue;
            };
            let _ = writeln!(
                s,
                "| {scene} | {} | {} | {} | {} |",
                cost_ms(x),
                err3(x),
                cost_ms(y),
                err3(y)
            );
        }
        s
    }

    fn tess_table(&self) -> String {
        let mut s = String::from(
            "| Mode | Level | Triangles | ms | height RMSE | p99 | max | p99 on screen, px |\n|---|---|---|---|---|---|---|---|\n",
        );
        for r in self.of(Section::Tessellation) {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {:.2} |",
                r.variant,
                r.param,
                r.triangles.unwrap_or(0),
                cost_ms(r),
                err3(r),
                r.value.unwrap_or(f64::NAN)
            );
        }
        s
    }

    fn list_table(&self, section: Section, head: &str) -> String {
        let mut s =
            format!("| Scene | {head} | ms | RMSE | p99 | max |\n|---|---|---|---|---|---|\n");
        for r in self.of(section) {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                r.scene,
                r.variant,
                cost_ms(r),
                err3(r)
            );
        }
        s
    }

    fn entities_table(&self) -> String {
        let mut s = String::from(
            "| Entities | Draw calls | Uniform-buffer writes (bytes) | Frame, ms | systems, µs | extract, µs | upload, µs | systems + extract + upload, µs | draw submission, µs |\n|---|---|---|---|---|---|---|---|---|\n",
        );
        for r in self.of(Section::Entities) {
            let Some(c) = r.cost else { continue };
            let _ = writeln!(
                s,
                "| {} | {} | {} ({}) | {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.0} |",
                r.param,
                c.draw_calls,
                c.uniform_writes,
                c.uniform_bytes,
                ms(&c.frame_ms),
                c.systems_us,
                c.extract_us,
                c.upload_us,
                c.cpu_us,
                c.submit_us
            );
        }
        s
    }

    fn resolution_table(&self) -> String {
        let mut s = String::from(
            "| Scene | Size | Megapixels | Frame, ms | ms per megapixel |\n|---|---|---|---|---|\n",
        );
        for r in self.of(Section::Resolution) {
            let mp = r.param / 1e6;
            let _ = writeln!(
                s,
                "| {} | {} | {:.3} | {} | {:.1} |",
                r.scene,
                r.variant,
                mp,
                cost_ms(r),
                r.ms() / mp
            );
        }
        s
    }

    fn lights_table(&self) -> String {
        let mut s = String::from("| Scene | Lights | Frame, ms |\n|---|---|---|\n");
        for r in self.of(Section::Lights) {
            let _ = writeln!(s, "| {} | {} | {} |", r.scene, r.param, cost_ms(r));
        }
        s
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
        s.push_str("Generated by `cargo run --release --example bench`; see the header of `examples/bench.rs` for what is measured and how.\n\n");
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
            ("Budgets (900×600, vsync off)", self.budget_table()),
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
            ("Scaling: entities (cube grid)", self.entities_table()),
            ("Scaling: resolution", self.resolution_table()),
            ("Scaling: lights", self.lights_table()),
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

    /// The README section: machine, budgets, summary, plot, findings.
    pub fn readme_section(&self, out: &Path) -> String {
        let dir = out.display().to_string();
        let dir = dir.trim_end_matches('/');
        let mut s = String::new();
        let _ = write!(
            s,
            "Regenerated by `cargo build --release --examples && cargo run --release --example bench` \
             ({:.0} minutes on this machine); every table is in ",
            self.machine.elapsed.as_secs_f64() / 60.0
        );
        let _ = writeln!(
            s,
            "[`{dir}/results.md`]({dir}/results.md), every number in [`{dir}/results.csv`]({dir}/results.csv).\n"
        );
        s.push_str(&self.machine.markdown());
        s.push_str(&self.notes_md());
        let _ = write!(
            s,
            "\n{}\n{}\n![Cost against error, one panel per knob; filled points are on the Pareto front]({dir}/pareto.svg)\n\n{}\n",
            self.budget_table(),
            self.cpu_lines(),
            self.findings()
        );
        s
    }

    /// One line per budget state, for the terminal.
    pub fn budget_lines(&self) -> String {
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
                .map_or("     –".to_string(), |w| format!("{:6.2}", w.median));
            let _ = writeln!(
                s,
                "{:<34} {:>6.1} {} {:>9.2}  {}",
                r.scene,
                b,
                w,
                headless,
                if headless <= b && r.window.is_none_or(|w| w.median <= b) {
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
        crate::findings::paragraph(
            self.rows,
            self.floor_ms(),
            self.per_entity_us(),
            self.specialised_default,
        )
    }
}

/// Replaces the README's text between the bench markers (adding a
/// `## Measurements` section at the end if they are missing).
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_and_quotes() {
        assert_eq!(civil_date(0), "1970-01-01");
        assert_eq!(civil_date(1_781_273_045), "2026-06-12");
        assert_eq!(quote("a,b"), "\"a,b\"");
        assert_eq!(quote("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(quote("plain"), "plain");
    }
}
