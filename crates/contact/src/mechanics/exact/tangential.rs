//! The tangential problem of steady rolling (Kalker's exact theory, CONTACT's `T = 3`).
//!
//! Unknown: the traction `p = (px, py)` on the wheel per element. The relative slip (per unit
//! rolling distance, wheel minus rail) is `s = w - ∂u/∂x`, with the rigid slip
//! `w = (ξ - φ y, η + φ x)` and `u = A p` the tangential displacement difference; material
//! flows from the leading edge (`+x`) to the trailing edge. Discretised as CONTACT with the
//! backward (upstream) difference over `DQ = DX`:
//! `s_I = w_I + (u_I - u(x_I + dx))/dx = w_I + (1/dx) Σ_J B(I - J) p_J`,
//! `B(k) = A(k) - A(k + e_x)` (a convolution, by the FFT).
//! Friction per element: `|p_I| ≤ g_I = μ(V|s_I|) p_n,I`; `s_I = 0` where `|p_I| < g_I`
//! (adhesion), `p_I = -g_I s_I/|s_I|` where it slips.
//!
//! **Solver: nonlinear block Gauss–Seidel** over the elements, swept from the leading edge
//! to the trailing edge (FASTSIM's marching order). Why: `B` is dominated by its diagonal
//! and the upstream neighbour, `B(-e_x) = A(-e_x) - A(0) ≈ -B(0)`, which is exactly the
//! lower-triangular part in this order, so each sweep is a FASTSIM-like march with the
//! elastic far field lagged; the element problem (a 2 × 2 diagonal system on Coulomb's
//! circle, one scalar equation for `|s|`) is solved exactly, also for falling friction.
//! Each sweep starts from the exact slip (one FFT product); the slips of the elements still
//! to be visited are updated after every element change within a window of the kernel
//! (`WX` cells downstream, `WY` rows each side); the rest of the coupling is lagged one
//! sweep. The iteration stops when the largest traction change of a sweep is below
//! `tol · max g`; a final FFT product gives the slip that is reported.

use super::convolution::{Convolver, Spectrum};
use super::grid::Grid;
use crate::error::{Error, Result};

/// Window of the in-sweep slip update: `WX` cells downstream, `WY` rows either side.
pub const WX: usize = 8;
pub const WY: usize = 3;

/// Friction law applied element by element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LocalFriction {
    /// Coulomb, one μ.
    Coulomb { mu: f64 },
    /// μ of the local slip speed `w = V|s|` (m/s), Polach's form
    /// `μ = μ0 ((1 - A) e^(-B w) + A)`, `A = μ∞/μ0`, `B` (s/m) = ln 2/s½ for CONTACT's
    /// exponential law `μ∞ + (μ0 - μ∞) e^(-ln2 w/s½)`; `speed` `V` (m/s).
    SlipVelocity {
        mu0: f64,
        a_ratio: f64,
        b_decay: f64,
        speed: f64,
    },
}

impl LocalFriction {
    /// `(μ, dμ/dt)` at the dimensionless slip `t = |s|`.
    #[inline]
    fn mu(&self, t: f64) -> (f64, f64) {
        match *self {
            LocalFriction::Coulomb { mu } => (mu, 0.0),
            LocalFriction::SlipVelocity {
                mu0,
                a_ratio,
                b_decay,
                speed,
            } => {
                let k = b_decay * speed;
                let e = (-k * t).exp();
                (mu0 * ((1.0 - a_ratio) * e + a_ratio), -mu0 * (1.0 - a_ratio) * k * e)
            }
        }
    }

    pub fn mu_static(&self) -> f64 {
        self.mu(0.0).0
    }
}

