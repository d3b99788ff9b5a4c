//! Full steady-curving solve of the x60 train (6 bodies, 7 bogies, 14 wheelsets: 149
//! unknowns), the paper's Case 1: R = 300 m left, cant 0.14 m, 60 km/h, μ = 0.35, SHE
//! creep, two-cone stand-in geometry.
use criterion::{Criterion, criterion_group, criterion_main};
use curving::{Direction, SolveOptions, Track, builtin, solve};

fn x60_case1(c: &mut Criterion) {
    let v = builtin::vehicle("x60").unwrap();
    let t = Track::new(300.0, Direction::Left, 0.14).unwrap();
    let o = SolveOptions::default();
    c.bench_function("curving/x60_case1", |b| {
        b.iter(|| std::hint::black_box(solve(&v, &t, 60.0 / 3.6, &o).unwrap().iterations))
    });
    let m = builtin::vehicle("manchester-v1").unwrap();
    c.bench_function("curving/manchester_v1_r300", |b| {
        b.iter(|| std::hint::black_box(solve(&m, &t, 60.0 / 3.6, &o).unwrap().iterations))
    });
}

criterion_group!(benches, x60_case1);
criterion_main!(benches);
