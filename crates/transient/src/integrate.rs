//! Time integration: exact modal propagation of the linear part, the contact force linear
//! over each step (first-order hold) and solved implicitly at the end of the step.
//!
//! Per step `h`: `z⁺ = e^{λh} z + h(φ1−φ2) inp·F_n + hφ2 inp·F_{n+1}`, so the end-of-step
//! contact motion is `y = y_free + S F_{n+1}` and `F_{n+1} = G(y) − F0` is a small nonlinear
//! system (4 unknowns per contact) solved by Newton with a reused Jacobian (the linearised
//! law first; a central-difference Jacobian of the nonlinear law when the iteration slows).
//! Implicit in the contact, the step is stable however stiff the Hertz spring and the creep
//! damping; exact in the modes, it resolves every mode however high its frequency.
//!
//! A non-steady contact ([`NonlinearContact::with_nonsteady`]) carries a state: its cells
//! are one step long (`dx = V h`), the step is fixed at the largest output-aligned `h` that
//! resolves the contact as its options ask, its state advances once per accepted step.
//!
//! Step control: steps are `h_max/2^k`, aligned to the output grid. The local error is
//! estimated by the distance of the solved `F_{n+1}` from its linear extrapolation from the
//! two previous steps (`≈ F'' h²`, the curvature that the first-order hold misses); a step is
//! rejected and halved when that exceeds `tolerance` times the running amplitude of that
//! force component, and doubled when it is below a fifth of it.

use crate::contact::{DOF, NonlinearContact};
use crate::marched::Marches;
use crate::modal::{Coordinate, initial_state};
pub use crate::options::Options;
use crate::propagator::Coefficients;
use crate::result::Output;
use contact::{Error, Result};
use faer::Mat;
use faer::linalg::solvers::DenseSolveCore;
use num_complex::Complex64 as C64;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Finest step level below `h_max` (`h_max / 2^LEVELS`).
pub const LEVELS: u32 = 14;

/// Step over a force jump at the level where halving stops helping (true), or refine to the
/// finest level (false; the jump is then resolved to `h_max/2^LEVELS`).
const JUMPS_STEPPED_OVER: bool = false;

/// Memory of the error scale (s), see [`simulate`].
pub const SCALE_MEMORY: f64 = 0.01;

/// Wheel (and rail) coordinates with the contacts that close the loop.
#[derive(Debug, Clone)]
pub struct System {
    pub coords: Vec<Coordinate>,
    pub contacts: Vec<NonlinearContact>,
    /// `((wheel?, mode), |ψ|)`: norm of each mode's stacked translational contact shape.
    pub norms: Vec<((bool, usize), f64)>,
    /// Largest relative mobility error (y, z) of a fitted beam or table rail over
    /// [`crate::FIT_BAND`].
    pub rail_fit_error: Option<[f64; 2]>,
}

/// Per-step-size cache: transition coefficients, `S` (`2m × m`) and the Newton matrix.
struct Level {
    c: Coefficients,
    s: Vec<f64>,
    minv: Vec<f64>,
    jac_version: usize,
}

struct Solver<'a> {
    sys: &'a System,
    m: usize,
    /// Flattened `inp`, `out_u`, `out_v` (coordinate-major, m per coordinate).
    inp: Vec<C64>,
    out_u: Vec<C64>,
    out_v: Vec<C64>,
    weight: Vec<f64>,
    lambda: Vec<C64>,
    steady: Vec<f64>,
    /// `∂G/∂y` (`m × 2m`, row-major) and its version.
    d: Vec<f64>,
    jac_version: usize,
    evaluations: usize,
    /// The non-steady contacts' time marches.
    march: Marches,
}

