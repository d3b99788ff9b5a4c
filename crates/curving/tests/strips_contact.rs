//! The strip-wise normal contact (`curving::strips`) against CONTACT's elastic
//! (non-Hertzian) solution of the Manchester benchmark, case: S1002 on UIC60 (60E1)
//! at 1:40, shifts 0–10 mm with 2.4 mrad of yaw per mm, 10 kN per wheel (CONTACT's
//! reference output in `../shared/reference/contact-benchmarks`, Apache-2.0).
//!
//! For each shift the wheelset takes its rigid pose (our `RigidSolver`, CONTACT's roll)
//! and is lowered until the strips carry CONTACT's normal force on the wheel; then the
//! load-weighted contact angle and wheel position and the deepest penetration are compared
//! with CONTACT's contact reference location and approach.

use contact::geometry::{RigidSolver, Side};
use contact::profiles::Profile;
use curving::laws::{Material, MechanicsCreep};
use curving::profile_geometry::ProfileGeometry;
use curving::strips::StripContact;
use curving::wheelrail::{Kinematics, WheelRailContact, WheelsetContact, WheelsetPose};
use curving::{Direction, Track};
use std::sync::Arc;

fn reference(name: &str) -> String {
    let p = squeal_core::reference::file("contact-benchmarks", name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn floats(line: &str) -> Vec<f64> {
    line.split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect()
}

/// CONTACT's case: shift, yaw (its sign), normal force (N), approach (m), contact angle
/// (rad, its sign), wheel-profile position (m, its sign).
struct Case {
    shift: f64,
    yaw: f64,
    normal: f64,
    approach: f64,
    delta: f64,
    wheel_y: f64,
}

fn cases(side: &str) -> Vec<Case> {
    let inp = reference(&format!("mbench_a22_{side}.inp"));
    let poses: Vec<Vec<f64>> = inp
        .lines()
        .filter(|l| l.contains("S, Y, FZ, ROLL, YAW, PITCH"))
        .map(floats)
        .collect();
    let out = reference(&format!("mbench_a22_{side}.ref_out"));
    let lines: Vec<&str> = out.lines().collect();
    let mut rows = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        if l.contains("CONTACT REFERENCE LOCATION") {
            let tr = floats(lines[i + 2]);
            let w = floats(lines[i + 5]);
            let k = (i..lines.len())
                .find(|&k| lines[k].contains("FN          FX"))
                .unwrap();
            assert!(
                lines[k + 2].contains("APPROACH"),
                "layout at line {}",
                k + 3
            );
            rows.push((
                tr[3],
                w[1],
                floats(lines[k + 1])[0],
                floats(lines[k + 3])[3],
            ));
        }
    }
    assert_eq!((poses.len(), rows.len()), (21, 21));
    poses
        .iter()
        .zip(rows)
        .map(|(p, (delta, wy, n, approach))| Case {
            shift: p[1] * 1e-3,
            yaw: p[4],
            normal: n,
            approach: approach * 1e-3,
            delta,
            wheel_y: wy * 1e-3,
        })
        .collect()
}

/// Our result for one wheel at CONTACT's normal force: (deepest penetration, contact
/// angle of the load-weighted normal, load-weighted wheel position, patches).
fn ours(c: &StripContact, side: Side, case: &Case) -> (f64, f64, f64, usize) {
    let g = c.geometry.inner();
    let rigid = RigidSolver::new(g)
        .solve(case.shift, -case.yaw)
        .unwrap()
        .pose;
    let kin = Kinematics {
        speed: 2.0,
        curvature: 0.0,
        cant_angle: 0.0,
        spin: 2.0 / 0.46,
    };
    let track = Track::new(1e9, Direction::Left, 0.0).unwrap();
    let mut out = WheelsetContact::default();
    let mut load = |dz: f64| {
        let pose = WheelsetPose {
            y: rigid.lateral,
            z: rigid.vertical - dz,
            roll: rigid.roll,
            yaw: rigid.yaw,
        };
        c.evaluate(&pose, &kin, &track, &mut out).unwrap();
        let mine = out.patches.iter().filter(|p| p.point.side == side.index());
        mine.map(|p| p.normal_force).sum::<f64>()
    };
    // Bisection on the lowering (the load grows monotonically with it).
    let (mut lo, mut hi) = (0.0, 2e-4);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if load(mid) < case.normal {
            lo = mid
        } else {
            hi = mid
        }
    }
    load(hi);
    let mine: Vec<_> = out
        .patches
        .iter()
        .filter(|p| p.point.side == side.index())
        .collect();
    let n: f64 = mine.iter().map(|p| p.normal_force).sum();
    let (sy, sz) = mine.iter().fold((0.0, 0.0), |(y, z), p| {
        let (s, c) = p.point.contact_angle.sin_cos();
        (y + p.normal_force * s, z + p.normal_force * c)
    });
    let depth = mine.iter().map(|p| -p.point.gap).fold(0.0, f64::max);
    let wy = mine
        .iter()
        .map(|p| p.normal_force * p.point.wheel_y)
        .sum::<f64>()
        / n;
    (depth, side.sign() * sy.atan2(sz), wy, mine.len())
}

