//! Exact rolling contact: Kalker's theory on a half-space grid, as CONTACT computes it
//! (steady rolling, `T = 3`, and transient rolling, `T = 2`), for two bodies of equal elastic materials.
//!
//! * [`grid`]: the potential contact area and its elements;
//! * [`influence`]: Love's / Cerruti's influence coefficients of uniform traction on a
//!   rectangle;
//! * [`convolution`]: FFT convolution with zero padding (rustfft);
//! * [`normal`]: the normal problem (Polonsky–Keer constrained CG, total force prescribed);
//! * [`tangential`]: the steady-rolling tangential problem (Newton–GMRES);
//! * [`memory`]: CONTACT's friction memory;
//! * [`transient`]: non-steady rolling (CONTACT's `T = 2`), time stepping;
//! * [`transfer`]: the frequency response `H(f)` about a steady state;
//! * [`solver`]: [`ExactSolver`], the reusable solver of one patch;
//! * [`coefficients`]: Kalker's C11…C33 from the solver's linear limit.

pub mod coefficients;
pub mod convolution;
pub mod element;
pub mod gmres;
pub mod grid;
pub mod influence;
pub mod memory;
pub mod normal;
pub mod solver;
pub mod tangential;
pub mod transfer;
pub mod transient;

pub use coefficients::{
    exact_creep_coefficients, exact_creep_coefficients_extrapolated, exact_saturation_creepage,
};
pub use grid::Grid;
pub use memory::FrictionMemory;
pub use normal::NormalSolution;
pub use rustfft::num_complex::Complex64;
pub use solver::{ExactSolution, ExactSolver};
pub use tangential::{LocalFriction, TangentialOptions, TangentialSolution};
pub use transfer::{Route, TransferOptions, frequency_response, frequency_response_with};
pub use transient::{HarmonicFit, TransientFriction, TransientSetup, harmonic_response};
