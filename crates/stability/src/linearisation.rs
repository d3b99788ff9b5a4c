//! The contact linearisation of each Monte Carlo run, done natively in the worker threads:
//! a creep model with the paper's falling friction (eq. (1)) at the run's sampled state.
//!
//! A user's own contact law stays possible through [`crate::montecarlo::MonteCarlo::run`]'s
//! closure (the binding's escape hatch calls back into Python only for that).

use crate::montecarlo::SampledInputs;
use contact::Result;
use contact::error::positive;
use contact::mechanics::hertz::poisson_check;
use contact::mechanics::{CreepModel, FrictionLaw, LinearContact, Patch, linearise};

/// Per run and contact: the creep model with `μ = μ0 (1 − λ e^{−κ/γ})`, μ0, κ, λ and the
/// semi-axes (scaled with the sampled load) taken from the [`SampledInputs`].
#[derive(Debug, Clone, PartialEq)]
pub struct FallingContact {
    pub model: CreepModel,
    /// Shear modulus G (Pa) and Poisson's ratio ν of wheel and rail.
    pub shear_modulus: f64,
    pub poisson: f64,
}

impl FallingContact {
    /// Checked once, when the study is built.
    pub fn new(model: CreepModel, shear_modulus: f64, poisson: f64) -> Result<Self> {
        model.validate()?;
        positive("shear_modulus", shear_modulus)?;
        poisson_check("poisson", poisson)?;
        Ok(Self {
            model,
            shear_modulus,
            poisson,
        })
    }

    /// The linearised contact of one run at one contact.
    pub fn linearise(&self, i: &SampledInputs) -> Result<LinearContact> {
        let [a, b] = i.semi_axes;
        let patch = Patch::new(i.normal_load, a, b, self.shear_modulus, self.poisson)?;
        let law = FrictionLaw::Falling {
            mu0: i.mu,
            lambda: i.lambda,
            kappa: i.kappa,
            include_spin: false,
        };
        linearise(&self.model, &patch, i.speed, i.creepage, &law)
    }
}
