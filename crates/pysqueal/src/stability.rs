//! Bindings of the stability link: flat numpy arrays in and out, shapes checked in
//! `python/squeal/stability.py` and again by the core constructors.

use crate::error::{BindError, BindResult, detached};
use contact::Error;
use contact::mechanics::LinearContact;
use num_complex::Complex64 as C64;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use stability::beam::{BeamSupport, BeamTheory};
use stability::coupling::{Contact, Directions, Model};
use stability::montecarlo::{
    ContactNominal, MonteCarlo, Nominal, Ranges, RunResult, SampledInputs, WheelSource,
};
use stability::nyquist::{Instability, NyquistOptions, Scratch, nyquist};
use stability::poles::closed_loop_poles;
use stability::rail::{FrfTable, M4, Rail, uic60_concrete};
use stability::rotation::Pair;
use stability::wheel::WheelModes;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_stability_rail_defaults, m)?)?;
    m.add_function(wrap_pyfunction!(_stability_rail_mobility, m)?)?;
    m.add_function(wrap_pyfunction!(_stability_wheel_mobility, m)?)?;
    m.add_function(wrap_pyfunction!(_stability_nyquist, m)?)?;
    m.add_function(wrap_pyfunction!(_stability_poles, m)?)?;
    m.add_function(wrap_pyfunction!(_stability_monte_carlo, m)?)?;
    m.add_function(wrap_pyfunction!(_stability_modes_from_table, m)?)?;
    Ok(())
}

/// Rail spec from Python: `(kind, vertical[11], lateral[11], table_frequency,
/// table_values.real, table_values.imag)` (tables flat `(n, 4, 4)`).
type RailSpec = (String, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);
/// Contact spec: `(N, V, k_N, jacobian[9] row-major, steady_force[3], contact_angle)`.
type ContactSpec = (f64, f64, f64, Vec<f64>, Vec<f64>, f64);

const SUPPORT_FIELDS: usize = 11;

fn support(v: &[f64], what: &str) -> BindResult<BeamSupport> {
    if v.len() != SUPPORT_FIELDS {
        return Err(Error::input(what, format!("expected {SUPPORT_FIELDS} parameters")).into());
    }
    Ok(BeamSupport {
        young: v[0],
        shear: v[1],
        inertia: v[2],
        area: v[3],
        shear_coefficient: v[4],
        density: v[5],
        pad_stiffness: v[6],
        pad_loss: v[7],
        sleeper_mass: v[8],
        ballast_stiffness: v[9],
        ballast_loss: v[10],
    })
}

fn fields(b: &BeamSupport) -> Vec<f64> {
    vec![
        b.young,
        b.shear,
        b.inertia,
        b.area,
        b.shear_coefficient,
        b.density,
        b.pad_stiffness,
        b.pad_loss,
        b.sleeper_mass,
        b.ballast_stiffness,
        b.ballast_loss,
    ]
}

fn rail(spec: &RailSpec) -> BindResult<Rail> {
    let (kind, vertical, lateral, tf, re, im) = spec;
    Ok(match kind.as_str() {
        "rigid" => Rail::Rigid,
        "euler_bernoulli" | "timoshenko" => {
            let r = Rail::Beam {
                theory: if kind == "timoshenko" {
                    BeamTheory::Timoshenko
                } else {
                    BeamTheory::EulerBernoulli
                },
                vertical: support(vertical, "vertical")?,
                lateral: support(lateral, "lateral")?,
            };
            r.validate(1.0, 2.0)?;
            r
        }
        "table" => {
            if re.len() != 16 * tf.len() || im.len() != re.len() {
                return Err(Error::input("values", "shape must be (n_frequencies, 4, 4)").into());
            }
            let values: Vec<M4> = (0..tf.len())
                .map(|k| {
                    std::array::from_fn(|i| {
                        std::array::from_fn(|j| {
                            let o = 16 * k + 4 * i + j;
                            C64::new(re[o], im[o])
                        })
                    })
                })
                .collect();
            Rail::Table(FrfTable::new(tf.clone(), values)?)
        }
        // Modal rail: frequencies, damping and flat (n, 4) track-frame shapes in the vertical,
        // lateral and re slots of the spec.
        "modal" => Rail::Modal(WheelModes::new(
            vertical.clone(),
            lateral.clone(),
            1,
            re.clone(),
        )?),
        other => return Err(Error::input("rail", format!("unknown rail kind {other:?}")).into()),
    })
}

fn linear(c: &ContactSpec) -> BindResult<Contact> {
    let (n, v, kn, j, f0, angle) = c;
    if j.len() != 9 || f0.len() != 3 {
        return Err(Error::input("contact", "jacobian must be 3x3 and steady_force 3").into());
    }
    let jac = std::array::from_fn(|a| std::array::from_fn(|b| j[3 * a + b]));
    let f = [f0[0], f0[1], f0[2]];
    Ok(Contact {
        linear: LinearContact::new(*n, *v, *kn, jac, f)?,
        angle: *angle,
    })
}

