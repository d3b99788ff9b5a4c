//! Bindings of the geometry link: the rigid contact table and equivalent conicity.

use crate::error::detached;
use crate::profiles::PyProfile;
use contact::Error;
use contact::geometry::{ContactGeometry, RigidSolver, Track, Wheelset, conicity};
use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(geometry_table, m)?)?;
    m.add_function(wrap_pyfunction!(equivalent_conicity, m)?)?;
    m.add_function(wrap_pyfunction!(patch_table, m)?)?;
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn setup(
    wheel: &PyProfile,
    rail: &PyProfile,
    gauge: f64,
    gauge_height: f64,
    back_to_back: f64,
    flange_back: f64,
    wheel_radius: f64,
    inclination: f64,
) -> contact::Result<ContactGeometry> {
    ContactGeometry::new(
        &wheel.inner,
        &rail.inner,
        Track {
            gauge,
            gauge_height,
            inclination,
        },
        Wheelset {
            back_to_back,
            flange_back,
            wheel_radius,
        },
    )
}

/// Rigid contact table: one row per gap minimum (dict of numpy columns).
#[pyfunction]
#[pyo3(signature = (wheel, rail, lateral_shift, yaw, gauge, gauge_height, back_to_back, flange_back, wheel_radius, inclination, max_gap))]
#[allow(clippy::too_many_arguments)]
fn geometry_table<'py>(
    py: Python<'py>,
    wheel: PyRef<'py, PyProfile>,
    rail: PyRef<'py, PyProfile>,
    lateral_shift: PyReadonlyArray1<'py, f64>,
    yaw: PyReadonlyArray1<'py, f64>,
    gauge: f64,
    gauge_height: f64,
    back_to_back: f64,
    flange_back: f64,
    wheel_radius: f64,
    inclination: f64,
    max_gap: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let shifts = lateral_shift.as_array().to_vec();
    let yaws = yaw.as_array().to_vec();
    let geom = setup(
        &wheel,
        &rail,
        gauge,
        gauge_height,
        back_to_back,
        flange_back,
        wheel_radius,
        inclination,
    )
    .map_err(crate::error::BindError::from)?;
    let cols = detached(py, move || {
        if yaws.len() != shifts.len() {
            return Err(Error::input("yaw", "must be a scalar or match lateral_shift").into());
        }
        let mut solver = RigidSolver::new(&geom).with_max_gap(max_gap)?;
        let mut c = Columns::default();
        for (&s, &psi) in shifts.iter().zip(&yaws) {
            let r = solver.solve(s, psi)?;
            let dr = r.delta_r();
            for (k, list) in r.contacts.iter().enumerate() {
                let regime = geom.regime(contact::geometry::Side::BOTH[k], list) as u8;
                for (j, m) in list.iter().enumerate() {
                    c.regime.push(regime);
                    c.f[0].push(s);
                    c.side.push(k as u8);
                    c.contact.push(j as u32);
                    for (col, v) in c.f[1..].iter_mut().zip([
                        m.wheel_y,
                        m.rail_y,
                        m.rolling_radius,
                        m.contact_angle,
                        r.pose.roll,
                        m.gap,
                        psi,
                        r.pose.vertical,
                        dr,
                        m.normal_gap,
                        m.wheel_curvature,
                        m.rail_curvature,
                        m.wheel_point[0],
                        m.wheel_point[1],
                        m.wheel_point[2],
                    ]) {
                        col.push(v);
                    }
                }
            }
        }
        Ok(c)
    })?;
    let d = PyDict::new(py);
    let Columns {
        f,
        side,
        contact,
        regime,
    } = cols;
    d.set_item("side", side.into_pyarray(py))?;
    d.set_item("regime", regime.into_pyarray(py))?;
    d.set_item("contact", contact.into_pyarray(py))?;
    for (name, col) in NAMES.iter().zip(f) {
        d.set_item(name, col.into_pyarray(py))?;
    }
    Ok(d)
}

const NAMES: [&str; 16] = [
    "lateral_shift",
    "wheel_y",
    "rail_y",
    "rolling_radius",
    "contact_angle",
    "roll",
    "gap",
    "yaw",
    "vertical",
    "delta_r",
    "normal_gap",
    "wheel_curvature",
    "rail_curvature",
    "x",
    "y",
    "z",
];

#[derive(Default)]
struct Columns {
    f: [Vec<f64>; 16],
    side: Vec<u8>,
    contact: Vec<u32>,
    /// `contact::geometry::Regime` as its discriminant (tread 0 … beyond the profile 4).
    regime: Vec<u8>,
}

