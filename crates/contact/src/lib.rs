//! `contact`: the first two links of the squeal chain.
//!
//! * [`profiles`]: wheel and rail profiles (analytic S1002 and 60E1, file readers, smoothing).
//! * [`geometry`]: rigid wheelset-on-track contact geometry (contact points, roll, Δr, conicity).
//! * [`mechanics`]: normal and tangential contact (Hertz, Kalker, SHE, FASTSIM, Polach,
//!   friction laws, saturation creepage, linearisation).
//!
//! Frames and sign conventions for every crate are defined in [`frames`], the error type in
//! [`error`]; both live in the leaf crate `squeal_core` and are re-exported here.

pub use squeal_core::frames;

/// The chain's error type with the argument validators, as every crate imports them.
pub mod error {
    pub use squeal_core::error::*;
    pub use squeal_core::validate::*;
}
pub mod geometry;
pub mod mechanics;
pub mod profiles;

pub use error::{Error, Result};
