//! `wheelfe`: axisymmetric Fourier finite elements for wheel modes (filled in by its issue).

//!
//! Errors are [`contact::Error`], shared by the whole chain.

pub use contact::{Error, Result};
