//! Half-space influence coefficients of uniform traction on a rectangle (Love 1929 for the
//! normal load; the Cerruti integrals in closed form for the tangential loads), for two
//! bodies of **equal** materials, so that the normal–tangential coupling of the displacement
//! *difference* vanishes (Kalker's quasi-identity).
//!
//! For a unit traction on the element `|x'| ≤ dx/2`, `|y'| ≤ dy/2` and the observation point
//! `(X, Y)` (relative to the element centre), with `x = X - x'`, `y = Y - y'`, `r = √(x²+y²)`,
//! the displacement difference `u = u_wheel - u_rail` is
//!
//! * normal: `A_n = (1-ν)/(πG) ∬ 1/r` (= `1/(π E*)` with `E* = G/(1-ν)`);
//! * tangential: `A_xx = 1/(πG) ∬ [(1-ν)/r + ν x²/r³]`, `A_yy = 1/(πG) ∬ [(1-ν)/r + ν y²/r³]`,
//!   `A_xy = A_yx = ν/(πG) ∬ x y/r³`.
//!
//! The rectangle integrals are sums over its corners of the antiderivatives
//! `∬ 1/r = x asinh(y/|x|) + y asinh(x/|y|)`, `∬ x²/r³ = y asinh(x/|y|)`,
//! `∬ y²/r³ = x asinh(y/|x|)`, `∬ xy/r³ = -r` (the dropped `x ln|x|` terms cancel between
//! corners). `G` is the combined shear modulus and ν the Poisson ratio of both bodies.

use std::f64::consts::PI;

/// `x asinh(y/|x|)`, continuous (0) at `x = 0`.
#[inline]
fn xash(x: f64, y: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x * (y / x.abs()).asinh() }
}

/// Corner sums of the four rectangle integrals `[∬1/r, ∬x²/r³, ∬y²/r³, ∬xy/r³]` for the
/// observation point at `(x, y)` from the centre of a `dx × dy` element.
pub fn rectangle_integrals(x: f64, y: f64, dx: f64, dy: f64) -> [f64; 4] {
    let xs = [x + 0.5 * dx, x - 0.5 * dx];
    let ys = [y + 0.5 * dy, y - 0.5 * dy];
    let mut out = [0.0; 4];
    for (i, &xc) in xs.iter().enumerate() {
        for (j, &yc) in ys.iter().enumerate() {
            let sign = if i == j { 1.0 } else { -1.0 };
            let fxx = xash(yc, xc); // y asinh(x/|y|)
            let fyy = xash(xc, yc); // x asinh(y/|x|)
            out[0] += sign * (fxx + fyy);
            out[1] += sign * fxx;
            out[2] += sign * fyy;
            out[3] -= sign * xc.hypot(yc);
        }
    }
    out
}

/// Influence coefficients at one offset: `[A_n, A_xx, A_xy, A_yy]` (m/Pa).
pub fn coefficients(x: f64, y: f64, dx: f64, dy: f64, g: f64, nu: f64) -> [f64; 4] {
    let [i1, ixx, iyy, ixy] = rectangle_integrals(x, y, dx, dy);
    let k = 1.0 / (PI * g);
    [
        k * (1.0 - nu) * i1,
        k * ((1.0 - nu) * i1 + nu * ixx),
        k * nu * ixy,
        k * ((1.0 - nu) * i1 + nu * iyy),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn far_field_is_a_point_load() {
        // Far away the element acts as a point load dx·dy: ∬1/r → dA/r etc.
        let (dx, dy) = (1e-3, 2e-3);
        let (x, y) = (0.3, 0.4);
        let r: f64 = 0.5;
        let i = rectangle_integrals(x, y, dx, dy);
        let da = dx * dy;
        let want = [da / r, da * x * x / r.powi(3), da * y * y / r.powi(3), da * x * y / r.powi(3)];
        for k in 0..4 {
            assert!((i[k] - want[k]).abs() < 1e-5 * want[k].abs(), "{k}: {} {}", i[k], want[k]);
        }
        // 1/r = x²/r³ + y²/r³ holds for the corner sums too.
        let c = rectangle_integrals(0.2e-3, -0.7e-3, dx, dy);
        assert!((c[0] - c[1] - c[2]).abs() < 1e-15);
    }

    #[test]
    fn centre_of_a_square() {
        // ∬ 1/r over a square of side h about its centre = 4 h asinh(1) = 2h ln(1 + √2)·2.
        let h = 1e-3;
        let i = rectangle_integrals(0.0, 0.0, h, h);
        assert!((i[0] - 4.0 * h * 1f64.asinh()).abs() < 1e-15);
        assert!(i[3].abs() < 1e-18);
    }
}
