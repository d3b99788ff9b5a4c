//! `squeal._squeal`: the private native module behind the `squeal` Python package.
//!
//! It converts and nothing else: arguments in, numpy arrays out, core errors mapped to
//! Python exceptions by [`error`]. Each submodule binds one concept of the chain; the
//! public API is written in Python around it.

mod curving;
mod error;
mod geometry;
mod interrupt;
mod mechanics;
mod modes;
mod montecarlo;
mod nonsteady;
mod profiles;
mod rail;
mod sound;
mod stability;
mod table;
mod transfer;
mod transient;
mod wheel;

use pyo3::prelude::*;

#[pymodule]
fn _squeal(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    profiles::register(m)?;
    geometry::register(m)?;
    mechanics::register(m)?;
    wheel::register(m)?;
    stability::register(m)?;
    rail::register(m)?;
    modes::register(m)?;
    table::register(m)?;
    montecarlo::register(m)?;
    nonsteady::register(m)?;
    curving::register(m)?;
    sound::register(m)?;
    transient::register(m)?;
    transfer::register(m)?;
    Ok(())
}
