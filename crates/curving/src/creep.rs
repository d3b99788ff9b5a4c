//! Creep laws written locally until `contact::mechanics` provides them.
//!
//! TODO(mechanics): plug SHE, FASTSIM and Polach from `contact::mechanics` in through a
//! [`CreepLaw`] adapter.
//!
//! * [`KalkerLinear`]: Kalker's linear theory, `Fx = -f11 ξ`, `Fy = -f22 η - f23 φ`,
//!   `Mz = f23 η - f33 φ` with `f11 = G ab C11`, `f22 = G ab C22`, `f23 = G (ab)^1.5 C23`,
//!   `f33 = G (ab)² C33`.
//! * [`FixedLinear`]: given `f11, f22, f23, f33` (N, N m, N m²), for closed-form checks.
//! * [`She`]: Shen, Hedrick & Elkins (1983): the linear forces scaled by `ε = F/F_lin`,
//!   `F = μN (u - u²/3 + u³/27)` for `u = F_lin/(μN) < 3`, `F = μN` beyond.

use crate::wheelrail::{CreepInput, CreepLaw};

/// `a/b` nodes 0.1..1.0 then `b/a` 0.9..0.1 (i.e. `a/b` 1.11..10).
const NODES: usize = 19;

fn ratio_node(i: usize) -> f64 {
    if i < 10 {
        0.1 * (i + 1) as f64
    } else {
        1.0 / (0.1 * (19 - i) as f64)
    }
}

/// Kalker's coefficients (Kalker 1967; Table E3 of Kalker, *Three-dimensional elastic bodies
/// in rolling contact*, 1990) for ν = 0, 0.25, 0.5, at the nodes of [`ratio_node`].
/// C11, C22, C23 agree with the tables in CONTACT's source (Vollebregt). C33 is transcribed
/// from the same table and has not been cross-checked here.
const C11: [[f64; NODES]; 3] = [
    [
        2.51, 2.59, 2.68, 2.78, 2.88, 2.98, 3.09, 3.19, 3.29, 3.40, 3.51, 3.65, 3.82, 4.06, 4.37,
        4.84, 5.57, 6.96, 10.7,
    ],
    [
        3.31, 3.37, 3.44, 3.53, 3.62, 3.72, 3.81, 3.91, 4.01, 4.12, 4.22, 4.36, 4.54, 4.78, 5.10,
        5.57, 6.34, 7.78, 11.7,
    ],
    [
        4.85, 4.81, 4.80, 4.82, 4.83, 4.91, 4.97, 5.05, 5.12, 5.20, 5.30, 5.42, 5.58, 5.80, 6.11,
        6.57, 7.34, 8.82, 12.9,
    ],
];
#[allow(clippy::approx_constant)] // 3.14 is a table value, not π
const C22: [[f64; NODES]; 3] = [
    [
        2.51, 2.59, 2.68, 2.78, 2.88, 2.98, 3.09, 3.19, 3.29, 3.40, 3.51, 3.65, 3.82, 4.06, 4.37,
        4.84, 5.57, 6.96, 10.7,
    ],
    [
        2.52, 2.63, 2.75, 2.88, 3.01, 3.14, 3.28, 3.41, 3.54, 3.67, 3.81, 3.99, 4.21, 4.50, 4.90,
        5.48, 6.40, 8.14, 12.8,
    ],
    [
        2.53, 2.66, 2.81, 2.98, 3.14, 3.31, 3.48, 3.65, 3.82, 3.98, 4.16, 4.39, 4.67, 5.04, 5.56,
        6.31, 7.51, 9.79, 16.0,
    ],
];
const C23: [[f64; NODES]; 3] = [
    [
        0.334, 0.483, 0.607, 0.720, 0.827, 0.930, 1.03, 1.13, 1.23, 1.33, 1.44, 1.58, 1.76, 2.01,
        2.35, 2.88, 3.79, 5.72, 12.2,
    ],
    [
        0.473, 0.603, 0.715, 0.823, 0.929, 1.03, 1.14, 1.25, 1.36, 1.47, 1.59, 1.75, 1.95, 2.23,
        2.62, 3.24, 4.32, 6.63, 14.6,
    ],
    [
        0.731, 0.809, 0.889, 0.977, 1.07, 1.18, 1.29, 1.40, 1.51, 1.63, 1.77, 1.94, 2.18, 2.50,
        2.96, 3.70, 5.01, 7.89, 18.0,
    ],
];
const C33: [[f64; NODES]; 3] = [
    [
        6.42, 3.46, 2.49, 2.02, 1.74, 1.56, 1.43, 1.34, 1.27, 1.21, 1.16, 1.10, 1.05, 1.01, 0.958,
        0.912, 0.868, 0.828, 0.795,
    ],
    [
        8.28, 4.27, 2.96, 2.32, 1.93, 1.68, 1.50, 1.37, 1.27, 1.19, 1.11, 1.04, 0.965, 0.892,
        0.819, 0.747, 0.674, 0.601, 0.526,
    ],
    [
        11.7, 5.66, 3.72, 2.77, 2.22, 1.86, 1.60, 1.42, 1.27, 1.16, 1.06, 0.954, 0.852, 0.751,
        0.650, 0.549, 0.446, 0.341, 0.228,
    ],
];

