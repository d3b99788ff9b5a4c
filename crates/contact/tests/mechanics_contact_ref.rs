//! Hertz and FASTSIM against CONTACT's reference outputs (fastsim.ref_out, tractcurv.ref_out).
//! CONTACT's units are mm, N, N/mm² (MPa); converted to SI here.

use contact::mechanics::*;
use std::path::PathBuf;

/// CONTACT's benchmark outputs (`squeal_core::reference`, as the pytest fixture). Missing
/// data fails the test.
fn refdir() -> PathBuf {
    squeal_core::reference::dir("contact-benchmarks")
}

/// The fields of one CONTACT case that these tests use.
#[derive(Debug, Default, Clone)]
struct Case {
    number: usize,
    fastsim: bool,
    parabolic: bool,
    semiaxes_mm: Option<[f64; 2]>,
    curvatures_mm: Option<[f64; 2]>,
    flex_mm: Option<[f64; 3]>,
    creep: [f64; 3],  // CKSI, CETA, CPHI (1/mm)
    forces: [f64; 4], // FN, FX, FY, MZ (N, N·mm)
    fy_mu_n: f64,
    fx_mu_n: f64,
    approach_mm: f64,
    pmax: f64,
    mu: f64,
}

fn nums(line: &str) -> Vec<f64> {
    line.split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect()
}

