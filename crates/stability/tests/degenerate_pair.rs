//! A degenerate cos/sin mode pair under isotropic falling friction: closed form against the
//! exact poles and the Nyquist sweep, and the effect of leaving out the longitudinal direction.
//!
//! An axisymmetric wheel's (n, m) mode comes as two members of equal frequency; at the contact
//! point the cos member moves laterally (and radially), the sin member longitudinally (and in
//! spin). With mass-normalised modal coordinates `q = [q_s, q_c]`, shapes `ψ_s = [b, 0, 0, 0]`,
//! `ψ_c = [0, a, 0, 0]` on a rigid rail, the contact law `F = (N/V) J Δv` gives
//! `q̈ + 2ζω q̇ + ω² q = M q̇` with `M = (N/V) D J D`, `D = diag(b, a)`. Because the
//! uncoupled pair is a multiple of the identity, every eigenvector of `M` decouples the
//! system: `s² + (2ζω − μ_k) s + ω² = 0`, so `Re s = (μ_k − 2ζω)/2` exactly. For the
//! isotropic law `F/N = −μ(γ) γ̂` in full sliding, `J = −(μ/γ)(I − γ̂γ̂ᵀ) − μ'(γ) γ̂γ̂ᵀ`
//! is symmetric, its falling part (−μ' > 0) acts only along the creep direction γ̂, so the
//! combination of the pair whose contact motion lies along γ̂ can be unstable while each member
//! alone (lateral or longitudinal motion only) is stable.

mod common;
use common::*;
use stability::coupling::Directions;
use stability::nyquist::Mechanism;
use stability::poles::{closed_loop_poles, unstable_poles};
use stability::rail::Rail;
use std::f64::consts::TAU;

const F: f64 = 1121.0;
const N: f64 = 36.7e3;
const V: f64 = 23.9;
const A: f64 = 0.12; // lateral amplitude of the cos member at the contact
const B: f64 = 0.07; // longitudinal amplitude of the sin member

/// (M's diagonal, its largest eigenvalue) for the Case-3-like creepages ξ = 0.0058, η = 0.0074.
fn modal_feedback() -> ([f64; 2], f64, [[f64; 3]; 3]) {
    let j = sliding_jacobian(0.0058, 0.0074);
    let g = N / V;
    let (mss, mcc, msc) = (
        g * B * B * j[0][0],
        g * A * A * j[1][1],
        g * A * B * j[0][1],
    );
    let mid = 0.5 * (mss + mcc);
    let lmax = mid + (0.25 * (mss - mcc).powi(2) + msc * msc).sqrt();
    ([mss, mcc], lmax, j)
}

/// Damping halfway between the members' own feedback and the pair's: members stable, pair not.
fn zeta() -> f64 {
    let (d, lmax, _) = modal_feedback();
    let member = d[0].max(d[1]);
    assert!(lmax > member * 1.05, "test needs a clear gap: {d:?} {lmax}");
    0.5 * (member + lmax) / (2.0 * TAU * F)
}

fn pair(b: f64, directions: Directions) -> stability::coupling::Model {
    let (_, _, j) = modal_feedback();
    let z = zeta();
    model(
        &[F, F],
        &[z, z],
        &[[b, 0.0, 0.0, 0.0], [0.0, A, 0.0, 0.0]],
        contact(N, V, 1e9, j, [-0.2, -0.25, 0.0]),
        Rail::Rigid,
    )
    .with_directions(directions)
}

#[test]
fn pair_is_unstable_along_the_creep_direction_exactly_as_the_closed_form() {
    let (_, lmax, _) = modal_feedback();
    let w = TAU * F;
    let growth = (lmax - 2.0 * zeta() * w) / 2.0;
    assert!(growth > 0.0);
    let m = pair(B, Directions::ALL);
    let p = unstable_poles(&m).unwrap();
    assert_eq!(p.len(), 1, "{p:?}");
    // Exact: the decoupled quadratic; only eigenvalue round-off (~1e-16 of |s| ≈ 7e3 1/s).
    assert!(
        (p[0].growth_rate - growth).abs() < 1e-8 * growth,
        "{} vs {growth}",
        p[0].growth_rate
    );
    let r = sweep(&m, 50.0, 10_000.0);
    assert_eq!(r.net_count, 1, "{r:?}");
    let i = &r.instabilities[0];
    assert!((i.frequency - F).abs() < 1e-3 * F, "{}", i.frequency);
    // The classifier looks at the pair's most fed-back combination, not at one member.
    assert_eq!(i.mechanism, Mechanism::FallingFriction);
    let expected = zeta() - lmax / (2.0 * w);
    assert!(
        (i.effective_damping - expected).abs() < 1e-9 * zeta(),
        "{} vs {expected}",
        i.effective_damping
    );
}

#[test]
fn each_member_alone_is_stable() {
    let (_, _, j) = modal_feedback();
    let z = zeta();
    for shape in [[B, 0.0, 0.0, 0.0], [0.0, A, 0.0, 0.0]] {
        let m = model(
            &[F],
            &[z],
            &[shape],
            contact(N, V, 1e9, j, [-0.2, -0.25, 0.0]),
            Rail::Rigid,
        );
        assert!(unstable_poles(&m).unwrap().is_empty(), "{shape:?}");
        assert_eq!(sweep(&m, 50.0, 10_000.0).net_count, 0, "{shape:?}");
    }
}

/// Without the longitudinal direction the sin member is not coupled: the pair is as stable as
/// its cos member, and the poles are those of a wheel with no longitudinal motion (b = 0).
#[test]
fn leaving_out_the_longitudinal_direction_equals_a_longitudinally_rigid_contact() {
    let m = pair(B, Directions::WITHOUT_LONGITUDINAL);
    assert!(unstable_poles(&m).unwrap().is_empty());
    assert_eq!(sweep(&m, 50.0, 10_000.0).net_count, 0);
    let rigid = pair(0.0, Directions::ALL);
    let (p, q) = (
        closed_loop_poles(&m).unwrap(),
        closed_loop_poles(&rigid).unwrap(),
    );
    assert_eq!(p.len(), q.len());
    for (x, y) in p.iter().zip(&q) {
        assert!((x.frequency - y.frequency).abs() < 1e-9 * F, "{x:?} {y:?}");
        assert!((x.growth_rate - y.growth_rate).abs() < 1e-6, "{x:?} {y:?}");
    }
}

#[test]
fn direction_names_are_checked() {
    assert_eq!(
        Directions::from_names(&["lateral", "normal", "spin"]).unwrap(),
        Directions::WITHOUT_LONGITUDINAL
    );
    assert_eq!(
        Directions::from_names(&Directions::NAMES).unwrap(),
        Directions::ALL
    );
    for bad in [vec!["lateral", "lateral"], vec!["vertical"], vec![]] {
        match Directions::from_names(&bad) {
            Err(stability::Error::Input { name, .. }) => assert_eq!(name, "directions"),
            other => panic!("{bad:?}: {other:?}"),
        }
    }
}
