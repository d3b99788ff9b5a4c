//! Linear consistency: at small amplitude the simulated growth rate and frequency are those of
//! the exact closed-loop pole of the linearised model (`stability::poles`, faer eigenvalues of
//! the same modal state matrix, a method independent of the time stepping).
//!
//! Measured errors at the settings used (output 40 kHz = largest step 25 µs, tolerance 1e-3)
//! are printed and recorded in docs/transient.md; each test's tolerances (growth, frequency,
//! relative) are ≤ 3× its own worst measured error, stated where they are set.

mod common;
use common::*;
use contact::mechanics::{CreepModel, FrictionLaw};
use stability::coupling::Directions;
use stability::rail::Rail;

/// From 1e-7 m/s: the contact forces (~1e-3 N) sit well above the error-scale floor
/// (1e-10 N0 = 6e-6 N) and the creepage changes stay below 1e-2 κ at the end.
fn check(name: &str, c: &Case, duration: f64, tol: [f64; 2]) {
    check_from(name, c, duration, 1e-7, tol);
}

fn check_from(name: &str, c: &Case, duration: f64, v0: f64, tol: [f64; 2]) {
    let poles = c.poles();
    let lead = poles
        .iter()
        .filter(|p| p.frequency > 0.0)
        .max_by(|a, b| a.growth_rate.total_cmp(&b.growth_rate))
        .copied()
        .unwrap();
    let mut o = options(duration, 40_000.0);
    o.initial_velocity = v0; // stays linear: slip-velocity changes ≪ V κ
    o.tolerance = 1e-3;
    let out = transient::simulate(&c.system(), &o).unwrap();
    let s = out.summary();
    let eg = (s.growth_rate - lead.growth_rate) / lead.growth_rate.abs();
    let ef = (s.onset_frequency - lead.frequency) / lead.frequency;
    println!(
        "{name}: growth {:.4} vs pole {:.4} ({eg:+.2e}), frequency {:.3} vs {:.3} ({ef:+.2e})",
        s.growth_rate, lead.growth_rate, s.onset_frequency, lead.frequency
    );
    assert!(eg.abs() < tol[0], "{name}: growth rate off by {eg:.3e}");
    assert!(ef.abs() < tol[1], "{name}: frequency off by {ef:.3e}");
}

/// One wheel mode (1500 Hz, ζ = 1e-3, lateral and normal at the contact) on the three-mode
/// modal rail, lateral creepage 1 % on the falling branch of eq. (1): falling-friction
/// instability for every saturating model.
#[test]
fn single_mode_falling_friction_growth_equals_pole() {
    for (name, model) in models() {
        if matches!(model, CreepModel::Linear) {
            continue; // no friction law in the linear theory: see the stable test below
        }
        let w = wheel(&[1500.0], &[1e-3], &[[0.0, 0.08, 0.03, 0.0]]);
        let c = Case::new(
            w,
            modal_rail(),
            model,
            [0.0, 0.01, 0.0],
            falling(),
            Directions::ALL,
        );
        // measured ≤ 5.2e-4 / 1.22e-6 (she, fastsim, polach)
        check(name, &c, 0.3, [1.5e-3, 3.6e-6]);
    }
}

/// The same system with Kalker's linear theory: the creep damping makes the pole stable
/// (−78.7 1/s) and the simulated vibration decays at that rate.
#[test]
fn stable_pole_decays_at_its_rate() {
    let w = wheel(&[1500.0], &[1e-3], &[[0.0, 0.08, 0.03, 0.0]]);
    let c = Case::new(
        w,
        modal_rail(),
        CreepModel::Linear,
        [0.0, 0.01, 0.0],
        falling(),
        Directions::ALL,
    );
    assert!(c.poles().iter().all(|p| p.growth_rate < 0.0));
    // measured 2.4e-4 / 9.3e-6
    check("linear (stable)", &c, 0.1, [7e-4, 2.7e-5]);
}

/// Two wheel modes (1000 and 1200 Hz) coupled through the normal load and the steady
/// friction force (constant μ = 0.3, full slip: no falling slope): mode-coupling
/// instability, on the modal rail and on a rigid one, for every model.
#[test]
fn coupled_modes_growth_equals_pole() {
    for (rail, sep) in [(modal_rail(), 200.0), (Rail::Rigid, 170.0)] {
        for (name, model) in models() {
            let w = wheel(
                &[1000.0, 1000.0 + sep],
                &[1e-3, 1e-3],
                &[[0.0, -0.1, 0.1, 0.0], [0.0, 0.1, 0.01, 0.0]],
            );
            let c = Case::new(
                w,
                rail.clone(),
                model,
                [0.0, 0.01, 0.0],
                FrictionLaw::Constant { mu: 0.3 },
                Directions::ALL,
            );
            let label = format!("{name}, coupled, rigid rail: {}", rail.is_rigid());
            let lead = c
                .poles()
                .iter()
                .map(|p| p.growth_rate)
                .fold(f64::MIN, f64::max);
            // 8 e-foldings of growth (or decay) keep it linear and dominated by the lead pole.
            // measured ≤ 8.4e-3 / 9.6e-5 (the decaying linear case on the rigid rail; the
            // growing ones ≤ 2.2e-3 / 8.2e-5)
            check(&label, &c, (8.0 / lead.abs()).min(0.3), [2e-2, 2.8e-4]);
        }
    }
}

/// A rotating wheel: a degenerate (cos, sin) pair with n = 2 turning at Ω splits into waves at
/// f ∓ nΩ/2π (`WheelModes::peaks`); its coordinates come from the faer eigendecomposition of
/// the pair's first-order block (gyroscopic and circulatory terms of `stability::rotation`).
/// The open-loop frequencies and the closed-loop growth must match `stability::poles` of the
/// same rotating model. Both waves are unstable here (10.6 and 5.8 1/s): 2 s from 1e-15 m/s
/// let the lead wave dominate its coordinate while staying linear (0.3 s gave −8 %: the fit
/// then still sees the second wave).
#[test]
fn rotating_pair_splits_and_grows_at_the_pole() {
    use stability::rotation::Pair;
    let base = wheel(
        &[1500.0, 1500.0],
        &[1e-3, 1e-3],
        &[[0.0, 0.08, 0.03, 0.0], [0.0, 0.02, 0.01, 0.0]],
    );
    let omega = 60.0; // rad/s, V/r for 20 m/s on a 0.33 m wheel
    let w = base
        .with_pairs(vec![Pair {
            cos: 0,
            sin: 1,
            n: 2,
        }])
        .unwrap()
        .with_rotation(omega)
        .unwrap();
    let c = Case::new(
        w.clone(),
        modal_rail(),
        fastsim(),
        [0.0, 0.01, 0.0],
        falling(),
        Directions::ALL,
    );
    let sys = c.system();
    let mut f: Vec<f64> = sys
        .coords
        .iter()
        .filter(|k| k.wheel)
        .map(|k| k.frequency())
        .collect();
    f.sort_by(f64::total_cmp);
    let mut peaks: Vec<f64> = w.peaks().into_iter().map(|p| p.0).collect();
    peaks.sort_by(f64::total_cmp);
    for (a, b) in f.iter().zip(&peaks) {
        // damped vs undamped frequency: ζ² = 1e-6 relative
        assert!((a / b - 1.0).abs() < 2e-6, "coordinate {a} vs peak {b}");
    }
    // measured 2.1e-3 / 3.7e-6
    check_from("fastsim, rotating pair", &c, 2.0, 1e-15, [6e-3, 1.1e-5]);
}
