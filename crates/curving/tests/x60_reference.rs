//! The paper's reference case (Alfi et al., Table 3) with the built-in `x60` on S1002
//! wheels and 60E1 rails at 1:40 (the default geometry): R = 300 m left, cant 0.14 m;
//! Case 1 60 km/h μ 0.35, Case 2 60 km/h μ 0.6, Case 3 86 km/h μ 0.35.

use curving::solve::PatchResult;
use curving::*;

struct Case {
    inner: PatchResult,
    outer: Vec<PatchResult>,
    inner_q: f64,
    outer_q: f64,
}

fn case(speed_kmh: f64, mu: f64) -> Case {
    case_with(speed_kmh, mu, ContactModel::Strips)
}

fn case_with(speed_kmh: f64, mu: f64, contact: ContactModel) -> Case {
    let v = builtin::vehicle("x60").unwrap();
    let mut t = Track::new(300.0, Direction::Left, 0.14).unwrap();
    t.friction = [mu, mu];
    let o = SolveOptions {
        contact,
        ..SolveOptions::default()
    };
    let s = solve(&v, &t, speed_kmh / 3.6, &o).unwrap();
    let inner: Vec<_> = s
        .patches
        .iter()
        .filter(|p| p.axle == 3 && p.inner)
        .cloned()
        .collect();
    let outer: Vec<_> = s
        .patches
        .iter()
        .filter(|p| p.axle == 3 && !p.inner)
        .cloned()
        .collect();
    let q = |inner: bool| {
        s.wheels
            .iter()
            .find(|w| w.axle == 3 && w.inner == inner)
            .unwrap()
            .q_force
    };
    for p in inner.iter().chain(&outer) {
        eprintln!(
            "{speed_kmh} km/h μ {mu}: aoa {:.2} mrad inner {} c{} N {:.1} kN δ {:.2}° wheel_y {:.2} mm a {:.2} b {:.2} mm ξ {:.5} η {:.5} φ {:.4} it {} Q {:.1}/{:.1}",
            p.angle_of_attack * 1e3,
            p.inner,
            p.contact,
            p.patch.normal_force / 1e3,
            p.patch.point.contact_angle.to_degrees(),
            p.patch.point.wheel_y * 1e3,
            p.patch.a * 1e3,
            p.patch.b * 1e3,
            p.patch.xi,
            p.patch.eta,
            p.patch.phi,
            s.iterations,
            q(true) / 1e3,
            q(false) / 1e3
        );
    }
    assert_eq!(inner.len(), 1, "a single contact on the inner wheel");
    Case {
        inner: inner[0].clone(),
        outer,
        inner_q: q(true),
        outer_q: q(false),
    }
}

/// The paper's qualitative facts on the third axle (the leading axle of the first Jacobs
/// bogie): the inner (left) wheel has a single tread contact (|δ| < 0.1 rad); the outer
/// wheel touches at the flange root and on the flange; higher μ (Case 2) or higher speed
/// (Case 3) lower the angle of attack and the lateral creepage η of the inner wheel; Case 3
/// transfers load from the inner to the outer wheel.
///
/// The outer wheel, strip-wise (the default): one conformal patch from the flange root
/// onto the flank (strips loaded from 14° to 78° in Case 1), its load-weighted normal
/// between 0.5 and 1 rad, as CONTACT's elastic solution of S1002 on 60E1 is beyond 6.5 mm
/// of shift (one patch, 66° to 46°, `tests/strips_contact.rs`). The paper's two patches
/// (root + flange, the flange one at 70° > 1 rad) are those of the multi-Hertzian model,
/// checked too.
#[test]
fn x60_paper_cases() {
    let (c1, c2, c3) = (case(60.0, 0.35), case(60.0, 0.6), case(86.0, 0.35));
    for c in [&c1, &c2, &c3] {
        assert_eq!(
            c.inner.side, 0,
            "left curve: the inner wheel is the left one"
        );
        assert!(c.inner.patch.point.contact_angle.abs() < 0.1, "tread");
        assert!(c.inner.angle_of_attack > 0.0 && c.inner.patch.eta > 0.0);
        assert_eq!(c.outer.len(), 1, "one conformal patch on the outer wheel");
        let delta = c.outer[0].patch.point.contact_angle.abs();
        assert!(delta > 0.5 && delta < 1.0, "root to flank: {delta}");
    }
    for (v, mu) in [(60.0, 0.35), (60.0, 0.6), (86.0, 0.35)] {
        let c = case_with(v, mu, ContactModel::MultiHertz);
        assert_eq!(c.outer.len(), 2, "flange root + flange on the outer wheel");
        let flange = c
            .outer
            .iter()
            .map(|p| p.patch.point.contact_angle.abs())
            .fold(0.0, f64::max);
        assert!(flange > 1.0, "flange contact: {flange}");
    }
    let (a1, a2, a3) = (
        c1.inner.angle_of_attack,
        c2.inner.angle_of_attack,
        c3.inner.angle_of_attack,
    );
    assert!(a2 < a1 && a3 < a1, "{a1} {a2} {a3}");
    assert!(c2.inner.patch.eta < c1.inner.patch.eta && c3.inner.patch.eta < c1.inner.patch.eta);
    assert!(c3.inner_q < c1.inner_q && c3.outer_q > c1.outer_q);
}
