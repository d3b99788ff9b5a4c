//! The non-steady contact marched in time, nonlinear: the time domain's contact
//! (`crates/transient`), carrying its traction and friction memory from step to step.
//!
//! One step is the material's travel through one cell (`Δt = dx/V`, CONTACT's transient
//! rolling with `DQ = DX`): cell `k` at `t_n` holds the material that was in cell `k − 1` at
//! `t_{n−1}`, plus the rigid slip of the step at the step's mean creepage (trapezoidal, the
//! time-domain form of [`super::step_average`]; the leading cell's material entered half a
//! step ago: `(c_{n−1} + 3c_n)/4`). The shift flexibility's term `ρ Δt ∂p/∂t` of
//! [`super::model`] at a fixed point of the patch is the second-order backward difference
//! `ρ (3p_n − 4p_{n−1} + p_{n−2})/2`, so the cell's equation `p = C(p_t − ρ(…), μ_up)`
//! (`C` the cell's steady map, [`super::cell`]) is implicit in `p`; it is solved by Newton
//! with the cell's Jacobian. Linearised, one step is the transfer of [`super::model`] with
//! `sΔt` replaced by its second-order discrete forms: the two agree to `O((ωΔt)²)`
//! (`crates/transient/tests/nonsteady.rs` measures it on the closed-loop growth rate).

use super::cell::{Cell, CellParams, solve_cell};
use super::model::NonsteadyContact;
use crate::error::{Error, Result};

/// Traction (Pa) and μ of every cell at the last two times (`p`, `mu` at `t_n`; `p_old` at
/// `t_{n−1}`), in the order of [`NonsteadyContact`]'s cells.
#[derive(Debug, Clone, PartialEq)]
pub struct MarchState {
    p: Vec<[f64; 2]>,
    p_old: Vec<[f64; 2]>,
    mu: Vec<f64>,
    /// The creepage `[ξ, η, φ]` at `t_n`.
    creepage: [f64; 3],
}

impl MarchState {
    pub fn creepage(&self) -> [f64; 3] {
        self.creepage
    }
}

impl NonsteadyContact {
    /// Refuse a model with a pole in the right half-plane ([`NonsteadyContact::unstable_poles`]):
    /// marched in time it diverges at the grid's own rate.
    pub fn check_marchable(&self) -> Result<()> {
        let p = self.unstable_poles();
        match p.first() {
            None => Ok(()),
            Some(s) => Err(Error::input(
                "contact_dynamics",
                format!(
                    "the fast non-steady contact has {} unstable pole(s) at this state (fastest s = {:.3e} 1/s, \
                     at the grid's scale): slipping cells whose traction falls as the slip grows (a falling μ), \
                     with the shift flexibility's rate term, diverge on their own; it cannot be marched in time. \
                     Constant friction, or the quasi-static contact (contact_dynamics = \"steady\"), can",
                    p.len(),
                    s.re
                ),
            )),
        }
    }

    /// The steady state, as history: the march from it at the steady creepage stays there.
    pub fn steady_state(&self) -> MarchState {
        let p: Vec<[f64; 2]> = self.cells.iter().map(|c| c.p).collect();
        MarchState {
            p_old: p.clone(),
            p,
            mu: self.cells.iter().map(|c| c.mu).collect(),
            creepage: self.creepage(),
        }
    }

