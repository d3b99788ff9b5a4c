//! Bindings of the mechanics link: Hertz, Kalker, creep forces, saturation, linearisation.
//! Arguments are plain numbers and 1-D float arrays; tables and objects are built in
//! `squeal._mechanics`.

use crate::error::{BindError, detached};
use contact::mechanics::{
    self as m, Bound as TractionBound, CreepModel, ExactSolver, Fastsim, Flexibility, FrictionLaw,
    Hertz, LinearContact, Patch, Saturation,
};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;

type Arrays3<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
);

/// A friction law, checked once when built; each law has its own named constructor (no
/// positional slots whose meaning changes with the law).
#[pyclass(name = "_FrictionLaw", module = "squeal._squeal", frozen)]
pub struct PyFrictionLaw {
    pub inner: FrictionLaw,
}

fn law(l: FrictionLaw) -> PyResult<PyFrictionLaw> {
    l.validate().map_err(BindError::from)?;
    Ok(PyFrictionLaw { inner: l })
}

#[pymethods]
impl PyFrictionLaw {
    /// Constant `mu`.
    #[staticmethod]
    fn constant(mu: f64) -> PyResult<PyFrictionLaw> {
        law(FrictionLaw::Constant { mu })
    }

    /// The paper's eq. (1): `μ0 (1 − λ e^{−κ/γ})`.
    #[staticmethod]
    #[pyo3(signature = (mu0, kappa, lambda_, include_spin))]
    fn falling(mu0: f64, kappa: f64, lambda_: f64, include_spin: bool) -> PyResult<PyFrictionLaw> {
        // Python spells the argument `lambda_`: the name in the error follows it.
        contact::error::unit_interval("lambda_", lambda_).map_err(BindError::from)?;
        law(FrictionLaw::Falling {
            mu0,
            lambda: lambda_,
            kappa,
            include_spin,
        })
    }

    /// Polach (2005): `μ0 ((1 − A) e^{−B w} + A)`, slip velocity `w` (m/s).
    #[staticmethod]
    fn exponential(
        mu0: f64,
        a_ratio: f64,
        b_decay: f64,
        include_spin: bool,
    ) -> PyResult<PyFrictionLaw> {
        law(FrictionLaw::Exponential {
            mu0,
            a_ratio,
            b_decay,
            include_spin,
        })
    }

    /// The static (zero-slip) coefficient.
    #[getter]
    fn static_mu(&self) -> f64 {
        match self.inner {
            FrictionLaw::Constant { mu } => mu,
            FrictionLaw::Falling { mu0, .. } | FrictionLaw::Exponential { mu0, .. } => mu0,
        }
    }
}

/// A creep model with its options, checked once when built (FASTSIM and the exact theory
/// carry their grids, which are their reusable scratch).
#[pyclass(name = "_CreepModel", module = "squeal._squeal", frozen)]
pub struct PyCreepModel {
    pub inner: CreepModel,
}

/// The creep model names, in the order of the Python documentation.
pub const CREEP_MODELS: [&str; 5] = ["linear", "she", "fastsim", "polach", "exact"];

#[pymethods]
impl PyCreepModel {
    /// `name` with its options: `nx`, `ny` (grid; default 50 × 50 for FASTSIM, 66 × 52 for
    /// the exact theory), `bound` and `flexibility` (FASTSIM), `factor` (exact: potential
    /// contact area over the Hertz ellipse), `k_a`, `k_s` (Polach).
    #[new]
    #[pyo3(signature = (name, *, nx=None, ny=None, bound="parabolic", flexibility="per_direction",
        factor=ExactSolver::DEFAULT_FACTOR, k_a=1.0, k_s=1.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        name: &str,
        nx: Option<usize>,
        ny: Option<usize>,
        bound: &str,
        flexibility: &str,
        factor: f64,
        k_a: f64,
        k_s: f64,
    ) -> PyResult<PyCreepModel> {
        let build = || -> contact::Result<CreepModel> {
            let model = match name {
                "linear" => CreepModel::Linear,
                "she" => CreepModel::ShenHedrickElkins,
                "fastsim" => CreepModel::Fastsim(
                    Fastsim::new(
                        nx.unwrap_or(50),
                        ny.unwrap_or(50),
                        TractionBound::parse(bound)?,
                    )?
                    .with_flexibility(Flexibility::parse(flexibility)?),
                ),
                "polach" => CreepModel::Polach { k_a, k_s },
                "exact" => CreepModel::Exact(ExactSolver::new(
                    nx.unwrap_or(ExactSolver::DEFAULT_NX),
                    ny.unwrap_or(ExactSolver::DEFAULT_NY),
                    factor,
                )?),
                _ => {
                    return Err(contact::Error::input(
                        "model",
                        format!("must be one of {CREEP_MODELS:?}, got {name:?}"),
                    ));
                }
            };
            model.validate()?;
            Ok(model)
        };
        Ok(PyCreepModel {
            inner: build().map_err(BindError::from)?,
        })
    }
}

