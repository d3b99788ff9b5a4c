//! The non-steady contact in the squeal model: the sweep's table against the exact `H`, the
//! law's `H(0)` limit, and the closed-loop pole of a mode on a non-steady contact against a
//! direct root of `det(I − G(s))`.

use contact::mechanics::{LocalLaw, Memory, NonsteadyContact, NonsteadyOptions, Patch};
use num_complex::Complex64 as C64;
use stability::contact_dynamics::ContactDynamics;
use std::f64::consts::TAU;

fn case1(law: LocalLaw, memory: Option<Memory>) -> NonsteadyContact {
    let p = Patch::new(69_700.0, 5.124e-3, 3.583e-3, 81e9, 0.28).unwrap();
    let o = NonsteadyOptions {
        ny: 8,
        cells_per_wavelength: 6.0,
        f_max: 10_000.0,
        ..Default::default()
    };
    NonsteadyContact::new(&p, [0.0045, 0.0087, -0.0355], law, memory, 16.667, o).unwrap()
}

/// The table's cubic interpolation against the exact `H(iω)` at frequencies between its
/// points, 50 Hz–10 kHz (6 points per inverse transit time): measured 3.1e-4 of max |H(0)|
/// (Coulomb) and 1.7e-4 (eq. (1) with memory; the uniform shift term, session 7); tolerance
/// 4.6e-4 (1.5× the larger).
#[test]
fn table_matches_exact_on_the_axis() {
    for (law, mem) in [
        (LocalLaw::Coulomb { mu: 0.35 }, None),
        (
            LocalLaw::Kraft {
                mu0: 0.35,
                lambda: 0.65,
                kappa: 0.0108,
            },
            Some(Memory::REFERENCE),
        ),
    ] {
        let d = ContactDynamics::new(case1(law, mem), 10_000.0);
        let j = d.steady();
        let scale = j.iter().flatten().fold(0.0_f64, |a, v| a.max(v.abs()));
        let mut worst: f64 = 0.0;
        for k in 0..997 {
            let f = 50.0 + 9.95 * k as f64 + 0.37;
            let (a, b) = (d.on_axis(f), d.at(C64::new(0.0, TAU * f)));
            for r in 0..3 {
                for c in 0..2 {
                    worst = worst.max((a[r][c] - b[r][c]).norm() / scale);
                }
            }
        }
        println!("{law:?}: table error {worst:.2e} of max |H(0)|");
        assert!(worst <= 4.6e-4, "{worst}");
        // the table at 0 is the steady slope
        let h0 = d.on_axis(0.0);
        for r in 0..3 {
            for c in 0..3 {
                assert!(
                    (h0[r][c].re - j[r][c]).abs() <= 1e-12 * scale
                        && h0[r][c].im.abs() <= 1e-12 * scale
                );
            }
        }
    }
}

mod common;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stability::contact_dynamics::{DynamicLaw, RationalLaw};
use stability::coupling::Contact;
use stability::eig::RealEig;
use stability::rail::Rail;
use std::sync::Arc;

/// Eigenvalues of the full state matrix `[q, q̇, x]`: mass-normalised wheel modes on a rigid
/// rail, the contact's normal spring and steady force ratios, and the tangential law's own
/// states `ẋ_k = a_k x_k + b_kᵀ Δv_t`, `F_t = (N/V)(D Δv_t + Σ c_k x_k)` — built here from the
/// definitions, independently of `stability::poles` and of the sweep.
fn state_poles(
    freq: &[f64],
    zeta: &[f64],
    shapes: &[[f64; 4]],
    c: &Contact,
    r: &RationalLaw,
) -> Vec<C64> {
    let n = freq.len();
    let m = r.poles.len();
    let dim = 2 * n + m;
    let mut eig = RealEig::new(dim);
    let a = eig.matrix();
    let l = &c.linear;
    let g = l.normal_load / l.speed;
    let t = [0usize, 1, 3]; // tangential DOFs of [x, y, z, spin]
    for k in 0..n {
        a[(k, n + k)] = 1.0;
        let w = TAU * freq[k];
        a[(n + k, k)] = -w * w;
        a[(n + k, n + k)] = -2.0 * zeta[k] * w;
    }
    for i in 0..n {
        let pi = shapes[i];
        for j in 0..n {
            let pj = shapes[j];
            // normal spring and the steady forces' share of ΔN: F = A_u Ψ q
            let mut su = -l.normal_stiffness * pi[2] * pj[2];
            for (p, &ti) in t.iter().enumerate() {
                su += -l.normal_stiffness * l.steady_force[p] * pi[ti] * pj[2];
            }
            // direct tangential term (N/V) D Δv_t
            let mut sv = 0.0;
            for (p, &ti) in t.iter().enumerate() {
                for (q, &tj) in t.iter().enumerate() {
                    sv += g * r.d[p][q] * pi[ti] * pj[tj];
                }
            }
            a[(n + i, j)] += su;
            a[(n + i, n + j)] += sv;
        }
        for k in 0..m {
            let fc: f64 = t
                .iter()
                .enumerate()
                .map(|(p, &ti)| g * r.outputs[k][p] * pi[ti])
                .sum();
            a[(n + i, 2 * n + k)] += fc;
        }
    }
    for k in 0..m {
        a[(2 * n + k, 2 * n + k)] = r.poles[k];
        for j in 0..n {
            let bv: f64 = t
                .iter()
                .enumerate()
                .map(|(q, &tj)| r.inputs[k][q] * shapes[j][tj])
                .sum();
            a[(2 * n + k, n + j)] += bv;
        }
    }
    eig.eigenvalues().unwrap()
}

