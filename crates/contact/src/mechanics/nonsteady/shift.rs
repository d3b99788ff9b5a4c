//! `H(s)` of [`NonsteadyContact`]: the cells' march and the shift flexibility's loop.
//!
//! **Two flexibilities.** FASTSIM's rolling flexibility `L_i` (Kalker's `C_ii`) gives the steady
//! slopes, but a uniform tangential shift of the patch is softer: Mindlin's `1/k_i`
//! ([`super::model::shift_stiffness`]) against FASTSIM's `L_i/S` for a uniform traction
//! (`S = πab`). The excess compliance `C_i = 1/k_i − L_i/S = ρ_i L_i/S` (`ρ_i = r_i − 1`) is a
//! *uniform* displacement of the patch, `e = C F` — what Mindlin's stiffness is by definition —
//! so its material difference over a step, `C (F(t) − F(t − Δt))`, is the same in every cell and
//! enters every trial traction as `−(ρ_i/S)(1 − z) F_i` (`1 − z^{1/2}` for a strip's first,
//! half step).
//!
//! **The march and the loop.** With it, no cell feeds back on itself: the march from the
//! leading edge gives the force's response `T_c` to the creepages and `T_u` to a uniform
//! trial offset `u`, both polynomials in `ζ = e^{−sΔt/2}` (the creepages also through the step
//! average `φ`), and the loop closes once through the total force: `u = −D y`,
//! `D = diag(ρ_i N/S)`, `(I + D T_u) u = −D T_c c`, a 2 × 2 solve per `s`. `H`'s poles are the
//! zeros of `det(I + D T_u)`, a polynomial in `ζ`: the right half-plane is `|ζ| < 1`, and
//! [`NonsteadyContact::right_half_plane_zeros`] counts them by the winding along `|ζ| = 1`.
//!
//! A per-cell reading of the same excess (`ρ Δt ∂p/∂t` on each cell's own traction, session 6)
//! gave each slipping cell with a falling μ a pole in the right half-plane at the grid's scale
//! (600–1660 on the Case 1 state): a semi-discrete model that cannot be marched in time. The
//! uniform reading has none there (`tests/mechanics_nonsteady.rs`) and the same accuracy
//! against CONTACT (docs/mechanics.md).

use super::model::{NonsteadyContact, step_average};
use num_complex::Complex64 as C64;
use std::f64::consts::PI;

const ZERO: C64 = C64::new(0.0, 0.0);
const ONE: C64 = C64::new(1.0, 0.0);

impl NonsteadyContact {
    /// `D = diag(ρ_i N/S)` (Pa per unit `F/N`), times `scale` (1: the model; checks only).
    pub(super) fn shift_gain(&self, scale: f64) -> [f64; 2] {
        let [a, b] = self.semi_axes();
        let k = self.normal_force() / (PI * a * b) * scale;
        [(self.ratio[0] - 1.0) * k, (self.ratio[1] - 1.0) * k]
    }

    /// The march's responses `y[out][in]` of `F/N` to the creepages (`in` 0..3, unless
    /// `offsets_only`) and to the uniform offsets `u_x, u_y` (`in` 3, 4; Pa).
    fn responses(&self, s: C64, offsets_only: bool) -> [[C64; 5]; 3] {
        let uf = s * self.dt;
        let uh = uf * 0.5;
        let (zf, zh) = ((-uf).exp(), (-uh).exp());
        let (pf, ph) = (step_average(uf), step_average(uh));
        let k0 = if offsets_only { 3 } else { 0 };
        let mut y = [[ZERO; 5]; 3];
        let mut t = [[ZERO; 5]; 3]; // ∂X/∂input of the current cell, X = (p_x, p_y, μ)
        for c in &self.cells {
            let (phi, w) = if c.first {
                (ph, ONE - zh)
            } else {
                (pf, ONE - zf)
            };
            let mut q = [[ZERO; 5]; 3];
            for k in k0..5 {
                for r in 0..3 {
                    let tr = if c.first { ZERO } else { zf * t[r][k] };
                    let inp = match (r, k) {
                        (0 | 1, 0..=2) => phi * c.input[r][k],
                        (0 | 1, _) if k - 3 == r => w,
                        _ => ZERO,
                    };
                    q[r][k] = tr + inp;
                }
            }
            let j = &c.jac;
            for k in k0..5 {
                for r in 0..3 {
                    t[r][k] = q[0][k] * j[r][0] + q[1][k] * j[r][1] + q[2][k] * j[r][2];
                }
                y[0][k] += t[0][k] * c.out[0];
                y[1][k] += t[1][k] * c.out[0];
                y[2][k] += t[1][k] * c.out[1] + t[0][k] * c.out[2];
            }
        }
        y
    }

