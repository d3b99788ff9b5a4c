//! Bindings of the curving link: the vehicle and track handles (`_Vehicle`, `_Track`, each
//! validated once in Rust when built) and the steady curving solve, whose results come back
//! as a dict of numpy arrays that `squeal.curving` turns into polars DataFrames.

use crate::error::{BindError, BindResult, detached, guarded};
use curving::cone::TwoConeParams;
use curving::{
    ContactModel, CreepModel, Direction, GeometryModel, SolveOptions, Track, Vehicle, builtin,
};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use std::sync::Arc;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(curving_builtin_names, m)?)?;
    m.add_function(wrap_pyfunction!(curving_solve, m)?)?;
    m.add_class::<PyVehicle>()?;
    m.add_class::<PyTrack>()?;
    m.add_class::<PyCurvingState>()?;
    // The track defaults, written once (curving::Track::new): the Python API reads them.
    let t = Track::new(1.0, Direction::Left, 0.0).map_err(BindError::from)?;
    let d = PyDict::new(m.py());
    d.set_item("direction", "left")?;
    d.set_item("gauge", t.gauge)?;
    d.set_item("rail_distance", t.rail_distance)?;
    d.set_item("rail", &t.rail)?;
    d.set_item("inclination", t.inclination)?;
    d.set_item("friction", t.friction[0])?;
    m.add("TRACK_DEFAULTS", d)?;
    Ok(())
}

/// A vehicle (bodies, wheelsets, suspension), parsed and checked once.
#[pyclass(name = "_Vehicle", module = "squeal._squeal", frozen)]
pub struct PyVehicle {
    inner: Arc<Vehicle>,
    /// Its TOML text (for a vehicle built from a dict: the toml crate's rendering of it).
    text: String,
}

/// A Python value (nested dicts, lists, numbers, strings) as a TOML value; `at` names the key.
fn to_toml(v: &Bound<'_, PyAny>, at: &str) -> BindResult<toml::Value> {
    let bad = |why: &str| BindError::from(contact::Error::input(at, why));
    Ok(if v.is_instance_of::<PyBool>() {
        toml::Value::Boolean(v.extract().map_err(|_| bad("not a boolean"))?)
    } else if v.is_instance_of::<PyInt>() {
        toml::Value::Integer(v.extract().map_err(|_| bad("integer out of range"))?)
    } else if v.is_instance_of::<PyFloat>() {
        toml::Value::Float(v.extract().map_err(|_| bad("not a number"))?)
    } else if v.is_instance_of::<PyString>() {
        toml::Value::String(v.extract().map_err(|_| bad("not a string"))?)
    } else if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::map::Map::new();
        for (k, x) in d.iter() {
            let k: String = k.extract().map_err(|_| bad("keys must be strings"))?;
            let path = if at.is_empty() {
                k.clone()
            } else {
                format!("{at}.{k}")
            };
            t.insert(k, to_toml(&x, &path)?);
        }
        toml::Value::Table(t)
    } else if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let mut a = Vec::new();
        for (i, x) in v.try_iter().map_err(|_| bad("not a sequence"))?.enumerate() {
            let x = x.map_err(|_| bad("not a sequence"))?;
            a.push(to_toml(&x, &format!("{at}[{i}]"))?);
        }
        toml::Value::Array(a)
    } else if let Ok(x) = v.extract::<f64>() {
        toml::Value::Float(x) // numpy scalars and other numbers
    } else {
        let ty = v
            .get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_default();
        return Err(bad(&format!("unsupported value of type {ty}")));
    })
}

fn vehicle(v: Vehicle, text: String) -> PyVehicle {
    PyVehicle {
        inner: Arc::new(v),
        text,
    }
}

#[pymethods]
impl PyVehicle {
    /// A built-in vehicle by name.
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<PyVehicle> {
        let text = guarded(|| Ok(builtin::text(name)?))?;
        let v = guarded(|| Ok(Vehicle::from_toml_str(text, &format!("builtin:{name}"))?))?;
        Ok(vehicle(v, text.to_string()))
    }