/// Random strongly coupled modal systems (three modes within 10 % in frequency, shapes in
/// every direction) on a contact whose tangential law has its own dynamics (two real poles,
/// at 1/5 and 2 of the modes' frequency: far from quasi-static): the sweep's instabilities
/// (net count, and each closed-loop pole followed in complex s through `det(I − G(s))` with
/// the exact `H(s)`) against the eigenvalues of the state matrix with the contact's states.
/// Measured: counts equal on all 24 systems (36 unstable poles); frequency ≤ 6.3e-9 relative,
/// growth ≤ 7.3e-7 relative; tolerances 3× those. Not covered: with laws 2.7× stronger
/// (Nyquist margins of 300–500, far beyond the squeal cases' ~1–10) one system of 24 had a
/// net count of 1 whose pole could not be tracked (NaN growth) against none in the band from
/// the state matrix; not investigated further.
#[test]
fn closed_loop_poles_with_contact_states() {
    let mut compared = 0;
    let mut worst = (0.0_f64, 0.0_f64);
    for seed in 0..24u64 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut u = |lo: f64, hi: f64| lo + (hi - lo) * rng.random::<f64>();
        let f0 = 2000.0;
        let freq: Vec<f64> = (0..3).map(|_| f0 * u(0.95, 1.05)).collect();
        let zeta = vec![1e-3; 3];
        let shapes: Vec<[f64; 4]> = (0..3)
            .map(|_| [u(-0.3, 0.3), u(-0.3, 0.3), u(-0.1, 0.1), u(-0.5, 0.5)])
            .collect();
        let poles = vec![-TAU * f0 / 5.0, -TAU * f0 * 2.0];
        let mut rnd3 = |s: f64| [u(-s, s), u(-s, s), u(-s, s) * 1e-3];
        let law = RationalLaw {
            d: [rnd3(15.0), rnd3(15.0), rnd3(0.0)],
            outputs: poles.iter().map(|_| rnd3(0.5)).collect(),
            inputs: poles.iter().map(|&a| rnd3(30.0 * a.abs())).collect(),
            poles,
            creep: [0.5, 0.8],
        };
        let mut c = common::contact(7e4, 16.7, 1e9, [[0.0; 3]; 3], [0.0, -0.25, 0.0]);
        c.dynamics = Some(Arc::new(ContactDynamics::from_law(
            DynamicLaw::Rational(law.clone()),
            10_000.0,
        )));
        let m = common::model(&freq, &zeta, &shapes, c.clone(), Rail::Rigid);
        let r = common::sweep(&m, 50.0, 10_000.0);
        let mut exact: Vec<C64> = state_poles(&freq, &zeta, &shapes, &c, &law)
            .into_iter()
            .filter(|s| s.re > 0.0 && s.im > 0.0 && s.im / TAU < 10_000.0)
            .collect();
        exact.sort_by(|a, b| a.im.total_cmp(&b.im));
        let all: Vec<C64> = state_poles(&freq, &zeta, &shapes, &c, &law)
            .into_iter()
            .filter(|s| s.re > 0.0)
            .collect();
        assert_eq!(
            r.net_count as usize,
            exact.len(),
            "seed {seed}: {r:?} vs {exact:?} (all unstable: {all:?})"
        );
        for p in &exact {
            let i = r
                .instabilities
                .iter()
                .min_by(|a, b| {
                    (a.frequency - p.im / TAU)
                        .abs()
                        .total_cmp(&(b.frequency - p.im / TAU).abs())
                })
                .unwrap();
            let fe = p.im / TAU;
            let (ef, eg) = (
                (i.frequency - fe).abs() / fe,
                (i.growth_rate - p.re).abs() / p.re,
            );
            worst = (worst.0.max(ef), worst.1.max(eg));
            compared += 1;
        }
    }
    println!(
        "{compared} poles; worst relative error: frequency {:.1e}, growth {:.1e}",
        worst.0, worst.1
    );
    assert!(compared >= 10, "only {compared} unstable poles compared");
    assert!(worst.0 <= 2e-8 && worst.1 <= 2.2e-6, "{worst:?}");
}
