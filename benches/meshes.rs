//! Criterion micro-benchmarks of mesh generation: the TP's models at the
//! densities the bench sweeps (sphere and torus at 8 to 256 segments, the
//! teapot at 2 to 64 subdivisions per patch) and the tangent frame that
//! tangent-space bump mapping needs. Run with `cargo bench --bench meshes`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion};

fn bench_meshes(c: &mut Criterion) {
    let mut group = c.benchmark_group("mesh");
    group.sample_size(20);
    for n in [8u32, 64, 256] {
        group.bench_with_input(BenchmarkId::new("sphere", n), &n, |b, &n| {
            b.iter(|| lueur_mesh::sphere(1.0, black_box(n), n / 2))
        });
        group.bench_with_input(BenchmarkId::new("torus", n), &n, |b, &n| {
            b.iter(|| lueur_mesh::torus(0.75, 0.35, black_box(n), n / 2))
        });
    }
    for n in [2u32, 16, 64] {
        group.bench_with_input(BenchmarkId::new("teapot", n), &n, |b, &n| {
            b.iter(|| lueur_mesh::teapot(black_box(n)))
        });
    }
    let sphere = lueur_mesh::sphere(1.0, 256, 128);
    group.bench_function("compute_tangents/sphere-256", |b| {
        b.iter(|| {
            let mut m = sphere.clone();
            m.compute_tangents();
            black_box(m.tangents.len())
        })
    });
    group.finish();
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    bench_meshes(&mut c);
    c.final_summary();
}
