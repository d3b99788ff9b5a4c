//! Saturation creepage and the linearisation for the squeal model.

use contact::mechanics::*;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

const G: f64 = 82e9;
const NU: f64 = 0.28;

fn patch() -> Patch {
    Patch::new(70e3, 5e-3, 8e-3, G, NU).unwrap()
}

#[test]
fn saturation_she_and_fastsim_closed_forms() {
    let p = patch();
    let mu = 0.35;
    // SHE: β = 3 ⇔ f22 κ = 3 μN in pure lateral creepage.
    let k = saturation_creepage(Saturation::She, &p, mu, [0.0, 1.0, 0.0], false).unwrap();
    assert!(rel(k, 3.0 * mu * 70e3 / p.stiffness.f22) < 1e-14);
    // FASTSIM (parabolic): slip reaches the leading edge at y = 0: κ = 2μ p0 L2/a,
    // i.e. κ_FASTSIM/κ_SHE = 32/(9π) for any patch.
    let kf = saturation_creepage(Saturation::Fastsim, &p, mu, [0.0, -2.0, 0.0], false).unwrap();
    assert!(
        rel(kf / k, 32.0 / (9.0 * std::f64::consts::PI)) < 1e-12,
        "{}",
        kf / k
    );
    // The adhesion zone vanishes there: on a fine grid the force is μN just beyond κ and
    // below it before (FASTSIM full slip in pure creepage carries exactly the bound).
    let grid = Fastsim::new(400, 400, Bound::Parabolic).unwrap();
    let mun = mu * 70e3;
    let at = |s: f64| -grid.force(&p, [0.0, s, 0.0], mu)[1] / mun;
    assert!((at(1.001 * kf) - 1.0).abs() < 2e-4, "{}", at(1.001 * kf));
    assert!(at(0.7 * kf) < 0.99);
    // the adhesion area vanishes at κ (fine grid: cells straddling the edge, 1e-3)
    let adh = |c: [f64; 3]| grid.force_with_adhesion(&p, c, mu).1;
    assert!(adh([0.0, 1.001 * kf, 0.0]) < 1e-3);
    assert!(adh([0.0, 0.97 * kf, 0.0]) > 1e-3);
    // with spin in the direction (the paper's ratio: φ/η ≈ -4 1/m ... here -20 1/m)
    for dir in [[0.0, 1.0, -20.0], [0.5, 1.0, -4.0]] {
        let ks = saturation_creepage(Saturation::Fastsim, &p, mu, dir, false).unwrap();
        let g = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
        let at = |s: f64| adh(dir.map(|v| v * s / g));
        assert!(at(1.01 * ks) < 2e-3, "{dir:?}: {}", at(1.01 * ks));
        assert!(at(0.9 * ks) > 2e-3, "{dir:?}: {}", at(0.9 * ks));
    }
    assert!(matches!(
        saturation_creepage(Saturation::She, &p, mu, [0.0, 0.0, 1.0], false),
        Err(contact::Error::Input { name, .. }) if name == "direction"
    ));
}

/// Jacobian of Kalker's linear law: exactly -f/N.
#[test]
fn jacobian_linear_is_exact() {
    let p = patch();
    let lc = linearise(
        &CreepModel::Linear,
        &p,
        20.0,
        [1e-3, 2e-3, 0.1],
        &FrictionLaw::Constant { mu: 0.3 },
    )
    .unwrap();
    let s = p.stiffness;
    let n = 70e3;
    let exact = [
        [-s.f11, 0.0, 0.0],
        [0.0, -s.f22, -s.f23],
        [0.0, s.f23, -s.f33],
    ];
    for i in 0..3 {
        for j in 0..3 {
            let e = exact[i][j] / n;
            assert!((lc.jacobian[i][j] - e).abs() <= 1e-14 * e.abs(), "J{i}{j}");
        }
    }
    let hz = hertz_from_semi_axes(n, p.a, p.b, contact_modulus_shear(G, NU).unwrap()).unwrap();
    assert_eq!(lc.normal_stiffness, hz.stiffness);
    assert!((lc.steady_force[1] - (-s.f22 * 2e-3 - s.f23 * 0.1) / n).abs() < 1e-12);
}

