//! The frequency response `H(f)` of the exact non-steady rolling contact about a steady state.
//!
//! **Definition** (as the reference `contact-transient/README.md`): for input `c ∈ {ξ, η, φ}`
//! and output `F ∈ {Fx, Fy, Mz}`, `c(t) − c0 = Im[δ e^{iωt}]` and
//! `F(t) − F0 = μ0 N Im[H δ e^{iωt}]`: `H` is the complex amplitude of `F/(μ0 N)` per unit
//! complex creepage amplitude (φ in 1/m, Mz in m about the grid centre), time dependence
//! `e^{iωt}`, with the creepage of each step the mean of the input over the step (CONTACT's
//! rigid shift) and the force sampled at the step's end. `μ0 = μ(0)` of the law. `H(0)` is the
//! steady slope `∂(F/(μ0 N))/∂c`.
//!
//! **Routes.**
//! * [`Route::Linear`] (default): the transient stepping of [`super::transient`], linearised
//!   about its steady state with the contact set and slip directions fixed: per element,
//!   `δp = J_q (δp − D⁻¹ δs) + J_m δm` (the element problem's Jacobians; adhesion `δs = 0`,
//!   slip the linearised friction law), `δs = σ δw + K δp`,
//!   `K = (A − z⁻¹ A_s)/dq`, `z⁻¹ = e^{−iω dt}` (the previous step), `σ = (1 − z⁻¹)/(iω dt)`
//!   (the step-averaged input). With friction memory the previous μ of the material point
//!   enters, `δm_I = z⁻¹ δμ_{I+e_x}`, marched from the leading edge. One complex linear system
//!   per frequency and input, by GMRES on the real 2×-sized system, preconditioned by a
//!   complex FASTSIM march in slip and, in adhesion, by `K ≈ (A/dq)(I − z⁻¹S)` inverted as a
//!   periodic deconvolution followed by the transport march. Exact for `δ → 0` (away from elements exactly at the slip/adhesion
//!   boundary).
//! * [`Route::Time`]: [`super::transient::harmonic_response`], the nonlinear stepping with a
//!   small harmonic input and the README's fit (a reference: 100–300 nonlinear steps per entry).
//!
//! [`frequency_response`] returns `h[k][out][in]` for each frequency `k`, outputs
//! `[Fx, Fy, Mz]/(μ0 N)`, inputs `[ξ, η, φ]`.

use super::convolution::Spectrum;
use super::element::{ElementLin, element_lin};
use super::gmres::{GmresWork, Operator, gmres};
use super::memory::{FrictionMemory, MemoryLaw};
use super::solver::ExactSolver;
use super::tangential::{LocalFriction, TangentialSolution};
use super::transient::{TransientFriction, TransientSetup, harmonic_response};
use crate::error::{Error, Result, positive};
use crate::mechanics::patch::Patch;
use rustfft::num_complex::Complex64 as C;
use std::sync::atomic::{AtomicUsize, Ordering};

/// GMRES restart length and products per solve of the linear route (with the preconditioner
/// below: 25–40 products per solve in full slip, partial slip and full adhesion, 0–25 kHz).
const RESTART: usize = 80;
const MAX_PRODUCTS: usize = 8000;

/// GMRES products used by the linear route in this process (for the speed report; tests
/// running in parallel add to it).
pub static PRODUCTS: AtomicUsize = AtomicUsize::new(0);

/// How [`frequency_response`] computes `H`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Route {
    /// The linearised frequency-domain solve (exact for `δ → 0`).
    Linear,
    /// Time stepping with the input amplitude `delta` (CONTACT's runs: 1e-5; 1e-4 with the
    /// falling law) and `hold` steps before the perturbation.
    Time { delta: f64, hold: usize },
}

/// Options of [`frequency_response_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransferOptions {
    /// Rolled distance per step (m); `None`: `dx`.
    pub dq: Option<f64>,
    pub route: Route,
    /// GMRES relative tolerance of the linear route.
    pub rtol: f64,
}

impl Default for TransferOptions {
    fn default() -> Self {
        Self {
            dq: None,
            route: Route::Linear,
            rtol: 1e-9,
        }
    }
}

