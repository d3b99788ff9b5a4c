//! The Monte Carlo study handle `_MonteCarlo`: built and validated once (wheel source, rail,
//! nominal states, ranges, contact model, grid cache, worker pool), then run chunk by chunk
//! with the GIL released. The linearisation of every run is native (a creep model with the
//! paper's falling friction, in the worker threads); a Python callable is the escape hatch
//! for a user's own contact law, and the only Python code ever called back.

use crate::error::{BindError, BindResult, detached};
use crate::mechanics::PyCreepModel;
use crate::modes::PyWheelModes;
use crate::rail::PyRail;
use crate::stability::{options, set_instabilities};
use crate::table::{self, PyModalTable};
use contact::Error;
use contact::mechanics::LinearContact;
use contact::mechanics::{Memory, NonsteadyOptions};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use squeal_core::Named;
use squeal_core::names::Side;
use stability::coupling::Directions;
use stability::linearisation::FallingContact;
use stability::montecarlo::ContactDynamicsChoice;
use stability::montecarlo::{
    ContactNominal, MonteCarlo, Nominal, Ranges, RunResult, SampledInputs, WheelSample,
    WheelSource, thread_pool,
};
use stability::nyquist::{GridCache, Instability};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

#[pyclass(name = "_MonteCarlo", module = "squeal._squeal", frozen)]
pub struct PyMonteCarlo {
    mc: MonteCarlo,
    cache: Option<GridCache>,
    pool: rayon::ThreadPool,
    native: Option<FallingContact>,
    callback: Option<Py<PyAny>>,
    calls: AtomicUsize,
    /// The cancellation token every run checks before it starts.
    cancel: AtomicBool,
}

/// `d[key]` as a number; the error names `what.key`.
fn num(d: &Bound<'_, PyDict>, what: &str, key: &str) -> BindResult<f64> {
    let v = d
        .get_item(key)
        .ok()
        .flatten()
        .ok_or_else(|| Error::input(format!("{what}.{key}"), "missing"))?;
    Ok(v.extract::<f64>()
        .map_err(|_| Error::input(format!("{what}.{key}"), "must be a number"))?)
}

fn triple(d: &Bound<'_, PyDict>, what: &str, key: &str) -> BindResult<[f64; 3]> {
    let v = d
        .get_item(key)
        .ok()
        .flatten()
        .ok_or_else(|| Error::input(format!("{what}.{key}"), "missing"))?;
    Ok(v.extract::<[f64; 3]>()
        .map_err(|_| Error::input(format!("{what}.{key}"), "must be three numbers"))?)
}

/// `d[key]` as `None` or two numbers `[low, high]`.
fn pair(d: &Bound<'_, PyDict>, what: &str, key: &str) -> BindResult<Option<[f64; 2]>> {
    match d.get_item(key).ok().flatten() {
        None => Ok(None),
        Some(v) if v.is_none() => Ok(None),
        Some(v) => Ok(Some(v.extract::<[f64; 2]>().map_err(|_| {
            Error::input(
                format!("{what}.{key}"),
                "must be None or two numbers [low, high]",
            )
        })?)),
    }
}

fn contact_nominal(d: &Bound<'_, PyDict>, what: &str) -> BindResult<ContactNominal> {
    Ok(ContactNominal {
        normal_load: num(d, what, "normal_load")?,
        kappa: num(d, what, "kappa")?,
        contact_angle: num(d, what, "contact_angle")?,
        creepage: triple(d, what, "creepage")?,
        lateral_position: num(d, what, "lateral_position")?,
        mu: num(d, what, "mu")?,
        semi_axes: [num(d, what, "a")?, num(d, what, "b")?],
    })
}

/// Calls the Python linearisation `f(inputs: dict) -> (N, V, k_N, J[9], f0[3], J_const[9]
/// or None)` with the GIL.
fn py_linearise(f: &Py<PyAny>, i: &SampledInputs) -> contact::Result<LinearContact> {
    type Out = (f64, f64, f64, [f64; 9], [f64; 3], Option<[f64; 9]>);
    Python::attach(|py| {
        let r = inputs_dict(py, i)
            .and_then(|d| f.call1(py, (d,)))
            .and_then(|out| out.extract::<Out>(py));
        let m3 = |j: [f64; 9]| std::array::from_fn(|a| std::array::from_fn(|b| j[3 * a + b]));
        match r {
            Ok((n, v, kn, j, f0, jc)) => {
                let lc = LinearContact::new(n, v, kn, m3(j), f0)?;
                match jc {
                    Some(c) => lc.with_constant_friction_jacobian(m3(c)),
                    None => Ok(lc),
                }
            }
            Err(e) => Err(Error::input("linearise", format!("raised {e}"))),
        }
    })
}