/// The default strip-wise contact (SHE creep) of S1002 on 60E1 at `t`'s gauge.
fn strip_contact(t: &Track) -> StripContact {
    let m = Material::default();
    StripContact {
        geometry: Arc::new(
            ProfileGeometry::new(&Profile::s1002(), &Profile::rail_60e1(), t, 1.360, 0.46).unwrap(),
        ),
        law: contact::mechanics::strips::StripLaw::new(m.contact_modulus().unwrap()).unwrap(),
        creep: Arc::new(MechanicsCreep {
            model: contact::mechanics::CreepModel::ShenHedrickElkins,
            shear_modulus: m.shear_modulus(),
            poisson: m.poisson,
        }),
    }
}

#[test]
fn manchester_a22_normal_contact() {
    let t = Track::new(1e9, Direction::Left, 0.0).unwrap();
    let c = strip_contact(&t);
    let (mut angle, mut approach) = (0.0_f64, 0.0_f64);
    let mut position = [0.0_f64; 2]; // tread, flange
    for (side, name) in [(Side::Left, "left"), (Side::Right, "right")] {
        let s = side.sign();
        for case in cases(name) {
            let (depth, delta, wy, n) = ours(&c, side, &case);
            // CONTACT: y to the right, the left wheel's profile coordinate mirrored.
            let (their_delta, ours_y) = (s * case.delta, s * -wy);
            eprintln!(
                "{name} {:4.1} mm: approach {:.4} / CONTACT {:.4} mm; δ {:6.2} / {:6.2}°; \
                 wheel y {:6.2} / {:6.2} mm; {n} patch(es)",
                case.shift * 1e3,
                depth * 1e3,
                case.approach * 1e3,
                delta.to_degrees(),
                their_delta.to_degrees(),
                ours_y * 1e3,
                case.wheel_y * 1e3,
            );
            let tag = format!("{name} wheel, {:.1} mm", case.shift * 1e3);
            if side == Side::Right && (case.shift - 5e-3).abs() < 1e-9 {
                // Where the contact jumps from the tread to the flange root, CONTACT
                // reports one patch (its reference point between the two, 16.6°); the
                // strips find both, the root one still separate (9.7° load-weighted).
                assert_eq!(n, 2, "{tag}");
                assert!(delta > 0.0 && delta < their_delta, "{tag}");
                continue;
            }
            assert_eq!(n, 1, "{tag}");
            angle = angle.max((delta - their_delta).abs());
            let k = usize::from(their_delta.abs() > 0.3);
            position[k] = position[k].max((ours_y - case.wheel_y).abs());
            approach = approach.max((depth / case.approach - 1.0).abs());
        }
    }
    // Tolerances: the largest deviation measured over the 41 compared cases, plus about a
    // third, so a regression shows. Strips are a Winkler bed calibrated on Hertz: no
    // elastic coupling between strips, so the approach of a non-Hertzian patch differs
    // from CONTACT's (measured up to 17 % at the flange onset, 6.5 mm, and 12 % centred,
    // where the tread gap is flat and wide); the load-weighted normal and the load centre
    // follow CONTACT's within 0.32° everywhere, and on the flange root and the flange
    // (19° to 66°, the conformal patch from 66° to 46°) within 0.08 mm. On the tread, where the gap is flat over 10–13 mm, the
    // load centre differs by up to 1.1 mm (0.5 mm shift on the right wheel, where the
    // contact runs 8 mm across the tread in 0.5 mm of shift).
    eprintln!(
        "max |Δδ| {:.3}°, |Δy| tread {:.3} flange {:.3} mm, approach {:.1} %",
        angle.to_degrees(),
        position[0] * 1e3,
        position[1] * 1e3,
        approach * 100.0
    );
    assert!(
        angle < 0.42_f64.to_radians(),
        "contact angle off by {}°",
        angle.to_degrees()
    );
    assert!(
        position[0] < 1.5e-3,
        "tread load centre off by {} mm",
        position[0] * 1e3
    );
    assert!(
        position[1] < 0.1e-3,
        "flange load centre off by {} mm",
        position[1] * 1e3
    );
    assert!(approach < 0.22, "approach off by {} %", approach * 100.0);
}

