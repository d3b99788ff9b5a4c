//! Kalker's linear creep coefficients from the exact solver's linear limit, and the
//! saturation creepage of the exact theory.
//!
//! Coefficients (as CONTACT's extraction in the reference folder): an ellipse with the
//! semi-axes prescribed (`a` rolling, `b = a/(a/b)`, Hertzian gap from the semi-axes,
//! `N = (2/3)π a b · 1 GPa`), the normal problem on the grid, then three steady-rolling
//! solves with tiny creepages in full adhesion (`μ = 10⁶`, the linear limit: no element
//! slips), and with the nominal `c = √(ab)`:
//! `C11 = -Fx/(G c² ξ)`, `C22 = -Fy/(G c² η)`, `C23 = -Fy/(G c³ φ)`, `C33 = -Mz/(G c⁴ φ)`.
//! C33 converges only to first order in `dx` (its error grows like C23/c as b/a → 0), so
//! [`exact_creep_coefficients_extrapolated`] Richardson-extrapolates two grids, `nx` and
//! `2nx` elements along the rolling direction: `C = 2 C(2nx) - C(nx)`.

use super::solver::ExactSolver;
use super::tangential::LocalFriction;
use crate::error::{Error, Result, positive};
use crate::mechanics::hertz::poisson_check;
use crate::mechanics::patch::Patch;
use crate::mechanics::saturation::{she_saturation, unit_direction};
use std::f64::consts::PI;

/// `[C11, C22, C23, C33]` of the ellipse `a/b` on an `nx × ny` grid (factor 1.05), linear
/// limit. `a_over_b` in [0.01, 100], ν in [0, 0.5].
pub fn exact_creep_coefficients(
    a_over_b: f64,
    poisson: f64,
    nx: usize,
    ny: usize,
) -> Result<[f64; 4]> {
    positive("a_over_b", a_over_b)?;
    if !(0.01..=100.0).contains(&a_over_b) {
        return Err(Error::input(
            "a_over_b",
            format!("must be in [0.01, 100], got {a_over_b}"),
        ));
    }
    poisson_check("poisson", poisson)?;
    let g = 81e9;
    let a = 8e-3;
    let b = a / a_over_b;
    let n = 2.0 / 3.0 * PI * a * b * 1e9;
    let patch = Patch::new(n, a, b, g, poisson)?;
    let solver = ExactSolver::new(nx, ny, 1.05)?;
    let c = (a * b).sqrt();
    let fr = LocalFriction::Coulomb { mu: 1e6 };
    let s = 1e-6;
    let fx = solver.force(&patch, [s, 0.0, 0.0], &fr)?;
    let fy = solver.force(&patch, [0.0, s, 0.0], &fr)?;
    let fp = solver.force(&patch, [0.0, 0.0, s / c], &fr)?;
    let gc2 = g * c * c;
    Ok([
        -fx[0] / (gc2 * s),
        -fy[1] / (gc2 * s),
        -fp[1] / (gc2 * c * (s / c)),
        -fp[2] / (gc2 * c * c * (s / c)),
    ])
}

/// [`exact_creep_coefficients`] on `nx × ny` and `2nx × ny`, Richardson-extrapolated with
/// first order in `dx`: `2 C(2nx) - C(nx)`.
pub fn exact_creep_coefficients_extrapolated(
    a_over_b: f64,
    poisson: f64,
    nx: usize,
    ny: usize,
) -> Result<[f64; 4]> {
    let c1 = exact_creep_coefficients(a_over_b, poisson, nx, ny)?;
    let c2 = exact_creep_coefficients(a_over_b, poisson, 2 * nx, ny)?;
    Ok([0, 1, 2, 3].map(|k| 2.0 * c2[k] - c1[k]))
}

/// The saturation creepage κ of the exact theory: the `γ_tot` (as
/// [`crate::mechanics::saturation`], scaled direction `ĉ` with `γ_tot(ĉ) = 1`) at which no
/// element of the patch adheres any more, Coulomb friction `mu`. Found by bisection to a
/// relative 1e-3 (the adhesion count is an integer of the grid, so κ is resolved to about
/// one element's worth of creepage). Returns `f64::INFINITY` if an adhesion zone survives
/// 1000 × the SHE estimate (a spin pole in the patch).
pub fn exact_saturation_creepage(
    solver: &ExactSolver,
    patch: &Patch,
    mu: f64,
    direction: [f64; 3],
    include_spin: bool,
) -> Result<f64> {
    let c = unit_direction(patch, mu, direction, include_spin)?;
    let fr = LocalFriction::Coulomb { mu };
    let adheres = |k: f64| -> Result<bool> {
        let s = solver.solve(patch, c.map(|v| v * k), &fr)?;
        Ok(s.tangential.n_adhesion > 0)
    };
    // start from SHE's estimate 3μN/|F_lin(ĉ)|
    let start = she_saturation(patch, mu, c)?;
    let (mut lo, mut hi) = (0.0, start);
    while adheres(hi)? {
        lo = hi;
        hi *= 2.0;
        if hi > 1000.0 * start {
            return Ok(f64::INFINITY);
        }
    }
    while hi - lo > 1e-3 * hi {
        let mid = 0.5 * (lo + hi);
        if adheres(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}
