//! Equivalent conicity against Klingel's closed form and on S1002/60E1.

use contact::geometry::conicity::{equivalent_conicity, from_delta_r};
use contact::geometry::{ContactGeometry, Track, Wheelset};
use contact::profiles::Profile;

#[test]
fn linear_delta_r_gives_the_cone_angle() {
    // Conical wheels: Δr = 2γy, Klingel's wavelength 2π sqrt(e r0 / γ) exactly, so the
    // integration must return γ (to the quadrature error, 1e-6 relative).
    let y: Vec<f64> = (-200..=200).map(|i| i as f64 * 0.05e-3).collect();
    for gamma in [0.025, 0.05, 0.2] {
        let dr: Vec<f64> = y.iter().map(|v| 2.0 * gamma * v).collect();
        let g = from_delta_r(&y, &dr, 3e-3, 0.75, 0.46).unwrap();
        assert!((g - gamma).abs() < 1e-6 * gamma, "{g} vs {gamma}");
        // A constant offset of Δr (different wheel radii) only recentres the oscillation.
        let dr2: Vec<f64> = dr.iter().map(|d| d + 1e-5).collect();
        let g2 = from_delta_r(&y, &dr2, 3e-3, 0.75, 0.46).unwrap();
        assert!((g2 - gamma).abs() < 1e-5 * gamma);
    }
    assert!(from_delta_r(&y, &vec![0.0; y.len()], 3e-3, 0.75, 0.46).is_err());
}

#[test]
fn cubic_delta_r_matches_harmonic_balance() {
    // Δr = 2(γ y + k y³): harmonic balance gives γe ≈ γ + 3/4 k ŷ² (first harmonic), to a
    // few per mille for this mild nonlinearity (3/4 k ŷ² = 0.1 γ).
    let (gamma, amp) = (0.1, 3e-3);
    let k = 0.1 * gamma / (0.75 * amp * amp);
    let y: Vec<f64> = (-200..=200).map(|i| i as f64 * 0.05e-3).collect();
    let dr: Vec<f64> = y
        .iter()
        .map(|v| 2.0 * (gamma * v + k * v * v * v))
        .collect();
    let g = from_delta_r(&y, &dr, amp, 0.75, 0.46).unwrap();
    assert!((g / (gamma * 1.1) - 1.0).abs() < 5e-3, "{g}");
}

#[test]
fn s1002_on_60e1_is_plausible() {
    let geom = ContactGeometry::new(
        &Profile::s1002(),
        &Profile::rail_60e1(),
        Track::default(),
        Wheelset::default(),
    )
    .unwrap();
    let g3 = equivalent_conicity(&geom, 3e-3).unwrap();
    // No published value to compare with here (EN 15302's Annex E uses other profiles), so
    // only a sanity bound: above the tread slope at the datum (0.034), as the contact
    // jumps onto the steeper throat at 0.5 mm shift, and far below the 70° flank.
    assert!(g3 > 0.034 && g3 < 0.5, "{g3}");
    let (g1, g6) = (
        equivalent_conicity(&geom, 1e-3).unwrap(),
        equivalent_conicity(&geom, 6e-3).unwrap(),
    );
    assert!(g1 > 0.034 && g6 > 0.034);
    println!("S1002/60E1 1:40: γe(1 mm) {g1:.4}, γe(3 mm) {g3:.4}, γe(6 mm) {g6:.4}");
}