impl<'a> Solver<'a> {
    fn new(sys: &'a System) -> Self {
        let m = DOF * sys.contacts.len();
        let mut s = Self {
            sys,
            m,
            inp: Vec::new(),
            out_u: Vec::new(),
            out_v: Vec::new(),
            weight: Vec::new(),
            lambda: Vec::new(),
            steady: sys.contacts.iter().flat_map(|c| c.steady_force()).collect(),
            d: vec![0.0; 2 * m * m],
            jac_version: 0,
            evaluations: 0,
            march: Marches::new(sys.contacts.len()),
        };
        for c in &sys.coords {
            s.inp.extend_from_slice(&c.inp);
            s.out_u.extend_from_slice(&c.out_u);
            s.out_v.extend_from_slice(&c.out_v);
            s.weight.push(c.weight);
            s.lambda.push(c.lambda);
        }
        for (ci, c) in sys.contacts.iter().enumerate() {
            let lj = c.linear_jacobian();
            s.set_jacobian(ci, &lj);
        }
        s
    }

    fn set_jacobian(&mut self, ci: usize, j: &[[f64; 4]; DOF]) {
        let m = self.m;
        let o = ci * DOF;
        for i in 0..DOF {
            let row = (o + i) * 2 * m;
            self.d[row + o + 2] = j[i][0];
            for (b, dof) in [0usize, 1, 3].into_iter().enumerate() {
                self.d[row + m + o + dof] = j[i][1 + b];
            }
        }
        self.jac_version += 1;
    }

    fn level(&self, h: f64) -> Level {
        let m = self.m;
        let c = Coefficients::new(&self.lambda, h);
        let mut s = vec![0.0; 2 * m * m];
        for k in 0..self.lambda.len() {
            let wq = c.q[k] * self.weight[k];
            for i in 0..m {
                let a = wq * self.inp[k * m + i];
                for j in 0..m {
                    s[j * m + i] += (self.out_u[k * m + j] * a).re;
                    s[(m + j) * m + i] += (self.out_v[k * m + j] * a).re;
                }
            }
        }
        let mut l = Level {
            c,
            s,
            minv: vec![0.0; m * m],
            jac_version: 0,
        };
        self.refresh(&mut l);
        l
    }

    /// `M⁻¹ = (I − D S)⁻¹` for the current Jacobian.
    fn refresh(&self, l: &mut Level) {
        let m = self.m;
        let mut a = Mat::<f64>::identity(m, m);
        for i in 0..m {
            for j in 0..m {
                let mut v = 0.0;
                for k in 0..2 * m {
                    v += self.d[i * 2 * m + k] * l.s[k * m + j];
                }
                a[(i, j)] -= v;
            }
        }
        let inv = a.partial_piv_lu().inverse();
        for i in 0..m {
            for j in 0..m {
                l.minv[i * m + j] = inv[(i, j)];
            }
        }
        l.jac_version = self.jac_version;
    }

    /// Contact `ci`'s force at the end of the step for the motion `u`, `v`.
    fn contact_force(&mut self, ci: usize, u: &[f64], v: &[f64]) -> Result<[f64; DOF]> {
        self.march.force(ci, &self.sys.contacts[ci], u, v)
    }

    /// `G(y) − F0` for stacked `y = [u; v]`.
    fn residual_force(&mut self, y: &[f64], out: &mut [f64]) -> Result<()> {
        let m = self.m;
        for ci in 0..self.sys.contacts.len() {
            let o = ci * DOF;
            let f = self.contact_force(ci, &y[o..o + DOF], &y[m + o..m + o + DOF])?;
            for i in 0..DOF {
                out[o + i] = f[i] - self.steady[o + i];
            }
        }
        self.evaluations += 1;
        Ok(())
    }

