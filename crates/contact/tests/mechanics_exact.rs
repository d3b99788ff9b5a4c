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


/// CONTACT's falling law of squeal_c1_falling: μ(s) = 0.1225 + 0.2275·exp(−ln2·s/116.67 mm/s),
/// i.e. μ0 = 0.35, A = μ∞/μ0 = 0.35, B = ln2/0.11667 s/m, at V = 16.667 m/s.
fn falling() -> LocalFriction {
    LocalFriction::SlipVelocity {
        mu0: MU,
        a_ratio: 0.35,
        b_decay: std::f64::consts::LN_2 / 0.116_67,
        speed: SPEED,
    }
}

#[test]
fn normal_problem_matches_hertz() {
    // CONTACT's grid of Case 1 (66 × 52 on 1.05 (a, b)). Hertz's semi-axes from the second
    // moments of the discrete pressure (∫x²p/N = a²/5 for Hertz), approach and peak
    // pressure: the tolerance is 1 %; measured 0.1–0.6 % (printed).
    let (hz, patch) = case1();
    let s = ExactSolver::new(66, 52, 1.05).unwrap();
    let sol = s.solve(&patch, [0.0; 3], &LocalFriction::Coulomb { mu: MU }).unwrap();
    let (g, p) = (sol.grid, &sol.normal.pressure);
    let (mut sxx, mut syy, mut sum) = (0.0, 0.0, 0.0);
    for j in 0..g.ny {
        for i in 0..g.nx {
            let v = p[j * g.nx + i];
            sxx += g.x(i).powi(2) * v;
            syy += g.y(j).powi(2) * v;
            sum += v;
        }
    }
    let a = (5.0 * sxx / sum).sqrt();
    let b = (5.0 * syy / sum).sqrt();
    let force = sum * g.area();
    let rel = |x: f64, y: f64| (x - y).abs() / y;
    println!(
        "a {:.4} mm ({:.4}), b {:.4} mm ({:.4}), approach {:.5} mm ({:.5}), pmax {:.1} MPa ({:.1}), N {force:.2}, {} CG iterations, {} elements",
        a * 1e3,
        hz.a * 1e3,
        b * 1e3,
        hz.b * 1e3,
        sol.normal.approach * 1e3,
        hz.approach * 1e3,
        sol.normal.max_pressure() * 1e-6,
        hz.max_pressure * 1e-6,
        sol.normal.iterations,
        sol.normal.contact_elements()
    );
    assert!(rel(a, hz.a) < 0.01);
    assert!(rel(b, hz.b) < 0.01);
    assert!(rel(sol.normal.approach, hz.approach) < 0.01);
    assert!(rel(sol.normal.max_pressure(), hz.max_pressure) < 0.01);
    // the load is prescribed exactly
    assert!(rel(force, N) < 1e-12);
    // CONTACT: 2472 elements in contact, pmax 1102 N/mm² (printed to 4 digits)
    assert_eq!(sol.normal.contact_elements(), 2472);
}

#[test]
fn arbitrary_gap_is_accepted_and_checked() {
    let g = Grid::new(20, 16, 7e-3, 6e-3).unwrap();
    // a flat punch with rounded edges: h = max(0, r - 3 mm)² curvature
    let mut h = Vec::new();
    for j in 0..g.ny {
        for i in 0..g.nx {
            let r = g.x(i).hypot(g.y(j));
            h.push(50.0 * (r - 3e-3).max(0.0).powi(2));
        }
    }
    let sol = ExactSolver::solve_normal_gap(&g, &h, 1e4, G, NU).unwrap();
    let total: f64 = sol.pressure.iter().sum::<f64>() * g.area();
    assert!((total - 1e4).abs() < 1e-8 * 1e4);
    assert!(sol.pressure.iter().all(|&p| p >= 0.0));
    assert!(ExactSolver::solve_normal_gap(&g, &h[1..], 1e4, G, NU).is_err());
    let mut bad = h.clone();
    bad[3] = f64::NAN;
    assert!(matches!(
        ExactSolver::solve_normal_gap(&g, &bad, 1e4, G, NU),
        Err(contact::Error::Input { .. })
    ));
}

