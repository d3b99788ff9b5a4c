//! Strip-wise (Winkler, Hertz-calibrated) normal contact: a contact description that is
//! continuous in the pose of the bodies however the gap is shaped.
//!
//! The lateral direction of a wheel/rail contact is cut into strips on a grid fixed in
//! the wheel's profile coordinate. Strip `j` has the rigid penetration `d_j` (along its
//! own normal) and the curvature sums `A_j` (rolling direction) and `B_j` (lateral) of the
//! undeformed surfaces there. It carries the line load
//!
//! `q_j = c(A_j, B_j) · max(d_j, 0)`,   `c(A, B) = (3/4) K(A, B) √B`,
//!
//! where `K` is Hertz's `N = K δ^{3/2}` for the curvature sums `A, B`. The constant is the
//! one that makes the strips exact for a parabolic gap: with `d(y) = δ − B y²`,
//! `∫ c d⁺ dy = c (4/3) δ^{3/2}/√B = K δ^{3/2}`, Hertz's force, for every `A, B` (test
//! `parabolic_gap_gives_hertz`). Elsewhere (two-point, conformal, a flat valley of the
//! gap) each strip keeps its own penetration, normal and curvature, so the load moves
//! continuously with the pose: no feature of the gap (a minimum, a saddle) is tracked.
//! Strips are independent (a Winkler bed): the elastic coupling between strips enters
//! only through the Hertz calibration, so the contact region is the rigid overlap and a
//! conformal zone is stiffer than in an elastic half-space. Both are measured against
//! CONTACT's elastic solution in the curving crate's tests.
//!
//! The penetration between grid nodes is the linear interpolant of the nodes' values,
//! clipped at zero ([`cell_loads`]): the load is then `C¹` in the nodal penetrations, also
//! where a strip enters or leaves the contact region.

use super::hertz::hertz;
use crate::error::{Result, positive};
use std::sync::OnceLock;

/// Smallest curvature sum (1/m) used for a strip's stiffness: a concave flange root on a
/// gauge corner (conformal contact) has a vanishing or negative sum, outside Hertz theory;
/// it is treated as a 1 m relative radius (`2 B = 1/R`).
pub const MIN_CURVATURE_SUM: f64 = 0.5;

/// `ln(A/B)` range of the stiffness table; beyond it the end values are used (the
/// stiffness varies as `ln` of the ratio there, slowly).
const LOG_RATIO: f64 = 11.6; // ±ln(1e5)
const TABLE: usize = 1201;

/// `ψ` on `ln ρ`, `ρ = A/B`: `K √B` at `A + B = 1`, `E* = 1`. `K` scales as `E*/√(A+B)`
/// and `√B` as `√(A+B)`, so `c(A, B) = (3/4) E* ψ(A/B)` for any `A + B`.
fn table() -> &'static [f64] {
    static T: OnceLock<Vec<f64>> = OnceLock::new();
    T.get_or_init(|| {
        (0..TABLE)
            .map(|i| {
                let t = -LOG_RATIO + 2.0 * LOG_RATIO * i as f64 / (TABLE - 1) as f64;
                let rho = t.exp();
                // A + B = 1, E* = 1: K = δ(N = 1)^{-3/2}; c/(3/4) = K √B.
                let (a, b) = (rho / (1.0 + rho), 1.0 / (1.0 + rho));
                let h = hertz(1.0, a, b, 1.0).expect("ratio within Hertz's range");
                h.approach.powf(-1.5) * b.sqrt()
            })
            .collect()
    })
}

/// Hertz's semi-axes `(a, b)` at `N = 1`, `A + B = 1`, `E* = 1` on `ln(A/B)`: they scale
/// as `(N/(E* (A+B)))^{1/3}`.
fn axes() -> &'static [(f64, f64)] {
    static T: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    T.get_or_init(|| {
        (0..TABLE)
            .map(|i| {
                let t = -LOG_RATIO + 2.0 * LOG_RATIO * i as f64 / (TABLE - 1) as f64;
                let rho = t.exp();
                let h = hertz(1.0, rho / (1.0 + rho), 1.0 / (1.0 + rho), 1.0)
                    .expect("ratio within Hertz's range");
                (h.a, h.b)
            })
            .collect()
    })
}

/// Position of `A/B` on the tables: index and fraction.
#[inline]
fn locate(a: f64, b: f64) -> (usize, f64) {
    let t = (a / b).ln().clamp(-LOG_RATIO, LOG_RATIO);
    let x = (t + LOG_RATIO) / (2.0 * LOG_RATIO) * (TABLE - 1) as f64;
    let i = (x.floor() as usize).min(TABLE - 2);
    (i, x - i as f64)
}