/// `H(f)` of the Hertzian `patch` on `solver`'s grid at the steady state `creepage`
/// (`[ξ, η, φ]`, -, -, 1/m), `speed` V (m/s), for `frequencies` (Hz, ≥ 0): `h[k][out][in]`.
/// Linear route, `dq = dx`.
pub fn frequency_response(
    solver: &ExactSolver,
    patch: &Patch,
    creepage: [f64; 3],
    friction: &LocalFriction,
    memory: Option<FrictionMemory>,
    speed: f64,
    frequencies: &[f64],
) -> Result<Vec<[[C; 3]; 3]>> {
    let mut setup = TransientSetup::hertz(solver, patch, speed, None)?;
    solver.validate(patch, creepage, friction)?;
    frequency_response_with(
        &mut setup,
        creepage,
        &TransientFriction::new(*friction, memory),
        frequencies,
        &TransferOptions::default(),
    )
}

/// [`frequency_response`] on a prepared patch (Hertzian or any gap) with options; the setup's
/// own `dq` is used (`options.dq` applies only where the setup is made).
pub fn frequency_response_with(
    setup: &mut TransientSetup,
    creepage: [f64; 3],
    friction: &TransientFriction,
    frequencies: &[f64],
    options: &TransferOptions,
) -> Result<Vec<[[C; 3]; 3]>> {
    for &f in frequencies {
        if !(f.is_finite() && f >= 0.0) {
            return Err(Error::input(
                "frequencies",
                format!("must be finite and >= 0 Hz, got {f}"),
            ));
        }
    }
    match options.route {
        Route::Time { delta, hold } => frequencies
            .iter()
            .map(|&f| {
                let mut h = [[C::new(0.0, 0.0); 3]; 3];
                for input in 0..3 {
                    let fit = harmonic_response(setup, creepage, friction, input, f, delta, hold)?;
                    for out in 0..3 {
                        h[out][input] = fit.h[out];
                    }
                }
                Ok(h)
            })
            .collect(),
        Route::Linear => {
            positive("rtol", options.rtol)?;
            let steady = setup.steady(creepage, friction)?;
            let lin = Linearised::new(setup, &steady, friction);
            let mut work = GmresWork::default();
            frequencies
                .iter()
                .map(|&f| lin.response(setup, f, options.rtol, &mut work))
                .collect()
        }
    }
}

/// The steady state's element linearisation.
struct Linearised {
    d: [f64; 2],
    el: Vec<ElementLin>,
    memory: bool,
    mu0: f64,
}

impl Linearised {
    fn new(s: &TransientSetup, steady: &TangentialSolution, fr: &TransientFriction) -> Self {
        let (nx, ny) = (s.grid.nx, s.grid.ny);
        let w0 = s.k.steady.w(0, 0);
        let d = [w0[0], w0[2]];
        let mstep = fr.memory.map(|m| m.step(s.dq, s.speed));
        let mut el = vec![ElementLin::default(); nx * ny];
        for j in 0..ny {
            let mut m_run = fr.law.mu_static();
            for i in (0..nx).rev() {
                let m = j * nx + i;
                let pn = s.pressure[m];
                let q = if pn > 0.0 {
                    [
                        steady.px[m] - steady.sx[m] / d[0],
                        steady.py[m] - steady.sy[m] / d[1],
                    ]
                } else {
                    [0.0; 2]
                };
                let e = match mstep {
                    None => element_lin(q, d, pn.max(0.0), &fr.law, true),
                    Some((c, t0)) => {
                        let law = MemoryLaw {
                            base: &fr.law,
                            m: m_run,
                            c,
                            t0,
                        };
                        element_lin(q, d, pn.max(0.0), &law, true)
                    }
                };
                m_run = e.mu;
                el[m] = e;
            }
        }
        Self {
            d,
            el,
            memory: mstep.is_some(),
            mu0: fr.mu0(),
        }
    }

