//! Bindings of the stability link's sweeps: generalised Nyquist, exact poles and the wheel
//! mobility; flat numpy arrays in and out, the rail as its `_Rail` handle. The Monte Carlo
//! study is `montecarlo.rs`, the rail `rail.rs`, the modal table `table.rs`.

use crate::error::{BindResult, detached};
use crate::modes::PyWheelModes;
use crate::rail::PyRail;
use contact::Error;
use contact::mechanics::LinearContact;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use squeal_core::Named;
use stability::coupling::{Contact, Directions, Model};
use stability::nyquist::{Instability, NyquistOptions, Scratch, nyquist};
use stability::poles::closed_loop_poles;
use stability::rail::Rail;
use stability::wheel::WheelModes;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_stability_nyquist, m)?)?;
    m.add_function(wrap_pyfunction!(_stability_poles, m)?)?;
    m.add("DIRECTIONS", squeal_core::names::Direction::names())?;
    m.add(
        "PAPER_DIRECTIONS",
        squeal_core::names::PAPER_DIRECTIONS
            .iter()
            .map(|d| d.as_str())
            .collect::<Vec<_>>(),
    )?;
    Ok(())
}

/// Contact spec: `(N, V, k_N, jacobian[9] row-major, steady_force[3], contact_angle,
/// constant-friction jacobian[9] or None)`.
type ContactSpec = (f64, f64, f64, Vec<f64>, Vec<f64>, f64, Option<Vec<f64>>);

fn linear(c: &ContactSpec) -> BindResult<Contact> {
    let (n, v, kn, j, f0, angle, jc) = c;
    if j.len() != 9 || f0.len() != 3 || jc.as_ref().is_some_and(|c| c.len() != 9) {
        return Err(Error::input("contact", "jacobian must be 3x3 and steady_force 3").into());
    }
    let m3 = |j: &[f64]| std::array::from_fn(|a| std::array::from_fn(|b| j[3 * a + b]));
    let f = [f0[0], f0[1], f0[2]];
    let mut linear = LinearContact::new(*n, *v, *kn, m3(j), f)?;
    if let Some(c) = jc {
        linear = linear.with_constant_friction_jacobian(m3(c))?;
    }
    Ok(Contact {
        linear,
        angle: *angle,
        dynamics: None,
    })
}

pub(crate) fn options(f_min: f64, f_max: f64, base_points: usize) -> NyquistOptions {
    let mut o = NyquistOptions {
        f_min,
        f_max,
        ..Default::default()
    };
    o.grid.base_points = base_points;
    o
}

fn model(
    w: WheelModes,
    contacts: &[ContactSpec],
    rail: &Rail,
    directions: &[String],
) -> BindResult<Model> {
    let cs = contacts
        .iter()
        .map(linear)
        .collect::<BindResult<Vec<_>>>()?;
    Ok(Model::new(w, rail.clone(), cs)?.with_directions(Directions::from_names(directions)?))
}

/// The columns of an instability table (shared by the sweep and the Monte Carlo).
pub(crate) fn set_instabilities(
    py: Python<'_>,
    d: &Bound<'_, PyDict>,
    inst: &[&Instability],
) -> PyResult<()> {
    let col = |f: fn(&Instability) -> f64| PyArray1::from_iter(py, inst.iter().map(|i| f(i)));
    let idx =
        |f: fn(&Instability) -> usize| PyArray1::from_iter(py, inst.iter().map(|i| f(i) as i64));
    d.set_item("frequency", col(|i| i.frequency))?;
    d.set_item("growth_rate", col(|i| i.growth_rate))?;
    d.set_item("crossing_frequency", col(|i| i.crossing_frequency))?;
    d.set_item("margin", col(|i| i.margin))?;
    d.set_item("branch", idx(|i| i.branch))?;
    d.set_item("mode", idx(|i| i.mode))?;
    d.set_item("mode_frequency", col(|i| i.mode_frequency))?;
    d.set_item("effective_damping", col(|i| i.effective_damping))?;
    d.set_item("contact_gain", col(|i| i.contact_gain))?;
    d.set_item(
        "mechanism",
        inst.iter().map(|i| i.mechanism.name()).collect::<Vec<_>>(),
    )?;
    Ok(())
}

/// Nyquist sweep: dict of arrays (instabilities and all crossings) plus counts.
#[allow(clippy::too_many_arguments)]
#[pyfunction]
fn _stability_nyquist<'py>(
    py: Python<'py>,
    wheel: PyRef<'_, PyWheelModes>,
    rotation: f64,
    contacts: Vec<ContactSpec>,
    rail: PyRef<'_, PyRail>,
    f_min: f64,
    f_max: f64,
    base_points: usize,
    directions: Vec<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let (rail, wheel) = (rail.inner.clone(), wheel.turning(rotation)?);
    let r = detached(py, move || {
        let m = model(wheel, &contacts, &rail, &directions)?;
        Ok(nyquist(
            &m,
            &options(f_min, f_max, base_points),
            &mut Scratch::new(m.dim()),
        )?)
    })?;
    let d = PyDict::new(py);
    let inst: Vec<&Instability> = r.instabilities.iter().collect();
    set_instabilities(py, &d, &inst)?;
    let c = &r.crossings;
    d.set_item(
        "crossings_frequency",
        PyArray1::from_iter(py, c.iter().map(|x| x.frequency)),
    )?;
    d.set_item(
        "crossings_real",
        PyArray1::from_iter(py, c.iter().map(|x| x.real)),
    )?;
    d.set_item(
        "crossings_branch",
        PyArray1::from_iter(py, c.iter().map(|x| x.branch as i64)),
    )?;
    d.set_item(
        "crossings_downward",
        c.iter().map(|x| x.downward).collect::<Vec<_>>(),
    )?;
    d.set_item("net_count", r.net_count)?;
    d.set_item("n_frequencies", r.n_frequencies)?;
    Ok(d)
}

/// All closed-loop poles with Im ≥ 0 (rigid rail): `(frequency, growth_rate)`.
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
#[pyfunction]
fn _stability_poles<'py>(
    py: Python<'py>,
    wheel: PyRef<'_, PyWheelModes>,
    rotation: f64,
    contacts: Vec<ContactSpec>,
    rail: PyRef<'_, PyRail>,
    directions: Vec<String>,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
    let (rail, wheel) = (rail.inner.clone(), wheel.turning(rotation)?);
    let p = detached(py, move || {
        let m = model(wheel, &contacts, &rail, &directions)?;
        Ok(closed_loop_poles(&m)?)
    })?;
    Ok((
        PyArray1::from_iter(py, p.iter().map(|x| x.frequency)),
        PyArray1::from_iter(py, p.iter().map(|x| x.growth_rate)),
    ))
}
