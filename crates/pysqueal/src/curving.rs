//! Bindings of the curving link: vehicle parsing and the steady curving solve.
//!
//! Vehicles cross the boundary as TOML text (the Python `Vehicle` keeps it); results come
//! back as a dict of numpy arrays that `squeal.curving` turns into polars DataFrames.

use crate::error::{BindError, detached, guarded};
use curving::cone::TwoConeParams;
use curving::{CreepModel, Direction, GeometryModel, SolveOptions, Track, Vehicle, builtin};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(curving_builtin_names, m)?)?;
    m.add_function(wrap_pyfunction!(curving_builtin_text, m)?)?;
    m.add_function(wrap_pyfunction!(curving_parse_vehicle, m)?)?;
    m.add_function(wrap_pyfunction!(curving_solve, m)?)?;
    Ok(())
}

/// Names of the built-in vehicles.
#[pyfunction]
fn curving_builtin_names() -> Vec<&'static str> {
    builtin::names()
}

/// TOML text of a built-in vehicle.
#[pyfunction]
fn curving_builtin_text(name: &str) -> PyResult<&'static str> {
    Ok(guarded(|| Ok(builtin::text(name)?))?)
}

/// Validate a vehicle; returns a summary dict.
#[pyfunction]
fn curving_parse_vehicle<'py>(
    py: Python<'py>,
    text: &str,
    file: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let v = guarded(|| Ok(Vehicle::from_toml_str(text, file)?))?;
    let d = PyDict::new(py);
    d.set_item("name", &v.name)?;
    d.set_item("description", &v.description)?;
    let names: Vec<&str> = v.bodies.iter().map(|b| b.name.as_str()).collect();
    d.set_item("bodies", names[..v.first_wheelset].to_vec())?;
    d.set_item("wheelsets", names[v.first_wheelset..].to_vec())?;
    d.set_item("mass", v.mass())?;
    d.set_item("elements", v.elements.len())?;
    Ok(d)
}

fn arr<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

fn iarr<'py>(py: Python<'py>, v: Vec<i64>) -> Bound<'py, PyArray1<i64>> {
    PyArray1::from_vec(py, v)
}

/// Solve; every argument is SI and already type-checked by `squeal.curving`.
#[pyfunction]
#[pyo3(signature = (text, file, radius, direction, cant, gauge, rail_distance, rail, inclination,
    friction, gauge_face_friction, speed, creep_model, two_cone, conicity, flange_angle, flange_clearance,
    tolerance, max_iterations, level))]
#[allow(clippy::too_many_arguments)]
fn curving_solve<'py>(
    py: Python<'py>,
    text: &str,
    file: &str,
    radius: f64,
    direction: &str,
    cant: f64,
    gauge: f64,
    rail_distance: f64,
    rail: &str,
    inclination: f64,
    friction: (f64, f64),
    gauge_face_friction: Option<f64>,
    speed: f64,
    creep_model: &str,
    two_cone: bool,
    conicity: f64,
    flange_angle: f64,
    flange_clearance: f64,
    tolerance: f64,
    max_iterations: usize,
    level: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let (text, file, direction, rail, creep_model) = (
        text.to_string(),
        file.to_string(),
        direction.to_string(),
        rail.to_string(),
        creep_model.to_string(),
    );
    let (vehicle, s) = detached(py, move || {
        let vehicle = Vehicle::from_toml_str(&text, &file)?;
        let mut track = Track::new(radius, Direction::parse(&direction)?, cant)?;
        track.gauge = gauge;
        track.rail_distance = rail_distance;
        track.rail = rail;
        track.inclination = inclination;
        track.friction = [friction.0, friction.1];
        track.gauge_face_friction = gauge_face_friction;
        track.validate()?;
        let mut o = SolveOptions {
            creep: CreepModel::parse(&creep_model)?,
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
        let s = curving::solve(&vehicle, &track, speed, &o)?;
        Ok::<_, BindError>((vehicle, s))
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
    Ok(d)
}
