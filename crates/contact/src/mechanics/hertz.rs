//! Hertz elliptic contact, solved exactly with Carlson's elliptic integrals, and the
//! multi-Hertzian zone law used by the curving solver.
//!
//! Gap of the undeformed surfaces `h = A x² + B y²` (`x` rolling, `y` lateral, curvature
//! sums `A, B` in 1/m). With `α ≥ β` the semi-axes of the ellipse, `k' = β/α`, the
//! pressure `p = p0 √(1 - x²/a² - y²/b²)`, `N = (2/3) π a b p0` and (Johnson 1985, §3.5,
//! written with Carlson's forms so nothing cancels near `k' = 1`):
//!
//! * `A_min = p0 β/(E* α²) · R_D(0, k'², 1)/3`, `A_max = p0 β/(E* α²) · R_D(0, 1, k'²)/3`,
//! * approach `δ = p0 β/E* · R_F(0, k'², 1)` (= `p0 β K(e)/E*`),
//!
//! the major axis lying along the smaller curvature. `1/E* = (1-ν1²)/E1 + (1-ν2²)/E2`.

use super::elliptic::{carlson_rd, carlson_rf};
use crate::error::{Error, Result, finite, positive};
use std::f64::consts::PI;

/// Contact modulus `E*` with `1/E* = (1-ν1²)/E1 + (1-ν2²)/E2` (Pa).
pub fn contact_modulus(e1: f64, nu1: f64, e2: f64, nu2: f64) -> Result<f64> {
    positive("youngs_modulus", e1)?;
    positive("youngs_modulus_rail", e2)?;
    poisson_check("poisson", nu1)?;
    poisson_check("poisson_rail", nu2)?;
    Ok(1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2))
}

/// `E*` of two bodies of one material given by shear modulus and Poisson ratio:
/// `E* = G/(1-ν)` (as CONTACT's `e_star`).
pub fn contact_modulus_shear(shear_modulus: f64, poisson: f64) -> Result<f64> {
    positive("shear_modulus", shear_modulus)?;
    poisson_check("poisson", poisson)?;
    Ok(shear_modulus / (1.0 - poisson))
}

/// Poisson's ratio in `[0, 0.5]`; the error names the argument.
pub fn poisson_check(name: &str, nu: f64) -> Result<f64> {
    if nu.is_finite() && (0.0..=0.5).contains(&nu) {
        Ok(nu)
    } else {
        Err(Error::input(name, format!("must be in [0, 0.5], got {nu}")))
    }
}

/// A Hertzian contact patch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hertz {
    /// Normal load `N` (N).
    pub normal_force: f64,
    /// Semi-axis in the rolling direction `a` (m).
    pub a: f64,
    /// Lateral semi-axis `b` (m).
    pub b: f64,
    /// Approach (mutual penetration of the undeformed bodies) `δ` (m).
    pub approach: f64,
    /// Peak pressure `p0 = 3N/(2πab)` (Pa).
    pub max_pressure: f64,
    /// Linearised normal stiffness `dN/dδ = 3N/(2δ)` (N/m).
    pub stiffness: f64,
    /// Curvature sums `[A, B]` of the gap `h = A x² + B y²` (1/m).
    pub curvature: [f64; 2],
}

/// Dimensionless Hertz shape of ratio `k' = β/α`: `(R_D(0,k'²,1), R_D(0,1,k'²), R_F(0,k'²,1))`.
fn shape(kp: f64) -> (f64, f64, f64) {
    let m1 = kp * kp;
    (
        carlson_rd(0.0, m1, 1.0),
        carlson_rd(0.0, 1.0, m1),
        carlson_rf(0.0, m1, 1.0),
    )
}

/// Solve `R_D(0,1,k'²)/R_D(0,k'²,1) = ratio` (≥ 1) for `k'` in (0, 1] by Illinois regula
/// falsi on `ln k'` (the function is monotone).
fn axis_ratio(ratio: f64) -> f64 {
    if ratio <= 1.0 + 1e-14 {
        return 1.0;
    }
    let f = |u: f64| {
        let (d1, d2, _) = shape(u.exp());
        (d2 / d1).ln() - ratio.ln()
    };
    // Bracket in u = ln k': f(0) = -ln r < 0 and f decreases with k', so a small enough k'
    // gives f > 0; start just below the classical estimate k' ≈ r^(-2/3).
    let (mut lo, mut hi) = (ratio.powf(-2.0 / 3.0).ln() - 1.0, 0.0_f64);
    while f(lo) < 0.0 && lo > -40.0 {
        lo -= 2.0;
    }
    let (mut flo, mut fhi) = (f(lo), f(hi));
    let mut side = 0;
    for _ in 0..200 {
        let u = (lo * fhi - hi * flo) / (fhi - flo);
        let fu = f(u);
        if fu.abs() < 1e-15 || (hi - lo).abs() < 1e-15 {
            return u.exp();
        }
        if fu > 0.0 {
            lo = u;
            flo = fu;
            if side == 1 {
                fhi *= 0.5;
            }
            side = 1;
        } else {
            hi = u;
            fhi = fu;
            if side == -1 {
                flo *= 0.5;
            }
            side = -1;
        }
    }
    (0.5 * (lo + hi)).exp()
}