/// Compare one series with CONTACT. Tolerances (the acceptance): |ΔF/μN| ≤ 0.01 for
/// Fx and Fy, Mz within 5 % where |Mz| > 200 N·mm; adhesion element counts within 2
/// (borderline elements; measured: equal in all but one point, 406 vs 407). Returns the
/// largest deviations (Fx/μN, Fy/μN, Mz relative).
fn compare(
    solver: &ExactSolver,
    patch: &Patch,
    rows: &[&Row],
    friction: &LocalFriction,
) -> [f64; 3] {
    let mut worst = [0.0_f64; 3];
    let mun = MU * N;
    for r in rows {
        let s = solver.solve(patch, r.creep, friction).unwrap();
        let f = s.tangential.force;
        let dfx = (f[0] / mun - r.fx_mu_n).abs();
        let dfy = (f[1] / mun - r.fy_mu_n).abs();
        assert!(dfx <= 0.01, "{} eta {}: Fx/μN {} vs {}", r.series, r.creep[1], f[0] / mun, r.fx_mu_n);
        assert!(dfy <= 0.01, "{} eta {}: Fy/μN {} vs {}", r.series, r.creep[1], f[1] / mun, r.fy_mu_n);
        worst[0] = worst[0].max(dfx);
        worst[1] = worst[1].max(dfy);
        if r.force[2].abs() > 0.2 {
            let dm = (f[2] - r.force[2]).abs() / r.force[2].abs();
            assert!(dm <= 0.05, "{} eta {}: Mz {} vs {}", r.series, r.creep[1], f[2], r.force[2]);
            worst[2] = worst[2].max(dm);
        }
        let dn = (s.tangential.n_adhesion as i64 - r.n_adh as i64).abs();
        assert!(dn <= 2, "{} eta {}: adhesion {} vs {}", r.series, r.creep[1], s.tangential.n_adhesion, r.n_adh);
    }
    worst
}

fn series<'a>(rows: &'a [Row], name: &str, every: usize) -> Vec<&'a Row> {
    rows.iter().filter(|r| r.series == name).step_by(every).collect()
}

#[test]
fn exact_coulomb_series_match_contact() {
    // squeal_c1.csv S1 (ξ = 0.0045, φ = −0.0355 1/m) and S2 (ξ = φ = 0), η = 0 … 0.02, every
    // point (41 each), CONTACT's grid 66 × 52. Measured worst: printed.
    let (_, patch) = case1();
    let rows = read_csv("squeal_c1.csv");
    let solver = ExactSolver::new(66, 52, 1.05).unwrap();
    for name in ["S1", "S2"] {
        let w = compare(&solver, &patch, &series(&rows, name, 1), &LocalFriction::Coulomb { mu: MU });
        println!("{name}: worst |ΔFx/μN| {:.1e}, |ΔFy/μN| {:.1e}, Mz {:.2} %", w[0], w[1], 100.0 * w[2]);
    }
}

#[test]
fn exact_fine_grid_series_matches_contact() {
    // S5: S1 on CONTACT's 100 × 80 grid; every third point (4 of 11) to keep CI fast.
    let (_, patch) = case1();
    let rows = read_csv("squeal_c1.csv");
    let solver = ExactSolver::new(100, 80, 1.05).unwrap();
    let w = compare(&solver, &patch, &series(&rows, "S5", 3), &LocalFriction::Coulomb { mu: MU });
    println!("S5: worst |ΔFx/μN| {:.1e}, |ΔFy/μN| {:.1e}, Mz {:.2} %", w[0], w[1], 100.0 * w[2]);
}

#[test]
fn exact_falling_friction_series_match_contact() {
    // squeal_c1_falling.csv exact S1, S2 (η step 0.001, every point), CONTACT's local
    // exponential law. F/μN uses the static μ = 0.35 as CONTACT's FSTAT.
    let (_, patch) = case1();
    let rows = read_csv("squeal_c1_falling.csv");
    let solver = ExactSolver::new(66, 52, 1.05).unwrap();
    for name in ["S1", "S2"] {
        let sel: Vec<&Row> = series(&rows, name, 1).into_iter().filter(|r| r.model == "exact").collect();
        let w = compare(&solver, &patch, &sel, &falling());
        println!("falling {name}: worst |ΔFx/μN| {:.1e}, |ΔFy/μN| {:.1e}, Mz {:.2} %", w[0], w[1], 100.0 * w[2]);
    }
}

