//! Binding of the contact's frequency response `H(f)` (non-steady rolling): the exact
//! (Kalker/CONTACT) model. The table is built in `squeal._transfer`.

use crate::error::detached;
use crate::mechanics::PyFrictionLaw;
use contact::Error;
use contact::mechanics::exact::solver::local_friction;
use contact::mechanics::exact::{
    FrictionMemory, Route, TransferOptions, TransientFriction, TransientSetup,
    frequency_response_with,
};
use contact::mechanics::{ExactSolver, Patch};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;

/// `H` of the exact model: flat `[k][out][in][re, im]` (18 values per frequency), outputs
/// `[Fx, Fy, Mz]/(μ0 N)`, inputs `[ξ, η, φ]`. `dq`, `memory_distance` NaN: not given.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn mech_creep_transfer_exact<'py>(
    py: Python<'py>,
    normal_force: f64,
    a: f64,
    b: f64,
    shear_modulus: f64,
    poisson: f64,
    creepage: [f64; 3],
    friction: PyRef<'_, PyFrictionLaw>,
    speed: f64,
    frequencies: PyReadonlyArray1<'py, f64>,
    nx: usize,
    ny: usize,
    factor: f64,
    dq: f64,
    memory_distance: f64,
    memory_velocity: f64,
    route: &str,
    delta: f64,
    hold: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let law = friction.inner;
    let freqs = frequencies.as_array().to_vec();
    let route = route.to_owned();
    let out = detached(py, move || {
        let route = match route.as_str() {
            "linear" => Route::Linear,
            "time" => Route::Time { delta, hold },
            r => {
                return Err(
                    Error::input("route", format!("\"linear\" or \"time\", got {r:?}")).into(),
                );
            }
        };
        let patch = Patch::new(normal_force, a, b, shear_modulus, poisson)?;
        let solver = ExactSolver::new(nx, ny, factor)?;
        law.check_speed(speed)?;
        let lf = local_friction(&law, &patch, creepage, speed)?;
        let memory = if memory_distance.is_nan() {
            None
        } else {
            Some(FrictionMemory::new(memory_distance, memory_velocity)?)
        };
        let dq = (!dq.is_nan()).then_some(dq);
        let mut setup = TransientSetup::hertz(&solver, &patch, speed, dq)?;
        let h = frequency_response_with(
            &mut setup,
            creepage,
            &TransientFriction::new(lf, memory),
            &freqs,
            &TransferOptions {
                dq,
                route,
                ..TransferOptions::default()
            },
        )?;
        let mut out = Vec::with_capacity(18 * h.len());
        for hk in &h {
            for row in hk {
                for v in row {
                    out.push(v.re);
                    out.push(v.im);
                }
            }
        }
        Ok(out)
    })?;
    Ok(PyArray1::from_vec(py, out))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(mech_creep_transfer_exact, m)?)?;
    Ok(())
}
