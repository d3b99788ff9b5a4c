//! Binding of the time-domain link (`transient`): one simulation per call, arrays out; the
//! tables and the summary object are built in `squeal.transient`.

use crate::error::{BindResult, detached};
use crate::interrupt::Inline;
use crate::mechanics::{PyCreepModel, PyFrictionLaw};
use crate::modes::PyWheelModes;
use crate::rail::PyRail;
use contact::mechanics::{Memory, NonsteadyOptions, Patch};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use stability::coupling::Directions;
use transient::{NonlinearContact, Options, Output, System, simulate_monitored};

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_transient_simulate, m)?)?;
    Ok(())
}

/// Contact state: `(normal_force, speed, a, b, xi, eta, phi, contact_angle)`.
type State = (f64, f64, f64, f64, f64, f64, f64, f64);

/// Integration settings: `(duration, output_rate, max_step, tolerance, fixed_step,
/// initial_velocity, seed, envelope_interval, max_velocity_ratio)`.
type Settings = (f64, f64, Option<f64>, f64, bool, f64, u64, f64, f64);

#[allow(clippy::too_many_arguments)]
fn run(
    wheel: stability::wheel::WheelModes,
    rail: &stability::rail::Rail,
    states: &[State],
    model: &contact::mechanics::CreepModel,
    friction: contact::mechanics::FrictionLaw,
    directions: &[String],
    material: (f64, f64),
    s: Settings,
    initial: Option<Vec<f64>>,
    dynamics: Option<(f64, f64)>,
    monitor: &mut dyn FnMut(f64) -> bool,
) -> BindResult<(Output, Option<[f64; 2]>)> {
    let dirs = Directions::from_names(directions)?;
    // the squeal model's non-steady contact (the Monte Carlo's grid: 8 strips, 6 cells per
    // wavelength at 12 kHz), marched in time
    let nonsteady = |c: NonlinearContact| -> contact::Result<NonlinearContact> {
        match dynamics {
            None => Ok(c),
            Some((distance, velocity)) => {
                let memory = Memory { distance, velocity };
                memory.validate()?;
                let options = NonsteadyOptions {
                    ny: 8,
                    cells_per_wavelength: 6.0,
                    ..Default::default()
                };
                c.with_nonsteady(Some(memory), options)
            }
        }
    };
    let contacts = states
        .iter()
        .map(|&(n, v, a, b, xi, eta, phi, angle)| {
            let patch = Patch::new(n, a, b, material.0, material.1)?;
            nonsteady(NonlinearContact::new(
                model.clone(),
                patch,
                v,
                [xi, eta, phi],
                friction,
                angle,
                dirs,
            )?)
        })
        .collect::<contact::Result<Vec<_>>>()?;
    // the rail fit is monitored too (Ctrl-C); its progress is not simulated time: no milestone
    let sys = System::new_monitored(&wheel, rail, contacts, &mut |_| monitor(0.0))?;
    let mut o = Options::new(s.0, s.1);
    o.max_step = s.2;
    o.tolerance = s.3;
    o.fixed_step = s.4;
    o.initial_velocity = s.5;
    o.seed = s.6;
    o.envelope_interval = s.7;
    o.max_velocity_ratio = s.8;
    o.initial_modal_velocity = initial;
    Ok((simulate_monitored(&sys, &o, monitor)?, sys.rail_fit_error))
}

