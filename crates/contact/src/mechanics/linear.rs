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
    /// The same Jacobian with the friction coefficient held at the state's value (`λ = 0`
    /// in eq. (1): the law without its falling part `∂F/∂μ · ∇μ`), where the linearisation
    /// knows it; the mechanism test of `stability::mechanism` compares the two. `None` for a
    /// contact given as bare numbers.
    pub constant_friction_jacobian: Option<[[f64; 3]; 3]>,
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
            constant_friction_jacobian: None,
        })
    }

    /// With the constant-friction Jacobian (same layout and normalisation as `jacobian`).
    pub fn with_constant_friction_jacobian(mut self, jacobian: [[f64; 3]; 3]) -> Result<Self> {
        for row in &jacobian {
            for &v in row {
                finite("constant_friction_jacobian", v)?;
            }
        }
        self.constant_friction_jacobian = Some(jacobian);
        Ok(self)
    }

    /// The constant-friction Jacobian: the one given, or, for a contact given as bare
    /// numbers, `J` less the positive part of the symmetric part of its (ξ, η) block (the
    /// directions in which the law feeds energy in; a constant-μ law's creep block is
    /// dissipative). That is exact for the isotropic sliding law, whose falling part
    /// `−μ′γ̂γ̂ᵀ` is its only positive part; otherwise an estimate.
    pub fn constant_friction(&self) -> [[f64; 3]; 3] {
        if let Some(j) = self.constant_friction_jacobian {
            return j;
        }
        let mut j = self.jacobian;
        let (a, d) = (j[0][0], j[1][1]);
        let b = 0.5 * (j[0][1] + j[1][0]);
        if b == 0.0 {
            j[0][0] -= a.max(0.0);
            j[1][1] -= d.max(0.0);
            return j;
        }
        // eigenvalues of [[a, b], [b, d]], eigenvector (b, λ − a) (non-zero for b ≠ 0)
        let (m, r) = (0.5 * (a + d), (0.25 * (a - d) * (a - d) + b * b).sqrt());
        for lam in [m + r, m - r].into_iter().filter(|&l| l > 0.0) {
            let v = [b, lam - a];
            let n2 = v[0] * v[0] + v[1] * v[1];
            for p in 0..2 {
                for q in 0..2 {
                    j[p][q] -= lam * v[p] * v[q] / n2;
                }
            }
        }
        j
    }
}