fn inputs_dict<'py>(py: Python<'py>, i: &SampledInputs) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("run", i.run)?;
    d.set_item("normal_load", i.normal_load)?;
    d.set_item("speed", i.speed)?;
    d.set_item("kappa", i.kappa)?;
    d.set_item("lambda", i.lambda)?;
    d.set_item("contact_angle", i.contact_angle)?;
    d.set_item("creepage", i.creepage.to_vec())?;
    d.set_item("lateral_position", i.lateral_position)?;
    d.set_item("contact", i.contact)?;
    d.set_item("mu", i.mu)?;
    d.set_item("a", i.semi_axes[0])?;
    d.set_item("b", i.semi_axes[1])?;
    Ok(d)
}

#[pymethods]
impl PyMonteCarlo {
    /// Everything is checked here, once; `run` then only runs.
    #[new]
    #[pyo3(signature = (*, nominal, others, ranges, seed, rail, f_min, f_max, base_points,
        directions, rotation, threads, table=None, side="left", damping_rule="paper",
        low_damping=1e-3, modes=None, contact_model=None, shear_modulus=8.076923076923077e10,
        poisson=0.3, linearise=None, contact_dynamics="steady", memory_distance=1e-5,
        memory_velocity=1e-3))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        nominal: &Bound<'_, PyDict>,
        others: Vec<Bound<'_, PyDict>>,
        ranges: &Bound<'_, PyDict>,
        seed: u64,
        rail: &PyRail,
        f_min: f64,
        f_max: f64,
        base_points: usize,
        directions: Vec<String>,
        rotation: bool,
        threads: usize,
        table: Option<&PyModalTable>,
        side: &str,
        damping_rule: &str,
        low_damping: f64,
        modes: Option<PyRef<'_, PyWheelModes>>,
        contact_model: Option<PyRef<'_, PyCreepModel>>,
        shear_modulus: f64,
        poisson: f64,
        linearise: Option<Py<PyAny>>,
        contact_dynamics: &str,
        memory_distance: f64,
        memory_velocity: f64,
    ) -> PyResult<Self> {
        let dynamics = match contact_dynamics {
            "steady" => ContactDynamicsChoice::Steady,
            "nonsteady" => {
                if linearise.is_some() {
                    return Err(BindError::from(Error::input(
                        "contact_dynamics",
                        "\"nonsteady\" needs the native linearisation (a Python `linearise` gives only a steady slope)",
                    ))
                    .into());
                }
                let memory = Memory {
                    distance: memory_distance,
                    velocity: memory_velocity,
                };
                memory.validate().map_err(BindError::from)?;
                ContactDynamicsChoice::NonSteady {
                    shear_modulus,
                    poisson,
                    memory: Some(memory),
                    // 8 strips, 6 cells per traction wavelength at f_max: against a grid three
                    // times finer, 1.1 % of max |H(0)| with Coulomb friction and 5.9 % with the
                    // falling law and memory (which converges slowly in the cell size); the
                    // cost of every H(s) grows with the cells (docs/mechanics.md)
                    options: NonsteadyOptions {
                        f_max: f_max.max(1.0),
                        ny: 8,
                        cells_per_wavelength: 6.0,
                        ..NonsteadyOptions::default()
                    },
                }
            }
            other => {
                return Err(BindError::from(Error::input(
                    "contact_dynamics",
                    format!("must be \"nonsteady\" or \"steady\", got {other:?}"),
                ))
                .into());
            }
        };
        let n0 = contact_nominal(nominal, "nominal")?;
        let others = others
            .iter()
            .map(|d| contact_nominal(d, "others"))
            .collect::<BindResult<Vec<_>>>()?;
        let c = triple(ranges, "ranges", "creepage")?;
        let ranges = Ranges {
            normal_load: num(ranges, "ranges", "normal_load")?,
            speed: num(ranges, "ranges", "speed")?,
            kappa: num(ranges, "ranges", "kappa")?,
            contact_angle: num(ranges, "ranges", "contact_angle")?,
            creepage: c,
            lateral_position: num(ranges, "ranges", "lateral_position")?,
            mu: num(ranges, "ranges", "mu")?,
            frequency_scatter: num(ranges, "ranges", "frequency_scatter")?,
            damping: pair(ranges, "ranges", "damping")?,
            low_order_damping: pair(ranges, "ranges", "low_order_damping")?,
        };
        let nominal = Nominal {
            normal_load: n0.normal_load,
            speed: num(nominal, "nominal", "speed")?,
            kappa: n0.kappa,
            lambda: num(nominal, "nominal", "lambda")?,
            contact_angle: n0.contact_angle,
            creepage: n0.creepage,
            lateral_position: n0.lateral_position,
            mu: n0.mu,
            semi_axes: n0.semi_axes,
        };
        let wheel_source = match (table, modes) {
            (Some(t), None) => WheelSource::Table {
                table: (*t.inner).clone(),
                side: Side::parse("side", side).map_err(BindError::from)?,
                damping: table::damping(damping_rule, low_damping, Vec::new())?,
            },
            (None, Some(w)) => WheelSource::Modes((*w.inner).clone()),
            _ => {
                return Err(BindError::from(Error::input(
                    "wheel",
                    "give either a modal table or wheel modes",
                ))
                .into());
            }
        };
        let native = match &linearise {
            Some(f) if !f.bind(py).is_callable() => {
                return Err(BindError::from(Error::input("linearise", "must be callable")).into());
            }
            Some(_) => None,
            None => {
                let model = contact_model.ok_or_else(|| {
                    BindError::from(Error::input(
                        "contact_model",
                        "needed by the native linearisation (or give `linearise`)",
                    ))
                })?;
                Some(
                    FallingContact::new(model.inner.clone(), shear_modulus, poisson)
                        .map_err(BindError::from)?,
                )
            }
        };
        if native.is_some() {
            // The native linearisation needs each patch's μ0 and semi-axes.
            let patches =
                std::iter::once(("nominal", n0)).chain(others.iter().map(|o| ("others", *o)));
            for (what, c) in patches {
                for (key, v) in [("mu", c.mu), ("a", c.semi_axes[0]), ("b", c.semi_axes[1])] {
                    if v.is_nan() {
                        return Err(BindError::from(Error::input(
                            format!("{what}.{key}"),
                            "needed by the native linearisation",
                        ))
                        .into());
                    }
                }
            }
        }
        let mc = MonteCarlo {
            contact_dynamics: dynamics,
            nominal,
            ranges,
            seed,
            wheel: wheel_source,
            rail: (*rail.inner).clone(),
            options: options(f_min, f_max, base_points),
            directions: Directions::from_names(&directions).map_err(BindError::from)?,
            rotation,
            others,
        };
        // The grid cache and the pool live as long as the study: built once, here.
        let (mc, cache, pool) = detached(py, move || {
            mc.validate()?;
            let cache = mc.grid_cache()?;
            Ok((mc, cache, thread_pool(threads)?))
        })?;
        Ok(PyMonteCarlo {
            mc,
            cache,
            pool,
            native,
            callback: linearise,
            calls: AtomicUsize::new(0),
            cancel: AtomicBool::new(false),
        })
    }

    /// Number of calls into the Python escape hatch so far (0 for the native linearisation).
    #[getter]
    fn python_calls(&self) -> usize {
        self.calls.load(Ordering::Relaxed)
    }

    /// Stops the study: the runs not yet started are skipped (those under way finish). Safe
    /// from any thread, e.g. from a user linearisation; stays set until [`Self::reset`].
    fn cancel(&self) {
        self.cancel.store(true, Ordering::Release);
    }

    #[getter]
    fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Acquire)
    }

    /// Clears the cancellation token (a new `MonteCarloStudy.run` starts with it clear).
    fn reset(&self) {
        self.cancel.store(false, Ordering::Release);
    }

    /// Runs `[start, stop)` (the runs a cancel left out are missing): per-run inputs and
    /// errors, and the instabilities. A signal that arrived during the runs (Ctrl-C: the
    /// main thread cannot handle it while the GIL is released) is handled here, after they
    /// finish, and its exception returned under `"interrupt"` with the finished runs, so
    /// that the caller keeps them before raising it.
    fn run<'py>(&self, py: Python<'py>, start: usize, stop: usize) -> PyResult<Bound<'py, PyDict>> {
        if start > stop {
            return Err(BindError::from(Error::input("stop", "must be >= start")).into());
        }
        let res: Vec<RunResult> = detached(py, || {
            let cache = self.cache.as_ref();
            let cancel = &self.cancel;
            Ok(match (&self.native, &self.callback) {
                (Some(n), _) => self.mc.run_cancellable(
                    &|i: &SampledInputs| n.linearise(i),
                    start..stop,
                    &self.pool,
                    cache,
                    cancel,
                ),
                (None, Some(f)) => self.mc.run_cancellable(
                    &|i: &SampledInputs| {
                        self.calls.fetch_add(1, Ordering::Relaxed);
                        py_linearise(f, i)
                    },
                    start..stop,
                    &self.pool,
                    cache,
                    cancel,
                ),
                (None, None) => unreachable!("one linearisation is always set"),
            })
        })?;
        let d = results_dict(py, &res, self.mc.others.len())?;
        if let Err(e) = py.check_signals() {
            self.cancel();
            d.set_item("interrupt", e.into_value(py))?;
        }
        Ok(d)
    }
}

