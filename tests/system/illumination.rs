//! Part 1 against the CPU reference: Phong and Blinn per pixel on every
//! model, Gouraud per vertex through transform feedback, the three lights
//! adding up, and the rasterised normals against an analytic ray-cast
//! (which catches a wrong or stale normal matrix).

use glam::{Quat, Vec3};
use lueur_core::settings::{Illumination, ModelKind, Specular};
use lueur_core::{Light, Selected, Transform};
use lueur_gl::ColorFormat;
use lueur_mesh::sphere;

use crate::support::*;

const SIZE: u32 = 256;

fn show(app: &mut lueur::App, model: ModelKind, illumination: Illumination, specular: Specular) {
    app.res.settings.model = model;
    app.res.settings.illumination = illumination;
    app.res.settings.specular = specular;
    app.step(0.0);
}

#[test]
fn phong_and_blinn_match_the_cpu_reference_on_every_model() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    for space in COLOR_SPACES {
        app.res.settings.color_space = space;
        for &model in ModelKind::ALL {
            for specular in [Specular::Phong, Specular::Blinn] {
                show(&mut app, model, Illumination::Phong, specular);
                let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
                let l = lighting(&app, 0);
                let reference = stored(&phong_reference(&frame, &l), &l);
                let name = format!(
                    "phong-{}-{}-{}",
                    model.label(),
                    specular.label(),
                    space.label()
                );
                assert_matches(&name, SIZE, &frame.color, &reference, 5_000);
            }
        }
    }
}

#[test]
fn the_reference_comparison_catches_a_swapped_specular_model() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    show(
        &mut app,
        ModelKind::Sphere,
        Illumination::Phong,
        Specular::Blinn,
    );
    let frame = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
    let mut wrong = lighting(&app, 0);
    wrong.blinn = false;
    let reference = phong_reference(&frame, &wrong);
    let c = compare_lighting(SIZE, &frame.color, &reference);
    assert!(
        c.beyond_fraction() > 0.02,
        "Blinn rendered, Phong expected, yet {c}"
    );
}

#[test]
fn gouraud_vertex_colours_match_the_cpu_reference() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    for &model in ModelKind::ALL {
        for specular in [Specular::Phong, Specular::Blinn] {
            show(&mut app, model, Illumination::Gouraud, specular);
            app.set_viewport(SIZE, SIZE);
            app.extract();
            let colors = app
                .renderer
                .capture_gouraud(&app.frame, 0)
                .expect("capture");
            let mesh = lueur::assets::model_mesh(model, lueur::assets::MeshDetail::default());
            assert_eq!(colors.len(), mesh.positions.len());
            let draw = app.frame.draws[0];
            let view_model = app.frame.view * draw.model;
            let l = lighting(&app, 0);
            let mut worst = 0.0f32;
            for (i, c) in colors.iter().enumerate() {
                let p = view_model.transform_point3(Vec3::from(mesh.positions[i]));
                let n = lueur_shading::normalize_or(
                    draw.normal_matrix * Vec3::from(mesh.normals[i]),
                    Vec3::Z,
                );
                let e = l.shade(p, n);
                let err = (0..3).map(|k| (c[k] - e[k]).abs()).fold(0.0, f32::max);
                worst = worst.max(err);
            }
            assert!(
                worst <= 1.0 / 255.0,
                "{} {}: worst vertex error {worst}",
                model.label(),
                specular.label()
            );
        }
    }
}

#[test]
fn gouraud_only_interpolates_the_corner_colours_of_a_cube_face() {
    // Seen head-on, a face of the cube is two triangles: every Gouraud
    // pixel is a blend of its corners' colours, so a highlight between the
    // corners is lost (the spec's figure 4), while Phong shows it.
    let ctx = context();
    let mut app = tp_app(&ctx);
    app.res.camera.theta_deg = 0.0;
    app.res.camera.phi_deg = 0.0;
    show(
        &mut app,
        ModelKind::Cube,
        Illumination::Gouraud,
        Specular::Phong,
    );
    app.set_viewport(SIZE, SIZE);
    app.extract();
    let corners = app
        .renderer
        .capture_gouraud(&app.frame, 0)
        .expect("capture");
    let mesh = lueur::assets::model_mesh(ModelKind::Cube, lueur::assets::MeshDetail::default());
    let front: Vec<[f32; 4]> = (0..mesh.positions.len())
        .filter(|&i| mesh.normals[i] == [0.0, 0.0, 1.0])
        .map(|i| corners[i])
        .collect();
    assert_eq!(front.len(), 4);
    let hi: [f32; 3] = std::array::from_fn(|c| front.iter().map(|v| v[c]).fold(0.0, f32::max));
    let lo: [f32; 3] = std::array::from_fn(|c| front.iter().map(|v| v[c]).fold(1.0, f32::min));
    let on_front = |f: &AovFrame, i: usize| f.normal[i][2] > 0.999;

    let gouraud = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
    let mut pixels = 0;
    for i in gouraud.covered().filter(|&i| on_front(&gouraud, i)) {
        for c in 0..3 {
            let v = gouraud.color[i][c];
            assert!(
                v >= lo[c] - 1.0 / 255.0 && v <= hi[c] + 1.0 / 255.0,
                "pixel {i}: {v} outside [{}, {}]",
                lo[c],
                hi[c]
            );
        }
        pixels += 1;
    }
    assert!(pixels > 10_000, "the front face covers {pixels} pixels");

    show(
        &mut app,
        ModelKind::Cube,
        Illumination::Phong,
        Specular::Phong,
    );
    let phong = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba8);
    let above = phong
        .covered()
        .filter(|&i| on_front(&phong, i) && (0..3).any(|c| phong.color[i][c] > hi[c] + 0.05))
        .count();
    assert!(
        above > 50,
        "Phong's highlight should rise above every corner colour: {above} pixels do"
    );
}