    /// Central-difference Jacobian of the nonlinear law at `y`.
    fn numeric_jacobian(&mut self, y: &[f64]) -> Result<()> {
        let m = self.m;
        for ci in 0..self.sys.contacts.len() {
            let c = &self.sys.contacts[ci];
            let o = ci * DOF;
            let v = c.speed();
            // steps: 1e-7 of the static approach, 1e-7 V (creepage 1e-7, as the linearisation)
            let cols = [
                (o + 2, 1e-7 * c.approach()),
                (m + o, 1e-7 * v),
                (m + o + 1, 1e-7 * v),
                (m + o + 3, 1e-5 * v),
            ];
            let mut j = [[0.0; 4]; DOF];
            for (b, &(idx, h)) in cols.iter().enumerate() {
                let (mut yp, mut ym) = (y.to_vec(), y.to_vec());
                yp[idx] += h;
                ym[idx] -= h;
                let fp = self.contact_force(ci, &yp[o..o + DOF], &yp[m + o..m + o + DOF])?;
                let fm = self.contact_force(ci, &ym[o..o + DOF], &ym[m + o..m + o + DOF])?;
                for i in 0..DOF {
                    j[i][b] = (fp[i] - fm[i]) / (2.0 * h);
                }
            }
            self.evaluations += 8;
            self.set_jacobian(ci, &j);
        }
        Ok(())
    }
}

/// Run the simulation.
pub fn simulate(sys: &System, opt: &Options) -> Result<Output> {
    simulate_monitored(sys, opt, &mut |_| true)
}