fn results_dict<'py>(
    py: Python<'py>,
    res: &[RunResult],
    n_others: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let inp: Vec<&SampledInputs> = res.iter().map(|r| &r.inputs).collect();
    d.set_item(
        "run",
        PyArray1::from_iter(py, inp.iter().map(|i| i.run as i64)),
    )?;
    d.set_item(
        "speed",
        PyArray1::from_iter(py, inp.iter().map(|i| i.speed)),
    )?;
    d.set_item(
        "lambda",
        PyArray1::from_iter(py, inp.iter().map(|i| i.lambda)),
    )?;
    set_contact_inputs(py, &d, &inp, "")?;
    for k in 0..n_others {
        let inp: Vec<&SampledInputs> = res.iter().map(|r| &r.others[k]).collect();
        set_contact_inputs(py, &d, &inp, &format!("_{}", k + 1))?;
    }
    // The wheel's sampled values (only when sampled): one list per run, one entry per mode.
    if res.iter().any(|r| r.wheel.is_some()) {
        let list = |f: fn(&WheelSample) -> &Vec<f64>| {
            res.iter()
                .map(|r| r.wheel.as_ref().map(|w| f(w).clone()))
                .collect::<Vec<_>>()
        };
        d.set_item("mode_frequency_factor", list(|w| &w.frequency_factor))?;
        d.set_item("mode_damping", list(|w| &w.damping))?;
    }
    d.set_item(
        "error",
        res.iter()
            .map(|r| r.outcome.as_ref().err().map(|e| e.to_string()))
            .collect::<Vec<_>>(),
    )?;
    d.set_item(
        "n_unstable",
        PyArray1::from_iter(
            py,
            res.iter().map(|r| {
                r.outcome
                    .as_ref()
                    .map_or(-1, |o| o.instabilities.len() as i64)
            }),
        ),
    )?;
    let (run, found): (Vec<i64>, Vec<&Instability>) = res
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok().map(|o| (r.inputs.run as i64, o)))
        .flat_map(|(run, o)| o.instabilities.iter().map(move |i| (run, i)))
        .unzip();
    let inst = PyDict::new(py);
    inst.set_item("run", PyArray1::from_vec(py, run))?;
    set_instabilities(py, &inst, &found)?;
    d.set_item("instabilities", inst)?;
    Ok(d)
}

/// The per-contact input columns of the runs table, names suffixed by `suffix`.
fn set_contact_inputs(
    py: Python<'_>,
    d: &Bound<'_, PyDict>,
    inp: &[&SampledInputs],
    suffix: &str,
) -> PyResult<()> {
    let col = |f: fn(&SampledInputs) -> f64| PyArray1::from_iter(py, inp.iter().map(|i| f(i)));
    d.set_item(format!("normal_load{suffix}"), col(|i| i.normal_load))?;
    d.set_item(format!("kappa{suffix}"), col(|i| i.kappa))?;
    d.set_item(format!("contact_angle{suffix}"), col(|i| i.contact_angle))?;
    d.set_item(format!("xi{suffix}"), col(|i| i.creepage[0]))?;
    d.set_item(format!("eta{suffix}"), col(|i| i.creepage[1]))?;
    d.set_item(format!("phi{suffix}"), col(|i| i.creepage[2]))?;
    d.set_item(
        format!("lateral_position{suffix}"),
        col(|i| i.lateral_position),
    )?;
    d.set_item(format!("mu{suffix}"), col(|i| i.mu))?;
    Ok(())
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMonteCarlo>()?;
    Ok(())
}
