//! Wheel dynamics by modal superposition at the contact point(s), in the contact frame.
//!
//! Mobility (velocity per force, e^{iωt}): `Y(ω) = Σ_r iω ψ_r ψ_rᵀ / (ω_r² − ω² + 2iζ_r ω_r ω)`
//! with mass-normalised shapes `ψ_r = [u_x, u_y, u_z, θ_z]` per contact (contact frame:
//! x forward, y lateral left, z normal into the wheel, θ_z the spin rotation about z).
//! A rotating wheel's degenerate pairs are added pairwise instead ([`crate::rotation`]), or,
//! with the gyroscopic model, per harmonic as complex modes ([`crate::gyro`]).

use crate::modal::Mode;
use crate::pairs::{Pair, pairs_from_info};
use contact::error::finite;
use contact::{Error, Result};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;

mod subset;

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
    /// Packed upper triangles of `ψ_r ψ_rᵀ` (`m(m+1)/2` per mode), for the mobility loop.
    outer: Vec<f64>,
    /// Degenerate cos/sin pairs (from table metadata or declared).
    pub(crate) pairs: Vec<Pair>,
    /// Angular speed of the wheel (rad/s), 0 if not rotating.
    pub(crate) rotation: f64,
    /// Per mode: member of a pair of a rotating wheel.
    pub(crate) rotating: Vec<bool>,
    pub(crate) rolling_radius: Option<f64>,
    /// Rotating terms per harmonic (from a modal table), the chosen rotation model (`None`:
    /// gyroscopic when the blocks exist) and the blocks' complex modes at `rotation`.
    pub(crate) gyro: Vec<crate::gyro::GyroBlock>,
    pub(crate) rotation_model: Option<crate::gyro::RotationModel>,
    pub(crate) gyro_modes: Vec<crate::gyro::BlockModes>,
    /// Per mode: covered by an active gyroscopic block.
    pub(crate) in_block: Vec<bool>,
}

fn packed_outer(shapes: &[f64], n_modes: usize, m: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(n_modes * m * (m + 1) / 2);
    for r in 0..n_modes {
        let p = &shapes[r * m..(r + 1) * m];
        for i in 0..m {
            for j in i..m {
                out.push(p[i] * p[j]);
            }
        }
    }
    out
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
            outer: packed_outer(&shapes, n, n_contacts * DOF),
            pairs: Vec::new(),
            rotation: 0.0,
            rotating: vec![false; n],
            rolling_radius: None,
            gyro: Vec::new(),
            rotation_model: None,
            gyro_modes: Vec::new(),
            in_block: vec![false; n],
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
        // Members with unequal damping (per-mode damping) are not treated as a pair.
        let z = &self.damping;
        let pairs = pairs_from_info(&self.info)
            .into_iter()
            .filter(|p| (z[p.cos] - z[p.sin]).abs() <= 1e-6 * z[p.cos].max(1e-12))
            .collect();
        self.with_pairs(pairs)
    }

    /// The same modes with other natural frequencies (Hz) and damping ratios, one per mode
    /// (the Monte Carlo's wheel uncertainty, `crate::wheel_scatter`): shapes, metadata, pairs
    /// and rotation kept; the pairs are checked again (their members must stay equal).
    pub fn with_modal_values(mut self, frequency: Vec<f64>, damping: Vec<f64>) -> Result<Self> {
        let n = self.n_modes();
        let checked = WheelModes::new(frequency, damping, 1, vec![0.0; n * DOF])?;
        if checked.n_modes() != n {
            return Err(Error::input(
                "frequency",
                format!("{} values for {n} modes", checked.n_modes()),
            ));
        }
        self.frequency = checked.frequency;
        self.damping = checked.damping;
        let pairs = std::mem::take(&mut self.pairs);
        self.with_pairs(pairs)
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

    /// The modal transfer functions `h_r = iω/(ω_r² − ω² + 2iζ_rω_rω)` at `frequency` (Hz) as
    /// `[Re, Im]` per mode (zero for the members of a rotating pair, added pairwise instead).
    /// They depend on the frequencies and damping only: a Monte Carlo study whose shapes change
    /// per run keeps them per grid frequency ([`crate::nyquist::GridCache`]).
    pub fn transfer_into(&self, frequency: f64, h: &mut [[f64; 2]]) {
        let w = TAU * frequency;
        for (r, out) in h.iter_mut().enumerate().take(self.frequency.len()) {
            *out = if self.rotating[r] {
                [0.0; 2]
            } else {
                transfer(TAU * self.frequency[r], self.damping[r], w)
            };
        }
    }

    /// Write the mobility at `frequency` (Hz) into `out`, an `m × m` row-major buffer
    /// with `m = 4 n_contacts` (symmetric: the packed upper triangle is summed, then mirrored).
    pub fn mobility_into(&self, frequency: f64, out: &mut [C64]) {
        self.mobility_with(frequency, None, out)
    }

    /// [`WheelModes::mobility_into`] with the transfer functions of [`WheelModes::transfer_into`]
    /// at `frequency` given (the same numbers, bit for bit).
    pub fn mobility_with_transfer(&self, frequency: f64, h: &[[f64; 2]], out: &mut [C64]) {
        self.mobility_with(frequency, Some(h), out)
    }

    fn mobility_with(&self, frequency: f64, h: Option<&[[f64; 2]]>, out: &mut [C64]) {
        let m = self.n_contacts * DOF;
        let len = m * (m + 1) / 2;
        let w = TAU * frequency;
        // Accumulate real and imaginary parts separately (vectorisable).
        let mut re = [0.0f64; 36];
        let mut im = [0.0f64; 36];
        let (re, im) = if len <= 36 {
            (&mut re[..len], &mut im[..len])
        } else {
            return self.mobility_into_large(frequency, out);
        };
        for (r, o) in self.outer.chunks_exact(len).enumerate() {
            if self.rotating[r] {
                continue;
            }
            let [hr, hi] = match h {
                Some(h) => h[r],
                None => transfer(TAU * self.frequency[r], self.damping[r], w),
            };
            for q in 0..len {
                re[q] += hr * o[q];
                im[q] += hi * o[q];
            }
        }
        let mut q = 0;
        for i in 0..m {
            for j in i..m {
                let v = C64::new(re[q], im[q]);
                out[i * m + j] = v;
                out[j * m + i] = v;
                q += 1;
            }
        }
        self.add_rotating_pairs(w, out);
    }

    /// Same for more than two contacts (heap accumulator).
    fn mobility_into_large(&self, frequency: f64, out: &mut [C64]) {
        let m = self.n_contacts * DOF;
        let len = m * (m + 1) / 2;
        let w = TAU * frequency;
        let mut acc = vec![C64::new(0.0, 0.0); len];
        for (r, o) in self.outer.chunks_exact(len).enumerate() {
            if self.rotating[r] {
                continue;
            }
            let wr = TAU * self.frequency[r];
            let h = C64::new(0.0, w) / C64::new(wr * wr - w * w, 2.0 * self.damping[r] * wr * w);
            for q in 0..len {
                acc[q] += h * o[q];
            }
        }
        let mut q = 0;
        for i in 0..m {
            for j in i..m {
                out[i * m + j] = acc[q];
                out[j * m + i] = acc[q];
                q += 1;
            }
        }
        self.add_rotating_pairs(w, out);
    }
}

