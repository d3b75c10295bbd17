//! Phong vs Blinn specular, and the Blinn exponent that matches a Phong
//! one.

use lueur_core::Material;
use lueur_core::settings::{ModelKind, Specular};

use crate::context::{Bench, set_shininess, set_state, swap_mesh};
use lueur::picture::{Comparison, ErrorStats, Expected, compare};

use crate::measure::{self, measure, read, render_float, supersampled, target};
use crate::plan::{SIZE, SUPERSAMPLING, model_keys};
use crate::row::{Row, Section};

/// Phong vs Blinn on the TP sphere for a sweep of exponents: the cost of
/// each, their error against Phong specular on the dense sphere with 4×4
/// supersampling, and the Blinn exponent whose picture is nearest the
/// Phong picture (golden-section search on its logarithm).
pub fn specular(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    let ft = measure::float_target(&b.app, w, h)?;
    let model = ModelKind::Sphere;
    let keys = format!("{} x", model_keys(model));
    let dense = b.dense_mesh(model)?;
    for &s in &b.plan.exponents.clone() {
        let original = swap_mesh(&mut b.app, model, dense)?;
        set_state(&mut b.app, &keys)?;
        set_shininess(&mut b.app, s)?;
        let truth = supersampled(&mut b.app, w, h, SUPERSAMPLING)?;
        let interior = truth.interior()?;
        swap_mesh(&mut b.app, model, original)?;
        b.tick(&format!("specular {s} ground truth"));

        set_state(&mut b.app, &keys)?;
        let phong = Expected::masked(&render_float(&mut b.app, &ft)?, &truth.interior_mask())?;
        b.app.res.settings.specular = Specular::Blinn;
        let mut distance = |e: f32| -> anyhow::Result<f64> {
            set_shininess(&mut b.app, e)?;
            Ok(compare(&render_float(&mut b.app, &ft)?, &phong, 0.0)?
                .error
                .rmse)
        };
        let (best, best_rmse) =
            golden_section((s * 0.5).ln(), (s * 16.0).ln(), b.plan.search_steps, |x| {
                distance(x.exp())
            })?;
        let best = best.exp();
        let same_rmse = distance(s)?;
        b.rows.push(Row {
            param: f64::from(s),
            size: SIZE,
            value: Some(f64::from(best)),
            error: Some(Comparison {
                error: ErrorStats {
                    rmse: best_rmse,
                    ..ErrorStats::default()
                },
                ..Comparison::default()
            }),
            truth: "RMSE between the Blinn and the Phong picture (same mesh, float)".into(),
            note: format!(
                "best Blinn exponent {:.0} = {:.2} × Phong's; RMSE to Phong {:.4} there, {:.4} at the same exponent",
                best,
                best / s,
                best_rmse,
                same_rmse
            ),
            ..Row::new(Section::BlinnMatch, model.label(), "blinn")
        });
        b.tick(&format!("specular {s} search"));

        for (variant, extra, exponent) in [
            ("phong", "", s),
            ("blinn, same exponent", " r", s),
            ("blinn, matched exponent", " r", best),
        ] {
            set_state(&mut b.app, &format!("{keys}{extra}"))?;
            set_shininess(&mut b.app, exponent)?;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            let error = compare(&read(&b.app, &t)?, &interior, 0.0)?;
            b.rows.push(Row {
                param: f64::from(s),
                keys: format!("{keys}{extra}"),
                size: SIZE,
                cost: Some(cost),
                error: Some(error),
                value: Some(f64::from(exponent)),
                note: "exponent used".into(),
                truth: "Phong specular, 1024-segment sphere, 4×4 supersampled; interior pixels off occlusion edges"
                    .into(),
                ..Row::new(Section::Specular, model.label(), variant)
            });
            b.tick(&format!("specular {s} {variant}"));
        }
    }
    set_shininess(&mut b.app, Material::default().shininess)?;
    t.delete(&b.gl());
    ft.delete(&b.gl());
    Ok(())
}

/// Minimises `f` on `[lo, hi]`; returns the best point and its value.
fn golden_section(
    mut lo: f32,
    mut hi: f32,
    steps: usize,
    mut f: impl FnMut(f32) -> anyhow::Result<f64>,
) -> anyhow::Result<(f32, f64)> {
    let ratio = (5f32.sqrt() - 1.0) / 2.0;
    let mut a = hi - ratio * (hi - lo);
    let mut c = lo + ratio * (hi - lo);
    let (mut fa, mut fc) = (f(a)?, f(c)?);
    for _ in 0..steps {
        if fa < fc {
            hi = c;
            c = a;
            fc = fa;
            a = hi - ratio * (hi - lo);
            fa = f(a)?;
        } else {
            lo = a;
            a = c;
            fa = fc;
            c = lo + ratio * (hi - lo);
            fc = f(c)?;
        }
    }
    Ok(if fa < fc { (a, fa) } else { (c, fc) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn golden_section_finds_a_parabola_minimum() {
        let (x, fx) =
            golden_section(0.0, 4.0, 30, |x| Ok(f64::from((x - 1.3) * (x - 1.3)))).unwrap();
        assert!((x - 1.3).abs() < 1e-3 && fx < 1e-6);
    }
}