/// Kalker's `[C11, C22, C23, C33]` at semi-axis ratio `a/b` and Poisson ratio `ν`.
///
/// In `ν`: quadratic Lagrange interpolation through 0, 0.25, 0.5. In `a/b` (0.1..10): cubic
/// Hermite in `ln(a/b)` with three-point slopes, so the coefficients and the creep forces
/// are continuously differentiable in the pose (piecewise-linear interpolation puts kinks
/// at the table nodes that stall Newton's method). Outside the table (a flange patch
/// reaches `a/b ≈ 20`) C11, C22, C23 follow Kalker's slender-ellipse asymptotes
/// ([`slender_asymptotes`]) scaled to join the table's end values continuously; C33 is
/// held at its end value.
pub fn kalker_coefficients(a_over_b: f64, nu: f64) -> [f64; 4] {
    if a_over_b > 10.0 || a_over_b < 0.1 {
        let edge = a_over_b.clamp(0.1, 10.0);
        let c = kalker_coefficients(edge, nu);
        let (far, near) = (
            slender_asymptotes(a_over_b, nu),
            slender_asymptotes(edge, nu),
        );
        return [
            c[0] * far[0] / near[0],
            c[1] * far[1] / near[1],
            c[2] * far[2] / near[2],
            c[3],
        ];
    }
    let x = a_over_b.ln();
    let node = |i: usize| ratio_node(i).ln();
    let mut i = 0;
    while i + 2 < NODES && node(i + 1) < x {
        i += 1;
    }
    let (x0, x1) = (node(i), node(i + 1));
    let h = x1 - x0;
    let t = ((x - x0) / h).clamp(0.0, 1.0);
    let (t2, t3) = (t * t, t * t * t);
    let (h00, h10, h01, h11) = (
        2.0 * t3 - 3.0 * t2 + 1.0,
        t3 - 2.0 * t2 + t,
        -2.0 * t3 + 3.0 * t2,
        t3 - t2,
    );
    let w = [
        (nu - 0.25) * (nu - 0.5) / (0.25 * 0.5),
        nu * (nu - 0.5) / (0.25 * -0.25),
        nu * (nu - 0.25) / (0.5 * 0.25),
    ];
    let at = |table: &[[f64; NODES]; 3]| {
        let y = |j: usize| (0..3).map(|n| w[n] * table[n][j]).sum::<f64>();
        let slope = |j: usize| {
            let (lo, hi) = (j.saturating_sub(1), (j + 1).min(NODES - 1));
            (y(hi) - y(lo)) / (node(hi) - node(lo))
        };
        h00 * y(i) + h10 * h * slope(i) + h01 * y(i + 1) + h11 * h * slope(i + 1)
    };
    [at(&C11), at(&C22), at(&C23), at(&C33)]
}

