//! Hertzian normal contact, written locally until `contact::mechanics` provides it.
//!
//! TODO(mechanics): use the multi-Hertzian model of `contact::mechanics` through a
//! [`NormalLaw`] adapter.
//!
//! Exact Hertz solution for an elliptical patch (Johnson, *Contact Mechanics*, 1985,
//! §3.5 and §4.2). With `A = (k_wx + k_rx)/2`, `B = (k_wy + k_ry)/2` the relative
//! half-curvatures, the major semi-axis lies in the direction of the smaller of them; with
//! `k = b/a ≤ 1` (minor over major), `e² = 1 - k²` and the complete elliptic integrals
//! `K(e)`, `E(e)` (arithmetic–geometric mean):
//! `B/A = (E/k² - K)/(K - E)` (solved for `k` by safeguarded secant iterations),
//! `A = p0 b (K - E)/(E* e² a²)`, `δ = p0 b K/E*`, `P = (2/3)π a b p0`,
//! `E* = E/(2(1 - ν²))` for two bodies of the same steel. Hence for a penetration `δ`:
//! `a² = δ (K - E)/(K e² A_major)`, `b = k a`, `P = (2/3)π a δ E*/K`.

use crate::wheelrail::{Curvatures, NormalLaw, NormalPatch};
use contact::{Error, Result};
use std::f64::consts::PI;

/// Elastic constants of wheel and rail (same material).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hertz {
    pub young: f64,
    pub poisson: f64,
}

impl Default for Hertz {
    fn default() -> Self {
        Hertz {
            young: 2.1e11,
            poisson: 0.28,
        }
    }
}

/// `(K, E)` of modulus `e = sqrt(1 - k²)`, from the complementary modulus `k` (AGM).
pub fn elliptic_integrals(k: f64) -> (f64, f64) {
    let (mut a, mut g) = (1.0, k);
    let mut sum = 0.5 * (1.0 - k * k);
    let mut weight = 0.5;
    for _ in 0..40 {
        let c = 0.5 * (a - g);
        let next = 0.5 * (a + g);
        g = (a * g).sqrt();
        a = next;
        weight *= 2.0;
        sum += weight * c * c;
        if c.abs() < 1e-17 {
            break;
        }
    }
    let kk = PI / (2.0 * a);
    (kk, kk * (1.0 - sum))
}

/// `B/A` of an ellipse with axis ratio `k = b/a < 1`.
fn curvature_ratio(k: f64) -> f64 {
    let (kk, ee) = elliptic_integrals(k);
    (ee / (k * k) - kk) / (kk - ee)
}

/// Axis ratio `k = minor/major` for the curvature ratio `ratio = B/A >= 1`: secant
/// iterations on `ln(B/A)` against `ln k`, started from the Hamrock–Brewe fit
/// `k ≈ ratio^-0.636 / 1.0339`, then bisection if the secant ever leaves the bracket.
pub fn axis_ratio(ratio: f64) -> f64 {
    if ratio < 1.0 + 1e-9 {
        return 1.0;
    }
    let target = ratio.ln();
    let f = |x: f64| curvature_ratio(x.exp()).ln() - target;
    let (mut lo, mut hi) = ((1e-8f64).ln(), -1e-12f64);
    let mut x0 = (ratio.powf(-0.636) / 1.0339).ln().clamp(lo, hi);
    let mut f0 = f(x0);
    let mut x1 = (x0 + 1e-3).min(hi);
    if x1 == x0 {
        x1 = x0 - 1e-3;
    }
    let mut f1 = f(x1);
    for _ in 0..60 {
        // B/A decreases with k: f > 0 means x is below the root.
        for (x, fx) in [(x0, f0), (x1, f1)] {
            if fx > 0.0 {
                lo = lo.max(x)
            } else {
                hi = hi.min(x)
            }
        }
        let mut x2 = if f1 != f0 {
            x1 - f1 * (x1 - x0) / (f1 - f0)
        } else {
            0.5 * (lo + hi)
        };
        if !(x2 > lo && x2 < hi) {
            x2 = 0.5 * (lo + hi);
        }
        if (x2 - x1).abs() < 1e-14 {
            return x2.exp();
        }
        (x0, f0) = (x1, f1);
        x1 = x2;
        f1 = f(x1);
    }
    x1.exp()
}

impl Hertz {
    /// `E* = E / (2(1 - ν²))`.
    pub fn contact_modulus(&self) -> f64 {
        self.young / (2.0 * (1.0 - self.poisson * self.poisson))
    }
}

