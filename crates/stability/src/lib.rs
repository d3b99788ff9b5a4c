//! `stability`: the curve-squeal model (wheel and rail dynamics, linearised contact,
//! open-loop Nyquist stability, closed-loop poles, Monte Carlo).
//!
//! Errors are [`contact::Error`], shared by the whole chain.

pub mod modal;

pub use contact::{Error, Result};