/// Kalker's asymptotic `[C11, C22, C23]` of slender ellipses, with `g = min(a/b, b/a)`
/// and `Λ = ln(16/g²)` (as used in CONTACT, Vollebregt, for ratios beyond the table):
/// * `a ≪ b`: `C11 = π²/(4(1-ν))`, `C22 = π²/4`, `C23 = π√g/(3(1-ν)) (1 + ν(ln(16/g) - 5))`;
/// * `a ≫ b`: `C11 = 2π/((Λ-2ν)g) (1 + (3 - ln 4)/(Λ-2ν))`,
///   `C22 = 2π/(g D) (1 + (1-ν)(3 - ln 4)/D)` with `D = (1-ν)Λ + 2ν`,
///   `C23 = 2π/(3 g^1.5 ((1-ν)Λ - 2 + 4ν))`.
///
/// At the table's ends (g = 0.1, ν = 0.25) they are within 5 % of the table (checked in
/// the tests), which is what makes the scaled continuation credible.
pub fn slender_asymptotes(a_over_b: f64, nu: f64) -> [f64; 3] {
    let pi = std::f64::consts::PI;
    if a_over_b <= 1.0 {
        let g = a_over_b;
        [
            pi * pi / (4.0 * (1.0 - nu)),
            pi * pi / 4.0,
            pi * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln() - 5.0)),
        ]
    } else {
        let g = 1.0 / a_over_b;
        let l = (16.0 / (g * g)).ln();
        let d = (1.0 - nu) * l + 2.0 * nu;
        let c3 = 3.0 - 4f64.ln();
        [
            2.0 * pi / ((l - 2.0 * nu) * g) * (1.0 + c3 / (l - 2.0 * nu)),
            2.0 * pi / (g * d) * (1.0 + (1.0 - nu) * c3 / d),
            2.0 * pi / (3.0 * g.powf(1.5) * ((1.0 - nu) * l - 2.0 + 4.0 * nu)),
        ]
    }
}

/// Kalker's linear creep law with coefficients from the patch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalkerLinear {
    /// Shear modulus (Pa).
    pub shear_modulus: f64,
    pub poisson: f64,
}

impl Default for KalkerLinear {
    fn default() -> Self {
        KalkerLinear {
            // G = E/(2(1+ν)) of the default Hertz steel (210 GPa, ν = 0.28).
            shear_modulus: 2.1e11 / 2.56,
            poisson: 0.28,
        }
    }
}

impl KalkerLinear {
    /// `[f11, f22, f23, f33]` of a patch.
    pub fn coefficients(&self, a: f64, b: f64) -> [f64; 4] {
        let [c11, c22, c23, c33] = kalker_coefficients(a / b, self.poisson);
        let ab = a * b;
        let g = self.shear_modulus;
        [
            g * ab * c11,
            g * ab * c22,
            g * ab.powf(1.5) * c23,
            g * ab * ab * c33,
        ]
    }
}

fn linear(f: [f64; 4], c: &CreepInput) -> [f64; 3] {
    [
        -f[0] * c.xi,
        -f[1] * c.eta - f[2] * c.phi,
        f[2] * c.eta - f[3] * c.phi,
    ]
}

impl CreepLaw for KalkerLinear {
    fn forces(&self, c: &CreepInput) -> [f64; 3] {
        linear(self.coefficients(c.a, c.b), c)
    }
}

/// Linear creep with fixed coefficients `[f11, f22, f23, f33]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedLinear(pub [f64; 4]);

impl CreepLaw for FixedLinear {
    fn forces(&self, c: &CreepInput) -> [f64; 3] {
        linear(self.0, c)
    }
}

/// Shen–Hedrick–Elkins saturation of Kalker's linear law (spin moment scaled alike).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct She {
    pub kalker: KalkerLinear,
}

