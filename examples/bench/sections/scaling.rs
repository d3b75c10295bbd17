//! How the frame cost scales with entities, resolution and lights.

use anyhow::{Context as _, bail};
use glam::{Quat, Vec3, Vec4};
use lueur_core::{Light, Material, Spot, Transform};

use crate::context::{Bench, frame_triangles, fresh_app, model_entity, set_state};
use crate::measure::{measure, target};
use crate::plan::SIZE;
use crate::row::{Row, Section};

/// 1 to 10,000 cubes on a grid in place of the TP model, each with its
/// own transform and material: frame cost and the CPU per entity.
pub fn entities(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let mut app = fresh_app(b)?;
    let t = target(&app, w, h, 0)?;
    app.world
        .despawn(model_entity(&app)?)
        .map_err(|e| anyhow::anyhow!("the TP model: {e}"))?;
    let cube = app.res.catalog.as_ref().context("the TP catalog")?.meshes[0];
    for &n in &b.plan.entities.clone() {
        let side = (n as f32).sqrt().ceil().max(1.0);
        let spacing = 16.0 / side;
        let spawned: Vec<hecs::Entity> = (0..n)
            .map(|i| {
                let (x, z) = ((i as f32 % side), (i as f32 / side).floor());
                let hue = i as f32 / n as f32;
                app.world.spawn((
                    cube,
                    Transform {
                        translation: Vec3::new(
                            (x + 0.5 - side / 2.0) * spacing,
                            0.0,
                            (z + 0.5 - side / 2.0) * spacing,
                        ),
                        rotation: Quat::from_rotation_y(hue * 6.0),
                        scale: Vec3::splat(0.35 * spacing),
                    },
                    Material {
                        diffuse: Vec4::new(hue, 1.0 - hue, 0.5 + 0.5 * hue, 1.0),
                        shininess: 10.0 + 100.0 * hue,
                        ..Material::default()
                    },
                ))
            })
            .collect();
        set_state(&mut app, "x")?;
        let cost = measure(&mut app, &t, b.plan.runs);
        b.rows.push(Row {
            param: n as f64,
            keys: "x".into(),
            size: SIZE,
            cost: Some(cost),
            triangles: Some(frame_triangles(&app)),
            ..Row::new(Section::Entities, "cube grid", format!("{n} entities"))
        });
        for e in spawned {
            app.world
                .despawn(e)
                .map_err(|e| anyhow::anyhow!("a grid cube: {e}"))?;
        }
        b.tick(&format!("{n} entities"));
    }
    t.delete(&b.gl());
    Ok(())
}

/// The Phong cube and the torus with spots from 256² to 1920×1080.
pub fn resolution(b: &mut Bench) -> anyhow::Result<()> {
    for (scene, keys) in [("Phong cube", ""), ("torus Phong + spots", "m y")] {
        for &(w, h) in &b.plan.resolutions.clone() {
            let t = target(&b.app, w, h, 0)?;
            set_state(&mut b.app, keys)?;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            b.rows.push(Row {
                param: f64::from(w * h),
                keys: keys.into(),
                size: (w, h),
                cost: Some(cost),
                ..Row::new(Section::Resolution, scene, format!("{w}×{h}"))
            });
            t.delete(&b.gl());
            b.tick(&format!("{scene} {w}×{h}"));
        }
    }
    Ok(())
}

/// The Phong sphere lit by 1 to 8 point lights (the shader's
/// `NB_LUMIERES`), the TP's three repeated around the vertical axis.
pub fn lights(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let mut app = fresh_app(b)?;
    let t = target(&app, w, h, 0)?;
    let base = lueur_core::scene::tp_lights();
    for &n in &b.plan.lights.clone() {
        if n == 0 || n > lueur_core::MAX_LIGHTS {
            bail!(
                "{n} lights: the shaders take 1 to {}",
                lueur_core::MAX_LIGHTS
            );
        }
        let old: Vec<hecs::Entity> = app
            .world
            .query::<(hecs::Entity, &Light)>()
            .iter()
            .map(|(e, _)| e)
            .collect();
        for e in old {
            app.world
                .despawn(e)
                .map_err(|e| anyhow::anyhow!("a light: {e}"))?;
        }
        for i in 0..n {
            let (mut light, spot) = base[i % 3];
            let turn = Quat::from_rotation_y((i / 3) as f32 * 2.1);
            light.position = (turn * light.position.truncate()).extend(1.0);
            app.world.spawn((
                light,
                Spot {
                    direction: turn * spot.direction,
                    ..spot
                },
            ));
        }
        set_state(&mut app, "m m x")?;
        let cost = measure(&mut app, &t, b.plan.runs);
        b.rows.push(Row {
            param: n as f64,
            keys: "m m x".into(),
            size: SIZE,
            cost: Some(cost),
            ..Row::new(Section::Lights, "Phong sphere", format!("{n} lights"))
        });
        b.tick(&format!("{n} lights"));
    }
    t.delete(&b.gl());
    Ok(())
}