/// Central differences of the composite force law `F(c, μ(c))/N` (independent of the code's
/// Jacobian), step `h` (ξ, η) and `h/√(ab)` (φ).
fn fd_jacobian(
    m: &CreepModel,
    p: &Patch,
    c: [f64; 3],
    law: &FrictionLaw,
    v: f64,
    h: f64,
) -> [[f64; 3]; 3] {
    let hs = [h, h, h / (p.a * p.b).sqrt()];
    let mut jac = [[0.0; 3]; 3];
    for j in 0..3 {
        let (mut cp, mut cm) = (c, c);
        cp[j] += hs[j];
        cm[j] -= hs[j];
        let (fp, fm) = (m.force_law(p, cp, law, v), m.force_law(p, cm, law, v));
        for i in 0..3 {
            jac[i][j] = (fp[i] - fm[i]) / (2.0 * hs[j] * p.normal_force);
        }
    }
    jac
}

/// SHE: the analytic Jacobian (chain rule through ε(β) and μ(c)) against finite differences,
/// in the partial-slip (β < 3) and the saturated (β > 3) branch, for every friction law.
/// Every Jacobian entry within `rtol` of the largest finite-difference entry.
fn assert_jacobian_close(j: &[[f64; 3]; 3], fd: &[[f64; 3]; 3], rtol: f64, what: &str) {
    let scale = fd.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    for i in 0..3 {
        for j_ in 0..3 {
            assert!(
                (j[i][j_] - fd[i][j_]).abs() <= rtol * scale,
                "{what} J{i}{j_}: {} vs {}",
                j[i][j_],
                fd[i][j_]
            );
        }
    }
}

#[test]
fn jacobian_she_analytic_matches_fd() {
    let p = patch();
    let laws = [
        FrictionLaw::Constant { mu: 0.35 },
        FrictionLaw::paper(0.35, 0.004),
        FrictionLaw::Falling {
            mu0: 0.35,
            lambda: 0.65,
            kappa: 0.004,
            include_spin: true,
        },
        FrictionLaw::Exponential {
            mu0: 0.36,
            a_ratio: 0.4,
            b_decay: 0.6,
            include_spin: true,
        },
    ];
    for law in &laws {
        for c in [[1.5e-3, 4e-3, -0.05], [0.01, -0.02, 0.3]] {
            let lc = linearise(&CreepModel::ShenHedrickElkins, &p, 20.0, c, law).unwrap();
            let fd = fd_jacobian(&CreepModel::ShenHedrickElkins, &p, c, law, 20.0, 1e-8);
            // FD truncation (h/κ)² and round-off ~1e-16 κ/h: 1e-6 of the largest entry
            assert_jacobian_close(&lc.jacobian, &fd, 1e-6, &format!("{law:?} {c:?}"));
        }
    }
}

/// Friction-law gradients against finite differences.
#[test]
fn friction_gradient_matches_fd() {
    let (a, b, v) = (5e-3, 8e-3, 20.0);
    let laws = [
        FrictionLaw::paper(0.35, 0.004),
        FrictionLaw::Falling {
            mu0: 0.35,
            lambda: 0.65,
            kappa: 0.004,
            include_spin: true,
        },
        FrictionLaw::Exponential {
            mu0: 0.36,
            a_ratio: 0.4,
            b_decay: 0.6,
            include_spin: false,
        },
    ];
    let c = [2e-3, -3e-3, 0.2];
    for law in &laws {
        let g = law.mu_gradient(c, a, b, v);
        for j in 0..3 {
            let h = if j == 2 { 1e-7 / (a * b).sqrt() } else { 1e-7 };
            let (mut cp, mut cm) = (c, c);
            cp[j] += h;
            cm[j] -= h;
            let fd = (law.mu(cp, a, b, v) - law.mu(cm, a, b, v)) / (2.0 * h);
            assert!(
                (g[j] - fd).abs() <= 1e-6 * g.iter().fold(0.0_f64, |m, x| m.max(x.abs())),
                "{law:?} {j}"
            );
        }
    }
    assert_eq!(
        FrictionLaw::paper(0.35, 0.004).mu_gradient([0.0; 3], a, b, v),
        [0.0; 3]
    );
}

