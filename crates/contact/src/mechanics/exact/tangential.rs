//! The tangential problem of steady rolling (Kalker's exact theory, CONTACT's `T = 3`).
//!
//! Unknown: the traction `p = (px, py)` on the wheel per element. The relative slip (per unit
//! rolling distance, wheel minus rail) is `s = w - ∂u/∂x`, with the rigid slip
//! `w = (ξ - φ y, η + φ (x + dx/6))` (CONTACT's spin offset, [`TangentialOptions::spin_offset`])
//! and `u = A p` the tangential displacement difference; material
//! flows from the leading edge (`+x`) to the trailing edge. Discretised as CONTACT with the
//! backward (upstream) difference over `DQ = DX`:
//! `s_I = w_I + (u_I - u(x_I + dx))/dx = w_I + (1/dx) Σ_J B(I - J) p_J`,
//! `B(k) = A(k) - A(k + e_x)` (a convolution, by the FFT).
//! Friction per element: `|p_I| ≤ g_I = μ(V|s_I|) p_n,I`; `s_I = 0` where `|p_I| < g_I`
//! (adhesion), `p_I = -g_I s_I/|s_I|` where it slips.
//!
//! **Solver: semi-smooth Newton–GMRES.** Residual `F(p) = p - Π(p - D⁻¹ s(p))` with `Π`
//! the exact element problem (2 × 2 diagonal system on Coulomb's disc; one scalar equation
//! for `|s|`, also with falling friction) and `D` the element's own slip response. Each
//! Newton step solves `J_F δ = -F` by restarted GMRES (FFT products), right-preconditioned
//! by FASTSIM's march (the element and its upstream neighbour, linearised: one explicit sweep
//! from the leading edge), with Eisenstat–Walker forcing and Armijo backtracking on `‖F‖₂`.
//! Why not Gauss–Seidel: element-wise GS in the marching order (FASTSIM's order, which makes
//! the dominant diagonal/upstream pair exact) diverges on this operator even in the linear
//! regime (tried: the traction change per sweep grows to 2 μ p, a limit cycle, and it also
//! diverges swept the other way): the lower-triangular part of the near-derivative operator
//! `B` is an unstable causal filter, so the lagged far field is integrated along the march.
//! Newton–GMRES converged on every point of the reference series in at most 26 steps
//! (falling friction, large adhesion zone; Coulomb: at most 16).

use super::convolution::{Convolver, Spectrum};
pub use super::element::LocalFriction;
use super::element::{ElementLaw, element, element_lin};
use super::gmres::{GmresWork, Operator, gmres};
use super::grid::Grid;
use super::memory::MemoryLaw;
use crate::error::{Error, Result};

/// Kernel window kept in real space (the element and its neighbours): `WX` cells along `x`,
/// `WY` rows either side (the preconditioner uses the element and its upstream neighbour).
pub const WX: usize = 1;
pub const WY: usize = 1;

/// The steady-rolling operator on one grid: spectra of `B/dx` and its window.
#[derive(Debug, Clone)]
pub struct RollingKernel {
    pub bxx: Spectrum,
    pub bxy: Spectrum,
    pub byy: Spectrum,
    /// `[Bxx, Bxy, Byy]/dx` at offsets `kx = -WX..=WX`, `ky = -WY..=WY`.
    pub window: Vec<[f64; 3]>,
}

impl RollingKernel {
    /// `a(kx, ky) = [A_n, A_xx, A_xy, A_yy]` at index offsets.
    pub fn new(conv: &mut Convolver, dx: f64, a: impl Fn(i64, i64) -> [f64; 4]) -> Self {
        Self::from_kernel(conv, |kx, ky| {
            let (a0, a1) = (a(kx, ky), a(kx + 1, ky));
            [
                (a0[1] - a1[1]) / dx,
                (a0[2] - a1[2]) / dx,
                (a0[3] - a1[3]) / dx,
            ]
        })
    }

    /// Any tangential kernel `k(kx, ky) = [Kxx, Kxy, Kyy]` (slip per unit traction) at index
    /// offsets: `B/dq` of steady rolling with a shift `dq ≠ dx`, or `A/dq` of a transient step.
    pub fn from_kernel(conv: &mut Convolver, k: impl Fn(i64, i64) -> [f64; 3]) -> Self {
        let bxx = conv.spectrum(|x, y| k(x, y)[0]);
        let bxy = conv.spectrum(|x, y| k(x, y)[1]);
        let byy = conv.spectrum(|x, y| k(x, y)[2]);
        let mut window = Vec::new();
        for ky in -(WY as i64)..=(WY as i64) {
            for kx in -(WX as i64)..=(WX as i64) {
                window.push(k(kx, ky));
            }
        }
        Self {
            bxx,
            bxy,
            byy,
            window,
        }
    }

