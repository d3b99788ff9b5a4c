//! Non-steady rolling contact, fast: the linearised non-steady FASTSIM of one patch, for
//! every Monte Carlo run and every contact of the squeal model.
//!
//! Kalker's FASTSIM (strips along the rolling direction, traction proportional to the local
//! elastic displacement through the flexibilities `L1, L2, L3`) is a transport equation: a
//! material point's traction accumulates the rigid slip as it travels from the leading
//! edge, `Dp/Dt = −V w̃` in adhesion, and is bounded by `μ p_n` where it slips. The steady
//! state is the project's FASTSIM; its non-steady form keeps the time a perturbation needs
//! to travel through the patch (`2a/V`, comparable with one period at 1–10 kHz), which a
//! quasi-static creep slope leaves out. At `f·2a/V ≫ 1` the patch responds as a tangential
//! spring, not as a damper.
//!
//! * [`law`]: the local friction law (the paper's eq. (1) of the local slip) and CONTACT's
//!   friction memory;
//! * [`cell`]: one cell's steady map and Jacobian;
//! * [`model`]: [`NonsteadyContact`], the steady state and `H(s)`, analytic in `s`;
//! * [`shift`]: `H(s)`: the march and the shift flexibility's loop through the total force;
//! * [`march`]: the same contact marched in time, nonlinear (the time domain's).
//!
//! Validation against CONTACT's transient rolling on the paper's Case 1 patch:
//! `tests/mechanics_nonsteady.rs` and docs/mechanics.md.

pub mod cell;
pub mod law;
pub mod march;
pub mod model;
pub mod shift;

pub use law::{LocalLaw, Memory};
pub use march::MarchState;
pub use model::{NonsteadyContact, NonsteadyOptions, step_average};
