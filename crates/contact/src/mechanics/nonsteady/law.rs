//! The local friction law of the non-steady FASTSIM and CONTACT's friction memory.
//!
//! A non-steady contact needs a *local* law, μ of the slip at each point, where the paper's
//! eq. (1) is a law of the patch's total creepage. It carries over as the same function of
//! the local slip magnitude `σ = |s|` (per unit rolled distance; the slip velocity is `V σ`):
//! `μ_s(σ) = μ0 (1 − λ e^(−κ/σ))`. In a saturated patch the local slip is close to the
//! rigid creepage everywhere, so the steady creep curve is close to FASTSIM with eq. (1)
//! (measured in `tests/mechanics_nonsteady.rs`).
//!
//! **Friction memory** (CONTACT user guide, "Friction memory"; Vollebregt 2012): μ does not
//! follow `μ_s` instantaneously but relaxes towards it over a sliding distance `d_c`,
//! `dμ/dt = −max(V σ, s0)/d_c · (μ − μ_s(σ))`, discretised per step of length `h` as CONTACT
//! does (backward Euler): `μ = θ μ_prev + (1 − θ) μ_s`, `θ = d_c / (d_c + h max(σ, s0/V))`.
//! Without it a falling local law makes the non-steady problem ill-posed (a cell's traction
//! equation loses uniqueness once `|μ_s'| p_n` exceeds the cell's elastic stiffness `h/L`).

use crate::error::{Error, Result, finite, non_negative};
use crate::mechanics::friction::FrictionLaw;

/// Local friction law `μ_s(σ)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LocalLaw {
    /// Constant μ.
    Coulomb { mu: f64 },
    /// The paper's eq. (1) as a law of the local slip `σ`: `μ0 (1 − λ e^(−κ/σ))`.
    Kraft { mu0: f64, lambda: f64, kappa: f64 },
    /// Slip-velocity law `μ0 ((1 − A) e^(−B V σ) + A)` (CONTACT's exponential law `L = 4`
    /// with one term: `A = fkin/fstat`, `B = ln 2 / sabsh1`).
    SlipVelocity {
        mu0: f64,
        a_ratio: f64,
        b_decay: f64,
    },
}

impl LocalLaw {
    /// The same checks and argument names as the patch-level law it stands for.
    pub fn validate(&self) -> Result<()> {
        let law = match *self {
            LocalLaw::Coulomb { mu } => FrictionLaw::Constant { mu },
            LocalLaw::Kraft { mu0, lambda, kappa } => FrictionLaw::Falling {
                mu0,
                lambda,
                kappa,
                include_spin: false,
            },
            LocalLaw::SlipVelocity {
                mu0,
                a_ratio,
                b_decay,
            } => FrictionLaw::Exponential {
                mu0,
                a_ratio,
                b_decay,
                include_spin: false,
            },
        };
        law.validate()
    }

    /// μ at zero slip.
    pub fn mu_static(&self) -> f64 {
        match *self {
            LocalLaw::Coulomb { mu } => mu,
            LocalLaw::Kraft { mu0, .. } | LocalLaw::SlipVelocity { mu0, .. } => mu0,
        }
    }

    /// `(μ_s(σ), dμ_s/dσ)` at slip `σ ≥ 0` (per unit rolled distance), rolling speed `v`.
    pub fn eval(&self, sigma: f64, v: f64) -> (f64, f64) {
        match *self {
            LocalLaw::Coulomb { mu } => (mu, 0.0),
            LocalLaw::Kraft { mu0, lambda, kappa } => {
                if sigma <= 0.0 {
                    return (mu0, 0.0);
                }
                let e = (-kappa / sigma).exp();
                (
                    mu0 * (1.0 - lambda * e),
                    -mu0 * lambda * e * kappa / (sigma * sigma),
                )
            }
            LocalLaw::SlipVelocity {
                mu0,
                a_ratio,
                b_decay,
            } => {
                let e = (-b_decay * v * sigma.max(0.0)).exp();
                (
                    mu0 * ((1.0 - a_ratio) * e + a_ratio),
                    -mu0 * (1.0 - a_ratio) * b_decay * v * e,
                )
            }
        }
    }

    /// The same law with its slip dependence removed: μ frozen (the `λ = 0` test of a
    /// mechanism uses the state's own μ per cell, see [`super::NonsteadyContact::constant_friction`]).
    pub fn is_constant(&self) -> bool {
        matches!(self, LocalLaw::Coulomb { .. })
    }
}