    /// `h[out][in]` at frequency `f`.
    fn response(
        &self,
        s: &mut TransientSetup,
        f: f64,
        rtol: f64,
        work: &mut GmresWork,
    ) -> Result<[[C; 3]; 3]> {
        let grid = s.grid;
        let (nx, ny, n) = (grid.nx, grid.ny, grid.len());
        let wdt = 2.0 * std::f64::consts::PI * f * s.dt();
        let zinv = C::from_polar(1.0, -wdt);
        let sigma = if wdt == 0.0 {
            C::new(1.0, 0.0)
        } else {
            (1.0 - zinv) / C::new(0.0, wdt)
        };
        let (cur, sh) = (s.k.current.w(0, 0), s.k.shifted.w(0, 0));
        let (cu, su) = (s.k.current.w(-1, 0), s.k.shifted.w(-1, 0));
        let k0 = [cur[0] - zinv * sh[0], cur[2] - zinv * sh[2]];
        let kup = [cu[0] - zinv * su[0], cu[2] - zinv * su[2]];
        let pressure = s.pressure.clone();
        let op_k = s.k.clone();
        let mut op = Op {
            nx,
            ny,
            lin: self,
            pn: &pressure,
            setup: s,
            zinv,
            k0,
            kup,
            adhesion: true,
            pq: {
                let (c, s) = (&op_k.current, &op_k.shifted);
                let comb = |a: &Spectrum, b: &Spectrum, w: f64| Spectrum::combine(a, b, w);
                [
                    [
                        comb(&c.bxx, &s.bxx, -zinv.re),
                        comb(&c.bxy, &s.bxy, -zinv.re),
                        comb(&c.byy, &s.byy, -zinv.re),
                    ],
                    [
                        Spectrum::scaled(&s.bxx, -zinv.im),
                        Spectrum::scaled(&s.bxy, -zinv.im),
                        Spectrum::scaled(&s.byy, -zinv.im),
                    ],
                ]
            },
            buf: vec![0.0; 8 * n],
        };
        op.adhesion = op.adhesion
            && (op.setup.dq - grid.dx).abs() <= 1e-9 * grid.dx
            && (0..n).any(|m| pressure[m] > 0.0 && !self.el[m].slip);
        let scale = self.mu0 * op.setup.normal_force;
        let mut h = [[C::new(0.0, 0.0); 3]; 3];
        let mut b = vec![0.0; 4 * n];
        let mut x = vec![0.0; 4 * n];
        let mut result = Ok(());
        let mut products = 0;
        for input in 0..3 {
            // δq = −D⁻¹ σ δw of a unit input; b = P(δq)
            let mut dq = vec![C::new(0.0, 0.0); 2 * n];
            for j in 0..ny {
                for i in 0..nx {
                    let m = j * nx + i;
                    let w = match input {
                        0 => [1.0, 0.0],
                        1 => [0.0, 1.0],
                        _ => [
                            -grid.y(j),
                            grid.x(i) + op.setup.options.spin_offset * grid.dx,
                        ],
                    };
                    dq[m] = -sigma * w[0] / self.d[0];
                    dq[n + m] = -sigma * w[1] / self.d[1];
                }
            }
            let bc = op.respond(&dq);
            split(&bc, &mut b);
            let (prods, rel) = gmres(&mut op, &b, &mut x, RESTART, MAX_PRODUCTS, rtol, work);
            products += prods;
            if rel.is_nan() || rel > rtol * 10.0 {
                result = Err(Error::Convergence {
                    what: "exact frequency response (GMRES)".into(),
                    iterations: MAX_PRODUCTS,
                    residual: rel,
                    detail: format!("relative residual at {f} Hz, input {input}"),
                });
                break;
            }
            let da = grid.area();
            let mut fz = [C::new(0.0, 0.0); 3];
            for j in 0..ny {
                for i in 0..nx {
                    let m = j * nx + i;
                    let px = C::new(x[m], x[2 * n + m]);
                    let py = C::new(x[n + m], x[3 * n + m]);
                    fz[0] += px;
                    fz[1] += py;
                    fz[2] += grid.x(i) * py - grid.y(j) * px;
                }
            }
            for out in 0..3 {
                h[out][input] = fz[out] * da / scale;
            }
        }
        PRODUCTS.fetch_add(products, Ordering::Relaxed);
        result.map(|_| h)
    }
}

