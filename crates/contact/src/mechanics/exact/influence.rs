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
    if x == 0.0 {
        0.0
    } else {
        x * (y / x.abs()).asinh()
    }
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

/// `[A_n, A_xx, A_xy, A_yy]` at every element offset `kx = -(nx-1) … nx`,
/// `ky = -(ny-1) … ny-1` of an `nx × ny` grid (one column beyond, for the steady-rolling
/// shift). The antiderivatives are evaluated once per element corner and shared.
#[derive(Debug, Clone)]
pub struct InfluenceTable {
    nx: i64,
    ny: i64,
    values: Vec<[f64; 4]>,
}

impl InfluenceTable {
    pub fn new(nx: usize, ny: usize, dx: f64, dy: f64, g: f64, nu: f64) -> Self {
        let (nx, ny) = (nx as i64, ny as i64);
        // corner i ↔ x = (i - ½) dx, i = -(nx-1) … nx+1; corner j ↔ y = (j - ½) dy, j = -(ny-1) … ny
        let (cx, cy) = ((2 * nx + 1) as usize, (2 * ny) as usize);
        let mut corner = vec![[0.0; 3]; cx * cy];
        for j in 0..cy {
            let y = (j as f64 - (ny - 1) as f64 - 0.5) * dy;
            for i in 0..cx {
                let x = (i as f64 - (nx - 1) as f64 - 0.5) * dx;
                corner[j * cx + i] = [xash(x, y), xash(y, x), x.hypot(y)];
            }
        }
        let k = 1.0 / (PI * g);
        let (wx, wy) = ((2 * nx) as usize, (2 * ny - 1) as usize);
        let mut values = vec![[0.0; 4]; wx * wy];
        for oy in 0..wy {
            for ox in 0..wx {
                // offset kx = ox - (nx-1): corners i = kx + (nx-1) and +1, same for y
                let c = |di: usize, dj: usize| corner[(oy + dj) * cx + ox + di];
                let (c22, c12, c21, c11) = (c(1, 1), c(0, 1), c(1, 0), c(0, 0));
                let sum = |m: usize| c22[m] - c12[m] - c21[m] + c11[m];
                let (fyy, fxx, r) = (sum(0), sum(1), sum(2));
                let i1 = fxx + fyy;
                values[oy * wx + ox] = [
                    k * (1.0 - nu) * i1,
                    k * ((1.0 - nu) * i1 + nu * fxx),
                    -k * nu * r,
                    k * ((1.0 - nu) * i1 + nu * fyy),
                ];
            }
        }
        Self { nx, ny, values }
    }

    /// `[A_n, A_xx, A_xy, A_yy]` at the offset `(kx, ky)` (in range, see the type).
    #[inline]
    pub fn get(&self, kx: i64, ky: i64) -> [f64; 4] {
        let wx = 2 * self.nx;
        self.values[((ky + self.ny - 1) * wx + kx + self.nx - 1) as usize]
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn table_equals_direct_coefficients() {
        let (nx, ny, dx, dy) = (5, 4, 1e-3, 0.7e-3);
        let t = InfluenceTable::new(nx, ny, dx, dy, 8e10, 0.28);
        for ky in -3..=3 {
            for kx in -4..=5 {
                let a = t.get(kx, ky);
                let b = coefficients(kx as f64 * dx, ky as f64 * dy, dx, dy, 8e10, 0.28);
                for c in 0..4 {
                    assert!((a[c] - b[c]).abs() <= 1e-12 * b[0].abs(), "{kx} {ky} {c}");
                }
            }
        }
    }

    use super::*;

    #[test]
    fn far_field_is_a_point_load() {
        // Far away the element acts as a point load dx·dy: ∬1/r → dA/r etc.
        let (dx, dy) = (1e-3, 2e-3);
        let (x, y) = (0.3, 0.4);
        let r: f64 = 0.5;
        let i = rectangle_integrals(x, y, dx, dy);
        let da = dx * dy;
        let want = [
            da / r,
            da * x * x / r.powi(3),
            da * y * y / r.powi(3),
            da * x * y / r.powi(3),
        ];
        for k in 0..4 {
            assert!(
                (i[k] - want[k]).abs() < 1e-5 * want[k].abs(),
                "{k}: {} {}",
                i[k],
                want[k]
            );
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
