//! The exact rolling-contact solver against the exact (half-space, Coulomb) cases of CONTACT's
//! own example outputs (`fastsim.ref_out`, `tractcurv.ref_out`); the squeal-specific series
//! are in `mechanics_exact.rs`.

use contact::mechanics::exact::*;
use contact::mechanics::*;

/// One exact (half-space, Coulomb) case of CONTACT's example outputs.
#[derive(Debug, Default, Clone)]
struct RefCase {
    number: usize,
    exact: bool,
    exact_tang: bool,
    coulomb: bool,
    elastic: bool,
    grid: [usize; 2],
    scale: f64,
    semiaxes_mm: [f64; 2],
    g: f64,
    nu: f64,
    mu: f64,
    creep: [f64; 3],  // ξ, η, φ (1/mm)
    forces: [f64; 4], // FN, FX, FY, MZ (N, N·mm)
    n_adh: usize,
}

fn nums(line: &str) -> Vec<f64> {
    line.split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect()
}

fn parse_ref_out(name: &str) -> Vec<RefCase> {
    let text =
        std::fs::read_to_string(squeal_core::reference::file("contact-benchmarks", name)).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut cur: Option<RefCase> = None;
    for (i, l) in lines.iter().enumerate() {
        let next = lines.get(i + 1).copied().unwrap_or("");
        let t = l.trim_start();
        if t.starts_with("Case ") {
            // CONTACT prints a setting only when it changes: carry them over
            let prev = cur.take();
            let mut next = prev.clone().unwrap_or_default();
            out.extend(prev);
            next.number = nums(l)[0] as usize;
            next.forces = [f64::NAN; 4];
            cur = Some(next);
        }
        let Some(c) = cur.as_mut() else { continue };
        // control digits: 1 keeps the previous setting (FRCLAW, MATER)
        if t.starts_with("TANG: STEADY STATE ROLLING CONTACT") {
            c.exact_tang = true;
        }
        if t.starts_with("TANG: STEADY STATE ROLLING BY THE FASTSIM") {
            c.exact_tang = false;
        }
        if t.starts_with("LDCMZE.") {
            let digit = |key: &str| {
                let i = l.find(key).unwrap() + key.len();
                l[i..]
                    .split(',')
                    .next()
                    .unwrap()
                    .trim()
                    .parse::<u32>()
                    .unwrap()
            };
            match digit("FRCLAW") {
                0 => c.coulomb = true,
                1 => {}
                _ => c.coulomb = false,
            }
            match digit("MATER") {
                0 => c.elastic = true,
                1 => {}
                _ => c.elastic = false,
            }
        }
        c.exact = c.exact_tang && c.coulomb && c.elastic;
        if l.contains("SEMIAXES") && l.contains("AA,BB") {
            let v = nums(l.split(':').next_back().unwrap());
            c.semiaxes_mm = [v[0], v[1]];
        }
        if l.contains("POTENTIAL CONTACT, SCALE") {
            c.scale = *nums(l).last().unwrap();
        }
        if l.contains("DISCRETISATION MX,MY") {
            let v = nums(l.split(':').next_back().unwrap());
            c.grid = [v[0] as usize, v[1] as usize];
        }
        if t.starts_with("NU ") && l.contains("G") {
            let v = nums(next);
            c.nu = v[0];
            c.g = v[1];
        }
        if t.starts_with("FSTAT") {
            c.mu = nums(next)[0];
        }
        if t.starts_with("CHI") && l.contains("CKSI") {
            let v = nums(next);
            c.creep = [v[3], v[4], v[5]];
        }
        if t.starts_with("FN ") && l.contains("MZ") {
            let v = nums(next);
            c.forces = [v[0], v[1], v[2], v[3]];
        }
        if t.starts_with("NPOT") && l.contains("NADH") {
            c.n_adh = nums(next)[2] as usize;
        }
    }
    out.extend(cur);
    out
}

fn check_ref_case(c: &RefCase) -> [f64; 3] {
    let [a, b] = c.semiaxes_mm.map(|v| v * 1e-3);
    let patch = Patch::new(c.forces[0], a, b, c.g * 1e6, c.nu).unwrap();
    let solver = ExactSolver::new(c.grid[0], c.grid[1], c.scale).unwrap();
    let creep = [c.creep[0], c.creep[1], c.creep[2] * 1e3];
    let s = solver
        .solve(&patch, creep, &LocalFriction::Coulomb { mu: c.mu })
        .unwrap();
    let f = s.tangential.force;
    let mun = c.mu * c.forces[0];
    let d = [
        (f[0] - c.forces[1]).abs() / mun,
        (f[1] - c.forces[2]).abs() / mun,
        if c.forces[3].abs() > 200.0 {
            (f[2] * 1e3 - c.forces[3]).abs() / c.forces[3].abs()
        } else {
            0.0
        },
    ];
    println!(
        "case {}: Fx {:.1} ({}), Fy {:.1} ({}), Mz {:.1} ({}) N·mm, adhesion {} ({})",
        c.number,
        f[0],
        c.forces[1],
        f[1],
        c.forces[2],
        f[2] * 1e3,
        c.forces[3],
        s.tangential.n_adhesion,
        c.n_adh
    );
    // measured: F ≤ 2.3e-4 μN (tractcurv; fastsim case 1 1.1e-4), Mz 3.5e-5 where |Mz| >
    // 200 N·mm; tolerances 6.5e-4 μN and 1e-4 (2.8×, 2.9×; the were 0.01 and 5 %)
    assert!(
        d[0] <= 6.5e-4 && d[1] <= 6.5e-4 && d[2] <= 1e-4,
        "case {}: {d:?}",
        c.number
    );
    d
}

#[test]
fn contact_example_cases_fastsim_inp_and_tractcurv() {
    // fastsim.inp case 1: a = 8, b = 4 mm, 44 × 44, η = −6.25E-4, φ = 6.25E-4 1/mm (spin
    // and lateral combined). tractcurv.inp series 1 (a/b = 0.5, 48 × 44, ξ = 1E-5 … 0.25):
    // every third case (CONTACT's semi-axes printed to 4 digits: ≲ 1e-4 of the forces).
    // CONTACT runs these with DQ = DX (it says so for tractcurv).
    let fs = parse_ref_out("fastsim.ref_out");
    assert!(fs[0].exact && fs[0].number == 1);
    let d = check_ref_case(&fs[0]);
    println!("fastsim.ref_out case 1: deviations {d:?}");
    let tc: Vec<RefCase> = parse_ref_out("tractcurv.ref_out")
        .into_iter()
        .filter(|c| c.exact && c.forces[0].is_finite())
        .collect();
    assert!(tc.len() >= 30, "{} exact cases", tc.len());
    let mut worst = [0.0_f64; 3];
    for c in tc.iter().step_by(3) {
        let d = check_ref_case(c);
        for k in 0..3 {
            worst[k] = worst[k].max(d[k]);
        }
    }
    println!("tractcurv series 1: worst {worst:?}");
}
