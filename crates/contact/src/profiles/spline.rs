//! Cubic smoothing spline (Reinsch 1967; Green & Silverman 1994, ch. 2) through profile
//! points: the C2 curve minimising `Σ (z_i - g(y_i))² + λ ∫ g''² dy`. With `λ = 0` it is
//! the natural interpolating cubic, which reproduces a smooth sampled profile to O(h⁴);
//! `λ > 0` filters measurement noise. Value, slope and curvature are continuous, as the
//! contact mechanics needs (a C1 scheme such as PCHIP would give jumping curvatures).

use crate::{Error, Result};

/// Piecewise cubic `a + b t + c t² + d t³`, `t = y - y_i` on `[y_i, y_{i+1}]`.
#[derive(Debug, Clone)]
pub struct Spline {
    y: Vec<f64>,
    coef: Vec<[f64; 4]>,
}

impl Spline {
    /// Fit through strictly increasing `y` (at least 4 points) with smoothing `lambda` (m³).
    pub fn fit(y: &[f64], z: &[f64], lambda: f64) -> Result<Spline> {
        let n = y.len();
        if n < 4 || z.len() != n {
            return Err(Error::input(
                "points",
                "need at least 4 points with as many z as y",
            ));
        }
        if !(lambda.is_finite() && lambda >= 0.0) {
            return Err(Error::input(
                "smoothing",
                format!("must be finite and >= 0, got {lambda}"),
            ));
        }
        if y.windows(2).any(|w| !(w[1] > w[0])) || z.iter().any(|v| !v.is_finite()) {
            return Err(Error::input(
                "points",
                "y must be strictly increasing and z finite",
            ));
        }
        let h: Vec<f64> = y.windows(2).map(|w| w[1] - w[0]).collect();
        let m = n - 2;
        // Banded symmetric system (R + λ QᵀQ) γ = Qᵀ z: diagonal, first and second off-diagonal.
        let q = |j: usize| [1.0 / h[j], -1.0 / h[j] - 1.0 / h[j + 1], 1.0 / h[j + 1]];
        let mut d = vec![0.0; m];
        let mut e = vec![0.0; m];
        let mut f = vec![0.0; m];
        let mut rhs = vec![0.0; m];
        for j in 0..m {
            let qj = q(j);
            d[j] =
                (h[j] + h[j + 1]) / 3.0 + lambda * (qj[0] * qj[0] + qj[1] * qj[1] + qj[2] * qj[2]);
            if j + 1 < m {
                let qk = q(j + 1);
                e[j] = h[j + 1] / 6.0 + lambda * (qj[1] * qk[0] + qj[2] * qk[1]);
            }
            if j + 2 < m {
                let qk = q(j + 2);
                f[j] = lambda * qj[2] * qk[0];
            }
            rhs[j] = qj[0] * z[j] + qj[1] * z[j + 1] + qj[2] * z[j + 2];
        }
        let gamma = solve_penta(&mut d, &mut e, &mut f, rhs)?;
        let mut mm = vec![0.0; n];
        mm[1..n - 1].copy_from_slice(&gamma);
        // Smoothed values g = z - λ Q γ.
        let mut g = z.to_vec();
        if lambda > 0.0 {
            for (j, &gj) in gamma.iter().enumerate() {
                let qj = q(j);
                for k in 0..3 {
                    g[j + k] -= lambda * qj[k] * gj;
                }
            }
        }
        let coef = (0..n - 1)
            .map(|i| {
                let hi = h[i];
                let b = (g[i + 1] - g[i]) / hi - hi * (2.0 * mm[i] + mm[i + 1]) / 6.0;
                [g[i], b, mm[i] / 2.0, (mm[i + 1] - mm[i]) / (6.0 * hi)]
            })
            .collect();
        Ok(Spline {
            y: y.to_vec(),
            coef,
        })
    }

    pub fn domain(&self) -> (f64, f64) {
        (self.y[0], self.y[self.y.len() - 1])
    }

    /// Value only.
    #[inline]
    pub fn value(&self, y: f64) -> Option<f64> {
        let (lo, hi) = self.domain();
        if !(y >= lo && y <= hi) {
            return None;
        }
        let i = self
            .y
            .partition_point(|&k| k <= y)
            .clamp(1, self.y.len() - 1)
            - 1;
        let t = y - self.y[i];
        let [a, b, c, d] = self.coef[i];
        Some(a + t * (b + t * (c + t * d)))
    }

    /// `(value, slope, second derivative)` at `y`, `None` outside the knots.
    #[inline]
    pub fn eval(&self, y: f64) -> Option<(f64, f64, f64)> {
        let (lo, hi) = self.domain();
        if !(y >= lo && y <= hi) {
            return None;
        }
        let i = self
            .y
            .partition_point(|&k| k <= y)
            .clamp(1, self.y.len() - 1)
            - 1;
        let t = y - self.y[i];
        let [a, b, c, d] = self.coef[i];
        Some((
            a + t * (b + t * (c + t * d)),
            b + t * (2.0 * c + 3.0 * t * d),
            2.0 * c + 6.0 * t * d,
        ))
    }
}

/// LDLᵀ solve of a symmetric positive-definite pentadiagonal system (overwrites the bands).
fn solve_penta(d: &mut [f64], e: &mut [f64], f: &mut [f64], mut b: Vec<f64>) -> Result<Vec<f64>> {
    let m = d.len();
    for i in 0..m {
        if i >= 1 {
            d[i] -= e[i - 1] * e[i - 1] * d[i - 1];
            if i + 1 < m {
                e[i] -= e[i - 1] * f[i - 1] * d[i - 1];
            }
        }
        if i >= 2 {
            d[i] -= f[i - 2] * f[i - 2] * d[i - 2];
        }
        if !(d[i] > 0.0 && d[i].is_finite()) {
            return Err(Error::input(
                "points",
                "spline system is singular (degenerate spacing)",
            ));
        }
        if i + 1 < m {
            e[i] /= d[i];
        }
        if i + 2 < m {
            f[i] /= d[i];
        }
    }
    for i in 0..m {
        if i >= 1 {
            b[i] -= e[i - 1] * b[i - 1];
        }
        if i >= 2 {
            b[i] -= f[i - 2] * b[i - 2];
        }
    }
    for v in b.iter_mut().zip(d.iter()) {
        *v.0 /= v.1;
    }
    for i in (0..m).rev() {
        if i + 1 < m {
            b[i] -= e[i] * b[i + 1];
        }
        if i + 2 < m {
            b[i] -= f[i] * b[i + 2];
        }
    }
    Ok(b)
}
