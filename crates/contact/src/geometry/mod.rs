//! Rigid wheelset-on-track contact geometry.
//!
//! * [`setup`]: a wheelset (two profiled wheels, back-to-back, flange-back position,
//!   nominal radius) placed on two inclined rails at a gauge measured below the crown.
//! * [`gap`]: the low-level primitive: for any wheelset pose, every local minimum of the
//!   wheel-rail gap on each wheel (the gap may be negative), allocation-free.
//! * [`rigid`]: the classical rigid solution (roll and vertical position such that both
//!   wheels touch) per lateral shift, with Δr; [`conicity`]: EN 15302 equivalent conicity.
//!
//! Frames follow [`crate::frames`]: track `y` positive to the left, `z` up; the tables use
//! the Manchester *lateral shift*, positive towards the right rail.

// `!(x > 0.0)` is deliberate throughout: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod conicity;
pub mod gap;
pub mod regime;
pub mod rigid;
pub mod setup;
mod solve1d;
pub mod strips;

pub use gap::{GapMinimum, GapScratch, MAX_MINIMA, Pose};
pub use regime::{FlangeFlank, Regime, nadal_limit};
pub use rigid::{RigidContact, RigidSolver};
pub use setup::{ContactGeometry, Side, Track, Wheelset};