/// Run one simulation; a dict of flat arrays (history, envelopes, per-coordinate summary,
/// summary numbers, integrator statistics). Ctrl-C stops it within [`crate::interrupt::POLL`]
/// of work; `progress(t)` is called at every 1 % of the simulated time (a bar, or a test's
/// hook: what it raises stops the run and is raised here).
#[allow(clippy::too_many_arguments)]
#[pyfunction]
#[pyo3(signature = (wheel, rotation, states, model, friction, rail, directions, shear_modulus, poisson, settings, initial_modal_velocity, progress=None, dynamics=None))]
fn _transient_simulate<'py>(
    py: Python<'py>,
    wheel: PyRef<'_, PyWheelModes>,
    rotation: f64,
    states: Vec<State>,
    model: PyRef<'_, PyCreepModel>,
    friction: PyRef<'_, PyFrictionLaw>,
    rail: PyRef<'_, PyRail>,
    directions: Vec<String>,
    shear_modulus: f64,
    poisson: f64,
    settings: Settings,
    initial_modal_velocity: Option<Vec<f64>>,
    progress: Option<Py<PyAny>>,
    dynamics: Option<(f64, f64)>,
) -> PyResult<Bound<'py, PyDict>> {
    let (w, rail) = (wheel.turning(rotation)?, rail.inner.clone());
    let (model, friction) = (model.inner.clone(), friction.inner);
    let mut failure = None;
    let out = detached(py, || {
        let mut mon = Inline::new(progress.as_ref(), settings.0, 100);
        let r = run(
            w,
            &rail,
            &states,
            &model,
            friction,
            &directions,
            (shear_modulus, poisson),
            settings,
            initial_modal_velocity,
            dynamics,
            &mut |t| mon.check(t),
        );
        failure = mon.failure.take();
        let (out, fit) = r?;
        let modes = out.modes();
        let summary = out.summary();
        Ok((out, modes, summary, fit))
    });
    if let Some(e) = failure {
        return Err(e);
    }
    let out = out?;
    let (out, modes, s, fit) = out;
    let d = PyDict::new(py);
    let arr = |v: &[f64]| PyArray1::from_slice(py, v);
    d.set_item("n_contacts", out.n_contacts)?;
    d.set_item("time", arr(&out.time))?;
    d.set_item("velocity", arr(&out.velocity))?;
    d.set_item("force", arr(&out.force))?;
    d.set_item("envelope_time", arr(&out.envelope_time))?;
    let nk = out.n_coordinates();
    let amp: Vec<f64> = (0..nk).flat_map(|k| out.amplitude(k)).collect();
    d.set_item("amplitude", arr(&amp))?;
    d.set_item("n_coordinates", nk)?;
    let col = |f: fn(&transient::result::ModeSummary) -> f64| {
        PyArray1::from_iter(py, modes.iter().map(f))
    };
    d.set_item(
        "mode",
        PyArray1::from_iter(py, modes.iter().map(|m| m.mode as i64)),
    )?;
    d.set_item(
        "structure",
        modes
            .iter()
            .map(|m| if m.wheel { "wheel" } else { "rail" })
            .collect::<Vec<_>>(),
    )?;
    d.set_item("frequency", col(|m| m.frequency))?;
    d.set_item("onset_frequency", col(|m| m.onset_frequency))?;
    d.set_item("final_frequency", col(|m| m.final_frequency))?;
    d.set_item("initial_amplitude", col(|m| m.initial_amplitude))?;
    d.set_item("peak_amplitude", col(|m| m.peak_amplitude))?;
    d.set_item("final_amplitude", col(|m| m.final_amplitude))?;
    d.set_item("growth_rate", col(|m| m.growth_rate))?;
    d.set_item("winner", s.winner)?;
    d.set_item("dominant_frequency", s.dominant_frequency)?;
    d.set_item("onset_frequency_winner", s.onset_frequency)?;
    d.set_item("growth_rate_winner", s.growth_rate)?;
    d.set_item("limit_cycle_amplitude", s.limit_cycle_amplitude)?;
    d.set_item("limit_cycle_reached", s.limit_cycle_reached)?;
    d.set_item("steps", out.steps)?;
    d.set_item("rejected", out.rejected)?;
    d.set_item("evaluations", out.evaluations)?;
    d.set_item("max_step", out.max_step)?;
    d.set_item("min_step", out.min_step)?;
    d.set_item("rail_fit_error", fit.map(|e| (e[0], e[1])))?;
    Ok(d)
}
