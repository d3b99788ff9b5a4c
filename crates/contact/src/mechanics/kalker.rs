//! Kalker's linear creep coefficients C11, C22, C23, C33 for elliptic contacts.
//!
//! Values: Kalker (1990), *Three-dimensional elastic bodies in rolling contact*,
//! Table E.3 (the same table as Kalker 1967), for `g = min(a/b, b/a)` = 0.1 … 1 and
//! ν = 0, 0.25, 0.5. Note C23(a/b = 0.8, ν = 0.25) = 1.25 (a widely copied version reads 1.15).
//!
//! Interpolation (stated, and identical to CONTACT's `linrol` for C11–C23):
//! * in `g`: linear between the tabulated rows of the block (a ≤ b uses g = a/b, a > b
//!   uses g = b/a; both blocks share the circular row, so the result is continuous at a = b);
//! * in ν: the quadratic Lagrange interpolant through ν = 0, 0.25, 0.5 of **1/C**
//!   (exact at the tabulated ν).
//!
//! Below g = 0.1: Kalker's asymptotes `C_as(g)` (C11, C22, C23 both blocks, C33 for a/b → 0),
//! blended to the table as `C = C_as(g) · (1 + (r - 1) g/0.1)` with `r = C_table(0.1)/C_as(0.1)`
//! so that C is continuous at g = 0.1 and tends to the asymptote. Kalker's C33 stays
//! bounded as b/a → 0 (table: 0.795 / 0.526 / 0.228 at b/a = 0.1); no asymptote is used
//! there and C33 is held at its b/a = 0.1 value (documented limitation).

use super::hertz::poisson_check;
use crate::error::{Result, positive};
use std::f64::consts::PI;

/// Rows g = 0.1, 0.2, …, 1.0; each row [C11 ×3 ν, C22 ×3, C23 ×3, C33 ×3].
/// Block for a ≤ b, g = a/b.
#[allow(clippy::approx_constant)] // 3.14 is Kalker's C22, not π
const TABLE_A_LE_B: [[f64; 12]; 10] = [
    [
        2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731, 6.42, 8.28, 11.7,
    ],
    [
        2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809, 3.46, 4.27, 5.66,
    ],
    [
        2.68, 3.44, 4.80, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889, 2.49, 2.96, 3.72,
    ],
    [
        2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.720, 0.823, 0.977, 2.02, 2.32, 2.77,
    ],
    [
        2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07, 1.74, 1.93, 2.22,
    ],
    [
        2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.930, 1.03, 1.18, 1.56, 1.68, 1.86,
    ],
    [
        3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29, 1.43, 1.50, 1.60,
    ],
    [
        3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40, 1.34, 1.37, 1.42,
    ],
    [
        3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51, 1.27, 1.27, 1.27,
    ],
    [
        3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16,
    ],
];

/// Block for a > b, g = b/a (rows g = 0.1 … 1.0).
const TABLE_A_GT_B: [[f64; 12]; 10] = [
    [
        10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0, 0.795, 0.526, 0.228,
    ],
    [
        6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89, 0.828, 0.601, 0.341,
    ],
    [
        5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01, 0.868, 0.674, 0.446,
    ],
    [
        4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70, 0.912, 0.747, 0.549,
    ],
    [
        4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96, 0.958, 0.819, 0.650,
    ],
    [
        4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50, 1.01, 0.892, 0.751,
    ],
    [
        3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18, 1.05, 0.965, 0.852,
    ],
    [
        3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94, 1.10, 1.04, 0.954,
    ],
    [
        3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77, 1.16, 1.11, 1.06,
    ],
    [
        3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16,
    ],
];

/// Kalker's asymptotes as g → 0 (Kalker 1990, Table E.3), `Λ = ln(16/g²)`.
/// Returns [C11, C22, C23, C33]; C33 for b/a → 0 is NaN (none used, see module doc).
pub fn kalker_asymptotes(a_le_b: bool, g: f64, nu: f64) -> [f64; 4] {
    if a_le_b {
        [
            PI * PI / (4.0 * (1.0 - nu)),
            PI * PI / 4.0,
            PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln() - 5.0)),
            PI * PI / (16.0 * (1.0 - nu) * g),
        ]
    } else {
        let l = (16.0 / (g * g)).ln();
        let c3 = 3.0 - 4.0_f64.ln();
        let d2 = (1.0 - nu) * l + 2.0 * nu;
        [
            2.0 * PI / ((l - 2.0 * nu) * g) * (1.0 + c3 / (l - 2.0 * nu)),
            2.0 * PI / (g * d2) * (1.0 + (1.0 - nu) * c3 / d2),
            2.0 * PI / (3.0 * g.powf(1.5) * ((1.0 - nu) * l - 2.0 + 4.0 * nu)),
            f64::NAN,
        ]
    }
}