fn parse(name: &str) -> Vec<Case> {
    let path = refdir().join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let lines: Vec<&str> = text.lines().collect();
    let mut cases = Vec::new();
    let mut cur: Option<Case> = None;
    let mut mu = 0.0;
    for (i, l) in lines.iter().enumerate() {
        let next = lines.get(i + 1).copied().unwrap_or("");
        if l.trim_start().starts_with("Case ") {
            if let Some(c) = cur.take() {
                cases.push(c);
            }
            cur = Some(Case {
                mu,
                number: nums(l)[0] as usize,
                ..Default::default()
            });
        }
        let Some(c) = cur.as_mut() else { continue };
        if l.contains("FASTSIM APPROACH") {
            c.fastsim = true;
        }
        if l.contains("PARABOLICAL TRACTION BOUND") {
            c.parabolic = true;
        }
        if l.contains("SEMIAXES") && l.contains("AA,BB") {
            let v = nums(l.split(':').next_back().unwrap());
            c.semiaxes_mm = Some([v[0], v[1]]);
        }
        if l.contains("THE CURVATURES A1,B1 ARE") {
            let v = nums(l.split(':').next_back().unwrap());
            c.curvatures_mm = Some([v[0], v[1]]);
        }
        if l.trim_start().starts_with("FLX1") {
            let v = nums(next);
            c.flex_mm = Some([v[0], v[1], v[2]]);
        }
        if l.trim_start().starts_with("FSTAT") {
            mu = nums(next)[0];
            c.mu = mu;
        }
        if l.trim_start().starts_with("CHI") && l.contains("CKSI") {
            let v = nums(next);
            c.creep = [v[3], v[4], v[5]];
        }
        if l.trim_start().starts_with("FN ") && l.contains("MZ") {
            let v = nums(next);
            c.forces = [v[0], v[1], v[2], v[3]];
        }
        if l.contains("FX/FSTAT/FN") {
            let v = nums(next);
            c.fx_mu_n = v[1];
            c.fy_mu_n = v[2];
            c.approach_mm = v[3];
            c.pmax = v[4];
        }
    }
    cases.extend(cur);
    cases
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

const G: f64 = 82e9;
const NU: f64 = 0.28;

#[test]
fn hertz_semi_axes_prescribed_matches_contact() {
    // fastsim.inp case 1: a = 8 mm, b = 4 mm, 82 kN -> approach 0.09266 mm, pmax 1223 MPa,
    // curvatures A1 = 0.8464e-3, B1 = 0.2406e-2 1/mm. CONTACT prints 4 digits: 0.05 %.
    let c = &parse("fastsim.ref_out")[0];
    let es = contact_modulus_shear(G, NU).unwrap();
    let h = hertz_from_semi_axes(c.forces[0], 8e-3, 4e-3, es).unwrap();
    assert!(
        rel(h.approach, c.approach_mm * 1e-3) < 5e-4,
        "{} vs {}",
        h.approach,
        c.approach_mm
    );
    assert!(
        rel(h.max_pressure, c.pmax * 1e6) < 5e-4,
        "{}",
        h.max_pressure
    );
    let k = c.curvatures_mm.unwrap();
    assert!(rel(h.curvature[0], k[0] * 1e3) < 5e-4);
    assert!(rel(h.curvature[1], k[1] * 1e3) < 5e-4);
    // The numbers: 0.0927 mm, 1223 MPa.
    assert!((h.approach * 1e3 - 0.0927).abs() < 5e-5);
    assert!((h.max_pressure / 1e6 - 1223.0).abs() < 1.0);
}

#[test]
fn hertz_curvatures_prescribed_matches_contact() {
    // tractcurv.inp: A1 = 0.8e-3, B1 = 0.2814e-3 1/mm (B1 printed to 4 digits, so 0.1 %),
    // 106.7 kN -> a = 6.304 mm, b = 12.61 mm, approach 0.07651 mm, pmax 640.7 MPa.
    let c = &parse("tractcurv.ref_out")[0];
    let es = contact_modulus_shear(G, NU).unwrap();
    let k = c.curvatures_mm.unwrap();
    let h = hertz(c.forces[0], k[0] * 1e3, k[1] * 1e3, es).unwrap();
    let ab = c.semiaxes_mm.unwrap();
    assert!(rel(h.a, ab[0] * 1e-3) < 1e-3, "a {}", h.a);
    assert!(rel(h.b, ab[1] * 1e-3) < 1e-3, "b {}", h.b);
    assert!(rel(h.approach, c.approach_mm * 1e-3) < 1e-3);
    assert!(rel(h.max_pressure, c.pmax * 1e6) < 1e-3);
}

/// Our FASTSIM on a fine grid with CONTACT's own flexibilities (CONTACT blends L1..L3 with
/// the creepage; see docs/mechanics.md) against CONTACT's FASTSIM.
#[test]
fn fastsim_matches_contact_spin_case() {
    let cases = parse("fastsim.ref_out");
    let fs: Vec<&Case> = cases.iter().filter(|c| c.fastsim).collect();
    // cases 2, 3 (44×44) and 5, 6 (220×220): parabolic, elliptic.
    assert_eq!(fs.len(), 5, "FASTSIM cases 2, 3, 5, 6, 8");
    let patch = Patch::new(82e3, 8e-3, 4e-3, G, NU).unwrap();
    for (coarse, fine) in [(fs[0], fs[2]), (fs[1], fs[3])] {
        assert_eq!(coarse.parabolic, fine.parabolic);
        let bound = if fine.parabolic {
            Bound::Parabolic
        } else {
            Bound::Elliptic
        };
        let grid = Fastsim::new(400, 400, bound).unwrap();
        let flex = fine.flex_mm.unwrap().map(|l| l * 1e-3 / 1e6); // mm/(N/mm²) -> m/Pa
        let creep = [fine.creep[0], fine.creep[1], fine.creep[2] * 1e3];
        let f = grid.force_flex(&patch, creep, fine.mu, flex);
        let fy = f[1] / (fine.mu * 82e3);
        let mz = f[2] * 1e3; // N·mm
        // 1) against CONTACT's fine (220×220) result: within 1 %.
        assert!(
            rel(fy, fine.fy_mu_n) < 0.01,
            "{bound:?}: Fy/muN {fy} vs {}",
            fine.fy_mu_n
        );
        // 2) CONTACT's rectangular grid cuts the ellipse, an O(h) error (its Mz moves 3-6 %
        //    from 44 to 220 elements). Richardson-extrapolating its two grids (h ratio 5)
        //    removes it; we then agree to 0.3 % in Fy and Mz.
        let fy_ex = fine.fy_mu_n + (fine.fy_mu_n - coarse.fy_mu_n) / 4.0;
        let mz_ex = fine.forces[3] + (fine.forces[3] - coarse.forces[3]) / 4.0;
        assert!(
            rel(fy, fy_ex) < 0.003,
            "{bound:?}: {fy} vs extrapolated {fy_ex}"
        );
        assert!(
            rel(mz, mz_ex) < 0.003,
            "{bound:?}: Mz {mz} vs extrapolated {mz_ex}"
        );
    }
}

#[test]
fn fastsim_default_flexibilities_close_to_contact() {
    // With Kalker's own (unblended) flexibilities the difference to CONTACT's fine-grid
    // FASTSIM stays below 2 % (measured 1.8 % parabolic, 0.1 % elliptic); the issue's
    // values: -0.636 parabolic, -0.596 elliptic.
    let patch = Patch::new(82e3, 8e-3, 4e-3, G, NU).unwrap();
    for (bound, reference) in [(Bound::Parabolic, -0.6359), (Bound::Elliptic, -0.5956)] {
        let grid = Fastsim::new(220, 220, bound).unwrap();
        let f = grid.force(&patch, [0.0, -0.000625, 0.625], 0.3);
        let fy = f[1] / (0.3 * 82e3);
        assert!(rel(fy, reference) < 0.02, "{bound:?} {fy}");
    }
}

#[test]
fn fastsim_traction_curve_matches_contact() {
    // tractcurv third series: original FASTSIM, parabolic bound, Coulomb mu = 0.33, pure ξ
    // (so CONTACT's blending leaves L1 unchanged). CONTACT's grid is coarse (48×44
    // rectangular elements over the ellipse): even in the linear regime its force is 3 %
    // above the continuum value f11 ξ that both theories share, while ours (200×200 strips)
    // is within 0.2 % of it. Hence 3 % (+0.002 absolute) on the whole curve, shrinking to
    // agreement at saturation, where both give μN.
    let cases = parse("tractcurv.ref_out");
    let series: Vec<&Case> = cases
        .iter()
        .filter(|c| (61..=90).contains(&c.number))
        .collect();
    assert_eq!(series.len(), 30);
    assert!(
        series
            .iter()
            .all(|c| c.fastsim && c.parabolic && c.mu == 0.33)
    );
    let ab = series[0].semiaxes_mm.unwrap();
    let n = 106.7e3;
    let patch = Patch::new(n, ab[0] * 1e-3, ab[1] * 1e-3, G, NU).unwrap();
    let grid = Fastsim::new(200, 200, Bound::Parabolic).unwrap();
    for c in &series {
        let f = grid.force(&patch, c.creep, 0.33);
        let fx = f[0] / (0.33 * n);
        assert!(
            (fx - c.fx_mu_n).abs() <= 0.03 * c.fx_mu_n.abs() + 0.002,
            "ξ {}: {fx} vs {}",
            c.creep[0],
            c.fx_mu_n
        );
        assert!(f[1].abs() < 1e-9 * n && f[2].abs() < 1e-9);
        if c.creep[0] >= 0.006 {
            assert!((fx + 1.0).abs() < 1e-3, "saturated: {fx}");
        }
    }
    // The cause of the linear-regime offset: CONTACT vs the analytic linear force.
    let c0 = series[0];
    let lin = -patch.stiffness.f11 * c0.creep[0] / (0.33 * n);
    let ours = grid.force(&patch, c0.creep, 0.33)[0] / (0.33 * n);
    assert!(rel(ours, lin) < 0.002, "ours {ours} vs linear {lin}");
    let off = rel(c0.fx_mu_n, lin);
    assert!(
        (0.025..0.035).contains(&off),
        "CONTACT's coarse-grid offset {off}"
    );
}
