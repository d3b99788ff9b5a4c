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
/// points, 50 Hz–10 kHz (6 points per inverse transit time): measured 2.0e-4 of max |H(0)|
/// (Coulomb) and 1.3e-4 (eq. (1) with memory); tolerance 3e-4 (1.5× the larger).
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
        assert!(worst <= 3e-4, "{worst}");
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
