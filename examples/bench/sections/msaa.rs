//! Multisampling against a supersampled ground truth.

use crate::context::{Bench, set_state};
use lueur::picture::{Expected, Picture, compare};

use crate::measure::{measure, read, supersampled, target};
use crate::plan::{SIZE, SUPERSAMPLING};
use crate::row::{Row, Section};

/// No MSAA, 2×, 4× and 8× (as far as the driver goes), against the same
/// scene 4×4 supersampled; footprint pixels, where the edges are.
pub fn msaa(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let max = b.app.renderer.limits().max_samples;
    for (scene, keys) in b.plan.msaa_scenes.clone() {
        set_state(&mut b.app, keys)?;
        let truth = supersampled(&mut b.app, w, h, SUPERSAMPLING)?;
        let expected = truth.footprint()?;
        b.tick(&format!("{scene} ground truth"));
        let mut previous: Option<(u32, Picture)> = None;
        for &samples in &b.plan.samples.clone() {
            if samples > max {
                b.notes
                    .push(format!("MSAA {samples}× skipped: the driver allows {max}."));
                b.tick(scene);
                continue;
            }
            let t = target(&b.app, w, h, samples)?;
            set_state(&mut b.app, keys)?;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            let picture = read(&b.app, &t)?;
            let error = compare(&picture, &expected, 0.0)?;
            if let Some((p, prev)) = &previous {
                if *p > 0 && compare(&picture, &Expected::all(prev), 0.0)?.error.max == 0.0 {
                    b.notes.push(format!(
                        "{scene}: MSAA {p}× and {samples}× draw exactly the same picture (the driver rounds {p}× up)."
                    ));
                }
            }
            previous = Some((samples, picture));
            let variant = if samples == 0 {
                "off".to_string()
            } else {
                format!("{samples}×")
            };
            b.rows.push(Row {
                param: f64::from(samples),
                keys: keys.into(),
                size: SIZE,
                cost: Some(cost),
                error: Some(error),
                truth: "same scene, 4×4 supersampled; footprint pixels".into(),
                ..Row::new(Section::Msaa, scene, variant)
            });
            t.delete(&b.gl());
            b.tick(&format!("{scene} MSAA {samples}"));
        }
    }
    Ok(())
}