/// Continuity through the flange onset (the multi-Hertzian zones' test in
/// `profile_geometry`, which allows one conformal-valley jump): the right wheel's normal
/// load, swept in 1 µm steps of shift from 5.8 to 6.8 mm at a fixed height 80 µm below the
/// rigid pose of 6.25 mm, for three yaws. Bound per step: 5 % + 1.5 kN, with no exception
/// (the zones jump by up to 57 kN there, docs/curving.md); and the wheelset's force (normal
/// and creep, μ 0.35) changes per step by at most a few times its previous step (a kink
/// where a strip enters, never a jump).
#[test]
fn strip_loads_are_continuous_through_the_flange_onset() {
    let t = Track::new(300.0, Direction::Left, 0.0).unwrap();
    let c = strip_contact(&t);
    let kin = Kinematics {
        speed: 16.7,
        curvature: 1.0 / 300.0,
        cant_angle: 0.0,
        spin: 16.7 / 0.46,
    };
    let mut out = WheelsetContact::default();
    for yaw in [-6e-3, 0.0, 6e-3] {
        let p0 = RigidSolver::new(c.geometry.inner())
            .solve(6.25e-3, yaw)
            .unwrap()
            .pose;
        let (mut last_n, mut last_f, mut last_step): (Option<f64>, Option<[f64; 3]>, f64) =
            (None, None, f64::INFINITY);
        let mut loaded = 0;
        for i in 0..1000 {
            let shift = 5.8e-3 + i as f64 * 1e-6;
            let pose = WheelsetPose {
                y: -shift,
                z: p0.vertical - 8e-5,
                roll: p0.roll,
                yaw,
            };
            c.evaluate(&pose, &kin, &t, &mut out).unwrap();
            let n: f64 = out
                .patches
                .iter()
                .filter(|p| p.point.side == 1)
                .map(|p| p.normal_force)
                .sum();
            if let Some(l) = last_n.filter(|&l| l > 1e3) {
                loaded += 1;
                assert!(
                    (n - l).abs() < 0.05 * l + 1.5e3,
                    "yaw {yaw} shift {shift}: {l} -> {n}"
                );
            }
            if let Some(lf) = last_f {
                let step = (0..3)
                    .map(|k| (out.force[k] - lf[k]).abs())
                    .fold(0.0, f64::max);
                assert!(
                    step < 4.0 * last_step + 100.0,
                    "yaw {yaw} shift {shift}: step {step} after {last_step}"
                );
                last_step = step;
            }
            (last_n, last_f) = (Some(n), Some(out.force));
        }
        assert!(loaded > 500, "the sweep must load the wheel: {loaded}");
    }
}

/// (area, rolling extent, lateral extent) of one connected region of CONTACT's map.
type MapRegion = (f64, f64, f64);

