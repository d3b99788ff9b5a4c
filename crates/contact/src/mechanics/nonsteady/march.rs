//! The non-steady contact marched in time, nonlinear: the time domain's contact
//! (`crates/transient`), carrying its traction and friction memory from step to step.
//!
//! One step is the material's travel through one cell (`Δt = dx/V`, CONTACT's transient
//! rolling with `DQ = DX`): cell `k` at `t_n` holds the material that was in cell `k − 1` at
//! `t_{n−1}`, plus the rigid slip of the step at the step's mean creepage (trapezoidal, the
//! time-domain form of [`super::step_average`]; the leading cell's material entered half a
//! step ago: `(c_{n−1} + 3c_n)/4`), plus the shift flexibility's uniform term of
//! [`super::shift`], `−(ρ_i/S)(F_i(t_n) − F_i(t_{n−1}))` (half of it in a strip's first cell).
//! That term depends on the step's own force: the two unknowns `F_x, F_y` are solved by Newton
//! with the march's response to a uniform offset, measured once at the steady state.
//! Linearised, one step is the transfer of [`super::shift`] with `φ(sΔt)` and `1 − e^{−sΔt/2}`
//! replaced by their second-order discrete forms: the two agree to `O((ωΔt)²)`
//! (`tests/mechanics_nonsteady.rs`).

use super::cell::solve_cell;
use super::model::NonsteadyContact;
use crate::error::{Error, Result};

/// Traction (Pa) and μ of every cell at `t_n` (in the order of [`NonsteadyContact`]'s cells),
/// the creepage and `[Fx, Fy, Mz]/N` there, and the march's response to a uniform offset.
#[derive(Debug, Clone, PartialEq)]
pub struct MarchState {
    p: Vec<[f64; 2]>,
    mu: Vec<f64>,
    creepage: [f64; 3],
    force: [f64; 3],
    /// `∂(F_x, F_y)/N / ∂(u_x, u_y)` (1/Pa) of one step from the steady state.
    offset: [[f64; 2]; 2],
}

impl MarchState {
    pub fn creepage(&self) -> [f64; 3] {
        self.creepage
    }

    /// `[Fx, Fy, Mz]/N` at `t_n`.
    pub fn force(&self) -> [f64; 3] {
        self.force
    }
}

const MAX_ITER: usize = 40;

impl NonsteadyContact {
    /// The uniform offset (Pa) of the central differences of the march's response to it:
    /// 1e-7 of the mean pressure.
    fn offset_step(&self) -> f64 {
        1e-7 * self.normal_force()
            / (std::f64::consts::PI * self.semi_axes().iter().product::<f64>())
    }

    /// The steady state, as history: the march from it at the steady creepage stays there.
    pub fn steady_state(&self) -> Result<MarchState> {
        let mut st = MarchState {
            p: self.cells.iter().map(|c| c.p).collect(),
            mu: self.cells.iter().map(|c| c.mu).collect(),
            creepage: self.creepage(),
            force: self.force().map(|f| f / self.normal_force()),
            offset: [[0.0; 2]; 2],
        };
        let mut next = st.clone();
        let eps = self.offset_step();
        for i in 0..2 {
            let mut u = [0.0; 2];
            u[i] = eps;
            let fp = self.sweep(&st, st.creepage, u, &mut next)?;
            u[i] = -eps;
            let fm = self.sweep(&st, st.creepage, u, &mut next)?;
            for o in 0..2 {
                st.offset[o][i] = (fp[o] - fm[o]) / (2.0 * eps);
            }
        }
        Ok(st)
    }

