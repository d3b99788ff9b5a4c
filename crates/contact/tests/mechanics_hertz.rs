//! Hertz contact: closed forms, continuity, materials, the multi-Hertzian zone law.

use contact::Error;
use contact::mechanics::*;
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn circular_limit_matches_closed_form() {
    // Sphere on plane, R = 0.5 m: a = (3NR/(4E*))^(1/3), δ = a²/R, p0 = 3N/(2πa²) (Johnson 1985, §4.2).
    let (n, r, es) = (50e3, 0.5, 1.15e11);
    let h = hertz(n, 0.5 / r, 0.5 / r, es).unwrap();
    let a = (3.0 * n * r / (4.0 * es)).cbrt();
    assert!(rel(h.a, a) < 1e-12 && rel(h.b, a) < 1e-12);
    assert!(rel(h.approach, a * a / r) < 1e-12);
    assert!(rel(h.max_pressure, 3.0 * n / (2.0 * PI * a * a)) < 1e-12);
    assert!(rel(h.stiffness, 1.5 * n / h.approach) < 1e-12);
}

#[test]
fn continuous_through_circular() {
    // A/B = 1 ± 1e-6 … 1e-3: semi-axes and approach change smoothly (first order in the ratio).
    let (n, es) = (80e3, 1.15e11);
    let c = hertz(n, 2.0, 2.0, es).unwrap();
    for d in [1e-9, 1e-6, 1e-4, 1e-3] {
        for s in [1.0, -1.0] {
            let h = hertz(n, 2.0 * (1.0 + s * d), 2.0, es).unwrap();
            assert!(
                rel(h.a, c.a) < 2.0 * d && rel(h.b, c.b) < 2.0 * d,
                "d {d}: {} {}",
                h.a,
                h.b
            );
            assert!(rel(h.approach, c.approach) < 2.0 * d);
            // the axis along the smaller curvature is the longer one
            assert!(if s > 0.0 { h.a <= h.b } else { h.a >= h.b });
        }
    }
}

#[test]
fn semi_axes_round_trip_and_swap() {
    let es = contact_modulus_shear(82e9, 0.28).unwrap();
    for (a, b) in [
        (8e-3, 4e-3),
        (4e-3, 8e-3),
        (6.304e-3, 12.61e-3),
        (3e-3, 3e-3),
        (20e-3, 1e-3),
    ] {
        let h = hertz_from_semi_axes(70e3, a, b, es).unwrap();
        let back = hertz(70e3, h.curvature[0], h.curvature[1], es).unwrap();
        assert!(
            rel(back.a, a) < 1e-10 && rel(back.b, b) < 1e-10,
            "{a} {b}: {back:?}"
        );
        assert!(rel(back.approach, h.approach) < 1e-10);
        // swapping the curvatures swaps the axes, keeps approach and pressure
        let sw = hertz(70e3, h.curvature[1], h.curvature[0], es).unwrap();
        assert!(
            rel(sw.a, b) < 1e-10 && rel(sw.b, a) < 1e-10 && rel(sw.approach, h.approach) < 1e-10
        );
    }
}

#[test]
fn ellipticity_matches_published_table() {
    // Timoshenko & Goodier / Johnson: for b/a = 0.5 (k' = 0.5) the curvature ratio is
    // A_max/A_min = (E/k'² - K)/(K - E) with K(0.75) = 2.156515647, E(0.75) = 1.211056028.
    let (k, e) = (2.156_515_647_499_643, 1.211_056_027_568_459);
    let ratio = (e / 0.25 - k) / (k - e);
    let h = hertz(1e4, 1.0, ratio, 1e11).unwrap();
    assert!(rel(h.b / h.a, 0.5) < 1e-10, "{}", h.b / h.a);
}

#[test]
fn different_materials() {
    // 1/E* = (1-ν1²)/E1 + (1-ν2²)/E2; identical bodies: E/(2(1-ν²)) = G/(1-ν).
    let e = contact_modulus(2.1e11, 0.3, 2.1e11, 0.3).unwrap();
    assert!(rel(e, 2.1e11 / (2.0 * 0.91)) < 1e-14);
    let g = 2.1e11 / 2.6;
    assert!(rel(contact_modulus_shear(g, 0.3).unwrap(), e) < 1e-14);
    let mixed = contact_modulus(2.1e11, 0.3, 1.7e11, 0.26).unwrap();
    assert!(rel(mixed, 1.0 / (0.91 / 2.1e11 + (1.0 - 0.0676) / 1.7e11)) < 1e-14);
    // a softer partner: larger patch, lower pressure, δ ∝ E*^(-2/3)
    let h1 = hertz(5e4, 1.0, 3.0, e).unwrap();
    let h2 = hertz(5e4, 1.0, 3.0, mixed).unwrap();
    assert!(h2.a > h1.a && h2.max_pressure < h1.max_pressure);
    assert!(rel(h2.approach / h1.approach, (e / mixed).powf(2.0 / 3.0)) < 1e-12);
}

#[test]
fn zone_law_is_hertz() {
    let es = contact_modulus_shear(82e9, 0.28).unwrap();
    let (ca, cb) = (0.85, 2.4);
    let h = hertz(82e3, ca, cb, es).unwrap();
    let z = hertz_zone(h.approach, ca, cb, es).unwrap();
    assert!(rel(z.normal_force, 82e3) < 1e-10);
    assert!(
        rel(z.a, h.a) < 1e-10
            && rel(z.b, h.b) < 1e-10
            && rel(z.max_pressure, h.max_pressure) < 1e-10
    );
    assert!(rel(z.stiffness, h.stiffness) < 1e-10);
    assert!(rel(z.coefficient * h.approach.powf(1.5), 82e3) < 1e-10);
    // dN/dδ by finite differences
    let d = 1e-7 * h.approach;
    let up = hertz_zone(h.approach + d, ca, cb, es).unwrap().normal_force;
    let dn = hertz_zone(h.approach - d, ca, cb, es).unwrap().normal_force;
    assert!(rel((up - dn) / (2.0 * d), z.stiffness) < 1e-6);
    // an open zone (positive gap) carries nothing
    let open = hertz_zone(-1e-5, ca, cb, es).unwrap();
    assert_eq!((open.normal_force, open.stiffness, open.a), (0.0, 0.0, 0.0));
    assert!(open.coefficient > 0.0);
}

fn name(e: Error) -> String {
    match e {
        Error::Input { name, .. } => name,
        other => panic!("not an input error: {other}"),
    }
}

#[test]
fn bad_input_names_the_argument() {
    assert_eq!(
        name(hertz(0.0, 1.0, 1.0, 1e11).unwrap_err()),
        "normal_force"
    );
    assert_eq!(
        name(hertz(1.0, f64::NAN, 1.0, 1e11).unwrap_err()),
        "curvature_long"
    );
    assert_eq!(
        name(hertz(1.0, 1.0, -1.0, 1e11).unwrap_err()),
        "curvature_lat"
    );
    assert_eq!(
        name(hertz_from_semi_axes(1.0, 0.0, 1e-3, 1e11).unwrap_err()),
        "a"
    );
    assert_eq!(
        name(hertz_zone(f64::NAN, 1.0, 1.0, 1e11).unwrap_err()),
        "penetration"
    );
    assert_eq!(
        name(contact_modulus(2e11, 0.7, 2e11, 0.3).unwrap_err()),
        "poisson"
    );
    assert_eq!(
        name(contact_modulus(2e11, 0.3, -1.0, 0.3).unwrap_err()),
        "youngs_modulus_rail"
    );
}