/// FASTSIM: the forward-mode Jacobian (constant μ, both bounds, with spin) and the composite
/// Jacobian with falling friction (fast entry point) against finite differences of the
/// forces. FD with h = 1e-7 (error ~1e-8 of the entry scale) is compared at 1e-5 of the
/// largest entry: the discrete law has kinks where a cell changes state, rarely straddled.
#[test]
fn jacobian_fastsim_matches_fd() {
    let (n, v, a, b) = (69.7e3, 16.7, 5e-3, 8e-3);
    let p = Patch::new(n, a, b, G, NU).unwrap();
    let cases = [
        [0.0045, 0.0087, -0.0355],
        [1e-4, -3e-4, 0.3],
        [0.0, 0.02, 0.0],
    ];
    for bound in [Bound::Parabolic, Bound::Elliptic] {
        let grid = Fastsim::new(60, 60, bound).unwrap();
        let model = CreepModel::Fastsim(grid.clone());
        for c in cases {
            let flat = FrictionLaw::Constant { mu: 0.35 };
            let (f, jac) = grid.force_jacobian(&p, c, 0.35);
            let plain = grid.force(&p, c, 0.35);
            for i in 0..3 {
                // same algorithm, different summation order
                let tol = 1e-12 * f[0].abs().max(f[1].abs());
                assert!((f[i] - plain[i]).abs() <= tol, "forces {f:?} {plain:?}");
            }
            let fd = fd_jacobian(&model, &p, c, &flat, v, 1e-7);
            let normalised = jac.map(|row| row.map(|e| e / n));
            assert_jacobian_close(&normalised, &fd, 1e-5, &format!("{bound:?} {c:?}"));
            let law = FrictionLaw::Falling {
                mu0: 0.35,
                lambda: 0.65,
                kappa: 0.007,
                include_spin: false,
            };
            let lc = linearise_fastsim_falling(
                n, v, a, b, c[0], c[1], c[2], 0.35, 0.65, 0.007, G, NU, &grid,
            )
            .unwrap();
            assert_eq!(
                lc,
                linearise(&model, &p, v, c, &law).unwrap(),
                "fast and general entry agree"
            );
            let fd = fd_jacobian(&model, &p, c, &law, v, 1e-7);
            assert_jacobian_close(&lc.jacobian, &fd, 1e-5, &format!("falling {bound:?} {c:?}"));
        }
    }
}

/// Polach (finite-difference Jacobian): against a Richardson-extrapolated FD (steps 4h, 2h).
#[test]
fn jacobian_polach_fd_accuracy() {
    let p = patch();
    let law = FrictionLaw::paper(0.35, 0.007);
    let m = CreepModel::Polach { k_a: 0.8, k_s: 0.4 };
    let c = [0.0045, 0.0087, -0.0355];
    let lc = linearise(&m, &p, 16.7, c, &law).unwrap();
    let (j4, j2) = (
        fd_jacobian(&m, &p, c, &law, 16.7, 4e-6),
        fd_jacobian(&m, &p, c, &law, 16.7, 2e-6),
    );
    let scale = j2.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    for i in 0..3 {
        for j in 0..3 {
            let rich = j2[i][j] + (j2[i][j] - j4[i][j]) / 3.0;
            assert!((lc.jacobian[i][j] - rich).abs() <= 1e-6 * scale, "J{i}{j}");
        }
    }
}

/// The lateral slope changes sign where the falling-friction creep curve peaks.
#[test]
fn lateral_slope_changes_sign_at_peak() {
    let grid = Fastsim::new(50, 50, Bound::Parabolic).unwrap();
    let (n, v, a, b, mu0, kappa) = (69.7e3, 16.7, 5e-3, 8e-3, 0.35, 0.007);
    let p = Patch::new(n, a, b, G, NU).unwrap();
    let law = FrictionLaw::paper(mu0, kappa);
    let etas: Vec<f64> = (1..=400).map(|i| 1e-4 * i as f64).collect();
    let fy: Vec<f64> = etas
        .iter()
        .map(|&e| -grid.force(&p, [0.0, e, 0.0], law.mu([0.0, e, 0.0], a, b, v))[1] / n)
        .collect();
    let ipk = (0..fy.len())
        .max_by(|&i, &j| fy[i].total_cmp(&fy[j]))
        .unwrap();
    assert!(ipk > 5 && ipk < fy.len() - 5, "a peak inside the range");
    let slope = |e: f64| {
        linearise_fastsim_falling(n, v, a, b, 0.0, e, 0.0, mu0, 0.65, kappa, G, NU, &grid)
            .unwrap()
            .jacobian[1][1]
    };
    // ∂(Fy/N)/∂η < 0 while |Fy| rises (Fy = -f22 η), > 0 in the falling region
    assert!(slope(etas[ipk - 5]) < 0.0 && slope(etas[ipk + 5]) > 0.0);
    // without the falling law no sign change: the slope tends to 0 from below
    let flat = FrictionLaw::Constant { mu: mu0 };
    let s = linearise(
        &CreepModel::Fastsim(grid.clone()),
        &p,
        v,
        [0.0, 0.03, 0.0],
        &flat,
    )
    .unwrap()
    .jacobian[1][1];
    assert!(s <= 1e-9);
}