fn hertz_tuple(h: Hertz) -> (f64, f64, f64, f64, f64, f64, f64) {
    (
        h.a,
        h.b,
        h.approach,
        h.max_pressure,
        h.stiffness,
        h.curvature[0],
        h.curvature[1],
    )
}

/// Hertz from curvatures: (a, b, approach, max_pressure, stiffness, A, B).
#[pyfunction]
fn mech_hertz(
    py: Python<'_>,
    normal_force: f64,
    curvature_long: f64,
    curvature_lat: f64,
    e_star: f64,
) -> PyResult<(f64, f64, f64, f64, f64, f64, f64)> {
    detached(py, || {
        Ok(hertz_tuple(m::hertz(
            normal_force,
            curvature_long,
            curvature_lat,
            e_star,
        )?))
    })
}

/// Hertz from semi-axes: (a, b, approach, max_pressure, stiffness, A, B).
#[pyfunction]
fn mech_hertz_from_semi_axes(
    py: Python<'_>,
    normal_force: f64,
    a: f64,
    b: f64,
    e_star: f64,
) -> PyResult<(f64, f64, f64, f64, f64, f64, f64)> {
    detached(py, || {
        Ok(hertz_tuple(m::hertz_from_semi_axes(
            normal_force,
            a,
            b,
            e_star,
        )?))
    })
}

/// Multi-Hertzian zone: (normal_force, coefficient, stiffness, a, b, max_pressure).
#[pyfunction]
fn mech_hertz_zone(
    py: Python<'_>,
    penetration: f64,
    curvature_long: f64,
    curvature_lat: f64,
    e_star: f64,
) -> PyResult<(f64, f64, f64, f64, f64, f64)> {
    detached(py, || {
        let z = m::hertz_zone(penetration, curvature_long, curvature_lat, e_star)?;
        Ok((
            z.normal_force,
            z.coefficient,
            z.stiffness,
            z.a,
            z.b,
            z.max_pressure,
        ))
    })
}

/// Contact modulus E* of two materials.
#[pyfunction]
fn mech_contact_modulus(py: Python<'_>, e1: f64, nu1: f64, e2: f64, nu2: f64) -> PyResult<f64> {
    detached(py, || Ok(m::contact_modulus(e1, nu1, e2, nu2)?))
}

/// Kalker's (C11, C22, C23, C33).
#[pyfunction]
fn mech_kalker_coefficients(
    py: Python<'_>,
    a_over_b: f64,
    poisson: f64,
) -> PyResult<(f64, f64, f64, f64)> {
    detached(py, || {
        let c = m::kalker_coefficients(a_over_b, poisson)?;
        Ok((c[0], c[1], c[2], c[3]))
    })
}

fn vec_of(a: &PyReadonlyArray1<'_, f64>) -> Vec<f64> {
    a.as_array().to_vec()
}

/// Creep forces for arrays of creepages: flat [Fx, Fy, Mz, μ] per point (4n values).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn mech_creep_forces<'py>(
    py: Python<'py>,
    model: PyRef<'_, PyCreepModel>,
    normal_force: f64,
    a: f64,
    b: f64,
    shear_modulus: f64,
    poisson: f64,
    xi: PyReadonlyArray1<'py, f64>,
    eta: PyReadonlyArray1<'py, f64>,
    phi: PyReadonlyArray1<'py, f64>,
    friction: PyRef<'_, PyFrictionLaw>,
    speed: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let friction = friction.inner;
    let (xi, eta, phi) = (vec_of(&xi), vec_of(&eta), vec_of(&phi));
    let model = model.inner.clone();
    let out = detached(py, move || {
        let law = friction;
        law.check_speed(speed)?;
        let patch = Patch::new(normal_force, a, b, shear_modulus, poisson)?;
        let mut out = Vec::with_capacity(4 * xi.len());
        for i in 0..xi.len() {
            let c = [xi[i], eta[i], phi[i]];
            let f = m::creep_force(&model, &patch, c, &law, speed)?;
            out.extend_from_slice(&f);
            out.push(law.mu(c, a, b, speed));
        }
        Ok(out)
    })?;
    Ok(PyArray1::from_vec(py, out))
}

/// Saturation creepage κ.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn mech_saturation_creepage(
    py: Python<'_>,
    method: &str,
    normal_force: f64,
    a: f64,
    b: f64,
    shear_modulus: f64,
    poisson: f64,
    mu: f64,
    xi: f64,
    eta: f64,
    phi: f64,
    include_spin: bool,
) -> PyResult<f64> {
    let method = method.to_string();
    detached(py, move || {
        let patch = Patch::new(normal_force, a, b, shear_modulus, poisson)?;
        if method == "exact" {
            let solver = ExactSolver::new(
                ExactSolver::DEFAULT_NX,
                ExactSolver::DEFAULT_NY,
                ExactSolver::DEFAULT_FACTOR,
            )?;
            return Ok(contact::mechanics::exact::exact_saturation_creepage(
                &solver,
                &patch,
                mu,
                [xi, eta, phi],
                include_spin,
            )?);
        }
        Ok(m::saturation_creepage(
            Saturation::parse(&method)?,
            &patch,
            mu,
            [xi, eta, phi],
            include_spin,
        )?)
    })
}

