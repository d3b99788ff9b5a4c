//! Manchester contact benchmark, case A-2.2 (CONTACT's reference output, Apache-2.0).

use contact::geometry::{ContactGeometry, Pose, Side, Track, Wheelset};
use contact::profiles::Profile;
use std::path::PathBuf;

fn reference(name: &str) -> PathBuf {
    squeal_core::reference::file("contact-benchmarks", name)
}

/// One CONTACT case: the contact reference location (mm, rad) and the prescribed roll.
#[derive(Debug, Clone, Copy)]
struct Case {
    shift: f64,
    yaw: f64,
    roll: f64,
    xcp_tr: f64,
    ycp_tr: f64,
    delta_tr: f64,
    ycp_w: f64,
}

fn floats(line: &str) -> Vec<f64> {
    line.split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect()
}

/// Parse the `.inp` (shift, yaw, roll per case) and the `.ref_out` (contact locations).
fn cases(side: &str) -> Vec<Case> {
    let inp = std::fs::read_to_string(reference(&format!("mbench_a22_{side}.inp"))).unwrap();
    let poses: Vec<Vec<f64>> = inp
        .lines()
        .filter(|l| l.contains("S, Y, FZ, ROLL, YAW, PITCH"))
        .map(floats)
        .collect();
    let out = std::fs::read_to_string(reference(&format!("mbench_a22_{side}.ref_out"))).unwrap();
    let lines: Vec<&str> = out.lines().collect();
    let mut loc = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        if l.contains("CONTACT REFERENCE LOCATION") {
            let tr = floats(lines[i + 2]);
            assert!(
                lines[i + 4].contains("YCP(W)"),
                "unexpected layout at line {}",
                i + 5
            );
            let w = floats(lines[i + 5]);
            loc.push((tr, w));
        }
    }
    assert_eq!(poses.len(), 21, "21 shifts in the input");
    assert_eq!(loc.len(), 21, "one contact patch per case in the output");
    poses
        .iter()
        .zip(loc)
        .map(|(p, (tr, w))| Case {
            shift: p[1] * 1e-3,
            roll: p[3],
            yaw: p[4],
            xcp_tr: tr[0] * 1e-3,
            ycp_tr: tr[1] * 1e-3,
            delta_tr: tr[3],
            ycp_w: w[1] * 1e-3,
        })
        .collect()
}

fn geometry(cant_file: bool) -> ContactGeometry {
    let cant = (1.0_f64 / 40.0).atan();
    let (wheel, rail) = if cant_file {
        (
            Profile::read(&reference("MBench_S1002_v3.prw"), None, 0.0, 0.0).unwrap(),
            Profile::read(&reference("MBench_UIC60_v3.prr"), None, cant, 0.0).unwrap(),
        )
    } else {
        (Profile::s1002(), Profile::rail_60e1())
    };
    let track = Track {
        gauge: 1.435,
        gauge_height: 0.014,
        inclination: cant,
    };
    ContactGeometry::new(&wheel, &rail, track, Wheelset::default()).unwrap()
}

/// Solve the 21 shifts with CONTACT's yaw (CONTACT's z points down: our yaw is -YAW).
fn solve(g: &ContactGeometry, cs: &[Case]) -> Vec<contact::geometry::RigidContact> {
    let mut solver = contact::geometry::RigidSolver::new(g);
    cs.iter()
        .map(|c| solver.solve(c.shift, -c.yaw).unwrap())
        .collect()
}

/// Cases near a contact-point jump, where a rigid and an elastic solution must differ:
/// the contact moves > 2 mm from a neighbouring shift (in either solution), or a second
/// gap minimum is within 0.02 mm of touching (the elastic patch then spans both).
fn near_jump(ours: &[f64], theirs: &[f64], second_gap: &[f64], i: usize) -> bool {
    let moved = |v: &[f64]| {
        (i > 0 && (v[i] - v[i - 1]).abs() > 2e-3)
            || (i + 1 < v.len() && (v[i + 1] - v[i]).abs() > 2e-3)
    };
    moved(ours) || moved(theirs) || second_gap[i] < 0.02e-3
}