/// Wheel mobility in the contact frame, flat `(n, m, m)` complex with `m = 4·n_contacts`
/// (modal superposition; rotating pairs as travelling waves).
#[pyfunction]
fn _stability_wheel_mobility<'py>(
    py: Python<'py>,
    frequency: Vec<f64>,
    damping: Vec<f64>,
    n_contacts: usize,
    shapes: Vec<f64>,
    rot: RotationSpec,
    at: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<C64>>> {
    let f = at.as_slice()?.to_vec();
    let out = detached(py, move || {
        let w = wheel(&frequency, &damping, n_contacts, &shapes, &rot)?;
        let m = n_contacts * 4;
        let mut out = vec![C64::new(0.0, 0.0); f.len() * m * m];
        for (k, &x) in f.iter().enumerate() {
            if !(x.is_finite() && x > 0.0) {
                return Err(
                    Error::input("frequency", format!("must be finite and > 0, got {x}")).into(),
                );
            }
            w.mobility_into(x, &mut out[k * m * m..(k + 1) * m * m]);
        }
        Ok(out)
    })?;
    Ok(PyArray1::from_vec(py, out))
}

/// Frequencies, damping, shapes, nodal diameters, mode types, pairs and rolling radius.
type FromTable = (
    Vec<f64>,
    Vec<f64>,
    Vec<f64>,
    Vec<i64>,
    Vec<String>,
    Vec<(usize, usize, u32)>,
    Option<f64>,
);

/// Degenerate pairs `(cos, sin, n)`, angular speed (rad/s) and rolling radius of a wheel.
type RotationSpec = (Vec<(usize, usize, u32)>, f64, Option<f64>);

fn wheel(
    freq: &[f64],
    damping: &[f64],
    n_contacts: usize,
    shapes: &[f64],
    rot: &RotationSpec,
) -> BindResult<WheelModes> {
    let pairs = rot
        .0
        .iter()
        .map(|&(cos, sin, n)| Pair { cos, sin, n })
        .collect();
    let mut w = WheelModes::new(freq.to_vec(), damping.to_vec(), n_contacts, shapes.to_vec())?
        .with_pairs(pairs)?
        .with_rotation(rot.1)?;
    if let Some(r) = rot.2 {
        w = w.with_rolling_radius(r)?;
    }
    Ok(w)
}

fn options(f_min: f64, f_max: f64, base_points: usize) -> NyquistOptions {
    let mut o = NyquistOptions {
        f_min,
        f_max,
        ..Default::default()
    };
    o.grid.base_points = base_points;
    o
}

/// UIC60-on-concrete parameters `(vertical[11], lateral[11])` in the field order of the
/// Python rail classes.
#[pyfunction]
fn _stability_rail_defaults() -> (Vec<f64>, Vec<f64>) {
    let (v, l) = uic60_concrete();
    (fields(&v), fields(&l))
}

/// Rail mobility in the contact frame, flat `(n, 4, 4)` complex.
#[pyfunction]
fn _stability_rail_mobility<'py>(
    py: Python<'py>,
    spec: RailSpec,
    frequency: PyReadonlyArray1<'py, f64>,
    contact_angle: f64,
) -> PyResult<Bound<'py, PyArray1<C64>>> {
    let f = frequency.as_slice()?.to_vec();
    let out = detached(py, move || {
        let r = rail(&spec)?;
        contact::error::finite("contact_angle", contact_angle)?;
        let mut out = Vec::with_capacity(16 * f.len());
        for &x in &f {
            if !(x.is_finite() && x > 0.0) {
                return Err(
                    Error::input("frequency", format!("must be finite and > 0, got {x}")).into(),
                );
            }
            r.validate(x, x)?;
            let m = r.contact_mobility(x, contact_angle, contact_angle);
            out.extend(m.iter().flatten());
        }
        Ok(out)
    })?;
    Ok(PyArray1::from_vec(py, out))
}

#[allow(clippy::too_many_arguments)]
fn model(
    freq: &[f64],
    damping: &[f64],
    n_contacts: usize,
    shapes: &[f64],
    contacts: &[ContactSpec],
    rail_spec: &RailSpec,
    directions: &[String],
    rot: &RotationSpec,
) -> BindResult<Model> {
    let w = wheel(freq, damping, n_contacts, shapes, rot)?;
    let cs = contacts
        .iter()
        .map(linear)
        .collect::<BindResult<Vec<_>>>()?;
    Ok(Model::new(w, rail(rail_spec)?, cs)?.with_directions(Directions::from_names(directions)?))
}

