//! The low-level gap-minima primitive: consistency, penetration, symmetry, reuse.

use contact::geometry::{ContactGeometry, GapScratch, Pose, RigidSolver, Side, Track, Wheelset};
use contact::profiles::Profile;

fn geometry() -> ContactGeometry {
    ContactGeometry::new(
        &Profile::s1002(),
        &Profile::rail_60e1(),
        Track::default(),
        Wheelset::default(),
    )
    .unwrap()
}

#[test]
fn rigid_pose_touches_and_lowering_penetrates_by_the_envelope_rate() {
    let g = geometry();
    let beta = Track::default().inclination;
    let mut solver = RigidSolver::new(&g);
    let (mut scratch, mut out) = (GapScratch::new(), Vec::new());
    for (shift, yaw) in [(0.002, 0.0), (0.0035, -0.004), (0.008, 0.01), (-0.007, 0.0)] {
        let sol = solver.solve(shift, yaw).unwrap();
        for side in Side::BOTH {
            g.gap_minima(&sol.pose, side, &mut scratch, &mut out)
                .unwrap();
            let main = out[0];
            assert!(
                main.gap.abs() < 1e-9,
                "shift {shift}: main gap {}",
                main.gap
            );
            assert!((main.wheel_y - sol.contacts[side.index()][0].wheel_y).abs() < 1e-7);
            // Lower the wheelset by 50 µm: the minimum becomes a penetration of
            // δ (cos β - h'_r sin β) to first order (envelope theorem); second-order
            // terms are κ δ² < 1e-10 m here.
            let d = 50e-6;
            let low = Pose {
                vertical: sol.pose.vertical - d,
                ..sol.pose
            };
            g.gap_minima(&low, side, &mut scratch, &mut out).unwrap();
            let slope = (main.contact_angle - beta).tan();
            let expect = -d * (beta.cos() - slope * beta.sin());
            assert!(
                (out[0].gap - expect).abs() < 2e-9,
                "{} vs {expect}",
                out[0].gap
            );
            let own = out[0].contact_angle - beta;
            assert!(
                out[0].gap < 0.0
                    && (out[0].normal_gap / (out[0].gap * own.cos()) - 1.0).abs() < 1e-12
            );
            // gap_at evaluates the same function at any wheel coordinate.
            let at = g.gap_at(&low, side, out[0].wheel_y).unwrap();
            assert!((at.gap - out[0].gap).abs() < 1e-15);
            assert!(g.gap_at(&low, side, out[0].wheel_y + 2e-3).unwrap().gap > out[0].gap);
        }
    }
}

#[test]
fn gap_gradient_matches_finite_differences() {
    let g = geometry();
    let (mut scratch, mut out) = (GapScratch::new(), Vec::new());
    let base = Pose {
        lateral: -0.0045,
        vertical: 2e-4,
        roll: -3e-4,
        yaw: 0.008,
    };
    for side in Side::BOTH {
        g.gap_minima(&base, side, &mut scratch, &mut out).unwrap();
        for m in out.clone() {
            let grad = g.gap_gradient(&base, side, &m);
            // Central differences of the refined minimum (h = 1e-6): error O(h²·curvature)
            // plus the 1e-10 m refinement tolerance / h, below 1e-4.
            for (k, h) in [(0, 1e-6), (1, 1e-6), (2, 1e-6), (3, 1e-6)] {
                let bump = |d: f64| {
                    let mut p = base;
                    match k {
                        0 => p.lateral += d,
                        1 => p.vertical += d,
                        2 => p.roll += d,
                        _ => p.yaw += d,
                    }
                    let (mut s2, mut o2) = (GapScratch::new(), Vec::new());
                    g.gap_minima(&p, side, &mut s2, &mut o2).unwrap();
                    o2.iter()
                        .min_by(|a, b| {
                            (a.wheel_y - m.wheel_y)
                                .abs()
                                .total_cmp(&(b.wheel_y - m.wheel_y).abs())
                        })
                        .unwrap()
                        .gap
                };
                let fd = (bump(h) - bump(-h)) / (2.0 * h);
                assert!(
                    (fd - grad[k]).abs() < 1e-4 * (1.0 + fd.abs()),
                    "{side:?} y_w {} d{k}: {fd} vs {}",
                    m.wheel_y,
                    grad[k]
                );
            }
        }
    }
}

#[test]
fn mirrored_pose_swaps_the_wheels() {
    let g = geometry();
    let (mut scratch, mut a, mut b) = (GapScratch::new(), Vec::new(), Vec::new());
    let p = Pose {
        lateral: 0.004,
        vertical: -2e-5,
        roll: 3e-4,
        yaw: 0.0,
    };
    let q = Pose {
        lateral: -0.004,
        roll: -3e-4,
        ..p
    };
    g.gap_minima(&p, Side::Left, &mut scratch, &mut a).unwrap();
    g.gap_minima(&q, Side::Right, &mut scratch, &mut b).unwrap();
    assert_eq!(a.len(), b.len());
    for (m, n) in a.iter().zip(&b) {
        assert!((m.gap - n.gap).abs() < 1e-12 && (m.wheel_y - n.wheel_y).abs() < 1e-9);
        assert!((m.contact_angle - n.contact_angle).abs() < 1e-9);
        assert!((m.wheel_point[1] + n.wheel_point[1]).abs() < 1e-9);
    }
}

