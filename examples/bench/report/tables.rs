//! The knob and scaling tables of the report.

use std::fmt::Write as _;

use super::{Report, cost_ms, err3, ms};
use crate::row::Section;

impl Report<'_> {
    pub fn density_table(&self) -> String {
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

    pub fn srgb_table(&self) -> String {
        let mut s = String::from(
            "| State | Course's look, ms | sRGB-correct, ms | cost | RMSE between the looks | p99 | max |\n|---|---|---|---|---|---|---|\n",
        );
        for c in self.of(Section::Srgb).filter(|r| r.variant == "course") {
            let Some(x) = self.find(Section::Srgb, &c.scene, "srgb") else {
                continue;
            };
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:+.0} % | {} |",
                c.scene,
                cost_ms(c),
                cost_ms(x),
                100.0 * (x.ms() / c.ms() - 1.0),
                err3(x)
            );
        }
        s
    }

    pub fn specular_table(&self) -> String {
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

    pub fn pair_table(&self, section: Section, a: &str, b: &str, head: &str) -> String {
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

    pub fn tess_table(&self) -> String {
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

    pub fn list_table(&self, section: Section, head: &str) -> String {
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

    pub fn entities_table(&self) -> String {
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

    pub fn resolution_table(&self) -> String {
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

    pub fn lights_table(&self) -> String {
        let mut s = String::from("| Scene | Lights | Frame, ms |\n|---|---|---|\n");
        for r in self.of(Section::Lights) {
            let _ = writeln!(s, "| {} | {} | {} |", r.scene, r.param, cost_ms(r));
        }
        s
    }
}
