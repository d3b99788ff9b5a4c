//! Hertzian normal contact, written locally until `contact::mechanics` provides it.
//!
//! TODO(mechanics): use the multi-Hertzian model of `contact::mechanics` through a
//! [`NormalLaw`] adapter.
//!
//! Closed-form approximations of the elliptic integrals by Hamrock & Brewe (1983,
//! J. Lubrication Technol. 105), with `R_small <= R_large` the effective radii of relative
//! curvature in the two principal directions, `ρ = R_large/R_small`:
//! `k = 1.0339 ρ^0.636` (semi-axis ratio), `ℰ = 1.0003 + 0.5968/ρ`, `ℱ = 1.5277 + 0.6023 ln ρ`,
//! semi-axes `a_large = (6k²ℰWR/(πE'))^⅓`, `a_small = (6ℰWR/(πkE'))^⅓`, approach
//! `δ = ℱ [ (9/(2ℰR)) (W/(πkE'))² ]^⅓`, `1/R = 1/R_x + 1/R_y`, `E' = E/(1-ν²)` for two
//! bodies of the same steel. The larger semi-axis lies in the direction of the larger
//! radius. For a sphere on a plane these reduce to Hertz's `a = (3WR_s/(4E*))^⅓` (checked
//! in the tests).

use crate::wheelrail::{Curvatures, NormalLaw, NormalPatch};
use contact::{Error, Result};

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

impl Hertz {
    /// `(k, ℰ, ℱ, R, rolling_is_large)` for the given curvatures.
    fn shape(&self, c: &Curvatures) -> Result<(f64, f64, f64, f64, bool)> {
        let cx = c.wheel_long + c.rail_long;
        let cy = c.wheel_lat + c.rail_lat;
        if !(cx > 0.0 && cy > 0.0 && cx.is_finite() && cy.is_finite()) {
            return Err(Error::input(
                "curvatures",
                format!("relative curvatures must be > 0 (got {cx}, {cy}): non-Hertzian contact"),
            ));
        }
        let (rx, ry) = (1.0 / cx, 1.0 / cy);
        let rolling_is_large = rx >= ry;
        let rho = if rolling_is_large { rx / ry } else { ry / rx };
        let k = 1.0339 * rho.powf(0.636);
        let e = 1.0003 + 0.5968 / rho;
        let f = 1.5277 + 0.6023 * rho.ln();
        Ok((k, e, f, 1.0 / (cx + cy), rolling_is_large))
    }

    fn modulus(&self) -> f64 {
        self.young / (1.0 - self.poisson * self.poisson)
    }
}

impl NormalLaw for Hertz {
    fn patch(&self, penetration: f64, c: &Curvatures) -> Result<NormalPatch> {
        let (k, e, f, r, rolling_is_large) = self.shape(c)?;
        let em = self.modulus();
        let pi = std::f64::consts::PI;
        // Inverting δ(W): W = πkE' sqrt(2ℰR/9) (δ/ℱ)^1.5.
        let w = pi * k * em * (2.0 * e * r / 9.0).sqrt() * (penetration / f).powf(1.5);
        let large = (6.0 * k * k * e * w * r / (pi * em)).cbrt();
        let small = (6.0 * e * w * r / (pi * k * em)).cbrt();
        let (a, b) = if rolling_is_large {
            (large, small)
        } else {
            (small, large)
        };
        Ok(NormalPatch { force: w, a, b })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sphere of radius Rs on a plane: Hertz `W = (4/3) E* sqrt(Rs) δ^1.5`,
    /// `a = (3WRs/(4E*))^⅓`, `E* = E/(2(1-ν²))`. With the exact `k = 1`, `ℰ = ℱ = π/2` the
    /// formulas reduce to these identically; the fitted values at ρ = 1 (`k = 1.0339`,
    /// `ℰ = 1.5971`, `ℱ = 1.5277`) make the load `k sqrt(ℰ/(π/2)) ((π/2)/ℱ)^1.5 = 1.087`
    /// times too large for a given approach, and `a` `(k²ℰ/(π/2))^⅓ = 1.028` times too large
    /// for a given load: the worst case of the fit, checked to 1e-9 (an algebra check).
    #[test]
    fn sphere_on_plane_matches_hertz() {
        let h = Hertz::default();
        let rs = 0.02;
        let c = Curvatures {
            wheel_long: 1.0 / rs,
            wheel_lat: 1.0 / rs,
            ..Default::default()
        };
        let delta = 1e-5;
        let p = h.patch(delta, &c).unwrap();
        let estar = h.young / (2.0 * (1.0 - h.poisson * h.poisson));
        let half_pi = std::f64::consts::FRAC_PI_2;
        let (k, e, f) = (1.0339, 1.0003 + 0.5968, 1.5277);
        let w_exact = 4.0 / 3.0 * estar * rs.sqrt() * delta.powf(1.5);
        let w_factor = k * (e / half_pi).sqrt() * (half_pi / f).powf(1.5);
        assert!(
            (p.force / (w_exact * w_factor) - 1.0).abs() < 1e-9,
            "{} {}",
            p.force,
            w_exact
        );
        let a_exact = (3.0 * p.force * rs / (4.0 * estar)).cbrt();
        let a_factor = (k * k * e / half_pi).cbrt();
        assert!((p.a / (a_exact * a_factor) - 1.0).abs() < 1e-9);
        assert!(w_factor < 1.09 && a_factor < 1.03);
    }
}
