//! The exact (Kalker/CONTACT) rolling-contact solver against CONTACT's stored outputs
//! (`contact-squeal` of the reference root, `squeal_core::reference`) and Hertz.
//! CONTACT's units (mm, N, N·mm, φ in 1/mm) are converted to SI here.

use contact::mechanics::exact::*;
use contact::mechanics::*;
use std::path::PathBuf;

fn refdir() -> PathBuf {
    squeal_core::reference::dir("contact-squeal")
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
    let sol = s
        .solve(&patch, [0.0; 3], &LocalFriction::Coulomb { mu: MU })
        .unwrap();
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
    // measured (printed): a −0.02 %, b −0.01 %, δ −0.01 %, p0 −0.027 % (the grid); 8e-4 (≤ 3×)
    assert!(rel(a, hz.a) < 8e-4);
    assert!(rel(b, hz.b) < 8e-4);
    assert!(rel(sol.normal.approach, hz.approach) < 8e-4);
    assert!(rel(sol.normal.max_pressure(), hz.max_pressure) < 8e-4);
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

/// Compare one series with CONTACT. Measured over S1, S2, S5 and the falling-friction S1,
/// S2: |ΔF/μN| ≤ 5.5e-5 (CONTACT prints F/μN to 4 decimals, ±5e-5), Mz ≤ 0.13 % where
/// |Mz| > 200 N·mm. Tolerances 1.5e-4 and 0.35 % (2.7×); adhesion element counts within 2
/// (borderline elements; measured: equal in all but one point, 406 vs 407). Returns the
/// largest deviations (Fx/μN, Fy/μN, Mz relative).
const F_TOL: f64 = 1.5e-4;
const MZ_TOL: f64 = 3.5e-3;

fn compare(
    solver: &ExactSolver,
    patch: &Patch,
    rows: &[&Row],
    friction: &LocalFriction,
) -> [f64; 3] {
    let mut worst = [0.0_f64; 3];
    let mun = MU * N;
    let (mut steps, mut prods) = (0, 0);
    assert!(!rows.is_empty(), "no reference rows selected");
    for r in rows {
        let s = solver.solve(patch, r.creep, friction).unwrap();
        steps = steps.max(s.tangential.newton_steps);
        prods = prods.max(s.tangential.gmres_products);
        let f = s.tangential.force;
        let dfx = (f[0] / mun - r.fx_mu_n).abs();
        let dfy = (f[1] / mun - r.fy_mu_n).abs();
        assert!(
            dfx <= F_TOL,
            "{} eta {}: Fx/μN {} vs {}",
            r.series,
            r.creep[1],
            f[0] / mun,
            r.fx_mu_n
        );
        assert!(
            dfy <= F_TOL,
            "{} eta {}: Fy/μN {} vs {}",
            r.series,
            r.creep[1],
            f[1] / mun,
            r.fy_mu_n
        );
        worst[0] = worst[0].max(dfx);
        worst[1] = worst[1].max(dfy);
        if r.force[2].abs() > 0.2 {
            let dm = (f[2] - r.force[2]).abs() / r.force[2].abs();
            assert!(
                dm <= MZ_TOL,
                "{} eta {}: Mz {} vs {}",
                r.series,
                r.creep[1],
                f[2],
                r.force[2]
            );
            worst[2] = worst[2].max(dm);
        }
        let dn = (s.tangential.n_adhesion as i64 - r.n_adh as i64).abs();
        assert!(
            dn <= 2,
            "{} eta {}: adhesion {} vs {}",
            r.series,
            r.creep[1],
            s.tangential.n_adhesion,
            r.n_adh
        );
    }
    println!("  at most {steps} Newton steps, {prods} GMRES products per point");
    worst
}

fn series<'a>(rows: &'a [Row], name: &str, every: usize) -> Vec<&'a Row> {
    rows.iter()
        .filter(|r| r.series == name)
        .step_by(every)
        .collect()
}

