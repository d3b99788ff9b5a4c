//! Linearisation of a steady contact state for the squeal model.
//!
//! The Jacobian `J[i][j] = ∂(F_i/N)/∂c_j` (`F = [Fx, Fy, Mz]`, `c = [ξ, η, φ]`) is taken of
//! the *composite* law `F(c, μ(c))`, so the falling friction of eq. (1) is included.
//! FASTSIM is an algorithm, not a formula, so one scheme serves every model: central
//! differences `(F(c + h e_j) - F(c - h e_j))/(2h)` with `h = 1e-7` for ξ, η and
//! `h = 1e-7/√(ab)` for φ (the same dimensionless step). Saturation creepages are
//! ~1e-3, so the truncation error is ~(h/κ)² ≈ 1e-8 relative and round-off
//! ~1e-16 κ/h ≈ 1e-12 (accuracy test: `mechanics_linearise.rs`, against the analytic linear and SHE
//! Jacobians and a Richardson-extrapolated FASTSIM Jacobian).
//!
//! The Hertz stiffness is that of the prescribed semi-axes and load, `E* = G/(1-ν)`.

use super::creep::{CreepModel, check_creepage};
use super::fastsim::Fastsim;
use super::friction::FrictionLaw;
use super::hertz::{contact_modulus_shear, hertz_from_semi_axes};
use super::linear::LinearContact;
use super::patch::Patch;
use crate::error::{Result, positive};

/// Relative finite-difference step (dimensionless creepage).
pub const FD_STEP: f64 = 1e-7;

fn assemble<F: FnMut([f64; 3]) -> [f64; 3]>(
    patch: &Patch,
    speed: f64,
    creepage: [f64; 3],
    mut force: F,
) -> Result<LinearContact> {
    let n = patch.normal_force;
    let hz = hertz_from_semi_axes(
        n,
        patch.a,
        patch.b,
        contact_modulus_shear(patch.shear_modulus, patch.poisson)?,
    )?;
    let f0 = force(creepage).map(|v| v / n);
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
    LinearContact::new(n, speed, hz.stiffness, jac, f0)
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
    assemble(patch, speed, creepage, |c| {
        model.force_law(patch, c, friction, speed)
    })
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
    assemble(&patch, speed, creepage, |c| {
        grid.force(&patch, c, friction.mu(c, a, b, speed))
    })
}
