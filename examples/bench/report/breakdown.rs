//! Where the time goes: each budget state's headless frame split by
//! stage and by profile, what the textured states owe to their textures,
//! and the CPU per frame and per extra entity against their budgets.

use std::fmt::Write as _;

use super::{Report, verdict};
use crate::profile::Profile;
use crate::row::{Row, Section};

/// CPU budget of the TP scene per frame (systems + extract + upload), µs.
const CPU_BUDGET_US: f64 = 20.0;

/// CPU budget per extra entity, µs.
const ENTITY_BUDGET_US: f64 = 1.0;

impl Report<'_> {
    /// Where each budget state's headless frame goes.
    pub(super) fn breakdown_table(&self) -> String {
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
    pub(super) fn cause_table(&self) -> String {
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

    pub(super) fn cpu_lines(&self) -> String {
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

    pub(super) fn per_entity_us(&self) -> Option<f64> {
        let e: Vec<&Row> = self.of(Section::Entities).collect();
        let first = e.iter().min_by(|a, b| a.param.total_cmp(&b.param))?;
        let last = e.iter().max_by(|a, b| a.param.total_cmp(&b.param))?;
        let (a, b) = (first.cost?, last.cost?);
        (last.param > first.param).then(|| (b.cpu_us - a.cpu_us) / (last.param - first.param))
    }
}