#[test]
fn exact_coulomb_series_match_contact() {
    // squeal_c1.csv S1 (ξ = 0.0045, φ = −0.0355 1/m) and S2 (ξ = φ = 0), η = 0 … 0.02, every
    // point (41 each), CONTACT's grid 66 × 52. Measured worst: printed.
    let (_, patch) = case1();
    let rows = read_csv("squeal_c1.csv");
    let solver = ExactSolver::new(66, 52, 1.05).unwrap();
    for name in ["S1", "S2"] {
        let w = compare(
            &solver,
            &patch,
            &series(&rows, name, 1),
            &LocalFriction::Coulomb { mu: MU },
        );
        println!(
            "{name}: worst |ΔFx/μN| {:.1e}, |ΔFy/μN| {:.1e}, Mz {:.2} %",
            w[0],
            w[1],
            100.0 * w[2]
        );
    }
}

#[test]
fn exact_fine_grid_series_matches_contact() {
    // S5: S1 on CONTACT's 100 × 80 grid; every third point (4 of 11) to keep CI fast.
    let (_, patch) = case1();
    let rows = read_csv("squeal_c1.csv");
    let solver = ExactSolver::new(100, 80, 1.05).unwrap();
    let w = compare(
        &solver,
        &patch,
        &series(&rows, "S5", 3),
        &LocalFriction::Coulomb { mu: MU },
    );
    println!(
        "S5: worst |ΔFx/μN| {:.1e}, |ΔFy/μN| {:.1e}, Mz {:.2} %",
        w[0],
        w[1],
        100.0 * w[2]
    );
}

#[test]
fn exact_falling_friction_series_match_contact() {
    // squeal_c1_falling.csv exact S1, S2 (η step 0.001, every point), CONTACT's local
    // exponential law. F/μN uses the static μ = 0.35 as CONTACT's FSTAT.
    let (_, patch) = case1();
    let rows = read_csv("squeal_c1_falling.csv");
    let solver = ExactSolver::new(66, 52, 1.05).unwrap();
    for name in ["S1", "S2"] {
        let sel: Vec<&Row> = series(&rows, name, 1)
            .into_iter()
            .filter(|r| r.model == "exact")
            .collect();
        let w = compare(&solver, &patch, &sel, &falling());
        println!(
            "falling {name}: worst |ΔFx/μN| {:.1e}, |ΔFy/μN| {:.1e}, Mz {:.2} %",
            w[0],
            w[1],
            100.0 * w[2]
        );
    }
}