fn split(c: &[C], r: &mut [f64]) {
    let m = c.len();
    for (k, v) in c.iter().enumerate() {
        r[k] = v.re;
        r[m + k] = v.im;
    }
}

/// The linear operator `J v = v − P(v − D⁻¹ K v)` on `[Re δp; Im δp]`.
struct Op<'a> {
    nx: usize,
    ny: usize,
    lin: &'a Linearised,
    pn: &'a [f64],
    setup: &'a mut TransientSetup,
    zinv: C,
    k0: [C; 2],
    kup: [C; 2],
    /// Adhesion elements get the deconvolution-and-transport preconditioner (`dq = dx`).
    adhesion: bool,
    /// `K = P + iQ` of this frequency (spectra `[xx, xy, yy]`).
    pq: [[Spectrum; 3]; 2],
    buf: Vec<f64>,
}

impl Op<'_> {
    /// The element response `P(δq) = J_q δq + J_m δm`, `δm` marched from the leading edge.
    fn respond(&self, dq: &[C]) -> Vec<C> {
        let (nx, ny) = (self.nx, self.ny);
        let n = nx * ny;
        let mut out = vec![C::new(0.0, 0.0); 2 * n];
        for j in 0..ny {
            let mut dm = C::new(0.0, 0.0);
            for i in (0..nx).rev() {
                let m = j * nx + i;
                let e = &self.lin.el[m];
                if self.pn[m] <= 0.0 {
                    dm = self.zinv * e.mu_m * dm;
                    continue;
                }
                let (tx, ty) = (dq[m], dq[n + m]);
                let jq = e.jq;
                out[m] = tx * jq[0] + ty * jq[1];
                out[n + m] = tx * jq[2] + ty * jq[3];
                if self.lin.memory {
                    out[m] += dm * e.jm[0];
                    out[n + m] += dm * e.jm[1];
                    dm = self.zinv * (tx * e.mu_q[0] + ty * e.mu_q[1] + dm * e.mu_m);
                }
            }
        }
        out
    }
}

