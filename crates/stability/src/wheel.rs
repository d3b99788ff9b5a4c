//! Wheel dynamics by modal superposition at the contact point(s), in the contact frame.
//!
//! Mobility (velocity per force, e^{iωt}): `Y(ω) = Σ_r iω ψ_r ψ_rᵀ / (ω_r² − ω² + 2iζ_r ω_r ω)`
//! with mass-normalised shapes `ψ_r = [u_x, u_y, u_z, θ_z]` per contact (contact frame:
//! x forward, y lateral left, z normal into the wheel, θ_z the spin rotation about z).

use crate::modal::Mode;
use contact::error::finite;
use contact::{Error, Result};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;

/// Number of degrees of freedom per contact: longitudinal, lateral, normal, spin.
pub const DOF: usize = 4;

/// Wheel modes seen at `n_contacts` contact points.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelModes {
    frequency: Vec<f64>,
    damping: Vec<f64>,
    n_contacts: usize,
    /// `shapes[(r * n_contacts + c) * 4 + i]`.
    shapes: Vec<f64>,
    /// Table metadata of each mode when built from a [`crate::modal::ModalTable`].
    info: Vec<Option<Mode>>,
}

impl WheelModes {
    /// Validate and build. `shapes` is flat `(n_modes, n_contacts, 4)` row-major.
    pub fn new(
        frequency: Vec<f64>,
        damping: Vec<f64>,
        n_contacts: usize,
        shapes: Vec<f64>,
    ) -> Result<Self> {
        let n = frequency.len();
        if n_contacts == 0 {
            return Err(Error::input("shapes", "need at least one contact point"));
        }
        if damping.len() != n {
            return Err(Error::input(
                "damping",
                format!("length {} differs from frequency length {n}", damping.len()),
            ));
        }
        if shapes.len() != n * n_contacts * DOF {
            return Err(Error::input(
                "shapes",
                format!(
                    "expected {n} modes x {n_contacts} contacts x 4 = {} values, got {}",
                    n * n_contacts * DOF,
                    shapes.len()
                ),
            ));
        }
        for &f in &frequency {
            if !(f.is_finite() && f > 0.0) {
                return Err(Error::input(
                    "frequency",
                    format!("natural frequencies must be finite and > 0 Hz, got {f}"),
                ));
            }
        }
        for &z in &damping {
            if !(z.is_finite() && (0.0..1.0).contains(&z)) {
                return Err(Error::input(
                    "damping",
                    format!("damping ratios must be finite, >= 0 and < 1, got {z}"),
                ));
            }
        }
        for &s in &shapes {
            finite("shapes", s)?;
        }
        Ok(Self {
            info: vec![None; n],
            frequency,
            damping,
            n_contacts,
            shapes,
        })
    }

    /// Attach table metadata (nodal diameters, type, family) to each mode.
    pub fn with_info(mut self, info: Vec<Mode>) -> Result<Self> {
        if info.len() != self.n_modes() {
            return Err(Error::input("info", "one entry per mode required"));
        }
        self.info = info.into_iter().map(Some).collect();
        Ok(self)
    }

    pub fn n_modes(&self) -> usize {
        self.frequency.len()
    }
    pub fn n_contacts(&self) -> usize {
        self.n_contacts
    }
    /// Natural frequencies (Hz).
    pub fn frequency(&self) -> &[f64] {
        &self.frequency
    }
    pub fn damping(&self) -> &[f64] {
        &self.damping
    }
    pub fn info(&self, mode: usize) -> Option<&Mode> {
        self.info[mode].as_ref()
    }
    /// Shape of `mode` at `contact`: `[u_x, u_y, u_z, θ_z]`.
    pub fn shape(&self, mode: usize, contact: usize) -> &[f64] {
        let o = (mode * self.n_contacts + contact) * DOF;
        &self.shapes[o..o + DOF]
    }
    /// The whole stacked shape of `mode` (length `4 n_contacts`).
    pub fn stacked_shape(&self, mode: usize) -> &[f64] {
        let m = self.n_contacts * DOF;
        &self.shapes[mode * m..(mode + 1) * m]
    }

    /// Write the mobility at `frequency` (Hz) into `out`, an `m × m` row-major buffer
    /// with `m = 4 n_contacts` (symmetric, so only the upper triangle is summed).
    pub fn mobility_into(&self, frequency: f64, out: &mut [C64]) {
        let m = self.n_contacts * DOF;
        out[..m * m].fill(C64::new(0.0, 0.0));
        let w = TAU * frequency;
        for r in 0..self.n_modes() {
            let wr = TAU * self.frequency[r];
            let d = C64::new(wr * wr - w * w, 2.0 * self.damping[r] * wr * w);
            let h = C64::new(0.0, w) / d;
            let psi = self.stacked_shape(r);
            for i in 0..m {
                if psi[i] == 0.0 {
                    continue;
                }
                let hi = h * psi[i];
                for j in i..m {
                    out[i * m + j] += hi * psi[j];
                }
            }
        }
        for i in 0..m {
            for j in 0..i {
                out[i * m + j] = out[j * m + i];
            }
        }
    }
}
