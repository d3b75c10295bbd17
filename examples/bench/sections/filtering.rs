//! Texture filtering against a supersampled ground truth.

use lueur_core::settings::TextureFilter;

use crate::context::{Bench, set_model_scale, set_state};
use lueur::picture::compare;

use crate::measure::{measure, read, supersampled, target};
use crate::plan::{SIZE, SUPERSAMPLING};
use crate::row::{Row, Section};

/// Nearest, linear and trilinear filtering of the colour textures,
/// against the same scene 4×4 supersampled with trilinear filtering at
/// the sub-sample rate; footprint pixels (dark texels are discarded, so
/// holes count).
pub fn filtering(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    for (scene, keys, scale) in b.plan.filter_scenes.clone() {
        set_state(&mut b.app, keys)?;
        set_model_scale(&mut b.app, scale)?;
        let truth = supersampled(&mut b.app, w, h, SUPERSAMPLING)?;
        let expected = truth.footprint()?;
        b.tick(&format!("{scene} ground truth"));
        for &filter in TextureFilter::ALL {
            set_state(&mut b.app, keys)?;
            b.app.res.settings.texture_filter = filter;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            let error = compare(&read(&b.app, &t)?, &expected, 0.0)?;
            b.rows.push(Row {
                param: f64::from(scale),
                keys: keys.into(),
                size: SIZE,
                cost: Some(cost),
                error: Some(error),
                truth: "same scene, trilinear, 4×4 supersampled; footprint pixels".into(),
                ..Row::new(Section::Filtering, scene, filter.label())
            });
            b.tick(&format!("{scene} {}", filter.label()));
        }
    }
    b.app.res.settings.texture_filter = TextureFilter::default();
    set_model_scale(&mut b.app, lueur_core::scene::MODEL_SCALE)?;
    t.delete(&b.gl());
    Ok(())
}
