//! Binding of the fast non-steady contact (`contact::mechanics::nonsteady`): its frequency
//! response for `squeal.contact.creep_transfer(model="fastsim")`.

use crate::error::{BindError, detached};
use crate::mechanics::PyFrictionLaw;
use contact::Error;
use contact::mechanics::{
    FrictionLaw, LocalLaw, Memory, NonsteadyContact, NonsteadyOptions, Patch,
};
use num_complex::Complex64 as C64;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::f64::consts::TAU;

/// The local law a patch-level [`FrictionLaw`] stands for in the non-steady model: eq. (1)
/// and the slip-velocity law of the local slip, a constant μ as it is.
pub fn local_law(f: &FrictionLaw) -> LocalLaw {
    match *f {
        FrictionLaw::Constant { mu } => LocalLaw::Coulomb { mu },
        FrictionLaw::Falling {
            mu0, lambda, kappa, ..
        } => LocalLaw::Kraft { mu0, lambda, kappa },
        FrictionLaw::Exponential {
            mu0,
            a_ratio,
            b_decay,
            ..
        } => LocalLaw::SlipVelocity {
            mu0,
            a_ratio,
            b_decay,
        },
    }
}

/// `H(f)` of the linearised non-steady FASTSIM: `re`, `im` of shape `(n_f · 9,)` in the order
/// frequency, output (Fx, Fy, Mz), input (ξ, η, φ), normalised by `μ0 N` (the reference
/// runs' convention), plus the steady forces, the adhesion fraction and the frequency the
/// grid resolves.
#[pyfunction]
#[pyo3(signature = (*, normal_force, a, b, xi, eta, phi, friction, speed, frequencies,
    shear_modulus, poisson, memory_distance=None, memory_velocity=1e-3, ny=16,
    cells_per_wavelength=8.0, f_max=12_000.0))]
#[allow(clippy::too_many_arguments)]
fn _nonsteady_transfer<'py>(
    py: Python<'py>,
    normal_force: f64,
    a: f64,
    b: f64,
    xi: f64,
    eta: f64,
    phi: f64,
    friction: PyRef<'_, PyFrictionLaw>,
    speed: f64,
    frequencies: PyReadonlyArray1<'_, f64>,
    shear_modulus: f64,
    poisson: f64,
    memory_distance: Option<f64>,
    memory_velocity: f64,
    ny: usize,
    cells_per_wavelength: f64,
    f_max: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let freqs = frequencies.as_slice()?.to_vec();
    let law = local_law(&friction.inner);
    let (re, im, force, adhesion, valid) = detached(py, move || {
        for &f in &freqs {
            if !(f.is_finite() && (0.0..=20_000.0).contains(&f)) {
                return Err(BindError::from(Error::input(
                    "frequencies",
                    format!("must be in [0, 20 kHz], got {f}"),
                )));
            }
        }
        let patch = Patch::new(normal_force, a, b, shear_modulus, poisson)?;
        let memory = memory_distance.map(|d| Memory {
            distance: d,
            velocity: memory_velocity,
        });
        let o = NonsteadyOptions {
            ny,
            cells_per_wavelength,
            f_max,
            ..NonsteadyOptions::default()
        };
        let m = NonsteadyContact::new(&patch, [xi, eta, phi], law, memory, speed, o)?;
        let mu0 = law.mu_static();
        if !(mu0 > 0.0) {
            return Err(BindError::from(Error::input(
                "friction",
                "needs a static friction > 0",
            )));
        }
        let (mut re, mut im) = (
            Vec::with_capacity(9 * freqs.len()),
            Vec::with_capacity(9 * freqs.len()),
        );
        for &f in &freqs {
            let h = m.transfer(C64::new(0.0, TAU * f));
            for row in h {
                for v in row {
                    re.push(v.re / mu0);
                    im.push(v.im / mu0);
                }
            }
        }
        Ok((re, im, m.force(), m.adhesion_fraction(), m.valid_up_to()))
    })?;
    let d = PyDict::new(py);
    d.set_item("re", PyArray1::from_vec(py, re))?;
    d.set_item("im", PyArray1::from_vec(py, im))?;
    d.set_item("force", force.to_vec())?;
    d.set_item("adhesion", adhesion)?;
    d.set_item("valid_up_to", valid)?;
    Ok(d)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_nonsteady_transfer, m)?)?;
    Ok(())
}