/// The element problem. `q`: traction that would make the slip vanish, `d`: diagonal of the
/// element's own slip response, `pn`: pressure. Returns `(p, |s|, slipping)`.
#[inline]
fn element(q: [f64; 2], d: [f64; 2], pn: f64, fr: &LocalFriction) -> ([f64; 2], f64, bool) {
    let g0 = fr.mu(0.0).0 * pn;
    let qn = q[0].hypot(q[1]);
    if qn <= g0 {
        return (q, 0.0, false);
    }
    // Σ (d_k q_k/(t + g(t) d_k))² = 1 for the slip t = |s| > 0; f(0) > 0, f(|Dq|) ≤ 0.
    let dq = [d[0] * q[0], d[1] * q[1]];
    let f = |t: f64| -> (f64, f64) {
        let (mu, dmu) = fr.mu(t);
        let g = mu * pn;
        let dg = dmu * pn;
        let (mut v, mut dv) = (-1.0, 0.0);
        for k in 0..2 {
            let den = t + g * d[k];
            let z = dq[k] / den;
            v += z * z;
            dv += -2.0 * z * z / den * (1.0 + dg * d[k]);
        }
        (v, dv)
    };
    let (mut lo, mut hi) = (0.0, dq[0].hypot(dq[1]));
    let mut t = 0.0;
    for _ in 0..100 {
        let (v, dv) = f(t);
        if v > 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        let mut tn = if dv < 0.0 { t - v / dv } else { f64::NAN };
        if !(tn > lo && tn < hi) {
            tn = 0.5 * (lo + hi);
        }
        let conv = (tn - t).abs() <= 1e-15 * tn.max(1e-300) || hi - lo <= 1e-15 * hi;
        t = tn;
        if conv {
            break;
        }
    }
    let g = fr.mu(t).0 * pn;
    let p = [
        g * dq[0] / (t + g * d[0]),
        g * dq[1] / (t + g * d[1]),
    ];
    (p, t, true)
}

/// The steady-rolling operator on one grid: spectra of `B/dx` and its window.
#[derive(Debug, Clone)]
pub struct RollingKernel {
    pub bxx: Spectrum,
    pub bxy: Spectrum,
    pub byy: Spectrum,
    /// `[Bxx, Bxy, Byy]/dx` at offsets `kx = -WX..=0`, `ky = -WY..=WY`.
    pub window: Vec<[f64; 3]>,
}

