//! Normal and tangential contact mechanics (Hertz, Kalker, SHE, FASTSIM, Polach,
//! friction laws, saturation creepage) and their linearisation for the squeal model.
//!
//! Signs and frames: [`crate::frames`] (forces on the wheel, creepages wheel minus rail,
//! Kalker's linear law `Fx = -f11 ξ`, `Fy = -f22 η - f23 φ`, `Mz = f23 η - f33 φ`).

pub mod creep;
pub mod elliptic;
pub mod exact;
pub mod fastsim;
pub mod friction;
pub mod hertz;
pub mod kalker;
pub mod linear;
pub mod linearise;
pub mod nonsteady;
pub mod patch;
pub mod polach;
pub mod saturation;
pub mod she;
pub mod strips;

pub use creep::{CreepModel, creep_force};
pub use exact::{ExactSolver, LocalFriction};
pub use fastsim::{Bound, Fastsim, Flexibility};
pub use friction::{FrictionLaw, PAPER_LAMBDA, total_creepage};
pub use hertz::{
    Hertz, HertzZone, contact_modulus, contact_modulus_shear, hertz, hertz_from_semi_axes,
    hertz_zone,
};
pub use kalker::{CreepStiffness, kalker_coefficients};
pub use linear::LinearContact;
pub use linearise::{linearise, linearise_fastsim_falling};
pub use nonsteady::{LocalLaw, Memory, NonsteadyContact, NonsteadyOptions};
pub use patch::Patch;
pub use saturation::{Saturation, saturation_creepage};
