//! The mechanism classifier on systems whose mechanism is known by construction: a single
//! wheel mode can only be unstable on its own (falling friction), two modes with constant
//! friction (λ = 0, no falling slope) only by coupling; and the regression of Case 1's (1,0)
//! mode, unstable through the friction force's normal-load variation on the Timoshenko rail
//! with a near-zero lateral creep slope, which the old rule (rigid rail, velocity terms
//! only) labelled `mode_coupling` with ζ_eff = ζ exactly.

mod common;
use common::*;
use stability::LinearContact;
use stability::coupling::{Contact, Directions, Model};
use stability::nyquist::Mechanism;
use stability::poles::unstable_poles;
use stability::rail::Rail;
use stability::wheel::WheelModes;
use std::f64::consts::TAU;

/// Single lateral mode, rigid rail, falling slope s above the threshold: falling friction with
/// the closed-form effective damping ζ − N s ψ²/(2Vω).
#[test]
fn single_mode_with_falling_friction_is_falling_friction() {
    let (f, zeta, psi, n, v) = (2000.0, 1e-4, 0.2, 7e4, 16.7);
    let s = 2.0 * 2.0 * zeta * TAU * f * v / (n * psi * psi); // twice the threshold
    for rail in [Rail::Rigid, Rail::uic60_timoshenko()] {
        let m = model(
            &[f],
            &[zeta],
            &[[0.0, psi, 0.0, 0.0]],
            contact(n, v, 1.2e9, lateral_slope(s), [0.0, 0.0, 0.0]),
            rail.clone(),
        );
        let r = sweep(&m, 50.0, 10_000.0);
        assert_eq!(r.instabilities.len(), 1, "{r:?}");
        let i = &r.instabilities[0];
        assert_eq!(i.mechanism, Mechanism::FallingFriction);
        if rail.is_rigid() {
            let expect = zeta - n * s * psi * psi / (v * 2.0 * TAU * f);
            assert!(
                (i.effective_damping - expect).abs() < 1e-9,
                "{} vs {expect}",
                i.effective_damping
            );
        } else {
            assert!(i.effective_damping < 0.0);
        }
    }
}

/// Two modes with lateral and normal shapes and constant friction (λ = 0: a stabilising
/// lateral slope, or none), rigid rail: the normal-to-lateral coupling f0_y ΔN makes them
/// flutter; neither mode alone is unstable. (J = 0 on the Timoshenko rail is not such a
/// case: the rail's phase lets f0_y ΔN do work on one mode alone, a single-mode instability;
/// with the slope −2 the pair is stable there.)
#[test]
fn two_modes_with_constant_friction_are_mode_coupling() {
    for (slope, rail) in [(0.0, Rail::Rigid), (-2.0, Rail::Rigid)] {
        let build = |mu: f64| {
            model(
                &[1000.0, 1120.0],
                &[1e-4, 1e-4],
                &[[0.0, 0.05, 0.3, 0.0], [0.0, 0.3, 0.02, 0.0]],
                contact(7e4, 16.7, 1e8, lateral_slope(slope), [0.0, -mu, 0.0]),
                rail.clone(),
            )
        };
        let m = build(0.8);
        if rail.is_rigid() {
            assert!(
                !unstable_poles(&m).unwrap().is_empty(),
                "slope {slope}: the test needs flutter"
            );
        }
        let r = sweep(&m, 50.0, 10_000.0);
        assert!(
            !r.instabilities.is_empty(),
            "slope {slope}, rigid {}: {r:?}",
            rail.is_rigid()
        );
        for i in &r.instabilities {
            assert_eq!(i.mechanism, Mechanism::ModeCoupling, "{i:?}");
            assert!(i.effective_damping >= 0.0);
        }
        // each mode alone is stable
        for k in 0..2 {
            let shapes = [[[0.0, 0.05, 0.3, 0.0], [0.0, 0.3, 0.02, 0.0]][k]];
            let one = model(
                &[[1000.0, 1120.0][k]],
                &[1e-4],
                &shapes,
                contact(7e4, 16.7, 1e8, lateral_slope(slope), [0.0, -0.8, 0.0]),
                rail.clone(),
            );
            assert!(sweep(&one, 50.0, 10_000.0).instabilities.is_empty());
        }
    }
}

/// Case 1's (1,0) pair at 261 Hz (x60 FE shapes at the contact; cos: lateral and a little
/// normal; sin: longitudinal and spin) with run 8's FASTSIM linearisation (lateral slope
/// −0.44: slightly stabilising), UIC60 Timoshenko rail, lateral/normal/spin coupled.
fn case1_mode_10(jacobian: [[f64; 3]; 3], f0: [f64; 3], pair: bool) -> Model {
    let cos = [0.0, -0.1036, -0.0051, 0.0];
    let sin = [-0.0032, 0.0, 0.0, 0.235];
    let (freq, shapes): (Vec<f64>, Vec<f64>) = if pair {
        (vec![261.23, 261.23], [cos, sin].concat())
    } else {
        (vec![261.23], cos.to_vec())
    };
    let z = vec![1e-3; freq.len()];
    let w = WheelModes::new(freq, z, 1, shapes).unwrap();
    let c = Contact {
        linear: LinearContact::new(72.8e3, 16.94, 1.27e9, jacobian, f0).unwrap(),
        angle: 0.00396,
        dynamics: None,
    };
    Model::new(w, Rail::uic60_timoshenko(), vec![c])
        .unwrap()
        .with_directions(Directions::WITHOUT_LONGITUDINAL)
}

const J_RUN8: [[f64; 3]; 3] = [
    [-23.30, 18.569, 0.02858],
    [19.539, -0.4440, -0.01752],
    [-1.03e-4, -4.35e-4, -1.82e-4],
];
const F0_RUN8: [f64; 3] = [-0.13309, -0.22358, 2.81e-6];
/// The same state with λ = 0 (constant friction): the lateral slope is −11.2.
const J_LAMBDA0: [[f64; 3]; 3] = [
    [-34.73, 18.679, 0.0472],
    [20.636, -11.221, -0.02951],
    [-3.57e-4, -8.12e-4, -2.42e-4],
];
const F0_LAMBDA0: [f64; 3] = [-0.17916, -0.30065, 3.75e-6];

#[test]
fn case1_mode_10_is_a_single_mode_instability_in_every_form() {
    // The cos member alone (no other wheel mode to couple with) is unstable: by construction a
    // single-mode instability, so falling friction; its pair and the old rule's ζ_eff = ζ.
    for pair in [false, true] {
        let r = sweep(&case1_mode_10(J_RUN8, F0_RUN8, pair), 50.0, 1000.0);
        assert_eq!(r.instabilities.len(), 1, "pair {pair}: {r:?}");
        let i = &r.instabilities[0];
        assert!((i.frequency - 261.0).abs() < 3.0, "{i:?}");
        assert_eq!(
            i.mechanism,
            Mechanism::FallingFriction,
            "pair {pair}: {i:?}"
        );
        assert!(i.effective_damping < -1e-3, "pair {pair}: {i:?}");
    }
    // Falling friction is needed: with λ = 0 the same mode is stable.
    assert!(
        sweep(&case1_mode_10(J_LAMBDA0, F0_LAMBDA0, true), 50.0, 1000.0)
            .instabilities
            .is_empty()
    );
    // And the rail: on a rigid rail the normal-load variation does no work, the slope damps.
    let mut rigid = case1_mode_10(J_RUN8, F0_RUN8, true);
    rigid.rail = Rail::Rigid;
    assert!(sweep(&rigid, 50.0, 1000.0).instabilities.is_empty());
}