/// The columns of an instability table (shared by the sweep and the Monte Carlo).
fn set_instabilities(py: Python<'_>, d: &Bound<'_, PyDict>, inst: &[&Instability]) -> PyResult<()> {
    let col = |f: fn(&Instability) -> f64| PyArray1::from_iter(py, inst.iter().map(|i| f(i)));
    let idx =
        |f: fn(&Instability) -> usize| PyArray1::from_iter(py, inst.iter().map(|i| f(i) as i64));
    d.set_item("frequency", col(|i| i.frequency))?;
    d.set_item("margin", col(|i| i.margin))?;
    d.set_item("branch", idx(|i| i.branch))?;
    d.set_item("mode", idx(|i| i.mode))?;
    d.set_item("mode_frequency", col(|i| i.mode_frequency))?;
    d.set_item("effective_damping", col(|i| i.effective_damping))?;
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
    frequency: Vec<f64>,
    damping: Vec<f64>,
    n_contacts: usize,
    shapes: Vec<f64>,
    contacts: Vec<ContactSpec>,
    rail_spec: RailSpec,
    f_min: f64,
    f_max: f64,
    base_points: usize,
    directions: Vec<String>,
    rot: RotationSpec,
) -> PyResult<Bound<'py, PyDict>> {
    let r = detached(py, move || {
        let m = model(
            &frequency,
            &damping,
            n_contacts,
            &shapes,
            &contacts,
            &rail_spec,
            &directions,
            &rot,
        )?;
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
        "crossing_frequency",
        PyArray1::from_iter(py, c.iter().map(|x| x.frequency)),
    )?;
    d.set_item(
        "crossing_real",
        PyArray1::from_iter(py, c.iter().map(|x| x.real)),
    )?;
    d.set_item(
        "crossing_branch",
        PyArray1::from_iter(py, c.iter().map(|x| x.branch as i64)),
    )?;
    d.set_item(
        "crossing_downward",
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
    frequency: Vec<f64>,
    damping: Vec<f64>,
    n_contacts: usize,
    shapes: Vec<f64>,
    contacts: Vec<ContactSpec>,
    rail_spec: RailSpec,
    directions: Vec<String>,
    rot: RotationSpec,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
    let p = detached(py, move || {
        let m = model(
            &frequency,
            &damping,
            n_contacts,
            &shapes,
            &contacts,
            &rail_spec,
            &directions,
            &rot,
        )?;
        Ok(closed_loop_poles(&m)?)
    })?;
    Ok((
        PyArray1::from_iter(py, p.iter().map(|x| x.frequency)),
        PyArray1::from_iter(py, p.iter().map(|x| x.growth_rate)),
    ))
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
    Ok(d)
}

/// Calls the Python linearisation `f(inputs: dict) -> (N, V, k_N, J[9], f0[3])` with the GIL.
fn py_linearise(f: &Py<PyAny>, i: &SampledInputs) -> contact::Result<LinearContact> {
    Python::attach(|py| {
        let r = inputs_dict(py, i)
            .and_then(|d| f.call1(py, (d,)))
            .and_then(|out| out.extract::<(f64, f64, f64, Vec<f64>, Vec<f64>)>(py));
        match r {
            Ok((n, v, kn, j, f0)) if j.len() == 9 && f0.len() == 3 => LinearContact::new(
                n,
                v,
                kn,
                std::array::from_fn(|a| std::array::from_fn(|b| j[3 * a + b])),
                [f0[0], f0[1], f0[2]],
            ),
            Ok(_) => Err(Error::input(
                "linearise",
                "must return jacobian 3x3 and steady_force 3",
            )),
            Err(e) => Err(Error::input("linearise", format!("raised {}", e))),
        }
    })
}

fn parse_side(side: &str) -> BindResult<stability::tread::Side> {
    use stability::tread::Side;
    match side {
        "left" => Ok(Side::Left),
        "right" => Ok(Side::Right),
        o => Err(Error::input("side", format!("must be \"left\" or \"right\", got {o:?}")).into()),
    }
}

fn parse_damping(
    rule: &str,
    low: f64,
    per_mode: Vec<f64>,
) -> BindResult<stability::tread::Damping> {
    use stability::tread::Damping;
    match rule {
        "table" => Ok(Damping::Table),
        "paper" => Ok(Damping::Paper { low }),
        "per_mode" => Ok(Damping::PerMode(per_mode)),
        o => Err(Error::input("damping", format!("unknown rule {o:?}")).into()),
    }
}

/// Monte Carlo runs `[start, stop)`; returns per-run inputs and errors, and the instabilities.
#[allow(clippy::too_many_arguments)]
#[pyfunction]
fn _stability_monte_carlo<'py>(
    py: Python<'py>,
    frequency: Vec<f64>,
    damping: Vec<f64>,
    shapes: Vec<f64>,
    linearise: Py<PyAny>,
    nominal: Vec<f64>,
    ranges: Vec<f64>,
    rail_spec: RailSpec,
    f_min: f64,
    f_max: f64,
    base_points: usize,
    seed: u64,
    start: usize,
    stop: usize,
    threads: usize,
    table: Option<(std::path::PathBuf, String, String, f64)>,
    directions: Vec<String>,
    rot: RotationSpec,
    rotation: bool,
    others: Vec<[f64; 7]>,
) -> PyResult<Bound<'py, PyDict>> {
    let n_others = others.len();
    let others: Vec<ContactNominal> = others
        .iter()
        .map(|o| ContactNominal {
            normal_load: o[0],
            kappa: o[1],
            contact_angle: o[2],
            creepage: [o[3], o[4], o[5]],
            lateral_position: o[6],
        })
        .collect();
    if nominal.len() != 9 || ranges.len() != 8 {
        return Err(BindError::from(Error::input(
            "nominal",
            "internal: 9 nominal and 8 ranges values",
        ))
        .into());
    }
    let res: Vec<RunResult> = detached(py, move || {
        let mc = MonteCarlo {
            nominal: Nominal {
                normal_load: nominal[0],
                speed: nominal[1],
                kappa: nominal[2],
                lambda: nominal[3],
                contact_angle: nominal[4],
                creepage: [nominal[5], nominal[6], nominal[7]],
                lateral_position: nominal[8],
            },
            ranges: Ranges {
                normal_load: ranges[0],
                speed: ranges[1],
                kappa: ranges[2],
                contact_angle: ranges[3],
                creepage: [ranges[4], ranges[5], ranges[6]],
                lateral_position: ranges[7],
            },
            seed,
            // A modal table moves the contact point with each run's sampled lateral position
            // and contact angle; plain modes keep the contact point fixed.
            wheel: match table {
                Some((path, side, rule, low)) => WheelSource::Table {
                    table: squeal_core::modal_csv::read_csv(&path)?,
                    side: parse_side(&side)?,
                    damping: parse_damping(&rule, low, Vec::new())?,
                },
                None => {
                    WheelSource::Modes(wheel(&frequency, &damping, 1 + n_others, &shapes, &rot)?)
                }
            },
            rail: rail(&rail_spec)?,
            options: options(f_min, f_max, base_points),
            directions: Directions::from_names(&directions)?,
            rotation,
            others,
        };
        Ok(mc.run(
            &|i: &SampledInputs| py_linearise(&linearise, i),
            start..stop,
            threads,
        )?)
    })?;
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
    Ok(())
}