    /// A vehicle from TOML text; `file` names the source in errors.
    #[staticmethod]
    fn from_toml(text: &str, file: &str) -> PyResult<PyVehicle> {
        let v = guarded(|| Ok(Vehicle::from_toml_str(text, file)?))?;
        Ok(vehicle(v, text.to_string()))
    }

    /// A vehicle from a TOML file.
    #[staticmethod]
    fn read(path: std::path::PathBuf) -> PyResult<PyVehicle> {
        let text = std::fs::read_to_string(&path)
            .map_err(|e| BindError::from(contact::Error::io(&path, "read", e)))?;
        Self::from_toml(&text, &path.display().to_string())
    }

    /// A vehicle from nested dicts and lists with the TOML file's structure.
    #[staticmethod]
    fn from_dict(d: &Bound<'_, PyDict>) -> PyResult<PyVehicle> {
        let value = to_toml(d.as_any(), "")?;
        let text = toml::to_string(&value).unwrap_or_default();
        let v = guarded(|| Ok(Vehicle::from_value(value, "<dict>")?))?;
        Ok(vehicle(v, text))
    }

    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }
    #[getter]
    fn description(&self) -> &str {
        &self.inner.description
    }
    #[getter]
    fn bodies(&self) -> Vec<String> {
        let v = &self.inner;
        v.bodies[..v.first_wheelset]
            .iter()
            .map(|b| b.name.clone())
            .collect()
    }
    #[getter]
    fn wheelsets(&self) -> Vec<String> {
        let v = &self.inner;
        v.bodies[v.first_wheelset..]
            .iter()
            .map(|b| b.name.clone())
            .collect()
    }
    /// Total mass (kg).
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass()
    }
    #[getter]
    fn toml(&self) -> &str {
        &self.text
    }
}

/// A constant curve and its rails, checked once (`curving::Track::validate`).
#[pyclass(name = "_Track", module = "squeal._squeal", frozen)]
pub struct PyTrack {
    inner: Track,
}

#[pymethods]
impl PyTrack {
    #[new]
    #[pyo3(signature = (radius, cant, *, direction, gauge, rail_distance, rail, inclination, friction,
        gauge_face_friction))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        radius: f64,
        cant: f64,
        direction: &str,
        gauge: f64,
        rail_distance: f64,
        rail: String,
        inclination: f64,
        friction: (f64, f64),
        gauge_face_friction: Option<f64>,
    ) -> PyResult<PyTrack> {
        Ok(guarded(|| {
            // `Track::new` checks with the defaults, then every field again as given.
            let mut t = Track::new(1.0, Direction::parse(direction)?, 0.0)?;
            t.radius = radius;
            t.cant = cant;
            t.gauge = gauge;
            t.rail_distance = rail_distance;
            t.rail = rail;
            t.inclination = inclination;
            t.friction = [friction.0, friction.1];
            t.gauge_face_friction = gauge_face_friction;
            t.validate()?;
            Ok(PyTrack { inner: t })
        })?)
    }

    /// Speed (m/s) at which gravity and centrifugal force have no resultant in the plane of
    /// the rails, `V² = g R tan α`.
    #[getter]
    fn balance_speed(&self) -> f64 {
        self.inner.balance_speed()
    }

    /// Cant angle (rad, unsigned).
    #[getter]
    fn cant_angle(&self) -> f64 {
        self.inner.cant_angle().abs()
    }

    /// Non-compensated lateral acceleration at `speed` (m/s²), positive outwards.
    fn cant_deficiency_acceleration(&self, speed: f64) -> f64 {
        self.inner.cant_deficiency_acceleration(speed)
    }
}

/// A solution's state, to warm-start a neighbouring solve (`curving::solve_from`).
#[pyclass(name = "_CurvingState", module = "squeal._squeal", frozen)]
pub struct PyCurvingState {
    inner: Arc<curving::Solution>,
}

/// Names of the built-in vehicles.
#[pyfunction]
fn curving_builtin_names() -> Vec<&'static str> {
    builtin::names()
}

fn arr<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

