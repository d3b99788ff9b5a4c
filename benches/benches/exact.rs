//! One steady-state solve of the paper's Case 1 patch (N = 69.7 kN, a = 6.196 mm,
//! b = 4.875 mm, G = 81 GPa, ν = 0.28, μ = 0.35) on CONTACT's 66 × 52 grid, beside FASTSIM.
//! CONTACT (built here without Intel's FFT) needs about 1.3 s CPU per case for the
//! squeal_c1 series. `cargo bench -p squeal-benches --bench exact`
use contact::mechanics::{
    Bound, ExactSolver, Fastsim, Flexibility, LocalFriction, Patch, contact_modulus_shear, hertz,
};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let es = contact_modulus_shear(81e9, 0.28).unwrap();
    let hz = hertz(69.7e3, 1.0 / 0.86, 1.0 / 0.6, es).unwrap();
    let patch = Patch::new(69.7e3, hz.a, hz.b, 81e9, 0.28).unwrap();
    let mu = LocalFriction::Coulomb { mu: 0.35 };
    // the squeal state (S1, η = 0.003: partial slip, 60 adhesion elements) and the hardest
    // partial-slip point of the pure-η series (S2, η = 0.001: 1970 adhesion elements)
    let cases = [
        ("s1_eta0.003", [0.0045, 0.003, -0.0355]),
        ("s2_eta0.001", [0.0, 0.001, 0.0]),
    ];
    let mut g = c.benchmark_group("exact_case1_66x52");
    g.sample_size(20);
    let solver = ExactSolver::new(66, 52, 1.05).unwrap();
    for (name, cr) in cases {
        // everything from scratch, as CONTACT per case: FFT plans, influence kernels,
        // normal problem, tangential problem (cold start)
        g.bench_function(format!("{name}/normal+tangential"), |b| {
            b.iter(|| {
                let s = solver.clone(); // a clone starts with an empty workspace
                s.solve(&patch, black_box(cr), &mu)
                    .unwrap()
                    .tangential
                    .force
            })
        });
        // the tangential problem alone (cold start), kernels and normal problem cached
        solver.solve(&patch, cr, &mu).unwrap();
        g.bench_function(format!("{name}/tangential"), |b| {
            b.iter(|| {
                solver
                    .solve(&patch, black_box(cr), &mu)
                    .unwrap()
                    .tangential
                    .force
            })
        });
    }
    // CONTACT's 1.3 s per case is an average over the squeal_c1 series: all 82 points of S1
    // and S2 (η = 0 … 0.02), each from scratch (normal + tangential, cold start)
    let series: Vec<[f64; 3]> = (0..=40)
        .flat_map(|i| {
            let eta = 0.0005 * i as f64;
            [[0.0045, eta, -0.0355], [0.0, eta, 0.0]]
        })
        .collect();
    g.sample_size(10);
    g.bench_function("series_s1_s2_82_cases_from_scratch", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &cr in &series {
                let fresh = solver.clone();
                s += fresh
                    .solve(&patch, black_box(cr), &mu)
                    .unwrap()
                    .tangential
                    .force[1];
            }
            s
        })
    });
    for (name, flex) in [
        ("fastsim_100x100", Flexibility::PerDirection),
        ("fastsim_100x100_blended", Flexibility::Blended),
    ] {
        let fs = Fastsim::new(100, 100, Bound::Parabolic)
            .unwrap()
            .with_flexibility(flex);
        g.bench_function(name, |b| {
            b.iter(|| fs.force(&patch, black_box([0.0045, 0.003, -0.0355]), 0.35))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