impl Operator for Op<'_> {
    fn apply(&mut self, v: &[f64], y: &mut [f64]) {
        let n = self.nx * self.ny;
        let (re, im) = v.split_at(2 * n);
        let (kr, ki) = self.buf.split_at_mut(2 * n);
        let (kx_r, ky_r) = kr.split_at_mut(n);
        let (kx_i, rest) = ki.split_at_mut(n);
        let ky_i = &mut rest[..n];
        // K = (A − z⁻¹ A_s)/dq = P + iQ, P = (A − cos ωdt A_s)/dq, Q = sin ωdt A_s/dq
        let [p, q] = &self.pq;
        self.setup.conv.apply_complex(
            [&p[0], &p[1], &p[2]],
            [&q[0], &q[1], &q[2]],
            [&re[..n], &re[n..]],
            [&im[..n], &im[n..]],
            [kx_r, ky_r],
            [kx_i, ky_i],
        );
        let d = self.lin.d;
        let mut dq = vec![C::new(0.0, 0.0); 2 * n];
        let (kr, ki) = self.buf.split_at(2 * n);
        for m in 0..n {
            let kx = C::new(kr[m], ki[m]);
            let ky = C::new(kr[n + m], ki[n + m]);
            dq[m] = C::new(re[m], im[m]) - kx / d[0];
            dq[n + m] = C::new(re[n + m], im[n + m]) - ky / d[1];
        }
        let p = self.respond(&dq);
        for m in 0..2 * n {
            y[m] = v[m] - p[m].re;
            y[2 * n + m] = v[2 * n + m] - p[m].im;
        }
    }

    /// FASTSIM's march with the element's own and upstream-neighbour terms of `K`:
    /// `(I − J_q (I − D⁻¹K0)) y_I = r_I − J_q D⁻¹ K_up y_{I+e}`, from the leading edge. In
    /// adhesion (`dq = dx`) instead `K ≈ (A/dq)(I − z⁻¹ S)`, `S` the shift to the upstream
    /// element (`A_s p = A S p` away from the trailing edge): `y = (I − z⁻¹S)⁻¹ (A/dq)⁻¹ D r`,
    /// the inverse of `A/dq` by periodic deconvolution and `(I − z⁻¹S)⁻¹` the causal march
    /// (the transport of the traction with the material). The local march alone stalls in a
    /// large adhesion zone at `ωa/V ≈ 5–40`, where `K`'s non-local part dominates.
    fn precondition(&mut self, r: &[f64], y: &mut [f64]) {
        let (nx, ny) = (self.nx, self.ny);
        let n = nx * ny;
        let d = self.lin.d;
        let g = |k: usize| C::new(r[k], r[2 * n + k]);
        let adh = |m: usize| self.pn[m] > 0.0 && !self.lin.el[m].slip;
        let mut t = Vec::new();
        if self.adhesion {
            let (u, rest) = self.buf.split_at_mut(4 * n);
            let (ux_r, u) = u.split_at_mut(n);
            let (uy_r, u) = u.split_at_mut(n);
            let (ux_i, uy_i) = u.split_at_mut(n);
            for m in 0..n {
                let on = if adh(m) { 1.0 } else { 0.0 };
                ux_r[m] = on * d[0] * r[m];
                uy_r[m] = on * d[1] * r[n + m];
                ux_i[m] = on * d[0] * r[2 * n + m];
                uy_i[m] = on * d[1] * r[3 * n + m];
            }
            let (tx_r, rest) = rest.split_at_mut(n);
            let (ty_r, rest) = rest.split_at_mut(n);
            let (tx_i, ty_i) = rest.split_at_mut(n);
            let [ixx, ixy, iyy] = &self.setup.k.inverse;
            let conv = &mut self.setup.conv;
            conv.apply2(ixx, ixy, ixy, iyy, ux_r, uy_r, tx_r, ty_r);
            conv.apply2(ixx, ixy, ixy, iyy, ux_i, uy_i, tx_i, ty_i);
            t = (0..n)
                .map(|m| C::new(tx_r[m], tx_i[m]))
                .chain((0..n).map(|m| C::new(ty_r[m], ty_i[m])))
                .collect();
        }
        let mut out = vec![C::new(0.0, 0.0); 2 * n];
        for j in 0..ny {
            for i in (0..nx).rev() {
                let m = j * nx + i;
                if self.pn[m] <= 0.0 {
                    out[m] = g(m);
                    out[n + m] = g(n + m);
                    continue;
                }
                let up = i + 1 < nx && self.pn[m + 1] > 0.0;
                if self.adhesion && adh(m) {
                    let (yx, yy) = if up {
                        (out[m + 1], out[n + m + 1])
                    } else {
                        (C::new(0.0, 0.0), C::new(0.0, 0.0))
                    };
                    out[m] = t[m] + self.zinv * yx;
                    out[n + m] = t[n + m] + self.zinv * yy;
                    continue;
                }
                let jq = self.lin.el[m].jq;
                let (ux, uy) = if i + 1 < nx {
                    (
                        self.kup[0] * out[m + 1] / d[0],
                        self.kup[1] * out[n + m + 1] / d[1],
                    )
                } else {
                    (C::new(0.0, 0.0), C::new(0.0, 0.0))
                };
                let rx = g(m) - (ux * jq[0] + uy * jq[1]);
                let ry = g(n + m) - (ux * jq[2] + uy * jq[3]);
                // M = I − J_q + J_q diag(K0/D)
                let (ex, ey) = (self.k0[0] / d[0], self.k0[1] / d[1]);
                let m00 = 1.0 - jq[0] + jq[0] * ex;
                let m01 = -jq[1] + jq[1] * ey;
                let m10 = -jq[2] + jq[2] * ex;
                let m11 = 1.0 - jq[3] + jq[3] * ey;
                let det = m00 * m11 - m01 * m10;
                out[m] = (m11 * rx - m01 * ry) / det;
                out[n + m] = (m00 * ry - m10 * rx) / det;
            }
        }
        split(&out, y);
    }
}