/// Equivalent conicity (EN 15302 integration method) at `amplitude` (m).
#[pyfunction]
#[pyo3(signature = (wheel, rail, amplitude, gauge, gauge_height, back_to_back, flange_back, wheel_radius, inclination))]
#[allow(clippy::too_many_arguments)]
fn equivalent_conicity(
    py: Python<'_>,
    wheel: PyRef<'_, PyProfile>,
    rail: PyRef<'_, PyProfile>,
    amplitude: f64,
    gauge: f64,
    gauge_height: f64,
    back_to_back: f64,
    flange_back: f64,
    wheel_radius: f64,
    inclination: f64,
) -> PyResult<f64> {
    let geom = setup(
        &wheel,
        &rail,
        gauge,
        gauge_height,
        back_to_back,
        flange_back,
        wheel_radius,
        inclination,
    )
    .map_err(crate::error::BindError::from)?;
    detached(py, move || {
        Ok(conicity::equivalent_conicity(&geom, amplitude)?)
    })
}

/// The loaded patches of each wheel at each shift, the wheel lowered onto its rail until it
/// carries `normal_force` (`curving::patches`); dict of numpy columns, one entry per patch.
#[pyfunction]
#[pyo3(signature = (wheel, rail, lateral_shift, yaw, normal_force, contact, gauge, gauge_height, back_to_back, flange_back, wheel_radius, inclination, youngs_modulus, poisson))]
#[allow(clippy::too_many_arguments)]
fn patch_table<'py>(
    py: Python<'py>,
    wheel: PyRef<'py, PyProfile>,
    rail: PyRef<'py, PyProfile>,
    lateral_shift: PyReadonlyArray1<'py, f64>,
    yaw: PyReadonlyArray1<'py, f64>,
    normal_force: f64,
    contact: &str,
    gauge: f64,
    gauge_height: f64,
    back_to_back: f64,
    flange_back: f64,
    wheel_radius: f64,
    inclination: f64,
    youngs_modulus: f64,
    poisson: f64,
) -> PyResult<Bound<'py, PyDict>> {
    use curving::laws::Material;
    use curving::patches::{loaded_patches, wheelset_contact};
    use curving::profile_geometry::ProfileGeometry;
    use std::sync::Arc;
    let shifts = lateral_shift.as_array().to_vec();
    let yaws = yaw.as_array().to_vec();
    let model = curving::ContactModel::parse(contact).map_err(crate::error::BindError::from)?;
    let geom = setup(
        &wheel,
        &rail,
        gauge,
        gauge_height,
        back_to_back,
        flange_back,
        wheel_radius,
        inclination,
    )
    .map_err(crate::error::BindError::from)?;
    let cols = detached(py, move || {
        if yaws.len() != shifts.len() {
            return Err(Error::input("yaw", "must be a scalar or match lateral_shift").into());
        }
        let material = Material {
            young: youngs_modulus,
            poisson,
        };
        material.contact_modulus()?;
        let geometry = Arc::new(ProfileGeometry::from_geometry(geom));
        let c = wheelset_contact(geometry.clone(), model, &material)?;
        let mut f: [Vec<f64>; PATCH_NAMES.len()] = Default::default();
        let (mut side_col, mut patch_col) = (Vec::new(), Vec::new());
        for (&s, &psi) in shifts.iter().zip(&yaws) {
            for side in contact::geometry::Side::BOTH {
                let patches =
                    loaded_patches(&geometry, c.as_ref(), &material, s, psi, side, normal_force)?;
                for p in patches {
                    let q = &p.patch;
                    side_col.push(side.index() as u8);
                    patch_col.push(p.index as u32);
                    for (col, v) in f.iter_mut().zip([
                        s,
                        q.normal_force,
                        std::f64::consts::PI * q.a * q.b,
                        2.0 * q.a,
                        2.0 * q.b,
                        side.sign() * q.point.contact_angle,
                        q.point.position[1],
                        q.point.wheel_y,
                        2.0 * p.hertz.0,
                        2.0 * p.hertz.1,
                        q.overlap[2],
                        q.overlap[1],
                        q.overlap[0],
                    ]) {
                        col.push(v);
                    }
                }
            }
        }
        Ok((f, side_col, patch_col))
    })?;
    let (f, side, patch) = cols;
    let d = PyDict::new(py);
    d.set_item("side", side.into_pyarray(py))?;
    d.set_item("patch", patch.into_pyarray(py))?;
    for (name, col) in PATCH_NAMES.iter().zip(f) {
        d.set_item(name, col.into_pyarray(py))?;
    }
    Ok(d)
}

const PATCH_NAMES: [&str; 13] = [
    "lateral_shift",
    "normal_force",
    "area",
    "length",
    "width",
    "contact_angle",
    "y",
    "wheel_y",
    "hertz_length",
    "hertz_width",
    "overlap_area",
    "overlap_length",
    "overlap_width",
];
