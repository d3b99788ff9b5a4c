//! Binding of the sound link: FE modes integrated over the whole outer surface.
//!
//! One dict of numpy arrays per call (one entry per mode of each harmonic, the `Cos`
//! member for n ≥ 1): `n`, `index`, `frequency`, `type`, `nodal_circles`, and per surface
//! family (`axial`, `radial`) its area and `∫ u_n² dS` of the 3-D mass-normalised mode;
//! `squeal.sound.surface_modes` turns it into a polars table.

use numpy::{PyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use squeal_core::Named;
use wheelfe::mesh::Mesh;
use wheelfe::modes::solve;
use wheelfe::outline::Outline;
use wheelfe::surface::surface_modes;

use crate::error::BindError;
use crate::interrupt::watched;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(sound_surface_modes, m)?)?;
    Ok(())
}

/// Surface integrals of the modes of a closed (r, z) outline; see
/// `squeal.sound.surface_modes`.
#[pyfunction]
#[pyo3(signature = (outline, youngs_modulus, poisson, density, harmonics, f_max, fixed_radius, mesh_size, rim_radius, geometry=None, boundary="clamped_bore", progress=None))]
#[allow(clippy::too_many_arguments)]
fn sound_surface_modes<'py>(
    py: Python<'py>,
    outline: PyReadonlyArray2<'py, f64>,
    youngs_modulus: f64,
    poisson: f64,
    density: f64,
    harmonics: Vec<u32>,
    f_max: f64,
    fixed_radius: Option<f64>,
    mesh_size: f64,
    rim_radius: Option<f64>,
    geometry: Option<&Bound<'py, PyDict>>,
    boundary: &str,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    use wheelfe::analysis::{RIGID_BODY_HZ, WheelBoundary};
    let pts = crate::wheel::outline_points(&outline).map_err(BindError::from)?;
    // A wheelset (n = 0, 1 with the axle, as `squeal.wheel.wheel_modes`) needs the geometry.
    let held = match (boundary, geometry) {
        ("clamped_bore", _) => WheelBoundary::ClampedBore,
        (_, Some(g)) => {
            let g = crate::wheel::geometry_from_dict(g)?;
            crate::wheel::wheel_boundary(&g, boundary).map_err(BindError::from)?
        }
        (_, None) => {
            return Err(BindError::from(contact::Error::input(
                "geometry",
                "a wheelset boundary needs the wheel geometry",
            ))
            .into());
        }
    };
    let token = crate::interrupt::token(progress.is_some());
    let t = token.clone();
    let modes = watched(py, &token, progress.as_ref(), move || {
        let outline = Outline::new(&pts)?;
        let mesh = Mesh::new(&outline, mesh_size)?;
        let options = crate::wheel::fe_options(harmonics, f_max, fixed_radius, rim_radius, t);
        let material = crate::wheel::material(youngs_modulus, poisson, density);
        Ok(match held {
            WheelBoundary::ClampedBore => surface_modes(&solve(&mesh, &material, &options)?),
            WheelBoundary::Wheelset(ws) => {
                let (mut sol, mut w) = wheelfe::wheelset::solve(&mesh, &material, &options, &ws)?;
                wheelfe::wheelset::drop_rigid(&mut sol, &mut w, RIGID_BODY_HZ);
                wheelfe::surface::surface_modes_except(&sol, Some(ws.bore_radius))
            }
        })
    })?;
    let d = PyDict::new(py);
    let col = |f: &dyn Fn(&wheelfe::surface::SurfaceMode) -> f64| -> Vec<f64> {
        modes.iter().map(f).collect()
    };
    d.set_item(
        "n",
        PyArray1::from_vec(py, modes.iter().map(|m| m.n).collect()),
    )?;
    d.set_item(
        "index",
        PyArray1::from_vec(py, modes.iter().map(|m| m.index as u32).collect()),
    )?;
    d.set_item("frequency", PyArray1::from_vec(py, col(&|m| m.frequency)))?;
    d.set_item(
        "type",
        modes.iter().map(|m| m.kind.as_str()).collect::<Vec<_>>(),
    )?;
    d.set_item(
        "nodal_circles",
        PyArray1::from_vec(py, modes.iter().map(|m| m.nodal_circles).collect()),
    )?;
    d.set_item("axial_area", PyArray1::from_vec(py, col(&|m| m.axial.area)))?;
    d.set_item(
        "axial_normal_square",
        PyArray1::from_vec(py, col(&|m| m.axial.normal_square)),
    )?;
    d.set_item(
        "radial_area",
        PyArray1::from_vec(py, col(&|m| m.radial.area)),
    )?;
    d.set_item(
        "radial_normal_square",
        PyArray1::from_vec(py, col(&|m| m.radial.normal_square)),
    )?;
    Ok(d)
}