    /// `H(s) = ∂(F/N)/∂c` at complex `s` (1/s), `[output][input]`: outputs `[Fx, Fy, Mz]/N`
    /// (-, -, m), inputs `[ξ, η, φ]` (-, -, 1/m).
    pub fn transfer(&self, s: C64) -> [[C64; 3]; 3] {
        let y = self.responses(s, false);
        let d = self.shift_gain(1.0);
        let m = [
            [ONE + d[0] * y[0][3], d[0] * y[0][4]],
            [d[1] * y[1][3], ONE + d[1] * y[1][4]],
        ];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let mut h = [[ZERO; 3]; 3];
        for c in 0..3 {
            let r = [-d[0] * y[0][c], -d[1] * y[1][c]];
            let u = [
                (m[1][1] * r[0] - m[0][1] * r[1]) / det,
                (-m[1][0] * r[0] + m[0][0] * r[1]) / det,
            ];
            for o in 0..3 {
                h[o][c] = y[o][c] + y[o][3] * u[0] + y[o][4] * u[1];
            }
        }
        h
    }

    /// `det(I + D T_u(s))` with the shift compliance times `scale`: its zeros are `H`'s poles.
    pub fn loop_determinant(&self, s: C64, scale: f64) -> C64 {
        let y = self.responses(s, true);
        let d = self.shift_gain(scale);
        (ONE + d[0] * y[0][3]) * (ONE + d[1] * y[1][4]) - d[0] * y[0][4] * d[1] * y[1][3]
    }

    /// The number of `H`'s poles in the right half-plane with the shift compliance times
    /// `scale` (1: the model): the winding of [`Self::loop_determinant`] along `|ζ| = 1`
    /// (`s = iω`, `ω ∈ [0, 4π/Δt)`), sampled at `samples` points (`ζ` turns clockwise as `ω`
    /// grows, so each zero inside winds −1).
    pub fn right_half_plane_zeros(&self, scale: f64, samples: usize) -> i64 {
        let mut prev = self.loop_determinant(ZERO, scale);
        let mut total = 0.0;
        for k in 1..=samples {
            let w = 4.0 * PI / self.dt * k as f64 / samples as f64;
            let d = self.loop_determinant(C64::new(0.0, w), scale);
            total += (d / prev).arg();
            prev = d;
        }
        (-total / (2.0 * PI)).round() as i64
    }
}

impl NonsteadyContact {
    /// Refuse a model with poles in the right half-plane (marched in time it would diverge
    /// on its own): none are known with the uniform shift term, the check keeps it so.
    pub fn check_marchable(&self) -> crate::error::Result<()> {
        // the determinant is a polynomial of degree ≈ 2 n_x in ζ: 8 samples per degree
        let nx = (2.0 * self.semi_axes()[0] / self.cell().0).ceil() as usize;
        let n = self.right_half_plane_zeros(1.0, 16 * nx.max(8));
        if n == 0 {
            return Ok(());
        }
        Err(crate::error::Error::input(
            "contact_dynamics",
            format!(
                "the non-steady contact has {n} pole(s) in the right half-plane at this state: \
                 it cannot be marched in time"
            ),
        ))
    }
}
