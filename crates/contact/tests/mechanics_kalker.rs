//! Kalker's creep coefficients: table points, ν interpolation, continuity, asymptotes.

use contact::mechanics::kalker::kalker_asymptotes;
use contact::mechanics::*;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn table_points() {
    // Kalker (1990) Table E.3: [a/b, ν, C11, C22, C23, C33]; exact at table nodes.
    let pts = [
        (1.0, 0.25, [4.12, 3.67, 1.47, 1.19]),
        (1.0, 0.0, [3.40, 3.40, 1.33, 1.21]),
        (1.0, 0.5, [5.20, 3.98, 1.63, 1.16]),
        (0.8, 0.25, [3.91, 3.41, 1.25, 1.37]), // C23 = 1.25, not the mis-copied 1.15
        (0.1, 0.5, [4.85, 2.53, 0.731, 11.7]),
        (2.0, 0.25, [5.10, 4.90, 2.62, 0.819]), // b/a = 0.5
        (10.0, 0.0, [10.7, 10.7, 12.2, 0.795]), // b/a = 0.1
        (1.0 / 0.7, 0.5, [5.58, 4.67, 2.18, 0.852]),
    ];
    for (aob, nu, c) in pts {
        let k = kalker_coefficients(aob, nu).unwrap();
        for i in 0..4 {
            assert!(
                rel(k[i], c[i]) < 1e-12,
                "a/b {aob} ν {nu} C{i}: {} vs {}",
                k[i],
                c[i]
            );
        }
    }
}

#[test]
fn poisson_interpolation_matches_contact() {
    // CONTACT (tractcurv.ref_out, case 61) prints its flexibilities for a/b = 0.5, ν = 0.28,
    // a = 6.304 mm, G = 82 GPa: L1 = 0.5491e-4, L2 = 0.6773e-4, L3 = 0.4526e-4 mm³/N, from
    // the same table and the same ν interpolation (quadratic in 1/C). 4 printed digits, and
    // CONTACT blends L2, L3 slightly towards L1 with the creepage (ξ = 1e-5 here): 5e-4.
    let (a, g) = (6.304, 82000.0);
    let k = kalker_coefficients(0.5, 0.28).unwrap();
    let l = [
        8.0 * a / (3.0 * g * k[0]),
        8.0 * a / (3.0 * g * k[1]),
        std::f64::consts::PI * a * 0.5f64.sqrt() / (4.0 * g * k[2]),
    ];
    for (li, ci) in l.iter().zip([0.5491e-4, 0.6773e-4, 0.4526e-4]) {
        assert!(rel(*li, ci) < 5e-4, "{li} vs {ci}");
    }
}

#[test]
fn continuous_across_circle_and_table_edge() {
    for nu in [0.0, 0.2, 0.28, 0.5] {
        let lo = kalker_coefficients(1.0 - 1e-9, nu).unwrap();
        let hi = kalker_coefficients(1.0 + 1e-9, nu).unwrap();
        let edge_in = kalker_coefficients(0.1, nu).unwrap();
        let edge_out = kalker_coefficients(0.1 - 1e-12, nu).unwrap();
        let edge2_in = kalker_coefficients(10.0, nu).unwrap();
        let edge2_out = kalker_coefficients(10.0 + 1e-10, nu).unwrap();
        for i in 0..4 {
            assert!(rel(lo[i], hi[i]) < 1e-8);
            assert!(rel(edge_in[i], edge_out[i]) < 1e-8, "a/b = 0.1, C{i}");
            assert!(rel(edge2_in[i], edge2_out[i]) < 1e-8, "b/a = 0.1, C{i}");
        }
    }
}

#[test]
fn asymptotes() {
    // As g → 0 the coefficients tend to Kalker's asymptotic expressions.
    for nu in [0.0, 0.25, 0.5] {
        for g in [1e-3, 1e-4] {
            let k = kalker_coefficients(g, nu).unwrap();
            let a = kalker_asymptotes(true, g, nu);
            for i in 0..4 {
                assert!(
                    rel(k[i], a[i]) < 0.1 * g / 1e-3 + 1e-12,
                    "a/b {g} ν {nu} C{i}"
                );
            }
            let k = kalker_coefficients(1.0 / g, nu).unwrap();
            let a = kalker_asymptotes(false, g, nu);
            for i in 0..3 {
                assert!(
                    rel(k[i], a[i]) < 0.1 * g / 1e-3 + 1e-12,
                    "b/a {g} ν {nu} C{i}"
                );
            }
        }
        // The asymptotes are close to the table at its edge (g = 0.1): within 10 %.
        let t = kalker_coefficients(0.1, nu).unwrap();
        let a = kalker_asymptotes(true, 0.1, nu);
        for i in 0..4 {
            assert!(rel(a[i], t[i]) < 0.1, "a/b edge C{i}: {} vs {}", a[i], t[i]);
        }
    }
}

#[test]
fn bad_input() {
    assert!(
        matches!(kalker_coefficients(0.0, 0.3), Err(contact::Error::Input { name, .. }) if name == "a_over_b")
    );
    assert!(
        matches!(kalker_coefficients(1.0, 0.6), Err(contact::Error::Input { name, .. }) if name == "poisson")
    );
    assert!(
        matches!(kalker_coefficients(f64::NAN, 0.3), Err(contact::Error::Input { name, .. }) if name == "a_over_b")
    );
}