#[test]
fn two_point_contact_at_the_tread_to_throat_jump() {
    // S1002 on 60E1 1:40 without yaw: between 4.75 and 5.0 mm the right wheel's contact
    // jumps from the tread (y_w ≈ -17 mm) to the throat (y_w ≈ -28 mm). At the jump both
    // are gap minima touching the rail at once: two-point contact.
    let g = geometry();
    let mut solver = RigidSolver::new(&g);
    let on_throat =
        |s: &mut RigidSolver, x: f64| s.solve(x, 0.0).unwrap().contacts[1][0].wheel_y < -0.022;
    let (mut a, mut b) = (4.5e-3, 5.5e-3);
    assert!(!on_throat(&mut solver, a) && on_throat(&mut solver, b));
    for _ in 0..40 {
        let m = 0.5 * (a + b);
        if on_throat(&mut solver, m) {
            b = m
        } else {
            a = m
        }
    }
    for x in [a, b] {
        let sol = solver.solve(x, 0.0).unwrap();
        let right = &sol.contacts[1];
        assert!(right.len() >= 2, "{right:?}");
        assert!(right[0].gap.abs() < 1e-9);
        // The other minimum closes to within 0.1 µm (the bisection is to 1e-12 m of shift).
        assert!(right[1].gap < 1e-7, "second gap {}", right[1].gap);
        let (tread, throat) = if right[0].wheel_y > right[1].wheel_y {
            (right[0], right[1])
        } else {
            (right[1], right[0])
        };
        assert!(tread.wheel_y > -0.020 && throat.wheel_y < -0.025);
        // The throat is steeper (contact angle) and larger (rolling radius).
        assert!(throat.contact_angle > tread.contact_angle + 0.1);
        assert!(throat.rolling_radius > tread.rolling_radius + 1e-3);
        // Throat (section C, hollow) against the R13/R80 corner: wheel curvature negative.
        assert!(throat.wheel_curvature < 0.0 && throat.rail_curvature > 0.0);
    }
    println!("tread/throat jump at {:.4} mm", a * 1e3);
}

#[test]
fn reuses_its_buffers_and_rejects_bad_poses() {
    let g = geometry();
    let (mut scratch, mut out) = (
        GapScratch::new(),
        Vec::with_capacity(contact::geometry::MAX_MINIMA),
    );
    let p = Pose {
        lateral: -0.003,
        ..Pose::default()
    };
    g.gap_minima(&p, Side::Right, &mut scratch, &mut out)
        .unwrap();
    let ptr = out.as_ptr();
    for i in 0..100 {
        let q = Pose {
            lateral: -0.003 + i as f64 * 1e-5,
            yaw: 1e-4 * i as f64,
            ..p
        };
        g.gap_minima(&q, Side::Right, &mut scratch, &mut out)
            .unwrap();
    }
    assert_eq!(ptr, out.as_ptr(), "the output buffer was reallocated");
    let bad = Pose {
        roll: f64::NAN,
        ..p
    };
    let e = g
        .gap_minima(&bad, Side::Left, &mut scratch, &mut out)
        .unwrap_err();
    assert!(e.to_string().contains("roll"));
    assert!(g.gap_at(&bad, Side::Left, 0.0).is_none());
}

#[test]
fn bad_setups_name_the_argument() {
    let (w, r) = (Profile::s1002(), Profile::rail_60e1());
    let t = Track {
        gauge: -1.0,
        ..Track::default()
    };
    assert!(
        ContactGeometry::new(&w, &r, t, Wheelset::default())
            .unwrap_err()
            .to_string()
            .contains("gauge")
    );
    let ws = Wheelset {
        wheel_radius: f64::NAN,
        ..Wheelset::default()
    };
    assert!(
        ContactGeometry::new(&w, &r, Track::default(), ws)
            .unwrap_err()
            .to_string()
            .contains("wheel_radius")
    );
    assert!(ContactGeometry::new(&r, &w, Track::default(), Wheelset::default()).is_err());
    let g = geometry();
    let mut s = RigidSolver::new(&g);
    assert!(
        s.solve(f64::INFINITY, 0.0)
            .unwrap_err()
            .to_string()
            .contains("lateral_shift")
    );
    // Far off the rail: an error, not a panic.
    assert!(s.solve(0.2, 0.0).is_err());
}

mod robustness {
    use super::*;
    use contact::profiles::Kind;
    use proptest::prelude::*;

    fn profile(kind: Kind, pts: &[(f64, f64)]) -> Option<Profile> {
        let mut v: Vec<(f64, f64)> = pts.to_vec();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v.dedup_by(|a, b| a.0 == b.0);
        let (y, z): (Vec<f64>, Vec<f64>) = v.into_iter().unzip();
        Profile::from_points(&y, &z, kind, 0.0).ok()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 150, .. ProptestConfig::default() })]
        /// Arbitrary (even absurd) profiles and poses: results or errors, never a panic.
        #[test]
        fn no_profile_or_pose_panics(
            w in proptest::collection::vec((-0.08f64..0.08, -0.03f64..0.03), 4..25),
            r in proptest::collection::vec((-0.05f64..0.05, -0.04f64..0.01), 4..25),
            shift in -0.03f64..0.03, yaw in -0.1f64..0.1, gh in 0.0f64..0.05,
        ) {
            let (Some(w), Some(r)) = (profile(Kind::Wheel, &w), profile(Kind::Rail, &r)) else { return Ok(()); };
            let track = Track { gauge_height: gh, ..Track::default() };
            if let Ok(g) = ContactGeometry::new(&w, &r, track, Wheelset::default()) {
                let _ = RigidSolver::new(&g).solve(shift, yaw);
                let (mut s, mut out) = (GapScratch::new(), Vec::new());
                let pose = Pose { lateral: shift, vertical: -0.001, roll: 0.01, yaw };
                let _ = g.gap_minima(&pose, Side::Left, &mut s, &mut out);
                let _ = contact::geometry::conicity::equivalent_conicity(&g, 0.003);
            }
        }
    }
}
