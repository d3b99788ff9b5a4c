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

/// `contact` with its constant-friction Jacobian given (the classifier's λ = 0 test).
fn with_constant(c: Contact, j: [[f64; 3]; 3]) -> Contact {
    Contact {
        linear: c.linear.with_constant_friction_jacobian(j).unwrap(),
        ..c
    }
}

/// One label per construction (issue 25), each failing if the label changes.
///
/// `falling_friction`: one lateral mode, rigid rail, a falling slope twice its threshold
/// `s* = 2ζωV/(Nψ²)` and no other term; with the slope removed (constant friction: J = 0)
/// nothing is left to drive it, and the mode is the whole wheel.
#[test]
fn label_falling_friction_one_mode() {
    let (f, zeta, psi, n, v) = (2000.0, 1e-4, 0.2, 7e4, 16.7);
    let s = 2.0 * 2.0 * zeta * TAU * f * v / (n * psi * psi);
    let c = with_constant(
        contact(n, v, 1.2e9, lateral_slope(s), [0.0; 3]),
        [[0.0; 3]; 3],
    );
    let m = model(&[f], &[zeta], &[[0.0, psi, 0.0, 0.0]], c, Rail::Rigid);
    let r = sweep(&m, 50.0, 10_000.0);
    assert_eq!(r.instabilities.len(), 1, "{r:?}");
    assert_eq!(r.instabilities[0].mechanism, Mechanism::FallingFriction);
}

/// `falling_friction_shared`: two distinct modes (1000 and 1000.5 Hz, closer than their
/// half-power bandwidth of 2 Hz) with the same lateral shape, each damped to 1.5× its own
/// threshold (stable alone), share the slope: near-coincident, they act as one mode with
/// ψ² doubled, whose threshold is 0.5× their damping. The closed form: with
/// Δω → 0 the pair's feedback is `N s (ψ₁² + ψ₂²)/(2Vω)`.
#[test]
fn label_falling_friction_shared_two_modes() {
    let (zeta, psi, n, v) = (1e-3, 0.2, 7e4, 16.7);
    let f = [1000.0, 1000.5];
    let s = 2.0 * zeta * TAU * f[0] * v / (n * psi * psi) / 1.5;
    let build = |freq: &[f64], shapes: &[[f64; 4]]| {
        let c = with_constant(
            contact(n, v, 1.2e9, lateral_slope(s), [0.0; 3]),
            [[0.0; 3]; 3],
        );
        model(freq, &vec![zeta; freq.len()], shapes, c, Rail::Rigid)
    };
    let shape = [0.0, psi, 0.0, 0.0];
    for k in 0..2 {
        let alone = build(&[f[k]], &[shape]);
        assert!(
            unstable_poles(&alone).unwrap().is_empty(),
            "mode {k} alone must be stable"
        );
    }
    let both = build(&f, &[shape, shape]);
    let r = sweep(&both, 50.0, 10_000.0);
    assert_eq!(r.instabilities.len(), 1, "{r:?}");
    assert_eq!(
        r.instabilities[0].mechanism,
        Mechanism::FallingFrictionShared,
        "{r:?}"
    );
    // the old rule called it mode coupling: its dominant mode alone is damped
    assert!(r.instabilities[0].effective_damping > 0.0);
}

/// `mode_coupling`: constant friction (λ = 0, the Jacobian is its own constant-friction
/// Jacobian; lateral slope −2, stabilising) and the circulatory normal-to-lateral term
/// f0_y ΔN couple two modes of 1000 and 1120 Hz into flutter (each alone stable).
#[test]
fn label_mode_coupling_circulatory() {
    let j = lateral_slope(-2.0);
    let build = |freq: &[f64], shapes: &[[f64; 4]]| {
        let c = with_constant(contact(7e4, 16.7, 1e8, j, [0.0, -0.8, 0.0]), j);
        model(freq, &vec![1e-4; freq.len()], shapes, c, Rail::Rigid)
    };
    let shapes = [[0.0, 0.05, 0.3, 0.0], [0.0, 0.3, 0.02, 0.0]];
    let m = build(&[1000.0, 1120.0], &shapes);
    assert!(!unstable_poles(&m).unwrap().is_empty());
    for k in 0..2 {
        assert!(
            unstable_poles(&build(&[[1000.0, 1120.0][k]], &[shapes[k]]))
                .unwrap()
                .is_empty()
        );
    }
    let r = sweep(&m, 50.0, 10_000.0);
    assert!(!r.instabilities.is_empty(), "{r:?}");
    for i in &r.instabilities {
        assert_eq!(i.mechanism, Mechanism::ModeCoupling, "{i:?}");
    }
}

/// The same circulatory flutter plus a falling slope on the lateral direction (the
/// constant-friction Jacobian given without it): it survives with λ = 0, so it is still
/// `mode_coupling` — the label follows the cause, not the sign of the slope.
#[test]
fn label_mode_coupling_with_a_falling_slope_too() {
    let j_const = lateral_slope(-2.0);
    let j = lateral_slope(0.5);
    let c = with_constant(contact(7e4, 16.7, 1e8, j, [0.0, -0.8, 0.0]), j_const);
    let m = model(
        &[1000.0, 1120.0],
        &[1e-4, 1e-4],
        &[[0.0, 0.05, 0.3, 0.0], [0.0, 0.3, 0.02, 0.0]],
        c,
        Rail::Rigid,
    );
    let r = sweep(&m, 50.0, 10_000.0);
    assert!(!r.instabilities.is_empty(), "{r:?}");
    assert!(
        r.instabilities
            .iter()
            .any(|i| i.mechanism == Mechanism::ModeCoupling),
        "{r:?}"
    );
}

/// Without a constant-friction Jacobian the classifier takes `J` less the positive part
/// of its symmetric (ξ, η) block; for the isotropic sliding law that is exactly the λ = 0
/// Jacobian `−(μ/γ)(I − γ̂γ̂ᵀ)` (round-off).
#[test]
fn constant_friction_fallback_is_exact_for_isotropic_sliding() {
    let (xi, eta) = (0.004, 0.007);
    let j = sliding_jacobian(xi, eta);
    let c = LinearContact::new(7e4, 16.7, 1e9, j, [0.0; 3]).unwrap();
    let g = xi.hypot(eta);
    let (mu, _) = falling(0.35, 0.65, 0.009, g);
    let u = [xi / g, eta / g];
    let got = c.constant_friction();
    for p in 0..2 {
        for q in 0..2 {
            let d = if p == q { 1.0 } else { 0.0 };
            let want = -(mu / g) * (d - u[p] * u[q]);
            assert!((got[p][q] - want).abs() < 1e-12 * mu / g, "{p}{q}");
        }
    }
}