    #[inline]
    pub(crate) fn w(&self, kx: i64, ky: i64) -> [f64; 3] {
        self.window[((ky + WY as i64) as usize) * (2 * WX + 1) + (kx + WX as i64) as usize]
    }
}

/// The solved tangential problem.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TangentialSolution {
    /// `[Fx, Fy, Mz]` (N, N, N·m) on the wheel, `Mz` about the grid centre.
    pub force: [f64; 3],
    /// Tractions on the wheel per element (Pa).
    pub px: Vec<f64>,
    pub py: Vec<f64>,
    /// Relative slip (wheel minus rail, per unit rolling distance) per element.
    pub sx: Vec<f64>,
    pub sy: Vec<f64>,
    /// `true` where the element is in contact and adheres.
    pub adhesion: Vec<bool>,
    pub n_adhesion: usize,
    pub n_slip: usize,
    /// Newton steps used.
    pub newton_steps: usize,
    /// GMRES operator products used (each one FFT convolution pair).
    pub gmres_products: usize,
    /// Friction coefficient per element at the solution (with friction memory: the memory
    /// state, also outside the contact; without: the law's μ, static outside).
    pub mu: Vec<f64>,
}

/// What a step adds to the steady problem: a known slip (a transient step's previous
/// displacement, `-u_prev(x + dq)/dq`) and the friction memory.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Extra<'a> {
    pub known: Option<(&'a [f64], &'a [f64])>,
    pub memory: Memory<'a>,
}

/// The friction memory of a solve (see [`super::memory`]); `c = dq/d_c`, `t0 = s0/V`.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) enum Memory<'a> {
    #[default]
    None,
    /// Steady rolling: the upstream element's μ, marched from the leading edge (μ_s(0)).
    Steady { c: f64, t0: f64 },
    /// A transient step: the previous step's μ at the material point, per element.
    Previous { mu_prev: &'a [f64], c: f64, t0: f64 },
}

/// Iteration controls of the tangential solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentialOptions {
    /// Stop when the largest residual traction `|p - Π(p - D⁻¹ s(p))|` is below `tol · max g`.
    pub tol: f64,
    /// Newton steps at most.
    pub max_newton: usize,
    /// GMRES: relative tolerance of each Newton step, restart length, products per step.
    pub gmres_rtol: f64,
    pub gmres_restart: usize,
    pub gmres_max: usize,
    /// The spin's rigid slip is evaluated `spin_offset · dx` upstream of the element centre,
    /// `w = (ξ - φ y, η + φ (x + spin_offset·dx))`: CONTACT's `FACPHI`, default 1/6 (with
    /// `DQ = DX`). It shifts C23, C33 at first order in `dx` (0 would be the plain centre).
    pub spin_offset: f64,
}

impl Default for TangentialOptions {
    fn default() -> Self {
        Self {
            tol: 1e-9,
            max_newton: 60,
            gmres_rtol: 1e-3,
            gmres_restart: 40,
            gmres_max: 400,
            spin_offset: 1.0 / 6.0,
        }
    }
}

/// Newton state: the residual `F(p) = p - Π(p - D⁻¹ s(p))` element by element (`Π` the exact
/// element problem), its element Jacobians, and the operator of a Newton step.
struct Newton<'a> {
    nx: usize,
    ny: usize,
    pn: &'a [f64],
    kernel: &'a RollingKernel,
    conv: &'a mut Convolver,
    friction: &'a LocalFriction,
    wx: Vec<f64>,
    wy: Vec<f64>,
    d: [f64; 2],
    /// `D⁻¹ E`: the upstream neighbour's share of the slip, relative to the element's own.
    de: [f64; 2],
    /// Element Jacobians `∂Π/∂q` (row-major 2 × 2) at the current iterate.
    jp: Vec<[f64; 4]>,
    memory: Memory<'a>,
    /// With steady memory: `∂Π/∂m`, `∂μ/∂q`, `∂μ/∂m` per element (the march's chain).
    jm: Vec<[f64; 2]>,
    muq: Vec<[f64; 2]>,
    mum: Vec<f64>,
    mu: Vec<f64>,
    slipping: Vec<bool>,
    kx: Vec<f64>,
    ky: Vec<f64>,
}

