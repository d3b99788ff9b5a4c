//! The exact (Kalker/CONTACT) rolling-contact solver against CONTACT's stored outputs
//! (`../shared/reference/contact-squeal`, or `$SQUEAL_REFERENCE_SQUEAL`) and Hertz.
//! CONTACT's units (mm, N, N·mm, φ in 1/mm) are converted to SI here.

use contact::mechanics::exact::*;
use contact::mechanics::*;
use std::path::PathBuf;

fn refdir() -> PathBuf {
    std::env::var_os("SQUEAL_REFERENCE_SQUEAL")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../../shared/reference/contact-squeal"
            ))
        })
}

/// One row of squeal_c1*.csv.
#[derive(Debug, Clone)]
struct Row {
    series: String,
    model: String,
    creep: [f64; 3], // SI: -, -, 1/m
    force: [f64; 3], // N, N, N·m
    fx_mu_n: f64,
    fy_mu_n: f64,
    n_adh: usize,
}

fn read_csv(name: &str) -> Vec<Row> {
    let path = refdir().join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            let f = |i: usize| v[i].parse::<f64>().unwrap();
            Row {
                series: v[0].into(),
                model: v[1].into(),
                creep: [f(3), f(4), f(5) * 1e3],
                force: [f(7), f(8), f(9) * 1e-3],
                fx_mu_n: f(10),
                fy_mu_n: f(11),
                n_adh: f(12) as usize,
            }
        })
        .collect()
}

// Case 1 patch (squeal_c1.inp): A1 = 1/(2·430 mm), B1 = 1/(2·300 mm), FN = 69.7 kN,
// G = 81 GPa, ν = 0.28 (both bodies).
const N: f64 = 69_700.0;
const G: f64 = 81e9;
const NU: f64 = 0.28;
const MU: f64 = 0.35;
const SPEED: f64 = 16.667;

fn case1() -> (Hertz, Patch) {
    let es = contact_modulus_shear(G, NU).unwrap();
    let hz = hertz(N, 1.0 / (2.0 * 0.43), 1.0 / (2.0 * 0.3), es).unwrap();
    (hz, Patch::new(N, hz.a, hz.b, G, NU).unwrap())
}

#[test]
fn explore_series() {
    let (_, patch) = case1();
    let solver = ExactSolver::new(66, 52, 1.05).unwrap();
    for c in [[1e-6, 0.0, 0.0], [0.0, 1e-6, 0.0], [0.0, 0.0005, 0.0]] {
        let r = solver.solve(&patch, c, &LocalFriction::Coulomb { mu: MU });
        println!("{c:?} {:?}", r.map(|s| (s.tangential.force, s.tangential.sweeps, s.normal.iterations, s.normal.approach)));
    }
    let rows = read_csv("squeal_c1_falling.csv");
    let fr = LocalFriction::SlipVelocity { mu0: MU, a_ratio: 0.35, b_decay: std::f64::consts::LN_2 / 0.11667, speed: SPEED };
    for r in rows.iter().filter(|r| r.model == "exact" && r.series != "S5") {
        let t = std::time::Instant::now();
        let s = solver.solve(&patch, r.creep, &fr).unwrap();
        let f = s.tangential.force;
        println!(
            "{} eta {:.4} Fx {:.4} ({:.4}) Fy {:.4} ({:.4}) Mz {:.1} ({:.1}) adh {} ({}) sweeps {} {:?}",
            r.series,
            r.creep[1],
            f[0] / (MU * N),
            r.fx_mu_n,
            f[1] / (MU * N),
            r.fy_mu_n,
            f[2] * 1e3,
            r.force[2] * 1e3,
            s.tangential.n_adhesion,
            r.n_adh,
            s.tangential.sweeps,
            t.elapsed()
        );
    }
}
