//! Linearisation of a steady contact state for the squeal model.
//!
//! The Jacobian `J[i][j] = ∂(F_i/N)/∂c_j` (`F = [Fx, Fy, Mz]`, `c = [ξ, η, φ]`) is taken of
//! the *composite* law `F(c, μ(c))`, so the falling friction of eq. (1) is included.
//! Analytic for the linear law and for SHE (chain rule through `ε(β)`, `β = |F_lin|/(μN)`,
//! and the friction law's gradient), exact for FASTSIM (forward-mode differentiation of the
//! discrete algorithm, [`Fastsim::force_jacobian`], plus the friction law through FASTSIM's
//! homogeneity `F(c, μ) = μ F(c/μ, 1)`). Polach's spin term is piecewise: central differences `(F(c + h e_j) - F(c - h e_j))/(2h)` with `h = 1e-7` for ξ, η and
//! `h = 1e-7/√(ab)` for φ (the same dimensionless step). Saturation creepages are
//! ~1e-3, so the truncation error is ~(h/κ)² ≈ 1e-8 relative and round-off
//! ~1e-16 κ/h ≈ 1e-12 (accuracy test: `mechanics_linearise.rs`, against the analytic linear and SHE
//! Jacobians and a Richardson-extrapolated FASTSIM Jacobian).
//!
//! Every route also gives the constant-friction Jacobian (μ held at the state's value, the
//! law without `∂F/∂μ · ∇μ`): FASTSIM's before the friction term is added, SHE's with
//! `∇μ = 0`, and the difference routes by differencing again with `FrictionLaw::Constant`.
//!
//! The Hertz stiffness is that of the prescribed semi-axes and load, `E* = G/(1-ν)`.

use super::creep::{CreepModel, check_creepage};
use super::fastsim::{Fastsim, Flexibility};
use super::friction::FrictionLaw;
use super::hertz::{contact_modulus_shear, hertz_from_semi_axes};
use super::linear::LinearContact;
use super::patch::Patch;
use crate::error::{Result, positive};

/// Relative finite-difference step (dimensionless creepage).
pub const FD_STEP: f64 = 1e-7;

/// Kalker's linear matrix `L` with `F_lin = L c`.
fn linear_matrix(patch: &Patch) -> [[f64; 3]; 3] {
    let s = patch.stiffness;
    [
        [-s.f11, 0.0, 0.0],
        [0.0, -s.f22, -s.f23],
        [0.0, s.f23, -s.f33],
    ]
}

/// Analytic SHE Jacobian of `F = ε(β) L c` (not normalised by N).
fn she_jacobian(patch: &Patch, c: [f64; 3], mu: f64, dmu: [f64; 3]) -> [[f64; 3]; 3] {
    let l = linear_matrix(patch);
    let lin = patch.stiffness.linear(c[0], c[1], c[2]);
    let fr = (lin[0] * lin[0] + lin[1] * lin[1]).sqrt();
    let mun = mu * patch.normal_force;
    if mun <= 0.0 {
        return [[0.0; 3]; 3];
    }
    let beta = fr / mun;
    let (eps, deps) = if beta < 3.0 {
        (
            1.0 - beta / 3.0 + beta * beta / 27.0,
            -1.0 / 3.0 + 2.0 * beta / 27.0,
        )
    } else {
        (1.0 / beta, -1.0 / (beta * beta))
    };
    let mut jac = [[0.0; 3]; 3];
    for j in 0..3 {
        // at F_lin = 0 the ε' term multiplies L c = 0: no cone derivative needed
        let dfr = if fr > 0.0 {
            (lin[0] * l[0][j] + lin[1] * l[1][j]) / fr
        } else {
            0.0
        };
        let dbeta = dfr / mun - beta / mu * dmu[j];
        for i in 0..3 {
            jac[i][j] = deps * dbeta * lin[i] + eps * l[i][j];
        }
    }
    jac
}

fn analytic(
    patch: &Patch,
    speed: f64,
    force: [f64; 3],
    jac: [[f64; 3]; 3],
    constant_friction: [[f64; 3]; 3],
) -> Result<LinearContact> {
    let n = patch.normal_force;
    let hz = hertz_from_semi_axes(
        n,
        patch.a,
        patch.b,
        contact_modulus_shear(patch.shear_modulus, patch.poisson)?,
    )?;
    LinearContact::new(
        n,
        speed,
        hz.stiffness,
        jac.map(|r| r.map(|v| v / n)),
        force.map(|v| v / n),
    )?
    .with_constant_friction_jacobian(constant_friction.map(|r| r.map(|v| v / n)))
}

/// `∂F/∂c / N` by central differences (steps in the module doc).
fn fd_jacobian<F: FnMut([f64; 3]) -> [f64; 3]>(
    patch: &Patch,
    creepage: [f64; 3],
    mut force: F,
) -> [[f64; 3]; 3] {
    let n = patch.normal_force;
    let steps = [FD_STEP, FD_STEP, FD_STEP / (patch.a * patch.b).sqrt()];
    let mut jac = [[0.0; 3]; 3];
    for j in 0..3 {
        let (mut cp, mut cm) = (creepage, creepage);
        cp[j] += steps[j];
        cm[j] -= steps[j];
        let (fp, fm) = (force(cp), force(cm));
        for i in 0..3 {
            jac[i][j] = (fp[i] - fm[i]) / (2.0 * steps[j] * n);
        }
    }
    jac
}

