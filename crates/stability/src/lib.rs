//! `stability`: the curve-squeal model (wheel and rail dynamics, linearised contact,
//! open-loop Nyquist stability, closed-loop poles, Monte Carlo).
//!
//! Conventions are those of `contact::frames`: contact frame x forward, y lateral (left),
//! z normal into the wheel; forces on the wheel; relative velocity wheel minus rail.
//! Errors are [`contact::Error`], shared by the whole chain.

pub mod beam;
pub mod cause;
pub mod closed_loop;
pub mod complex_s;
pub mod contact_dynamics;
pub mod coupling;
pub mod eig;
pub mod grid;
pub mod gyro;
pub mod instability;
pub mod linearisation;
pub mod mechanism;
pub mod montecarlo;
pub mod nyquist;
pub mod pairs;
pub mod poles;
pub mod rail;
pub mod rotation;
pub mod tread;
pub mod wheel;
pub mod wheel_scatter;

pub use contact::mechanics::LinearContact;
pub use contact::{Error, Result};
pub use num_complex::Complex64 as C64;
/// The modal table and its CSV format live in the leaf crate (the wheel FE writes them too).
pub use squeal_core::{modal, modal_csv};
