//! The normal and tangential contact laws of the solver: thin adapters to
//! `contact::mechanics` (no contact physics is implemented in this crate).
//!
//! * [`MultiHertz`]: every gap minimum that overlaps is a Hertzian zone,
//!   `N = K δ^1.5` from `contact::mechanics::hertz_zone` with the curvature sums at the
//!   minimum (`h = A x² + B y²`, `A = (k_wheel,long + k_rail,long)/2`, likewise `B`);
//! * [`MechanicsCreep`]: one of the creep-force models of `contact::mechanics`
//!   (Kalker linear, SHE, FASTSIM, Polach) on the patch of that zone, Coulomb bound
//!   `μ N` with the track's `μ`;
//! * [`FixedLinear`]: Kalker's linear law with given coefficients (closed-form checks).

use crate::wheelrail::{CreepInput, CreepLaw, Curvatures, NormalLaw, NormalPatch};
use contact::Result;
use contact::mechanics::{self as mech, CreepStiffness, Patch, contact_modulus, hertz_zone};

/// Elastic constants of wheel and rail (the same steel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus (Pa).
    pub young: f64,
    pub poisson: f64,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            young: 2.1e11,
            poisson: 0.28,
        }
    }
}

impl Material {
    /// `E*` with `1/E* = 2(1-ν²)/E` (`contact::mechanics::contact_modulus`).
    pub fn contact_modulus(&self) -> Result<f64> {
        contact_modulus(self.young, self.poisson, self.young, self.poisson)
    }

    /// Shear modulus `G = E/(2(1+ν))` (Pa): Kalker's combined `G` of identical bodies.
    pub fn shear_modulus(&self) -> f64 {
        self.young / (2.0 * (1.0 + self.poisson))
    }
}

/// Smallest lateral curvature sum `B` (1/m) handed to Hertz: a nearly conformal zone
/// (concave flange root on the gauge corner) whose sum of curvatures vanishes or turns
/// negative is outside Hertz theory; it is treated as a zone of 1 m relative radius.
pub const MIN_CURVATURE_SUM: f64 = 0.5;

/// The multi-Hertzian normal law of `contact::mechanics`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiHertz {
    /// `E*` (Pa).
    pub e_star: f64,
}

impl MultiHertz {
    pub fn new(material: &Material) -> Result<Self> {
        Ok(MultiHertz {
            e_star: material.contact_modulus()?,
        })
    }
}

impl NormalLaw for MultiHertz {
    fn patch(&self, penetration: f64, c: &Curvatures) -> Result<NormalPatch> {
        let a = (0.5 * (c.wheel_long + c.rail_long)).max(MIN_CURVATURE_SUM);
        let b = (0.5 * (c.wheel_lat + c.rail_lat)).max(MIN_CURVATURE_SUM);
        let z = hertz_zone(penetration, a, b, self.e_star)?;
        Ok(NormalPatch {
            force: z.normal_force,
            a: z.a,
            b: z.b,
        })
    }
}

/// A creep-force model of `contact::mechanics` on the solver's patches.
#[derive(Debug, Clone, PartialEq)]
pub struct MechanicsCreep {
    pub model: mech::CreepModel,
    /// Combined shear modulus (Pa) and Poisson ratio of wheel and rail.
    pub shear_modulus: f64,
    pub poisson: f64,
}

impl CreepLaw for MechanicsCreep {
    fn forces(&self, c: &CreepInput) -> Result<[f64; 3]> {
        let patch = Patch::new(c.normal_force, c.a, c.b, self.shear_modulus, self.poisson)?;
        Ok(self
            .model
            .force_mu(&patch, [c.xi, c.eta, c.phi], c.friction))
    }
}

/// Kalker's linear law with fixed `[f11, f22, f23, f33]` (N, N, N m, N m²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedLinear(pub [f64; 4]);

impl CreepLaw for FixedLinear {
    fn forces(&self, c: &CreepInput) -> Result<[f64; 3]> {
        let [f11, f22, f23, f33] = self.0;
        let k = CreepStiffness {
            f11,
            f22,
            f23,
            f33,
            c: [f64::NAN; 4],
        };
        Ok(k.linear(c.xi, c.eta, c.phi))
    }
}
