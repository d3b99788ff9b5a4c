//! The linearised contact of one patch: the interface between contact mechanics and the
//! squeal model (`stability`).
//!
//! About a steady rolling state, with `Δv` the perturbation of the wheel-minus-rail slip
//! velocity in the contact frame (`[v_x, v_y, ω_z]`, see [`crate::frames`]) and `ΔN` the
//! perturbation of the normal load:
//!
//! `ΔF = (N / V) · J · Δv + f0 · ΔN`, with `F = [Fx, Fy, Mz]`,
//!
//! and `ΔN = -k_N · Δu_n` through the linearised Hertz spring (`Δu_n` the approach of
//! wheel and rail along the normal, positive when they separate).

use crate::error::{Result, finite, positive};

/// Linearised contact of one patch (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearContact {
    /// Steady normal load `N` (N).
    pub normal_load: f64,
    /// Rolling speed `V` (m/s).
    pub speed: f64,
    /// Linearised Hertz stiffness `k_N = 3N / (2δ)` (N/m).
    pub normal_stiffness: f64,
    /// `J[i][j] = ∂(F_i / N) / ∂c_j` with `F = [Fx, Fy, Mz]` and creepages
    /// `c = [ξ, η, φ]` (`Mz/N` in m, `φ` in 1/m).
    pub jacobian: [[f64; 3]; 3],
    /// Steady normalised forces `f0 = [Fx/N, Fy/N, Mz/N]`.
    pub steady_force: [f64; 3],
}

impl LinearContact {
    /// Build and validate: `N`, `V` and `k_N` positive, every entry finite.
    pub fn new(
        normal_load: f64,
        speed: f64,
        normal_stiffness: f64,
        jacobian: [[f64; 3]; 3],
        steady_force: [f64; 3],
    ) -> Result<Self> {
        positive("normal_load", normal_load)?;
        positive("speed", speed)?;
        positive("normal_stiffness", normal_stiffness)?;
        for row in &jacobian {
            for &v in row {
                finite("jacobian", v)?;
            }
        }
        for &v in &steady_force {
            finite("steady_force", v)?;
        }
        Ok(Self {
            normal_load,
            speed,
            normal_stiffness,
            jacobian,
            steady_force,
        })
    }
}