impl NormalLaw for Hertz {
    fn patch(&self, penetration: f64, c: &Curvatures) -> Result<NormalPatch> {
        let ax = 0.5 * (c.wheel_long + c.rail_long);
        let by = 0.5 * (c.wheel_lat + c.rail_lat);
        if !(ax > 0.0 && by > 0.0 && ax.is_finite() && by.is_finite()) {
            return Err(Error::input(
                "curvatures",
                format!("relative curvatures must be > 0 (got {ax}, {by}): non-Hertzian contact"),
            ));
        }
        let (small, large) = if ax <= by { (ax, by) } else { (by, ax) };
        let k = axis_ratio(large / small);
        let (kk, ee) = elliptic_integrals(k);
        let e2 = 1.0 - k * k;
        // (K - E)/e² → π/4 for a circle.
        let q = if e2 > 1e-6 {
            (kk - ee) / e2
        } else {
            PI / 4.0 * (1.0 + 0.375 * e2)
        };
        let major = (penetration * q / (kk * small)).sqrt();
        let minor = k * major;
        let force = 2.0 / 3.0 * PI * major * penetration * self.contact_modulus() / kk;
        let (a, b) = if ax <= by {
            (major, minor)
        } else {
            (minor, major)
        };
        Ok(NormalPatch { force, a, b })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sphere of radius Rs on a plane: `W = (4/3) E* sqrt(Rs) δ^1.5`, `a = sqrt(Rs δ)`.
    #[test]
    fn sphere_on_plane() {
        let h = Hertz::default();
        let rs = 0.02;
        let c = Curvatures {
            wheel_long: 1.0 / rs,
            wheel_lat: 1.0 / rs,
            ..Default::default()
        };
        let delta = 1e-5;
        let p = h.patch(delta, &c).unwrap();
        let w = 4.0 / 3.0 * h.contact_modulus() * rs.sqrt() * delta.powf(1.5);
        assert!((p.force / w - 1.0).abs() < 1e-9, "{} {}", p.force, w);
        assert!((p.a / (rs * delta).sqrt() - 1.0).abs() < 1e-9);
        assert!((p.b / p.a - 1.0).abs() < 1e-9);
    }

    /// Elliptic integrals: K(0) = E(0) = π/2; K(e = 1/√2) = 1.854074677301372,
    /// E(1/√2) = 1.350643881047675 (Abramowitz & Stegun, Table 17.1, m = 0.5).
    #[test]
    fn elliptic_integrals_known_values() {
        let (k, e) = elliptic_integrals(1.0);
        assert!((k - PI / 2.0).abs() < 1e-15 && (e - PI / 2.0).abs() < 1e-15);
        let (k, e) = elliptic_integrals(0.5f64.sqrt());
        assert!((k - 1.854074677301372).abs() < 1e-13);
        assert!((e - 1.350643881047675).abs() < 1e-13);
    }

    /// Wheel on rail (r = 0.46 m, crown 0.3 m): the exact patch agrees with the
    /// Hamrock–Brewe fit (1983) within its quoted ~3 % in the semi-axes, and the ratio
    /// equation is satisfied to 1e-9.
    #[test]
    fn elliptic_patch_against_hamrock_brewe() {
        let h = Hertz::default();
        let c = Curvatures {
            wheel_long: 1.0 / 0.46,
            rail_lat: 1.0 / 0.3,
            ..Default::default()
        };
        let p = h.patch(8e-5, &c).unwrap();
        let k = p.b / p.a;
        assert!((curvature_ratio(k) - 0.46 / 0.3).abs() < 1e-9);
        // The root finder across the range of wheel/rail ratios (flange: ~100).
        for ratio in [1.0 + 1e-6, 1.01, 1.5, 4.0, 30.0, 105.0, 1e3] {
            assert!(
                (curvature_ratio(axis_ratio(ratio)) / ratio - 1.0).abs() < 1e-10,
                "{ratio}"
            );
        }
        let (rx, ry) = (0.46f64, 0.3f64);
        let rho = rx / ry;
        let kf = 1.0339 * rho.powf(0.636);
        let ef = 1.0003 + 0.5968 / rho;
        let r = 1.0 / (1.0 / rx + 1.0 / ry);
        let em = 2.0 * h.contact_modulus();
        let large = (6.0 * kf * kf * ef * p.force * r / (PI * em)).cbrt();
        let small = (6.0 * ef * p.force * r / (PI * kf * em)).cbrt();
        assert!((p.a / large - 1.0).abs() < 0.03, "{} {}", p.a, large);
        assert!((p.b / small - 1.0).abs() < 0.03, "{} {}", p.b, small);
    }
}