#[test]
fn manchester_a22_positions_and_angles() {
    let g = geometry(true);
    let right = cases("right");
    let left = cases("left");
    for c in left.iter().zip(&right) {
        assert_eq!(
            (c.0.shift, c.0.yaw, c.0.roll),
            (c.1.shift, c.1.yaw, c.1.roll)
        );
    }
    let sol = solve(&g, &right);
    let mut compared = 0;
    let jumps: Vec<Vec<bool>> = [(0usize, &left), (1, &right)]
        .iter()
        .map(|(k, cs)| {
            let ours: Vec<f64> = sol
                .iter()
                .map(|r| r.contacts[*k][0].rail_point[1])
                .collect();
            let theirs: Vec<f64> = cs.iter().map(|c| -c.ycp_tr).collect();
            let second: Vec<f64> = sol
                .iter()
                .map(|r| r.contacts[*k].get(1).map_or(f64::INFINITY, |m| m.gap))
                .collect();
            (0..cs.len())
                .map(|i| near_jump(&ours, &theirs, &second, i))
                .collect()
        })
        .collect();
    for (k, cs) in [(0usize, &left), (1, &right)] {
        // CONTACT: y to the right, left-wheel profile coordinates mirrored.
        let s = if k == 0 { 1.0 } else { -1.0 };
        let ours: Vec<f64> = sol.iter().map(|r| r.contacts[k][0].rail_point[1]).collect();
        let theirs: Vec<f64> = cs.iter().map(|c| -c.ycp_tr).collect();
        for (i, c) in cs.iter().enumerate() {
            let m = &sol[i].contacts[k][0];
            let tag = format!(
                "{} wheel, shift {:.1} mm",
                if k == 0 { "left" } else { "right" },
                c.shift * 1e3
            );
            assert!(m.gap.abs() < 1e-9, "{tag}: not touching");
            if jumps[k][i] {
                continue;
            }
            compared += 1;
            let flange = m.contact_angle > 0.5;
            // Tolerances: the largest deviation measured over the compared contacts plus a
            // stated margin (about a third), so a regression shows. Flange (R13 corner
            // against the flange face, relative curvature > 1/20 mm): the contact point is
            // sharply defined and the elastic patch narrow; measured 0.011 mm on the track,
            // 0.026 mm on the wheel profile, 2.1 mrad. Tread (R300/R80 against the 1:40
            // tread, relative curvature < 1/100 mm): the 10 kN patch is ~10 mm wide and the
            // gap is not symmetric about its minimum, so CONTACT's reference point sits up to
            // 0.28 mm from the rigid point (the left wheel at 1.0-1.5 mm shift; see
            // `tread_offsets_are_the_elastic_patch`); the angles then differ by the rail
            // slope over that distance, measured 1.1 mrad.
            let (dy, dy_wheel, dd, dx) = if flange {
                (0.015e-3, 0.035e-3, 3e-3, 0.15e-3)
            } else {
                // lead: measured 0.011 mm, 0.03 mm (2.7×)
                (0.30e-3, 0.30e-3, 1.5e-3, 0.03e-3)
            };
            let d_track = (ours[i] - theirs[i]).abs();
            assert!(
                d_track < dy,
                "{tag}: track position {} vs CONTACT {} mm",
                ours[i] * 1e3,
                theirs[i] * 1e3
            );
            // The same offset shows on the wheel profile. One sign convention: CONTACT's
            // y runs to the right and mirrors the left wheel's profile coordinate (s = +1
            // left, −1 right); ours is side-independent and positive towards the field side.
            // (The other sign is 13-89 mm off on every row.)
            let d_wheel = (s * -m.wheel_y - c.ycp_w).abs();
            assert!(
                d_wheel < dy_wheel,
                "{tag}: wheel position {} vs CONTACT {} mm",
                s * -m.wheel_y * 1e3,
                c.ycp_w * 1e3
            );
            let delta = -s * -c.delta_tr; // ours is side-independent, positive towards the flange
            assert!(
                (m.contact_angle - delta).abs() < dd,
                "{tag}: angle {} vs {}",
                m.contact_angle,
                delta
            );
            // Contact lead under yaw, from the exact trace line.
            assert!(
                (m.wheel_point[0] - c.xcp_tr).abs() < dx,
                "{tag}: x {} vs {}",
                m.wheel_point[0],
                c.xcp_tr
            );
            // CONTACT's prescribed roll within 2 % + 5 µrad (3.7 µm of wheel height at the
            // contact; at small shifts the roll itself is only 20-60 µrad).
            // The roll belongs to the wheelset: skipped when the other wheel jumps.
            let jump_other = jumps[1 - k][i];
            assert!(
                jump_other || (sol[i].pose.roll - c.roll).abs() <= 0.02 * c.roll.abs() + 5e-6,
                "{tag}: roll {} vs {}",
                sol[i].pose.roll,
                c.roll
            );
        }
    }
    // 9 of the 42 fall near the jumps at 0, 0.5, 4.5-5.0 and 6.0-6.5 mm.
    assert!(compared >= 33, "only {compared} of 42 contacts compared");
}