    /// One step of `Δt = dx/V` from `state` (at `t_n`) to the creepage `creepage` at
    /// `t_{n+1}`, written into `next`; returns `[Fx, Fy, Mz]/N` (-, -, m) at `t_{n+1}`.
    pub fn march(
        &self,
        state: &MarchState,
        creepage: [f64; 3],
        next: &mut MarchState,
    ) -> Result<[f64; 3]> {
        let n = self.cells.len();
        if state.p.len() != n {
            return Err(Error::input("state", "a march state of another contact"));
        }
        next.p.resize(n, [0.0; 2]);
        next.p_old.resize(n, [0.0; 2]);
        next.mu.resize(n, 0.0);
        next.creepage = creepage;
        let par = self.cell_params();
        let mu_lead = par.law.mu_static();
        let c0 = state.creepage;
        let mean_full: [f64; 3] = std::array::from_fn(|k| 0.5 * (c0[k] + creepage[k]));
        let mean_lead: [f64; 3] = std::array::from_fn(|k| 0.25 * (c0[k] + 3.0 * creepage[k]));
        let mut f = [0.0; 3];
        for (i, c) in self.cells.iter().enumerate() {
            let (cm, up, mu_up, half) = if c.first {
                (&mean_lead, [0.0; 2], mu_lead, 0.5)
            } else {
                (&mean_full, state.p[i - 1], state.mu[i - 1], 1.0)
            };
            let rho = [half * (self.ratio[0] - 1.0), half * (self.ratio[1] - 1.0)];
            let pt = [
                up[0] + c.input[0][0] * cm[0] + c.input[0][1] * cm[1] + c.input[0][2] * cm[2],
                up[1] + c.input[1][0] * cm[0] + c.input[1][1] * cm[1] + c.input[1][2] * cm[2],
            ];
            // p = C(b − 1.5 ρ p), b = p_t + ρ (2 p_{n} − ½ p_{n−1}) of this cell
            let (p1, p2) = (state.p[i], state.p_old[i]);
            let b = [
                pt[0] + rho[0] * (2.0 * p1[0] - 0.5 * p2[0]),
                pt[1] + rho[1] * (2.0 * p1[1] - 0.5 * p2[1]),
            ];
            let s = solve_implicit(&par, c.h, c.pn, b, rho, mu_up, p1).ok_or_else(|| {
                Error::Convergence {
                    what: "non-steady contact cell".into(),
                    iterations: MAX_ITER,
                    residual: f64::NAN,
                    detail: format!("cell {i} of {n}: the traction did not converge"),
                }
            })??;
            next.p[i] = s.p;
            next.p_old[i] = p1;
            next.mu[i] = s.mu;
            f[0] += c.out[0] * s.p[0];
            f[1] += c.out[0] * s.p[1];
            f[2] += c.out[1] * s.p[1] + c.out[2] * s.p[0];
        }
        Ok(f)
    }
}

const MAX_ITER: usize = 60;

/// `p = C(b − 1.5 ρ∘p, μ_up)`: the adhering solution if it adheres (closed form), else Newton
/// with the cell's Jacobian (`J = I + 1.5 A_pp diag ρ`) and a backtracking line search on the
/// residual (the map has a kink where the cell starts to slip). `None`: not converged.
fn solve_implicit(
    par: &CellParams,
    h: f64,
    pn: f64,
    b: [f64; 2],
    rho: [f64; 2],
    mu_up: f64,
    start: [f64; 2],
) -> Option<Result<Cell>> {
    let q_of = |p: [f64; 2]| [b[0] - 1.5 * rho[0] * p[0], b[1] - 1.5 * rho[1] * p[1]];
    let stick = [b[0] / (1.0 + 1.5 * rho[0]), b[1] / (1.0 + 1.5 * rho[1])];
    match solve_cell(par, h, pn, q_of(stick), mu_up, false) {
        Ok(s) if !s.slip => return Some(Ok(s)),
        Err(e) => return Some(Err(e)),
        _ => {}
    }
    let scale = (pn * par.law.mu_static()).max(1e-300);
    let tol = 1e-12 * scale;
    let eval = |p: [f64; 2]| -> Result<(Cell, [f64; 2], f64)> {
        let s = solve_cell(par, h, pn, q_of(p), mu_up, false)?;
        let r = [p[0] - s.p[0], p[1] - s.p[1]];
        Ok((s, r, r[0].hypot(r[1])))
    };
    let mut p = start;
    let (mut s, mut r, mut nr) = match eval(p) {
        Ok(v) => v,
        Err(e) => return Some(Err(e)),
    };
    for _ in 0..MAX_ITER {
        if nr <= tol {
            return Some(Ok(s));
        }
        let j = &s.jac;
        let m = [
            [1.0 + 1.5 * j[0][0] * rho[0], 1.5 * j[0][1] * rho[1]],
            [1.5 * j[1][0] * rho[0], 1.0 + 1.5 * j[1][1] * rho[1]],
        ];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let d = [
            (m[1][1] * r[0] - m[0][1] * r[1]) / det,
            (-m[1][0] * r[0] + m[0][0] * r[1]) / det,
        ];
        let mut t = 1.0;
        loop {
            let pn_ = [p[0] - t * d[0], p[1] - t * d[1]];
            let (s2, r2, n2) = match eval(pn_) {
                Ok(v) => v,
                Err(e) => return Some(Err(e)),
            };
            if n2 < nr || t < 1e-4 {
                (p, s, r, nr) = (pn_, s2, r2, n2);
                break;
            }
            t *= 0.5;
        }
    }
    (nr <= 1e3 * tol).then_some(Ok(s))
}