impl RollingKernel {
    /// `a(kx, ky) = [A_n, A_xx, A_xy, A_yy]` at index offsets.
    pub fn new(conv: &mut Convolver, dx: f64, a: impl Fn(i64, i64) -> [f64; 4]) -> Self {
        let b = |kx: i64, ky: i64, c: usize| (a(kx, ky)[c] - a(kx + 1, ky)[c]) / dx;
        let bxx = conv.spectrum(|x, y| b(x, y, 1));
        let bxy = conv.spectrum(|x, y| b(x, y, 2));
        let byy = conv.spectrum(|x, y| b(x, y, 3));
        let mut window = Vec::new();
        for ky in -(WY as i64)..=(WY as i64) {
            for kx in -(WX as i64)..=0 {
                window.push([b(kx, ky, 1), b(kx, ky, 2), b(kx, ky, 3)]);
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
    fn w(&self, kx: i64, ky: i64) -> [f64; 3] {
        self.window[((ky + WY as i64) as usize) * (WX + 1) + (kx + WX as i64) as usize]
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
    /// Gauss–Seidel sweeps used.
    pub sweeps: usize,
}

/// Iteration controls of the tangential solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentialOptions {
    /// Stop when the largest traction change of a sweep is below `tol · max g`.
    pub tol: f64,
    pub max_sweeps: usize,
}

impl Default for TangentialOptions {
    fn default() -> Self {
        Self {
            tol: 1e-9,
            max_sweeps: 500,
        }
    }
}

/// Solve the steady-rolling problem for the pressure `pn` on `grid`. `p` holds the initial
/// traction guess on entry (zeros are fine) and is overwritten by `out`'s traction.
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
    let (nx, ny) = (grid.nx, grid.ny);
    let n = grid.len();
    let [xi, eta, phi] = creepage;
    out.px.resize(n, 0.0);
    out.py.resize(n, 0.0);
    out.sx.resize(n, 0.0);
    out.sy.resize(n, 0.0);
    out.adhesion.clear();
    out.adhesion.resize(n, false);
    let (px, py, sx, sy) = (&mut out.px, &mut out.py, &mut out.sx, &mut out.sy);
    let mut wx = vec![0.0; n];
    let mut wy = vec![0.0; n];
    for j in 0..ny {
        for i in 0..nx {
            let k = j * nx + i;
            wx[k] = xi - phi * grid.y(j);
            wy[k] = eta + phi * grid.x(i);
            if pn[k] <= 0.0 {
                px[k] = 0.0;
                py[k] = 0.0;
            }
        }
    }
    let d0 = kernel.w(0, 0);
    let d = [d0[0], d0[2]];
    let gmax = friction.mu_static() * pn.iter().copied().fold(0.0, f64::max);
    let slip = |px: &[f64], py: &[f64], sx: &mut [f64], sy: &mut [f64], conv: &mut Convolver| {
        conv.apply2(
            &kernel.bxx, &kernel.bxy, &kernel.bxy, &kernel.byy, px, py, sx, sy,
        );
        for k in 0..n {
            sx[k] += wx[k];
            sy[k] += wy[k];
        }
    };
    let mut sweeps = 0;
    let mut change = f64::INFINITY;
    while sweeps < opts.max_sweeps {
        sweeps += 1;
        slip(px, py, sx, sy, conv);
        change = 0.0;
        for i in (0..nx).rev() {
            for j in 0..ny {
                let k = j * nx + i;
                if pn[k] <= 0.0 {
                    continue;
                }
                let q = [px[k] - sx[k] / d[0], py[k] - sy[k] / d[1]];
                let (p, _, _) = element(q, d, pn[k], friction);
                let dpx = p[0] - px[k];
                let dpy = p[1] - py[k];
                if dpx == 0.0 && dpy == 0.0 {
                    continue;
                }
                change = change.max(dpx.abs().max(dpy.abs()));
                px[k] = p[0];
                py[k] = p[1];
                // slips of the elements visited after this one, within the window
                let j0 = j.saturating_sub(WY);
                let j1 = (j + WY).min(ny - 1);
                let i0 = i.saturating_sub(WX);
                for jj in j0..=j1 {
                    let ky = jj as i64 - j as i64;
                    let ie = if jj > j { i } else { i.saturating_sub(1) };
                    if jj <= j && i == 0 {
                        continue;
                    }
                    for ii in i0..=ie {
                        let kx = ii as i64 - i as i64;
                        let b = kernel.w(kx, ky);
                        let m = jj * nx + ii;
                        sx[m] += b[0] * dpx + b[1] * dpy;
                        sy[m] += b[1] * dpx + b[2] * dpy;
                    }
                }
            }
        }
        if change <= opts.tol * gmax {
            break;
        }
    }
    // Final: the exact slip of the final traction, and the element states from it.
    slip(px, py, sx, sy, conv);
    let da = grid.area();
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    let (mut nadh, mut nslip) = (0, 0);
    for j in 0..ny {
        let y = grid.y(j);
        for i in 0..nx {
            let k = j * nx + i;
            if pn[k] <= 0.0 {
                sx[k] = 0.0;
                sy[k] = 0.0;
                continue;
            }
            let g = friction.mu(sx[k].hypot(sy[k])).0 * pn[k];
            // adhesion: traction strictly inside the bound (CONTACT's element count)
            if px[k].hypot(py[k]) < g * (1.0 - 1e-9) {
                out.adhesion[k] = true;
                nadh += 1;
            } else {
                nslip += 1;
            }
            fx += px[k];
            fy += py[k];
            mz += grid.x(i) * py[k] - y * px[k];
        }
    }
    out.force = [fx * da, fy * da, mz * da];
    out.n_adhesion = nadh;
    out.n_slip = nslip;
    out.sweeps = sweeps;
    if change > opts.tol * gmax {
        return Err(Error::Convergence {
            what: "exact steady rolling (Gauss-Seidel)".into(),
            iterations: sweeps,
            residual: change / gmax.max(f64::MIN_POSITIVE),
            detail: "largest traction change of the last sweep relative to max μ p_n".into(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn element_problem_on_the_circle() {
        let fr = LocalFriction::Coulomb { mu: 0.3 };
        let d = [2.0, 1.5];
        // inside: adhesion, p = q
        let (p, t, slip) = element([0.1, 0.1], d, 1.0, &fr);
        assert!(!slip && t == 0.0 && p == [0.1, 0.1]);
        // outside: |p| = g and s = D(p - q) ∥ -p
        let q = [1.0, -0.4];
        let (p, t, slip) = element(q, d, 1.0, &fr);
        assert!(slip && t > 0.0);
        assert!((p[0].hypot(p[1]) - 0.3).abs() < 1e-13);
        let s = [d[0] * (p[0] - q[0]), d[1] * (p[1] - q[1])];
        assert!((s[0].hypot(s[1]) - t).abs() < 1e-12);
        assert!((s[0] * p[1] - s[1] * p[0]).abs() < 1e-12 && s[0] * p[0] < 0.0);
        // falling friction: the bound is μ(t)
        let ff = LocalFriction::SlipVelocity {
            mu0: 0.35,
            a_ratio: 0.35,
            b_decay: 5.94,
            speed: 16.667,
        };
        let (p, t, _) = element([2.0, 0.5], d, 1.0, &ff);
        assert!((p[0].hypot(p[1]) - ff.mu(t).0).abs() < 1e-12);
    }
}