#[test]
fn bad_input() {
    let grid = Fastsim::new(20, 20, Bound::Parabolic).unwrap();
    let e = linearise_fastsim_falling(
        0.0, 10.0, 5e-3, 8e-3, 0.0, 1e-3, 0.0, 0.35, 0.65, 0.007, G, NU, &grid,
    )
    .unwrap_err();
    assert!(
        matches!(e, contact::Error::Input { ref name, .. } if name == "normal_force"),
        "{e}"
    );
    let e = linearise_fastsim_falling(
        1e4, -1.0, 5e-3, 8e-3, 0.0, 1e-3, 0.0, 0.35, 0.65, 0.007, G, NU, &grid,
    )
    .unwrap_err();
    assert!(matches!(e, contact::Error::Input { ref name, .. } if name == "speed"));
    let e = linearise_fastsim_falling(
        1e4,
        1.0,
        5e-3,
        8e-3,
        0.0,
        f64::NAN,
        0.0,
        0.35,
        0.65,
        0.007,
        G,
        NU,
        &grid,
    )
    .unwrap_err();
    assert!(matches!(e, contact::Error::Input { ref name, .. } if name == "eta"));
    let e = linearise_fastsim_falling(
        1e4, 1.0, 5e-3, 8e-3, 0.0, 1e-3, 0.0, -0.35, 0.65, 0.007, G, NU, &grid,
    )
    .unwrap_err();
    assert!(matches!(e, contact::Error::Input { ref name, .. } if name == "mu0"));
}

/// The constant-friction Jacobian of every route is the Jacobian of the same state with μ
/// held at the state's value (`FrictionLaw::Constant`): FASTSIM's before the friction term,
/// SHE's with ∇μ = 0, the difference routes differenced again. Identical code paths, so
/// equal to round-off (1e-12 of the largest entry); and the falling part it removes is
/// not zero.
#[test]
fn constant_friction_jacobian_holds_mu() {
    let p = patch();
    let law = FrictionLaw::paper(0.35, 0.007);
    let c = [0.003, 0.006, -0.05];
    let grid = Fastsim::new(30, 30, Bound::Parabolic).unwrap();
    for model in [
        CreepModel::Linear,
        CreepModel::ShenHedrickElkins,
        CreepModel::Fastsim(grid),
        CreepModel::Polach { k_a: 1.0, k_s: 1.0 },
    ] {
        let full = linearise(&model, &p, 20.0, c, &law).unwrap();
        let mu = law.mu(c, p.a, p.b, 20.0);
        let held = linearise(&model, &p, 20.0, c, &FrictionLaw::Constant { mu }).unwrap();
        let got = full
            .constant_friction_jacobian
            .expect("every route gives it");
        let scale = held
            .jacobian
            .iter()
            .flatten()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        for i in 0..3 {
            for j in 0..3 {
                assert!(
                    (got[i][j] - held.jacobian[i][j]).abs() <= 1e-12 * scale,
                    "{model:?} [{i}][{j}]: {} vs {}",
                    got[i][j],
                    held.jacobian[i][j]
                );
            }
        }
        let falling = (0..2)
            .map(|i| (full.jacobian[i][1] - got[i][1]).abs())
            .fold(0.0, f64::max);
        if matches!(model, CreepModel::Linear) {
            assert_eq!(falling, 0.0);
        } else {
            assert!(falling > 1e-3 * scale, "{model:?}: no falling part");
        }
    }
}
