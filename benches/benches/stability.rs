//! Stability link: one Nyquist sweep of a 150-mode wheel (50 Hz–10 kHz, rigid and
//! Timoshenko rail) and 50 Monte Carlo runs of Case 1 (paper's Table 3/4).
//!
//! `cargo bench -p squeal-benches --bench stability`. The system is the closed-form one of
//! `benches/numpy_baseline.py` (same formulas), so the NumPy speed baseline sweeps the same
//! open loop.
use criterion::{Criterion, criterion_group, criterion_main};
use stability::coupling::{Contact, Directions, Model};
use stability::eig::ComplexEig;
use stability::montecarlo::{MonteCarlo, Nominal, Ranges, SampledInputs, WheelSource};
use stability::nyquist::{NyquistOptions, Scratch, nyquist};
use stability::rail::Rail;
use stability::wheel::WheelModes;
use stability::{LinearContact, Result};
use std::hint::black_box;

const N_MODES: usize = 150;

fn wheel() -> WheelModes {
    let mut f = Vec::new();
    let mut z = Vec::new();
    let mut s = Vec::new();
    for r in 0..N_MODES {
        let x = r as f64;
        f.push(80.0 + 65.0 * x + 25.0 * (1.7 * x).sin());
        z.push(if r < 8 { 1e-3 } else { 1e-4 });
        let a = 1.0 / (1.0 + x / 20.0).sqrt();
        s.extend([
            a * 0.03 * (2.1 * x + 0.3).sin(),
            a * 0.2 * (1.3 * x).cos(),
            a * 0.15 * (0.7 * x + 1.1).sin(),
            a * 0.4 * (2.9 * x + 0.5).cos(),
        ]);
    }
    WheelModes::new(f, z, 1, s).unwrap()
}

fn contact() -> Contact {
    let j = [[-45.0, 0.0, 0.0], [0.0, 5.0, -0.2], [0.0, 0.2, -0.004]];
    Contact {
        linear: LinearContact::new(69.7e3, 60.0 / 3.6, 1.1e9, j, [-0.1, -0.3, 0.002]).unwrap(),
        angle: 0.0,
    }
}

/// Analytic lateral falling law `−μ0 tanh(η/η_s)(1 − λe^{−κ/η})` with its exact slope,
/// standing in for the FASTSIM linearisation (plugged in by the lead).
fn linearise(i: &SampledInputs) -> Result<LinearContact> {
    let (mu0, eta_s) = (0.35, 0.002);
    let eta = i.creepage[1];
    let t = (eta / eta_s).tanh();
    let e = (-i.kappa / eta).exp();
    let g = 1.0 - i.lambda * e;
    let dg = -i.lambda * e * i.kappa / (eta * eta);
    let slope = -mu0 * ((1.0 - t * t) / eta_s * g + t * dg);
    let j = [[-45.0, 0.0, 0.0], [0.0, slope, -0.2], [0.0, 0.2, -0.004]];
    LinearContact::new(
        i.normal_load,
        i.speed,
        1.1e9,
        j,
        [-0.1, -mu0 * t * g, 0.002],
    )
}

fn bench(c: &mut Criterion) {
    let o = NyquistOptions::default();
    for (name, rail) in [
        ("rigid", Rail::Rigid),
        ("timoshenko", Rail::uic60_timoshenko()),
    ] {
        let m = Model::new(wheel(), rail, vec![contact()]).unwrap();
        let mut s = Scratch::new(4);
        let r = nyquist(&m, &o, &mut s).unwrap();
        eprintln!(
            "{name}: {} frequencies, {} crossings, net {}, {} instabilities",
            r.n_frequencies,
            r.crossings.len(),
            r.net_count,
            r.instabilities.len()
        );
        c.bench_function(&format!("stability/sweep_150_modes_{name}"), |b| {
            b.iter(|| nyquist(black_box(&m), &o, &mut s).unwrap())
        });
    }
    let mut e = ComplexEig::new(4);
    let m = Model::new(wheel(), Rail::Rigid, vec![contact()]).unwrap();
    let z = stability::C64::new(0.0, 0.0);
    let (mut y, mut g, mut lam) = (vec![z; 16], vec![z; 16], vec![z; 4]);
    m.open_loop_into(1234.5, &mut y, &mut g);
    c.bench_function("stability/eigenvalues_4x4", |b| {
        b.iter(|| e.eigenvalues(black_box(&g), &mut lam).unwrap())
    });
    c.bench_function("stability/open_loop_150_modes", |b| {
        b.iter(|| m.open_loop_into(black_box(1234.5), &mut y, &mut g))
    });
    let mc = MonteCarlo {
        nominal: Nominal {
            normal_load: 69.7e3,
            speed: 60.0 / 3.6,
            kappa: 0.007,
            lambda: 0.65,
            contact_angle: (-1.0f64).to_radians(),
            creepage: [0.0045, 0.0087, -0.0355],
            lateral_position: 0.0,
            mu: 0.35,
            semi_axes: [6.196e-3, 4.875e-3],
        },
        ranges: Ranges::default(),
        seed: 1,
        wheel: WheelSource::Modes(wheel()),
        rail: Rail::uic60_timoshenko(),
        options: o,
        directions: Directions::ALL,
        rotation: false,
        others: Vec::new(),
    };
    let mut g = c.benchmark_group("stability/monte_carlo");
    g.sample_size(10);
    for threads in [1, 2] {
        g.bench_function(format!("50_runs_timoshenko_{threads}_threads"), |b| {
            b.iter(|| mc.run(&linearise, 0..50, threads).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
