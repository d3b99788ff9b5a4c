//! The creep-force models behind one entry point, and friction-law dispatch.

use super::exact::ExactSolver;
use super::fastsim::Fastsim;
use super::friction::FrictionLaw;
use super::patch::Patch;
use super::polach::polach_force;
use super::she::she_force;
use crate::error::{Error, Result, finite};

/// A creep-force model. FASTSIM carries its grid, which is its reusable scratch.
#[derive(Debug, Clone, PartialEq)]
pub enum CreepModel {
    /// Kalker's linear theory (no saturation; μ ignored).
    Linear,
    /// Shen–Hedrick–Elkins.
    ShenHedrickElkins,
    /// FASTSIM on the given grid.
    Fastsim(Fastsim),
    /// Polach 2005 with `k_a`, `k_s` (1, 1 = Polach 1999).
    Polach { k_a: f64, k_s: f64 },
    /// Kalker's exact theory on a half-space grid (steady rolling, as CONTACT), with its
    /// reusable workspace. With [`FrictionLaw::Exponential`] the law is applied element by
    /// element to the local slip speed (CONTACT's falling friction); every other law gives
    /// one μ for the patch, as for the other models.
    Exact(ExactSolver),
}

impl CreepModel {
    /// Polach 1999 (`kA = kS = 1`).
    pub fn polach_1999() -> Self {
        CreepModel::Polach { k_a: 1.0, k_s: 1.0 }
    }

    /// Check model parameters.
    pub fn validate(&self) -> Result<()> {
        if let CreepModel::Polach { k_a, k_s } = *self {
            if !(k_a.is_finite() && k_a > 0.0 && k_a <= 1.0) {
                return Err(Error::input("k_a", format!("must be in (0, 1], got {k_a}")));
            }
            if !(k_s.is_finite() && k_s > 0.0 && k_s <= k_a) {
                return Err(Error::input(
                    "k_s",
                    format!("must be in (0, k_a], got {k_s}"),
                ));
            }
        }
        Ok(())
    }

    /// `[Fx, Fy, Mz]` with a Coulomb coefficient μ (no validation: the hot path).
    #[inline]
    pub fn force_mu(&self, patch: &Patch, creepage: [f64; 3], mu: f64) -> [f64; 3] {
        match self {
            CreepModel::Linear => patch
                .stiffness
                .linear(creepage[0], creepage[1], creepage[2]),
            CreepModel::ShenHedrickElkins => she_force(patch, creepage, mu),
            CreepModel::Fastsim(grid) => grid.force(patch, creepage, mu),
            CreepModel::Polach { k_a, k_s } => polach_force(patch, creepage, mu, *k_a, *k_s),
            // NaN if the solver fails (the hot path has no error channel; `creep_force` reports it)
            CreepModel::Exact(solver) => solver
                .force_coulomb(patch, creepage, mu)
                .unwrap_or([f64::NAN; 3]),
        }
    }

    /// `[Fx, Fy, Mz]` with μ from the friction law (no validation).
    #[inline]
    pub fn force_law(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        friction: &FrictionLaw,
        speed: f64,
    ) -> [f64; 3] {
        if let CreepModel::Exact(solver) = self {
            return solver
                .force_law(patch, creepage, friction, speed)
                .unwrap_or([f64::NAN; 3]);
        }
        let mu = friction.mu(creepage, patch.a, patch.b, speed);
        self.force_mu(patch, creepage, mu)
    }
}

/// Validate creepages: finite, named `xi`, `eta`, `phi`.
pub fn check_creepage(creepage: [f64; 3]) -> Result<()> {
    finite("xi", creepage[0])?;
    finite("eta", creepage[1])?;
    finite("phi", creepage[2])?;
    Ok(())
}

/// Creep force `[Fx, Fy, Mz]` (N, N, N·m; forces on the wheel, Kalker's signs) with every
/// argument validated. `speed` (m/s) is needed only by the velocity-dependent friction law
/// (pass NaN otherwise).
pub fn creep_force(
    model: &CreepModel,
    patch: &Patch,
    creepage: [f64; 3],
    friction: &FrictionLaw,
    speed: f64,
) -> Result<[f64; 3]> {
    model.validate()?;
    friction.validate()?;
    friction.check_speed(speed)?;
    check_creepage(creepage)?;
    if let CreepModel::Exact(solver) = model {
        return solver.force_law(patch, creepage, friction, speed);
    }
    Ok(model.force_law(patch, creepage, friction, speed))
}
