//! The closed-loop evaluator keeps the last `s`, and the mechanism homotopies evaluate what
//! their two models share once (`stability::complex_s::{SPlane, Shared}`): against a fresh
//! evaluator per call, to the bit, with the non-steady contact on a three-mode wheel.

mod common;

use contact::mechanics::{LocalLaw, Memory, NonsteadyContact, NonsteadyOptions, Patch};
use num_complex::Complex64 as C64;
use stability::complex_s::{SPlane, Shared};
use stability::contact_dynamics::ContactDynamics;
use stability::coupling::Model;
use stability::rail::Rail;
use std::sync::Arc;

fn model() -> Model {
    let p = Patch::new(69_700.0, 5.124e-3, 3.583e-3, 81e9, 0.28).unwrap();
    let o = NonsteadyOptions {
        ny: 8,
        cells_per_wavelength: 6.0,
        f_max: 10_000.0,
        ..Default::default()
    };
    let law = LocalLaw::Kraft {
        mu0: 0.35,
        lambda: 0.65,
        kappa: 0.0108,
    };
    let m = NonsteadyContact::new(
        &p,
        [0.0045, 0.0087, -0.0355],
        law,
        Some(Memory::REFERENCE),
        16.667,
        o,
    )
    .unwrap();
    let mut c = common::contact(69_700.0, 16.667, 1e9, m.steady_jacobian(), [0.1, -0.3, 0.0]);
    c.dynamics = Some(Arc::new(ContactDynamics::new(m, 10_000.0)));
    let shapes = [
        [0.1, 0.3, 0.05, 0.2],
        [-0.2, 0.25, 0.1, -0.1],
        [0.15, -0.1, 0.02, 0.3],
    ];
    common::model(
        &[1800.0, 2100.0, 5200.0],
        &[1e-3; 3],
        &shapes,
        c,
        Rail::Rigid,
    )
}

fn bits(a: &[C64]) -> Vec<(u64, u64)> {
    a.iter().map(|v| (v.re.to_bits(), v.im.to_bits())).collect()
}

#[test]
fn kept_and_shared_evaluations_equal_fresh_ones_to_the_bit() {
    let full = model();
    let frozen = full.with_constant_friction();
    let alone = Model {
        wheel: full.wheel.restricted(&[1]).unwrap(),
        ..full.clone()
    };
    let points = [
        (C64::new(12.0, 13_000.0), 1.0),
        (C64::new(12.0, 13_000.0), 0.7),
        (C64::new(-3.0, 11_500.0), 0.7),
        (C64::new(12.0, 13_000.0), 1.0),
        (C64::new(12.0, 13_000.0 * (1.0 + 1e-7)), 1.0),
    ];
    // the characteristic function, kept G at a repeated s
    let mut kept = SPlane::new(&full).unwrap();
    for &(s, k) in &points {
        let fresh = SPlane::new(&full).unwrap().char_fn(s, k);
        let again = kept.char_fn(s, k);
        assert_eq!(bits(&[fresh]), bits(&[again]), "{s} {k}");
    }
    // the reduced models' open loop with the shared part copied from the full model's
    for (reduced, shared) in [(&frozen, Shared::Mobility), (&alone, Shared::Laws)] {
        let mut a = SPlane::new(&full).unwrap();
        let mut b = SPlane::new(reduced).unwrap();
        for &(s, _) in &points {
            a.open_loop(s);
            let with = bits(b.open_loop_sharing(s, &a, shared));
            let fresh = bits(SPlane::new(reduced).unwrap().open_loop(s));
            assert_eq!(with, fresh, "{shared:?} at {s}");
        }
    }
}
