//! `curving`: quasi-static steady-state curving of whole trains (filled in by its issue).

//!
//! Errors are [`contact::Error`], shared by the whole chain.

pub use contact::{Error, Result};
