//! Criterion micro-benchmarks of the per-frame CPU work that never touches
//! GL: the systems and the extraction of a frame, for the TP scene alone
//! and with 10,000 extra entities in a grid (distinct transforms and
//! materials). Run with `cargo bench --bench extract`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion};
use glam::{UVec2, Vec3, Vec4};
use hecs::World;
use lueur_core::extract::{FrameData, extract_frame};
use lueur_core::scene::{TpCatalog, spawn_tp_scene};
use lueur_core::systems::{Resources, update};
use lueur_core::{Material, RenderChoices, RenderConfig, Transform};

/// The TP scene plus `extra` small cubes on a square grid.
fn world_with(extra: usize) -> (World, Resources) {
    let mut world = World::new();
    let catalog = TpCatalog::placeholder();
    spawn_tp_scene(&mut world, &catalog);
    let side = (extra as f32).sqrt().ceil().max(1.0) as usize;
    for i in 0..extra {
        let (x, z) = ((i % side) as f32, (i / side) as f32);
        let t = i as f32 / extra.max(1) as f32;
        world.spawn((
            catalog.meshes[0],
            Transform {
                translation: Vec3::new(x - side as f32 / 2.0, 0.0, z - side as f32 / 2.0),
                ..Transform::from_scale(0.4)
            },
            Material {
                diffuse: Vec4::new(t, 1.0 - t, 0.5, 1.0),
                ..Material::default()
            },
        ));
    }
    let res = Resources {
        catalog: Some(catalog),
        ..Resources::default()
    };
    (world, res)
}

fn bench_frame(c: &mut Criterion) {
    let mut group = c.benchmark_group("frame_cpu");
    for extra in [0usize, 10_000] {
        let (mut world, mut res) = world_with(extra);
        let mut frame = FrameData::default();
        group.bench_with_input(BenchmarkId::new("update", extra), &extra, |b, _| {
            b.iter(|| update(&mut world, &mut res, black_box(1.0 / 60.0)))
        });
        group.bench_with_input(BenchmarkId::new("extract", extra), &extra, |b, _| {
            b.iter(|| {
                extract_frame(
                    &world,
                    &res.settings,
                    &res.camera,
                    &res.light_model,
                    UVec2::new(900, 600),
                    RenderConfig::new(&res.settings, RenderChoices::default()),
                    &mut frame,
                );
                black_box(frame.draws.len())
            })
        });
    }
    group.finish();
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    bench_frame(&mut c);
    c.final_summary();
}