/// Table value (ν-interpolated) at row index `i` (g = 0.1 (i+1)).
fn row(table: &[[f64; 12]; 10], i: usize, nu: f64) -> [f64; 4] {
    // Lagrange weights through ν = 0, 0.25, 0.5, applied to 1/C.
    let w0 = 8.0 * (nu - 0.25) * (nu - 0.5);
    let w1 = -16.0 * nu * (nu - 0.5);
    let w2 = 8.0 * nu * (nu - 0.25);
    let r = &table[i];
    let mut c = [0.0; 4];
    for (k, ck) in c.iter_mut().enumerate() {
        let inv = w0 / r[3 * k] + w1 / r[3 * k + 1] + w2 / r[3 * k + 2];
        *ck = 1.0 / inv;
    }
    c
}

/// Kalker's `[C11, C22, C23, C33]` for the semi-axis ratio `a/b` (a rolling) and ν in [0, 0.5].
pub fn kalker_coefficients(a_over_b: f64, poisson: f64) -> Result<[f64; 4]> {
    positive("a_over_b", a_over_b)?;
    poisson_check("poisson", poisson)?;
    let a_le_b = a_over_b <= 1.0;
    let g = if a_le_b { a_over_b } else { 1.0 / a_over_b };
    let table = if a_le_b { &TABLE_A_LE_B } else { &TABLE_A_GT_B };
    if g >= 0.1 {
        let t = 10.0 * g - 1.0; // 0 … 9
        let i = (t.floor() as usize).min(8);
        let f = t - i as f64;
        let (c0, c1) = (row(table, i, poisson), row(table, i + 1, poisson));
        let mut c = [0.0; 4];
        for k in 0..4 {
            c[k] = (1.0 - f) * c0[k] + f * c1[k];
        }
        return Ok(c);
    }
    let at = row(table, 0, poisson);
    let as_g = kalker_asymptotes(a_le_b, g, poisson);
    let as_01 = kalker_asymptotes(a_le_b, 0.1, poisson);
    let mut c = [0.0; 4];
    for k in 0..4 {
        c[k] = if as_g[k].is_nan() {
            at[k]
        } else {
            let r = at[k] / as_01[k];
            as_g[k] * (1.0 + (r - 1.0) * g / 0.1)
        };
    }
    Ok(c)
}

/// Kalker's creep stiffnesses `f11 = G ab C11`, `f22 = G ab C22`, `f23 = G (ab)^1.5 C23`,
/// `f33 = G (ab)² C33` (N, N, N·m, N·m²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CreepStiffness {
    pub f11: f64,
    pub f22: f64,
    pub f23: f64,
    pub f33: f64,
    /// The coefficients used, `[C11, C22, C23, C33]`.
    pub c: [f64; 4],
}

impl CreepStiffness {
    pub fn new(a: f64, b: f64, shear_modulus: f64, poisson: f64) -> Result<Self> {
        positive("a", a)?;
        positive("b", b)?;
        positive("shear_modulus", shear_modulus)?;
        let c = kalker_coefficients(a / b, poisson)?;
        let ab = a * b;
        let g = shear_modulus;
        Ok(Self {
            f11: g * ab * c[0],
            f22: g * ab * c[1],
            f23: g * ab * ab.sqrt() * c[2],
            f33: g * ab * ab * c[3],
            c,
        })
    }

    /// Kalker's linear law (forces on the wheel): `[Fx, Fy, Mz]`.
    pub fn linear(&self, xi: f64, eta: f64, phi: f64) -> [f64; 3] {
        [
            -self.f11 * xi,
            -self.f22 * eta - self.f23 * phi,
            self.f23 * eta - self.f33 * phi,
        ]
    }
}