/// Central differences of `force(c, law)` with the friction law, and again with μ held at
/// its value at `creepage` (the constant-friction Jacobian).
fn assemble<F: FnMut([f64; 3], &FrictionLaw) -> [f64; 3]>(
    patch: &Patch,
    speed: f64,
    creepage: [f64; 3],
    friction: &FrictionLaw,
    mut force: F,
) -> Result<LinearContact> {
    let n = patch.normal_force;
    let hz = hertz_from_semi_axes(
        n,
        patch.a,
        patch.b,
        contact_modulus_shear(patch.shear_modulus, patch.poisson)?,
    )?;
    let f0 = force(creepage, friction).map(|v| v / n);
    let jac = fd_jacobian(patch, creepage, |c| force(c, friction));
    let constant = FrictionLaw::Constant {
        mu: friction.mu(creepage, patch.a, patch.b, speed),
    };
    let jac_const = if constant == *friction {
        jac
    } else {
        fd_jacobian(patch, creepage, |c| force(c, &constant))
    };
    LinearContact::new(n, speed, hz.stiffness, jac, f0)?.with_constant_friction_jacobian(jac_const)
}

/// Linearise any model with any friction law at the steady creepages.
pub fn linearise(
    model: &CreepModel,
    patch: &Patch,
    speed: f64,
    creepage: [f64; 3],
    friction: &FrictionLaw,
) -> Result<LinearContact> {
    positive("speed", speed)?;
    model.validate()?;
    friction.validate()?;
    check_creepage(creepage)?;
    match model {
        CreepModel::Linear => {
            let f = patch
                .stiffness
                .linear(creepage[0], creepage[1], creepage[2]);
            let l = linear_matrix(patch);
            analytic(patch, speed, f, l, l)
        }
        CreepModel::ShenHedrickElkins => {
            let (a, b) = (patch.a, patch.b);
            let mu = friction.mu(creepage, a, b, speed);
            let dmu = friction.mu_gradient(creepage, a, b, speed);
            let f = model.force_mu(patch, creepage, mu);
            let jac = she_jacobian(patch, creepage, mu, dmu);
            let jac_const = she_jacobian(patch, creepage, mu, [0.0; 3]);
            analytic(patch, speed, f, jac, jac_const)
        }
        CreepModel::Fastsim(grid) => fastsim_linear(grid, patch, speed, creepage, friction),
        CreepModel::Polach { .. } => assemble(patch, speed, creepage, friction, |c, law| {
            model.force_law(patch, c, law, speed)
        }),
        // Central differences as for Polach (the solver converges to 1e-9 of μ p0, so the
        // difference error is ~1e-9 μN/(1e-7) ≈ 1e-2 N per unit creepage, i.e. ~1e-7 of the
        // slope); failures are reported, not turned into NaN.
        CreepModel::Exact(solver) => {
            let mut err = None;
            let lin = assemble(patch, speed, creepage, friction, |c, law| {
                solver.force_law(patch, c, law, speed).unwrap_or_else(|e| {
                    err.get_or_insert(e);
                    [f64::NAN; 3]
                })
            });
            match err {
                Some(e) => Err(e),
                None => lin,
            }
        }
    }
}

/// FASTSIM: the exact forward-mode Jacobian at constant μ, plus the friction law through
/// FASTSIM's homogeneity `F(c, μ) = μ F(c/μ, 1)`, i.e. `∂F/∂μ = (F - J_c c)/μ`.
fn fastsim_linear(
    grid: &Fastsim,
    patch: &Patch,
    speed: f64,
    c: [f64; 3],
    friction: &FrictionLaw,
) -> Result<LinearContact> {
    if grid.flexibility() != Flexibility::PerDirection {
        // the weighted flexibility depends on the creepages: central differences
        return assemble(patch, speed, c, friction, |cc, law| {
            let mu = law.mu(cc, patch.a, patch.b, speed);
            grid.force(patch, cc, mu)
        });
    }
    let (a, b) = (patch.a, patch.b);
    let mu = friction.mu(c, a, b, speed);
    let (f, mut jac) = grid.force_jacobian(patch, c, mu);
    let jac_const = jac;
    if mu > 0.0 {
        let dmu = friction.mu_gradient(c, a, b, speed);
        for row in jac.iter_mut().zip(f) {
            let (ji, fi) = row;
            let jc: f64 = (0..3).map(|k| ji[k] * c[k]).sum();
            let df_dmu = (fi - jc) / mu;
            for j in 0..3 {
                ji[j] += df_dmu * dmu[j];
            }
        }
    }
    analytic(patch, speed, f, jac, jac_const)
}

/// Fast entry point for the Monte Carlo: FASTSIM on a reusable `grid` with the paper's
/// falling friction `μ0 (1 - λ e^(-κ/γ_tot))`, `γ_tot = √(ξ² + η²)`. Plain numbers in
/// (SI: N, m/s, m, -, -, 1/m, -, -, -, Pa, -); nothing is allocated.
#[allow(clippy::too_many_arguments)]
pub fn linearise_fastsim_falling(
    normal_force: f64,
    speed: f64,
    a: f64,
    b: f64,
    xi: f64,
    eta: f64,
    phi: f64,
    mu0: f64,
    lambda: f64,
    kappa: f64,
    shear_modulus: f64,
    poisson: f64,
    grid: &Fastsim,
) -> Result<LinearContact> {
    positive("speed", speed)?;
    let patch = Patch::new(normal_force, a, b, shear_modulus, poisson)?;
    let friction = FrictionLaw::Falling {
        mu0,
        lambda,
        kappa,
        include_spin: false,
    };
    friction.validate()?;
    let creepage = [xi, eta, phi];
    check_creepage(creepage)?;
    fastsim_linear(grid, &patch, speed, creepage, &friction)
}