fn lc_tuple(lc: LinearContact) -> (f64, Vec<f64>, Vec<f64>) {
    (
        lc.normal_stiffness,
        lc.jacobian.iter().flatten().copied().collect(),
        lc.steady_force.to_vec(),
    )
}

/// [`lc_tuple`] and the constant-friction Jacobian (row-major 9; the mechanism test).
type LinearTuple = (f64, Vec<f64>, Vec<f64>, Option<Vec<f64>>);

fn lc_tuple_full(lc: LinearContact) -> LinearTuple {
    let (k, j, f) = lc_tuple(lc);
    let c = lc
        .constant_friction_jacobian
        .map(|c| c.iter().flatten().copied().collect());
    (k, j, f, c)
}

/// Linearise one state: (normal_stiffness, jacobian row-major 9, steady_force 3,
/// constant-friction jacobian row-major 9).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn mech_linearise(
    py: Python<'_>,
    model: PyRef<'_, PyCreepModel>,
    normal_force: f64,
    speed: f64,
    a: f64,
    b: f64,
    shear_modulus: f64,
    poisson: f64,
    xi: f64,
    eta: f64,
    phi: f64,
    friction: PyRef<'_, PyFrictionLaw>,
) -> PyResult<LinearTuple> {
    let friction = friction.inner;
    let model = model.inner.clone();
    detached(py, move || {
        let law = friction;
        let patch = Patch::new(normal_force, a, b, shear_modulus, poisson)?;
        Ok(lc_tuple_full(m::linearise(
            &model,
            &patch,
            speed,
            [xi, eta, phi],
            &law,
        )?))
    })
}

/// Vectorised FASTSIM + falling friction linearisation (Monte Carlo): arrays of equal
/// length in; flat (stiffness n, jacobian 9n, steady 3n) out.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn mech_linearise_fastsim_falling<'py>(
    py: Python<'py>,
    normal_force: PyReadonlyArray1<'py, f64>,
    speed: PyReadonlyArray1<'py, f64>,
    a: PyReadonlyArray1<'py, f64>,
    b: PyReadonlyArray1<'py, f64>,
    xi: PyReadonlyArray1<'py, f64>,
    eta: PyReadonlyArray1<'py, f64>,
    phi: PyReadonlyArray1<'py, f64>,
    mu0: PyReadonlyArray1<'py, f64>,
    lambda_: PyReadonlyArray1<'py, f64>,
    kappa: PyReadonlyArray1<'py, f64>,
    shear_modulus: f64,
    poisson: f64,
    nx: usize,
    ny: usize,
    bound: &str,
) -> PyResult<Arrays3<'py>> {
    let cols: Vec<Vec<f64>> = [
        &normal_force,
        &speed,
        &a,
        &b,
        &xi,
        &eta,
        &phi,
        &mu0,
        &lambda_,
        &kappa,
    ]
    .iter()
    .map(|c| vec_of(c))
    .collect();
    let bound = bound.to_string();
    let (k, j, s) = detached(py, move || {
        let grid = Fastsim::new(nx, ny, TractionBound::parse(&bound)?)?;
        let n = cols[0].len();
        let (mut k, mut j, mut s) = (
            Vec::with_capacity(n),
            Vec::with_capacity(9 * n),
            Vec::with_capacity(3 * n),
        );
        #[allow(clippy::needless_range_loop)] // i indexes ten parallel columns
        for i in 0..n {
            let c = |q: usize| cols[q][i];
            let lc = m::linearise_fastsim_falling(
                c(0),
                c(1),
                c(2),
                c(3),
                c(4),
                c(5),
                c(6),
                c(7),
                c(8),
                c(9),
                shear_modulus,
                poisson,
                &grid,
            )?;
            let (kk, jj, ss) = lc_tuple(lc);
            k.push(kk);
            j.extend(jj);
            s.extend(ss);
        }
        Ok((k, j, s))
    })?;
    Ok((
        PyArray1::from_vec(py, k),
        PyArray1::from_vec(py, j),
        PyArray1::from_vec(py, s),
    ))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyFrictionLaw>()?;
    m.add_class::<PyCreepModel>()?;
    m.add("CREEP_MODELS", CREEP_MODELS.to_vec())?;
    m.add("MU_MAX", squeal_core::validate::MU_MAX)?;
    m.add_function(wrap_pyfunction!(mech_hertz, m)?)?;
    m.add_function(wrap_pyfunction!(mech_hertz_from_semi_axes, m)?)?;
    m.add_function(wrap_pyfunction!(mech_hertz_zone, m)?)?;
    m.add_function(wrap_pyfunction!(mech_contact_modulus, m)?)?;
    m.add_function(wrap_pyfunction!(mech_kalker_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(mech_creep_forces, m)?)?;
    m.add_function(wrap_pyfunction!(mech_saturation_creepage, m)?)?;
    m.add_function(wrap_pyfunction!(mech_linearise, m)?)?;
    m.add_function(wrap_pyfunction!(mech_linearise_fastsim_falling, m)?)?;
    Ok(())
}
