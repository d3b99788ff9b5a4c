//! The normal contact problem on the grid: find the element pressures `p ≥ 0` with
//! `Σ p dA = N` such that the deformed gap `e = h + A p - δ` is `≥ 0`, and `e = 0` where
//! `p > 0` (complementarity). Polonsky & Keer's (1999) constrained conjugate gradient, with
//! the total force prescribed: CG on the current contact set, projection on `p ≥ 0`, and
//! re-entry of the elements that overlap (`p = 0`, `e < 0`) with a steepest-descent restart.
//! Each iteration costs two FFT convolutions ([`super::convolution`]).

use super::convolution::{Convolver, Spectrum};
use super::grid::Grid;
use crate::error::{Error, Result};

/// Pressure field and approach of a solved normal problem.
#[derive(Debug, Clone, PartialEq)]
pub struct NormalSolution {
    /// Pressure per element (Pa), index `j·nx + i`.
    pub pressure: Vec<f64>,
    /// Approach `δ` (m): the rigid overlap of the undeformed surfaces.
    pub approach: f64,
    /// CG iterations used.
    pub iterations: usize,
}

impl NormalSolution {
    pub fn max_pressure(&self) -> f64 {
        self.pressure.iter().copied().fold(0.0, f64::max)
    }
    /// Number of elements in contact (`p > 0`).
    pub fn contact_elements(&self) -> usize {
        self.pressure.iter().filter(|&&p| p > 0.0).count()
    }
}

/// Relative L1 change of the pressure at which the CG stops.
pub const NORMAL_TOL: f64 = 1e-10;
/// Iteration cap of the CG.
pub const NORMAL_MAX_ITER: usize = 2000;

/// Solve with the normal influence kernel's spectrum `an` (built on `grid` by the caller).
pub fn solve_normal_with(
    grid: &Grid,
    gap: &[f64],
    normal_force: f64,
    conv: &mut Convolver,
    an: &Spectrum,
) -> Result<NormalSolution> {
    let n = grid.len();
    if gap.len() != n {
        return Err(Error::input(
            "gap",
            format!("has {} values, the grid {n} elements", gap.len()),
        ));
    }
    if let Some(bad) = gap.iter().find(|v| !v.is_finite()) {
        return Err(Error::input("gap", format!("must be finite, got {bad}")));
    }
    let da = grid.area();
    let hmin = gap.iter().copied().fold(f64::INFINITY, f64::min);
    // Start: uniform pressure on the elements nearest to touching (lower half of the gap range).
    let hmax = gap.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let cut = hmin + 0.5 * (hmax - hmin);
    let mut p: Vec<f64> = gap
        .iter()
        .map(|&h| if h <= cut { 1.0 } else { 0.0 })
        .collect();
    let s: f64 = p.iter().sum::<f64>() * da;
    p.iter_mut().for_each(|v| *v *= normal_force / s);
    let mut u = vec![0.0; n];
    let mut g = vec![0.0; n];
    let mut t = vec![0.0; n];
    let mut r = vec![0.0; n];
    let mut p_old = vec![0.0; n];
    let (mut delta_flag, mut g_old) = (false, 1.0);
    let mut err = f64::INFINITY;
    for it in 1..=NORMAL_MAX_ITER {
        conv.apply(an, &p, &mut u);
        let mut gbar = 0.0;
        let mut nc = 0usize;
        for k in 0..n {
            g[k] = u[k] + gap[k];
            if p[k] > 0.0 {
                gbar += g[k];
                nc += 1;
            }
        }
        if nc == 0 {
            return Err(Error::Convergence {
                what: "normal contact (CG)".into(),
                iterations: it,
                residual: f64::NAN,
                detail: "empty contact set".into(),
            });
        }
        gbar /= nc as f64;
        let mut gg = 0.0;
        for k in 0..n {
            g[k] -= gbar;
            if p[k] > 0.0 {
                gg += g[k] * g[k];
            }
        }
        let beta = if delta_flag { gg / g_old } else { 0.0 };
        for k in 0..n {
            t[k] = if p[k] > 0.0 { g[k] + beta * t[k] } else { 0.0 };
        }
        g_old = gg;
        conv.apply(an, &t, &mut r);
        let rbar = (0..n).filter(|&k| p[k] > 0.0).map(|k| r[k]).sum::<f64>() / nc as f64;
        let (mut num, mut den) = (0.0, 0.0);
        for k in 0..n {
            if p[k] > 0.0 {
                num += g[k] * t[k];
                den += (r[k] - rbar) * t[k];
            }
        }
        let tau = if den > 0.0 { num / den } else { 0.0 };
        p_old.copy_from_slice(&p);
        for k in 0..n {
            if p[k] > 0.0 {
                p[k] = (p[k] - tau * t[k]).max(0.0);
            }
        }
        let mut overlap = false;
        for k in 0..n {
            if p_old[k] <= 0.0 && g[k] < 0.0 {
                p[k] -= tau * g[k];
                overlap = true;
            }
        }
        delta_flag = !overlap;
        let total: f64 = p.iter().sum::<f64>() * da;
        if total.is_nan() || total <= 0.0 {
            return Err(Error::Convergence {
                what: "normal contact (CG)".into(),
                iterations: it,
                residual: f64::NAN,
                detail: "pressure vanished".into(),
            });
        }
        let sc = normal_force / total;
        p.iter_mut().for_each(|v| *v *= sc);
        err = p
            .iter()
            .zip(&p_old)
            .map(|(a, b)| (a - b).abs())
            .sum::<f64>()
            * da
            / normal_force;
        if err < NORMAL_TOL {
            conv.apply(an, &p, &mut u);
            let (mut s, mut c) = (0.0, 0usize);
            for k in 0..n {
                if p[k] > 0.0 {
                    s += u[k] + gap[k];
                    c += 1;
                }
            }
            return Ok(NormalSolution {
                pressure: p,
                approach: s / c as f64,
                iterations: it,
            });
        }
    }
    Err(Error::Convergence {
        what: "normal contact (CG)".into(),
        iterations: NORMAL_MAX_ITER,
        residual: err,
        detail: "relative L1 change of the pressure".into(),
    })
}