/// Shift (m) at which the right wheel's main contact first reaches the flange (δ > 0.6 rad).
fn flange_onset(g: &ContactGeometry) -> f64 {
    let mut solver = contact::geometry::RigidSolver::new(g);
    let flanging = |solver: &mut contact::geometry::RigidSolver, s: f64| {
        solver.solve(s, -2.4 * s).unwrap().contacts[1][0].contact_angle > 0.6
    };
    let (mut a, mut b) = (4e-3, 9e-3);
    assert!(!flanging(&mut solver, a) && flanging(&mut solver, b));
    for _ in 0..30 {
        let m = 0.5 * (a + b);
        if flanging(&mut solver, m) {
            b = m
        } else {
            a = m
        }
    }
    b
}

#[test]
fn flange_contact_onset_between_6_and_6_5_mm() {
    // CONTACT: flange root at 6.0 mm (δ = 0.42), flange at 6.5 mm (δ = 1.16).
    for (name, g) in [
        ("benchmark files", geometry(true)),
        ("analytic S1002/60E1", geometry(false)),
    ] {
        let s = flange_onset(&g);
        assert!(
            s > 6.0e-3 && s < 6.5e-3,
            "{name}: flange onset at {} mm",
            s * 1e3
        );
    }
}

/// CONTACT's normal approach per case (mm → m), from the `APPROACH` column.
fn approaches(side: &str) -> Vec<f64> {
    let out = std::fs::read_to_string(reference(&format!("mbench_a22_{side}.ref_out"))).unwrap();
    let l: Vec<&str> = out.lines().collect();
    (0..l.len())
        .filter(|&i| l[i].contains("APPROACH"))
        .map(|i| floats(l[i + 1])[3] * 1e-3)
        .collect()
}

#[test]
fn tread_offsets_are_the_elastic_patch() {
    // Why the tread tolerance is 0.3 mm: lower the rigid wheelset by CONTACT's own
    // approach (16-25 µm) and take the middle of the interpenetration region (the patch
    // of a simple "overlap" model). On the tread CONTACT's reference location always lies
    // between that middle and the rigid point (pressure concentrates towards the deepest
    // penetration), so the rigid-elastic difference is the patch asymmetry, not an error.
    let g = geometry(true);
    let right = cases("right");
    let sol = solve(&g, &right);
    let mut checked = 0;
    for (k, name, side) in [(0usize, "left", Side::Left), (1, "right", Side::Right)] {
        let cs = cases(name);
        let appr = approaches(name);
        assert_eq!(appr.len(), 21);
        for (i, r) in sol.iter().enumerate() {
            let m = r.contacts[k][0];
            // Tread contacts with a single minimum nearby (no two-point state).
            if m.contact_angle > 0.2
                || r.contacts[k].get(1).is_some_and(|q| q.gap < 0.05e-3)
                || i < 2
            {
                continue;
            }
            let low = Pose {
                vertical: r.pose.vertical - appr[i],
                ..r.pose
            };
            let gap = |y: f64| g.gap_at(&low, side, y).map_or(1.0, |q| q.gap);
            let (mut a, mut b) = (m.wheel_y, m.wheel_y);
            while gap(a) < 0.0 {
                a -= 1e-6;
            }
            while gap(b) < 0.0 {
                b += 1e-6;
            }
            let mid = g.gap_at(&low, side, 0.5 * (a + b)).unwrap().rail_point[1];
            let (lo, hi) = (mid.min(m.rail_point[1]), mid.max(m.rail_point[1]));
            let theirs = -cs[i].ycp_tr;
            // 0.02 mm slack: CONTACT's 0.2 mm grid.
            assert!(
                theirs > lo - 0.02e-3 && theirs < hi + 0.02e-3,
                "{name} {i}: {theirs} not in [{lo}, {hi}]"
            );
            checked += 1;
        }
    }
    assert!(checked >= 20, "{checked}");
}
