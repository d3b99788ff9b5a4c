//! The rail handle `_Rail`: a [`Rail`] validated once when built, shared by every sweep,
//! pole search and Monte Carlo chunk that uses it. Beam supports cross as keyword
//! dictionaries named like [`SUPPORT_FIELDS`], never as positional slots.

use crate::error::{BindResult, detached};
use contact::Error;
use num_complex::Complex64 as C64;
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use squeal_core::Named;
use stability::beam::{BeamSupport, BeamTheory, SUPPORT_FIELDS};
use stability::rail::{FrfTable, M4, RAIL_MODELS, Rail, uic60_concrete};
use stability::wheel::WheelModes;
use std::sync::Arc;

#[pyclass(name = "_Rail", module = "squeal._squeal", frozen)]
pub struct PyRail {
    pub inner: Arc<Rail>,
}

fn support(d: &Bound<'_, PyDict>, what: &str) -> BindResult<BeamSupport> {
    let mut v = [0.0; 11];
    for (x, name) in v.iter_mut().zip(SUPPORT_FIELDS) {
        let item = d
            .get_item(name)
            .ok()
            .flatten()
            .ok_or_else(|| Error::input(format!("{what}.{name}"), "missing"))?;
        *x = item
            .extract::<f64>()
            .map_err(|_| Error::input(format!("{what}.{name}"), "must be a number"))?;
    }
    if d.len() != SUPPORT_FIELDS.len() {
        let extra = d
            .keys()
            .iter()
            .filter_map(|k| k.extract::<String>().ok())
            .find(|k| !SUPPORT_FIELDS.contains(&k.as_str()))
            .unwrap_or_default();
        return Err(Error::input(format!("{what}.{extra}"), "not a beam parameter").into());
    }
    Ok(BeamSupport::from_array(v))
}

fn support_dict<'py>(py: Python<'py>, b: &BeamSupport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, v) in SUPPORT_FIELDS.iter().zip(b.to_array()) {
        d.set_item(name, v)?;
    }
    Ok(d)
}

fn wrap(r: Rail) -> BindResult<PyRail> {
    // A table's coverage is checked against each sweep's band; every other rail needs no band.
    if !matches!(r, Rail::Table(_)) {
        r.validate(f64::MIN_POSITIVE, f64::MAX)?;
    }
    Ok(PyRail { inner: Arc::new(r) })
}

#[pymethods]
impl PyRail {
    /// An immobile rail.
    #[staticmethod]
    fn rigid() -> PyRail {
        PyRail {
            inner: Arc::new(Rail::Rigid),
        }
    }

    /// An infinite beam (`model`: "euler_bernoulli" or "timoshenko") in vertical and lateral
    /// bending, each support a dict of the beam parameters by name.
    #[staticmethod]
    fn beam(
        model: &str,
        vertical: &Bound<'_, PyDict>,
        lateral: &Bound<'_, PyDict>,
    ) -> PyResult<PyRail> {
        let theory = BeamTheory::parse("rail", model).map_err(crate::error::BindError::from)?;
        Ok(wrap(Rail::Beam {
            theory,
            vertical: support(vertical, "vertical")?,
            lateral: support(lateral, "lateral")?,
        })?)
    }

    /// A track-frame FRF table: `frequency` (n,) increasing, `mobility` complex (n, 4, 4).
    #[staticmethod]
    fn table(
        frequency: PyReadonlyArray1<'_, f64>,
        mobility: PyReadonlyArray3<'_, C64>,
    ) -> PyResult<PyRail> {
        let f = frequency.as_array().to_vec();
        let y = mobility.as_array();
        if y.shape()[1..] != [4, 4] || y.shape()[0] != f.len() {
            return Err(crate::error::BindError::from(Error::input(
                "mobility",
                format!("must have shape ({}, 4, 4), got {:?}", f.len(), y.shape()),
            ))
            .into());
        }
        let values: Vec<M4> = (0..f.len())
            .map(|k| std::array::from_fn(|i| std::array::from_fn(|j| y[[k, i, j]])))
            .collect();
        Ok(wrap(Rail::Table(
            FrfTable::new(f, values).map_err(crate::error::BindError::from)?,
        ))?)
    }

    /// Rail modes at the rail head: `frequency` (Hz), `damping` (ζ), mass-normalised
    /// track-frame `shapes` (n, 4).
    #[staticmethod]
    fn modal(
        frequency: PyReadonlyArray1<'_, f64>,
        damping: PyReadonlyArray1<'_, f64>,
        shapes: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<PyRail> {
        let s = shapes.as_array();
        if s.ndim() != 2 || s.shape()[1] != 4 {
            return Err(crate::error::BindError::from(Error::input(
                "shapes",
                "modal rail shapes are (n_modes, 4) at the rail head",
            ))
            .into());
        }
        let w = WheelModes::new(
            frequency.as_array().to_vec(),
            damping.as_array().to_vec(),
            1,
            s.iter().copied().collect(),
        )
        .map_err(crate::error::BindError::from)?;
        Ok(wrap(Rail::Modal(w))?)
    }

    /// UIC60 on concrete sleepers: `(vertical, lateral)` beam parameters by name.
    #[staticmethod]
    fn uic60<'py>(py: Python<'py>) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyDict>)> {
        let (v, l) = uic60_concrete();
        Ok((support_dict(py, &v)?, support_dict(py, &l)?))
    }

    /// The model name (one of `RAIL_MODELS`).
    #[getter]
    fn model(&self) -> &'static str {
        match &*self.inner {
            Rail::Rigid => RAIL_MODELS[0],
            Rail::Beam { theory, .. } => theory.as_str(),
            Rail::Table(_) => RAIL_MODELS[3],
            Rail::Modal(_) => RAIL_MODELS[4],
        }
    }

    /// Point mobility (m/(N·s)) in the contact frame at `contact_angle` (rad), flat complex
    /// `(n·16,)` for `frequency` (n,) in Hz.
    fn mobility<'py>(
        &self,
        py: Python<'py>,
        frequency: PyReadonlyArray1<'py, f64>,
        contact_angle: f64,
    ) -> PyResult<Bound<'py, PyArray1<C64>>> {
        let f = frequency.as_array().to_vec();
        let r = self.inner.clone();
        let out = detached(py, move || {
            contact::error::finite("contact_angle", contact_angle)?;
            let mut out = Vec::with_capacity(16 * f.len());
            for &x in &f {
                contact::error::positive("frequency", x)?;
                r.validate(x, x)?;
                let m = r.contact_mobility(x, contact_angle, contact_angle);
                out.extend(m.iter().flatten());
            }
            Ok(out)
        })?;
        Ok(PyArray1::from_vec(py, out))
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRail>()?;
    m.add("RAIL_MODELS", RAIL_MODELS.to_vec())?;
    m.add("BEAM_FIELDS", SUPPORT_FIELDS.to_vec())?;
    Ok(())
}