/// The strip law of one material pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripLaw {
    /// Contact modulus `E*` (Pa).
    pub e_star: f64,
}

impl StripLaw {
    pub fn new(e_star: f64) -> Result<Self> {
        positive("e_star", e_star)?;
        Ok(StripLaw { e_star })
    }

    /// Line-load stiffness `c(A, B)` (N/m per m of penetration, i.e. Pa) of a strip with
    /// curvature sums `A` (rolling) and `B` (lateral), 1/m; both floored at
    /// [`MIN_CURVATURE_SUM`]. `c` depends on `A/B` only (dimensionless `ψ`), read from a
    /// table on `ln(A/B)` (1201 points: interpolation error below 1e-5, test).
    #[inline]
    pub fn stiffness(&self, a: f64, b: f64) -> f64 {
        let (a, b) = (a.max(MIN_CURVATURE_SUM), b.max(MIN_CURVATURE_SUM));
        let (i, f) = locate(a, b);
        let tab = table();
        0.75 * self.e_star * (tab[i] + f * (tab[i + 1] - tab[i]))
    }

    /// Semi-axes `(a, b)` (m, rolling and lateral) of the Hertz ellipse carrying `normal_force`
    /// (N) with curvature sums `A`, `B` (1/m, positive): [`hertz`]'s, from a table on
    /// `ln(A/B)` (within 1e-5, test; `hertz` itself solves for the eccentricity, ~5 µs).
    #[inline]
    pub fn ellipse(&self, normal_force: f64, a: f64, b: f64) -> (f64, f64) {
        let (i, f) = locate(a, b);
        let tab = axes();
        let s = (normal_force / (self.e_star * (a + b))).cbrt();
        let lerp = |u: f64, v: f64| u + f * (v - u);
        (
            s * lerp(tab[i].0, tab[i + 1].0),
            s * lerp(tab[i].1, tab[i + 1].1),
        )
    }
}

/// Load of one grid cell of length `length` (m) whose end nodes have penetrations `d0, d1`
/// (m, negative: open) and stiffnesses `c0, c1` (Pa), the penetration and the stiffness
/// interpolated linearly along the cell and the penetration clipped at zero. Returns the
/// shares of the load attributed to the two nodes by the linear shape functions
/// `[∫ φ0 c d⁺, ∫ φ1 c d⁺]` (N), and `∫ d⁺` (m²) (the region's size for an equivalent
/// ellipse). Exact (Simpson's rule on the clipped part, where the integrands are cubic).
#[inline]
pub fn cell_loads(length: f64, d0: f64, d1: f64, c0: f64, c1: f64) -> ([f64; 2], f64) {
    if d0 <= 0.0 && d1 <= 0.0 {
        return ([0.0; 2], 0.0);
    }
    // Clipped part [u0, u1] of the cell's local coordinate u ∈ [0, 1].
    let (u0, u1) = if d0 >= 0.0 && d1 >= 0.0 {
        (0.0, 1.0)
    } else {
        let z = d0 / (d0 - d1);
        if d0 > 0.0 { (0.0, z) } else { (z, 1.0) }
    };
    let at = |u: f64| {
        let d = (d0 + u * (d1 - d0)).max(0.0);
        let c = c0 + u * (c1 - c0);
        ((1.0 - u) * c * d, u * c * d, d)
    };
    let (a, m, b) = (at(u0), at(0.5 * (u0 + u1)), at(u1));
    let w = length * (u1 - u0) / 6.0;
    (
        [w * (a.0 + 4.0 * m.0 + b.0), w * (a.1 + 4.0 * m.1 + b.1)],
        w * (a.2 + 4.0 * m.2 + b.2),
    )
}

