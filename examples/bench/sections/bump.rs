//! The spec's simplified bump mapping against tangent space.

use anyhow::Context as _;
use glam::Vec3;
use lueur::picture::{Expected, compare};
use lueur_core::settings::BumpMode;
use lueur_gl::{Aov, ColorFormat, Offscreen, OffscreenSpec, Target};
use lueur_shading::{Lighting, bump_tangent_space};

use crate::context::{Bench, set_state};
use crate::measure::{measure, read, target};
use crate::plan::{SIZE, model_keys};
use crate::row::{Row, Section};

/// The spec's simplified bump against tangent-space mapping, for every
/// normal map on the cube and the sphere. The ground truth is the CPU
/// tangent-space reference (lueur-shading) at each pixel, from the
/// rasterised position, normal, tangent and normal texel.
pub fn bump(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let gl = b.gl();
    let t = target(&b.app, w, h, 0)?;
    let aov = Offscreen::new(
        &gl,
        OffscreenSpec {
            width: w,
            height: h,
            color: ColorFormat::Rgba8,
            aov: true,
            samples: 0,
        },
    )
    .map_err(anyhow::Error::msg)?;
    for &model in &b.plan.bump_models.clone() {
        for &map in &b.plan.maps.clone() {
            let keys = format!(
                "{} {} x",
                model_keys(model),
                vec!["e"; map.index()].join(" ")
            );
            set_state(&mut b.app, &format!("{keys} f2"))?;
            b.app.set_viewport(w, h);
            b.app.render(Target::Offscreen(&aov));
            let (pos, nor, tan, tex) = (
                aov.read_aov(&gl, Aov::Position),
                aov.read_aov(&gl, Aov::Normal),
                aov.read_aov(&gl, Aov::Tangent),
                aov.read_aov(&gl, Aov::TexelNormal),
            );
            let f = &b.app.frame;
            let draw = f.draws.first().context("the bump scene draws nothing")?;
            let lighting = Lighting::from_frame(f, draw.slot as usize);
            let v3 = |p: [f32; 4]| Vec3::new(p[0], p[1], p[2]);
            let reference: Vec<Option<[f32; 3]>> = (0..pos.len())
                .map(|i| {
                    if pos[i][3] <= 0.5 {
                        return None;
                    }
                    let n = if tex[i][3] > 0.5 {
                        bump_tangent_space(v3(nor[i]), v3(tan[i]), tan[i][3], v3(tex[i]))
                    } else {
                        v3(nor[i])
                    };
                    let c = lighting.shade(v3(pos[i]), n);
                    Some([c.x, c.y, c.z])
                })
                .collect();
            let reference = Expected::new(w, h, reference)?;
            let scene = format!("{} + {}", model.label(), map.label());
            b.tick(&format!("{scene} reference"));
            for (variant, mode) in [
                ("simplified", BumpMode::Simplified),
                ("tangent-space", BumpMode::TangentSpace),
            ] {
                let k = match mode {
                    BumpMode::Simplified => keys.clone(),
                    BumpMode::TangentSpace => format!("{keys} f2"),
                };
                set_state(&mut b.app, &k)?;
                let cost = measure(&mut b.app, &t, b.plan.runs);
                let error = compare(&read(&b.app, &t)?, &reference, 0.0)?;
                b.rows.push(Row {
                    keys: k,
                    size: SIZE,
                    cost: Some(cost),
                    error: Some(error),
                    truth: "CPU tangent-space reference per pixel; covered pixels".into(),
                    ..Row::new(Section::Bump, scene.clone(), variant)
                });
                b.tick(&format!("{scene} {variant}"));
            }
        }
    }
    t.delete(&gl);
    aov.delete(&gl);
    Ok(())
}
