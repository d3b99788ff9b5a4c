//! Analytic profiles against the nominal dimensions of their standards.

use contact::profiles::{Kind, Profile, rail60e1, s1002};

const MM: f64 = 1e-3;

/// Wheel `y` where the flange face (towards the flange tip, y < -0.03) reaches `h`.
fn flange_face(p: &Profile, h: f64) -> f64 {
    // The face rises monotonically from the flange root (-0.035) to the tip (-0.055).
    let (mut a, mut b) = (-0.055, -0.030);
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if p.height(m) > h { a = m } else { b = m }
    }
    0.5 * (a + b)
}

#[test]
fn s1002_nominal_dimensions() {
    let w = Profile::s1002();
    assert_eq!(w.kind(), Kind::Wheel);
    // Python contract: flange height 28 mm at the flange tip y = -55 mm.
    assert!((w.height(-0.055) - 0.028).abs() < 1e-9);
    assert!(w.height(0.0).abs() < 1e-12, "tread datum at height 0");
    // Flange thickness: flange back (-70 mm) to the face at 10 mm above the datum, 32.5 mm.
    let thickness = flange_face(&w, 10.0 * MM) - (-70.0 * MM);
    assert!(
        (thickness - 32.5 * MM).abs() < 0.01 * MM,
        "thickness {thickness}"
    );
    // qR: between the face points 2 mm below the tip and at the thickness point, ≈ 10.8 mm.
    let qr = flange_face(&w, 10.0 * MM) - flange_face(&w, 26.0 * MM);
    assert!((qr - 10.8 * MM).abs() < 0.05 * MM, "qR {qr}");
    // The flank (section E) is inclined at 70°.
    let e = w.eval(-39.0 * MM).unwrap();
    assert!((e.dz.abs().atan().to_degrees() - 70.0).abs() < 0.01);
}

#[test]
fn s1002_sections_join_smoothly() {
    // The standard's sections are tangent: value to 1 µm, slope to 1e-3 (8-digit coefficients).
    let b = s1002::section_bounds();
    for &y in &b[1..8] {
        let (l, r) = (
            s1002::eval(y - 1e-9).unwrap(),
            s1002::eval(y + 1e-9).unwrap(),
        );
        assert!(
            (l.0 - r.0).abs() < 1e-6,
            "value jump at {y}: {} {}",
            l.0,
            r.0
        );
        assert!(
            (l.1 - r.1).abs() < 2e-3,
            "slope jump at {y}: {} {}",
            l.1,
            r.1
        );
    }
    assert!(s1002::eval(-0.0701).is_none() && s1002::eval(0.0601).is_none());
}

#[test]
fn rail_60e1_arcs_tangency_and_width() {
    let r = Profile::rail_60e1();
    assert_eq!(r.kind(), Kind::Rail);
    let g = rail60e1::Rail60E1::new();
    assert!(r.height(0.0).abs() < 1e-15);
    // Radii from the curvature inside each arc, on both sides (symmetric head).
    for (y, radius) in [(0.005, 0.300), (0.018, 0.080), (0.031, 0.013)] {
        for s in [-1.0, 1.0] {
            let k = r.eval(s * y).unwrap().curvature();
            assert!(
                (-1.0 / k - radius).abs() < 1e-9,
                "radius at {}: {}",
                s * y,
                -1.0 / k
            );
        }
    }
    // Tangency: value and slope continuous at every transition.
    for t in g.transitions() {
        // 1e-12 m either side: the R13 end has z'' ≈ 6e5 1/m, so the slope moves by < 1e-6.
        let (l, h) = (r.eval(t - 1e-12).unwrap(), r.eval(t + 1e-12).unwrap());
        assert!(
            (l.z - h.z).abs() < 1e-9 && (l.dz - h.dz).abs() < 1e-5,
            "kink at {t}"
        );
    }
    // Flank 1:20 and the head width 72 mm at the R13/flank tangent point (a consequence of
    // the arc widths, not an input).
    assert!((r.eval(0.0365).unwrap().dz + 20.0).abs() < 1e-9);
    assert!(
        (g.head_width() - 72.0 * MM).abs() < 0.005 * MM,
        "width {}",
        g.head_width()
    );
    assert!((r.height(-0.02) - r.height(0.02)).abs() < 1e-15);
}