fn iarr<'py>(py: Python<'py>, v: Vec<i64>) -> Bound<'py, PyArray1<i64>> {
    PyArray1::from_vec(py, v)
}

/// Solve; every argument is SI and already type-checked by `squeal.curving`.
#[pyfunction]
#[pyo3(signature = (vehicle, track, speed, creep_model, two_cone, conicity, flange_angle, flange_clearance,
    tolerance, max_iterations, level, previous=None, contact="strips"))]
#[allow(clippy::too_many_arguments)]
fn curving_solve<'py>(
    py: Python<'py>,
    vehicle: PyRef<'_, PyVehicle>,
    track: PyRef<'_, PyTrack>,
    speed: f64,
    creep_model: &str,
    two_cone: bool,
    conicity: f64,
    flange_angle: f64,
    flange_clearance: f64,
    tolerance: f64,
    max_iterations: usize,
    level: bool,
    previous: Option<PyRef<'_, PyCurvingState>>,
    contact: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let creep_model = creep_model.to_string();
    let contact = contact.to_string();
    let previous = previous.map(|p| p.inner.clone());
    let (vehicle, track) = (vehicle.inner.clone(), track.inner.clone());
    let (vehicle, s) = detached(py, move || {
        let mut o = SolveOptions {
            creep: CreepModel::parse(&creep_model)?,
            contact: ContactModel::parse(&contact)?,
            geometry: if two_cone {
                GeometryModel::TwoCone(TwoConeParams {
                    conicity,
                    flange_angle,
                    flange_clearance,
                    ..TwoConeParams::default()
                })
            } else {
                GeometryModel::Profiles
            },
            ..SolveOptions::default()
        };
        contact::error::positive("tolerance", tolerance)?;
        o.newton.tolerance = tolerance;
        o.newton.max_iterations = max_iterations;
        o.level = level;
        let s = match &previous {
            Some(p) => curving::solve_from(&vehicle, &track, speed, &o, p)?,
            None => curving::solve(&vehicle, &track, speed, &o)?,
        };
        Ok::<_, BindError>((vehicle, Arc::new(s)))
    })?;
    let d = PyDict::new(py);
    let ws = PyDict::new(py);
    let w = &s.wheelsets;
    ws.set_item("axle", iarr(py, w.iter().map(|x| x.axle as i64).collect()))?;
    ws.set_item("name", w.iter().map(|x| x.name.clone()).collect::<Vec<_>>())?;
    ws.set_item("lateral", arr(py, w.iter().map(|x| x.lateral).collect()))?;
    ws.set_item("vertical", arr(py, w.iter().map(|x| x.vertical).collect()))?;
    ws.set_item("roll", arr(py, w.iter().map(|x| x.roll).collect()))?;
    ws.set_item("yaw", arr(py, w.iter().map(|x| x.yaw).collect()))?;
    ws.set_item(
        "angle_of_attack",
        arr(py, w.iter().map(|x| x.angle_of_attack).collect()),
    )?;
    ws.set_item("spin", arr(py, w.iter().map(|x| x.spin).collect()))?;
    d.set_item("wheelsets", ws)?;
    let c = PyDict::new(py);
    let p = &s.patches;
    let col = |f: &dyn Fn(&curving::solve::PatchResult) -> f64| arr(py, p.iter().map(f).collect());
    c.set_item("axle", iarr(py, p.iter().map(|x| x.axle as i64).collect()))?;
    c.set_item("side", iarr(py, p.iter().map(|x| x.side as i64).collect()))?;
    c.set_item("inner", p.iter().map(|x| x.inner).collect::<Vec<_>>())?;
    c.set_item(
        "contact",
        iarr(py, p.iter().map(|x| x.contact as i64).collect()),
    )?;
    c.set_item("normal_force", col(&|x| x.patch.normal_force))?;
    c.set_item("angle_of_attack", col(&|x| x.angle_of_attack))?;
    c.set_item("contact_angle", col(&|x| x.patch.point.contact_angle))?;
    c.set_item("flank_angle", col(&|x| x.patch.flank_angle))?;
    c.set_item("rolling_radius", col(&|x| x.patch.point.rolling_radius))?;
    c.set_item("wheel_y", col(&|x| x.patch.point.wheel_y))?;
    c.set_item("rail_y", col(&|x| x.patch.point.rail_y))?;
    c.set_item("y", col(&|x| x.patch.point.position[1]))?;
    c.set_item("z", col(&|x| x.patch.point.position[2]))?;
    c.set_item("penetration", col(&|x| -x.patch.point.gap))?;
    c.set_item("a", col(&|x| x.patch.a))?;
    c.set_item("b", col(&|x| x.patch.b))?;
    c.set_item("friction", col(&|x| x.patch.friction))?;
    c.set_item("xi", col(&|x| x.patch.xi))?;
    c.set_item("eta", col(&|x| x.patch.eta))?;
    c.set_item("phi", col(&|x| x.patch.phi))?;
    c.set_item("fx", col(&|x| x.patch.fx))?;
    c.set_item("fy", col(&|x| x.patch.fy))?;
    c.set_item("mz", col(&|x| x.patch.mz))?;
    c.set_item("t_gamma", col(&|x| x.t_gamma))?;
    d.set_item("contacts", c)?;
    let wh = PyDict::new(py);
    let q = &s.wheels;
    wh.set_item("axle", iarr(py, q.iter().map(|x| x.axle as i64).collect()))?;
    wh.set_item("side", iarr(py, q.iter().map(|x| x.side as i64).collect()))?;
    wh.set_item("inner", q.iter().map(|x| x.inner).collect::<Vec<_>>())?;
    wh.set_item("y_force", arr(py, q.iter().map(|x| x.y_force).collect()))?;
    wh.set_item("q_force", arr(py, q.iter().map(|x| x.q_force).collect()))?;
    wh.set_item("y_over_q", arr(py, q.iter().map(|x| x.y_over_q).collect()))?;
    wh.set_item(
        "nadal_limit",
        arr(py, q.iter().map(|x| x.nadal_limit).collect()),
    )?;
    d.set_item("wheels", wh)?;
    let bd = PyDict::new(py);
    let b = &s.bodies;
    bd.set_item("name", b.iter().map(|x| x.name.clone()).collect::<Vec<_>>())?;
    bd.set_item("wheelset", b.iter().map(|x| x.wheelset).collect::<Vec<_>>())?;
    for (k, key) in ["x", "y", "z", "roll", "pitch", "yaw"].iter().enumerate() {
        bd.set_item(*key, arr(py, b.iter().map(|x| x.displacement[k]).collect()))?;
    }
    d.set_item("bodies", bd)?;
    let el = PyDict::new(py);
    let e = &s.elements;
    el.set_item("name", e.iter().map(|x| x.name.clone()).collect::<Vec<_>>())?;
    el.set_item(
        "body_a",
        e.iter().map(|x| x.between[0].clone()).collect::<Vec<_>>(),
    )?;
    el.set_item(
        "body_b",
        e.iter().map(|x| x.between[1].clone()).collect::<Vec<_>>(),
    )?;
    for (k, key) in ["dx", "dy", "dz"].iter().enumerate() {
        el.set_item(*key, arr(py, e.iter().map(|x| x.deflection[k]).collect()))?;
    }
    for (k, key) in ["fx", "fy", "fz"].iter().enumerate() {
        el.set_item(*key, arr(py, e.iter().map(|x| x.force[k]).collect()))?;
    }
    d.set_item("elements", el)?;
    d.set_item("iterations", s.iterations)?;
    d.set_item("continuation_steps", s.continuation_steps)?;
    d.set_item("residual", s.residual)?;
    d.set_item("unknowns", s.unknowns)?;
    d.set_item("lateral_contact_force", s.lateral_contact_force)?;
    d.set_item("lateral_inertial_force", s.lateral_inertial_force)?;
    d.set_item("mass", vehicle.mass())?;
    d.set_item("state", PyCurvingState { inner: s })?;
    Ok(d)
}