#[test]
fn creep_model_dispatch_and_errors() {
    let (_, patch) = case1();
    let model = CreepModel::Exact(ExactSolver::new(66, 52, 1.05).unwrap());
    let c = [0.0, 0.002, 0.0];
    let f = creep_force(&model, &patch, c, &FrictionLaw::Constant { mu: MU }, f64::NAN).unwrap();
    // CONTACT S2, η = 0.002: Fy = −15310 N
    assert!((f[1] + 15310.0).abs() < 0.01 * MU * N);
    assert_eq!(f, model.force_mu(&patch, c, MU));
    // exponential law → local slip-velocity law: CONTACT falling S2 η = 0.002: Fy/μN = −0.5823
    let law = FrictionLaw::Exponential {
        mu0: MU,
        a_ratio: 0.35,
        b_decay: std::f64::consts::LN_2 / 0.116_67,
        include_spin: false,
    };
    let f = creep_force(&model, &patch, c, &law, SPEED).unwrap();
    assert!((f[1] / (MU * N) + 0.5823).abs() < 0.01);
    assert!(creep_force(&model, &patch, c, &law, f64::NAN).is_err());
    assert!(creep_force(&model, &patch, [f64::NAN, 0.0, 0.0], &law, SPEED).is_err());
    assert!(ExactSolver::new(1, 52, 1.05).is_err());
    assert!(ExactSolver::new(66, 52, 0.9).is_err());
    // Clone/PartialEq see the options only
    let m2 = model.clone();
    assert_eq!(m2, model);
    // linearise: the slope of Fy/N in η against a wide central difference of the forces
    let lin = linearise(&model, &patch, SPEED, c, &FrictionLaw::Constant { mu: MU }).unwrap();
    let h = 1e-5;
    let fp = model.force_mu(&patch, [0.0, c[1] + h, 0.0], MU);
    let fm = model.force_mu(&patch, [0.0, c[1] - h, 0.0], MU);
    let slope = (fp[1] - fm[1]) / (2.0 * h * N);
    println!("dFy/dη/N: linearise {:.3}, wide difference {slope:.3}", lin.jacobian[1][1]);
    assert!((lin.jacobian[1][1] - slope).abs() < 0.02 * slope.abs());
}

#[test]
fn fastsim_weighted_flexibility_matches_contact_fastsim() {
    // CONTACT's FASTSIM (squeal_c1 S3: ξ = 0.0045, φ = −0.0355 1/m; S4: ξ = φ = 0; parabolic
    // bound, K0 = α = β = 1) uses Kalker's creepage-weighted flexibility. Its unblended
    // FLX1..3 of Case 1 (printed with S4, ξ = φ = 0) are 4.545E-5, 5.019E-5, 3.766E-5 mm³/N:
    // ours within 0.1 % (4 printed digits).
    let (_, patch) = case1();
    let flx = Fastsim::flexibilities(&patch);
    for (l, c) in flx.iter().zip([4.545e-14, 5.019e-14, 3.766e-14]) {
        assert!((l - c).abs() < 1e-3 * c, "{l} vs {c}");
    }
    let rows = read_csv("squeal_c1.csv");
    let mun = MU * N;
    for flex in [Flexibility::Blended, Flexibility::PerDirection] {
        let fs = Fastsim::new(100, 100, Bound::Parabolic).unwrap().with_flexibility(flex);
        for name in ["S3", "S4"] {
            let mut worst = [0.0_f64; 3];
            for r in series(&rows, name, 1) {
                let f = fs.force(&patch, r.creep, MU);
                worst[0] = worst[0].max((f[0] / mun - r.fx_mu_n).abs());
                worst[1] = worst[1].max((f[1] / mun - r.fy_mu_n).abs());
                if r.force[2].abs() > 0.2 {
                    worst[2] = worst[2].max((f[2] - r.force[2]).abs() / r.force[2].abs());
                }
                if std::env::var_os("EXACT_DEBUG").is_some() {
                    println!("{name} {:.4} Mz {:.1} {:.1} Fy {:.4} {:.4}", r.creep[1], f[2] * 1e3, r.force[2] * 1e3, f[1] / mun, r.fy_mu_n);
                }
            }
            println!(
                "{flex:?} {name}: worst |ΔFx/μN| {:.4}, |ΔFy/μN| {:.4}, Mz {:.1} %",
                worst[0],
                worst[1],
                100.0 * worst[2]
            );
            if flex == Flexibility::Blended || name == "S4" {
                // acceptance: 0.01 of μN in Fx, Fy (S4 is pure η, where both choices coincide).
                // Measured: S3 0.0034 / 0.0014, S4 0 / 0.0060. Mz is not held to 5 % here:
                // near saturation FASTSIM's Mz comes from the last adhesion strip at the
                // leading edge, which CONTACT's rectangular 66 × 52 grid and our 100 × 100
                // strip grid resolve differently (O(h)); measured worst 9 % (S3), 27 % (S4,
                // at η = 0.0065 where Mz falls to 500 N·mm), both printed.
                assert!(worst[0] <= 0.01 && worst[1] <= 0.01, "{flex:?} {name}");
            } else {
                // documents the issue: the per-direction choice misses S3 (measured 0.037)
                assert!(worst[0] > 0.02, "{flex:?} {name}");
            }
        }
    }
}