/// CONTACT's contact area of each case: elements in contact (NCON, 0.2 × 0.2 mm) and the
/// contact map's connected regions, each as (elements, rolling extent, lateral extent) in m²
/// and m (rows of the map run along the rail profile, columns in the rolling direction).
fn contact_areas(side: &str) -> Vec<(f64, Vec<MapRegion>)> {
    const CELL: f64 = 0.2e-3;
    let out = reference(&format!("mbench_a22_{side}.ref_out"));
    let lines: Vec<&str> = out.lines().collect();
    let mut res = Vec::new();
    let mut ncon = 0.0;
    for (i, l) in lines.iter().enumerate() {
        if l.contains("NPOT   NCON") {
            ncon = floats(lines[i + 1])[1];
        }
        if !l.contains("FORM OF THE CONTACT") {
            continue;
        }
        // Rows "  85   o . . S *" (spaced) or "  13  o...SS" (compact): the row number,
        // then one character per element once the spaces are removed.
        let mut grid: Vec<Vec<bool>> = Vec::new();
        for row in &lines[i + 1..] {
            let t = row.trim_start();
            let Some((num, rest)) = t.split_once(' ') else {
                break;
            };
            if num.parse::<u32>().is_err() {
                break;
            }
            grid.push(
                rest.chars()
                    .filter(|c| *c != ' ')
                    .map(|c| c == 'S' || c == '*')
                    .collect(),
            );
        }
        // 4-connected regions.
        let mut seen: Vec<Vec<bool>> = grid.iter().map(|r| vec![false; r.len()]).collect();
        let mut regions = Vec::new();
        for r0 in 0..grid.len() {
            for c0 in 0..grid[r0].len() {
                if !grid[r0][c0] || seen[r0][c0] {
                    continue;
                }
                let (mut n, mut rows, mut cols) = (0usize, (r0, r0), (c0, c0));
                let mut stack = vec![(r0, c0)];
                seen[r0][c0] = true;
                while let Some((r, c)) = stack.pop() {
                    n += 1;
                    rows = (rows.0.min(r), rows.1.max(r));
                    cols = (cols.0.min(c), cols.1.max(c));
                    let mut push = |rr: usize, cc: usize| {
                        if rr < grid.len() && cc < grid[rr].len() && grid[rr][cc] && !seen[rr][cc] {
                            seen[rr][cc] = true;
                            stack.push((rr, cc));
                        }
                    };
                    push(r + 1, c);
                    push(r, c + 1);
                    if r > 0 {
                        push(r - 1, c);
                    }
                    if c > 0 {
                        push(r, c - 1);
                    }
                }
                regions.push((
                    n as f64 * CELL * CELL,
                    (cols.1 - cols.0 + 1) as f64 * CELL,
                    (rows.1 - rows.0 + 1) as f64 * CELL,
                ));
            }
        }
        let mapped: f64 = regions.iter().map(|r| r.0).sum();
        assert!(
            (mapped - ncon * CELL * CELL).abs() < 1e-12,
            "{side}: map {mapped} vs NCON {ncon} at line {i}"
        );
        res.push((ncon * CELL * CELL, regions));
    }
    assert_eq!(res.len(), 21);
    res
}

