//! Bindings of the profiles link (filled in by its issue).

use pyo3::prelude::*;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_check_positive, m)?)?;
    Ok(())
}

/// Smoke entry point used by the build check: raises `squeal.InputError` for x <= 0.
#[pyfunction]
fn _check_positive(py: Python<'_>, x: f64) -> PyResult<f64> {
    crate::error::detached(py, move || Ok(contact::error::positive("x", x)?))
}
