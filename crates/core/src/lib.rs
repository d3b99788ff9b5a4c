//! `squeal_core`: the leaf crate every link of the squeal chain shares.
//!
//! * [`error`]: the one error type ([`Error`], [`Result`]) and, from [`validate`], the
//!   argument validators whose errors name the argument;
//! * [`interrupt`]: the cancellation token long computations poll;
//! * [`frames`]: units, frames and sign conventions, defined once for every crate;
//! * [`modal`] and [`modal_csv`]: the wheel modal table (the interface between the wheel FE
//!   and the squeal model) and its CSV file format;
//! * [`names`]: the names of every enum that crosses a boundary (side, direction, mode type
//!   and family, damping rule), written once;
//! * [`reference`]: where the tests find the reference data (`$SQUEAL_REFERENCE`).

pub mod error;
pub mod frames;
pub mod interrupt;
pub mod modal;
pub mod modal_csv;
pub mod names;
pub mod reference;
pub mod validate;

pub use error::{Error, Result};
pub use interrupt::Interrupt;
pub use names::Named;