/// [`simulate`], calling `monitor(t)` after every output sample (so at a bounded interval of
/// simulated time and of work: at most `2^LEVELS` steps apart); `false` stops the run with
/// [`squeal_core::Interrupt::error`] (Ctrl-C from the binding).
pub fn simulate_monitored(
    sys: &System,
    opt: &Options,
    monitor: &mut dyn FnMut(f64) -> bool,
) -> Result<Output> {
    opt.validate()?;
    if sys.contacts.is_empty() {
        return Err(Error::input("state", "at least one contact"));
    }
    let mut sv = Solver::new(sys);
    let m = sv.m;
    let nk = sys.coords.len();
    let dt_out = 1.0 / opt.output_rate;
    let hmax_user = opt.max_step.unwrap_or(dt_out);
    let j = (dt_out / hmax_user).log2().ceil().max(0.0) as u32;
    if j > 20 {
        return Err(Error::input(
            "max_step",
            "more than 2^20 steps per output interval",
        ));
    }
    // A non-steady contact: the largest aligned step whose cells resolve it as asked.
    let h_need = sys
        .contacts
        .iter()
        .filter_map(|c| c.nonsteady().map(|n| n.model.cell().1))
        .fold(f64::INFINITY, f64::min);
    let marching = h_need.is_finite();
    let j = j.max((dt_out / h_need.min(hmax_user)).log2().ceil().max(0.0) as u32);
    if j > 20 {
        return Err(Error::input(
            "output_rate",
            "the non-steady contact needs more than 2^20 steps per output interval",
        ));
    }
    let fixed = opt.fixed_step || marching;
    let h_max = dt_out / f64::from(1u32 << j);
    let n_out = (opt.duration * opt.output_rate).round() as u64;
    let out_ticks: u64 = 1u64 << (j + LEVELS);
    let env_every = ((opt.envelope_interval * opt.output_rate).round() as u64).max(1);
    let h_of = |lvl: u32| h_max / f64::from(1u32 << lvl);

    // Initial state: every mode with the contact velocity amplitude v0, seeded random sign.
    let mut rng = ChaCha8Rng::seed_from_u64(opt.seed);
    let mut signs = std::collections::HashMap::new();
    for c in &sys.coords {
        for &(r, _) in &c.modal_in {
            signs
                .entry((c.wheel, r))
                .or_insert_with(|| if rng.random::<bool>() { 1.0 } else { -1.0 });
        }
    }
    let norms: std::collections::HashMap<(bool, usize), f64> = sys.norms.iter().copied().collect();
    let n_wheel = sys.norms.iter().filter(|((w, _), _)| *w).count();
    if let Some(v) = &opt.initial_modal_velocity {
        if v.len() != sys.norms.len() || v.iter().any(|x| !x.is_finite()) {
            return Err(Error::input(
                "initial_modal_velocity",
                format!(
                    "{} finite values needed (wheel modes then rail modes), got {}",
                    sys.norms.len(),
                    v.len()
                ),
            ));
        }
    }
    let qdot = |wheel: bool, r: usize| -> f64 {
        if let Some(v) = &opt.initial_modal_velocity {
            return v[if wheel { r } else { n_wheel + r }];
        }
        let n = norms.get(&(wheel, r)).copied().unwrap_or(0.0);
        if n > 0.0 {
            signs[&(wheel, r)] * opt.initial_velocity / n
        } else {
            0.0
        }
    };
    let mut z = initial_state(&sys.coords, &qdot);

    let mut out = Output::new(sys, n_out as usize + 1, env_every);
    let mut y = vec![0.0; 2 * m];
    contact_motion(&sv, &z, &mut y);
    let mut f = vec![0.0; m];
    if marching {
        sv.march.start(&sys.contacts, h_max, &mut sv.steady)?;
        // the instantaneous response of a marched contact is far below its steady slope
        sv.numeric_jacobian(&y)?;
    }
    sv.residual_force(&y, &mut f)?;
    // Error-scale floor: 1e-6 of the initial force level (so a decay by 10⁶ keeps its
    // relative accuracy), but not below 1e-10 of N0 (N0·√(ab)/1000 for the spin moment):
    // the creep models' own round-off and grid noise sit near there and would otherwise
    // drive the step to its floor.
    let f_init = f.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let floor: Vec<f64> = sys
        .contacts
        .iter()
        .flat_map(|c| {
            let n = 1e-10 * c.normal_load();
            [n, n, n, n * 1e-3].map(|x| x.max(1e-6 * f_init))
        })
        .collect();
    let mut scale = floor.clone();
    for i in 0..m {
        scale[i] = scale[i].max(f[i].abs());
    }
    out.record(0.0, &sv_wheel_velocity(&sv, &z), &f, &sv.steady);
    out.envelope(0.0, &z, &sv.lambda);

    let mut levels: Vec<Option<Level>> = (0..=LEVELS).map(|_| None).collect();
    let mut lvl: u32 = 0;
    let mut tick: u64 = 0;
    let end = n_out * out_ticks;
    let mut f_prev: Option<(Vec<f64>, f64)> = None;
    let (mut zf, mut fd, mut r, mut dy) = (
        vec![C64::new(0.0, 0.0); nk],
        vec![0.0; m],
        vec![0.0; m],
        vec![0.0; m],
    );
    let mut yf = vec![0.0; 2 * m];
    let (mut steps, mut rejected, mut h_min_used) = (0usize, 0usize, f64::INFINITY);
    let mut calm = 0usize;
    let mut theta: f64 = 0.5;
    let mut last_reject: Option<f64> = None;
    let mut g = vec![0.0; m];
    while tick < end {
        let h = h_of(lvl);
        let lv = lvl as usize;
        if levels[lv].is_none() {
            levels[lv] = Some(sv.level(h));
        }
        let level = levels[lv].as_mut().expect("level built above");
        if level.jac_version != sv.jac_version {
            sv.refresh(level);
        }
        // Free end-of-step motion (start-of-step force held on its share).
        for k in 0..nk {
            let mut g = C64::new(0.0, 0.0);
            for i in 0..m {
                g += sv.inp[k * m + i] * f[i];
            }
            zf[k] = level.c.e[k] * z[k] + level.c.p[k] * g;
        }
        contact_motion(&sv, &zf, &mut yf);
        // Predictor: linear extrapolation of the force.
        match &f_prev {
            Some((fp, hp)) => {
                for i in 0..m {
                    fd[i] = f[i] + (f[i] - fp[i]) * h / hp;
                }
            }
            None => fd.copy_from_slice(&f),
        }
        let pred = fd.clone();
        // Newton on R(F) = F − (G(y_free + S F) − F0).
        // Simplified Newton; stop when the remaining error, estimated from the contraction
        // θ of the updates (carried over from step to step), is below 1 % of the step
        // tolerance (Hairer & Wanner, Solving ODEs II, IV.8).
        let cscale = contact_scale(sys, &scale);
        let mut converged = false;
        let mut prev_norm = f64::INFINITY;
        for it in 0..40 {
            for a in 0..2 * m {
                let mut v = yf[a];
                for b in 0..m {
                    v += level.s[a * m + b] * fd[b];
                }
                y[a] = v;
            }
            sv.residual_force(&y, &mut g)?;
            for i in 0..m {
                r[i] = fd[i] - g[i];
            }
            if it == 4 || it == 12 {
                sv.numeric_jacobian(&y)?;
                sv.refresh(level);
            }
            let mut norm: f64 = 0.0;
            for i in 0..m {
                let mut v = 0.0;
                for b in 0..m {
                    v += level.minv[i * m + b] * r[b];
                }
                dy[i] = v;
                norm = norm.max(v.abs() / (opt.tolerance * cscale[i]));
            }
            for i in 0..m {
                fd[i] -= dy[i];
            }
            if it > 0 && prev_norm > 0.0 {
                theta = (norm / prev_norm).min(0.99);
            }
            prev_norm = norm;
            if !norm.is_finite() {
                break;
            }
            if norm * theta / (1.0 - theta) <= 0.01 || norm <= 1e-6 {
                converged = true;
                break;
            }
        }
        // Local error: the curvature the hold misses, ≈ |F − F_pred|/6 (impulse of the
        // hold's error, h³F''/12, against that of the extrapolation, h³F''/2).
        let cs = contact_scale(sys, &scale);
        let err = (0..m)
            .map(|i| (fd[i] - pred[i]).abs() / (6.0 * opt.tolerance * cs[i]))
            .fold(0.0, f64::max);
        // A jump of the force law itself (a creep model's kink or step, contact closing)
        // is not resolved by smaller steps: if halving left the estimate above 70 % of the
        // rejected one, the step is taken.
        let jump = JUMPS_STEPPED_OVER && last_reject.is_some_and(|e| err > 0.7 * e);
        // The first step has no extrapolation: its estimate is the first-order change of the
        // force, which is larger, so the run starts on small steps and grows them.
        let ok = converged && (err <= 1.0 || jump || fixed);
        if !ok && lvl < LEVELS && !marching {
            lvl += 1;
            rejected += 1;
            calm = 0;
            if converged {
                last_reject = Some(err);
            }
            continue;
        }
        last_reject = None;
        if !converged {
            return Err(Error::Convergence {
                what: "implicit contact solve".into(),
                iterations: 40,
                residual: r.iter().map(|x| x.abs()).fold(0.0, f64::max),
                detail: format!(
                    "at t = {:.6e} s with the smallest step {h:.3e} s",
                    tick as f64 / out_ticks as f64 * dt_out
                ),
            });
        }
        // Accept.
        if marching {
            for a in 0..2 * m {
                let mut v = yf[a];
                for b in 0..m {
                    v += level.s[a * m + b] * fd[b];
                }
                y[a] = v;
            }
            sv.march.commit(&sys.contacts, &y)?;
        }
        for k in 0..nk {
            let mut g = C64::new(0.0, 0.0);
            for i in 0..m {
                g += sv.inp[k * m + i] * fd[i];
            }
            z[k] = zf[k] + level.c.q[k] * g;
        }
        f_prev = Some((f.clone(), h));
        f.copy_from_slice(&fd);
        // Error scale: the force amplitude over the recent past (a running maximum that
        // forgets with a 10 ms time constant, a few periods of the lowest squeal frequencies),
        // so that a decaying vibration keeps its relative accuracy.
        let forget = (-h / SCALE_MEMORY).exp();
        for i in 0..m {
            scale[i] = (scale[i] * forget).max(f[i].abs()).max(floor[i]);
        }
        steps += 1;
        h_min_used = h_min_used.min(h);
        tick += 1u64 << (LEVELS - lvl);
        let t = tick as f64 / out_ticks as f64 * dt_out;
        // Blow-up: relative slip velocity beyond the bound, or anything non-finite.
        for (ci, c) in sys.contacts.iter().enumerate() {
            let o = m + ci * DOF;
            let vmag = (y[o] * y[o] + y[o + 1] * y[o + 1] + y[o + 2] * y[o + 2]).sqrt();
            if vmag.is_nan()
                || vmag > opt.max_velocity_ratio * c.speed()
                || f.iter().any(|x| !x.is_finite())
            {
                return Err(Error::Convergence {
                    what: "transient simulation".into(),
                    iterations: steps,
                    residual: vmag,
                    detail: format!(
                        "blow-up at t = {t:.6} s: the relative velocity at contact {ci} reached {vmag:.3e} m/s, \
                         beyond the bound {} × V = {:.3e} m/s (it grew past the bound before settling on a limit cycle; \
                         a saturating creep model or a smaller initial state may help)",
                        opt.max_velocity_ratio,
                        opt.max_velocity_ratio * c.speed()
                    ),
                });
            }
        }
        if tick % out_ticks == 0 {
            let s = tick / out_ticks;
            out.record(t, &sv_wheel_velocity(&sv, &z), &f, &sv.steady);
            if s % env_every == 0 {
                out.envelope(t, &z, &sv.lambda);
            }
            if !monitor(t) {
                return Err(squeal_core::Interrupt::error("transient simulation"));
            }
        }
        // Step growth: doubling must stay aligned to the coarser grid.
        if err < 0.2 {
            calm += 1;
        } else {
            calm = 0;
        }
        if !fixed && lvl > 0 && calm >= 4 && tick % (2u64 << (LEVELS - lvl)) == 0 {
            lvl -= 1;
            calm = 0;
        }
    }
    out.stats(steps, rejected, sv.evaluations, h_max, h_min_used);
    Ok(out)
}