impl Newton<'_> {
    /// `F(p)` into `f` (length 2n: x then y), the slip into `sx, sy`, and the element Jacobians.
    /// Elements are visited row by row from the leading edge (the steady memory's march).
    fn residual(&mut self, p: &[f64], f: &mut [f64], sx: &mut [f64], sy: &mut [f64]) -> f64 {
        let n = self.nx * self.ny;
        let k = self.kernel;
        self.conv
            .apply2(&k.bxx, &k.bxy, &k.bxy, &k.byy, &p[..n], &p[n..], sx, sy);
        let d = self.d;
        let mut f2 = 0.0;
        let mu_s0 = self.friction.mu_static();
        for j in 0..self.ny {
            let mut m_run = mu_s0;
            for ii in (0..self.nx).rev() {
                let i = j * self.nx + ii;
                sx[i] += self.wx[i];
                sy[i] += self.wy[i];
                // outside the contact: no slip (μ of the law at rest, as CONTACT's exterior)
                let q = if self.pn[i] > 0.0 {
                    [p[i] - sx[i] / d[0], p[n + i] - sy[i] / d[1]]
                } else {
                    [0.0; 2]
                };
                let e = match self.memory {
                    Memory::None => element_lin(q, d, self.pn[i], self.friction, true),
                    Memory::Steady { c, t0 } => {
                        let law = MemoryLaw {
                            base: self.friction,
                            m: m_run,
                            c,
                            t0,
                        };
                        element_lin(q, d, self.pn[i].max(0.0), &law, true)
                    }
                    Memory::Previous { mu_prev, c, t0 } => {
                        let law = MemoryLaw {
                            base: self.friction,
                            m: mu_prev[i],
                            c,
                            t0,
                        };
                        element_lin(q, d, self.pn[i].max(0.0), &law, true)
                    }
                };
                m_run = e.mu;
                self.mu[i] = e.mu;
                self.jm[i] = e.jm;
                self.muq[i] = e.mu_q;
                self.mum[i] = e.mu_m;
                if self.pn[i] <= 0.0 {
                    f[i] = p[i];
                    f[n + i] = p[n + i];
                    self.jp[i] = [0.0; 4];
                    self.slipping[i] = false;
                    self.muq[i] = [0.0; 2];
                    continue;
                }
                f[i] = p[i] - e.p[0];
                f[n + i] = p[n + i] - e.p[1];
                f2 += f[i] * f[i] + f[n + i] * f[n + i];
                self.slipping[i] = e.slip;
                self.jp[i] = e.jq;
            }
        }
        f2.sqrt()
    }
}

impl Operator for Newton<'_> {
    /// `J_F v = v - J_Π (v - D⁻¹ K v)` (`K v = B v/dx`); `v` outside the contact is kept.
    fn apply(&mut self, v: &[f64], y: &mut [f64]) {
        let n = self.nx * self.ny;
        let k = self.kernel;
        self.conv.apply2(
            &k.bxx,
            &k.bxy,
            &k.bxy,
            &k.byy,
            &v[..n],
            &v[n..],
            &mut self.kx,
            &mut self.ky,
        );
        let steady_memory = matches!(self.memory, Memory::Steady { .. });
        for jr in 0..self.ny {
            // the steady memory's chain: δm of the element = δμ of its upstream neighbour
            let mut dm = 0.0;
            for ii in (0..self.nx).rev() {
                let i = jr * self.nx + ii;
                if self.pn[i] <= 0.0 {
                    y[i] = v[i];
                    y[n + i] = v[n + i];
                    dm *= self.mum[i];
                    continue;
                }
                let tx = v[i] - self.kx[i] / self.d[0];
                let ty = v[n + i] - self.ky[i] / self.d[1];
                let j = self.jp[i];
                let (mut dx, mut dy) = (j[0] * tx + j[1] * ty, j[2] * tx + j[3] * ty);
                if steady_memory {
                    let (jm, mq) = (self.jm[i], self.muq[i]);
                    dx += jm[0] * dm;
                    dy += jm[1] * dm;
                    dm = mq[0] * tx + mq[1] * ty + self.mum[i] * dm;
                }
                y[i] = v[i] - dx;
                y[n + i] = v[n + i] - dy;
            }
        }
    }

    /// The same with `K` replaced by its own and upstream-neighbour terms (FASTSIM's
    /// bidiagonal march): `y_I = r_I - J_Π,I D⁻¹E y_{I+e}`, marched from the leading edge.
    fn precondition(&mut self, r: &[f64], y: &mut [f64]) {
        let (nx, ny) = (self.nx, self.ny);
        let n = nx * ny;
        for j in 0..ny {
            for i in (0..nx).rev() {
                let m = j * nx + i;
                if self.pn[m] <= 0.0 || i + 1 == nx {
                    y[m] = r[m];
                    y[n + m] = r[n + m];
                    continue;
                }
                let ux = self.de[0] * y[m + 1];
                let uy = self.de[1] * y[n + m + 1];
                let jp = self.jp[m];
                y[m] = r[m] - (jp[0] * ux + jp[1] * uy);
                y[n + m] = r[n + m] - (jp[2] * ux + jp[3] * uy);
            }
        }
    }
}