/// Curvature sum `B` (1/m) of the Hertz ellipse equivalent to a strip region of maximum
/// penetration `depth` (m) and `∫ d⁺ dy = area` (m²): for a parabolic gap `d = δ − B y²`,
/// `area = (4/3) δ^{3/2}/√B`, so `B = (16/9) δ³/area²` exactly.
pub fn equivalent_lateral_curvature(depth: f64, area: f64) -> f64 {
    (16.0 / 9.0) * depth.powi(3) / (area * area)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanics::hertz_zone;

    const E_STAR: f64 = 1.148e11;

    /// Load of a parabolic gap `d = δ − B y²` on a uniform grid of `n` nodes over
    /// `[-y_max, y_max]`, offset by `shift` (m).
    fn strip_load(law: &StripLaw, a: f64, b: f64, delta: f64, n: usize, shift: f64) -> f64 {
        let y_max = 1.3 * (delta / b).sqrt();
        let h = 2.0 * y_max / (n - 1) as f64;
        let c = law.stiffness(a, b);
        (0..n - 1)
            .map(|j| {
                let (y0, y1) = (
                    -y_max + j as f64 * h + shift,
                    -y_max + (j + 1) as f64 * h + shift,
                );
                let (w, _) = cell_loads(h, delta - b * y0 * y0, delta - b * y1 * y1, c, c);
                w[0] + w[1]
            })
            .sum()
    }

    #[test]
    fn parabolic_gap_gives_hertz() {
        // Hertz's N = K δ^{3/2} for curvature ratios from a flange contact (B ≫ A) to a
        // conformal tread (B ≪ A). Tolerance: the clipped-linear interpolation of the
        // parabola on 41 nodes across 1.3 × the overlap, O(h²) = 0.3 %.
        let law = StripLaw::new(E_STAR).unwrap();
        for (a, b) in [
            (1.09, 1.67),
            (1.09, 40.0),
            (1.0, 0.6),
            (0.5, 200.0),
            (3.0, 0.5),
        ] {
            let delta = 50e-6;
            let hz = hertz_zone(delta, a, b, E_STAR).unwrap().normal_force;
            for shift in [0.0, 1.3e-5, 1e-4] {
                let n = strip_load(&law, a, b, delta, 41, shift);
                assert!(
                    (n / hz - 1.0).abs() < 3e-3,
                    "A {a} B {b} shift {shift}: {n} vs {hz}"
                );
            }
            // Converges to Hertz as the grid is refined.
            let fine = strip_load(&law, a, b, delta, 401, 0.0);
            assert!(
                (fine / hz - 1.0).abs() < 5e-5,
                "A {a} B {b}: {fine} vs {hz}"
            );
        }
    }

    #[test]
    fn stiffness_table_matches_hertz() {
        // Off the table's nodes; the direct Hertz value beside it.
        let law = StripLaw::new(E_STAR).unwrap();
        for (a, b) in [
            (1.0871, 1.6667),
            (1.0, 77.3),
            (0.93, 0.51),
            (1.0, 4.1e3),
            (2.0e4, 1.0),
        ] {
            let k = hertz_zone(1e-6, a, b, E_STAR).unwrap().coefficient;
            let exact = 0.75 * k * b.sqrt();
            let c = law.stiffness(a, b);
            assert!(
                (c / exact - 1.0).abs() < 1e-5,
                "A {a} B {b}: {c} vs {exact}"
            );
        }
    }

    #[test]
    fn ellipse_table_matches_hertz() {
        let law = StripLaw::new(E_STAR).unwrap();
        for (n, a, b) in [
            (7e4, 1.0871, 1.6667),
            (1.2e4, 0.37, 77.3),
            (9e4, 1.09, 0.51),
            (10.0, 3.0, 4.1e3),
        ] {
            let h = contact_hertz(n, a, b);
            let (ea, eb) = law.ellipse(n, a, b);
            assert!(
                (ea / h.0 - 1.0).abs() < 1e-5 && (eb / h.1 - 1.0).abs() < 1e-5,
                "{n} {a} {b}"
            );
        }
    }

    fn contact_hertz(n: f64, a: f64, b: f64) -> (f64, f64) {
        let h = hertz(n, a, b, E_STAR).unwrap();
        (h.a, h.b)
    }

    #[test]
    fn cell_loads_are_continuous_and_smooth_through_zero() {
        // A node crossing zero: value and slope continuous (C¹).
        let f = |d0: f64| {
            let (w, _) = cell_loads(1e-3, d0, 2e-5, 1e9, 1.2e9);
            w[0] + w[1]
        };
        let slope = |x: f64| (f(x + 1e-13) - f(x - 1e-13)) / 2e-13;
        let eps = 1e-12;
        assert!((f(eps) - f(-eps)).abs() < 2.01 * eps * slope(0.0));
        assert!((slope(-1e-10) / slope(1e-10) - 1.0).abs() < 1e-3);
        // Fully open: nothing; fully closed: the trapezoid of a linear c·d.
        assert_eq!(cell_loads(1e-3, -1e-6, -1e-6, 1e9, 1e9).1, 0.0);
        let (w, area) = cell_loads(2.0, 1.0, 1.0, 3.0, 3.0);
        assert!((w[0] - 3.0).abs() < 1e-12 && (w[1] - 3.0).abs() < 1e-12);
        assert!((area - 2.0).abs() < 1e-12);
    }

    #[test]
    fn equivalent_curvature_is_exact_for_a_parabola() {
        let (delta, b): (f64, f64) = (40e-6, 2.5);
        let w = (delta / b).sqrt();
        let area = 4.0 / 3.0 * delta * w;
        assert!((equivalent_lateral_curvature(delta, area) / b - 1.0).abs() < 1e-12);
    }
}