#[test]
fn creep_model_dispatch_and_errors() {
    let (_, patch) = case1();
    let model = CreepModel::Exact(ExactSolver::new(66, 52, 1.05).unwrap());
    let c = [0.0, 0.002, 0.0];
    let f = creep_force(
        &model,
        &patch,
        c,
        &FrictionLaw::Constant { mu: MU },
        f64::NAN,
    )
    .unwrap();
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
    println!(
        "dFy/dη/N: linearise {:.3}, wide difference {slope:.3}",
        lin.jacobian[1][1]
    );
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
        let fs = Fastsim::new(100, 100, Bound::Parabolic)
            .unwrap()
            .with_flexibility(flex);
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
                    println!(
                        "{name} {:.4} Mz {:.1} {:.1} Fy {:.4} {:.4}",
                        r.creep[1],
                        f[2] * 1e3,
                        r.force[2] * 1e3,
                        f[1] / mun,
                        r.fy_mu_n
                    );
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

#[test]
fn creep_coefficients_match_kalker_and_contact() {
    // Kalker's table (kalker.rs, ν = 0.25, b/a = 0.1 … 1, a rolling): C11, C22, C23 from one
    // grid (CONTACT's coarse grids of c33_small_ba), C33 Richardson-extrapolated from nx and
    // 2nx (first order in dx; README of the reference folder). Tolerance 2 % (the issue's);
    // Kalker's table itself is printed to 3 digits (≤ 0.5 %).
    for (ba, nx, ny) in [(0.1, 160, 20), (0.2, 90, 36), (0.5, 70, 50), (1.0, 60, 60)] {
        let k = kalker_coefficients(1.0 / ba, 0.25).unwrap();
        let c1 = exact_creep_coefficients(1.0 / ba, 0.25, nx, ny).unwrap();
        let c2 = exact_creep_coefficients(1.0 / ba, 0.25, 2 * nx, ny).unwrap();
        let ex: Vec<f64> = (0..4).map(|i| 2.0 * c2[i] - c1[i]).collect();
        println!(
            "b/a {ba}: C11 {:.3} C22 {:.3} C23 {:.3} (grid {nx}x{ny}), C33 {:.3} / {:.3} -> {:.3}; Kalker {k:?}",
            c1[0], c1[1], c1[2], c1[3], c2[3], ex[3]
        );
        for i in 0..3 {
            assert!(
                (c1[i] - k[i]).abs() < 0.02 * k[i],
                "b/a {ba} C{i}: {} vs {}",
                c1[i],
                k[i]
            );
        }
        assert!(
            (ex[3] - k[3]).abs() < 0.02 * k[3],
            "b/a {ba} C33: {} vs {}",
            ex[3],
            k[3]
        );
    }
}

#[test]
fn creep_coefficients_reproduce_contact_grid_study() {
    // Same discretisation as CONTACT (c33_gridstudy.csv, ν = 0.28, MY = 20): our linear limit
    // against CONTACT's near-linear runs (μ = 0.3, |F| ≤ 1 % of μN, ≤ 8 slipping elements,
    // nonlinearity ≲ 0.4 % of C per the README). Tolerance 1 %; measured printed.
    let rows: Vec<Vec<f64>> = std::fs::read_to_string(refdir().join("c33_gridstudy.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    for ba in [0.05, 0.1] {
        for mx in [80.0, 160.0] {
            let r = rows
                .iter()
                .find(|r| r[0] == 0.28 && r[1] == ba && r[5] == mx && r[6] == 20.0)
                .unwrap();
            let c = exact_creep_coefficients(1.0 / ba, 0.28, mx as usize, 20).unwrap();
            println!(
                "b/a {ba} MX {mx}: C23 {:.4} ({}), C33 {:.4} ({})",
                c[2], r[14], c[3], r[15]
            );
            assert!((c[2] - r[14]).abs() < 0.01 * r[14]);
            assert!((c[3] - r[15]).abs() < 0.01 * r[15]);
        }
    }
}

#[test]
fn exact_saturation_creepage_brackets_contact() {
    // Pure η on the Case 1 patch: CONTACT (S2) has 36 adhesion elements at η = 0.0060 and none
    // from 0.0065, so κ lies in (0.0060, 0.0065]; bisection resolves 1e-3 of κ. FASTSIM's κ
    // (continuum, parabolic bound) is 0.0080 per the reference README: the exact one is lower.
    let (_, patch) = case1();
    let solver = ExactSolver::new(66, 52, 1.05).unwrap();
    let k = exact_saturation_creepage(&solver, &patch, MU, [0.0, 1.0, 0.0], false).unwrap();
    let kf = saturation_creepage(Saturation::Fastsim, &patch, MU, [0.0, 1.0, 0.0], false).unwrap();
    println!("κ exact {k:.5}, FASTSIM {kf:.5}");
    assert!(k > 0.0060 && k <= 0.0065 * 1.001, "{k}");
    assert!(kf > k);
    assert!(exact_saturation_creepage(&solver, &patch, MU, [0.0, 0.0, 1.0], false).is_err());
}

#[test]
fn arbitrary_gap_rolling_equals_the_hertzian_path() {
    // The Hertzian gap handed in as an arbitrary gap gives the Patch path's forces (same
    // grid, same discretisation: identical up to the solver tolerance, 1e-9 of μ p0).
    let (hz, patch) = case1();
    let solver = ExactSolver::new(66, 52, 1.05).unwrap();
    let fr = LocalFriction::Coulomb { mu: MU };
    let c = [0.0045, 0.003, -0.0355];
    let a = solver.solve(&patch, c, &fr).unwrap();
    let grid = solver.grid(patch.a, patch.b).unwrap();
    let es = contact_modulus_shear(G, NU).unwrap();
    let h = hertz_from_semi_axes(N, patch.a, patch.b, es).unwrap();
    let gap = grid.hertz_gap(h.curvature[0], h.curvature[1]);
    let b = solver.solve_gap(&grid, &gap, N, G, NU, c, &fr).unwrap();
    for k in 0..3 {
        let scale = if k == 2 { MU * N * hz.a } else { MU * N };
        assert!((a.tangential.force[k] - b.tangential.force[k]).abs() < 1e-7 * scale);
    }
    assert!(
        solver
            .solve_gap(&grid, &gap[1..], N, G, NU, c, &fr)
            .is_err()
    );
}

#[test]
fn creep_coefficients_small_ba_grid_study() {
    // ν = 0.28, MY = 20, MX = 80/160/320 as CONTACT's c33_gridstudy; Richardson p = 1 from
    // the two finest. CONTACT's extrapolated C33 (README): 0.460 (0.05), 0.485 (0.08),
    // 0.501 (0.1), 0.58 ± 0.02 (0.2). Same discretisation, so tolerance 1 % (CONTACT's
    // near-linear runs, ≲ 0.4 %, and its 3 printed digits). kalker.rs holds 0.476 below 0.1.
    for (ba, contact) in [(0.05, 0.460), (0.08, 0.485), (0.1, 0.501), (0.2, 0.58)] {
        let c: Vec<[f64; 4]> = [80, 160, 320]
            .iter()
            .map(|&mx| exact_creep_coefficients(1.0 / ba, 0.28, mx, 20).unwrap())
            .collect();
        let ex: Vec<f64> = (0..4).map(|k| 2.0 * c[2][k] - c[1][k]).collect();
        let k = kalker_coefficients(1.0 / ba, 0.28).unwrap();
        println!(
            "b/a {ba}: C33 {:.4} {:.4} {:.4} -> {:.3} (CONTACT {contact}); C11 {:.3} C22 {:.3} C23 {:.3} (320; extrap. {:.3} {:.3} {:.3}); kalker.rs {:.3} {:.3} {:.3} {:.3}",
            c[0][3],
            c[1][3],
            c[2][3],
            ex[3],
            c[2][0],
            c[2][1],
            c[2][2],
            ex[0],
            ex[1],
            ex[2],
            k[0],
            k[1],
            k[2],
            k[3]
        );
        assert!(
            (ex[3] - contact).abs() < 0.01 * contact,
            "b/a {ba}: {} vs {contact}",
            ex[3]
        );
    }
}

#[test]
fn exact_model_is_send_and_sync() {
    // The Monte Carlo shares creep models across rayon threads.
    fn check<T: Send + Sync>() {}
    check::<CreepModel>();
    check::<ExactSolver>();
    // two threads on one solver: one gets the workspace, the other a temporary one
    let (_, patch) = case1();
    let solver = ExactSolver::new(40, 32, 1.05).unwrap();
    let fr = LocalFriction::Coulomb { mu: MU };
    let r: Vec<[f64; 3]> = std::thread::scope(|s| {
        let h: Vec<_> = (0..2)
            .map(|_| s.spawn(|| solver.force(&patch, [0.0, 0.002, 0.0], &fr).unwrap()))
            .collect();
        h.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert!((r[0][1] - r[1][1]).abs() < 1e-6 * MU * N);
}

#[test]
fn exact_solver_converges_over_a_creepage_grid() {
    // Robustness: patches a/b = 0.3, 1, 3 (grid elements kept near square), creepages over
    // ±0.006 in ξ, η and spin ±3 1/m (cφ ≈ ±0.02), Coulomb and CONTACT's falling law
    // (162 solves; a denser 360-point version converged everywhere too).
    let mut count = 0;
    for (ab, nx, ny) in [(0.3, 24, 60), (1.0, 40, 40), (3.0, 60, 24)] {
        let b = 5e-3;
        let patch = Patch::new(N, ab * b, b, G, NU).unwrap();
        let solver = ExactSolver::new(nx, ny, 1.05).unwrap();
        for xi in [-0.006, 0.0, 0.004] {
            for eta in [-0.005, 0.0015, 0.006] {
                for phi in [-3.0, 0.0, 1.0] {
                    for fr in [LocalFriction::Coulomb { mu: MU }, falling()] {
                        let r = solver.solve(&patch, [xi, eta, phi], &fr);
                        let s =
                            r.unwrap_or_else(|e| panic!("a/b {ab} {xi} {eta} {phi} {fr:?}: {e}"));
                        let f = s.tangential.force;
                        assert!(f[0].hypot(f[1]) <= MU * N * (1.0 + 1e-9));
                        count += 1;
                    }
                }
            }
        }
    }
    println!("{count} solves converged");
}