/// Solve the steady-rolling problem for the pressure `pn` on `grid`. A traction already in
/// `out` (same grid) is the initial guess; otherwise FASTSIM's march with the element
/// problem gives it.
#[allow(clippy::too_many_arguments)]
pub fn solve_tangential(
    grid: &Grid,
    pn: &[f64],
    kernel: &RollingKernel,
    conv: &mut Convolver,
    creepage: [f64; 3],
    friction: &LocalFriction,
    opts: &TangentialOptions,
    out: &mut TangentialSolution,
) -> Result<()> {
    solve_tangential_with(
        grid,
        pn,
        kernel,
        conv,
        creepage,
        friction,
        opts,
        &Extra::default(),
        out,
    )
}

/// [`solve_tangential`] with a known slip and friction memory ([`Extra`]); `kernel` is the
/// slip's response to the unknown traction (steady `B/dx`, or `A/dq` of a transient step).
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve_tangential_with(
    grid: &Grid,
    pn: &[f64],
    kernel: &RollingKernel,
    conv: &mut Convolver,
    creepage: [f64; 3],
    friction: &LocalFriction,
    opts: &TangentialOptions,
    extra: &Extra<'_>,
    out: &mut TangentialSolution,
) -> Result<()> {
    let (nx, ny) = (grid.nx, grid.ny);
    let n = grid.len();
    let [xi, eta, phi] = creepage;
    let mut wx = vec![0.0; n];
    let mut wy = vec![0.0; n];
    for j in 0..ny {
        for i in 0..nx {
            wx[j * nx + i] = xi - phi * grid.y(j);
            wy[j * nx + i] = eta + phi * (grid.x(i) + opts.spin_offset * grid.dx);
        }
    }
    if let Some((kx, ky)) = extra.known {
        for m in 0..n {
            wx[m] += kx[m];
            wy[m] += ky[m];
        }
    }
    let d0 = kernel.w(0, 0);
    let e0 = kernel.w(-1, 0);
    let d = [d0[0], d0[2]];
    let de = [e0[0] / d[0], e0[2] / d[1]];
    let gmax = friction.mu_static() * pn.iter().copied().fold(0.0, f64::max);
    let mut p = vec![0.0; 2 * n];
    let warm = out.px.len() == n && out.py.len() == n;
    if warm {
        p[..n].copy_from_slice(&out.px);
        p[n..].copy_from_slice(&out.py);
    } else {
        // FASTSIM-like march: s_I = w_I + D p_I + E p_{I+e}, element problem exact.
        for j in 0..ny {
            let mut m_run = friction.mu_static();
            for i in (0..nx).rev() {
                let m = j * nx + i;
                if pn[m] <= 0.0 {
                    continue;
                }
                let (ux, uy) = if i + 1 < nx {
                    (de[0] * p[m + 1], de[1] * p[n + m + 1])
                } else {
                    (0.0, 0.0)
                };
                let q = [-wx[m] / d[0] - ux, -wy[m] / d[1] - uy];
                let pe = match extra.memory {
                    Memory::None => element(q, d, pn[m], friction).0,
                    Memory::Steady { c, t0 } | Memory::Previous { c, t0, .. } => {
                        let mm = match extra.memory {
                            Memory::Previous { mu_prev, .. } => mu_prev[m],
                            _ => m_run,
                        };
                        let law = MemoryLaw {
                            base: friction,
                            m: mm,
                            c,
                            t0,
                        };
                        let (pe, t, _) = element(q, d, pn[m], &law);
                        m_run = law.mu_t(t).0;
                        pe
                    }
                };
                p[m] = pe[0];
                p[n + m] = pe[1];
            }
        }
    }
    for m in 0..n {
        if pn[m] <= 0.0 {
            p[m] = 0.0;
            p[n + m] = 0.0;
        }
    }
    // Residual scale: μ p_max, or twice the largest initial traction when that is smaller
    // (the linear limit with a huge μ).
    let pinit = (0..n).map(|m| p[m].hypot(p[n + m])).fold(0.0, f64::max);
    let gmax = if pinit > 0.0 {
        gmax.min(2.0 * pinit)
    } else {
        gmax
    };
    let mut nw = Newton {
        nx,
        ny,
        pn,
        kernel,
        conv,
        friction,
        wx,
        wy,
        d,
        de,
        jp: vec![[0.0; 4]; n],
        memory: extra.memory,
        jm: vec![[0.0; 2]; n],
        muq: vec![[0.0; 2]; n],
        mum: vec![0.0; n],
        mu: vec![0.0; n],
        slipping: vec![false; n],
        kx: vec![0.0; n],
        ky: vec![0.0; n],
    };
    let (mut sx, mut sy) = (vec![0.0; n], vec![0.0; n]);
    let mut f = vec![0.0; 2 * n];
    let mut rhs = vec![0.0; 2 * n];
    let mut step = vec![0.0; 2 * n];
    let mut trial = vec![0.0; 2 * n];
    let mut fnorm = nw.residual(&p, &mut f, &mut sx, &mut sy);
    let inf = |f: &[f64]| f.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let mut finf = inf(&f);
    let mut iters = 0;
    let mut products = 0;
    // Eisenstat–Walker forcing (choice 2): loose GMRES while the contact set is still wrong,
    // tighter as Newton converges; never looser than 0.1 nor tighter than `gmres_rtol`.
    let mut forcing = 0.1_f64.max(opts.gmres_rtol);
    let mut gwork = GmresWork::default();
    let mut fnorm_prev = fnorm;
    while finf > opts.tol * gmax && iters < opts.max_newton {
        iters += 1;
        if iters > 1 {
            let ratio = fnorm / fnorm_prev;
            forcing = (0.9 * ratio * ratio).clamp(opts.gmres_rtol, 0.1_f64.max(opts.gmres_rtol));
        }
        fnorm_prev = fnorm;
        for (r, fi) in rhs.iter_mut().zip(&f) {
            *r = -fi;
        }
        let (prods, _) = gmres(
            &mut nw,
            &rhs,
            &mut step,
            opts.gmres_restart,
            opts.gmres_max,
            forcing,
            &mut gwork,
        );
        products += prods;
        // the preconditioned solution is z; gmres returns x in the original variables
        let mut alpha = 1.0;
        let mut accepted = false;
        // sufficient decrease of ‖F‖₂ (Armijo, c = 1e-4). A nonmonotone acceptance (1.5 ‖F‖)
        // halves the Newton steps on the S2 series but cycles on some partial-slip points.
        for _ in 0..12 {
            for k in 0..2 * n {
                trial[k] = p[k] + alpha * step[k];
            }
            let fn_try = nw.residual(&trial, &mut f, &mut sx, &mut sy);
            if fn_try < (1.0 - 1e-4 * alpha) * fnorm {
                fnorm = fn_try;
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if !accepted {
            // keep the last (smallest) step: the residual was evaluated there
            fnorm = f.iter().map(|v| v * v).sum::<f64>().sqrt();
        }
        p.copy_from_slice(&trial);
        finf = inf(&f);
    }
    let da = grid.area();
    out.px.clear();
    out.px.extend_from_slice(&p[..n]);
    out.py.clear();
    out.py.extend_from_slice(&p[n..]);
    out.sx.clone_from(&sx);
    out.sy.clone_from(&sy);
    out.adhesion.clear();
    out.adhesion.resize(n, false);
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    let (mut nadh, mut nslip) = (0, 0);
    for j in 0..ny {
        let y = grid.y(j);
        for i in 0..nx {
            let m = j * nx + i;
            if pn[m] <= 0.0 {
                out.sx[m] = 0.0;
                out.sy[m] = 0.0;
                continue;
            }
            if nw.slipping[m] {
                nslip += 1;
            } else {
                out.adhesion[m] = true;
                nadh += 1;
            }
            fx += p[m];
            fy += p[n + m];
            mz += grid.x(i) * p[n + m] - y * p[m];
        }
    }
    out.force = [fx * da, fy * da, mz * da];
    out.n_adhesion = nadh;
    out.n_slip = nslip;
    out.newton_steps = iters;
    out.gmres_products = products;
    out.mu.clone_from(&nw.mu);
    if finf > opts.tol * gmax {
        out.px.clear(); // no warm start from a failed solve
        out.py.clear();
        return Err(Error::Convergence {
            what: "exact steady rolling (Newton-GMRES)".into(),
            iterations: iters,
            residual: finf / gmax.max(f64::MIN_POSITIVE),
            detail: "largest traction residual relative to max μ p_n".into(),
        });
    }
    Ok(())
}