    /// One step of `Δt = dx/V` from `state` (at `t_n`) to the creepage `creepage` at
    /// `t_{n+1}`, written into `next`; returns `[Fx, Fy, Mz]/N` (-, -, m) at `t_{n+1}`.
    pub fn march(
        &self,
        state: &MarchState,
        creepage: [f64; 3],
        next: &mut MarchState,
    ) -> Result<[f64; 3]> {
        if state.p.len() != self.cells.len() {
            return Err(Error::input("state", "a march state of another contact"));
        }
        let d = self.shift_gain(1.0);
        // Newton on y = F/N: u = −D (y − y_n); G(y) = y − sweep(u(y)); G' = I + T_u D, T_u the
        // march's response to a uniform offset: the steady state's first, re-measured where
        // the iteration is slow (far from the steady state more cells slip and T_u changes)
        let mut t = state.offset;
        let mut y = [state.force[0], state.force[1]];
        let tol = 1e-13 * self.cell_params().law.mu_static();
        let eps = self.offset_step();
        let (mut g_prev, mut slow) = (f64::INFINITY, false);
        for _ in 0..MAX_ITER {
            let u = [
                -d[0] * (y[0] - state.force[0]),
                -d[1] * (y[1] - state.force[1]),
            ];
            if slow {
                for i in 0..2 {
                    let (mut up, mut um) = (u, u);
                    up[i] += eps;
                    um[i] -= eps;
                    let fp = self.sweep(state, creepage, up, next)?;
                    let fm = self.sweep(state, creepage, um, next)?;
                    for o in 0..2 {
                        t[o][i] = (fp[o] - fm[o]) / (2.0 * eps);
                    }
                }
            }
            let f = self.sweep(state, creepage, u, next)?;
            let g = [y[0] - f[0], y[1] - f[1]];
            let gn = g[0].abs().max(g[1].abs());
            if gn <= tol {
                next.force = f;
                return Ok(f);
            }
            // contracting by less than 10× per step: the offset response has moved, re-measure
            slow = gn > 0.1 * g_prev;
            g_prev = gn;
            let m = [
                [1.0 + t[0][0] * d[0], t[0][1] * d[1]],
                [t[1][0] * d[0], 1.0 + t[1][1] * d[1]],
            ];
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            y[0] -= (m[1][1] * g[0] - m[0][1] * g[1]) / det;
            y[1] -= (-m[1][0] * g[0] + m[0][0] * g[1]) / det;
        }
        Err(Error::Convergence {
            what: "non-steady contact step".into(),
            iterations: MAX_ITER,
            residual: f64::NAN,
            detail: "the patch's total force and its shift did not agree".into(),
        })
    }

    /// The cells from the leading edge with the uniform trial offset `u` (Pa; half in a
    /// strip's first cell); `[Fx, Fy, Mz]/N`.
    fn sweep(
        &self,
        state: &MarchState,
        creepage: [f64; 3],
        u: [f64; 2],
        next: &mut MarchState,
    ) -> Result<[f64; 3]> {
        let n = self.cells.len();
        next.p.resize(n, [0.0; 2]);
        next.mu.resize(n, 0.0);
        next.creepage = creepage;
        next.offset = state.offset;
        let par = self.cell_params();
        let mu_lead = par.law.mu_static();
        let c0 = state.creepage;
        let mean_full: [f64; 3] = std::array::from_fn(|k| 0.5 * (c0[k] + creepage[k]));
        let mean_lead: [f64; 3] = std::array::from_fn(|k| 0.25 * (c0[k] + 3.0 * creepage[k]));
        let mut f = [0.0; 3];
        for (i, c) in self.cells.iter().enumerate() {
            let (cm, up, mu_up, w) = if c.first {
                (&mean_lead, [0.0; 2], mu_lead, 0.5)
            } else {
                (&mean_full, state.p[i - 1], state.mu[i - 1], 1.0)
            };
            let pt = [
                up[0]
                    + c.input[0][0] * cm[0]
                    + c.input[0][1] * cm[1]
                    + c.input[0][2] * cm[2]
                    + w * u[0],
                up[1]
                    + c.input[1][0] * cm[0]
                    + c.input[1][1] * cm[1]
                    + c.input[1][2] * cm[2]
                    + w * u[1],
            ];
            let s = solve_cell(&par, c.h, c.pn, pt, mu_up, false)?;
            next.p[i] = s.p;
            next.mu[i] = s.mu;
            f[0] += c.out[0] * s.p[0];
            f[1] += c.out[0] * s.p[1];
            f[2] += c.out[1] * s.p[1] + c.out[2] * s.p[0];
        }
        Ok(f)
    }
}