#[test]
fn the_three_lights_add_up() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    show(
        &mut app,
        ModelKind::Torus,
        Illumination::Phong,
        Specular::Phong,
    );
    let lights = app.scene.lights.clone();
    let saved: Vec<Light> = lights
        .iter()
        .map(|e| *app.world.get::<&Light>(*e).unwrap())
        .collect();
    let all = render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F);
    let base = lighting(&app, 0).base();
    let mut alone = Vec::new();
    for j in 0..3 {
        for (k, e) in lights.iter().enumerate() {
            let mut l = app.world.get::<&mut Light>(*e).unwrap();
            *l = saved[k];
            if k != j {
                l.ambient = glam::Vec4::ZERO;
                l.diffuse = glam::Vec4::ZERO;
                l.specular = glam::Vec4::ZERO;
            }
        }
        alone.push(render_aov(&mut app, SIZE, SIZE, ColorFormat::Rgba32F));
    }
    let mut checked = 0;
    for i in all.covered() {
        let total = all.color[i];
        if total[..3].iter().any(|&v| v > 0.99) {
            continue; // clamped
        }
        for c in 0..3 {
            let sum: f32 = alone.iter().map(|f| f.color[i][c] - base[c]).sum::<f32>() + base[c];
            assert!(
                (sum - total[c]).abs() < 1e-4,
                "pixel {i} channel {c}: {sum} vs {}",
                total[c]
            );
        }
        checked += 1;
    }
    assert!(checked > 5_000, "only {checked} unclamped pixels");
    // And each light alone really lights something.
    for (j, f) in alone.iter().enumerate() {
        let lit = f
            .covered()
            .filter(|&i| f.color[i][j] > base[j] + 0.1)
            .count();
        assert!(
            lit > 500,
            "light {j} alone lights {lit} pixels in its own colour"
        );
    }
}

fn check_normals_against_ray_cast(app: &mut lueur::App, name: &str) {
    let frame = render_aov(app, SIZE, SIZE, ColorFormat::Rgba8);
    let draw = app.frame.draws[0];
    let view_model = app.frame.view * draw.model;
    let mut compared = 0;
    let mut worst = 0.0f32;
    for i in frame.covered() {
        let (x, y) = (i as u32 % SIZE, i as u32 / SIZE);
        let dir = ray_through_pixel(app.frame.projection, SIZE, SIZE, x, y);
        let Some((_, analytic)) = ray_ellipsoid(view_model, dir) else {
            continue;
        };
        // Near the silhouette the ray grazes and a facet's hit point drifts.
        if analytic.dot(-dir) < 0.3 {
            continue;
        }
        let n = frame.normal[i];
        let n = Vec3::new(n[0], n[1], n[2]);
        let angle = n.dot(analytic).clamp(-1.0, 1.0).acos().to_degrees();
        worst = worst.max(angle);
        compared += 1;
    }
    assert!(compared > 5_000, "{name}: only {compared} pixels compared");
    assert!(
        worst < 1.0,
        "{name}: rasterised normal is {worst}° from the analytic one"
    );
}

#[test]
fn rasterised_sphere_normals_match_the_ray_cast_even_with_non_uniform_scale() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let dense = app.renderer.add_mesh(&sphere(1.0, 256, 128)).expect("mesh");
    let catalog = app.res.catalog.as_mut().expect("the TP catalog");
    catalog.meshes[ModelKind::Sphere.index()] = dense;
    show(
        &mut app,
        ModelKind::Sphere,
        Illumination::Phong,
        Specular::Phong,
    );
    check_normals_against_ray_cast(&mut app, "uniform");

    // Non-uniform scale, a user rotation, and an automatic rotation that
    // happens in the very step before the frame: a normal matrix taken
    // from the model matrix (not its inverse transpose), or from before
    // the last rotation, fails.
    {
        let e = app.model().unwrap();
        app.world.get::<&mut Transform>(e).unwrap().scale = Vec3::new(6.0, 2.5, 4.0);
        app.world.get::<&mut Selected>(e).unwrap().user_rotation =
            Quat::from_axis_angle(Vec3::new(1.0, 1.0, 0.0).normalize(), 0.6);
    }
    app.res.settings.auto_rotate = true;
    app.step(0.9);
    let before = app.frame.draws.first().map(|d| d.model);
    check_normals_against_ray_cast(&mut app, "non-uniform");
    assert_ne!(
        before,
        Some(app.frame.draws[0].model),
        "the frame used the model matrix of the last step"
    );
}