impl CreepLaw for She {
    fn forces(&self, c: &CreepInput) -> [f64; 3] {
        let f = linear(self.kalker.coefficients(c.a, c.b), c);
        let lin = f[0].hypot(f[1]);
        let limit = c.friction * c.normal_force;
        if lin <= 0.0 || limit <= 0.0 {
            return if limit <= 0.0 { [0.0; 3] } else { f };
        }
        let u = lin / limit;
        let sat = if u < 3.0 {
            limit * (u - u * u / 3.0 + u * u * u / 27.0)
        } else {
            limit
        };
        let eps = sat / lin;
        [eps * f[0], eps * f[1], eps * f[2]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Table nodes are returned exactly (ν = 0.25: a/b = 0.5 → 3.62, 3.01, 0.929, 1.93).
    #[test]
    fn nodes_and_symmetry() {
        let c = kalker_coefficients(0.5, 0.25);
        for (x, y) in c.iter().zip([3.62, 3.01, 0.929, 1.93]) {
            assert!((x - y).abs() < 1e-12);
        }
        // At ν = 0 the longitudinal and lateral problems coincide: C11 = C22.
        for g in [0.15, 0.7, 1.0, 2.3, 7.0] {
            let c = kalker_coefficients(g, 0.0);
            assert!((c[0] - c[1]).abs() < 1e-12);
        }
        // Circle: a/b = 1 from both table halves (b/a = 1 row repeats the a/b = 1 row).
        let lo = kalker_coefficients(1.0 - 1e-12, 0.28);
        let hi = kalker_coefficients(1.0 + 1e-12, 0.28);
        for i in 0..4 {
            assert!((lo[i] - hi[i]).abs() < 1e-9);
        }
    }

    /// The asymptotes agree with the table ends within 5 % (ν = 0.25), and the scaled
    /// continuation is continuous there and keeps growing for slender flange patches.
    #[test]
    fn slender_ellipses() {
        for (g, row) in [(0.1, 0usize), (10.0, 18)] {
            let a = slender_asymptotes(g, 0.25);
            for (k, table) in [&C11, &C22, &C23].iter().enumerate() {
                assert!(
                    (a[k] / table[1][row] - 1.0).abs() < 0.05,
                    "{g} C{k}: {} vs {}",
                    a[k],
                    table[1][row]
                );
            }
        }
        for edge in [0.1, 10.0] {
            let inside = kalker_coefficients(edge, 0.28);
            let outside = kalker_coefficients(
                edge * (1.0 + 1e-12f64).powf(if edge > 1.0 { 1.0 } else { -1.0 }),
                0.28,
            );
            for k in 0..4 {
                assert!((inside[k] / outside[k] - 1.0).abs() < 1e-9);
            }
        }
        let (c10, c20) = (
            kalker_coefficients(10.0, 0.28),
            kalker_coefficients(20.0, 0.28),
        );
        assert!(c20[0] > 1.5 * c10[0] && c20[1] > 1.5 * c10[1] && c20[2] > 2.0 * c10[2]);
    }

    /// SHE saturates at μN and is linear for small creepage.
    #[test]
    fn she_limits() {
        let she = She::default();
        let mut c = CreepInput {
            normal_force: 7e4,
            a: 6e-3,
            b: 5e-3,
            friction: 0.35,
            xi: 0.0,
            eta: 1e-7,
            phi: 0.0,
        };
        let lin = KalkerLinear::default().forces(&c);
        let s = she.forces(&c);
        // ε = 1 - u/3 + u²/27 for small u = |F_lin|/(μN).
        let u = lin[1].abs() / (0.35 * 7e4);
        assert!((s[1] / lin[1] - (1.0 - u / 3.0)).abs() < u * u);
        c.eta = 0.5;
        let s = she.forces(&c);
        assert!((s[1].abs() - 0.35 * 7e4).abs() < 1e-6);
    }
}
