//! Gouraud vs Phong across mesh density.

use lueur::assets::{MeshDetail, model_mesh};
use lueur::picture::compare;
use lueur_core::settings::ModelKind;

use crate::context::{Bench, frame_triangles, set_state, swap_mesh};
use crate::measure::{measure, read, supersampled, target};
use crate::plan::{SIZE, SUPERSAMPLING, model_keys};
use crate::row::{Row, Section};

/// Gouraud vs Phong on the sphere, the torus and the teapot from 8 to
/// 256 segments (teapot: 2 to 64 subdivisions per patch), against Phong
/// on a 1024-segment mesh (teapot 128) with 4×4 supersampling.
pub fn density(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    for model in [ModelKind::Sphere, ModelKind::Torus, ModelKind::Teapot] {
        let keys = format!("{} x", model_keys(model));
        let dense = b.dense_mesh(model)?;
        let original = swap_mesh(&mut b.app, model, dense)?;
        set_state(&mut b.app, &keys)?;
        let truth = supersampled(&mut b.app, w, h, SUPERSAMPLING)?;
        let expected = truth.interior()?;
        b.tick(&format!("{} ground truth", model.label()));
        for &segments in &b.plan.densities.clone() {
            let detail = MeshDetail {
                segments,
                teapot: (segments / 4).max(1),
            };
            let mesh = b
                .app
                .renderer
                .add_mesh(&model_mesh(model, detail))
                .map_err(anyhow::Error::msg)?;
            swap_mesh(&mut b.app, model, mesh)?;
            for (variant, extra) in [("gouraud", " p"), ("phong", "")] {
                set_state(&mut b.app, &format!("{keys}{extra}"))?;
                let cost = measure(&mut b.app, &t, b.plan.runs);
                let error = compare(&read(&b.app, &t)?, &expected, 0.0)?;
                let param = if model == ModelKind::Teapot {
                    detail.teapot
                } else {
                    segments
                };
                b.rows.push(Row {
                    param: f64::from(param),
                    keys: format!("{keys}{extra}"),
                    size: SIZE,
                    cost: Some(cost),
                    error: Some(error),
                    truth: "Phong, 1024 segments (teapot 128), 4×4 supersampled; interior pixels off occlusion edges"
                        .into(),
                    triangles: Some(frame_triangles(&b.app)),
                    note: if model == ModelKind::Teapot {
                        "subdivisions per patch".into()
                    } else {
                        "segments".into()
                    },
                    ..Row::new(Section::Density, model.label(), variant)
                });
                b.tick(&format!("{} {variant} {param}", model.label()));
            }
            // Each density's mesh is measured once: free it before the next.
            swap_mesh(&mut b.app, model, dense)?;
            anyhow::ensure!(
                b.app.renderer.remove_mesh(mesh),
                "the {segments}-segment {} was already freed",
                model.label()
            );
        }
        swap_mesh(&mut b.app, model, original)?;
    }
    t.delete(&b.gl());
    Ok(())
}