/// The patch sizes against CONTACT's elastic contact area at the 21 shifts of each wheel
/// (issue 25): the strip patch's equivalent Hertz ellipse (`a`, `b`, what the squeal step
/// is handed on the full chain), Hertz on its load-weighted curvatures, and the strips'
/// rigid overlap, each beside CONTACT's element count and map extents.
#[test]
fn manchester_a22_patch_size() {
    use curving::laws::Material;
    use curving::patches::{loaded_patches, wheelset_contact};
    use std::f64::consts::PI;
    let t = Track::new(1e9, Direction::Left, 0.0).unwrap();
    let m = Material::default();
    let geometry = strip_contact(&t).geometry;
    let c = wheelset_contact(geometry.clone(), curving::ContactModel::Strips, &m).unwrap();
    let mut worst = [0.0_f64; 6]; // ellipse: area, length, width; then tread-only
    for (side, name) in [(Side::Left, "left"), (Side::Right, "right")] {
        for (case, (ncon, regions)) in cases(name).iter().zip(contact_areas(name)) {
            let ours = loaded_patches(
                &geometry,
                c.as_ref(),
                &m,
                case.shift,
                -case.yaw,
                side,
                case.normal,
            )
            .unwrap();
            let tag = format!("{name} {:4.1} mm", case.shift * 1e3);
            let one = regions.len() == 1 && ours.len() == 1;
            for p in &ours {
                let q = &p.patch;
                eprintln!(
                    "{tag} patch {}: N {:.2} kN δ {:6.2}°; ellipse {:.2} mm² {:.2} × {:.2} mm; \
                     Hertz(curv) {:.2} × {:.2} mm; overlap {:.2} mm² {:.2} × {:.2} mm",
                    p.index,
                    q.normal_force / 1e3,
                    q.point.contact_angle.to_degrees(),
                    PI * q.a * q.b * 1e6,
                    2e3 * q.a,
                    2e3 * q.b,
                    2e3 * p.hertz.0,
                    2e3 * p.hertz.1,
                    q.overlap[2] * 1e6,
                    q.overlap[1] * 1e3,
                    q.overlap[0] * 1e3,
                );
            }
            for r in &regions {
                eprintln!(
                    "{tag} CONTACT: {:.2} mm² {:.2} × {:.2} mm (NCON {:.2} mm², {} region(s))",
                    r.0 * 1e6,
                    r.1 * 1e3,
                    r.2 * 1e3,
                    ncon * 1e6,
                    regions.len()
                );
            }
            let (q, r) = (&ours[0].patch, &regions[0]);
            let area = PI * q.a * q.b / r.0 - 1.0;
            let (dl, dw) = ((2.0 * q.a - r.1).abs(), (2.0 * q.b - r.2).abs());
            if case.shift < 0.25e-3 || side == Side::Right && case.shift < 0.75e-3 {
                // Centred (and the right wheel at 0.5 mm): CONTACT's patch spans the flat S1002/60E1 gap over 14–16 mm (two
                // lobes joined by a neck); no Hertz ellipse is that shape. Measured: area
                // −17 to −25 %, width 5–7 mm short; the rigid overlap's width is within
                // 1.4 mm of CONTACT's (a flat gap's elastic region is its overlap).
                assert!(one, "{tag}");
                assert!((-0.27..-0.15).contains(&area), "{tag}: {area}");
                assert!(
                    (q.overlap[0] - r.2).abs() < 1.8e-3,
                    "{tag}: {}",
                    q.overlap[0]
                );
            } else if regions.len() != ours.len()
                || !one && side == Side::Right && case.shift < 5.25e-3
            {
                // Right wheel at 5.0 mm: CONTACT one patch of two regions, the strips two
                // patches (the flange root separate); per-patch sizes are not comparable.
                assert!(
                    (case.shift - 5e-3).abs() < 1e-9 && side == Side::Right,
                    "{tag}"
                );
            } else if q.point.contact_angle.abs() > 0.8 {
                // Conformal flange (46–66°): 0.6–0.8 mm wide, 3–4 of CONTACT's 0.2 mm cells,
                // so its element count resolves the area to ±30 % (perimeter × half a cell).
                // Measured: length within 0.63 mm, width 0.23 mm, area −7 to −29 %.
                assert!(one, "{tag}");
                assert!(dl < 0.9e-3 && dw < 0.35e-3, "{tag}: {dl} {dw}");
                assert!((-0.35..0.0).contains(&area), "{tag}: {area}");
                worst[3] = worst[3].max(dl);
                worst[4] = worst[4].max(dw);
                worst[5] = worst[5].max(area.abs());
            } else {
                // One patch on the tread or the flange root (single lobe): the acceptance
                // of issue 25 is 10 % and 1 mm. Measured: area within 6.7 %, extents within
                // 0.56 mm (CONTACT's cells are 0.2 mm); allowed 8 % and 0.8 mm.
                assert!(one, "{tag}");
                assert!(area.abs() < 0.08, "{tag}: area {area}");
                assert!(dl < 0.8e-3 && dw < 0.8e-3, "{tag}: {dl} {dw}");
                worst[0] = worst[0].max(area.abs());
                worst[1] = worst[1].max(dl);
                worst[2] = worst[2].max(dw);
            }
        }
    }
    eprintln!(
        "ellipse vs CONTACT, single-lobe tread/root: area {:.1} %, length {:.2} mm, width {:.2} \
         mm; flange: area {:.1} %, length {:.2} mm, width {:.2} mm",
        worst[0] * 100.0,
        worst[1] * 1e3,
        worst[2] * 1e3,
        worst[5] * 100.0,
        worst[3] * 1e3,
        worst[4] * 1e3
    );
}