/// Hertz contact from the load and the curvature sums `A` (rolling) and `B` (lateral).
pub fn hertz(
    normal_force: f64,
    curvature_long: f64,
    curvature_lat: f64,
    e_star: f64,
) -> Result<Hertz> {
    positive("normal_force", normal_force)?;
    positive("curvature_long", curvature_long)?;
    positive("curvature_lat", curvature_lat)?;
    positive("e_star", e_star)?;
    let (amin, amax) = if curvature_long <= curvature_lat {
        (curvature_long, curvature_lat)
    } else {
        (curvature_lat, curvature_long)
    };
    if amax / amin > 1e8 {
        return Err(Error::input(
            "curvature_lat",
            format!(
                "curvature ratio {:.3e} beyond 1e8: not a point contact",
                amax / amin
            ),
        ));
    }
    let kp = axis_ratio(amax / amin);
    let (d1, _, rf) = shape(kp);
    // 3N/(2π α³) = 3 E* A_min / R_D(0,k'²,1)
    let alpha = (normal_force * d1 / (2.0 * PI * e_star * amin)).cbrt();
    let beta = kp * alpha;
    let (a, b) = if curvature_long <= curvature_lat {
        (alpha, beta)
    } else {
        (beta, alpha)
    };
    Ok(finish(
        normal_force,
        a,
        b,
        beta,
        rf,
        e_star,
        [curvature_long, curvature_lat],
    ))
}

fn finish(n: f64, a: f64, b: f64, beta: f64, rf: f64, e_star: f64, curvature: [f64; 2]) -> Hertz {
    let p0 = 3.0 * n / (2.0 * PI * a * b);
    let approach = p0 * beta / e_star * rf;
    Hertz {
        normal_force: n,
        a,
        b,
        approach,
        max_pressure: p0,
        stiffness: 1.5 * n / approach,
        curvature,
    }
}

/// Hertz contact with the semi-axes prescribed (as CONTACT's `IPOTCN = -3`): the
/// curvatures and the approach follow.
pub fn hertz_from_semi_axes(normal_force: f64, a: f64, b: f64, e_star: f64) -> Result<Hertz> {
    positive("normal_force", normal_force)?;
    positive("a", a)?;
    positive("b", b)?;
    positive("e_star", e_star)?;
    let (alpha, beta) = if a >= b { (a, b) } else { (b, a) };
    let kp = beta / alpha;
    let (d1, d2, rf) = shape(kp);
    let p0 = 3.0 * normal_force / (2.0 * PI * a * b);
    let scale = p0 * beta / (e_star * alpha * alpha) / 3.0;
    let (amin, amax) = (scale * d1, scale * d2);
    let curv = if a >= b { [amin, amax] } else { [amax, amin] };
    Ok(finish(normal_force, a, b, beta, rf, e_star, curv))
}

/// One Hertzian zone of the multi-Hertzian normal contact: `N = K δ^1.5`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzZone {
    /// Normal force `N = K δ^1.5` (N); 0 when the zone is open.
    pub normal_force: f64,
    /// `K` (N/m^1.5), from the local curvatures and `E*` only.
    pub coefficient: f64,
    /// `dN/dδ = 1.5 K δ^0.5 = 3N/(2δ)` (N/m); 0 when open.
    pub stiffness: f64,
    /// Semi-axes (m), 0 when open.
    pub a: f64,
    pub b: f64,
    /// Peak pressure (Pa), 0 when open.
    pub max_pressure: f64,
}

/// Multi-Hertzian zone law. `penetration` is `δ = -min(gap)` over the zone, measured along
/// the zone's contact normal between the *undeformed* profiles (the rigid-body overlap
/// equals the Hertz approach); `δ ≤ 0` means the zone is open and carries nothing.
/// `curvature_long`, `curvature_lat` are the zone's curvature sums at the gap minimum.
pub fn hertz_zone(
    penetration: f64,
    curvature_long: f64,
    curvature_lat: f64,
    e_star: f64,
) -> Result<HertzZone> {
    finite("penetration", penetration)?;
    // K from the unit-load solution: δ ∝ N^(2/3), so K = δ(N=1)^(-3/2).
    let unit = hertz(1.0, curvature_long, curvature_lat, e_star)?;
    let k = unit.approach.powf(-1.5);
    if penetration <= 0.0 {
        return Ok(HertzZone {
            normal_force: 0.0,
            coefficient: k,
            stiffness: 0.0,
            a: 0.0,
            b: 0.0,
            max_pressure: 0.0,
        });
    }
    let n = k * penetration.powf(1.5);
    let s = n.cbrt(); // a, b, p0 scale with N^(1/3)
    Ok(HertzZone {
        normal_force: n,
        coefficient: k,
        stiffness: 1.5 * k * penetration.sqrt(),
        a: unit.a * s,
        b: unit.b * s,
        max_pressure: unit.max_pressure * s,
    })
}
