//! Non-steady (transient) rolling, as CONTACT's `T = 2`: the patch rolls `dq` per step
//! (`dt = dq/V`), and each step's traction is solved against the previous step's surface
//! displacement difference at the same material point, `dq` upstream:
//! `s_I = w_I + (u_I(t) − u_prev(x_I + dq))/dq`, `u = A p`, `u_prev(x_I + dq) = Σ_J A(x_I + dq − x_J) p_prev,J`
//! (the exact displacement of the previous piecewise-constant traction at the shifted point,
//! so any `dq`, not only `dx`). The unknown's operator is `A/dq`; the previous step is a known
//! slip. The same Newton–GMRES solver as steady rolling ([`super::tangential`]) applies.
//! The steady state of this stepping (creepages held) solves the steady problem with the
//! kernel `(A(k) − A(k·dx + dq))/dq`, which for `dq = dx` is CONTACT's `T = 3` operator.
//!
//! CONTACT's leading-edge correction (`facdt`, `m_leadedge`) is inactive for `dq ≤ dx` with
//! its default fixed edge position one `dx` ahead of the last interior element, so it is
//! not modelled.

use super::convolution::{Convolver, Spectrum, invert2};
use super::grid::Grid;
use super::influence::{InfluenceTable, coefficients};
use super::memory::FrictionMemory;
use super::solver::ExactSolver;
use super::tangential::{
    Extra, LocalFriction, Memory, RollingKernel, TangentialOptions, TangentialSolution,
    solve_tangential_with,
};
use crate::error::{Error, Result, positive};
use crate::mechanics::hertz::poisson_check;
use crate::mechanics::patch::Patch;
use rustfft::num_complex::Complex64;

/// The kernels of one grid and step: `A/dq` (the step's own traction), `A_s/dq` with
/// `A_s(k) = A(k·dx + dq)` (the previous traction at the shifted point), and the steady
/// operator `(A − A_s)/dq`.
#[derive(Debug, Clone)]
pub(crate) struct StepKernels {
    pub current: RollingKernel,
    pub shifted: RollingKernel,
    pub steady: RollingKernel,
    /// The periodic inverse of `A/dq` (xx, xy, yy): `dq A⁻¹`, for the adhesion preconditioner.
    pub inverse: [Spectrum; 3],
}

/// One patch prepared for transient rolling and its frequency response: grid, pressure,
/// kernels and FFT plans, the iteration options of the [`ExactSolver`] it came from.
#[derive(Debug, Clone)]
pub struct TransientSetup {
    pub grid: Grid,
    /// Pressure per element (Pa).
    pub pressure: Vec<f64>,
    pub normal_force: f64,
    /// Rolled distance per step (m) and rolling speed (m/s).
    pub dq: f64,
    pub speed: f64,
    /// The contact length `2a` (m) that sets the time route's step count: the Hertzian
    /// `2a`, or the contact's extent on the grid for a gap.
    pub length: f64,
    pub(crate) options: TangentialOptions,
    pub(crate) conv: Convolver,
    pub(crate) k: StepKernels,
}

/// The friction of a transient solve: the element law and, optionally, CONTACT's memory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransientFriction {
    pub law: LocalFriction,
    pub memory: Option<FrictionMemory>,
}

impl TransientFriction {
    pub fn new(law: LocalFriction, memory: Option<FrictionMemory>) -> Self {
        Self { law, memory }
    }
    /// The reference `μ0 = μ(0)` that normalises H.
    pub fn mu0(&self) -> f64 {
        self.law.mu_static()
    }
}

impl TransientSetup {
    /// The Hertzian patch of `solver` (its grid and cached normal solution), rolling at
    /// `speed` (m/s) by `dq` per step (m; `None`: `dq = dx`, CONTACT's default; else in
    /// `(0, dx]`).
    pub fn hertz(solver: &ExactSolver, patch: &Patch, speed: f64, dq: Option<f64>) -> Result<Self> {
        let (grid, normal) = solver.normal_of(patch)?;
        let mut s = Self::build(
            grid,
            normal.pressure,
            patch.normal_force,
            patch.shear_modulus,
            patch.poisson,
            speed,
            dq,
            solver.options(),
        )?;
        s.length = 2.0 * patch.a;
        Ok(s)
    }