/// CONTACT's friction memory: characteristic sliding distance `d_c` (m) and background slip
/// velocity `s0` (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Memory {
    pub distance: f64,
    pub velocity: f64,
}

impl Memory {
    /// The values of the shared CONTACT reference runs (`contact-transient/`): `d_c` = 10 µm,
    /// `s0` = 1 mm/s. The CONTACT user guide puts `d_c` "in the order of µm".
    pub const REFERENCE: Memory = Memory {
        distance: 10e-6,
        velocity: 1e-3,
    };

    pub fn validate(&self) -> Result<()> {
        finite("memory_distance", self.distance)?;
        if !(self.distance > 0.0 && self.distance <= 1e-3) {
            return Err(Error::input(
                "memory_distance",
                format!("must be in (0, 1 mm], got {} m", self.distance),
            ));
        }
        non_negative("memory_velocity", self.velocity)?;
        Ok(())
    }

    /// `θ` of one step of length `h` at slip `σ` and speed `v`, and `dθ/dσ`.
    pub fn theta(&self, h: f64, sigma: f64, v: f64) -> (f64, f64) {
        let s0 = self.velocity / v;
        let dc = self.distance;
        if sigma > s0 {
            let d = dc + h * sigma;
            (dc / d, -dc * h / (d * d))
        } else {
            (dc / (dc + h * s0), 0.0)
        }
    }
}

/// The paper's eq. (1) carried over to the local slip: the [`LocalLaw::Kraft`] with the same
/// μ0 and λ whose steady creep force at `creepage` equals eq. (1)'s `target` (|F|/N of the
/// project's FASTSIM with eq. (1) at the same state). The same κ in the local slip is not
/// the carry-over: the local slip in a partly adhering patch is far below the rigid creepage,
/// so `μ_s(σ)` would stay near μ0 (measured: |F|/N 0.24 against eq. (1)'s 0.28 in Case 1).
/// Eq. (1) is a fit of measured steady creep curves, so the local law is fitted to give the
/// same steady force: one equation for the local `κ'` (bisection on `ln κ'`, the force falls
/// monotonically as `κ'` falls). Returns the law and its force.
pub fn kraft_matching_force(
    target: f64,
    mu0: f64,
    lambda: f64,
    kappa: f64,
    force_of: impl Fn(LocalLaw) -> Result<f64>,
) -> Result<(LocalLaw, f64)> {
    let law = |k: f64| LocalLaw::Kraft {
        mu0,
        lambda,
        kappa: k,
    };
    let (mut lo, mut hi) = ((kappa * 1e-4).ln(), (kappa * 1e4).ln());
    let (flo, fhi) = (force_of(law(lo.exp()))?, force_of(law(hi.exp()))?);
    if !(flo <= target && target <= fhi) {
        // outside what a local Kraft law with this μ0, λ can give: the nearest end
        let k = if target < flo { lo } else { hi };
        let l = law(k.exp());
        return Ok((l, force_of(l)?));
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        let f = force_of(law(mid.exp()))?;
        if f < target {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-6 {
            break;
        }
    }
    let l = law((0.5 * (lo + hi)).exp());
    Ok((l, force_of(l)?))
}

/// [`kraft_matching_force`] on the non-steady contact itself: the local law whose steady
/// `|F|/N` at `creepage` on `patch` equals `target` (eq. (1)'s, from the run's creep model),
/// its steady state computed on the coarsest grid (`f_max` 1 Hz: the steady force needs no
/// time resolution). Shared by the squeal model and the time domain.
#[allow(clippy::too_many_arguments)]
pub fn eq1_as_local_law(
    patch: &crate::mechanics::patch::Patch,
    creepage: [f64; 3],
    target: f64,
    (mu0, lambda, kappa): (f64, f64, f64),
    memory: Option<Memory>,
    speed: f64,
    options: super::NonsteadyOptions,
) -> Result<LocalLaw> {
    let coarse = super::NonsteadyOptions {
        f_max: 1.0,
        ..options
    };
    let (law, _) = kraft_matching_force(target, mu0, lambda, kappa, |l| {
        let m = super::NonsteadyContact::new(patch, creepage, l, memory, speed, coarse)?;
        let f = m.force();
        Ok(f[0].hypot(f[1]) / patch.normal_force)
    })?;
    Ok(law)
}
