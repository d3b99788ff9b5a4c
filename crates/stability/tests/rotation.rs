//! A rotating wheel seen from the fixed contact (`stability::rotation`): closed forms for the
//! split of a cos/sin pair, and the frequency-domain mobility against the state-space poles.

mod common;
use common::*;
use stability::C64;
use stability::coupling::Directions;
use stability::poles::{closed_loop_poles, unstable_poles};
use stability::rail::Rail;
use stability::rotation::Pair;
use stability::wheel::WheelModes;
use std::f64::consts::TAU;

const F: f64 = 1121.0;
const N_D: u32 = 3;
const A: f64 = 0.12;
const B: f64 = 0.07;
/// 86 km/h on a 0.43 m rolling radius.
const OMEGA: f64 = 86.0 / 3.6 / 0.43;

fn pair_modes(zeta: f64, omega: f64) -> WheelModes {
    WheelModes::new(
        vec![F, F],
        vec![zeta, zeta],
        1,
        vec![0.0, A, 0.0, 0.0, B, 0.0, 0.0, 0.0],
    )
    .unwrap()
    .with_pairs(vec![Pair {
        cos: 0,
        sin: 1,
        n: N_D,
    }])
    .unwrap()
    .with_rotation(omega)
    .unwrap()
}

fn model_of(w: WheelModes, j: [[f64; 3]; 3]) -> stability::coupling::Model {
    let c = contact(36.7e3, 23.9, 1e9, j, [0.0; 3]);
    stability::coupling::Model::new(w, Rail::Rigid, vec![c]).unwrap()
}

/// Free pair (no contact feedback): the stationary-frame waves of a rotating axisymmetric
/// body are at `ω_d ∓ nΩ` with unchanged decay `ζω_n` (the rotating-frame modes seen from a
/// fixed point; Coriolis terms neglected), i.e. `s = −ζω_n + i(±ω_d − nΩ)`.
#[test]
fn free_pair_splits_by_n_omega() {
    let zeta = 1e-3;
    let m = model_of(pair_modes(zeta, OMEGA), [[0.0; 3]; 3]);
    let p = closed_loop_poles(&m).unwrap();
    assert_eq!(p.len(), 2, "{p:?}");
    let wn = TAU * F;
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let shift = N_D as f64 * OMEGA;
    for (pole, w) in p.iter().zip([wd - shift, wd + shift]) {
        assert!(
            (pole.frequency - w / TAU).abs() < 1e-9 * F,
            "{pole:?} vs {}",
            w / TAU
        );
        // Round-off of an eigenvalue of modulus ω_n: ~1e-12·ω_n (measured 2e-12).
        assert!(
            (pole.growth_rate + zeta * wn).abs() < 1e-11 * wn,
            "{pole:?}"
        );
    }
}

/// The point mobility's peak splits into two of half the height at `ω_n ∓ nΩ`:
/// `|Y_yy| ≈ a²ω/(4ζω_n²)` there (the other wave contributes `≈ ζω_n/(2nΩ) = 2e-3` of it).
#[test]
fn mobility_peak_halves_and_moves() {
    let zeta = 1e-4;
    let (rest, turning) = (pair_modes(zeta, 0.0), pair_modes(zeta, OMEGA));
    let wn = TAU * F;
    let mut y = vec![C64::new(0.0, 0.0); 16];
    rest.mobility_into(F, &mut y);
    assert!((y[5].norm() - A * A / (2.0 * zeta * wn)).abs() < 1e-9 * y[5].norm());
    for w in [wn - N_D as f64 * OMEGA, wn + N_D as f64 * OMEGA] {
        turning.mobility_into(w / TAU, &mut y);
        let half = A * A * w / (4.0 * zeta * wn * wn);
        assert!(
            (y[5].norm() - half).abs() < 1e-2 * half,
            "{} vs {half}",
            y[5].norm()
        );
    }
}

/// The degenerate-pair system of `tests/degenerate_pair.rs` (falling friction aligned with
/// the creep direction; growth 57 1/s at rest). Nyquist on the rotating mobility and the exact
/// poles of the rotating state-space model must agree on every rotation speed; a slow rotation
/// (nΩ well below the growth rate) keeps the instability, the wheel's real speed at 86 km/h
/// (nΩ = 167 rad/s) removes it: each travelling wave only sees the mean of the members'
/// feedback, which the chosen damping makes stable.
#[test]
fn rotation_against_exact_poles_and_the_aligned_pair() {
    let j = sliding_jacobian(0.0058, 0.0074);
    let zeta = 6.0136e-4; // between the members' and the aligned pair's feedback (degenerate_pair.rs)
    let mut counts = Vec::new();
    for omega in [0.0, 0.5, OMEGA] {
        let m = model_of(pair_modes(zeta, omega), j);
        let p = unstable_poles(&m).unwrap();
        let r = sweep(&m, 50.0, 10_000.0);
        assert_eq!(r.net_count as usize, p.len(), "Ω = {omega}: {r:?} {p:?}");
        for (i, q) in r.instabilities.iter().zip(&p) {
            assert!((i.frequency - q.frequency).abs() < 2e-3 * F, "{i:?} {q:?}");
        }
        // Leaving out the longitudinal direction is stable at any speed.
        let lat = m.clone().with_directions(Directions::WITHOUT_LONGITUDINAL);
        assert!(unstable_poles(&lat).unwrap().is_empty());
        counts.push(p.len());
    }
    assert_eq!(counts, [1, 1, 0]);
}

#[test]
fn rotation_needs_pairs_and_a_finite_speed() {
    let w = WheelModes::new(vec![F], vec![1e-4], 1, vec![0.0, A, 0.0, 0.0]).unwrap();
    assert!(w.clone().with_rotation(0.0).is_ok());
    for omega in [10.0, f64::NAN] {
        match w.clone().with_rotation(omega) {
            Err(stability::Error::Input { name, .. }) => assert_eq!(name, "rotation"),
            other => panic!("{other:?}"),
        }
    }
    let bad = WheelModes::new(vec![F, 2.0 * F], vec![1e-4; 2], 1, vec![0.0; 8])
        .unwrap()
        .with_pairs(vec![Pair {
            cos: 0,
            sin: 1,
            n: 2,
        }]);
    assert!(matches!(bad, Err(stability::Error::Input { name, .. }) if name == "pairs"));
}