/// `h = iω / (a + ib) = ω (b + ia) / (a² + b²)` with `a = ω_r² − ω²`, `b = 2ζω_rω`.
#[inline]
fn transfer(wr: f64, zeta: f64, w: f64) -> [f64; 2] {
    let a = wr * wr - w * w;
    let b = 2.0 * zeta * wr * w;
    let k = w / (a * a + b * b);
    [k * b, k * a]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_input_is_named() {
        let name = |r: Result<WheelModes>| match r {
            Err(Error::Input { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(
            name(WheelModes::new(vec![100.0], vec![1e-4], 1, vec![0.0; 3])),
            "shapes"
        );
        assert_eq!(
            name(WheelModes::new(vec![100.0], vec![-1e-4], 1, vec![0.0; 4])),
            "damping"
        );
        assert_eq!(
            name(WheelModes::new(
                vec![100.0],
                vec![1e-4, 0.0],
                1,
                vec![0.0; 4]
            )),
            "damping"
        );
        assert_eq!(
            name(WheelModes::new(vec![f64::NAN], vec![1e-4], 1, vec![0.0; 4])),
            "frequency"
        );
        assert_eq!(
            name(WheelModes::new(
                vec![100.0],
                vec![1e-4],
                1,
                vec![0.0, f64::NAN, 0.0, 0.0]
            )),
            "shapes"
        );
        assert_eq!(
            name(WheelModes::new(vec![100.0], vec![1e-4], 0, vec![])),
            "shapes"
        );
    }

    /// Mobility of one mode at resonance: `ψψᵀ/(2ζω_r)` (real), exact to round-off.
    #[test]
    fn resonance_value() {
        let w = WheelModes::new(vec![1000.0], vec![1e-3], 1, vec![0.0, 0.2, 0.1, 0.0]).unwrap();
        let mut y = vec![C64::new(0.0, 0.0); 16];
        w.mobility_into(1000.0, &mut y);
        let peak = 1.0 / (2.0 * 1e-3 * TAU * 1000.0);
        assert!((y[5] - C64::new(0.04 * peak, 0.0)).norm() < 1e-12 * peak);
        assert!((y[6] - y[9]).norm() == 0.0 && (y[6].re - 0.02 * peak).abs() < 1e-12 * peak);
    }
}