/// Wheel modes at contact points from a modal-table CSV file:
/// `(frequency, damping, shapes flat (n_modes, n_contacts, 4), nodal_diameters, mode_type)`.
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
#[pyfunction]
fn _stability_modes_from_table(
    py: Python<'_>,
    path: std::path::PathBuf,
    y: Vec<f64>,
    angle: Vec<f64>,
    side: String,
    damping: String,
    low_damping: f64,
    per_mode: Vec<f64>,
) -> PyResult<FromTable> {
    use stability::modal::ModeType;
    use stability::tread::ContactPoint;
    detached(py, move || {
        let table = squeal_core::modal_csv::read_csv(&path)?;
        if y.len() != angle.len() {
            return Err(Error::input("contact_angle", "one angle per contact position").into());
        }
        let points: Vec<ContactPoint> = y
            .iter()
            .zip(&angle)
            .map(|(&y, &angle)| ContactPoint { y, angle })
            .collect();
        let side = parse_side(&side)?;
        let damping = parse_damping(&damping, low_damping, per_mode)?;
        let w = WheelModes::from_table(&table, &points, side, &damping)?;
        let mut shapes = Vec::with_capacity(w.n_modes() * w.n_contacts() * 4);
        for r in 0..w.n_modes() {
            shapes.extend_from_slice(w.stacked_shape(r));
        }
        let nd = table
            .modes
            .iter()
            .map(|m| m.nodal_diameters as i64)
            .collect();
        let kind = table
            .modes
            .iter()
            .map(|m| {
                match m.kind {
                    ModeType::Axial => "axial",
                    ModeType::Radial => "radial",
                    ModeType::Circumferential => "circumferential",
                }
                .to_string()
            })
            .collect();
        let pairs = w.pairs().iter().map(|p| (p.cos, p.sin, p.n)).collect();
        Ok((
            w.frequency().to_vec(),
            w.damping().to_vec(),
            shapes,
            nd,
            kind,
            pairs,
            w.rolling_radius(),
        ))
    })
}
