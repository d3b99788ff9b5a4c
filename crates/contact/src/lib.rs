//! `contact`: the first two links of the squeal chain.
//!
//! * [`profiles`]: wheel and rail profiles (analytic S1002 and 60E1, file readers, smoothing).
//! * [`geometry`]: rigid wheelset-on-track contact geometry (contact points, roll, Δr, conicity).
//! * [`mechanics`]: normal and tangential contact (Hertz, Kalker, SHE, FASTSIM, Polach,
//!   friction laws, saturation creepage, linearisation).
//!
//! Frames and sign conventions for every crate are defined in [`frames`].

pub mod error;
pub mod frames;
pub mod geometry;
pub mod mechanics;
pub mod profiles;

pub use error::{Error, Result};
