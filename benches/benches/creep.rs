//! Creep-force evaluations per second: SHE and Polach (target ≥ 1e7/s per core), FASTSIM
//! 50×50 (≥ 5e4/s per core), and the Monte Carlo linearisation (FASTSIM + falling friction).
//! `cargo bench -p squeal-benches --bench creep`
use contact::mechanics::{
    Bound, CreepModel, Fastsim, FrictionLaw, Patch, linearise_fastsim_falling,
};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

fn creepages(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| {
            let t = i as f64 / n as f64;
            [0.006 * t - 0.002, 0.012 * (1.0 - t), -0.05 + 0.1 * t]
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let patch = Patch::new(69.7e3, 5e-3, 8e-3, 82e9, 0.28).unwrap();
    let law = FrictionLaw::paper(0.35, 0.007);
    let pts = creepages(1000);
    let mut g = c.benchmark_group("creep");
    g.throughput(Throughput::Elements(pts.len() as u64));
    for (name, model) in [
        ("she", CreepModel::ShenHedrickElkins),
        ("polach", CreepModel::polach_1999()),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut s = 0.0;
                for &c in &pts {
                    s += model.force_law(&patch, black_box(c), &law, 16.7)[1];
                }
                s
            })
        });
    }
    let grid = Fastsim::new(50, 50, Bound::Parabolic).unwrap();
    let few = &pts[..20];
    g.throughput(Throughput::Elements(few.len() as u64));
    g.bench_function("fastsim_50x50", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &c in few {
                s += grid.force(&patch, black_box(c), 0.35)[1];
            }
            s
        })
    });
    g.bench_function("linearise_fastsim_falling_50x50", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &c in few {
                let lc = linearise_fastsim_falling(
                    69.7e3,
                    16.7,
                    5e-3,
                    8e-3,
                    c[0],
                    black_box(c[1]),
                    c[2],
                    0.35,
                    0.65,
                    0.007,
                    82e9,
                    0.28,
                    &grid,
                )
                .unwrap();
                s += lc.jacobian[1][1];
            }
            s
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
