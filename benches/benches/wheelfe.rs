//! Wheel FE: all modes below 10 kHz of the built-in x60 wheel, n = 0..12 (issue target:
//! under 10 s on 2 cores), plus the pieces: meshing and one harmonic.
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use wheelfe::analysis::{WHEEL_MESH_SIZE, wheel_modes};
use wheelfe::assembly::{Boundary, Harmonic};
use wheelfe::eigen::{Method, solve};
use wheelfe::element::Material;
use wheelfe::mesh::Mesh;
use wheelfe::table::Damping;
use wheelfe::wheel::WheelGeometry;

fn bench(c: &mut Criterion) {
    let g = WheelGeometry::x60();
    let mut group = c.benchmark_group("wheelfe");
    group.sample_size(10);
    group.bench_function("x60_all_modes_10kHz_n0-12", |b| {
        b.iter(|| {
            wheel_modes(
                &g,
                &Material::STEEL,
                (0..=12).collect(),
                10_000.0,
                None,
                Damping::default(),
            )
            .unwrap()
        })
    });
    let outline = g.outline().unwrap();
    group.bench_function("x60_mesh_8mm", |b| {
        b.iter(|| Mesh::new(black_box(&outline), WHEEL_MESH_SIZE).unwrap())
    });
    let mesh = Mesh::new(&outline, WHEEL_MESH_SIZE).unwrap();
    let lmax = (2.0 * std::f64::consts::PI * 10_000.0f64).powi(2);
    group.bench_function("x60_harmonic_n6_lanczos", |b| {
        b.iter(|| {
            let h = Harmonic::assemble(
                &mesh,
                &Material::STEEL,
                &Boundary::fixed_radius(g.bore_radius),
                6,
            )
            .unwrap();
            solve(&h, lmax, Method::Lanczos).unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