/// Per component, the scale errors are measured against: the contact's largest force
/// amplitude (x, y, z), times `√(ab)` for the spin moment — so a small, kinked moment
/// (FASTSIM's cells switching between stick and slip) does not set the step alone.
fn contact_scale(sys: &System, scale: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; scale.len()];
    for (ci, c) in sys.contacts.iter().enumerate() {
        let o = ci * DOF;
        let f = scale[o]
            .max(scale[o + 1])
            .max(scale[o + 2])
            .max(scale[o + 3] / c.lever());
        out[o..o + 3].fill(f);
        out[o + 3] = f * c.lever();
    }
    out
}

/// Stacked relative displacements and velocities `[u; v]` of the coordinates `z`.
fn contact_motion(sv: &Solver<'_>, z: &[C64], y: &mut [f64]) {
    let m = sv.m;
    y.fill(0.0);
    for (k, zk) in z.iter().enumerate() {
        let w = sv.weight[k];
        let wz = zk * w;
        for j in 0..m {
            y[j] += (sv.out_u[k * m + j] * wz).re;
            y[m + j] += (sv.out_v[k * m + j] * wz).re;
        }
    }
}

/// Wheel velocity at each contact (stacked, contact frame).
fn sv_wheel_velocity(sv: &Solver<'_>, z: &[C64]) -> Vec<f64> {
    let m = sv.m;
    let mut v = vec![0.0; m];
    for (k, zk) in z.iter().enumerate() {
        if !sv.sys.coords[k].wheel {
            continue;
        }
        let wz = zk * sv.weight[k];
        for j in 0..m {
            v[j] += (sv.out_v[k * m + j] * wz).re;
        }
    }
    v
}