    /// Any gap `h` (m) at the element centres of `grid` (as [`ExactSolver::solve_gap`]).
    #[allow(clippy::too_many_arguments)]
    pub fn gap(
        solver: &ExactSolver,
        grid: &Grid,
        gap: &[f64],
        normal_force: f64,
        shear_modulus: f64,
        poisson: f64,
        speed: f64,
        dq: Option<f64>,
    ) -> Result<Self> {
        let normal =
            ExactSolver::solve_normal_gap(grid, gap, normal_force, shear_modulus, poisson)?;
        Self::build(
            *grid,
            normal.pressure,
            normal_force,
            shear_modulus,
            poisson,
            speed,
            dq,
            solver.options(),
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn build(
        grid: Grid,
        pressure: Vec<f64>,
        normal_force: f64,
        g: f64,
        nu: f64,
        speed: f64,
        dq: Option<f64>,
        options: TangentialOptions,
    ) -> Result<Self> {
        positive("speed", speed)?;
        positive("shear_modulus", g)?;
        poisson_check("poisson", nu)?;
        let (dx, dy) = (grid.dx, grid.dy);
        let dq = dq.unwrap_or(dx);
        if !(dq.is_finite() && dq > 0.0 && dq <= dx * (1.0 + 1e-12)) {
            return Err(Error::input(
                "dq",
                format!("must be in (0, dx = {dx:e} m], got {dq}"),
            ));
        }
        let mut conv = Convolver::new(grid.nx, grid.ny);
        let table = InfluenceTable::new(grid.nx, grid.ny, dx, dy, g, nu);
        let a = |kx: i64, ky: i64| table.get(kx, ky);
        let on_grid = (dq - dx).abs() <= 1e-12 * dx;
        let a_s = |kx: i64, ky: i64| {
            if on_grid {
                table.get(kx + 1, ky)
            } else {
                coefficients(kx as f64 * dx + dq, ky as f64 * dy, dx, dy, g, nu)
            }
        };
        let part = |v: [f64; 4]| [v[1] / dq, v[2] / dq, v[3] / dq];
        let current = RollingKernel::from_kernel(&mut conv, |x, y| part(a(x, y)));
        let shifted = RollingKernel::from_kernel(&mut conv, |x, y| part(a_s(x, y)));
        let steady = RollingKernel::from_kernel(&mut conv, |x, y| {
            let (u, v) = (a(x, y), a_s(x, y));
            part([0.0, u[1] - v[1], u[2] - v[2], u[3] - v[3]])
        });
        let inverse = invert2(&conv, &current.bxx, &current.bxy, &current.byy);
        let mut s = Self {
            length: 0.0,
            grid,
            pressure,
            normal_force,
            dq,
            speed,
            options,
            conv,
            k: StepKernels {
                current,
                shifted,
                steady,
                inverse,
            },
        };
        s.length = s.contact_length();
        Ok(s)
    }

    /// The contact's extent along `x` (m): elements in contact, first to last column.
    pub fn contact_length(&self) -> f64 {
        let nx = self.grid.nx;
        let cols = self.pressure.iter().enumerate().filter(|(_, p)| **p > 0.0);
        let (lo, hi) = cols.fold((usize::MAX, 0), |(lo, hi), (m, _)| {
            (lo.min(m % nx), hi.max(m % nx))
        });
        if lo > hi {
            0.0
        } else {
            (hi - lo + 1) as f64 * self.grid.dx
        }
    }

    /// Time step `dq/V` (s).
    pub fn dt(&self) -> f64 {
        self.dq / self.speed
    }

    fn memory_step(&self, friction: &TransientFriction) -> Result<Option<(f64, f64)>> {
        let Some(mem) = friction.memory else {
            return Ok(None);
        };
        if (self.dq - self.grid.dx).abs() > 1e-9 * self.grid.dx {
            return Err(Error::input(
                "dq",
                "friction memory needs dq = dx (the material point's previous element)",
            ));
        }
        Ok(Some(mem.step(self.dq, self.speed)))
    }

    /// The steady state of the stepping at constant creepages `[ξ, η, φ]` (for `dq = dx`
    /// CONTACT's `T = 3`); with memory, μ marched from the leading edge.
    pub fn steady(
        &mut self,
        creepage: [f64; 3],
        friction: &TransientFriction,
    ) -> Result<TangentialSolution> {
        crate::mechanics::creep::check_creepage(creepage)?;
        let memory = match self.memory_step(friction)? {
            None => Memory::None,
            Some((c, t0)) => Memory::Steady { c, t0 },
        };
        let mut out = TangentialSolution::default();
        solve_tangential_with(
            &self.grid,
            &self.pressure,
            &self.k.steady,
            &mut self.conv,
            creepage,
            &friction.law,
            &self.options,
            &Extra {
                known: None,
                memory,
            },
            &mut out,
        )?;
        Ok(out)
    }

    /// One transient step from `prev` (the previous step, or a steady state) at the creepages
    /// of this step (for a step-averaged input, their mean over the step).
    pub fn step(
        &mut self,
        prev: &TangentialSolution,
        creepage: [f64; 3],
        friction: &TransientFriction,
    ) -> Result<TangentialSolution> {
        crate::mechanics::creep::check_creepage(creepage)?;
        let n = self.grid.len();
        if prev.px.len() != n || prev.py.len() != n {
            return Err(Error::input("prev", "traction of another grid"));
        }
        let (mut kx, mut ky) = (vec![0.0; n], vec![0.0; n]);
        let s = &self.k.shifted;
        self.conv.apply2(
            &s.bxx, &s.bxy, &s.bxy, &s.byy, &prev.px, &prev.py, &mut kx, &mut ky,
        );
        kx.iter_mut().chain(ky.iter_mut()).for_each(|v| *v = -*v);
        let mstep = self.memory_step(friction)?;
        let mu_prev: Vec<f64>;
        let memory = match mstep {
            None => Memory::None,
            Some((c, t0)) => {
                // the material point was one element upstream; the grid's leading column
                // takes fresh material at the static μ
                let nx = self.grid.nx;
                let mu_s = friction.law.mu_static();
                mu_prev = (0..n)
                    .map(|m| {
                        if m % nx + 1 == nx || prev.mu.len() != n {
                            mu_s
                        } else {
                            prev.mu[m + 1]
                        }
                    })
                    .collect();
                Memory::Previous {
                    mu_prev: &mu_prev,
                    c,
                    t0,
                }
            }
        };
        let mut out = TangentialSolution {
            px: prev.px.clone(),
            py: prev.py.clone(),
            ..Default::default()
        };
        solve_tangential_with(
            &self.grid,
            &self.pressure,
            &self.k.current,
            &mut self.conv,
            creepage,
            &friction.law,
            &self.options,
            &Extra {
                known: Some((&kx, &ky)),
                memory,
            },
            &mut out,
        )?;
        Ok(out)
    }
}

/// The response to one harmonic input by time stepping, fitted as the reference README.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicFit {
    /// `H` of `[Fx, Fy, Mz]/(μ0 N)` per unit complex input amplitude.
    pub h: [Complex64; 3],
    /// Largest deviation of the hold steps' forces from the steady forces, over μ0 N.
    pub hold_dev: f64,
    /// rms fit residual relative to `|H| δ` (of Fx, Fy).
    pub fit_residual: f64,
    /// Perturbation steps.
    pub steps: usize,
}

/// Route (a): roll `hold` steps at `creepage`, then perturb input `input` (0 ξ, 1 η, 2 φ in
/// 1/m) as `c0 + δ sin ωt`, step-averaged (`(cos ωt_{k−1} − cos ωt_k)/(ω dt)`: the exact
/// rigid shift over the step), for enough steps to roll `2a + 3 V/f`
/// ([`TransientSetup::length`] for `2a`), and fit `F0 + A cos ωt + B sin ωt` over the last two periods: `H = (B + iA)/δ`.
pub fn harmonic_response(
    setup: &mut TransientSetup,
    creepage: [f64; 3],
    friction: &TransientFriction,
    input: usize,
    frequency: f64,
    delta: f64,
    hold: usize,
) -> Result<HarmonicFit> {
    if input > 2 {
        return Err(Error::input("input", "must be 0 (xi), 1 (eta) or 2 (phi)"));
    }
    positive("frequency", frequency)?;
    positive("delta", delta)?;
    let scale = friction.mu0() * setup.normal_force;
    let steady = setup.steady(creepage, friction)?;
    let f0 = steady.force;
    let mut prev = steady;
    let mut hold_dev = 0.0_f64;
    for _ in 0..hold {
        prev = setup.step(&prev, creepage, friction)?;
        for c in 0..3 {
            let r = if c == 2 { setup.grid.x_half } else { 1.0 };
            hold_dev = hold_dev.max((prev.force[c] - f0[c]).abs() / (scale * r));
        }
    }
    let (dt, w) = (setup.dt(), 2.0 * std::f64::consts::PI * frequency);
    let length = setup.length + 3.0 * setup.speed / frequency;
    let steps = (length / setup.dq).ceil() as usize;
    let mut rows = Vec::with_capacity(steps);
    for k in 1..=steps {
        let (t0, t1) = ((k - 1) as f64 * dt, k as f64 * dt);
        let mut c = creepage;
        c[input] += delta * ((w * t0).cos() - (w * t1).cos()) / (w * dt);
        prev = setup.step(&prev, c, friction)?;
        rows.push((t1, prev.force));
    }
    // least squares over the last two periods
    let t_end = steps as f64 * dt;
    let fit: Vec<_> = rows
        .iter()
        .filter(|(t, _)| *t >= t_end - 2.0 / frequency - 1e-12 * t_end)
        .collect();
    let mut h = [Complex64::new(0.0, 0.0); 3];
    let mut res2 = 0.0;
    let mut amp2 = 0.0;
    for c in 0..3 {
        let mut m = [[0.0; 3]; 3];
        let mut r = [0.0; 3];
        for (t, f) in &fit {
            let b = [1.0, (w * t).cos(), (w * t).sin()];
            for i in 0..3 {
                r[i] += b[i] * f[c];
                for j in 0..3 {
                    m[i][j] += b[i] * b[j];
                }
            }
        }
        let x = solve3(m, r).ok_or_else(|| Error::input("frequency", "too few steps to fit"))?;
        h[c] = Complex64::new(x[2], x[1]) / (delta * scale);
        if c < 2 {
            for (t, f) in &fit {
                let e = f[c] - (x[0] + x[1] * (w * t).cos() + x[2] * (w * t).sin());
                res2 += e * e;
            }
            amp2 += 0.5 * (x[1] * x[1] + x[2] * x[2]) * fit.len() as f64;
        }
    }
    Ok(HarmonicFit {
        h,
        hold_dev,
        fit_residual: (res2 / amp2.max(f64::MIN_POSITIVE)).sqrt(),
        steps,
    })
}

/// 3 × 3 solve by Cramer's rule (the fit's normal equations are well conditioned).
fn solve3(m: [[f64; 3]; 3], r: [f64; 3]) -> Option<[f64; 3]> {
    let det = |a: [[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let d = det(m);
    if d.abs() < 1e-300 || !d.is_finite() {
        return None;
    }
    let mut x = [0.0; 3];
    for (c, xc) in x.iter_mut().enumerate() {
        let mut a = m;
        for i in 0..3 {
            a[i][c] = r[i];
        }
        *xc = det(a) / d;
    }
    Some(x)
}
