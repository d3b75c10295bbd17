//! Criterion micro-benchmarks of the CPU reference of the lighting
//! (lueur-shading): one 256×256 image's worth of shading with the TP's
//! three lights, Phong and Blinn, point lights and spots, and both bump
//! formulas. This is the cost of the ground truth the bench and the tests
//! compute. Run with `cargo bench --bench reference`.

use std::hint::black_box;

use criterion::Criterion;
use glam::{Vec3, Vec4};
use lueur_core::gpu::{GpuLightModel, GpuLightSource, GpuMaterial};
use lueur_core::scene::tp_lights;
use lueur_core::settings::Illumination;
use lueur_core::switches::Switches;
use lueur_core::{Camera, Material};
use lueur_shading::{Lighting, bump_simplified, bump_tangent_space};

const SIDE: usize = 256;

fn lighting(blinn: bool, spot: bool) -> Lighting {
    let mut ls = GpuLightSource::<3>::default();
    for (i, (light, s)) in tp_lights().iter().enumerate() {
        ls.ambient[i] = light.ambient.to_array();
        ls.diffuse[i] = light.diffuse.to_array();
        ls.specular[i] = light.specular.to_array();
        ls.position[i] = light.position.to_array();
        ls.spot_direction[i] = s.direction.extend(0.0).to_array();
        ls.spot_exponent = s.exponent;
        ls.spot_angle_deg = s.angle_deg;
    }
    ls.constant_attenuation = 1.0;
    let m = Material::default();
    let material = GpuMaterial {
        emission: m.emission.to_array(),
        ambient: m.ambient.to_array(),
        diffuse: m.diffuse.to_array(),
        specular: m.specular.to_array(),
        shininess: m.shininess,
        _pad: [0.0; 3],
    };
    let model = GpuLightModel {
        ambient: [0.2, 0.2, 0.2, 1.0],
        two_side: 1,
        _pad: [0; 3],
    };
    let switches = Switches {
        illumination: Illumination::Phong,
        blinn,
        spot,
        ..Switches::default()
    };
    Lighting::from_blocks(
        &ls,
        3,
        &material,
        &model,
        &switches,
        Camera::default().view(),
    )
}

/// Points and normals of a unit sphere of radius 5 seen by the TP camera.
fn samples() -> Vec<(Vec3, Vec3)> {
    let view = Camera::default().view();
    (0..SIDE * SIDE)
        .map(|i| {
            let u = (i % SIDE) as f32 / SIDE as f32 * std::f32::consts::TAU;
            let v = (i / SIDE) as f32 / SIDE as f32 * std::f32::consts::PI;
            let n = Vec3::new(v.sin() * u.cos(), v.cos(), v.sin() * u.sin());
            (view.transform_point3(5.0 * n), view.transform_vector3(n))
        })
        .collect()
}

fn bench_reference(c: &mut Criterion) {
    let pts = samples();
    let mut group = c.benchmark_group("reference_256x256");
    group.sample_size(20);
    for (name, blinn, spot) in [
        ("phong", false, false),
        ("blinn", true, false),
        ("phong+spots", false, true),
    ] {
        let l = lighting(blinn, spot);
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut sum = Vec4::ZERO;
                for &(p, n) in &pts {
                    sum += l.shade(p, n);
                }
                black_box(sum)
            })
        });
    }
    let texel = Vec3::new(0.6, 0.4, 0.9);
    group.bench_function("bump_simplified", |b| {
        b.iter(|| {
            let mut sum = Vec3::ZERO;
            for &(_, n) in &pts {
                sum += bump_simplified(n, black_box(texel));
            }
            black_box(sum)
        })
    });
    group.bench_function("bump_tangent_space", |b| {
        b.iter(|| {
            let mut sum = Vec3::ZERO;
            for &(_, n) in &pts {
                sum += bump_tangent_space(n, Vec3::X, 1.0, black_box(texel));
            }
            black_box(sum)
        })
    });
    group.finish();
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    bench_reference(&mut c);
    c.final_summary();
}
