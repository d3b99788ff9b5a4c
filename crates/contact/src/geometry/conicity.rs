//! Equivalent conicity, EN 15302, by the integration method (its Annex B): the
//! kinematic (Klingel) oscillation `y'' = -Δr(y) / (2 e r0)` is integrated in closed
//! form of its first integral for the amplitude `ŷ`, its wavelength `λ` found, and
//! `tan γe = e r0 (2π / λ)²` (Klingel's formula inverted).
//!
//! The oscillation runs between `y_a < y_b` with `y_b - y_a = 2ŷ` and energy balance
//! `∫_{y_a}^{y_b} Δr dy = 0` (which centres it on asymmetric Δr functions). Half a period
//! is `∫ dy / y'` with `y'² = (1/(e r0)) ∫_y^{y_b} Δr ds`; the inverse-square-root end
//! singularities are removed with `y = c + ŷ sin t`.

use super::rigid::RigidSolver;
use super::setup::ContactGeometry;
use crate::error::positive;
use crate::{Error, Result};

/// Tabulated Δr(y) (`y` increasing, m) and the conicity for amplitude `amplitude` (m).
/// `e`: half the distance between the contact points (m), `r0` the nominal radius (m).
pub fn from_delta_r(y: &[f64], dr: &[f64], amplitude: f64, e: f64, r0: f64) -> Result<f64> {
    positive("amplitude", amplitude)?;
    positive("e", e)?;
    positive("r0", r0)?;
    if y.len() < 3 || y.len() != dr.len() || y.windows(2).any(|w| !(w[1] > w[0])) {
        return Err(Error::input(
            "y",
            "need >= 3 strictly increasing points with as many Δr",
        ));
    }
    // Cumulative integral of the piecewise-linear Δr.
    let mut cum = vec![0.0; y.len()];
    for i in 1..y.len() {
        cum[i] = cum[i - 1] + 0.5 * (dr[i] + dr[i - 1]) * (y[i] - y[i - 1]);
    }
    let integral = |x: f64| -> f64 {
        let i = y.partition_point(|&v| v <= x).clamp(1, y.len() - 1) - 1;
        let t = x - y[i];
        let slope = (dr[i + 1] - dr[i]) / (y[i + 1] - y[i]);
        cum[i] + dr[i] * t + 0.5 * slope * t * t
    };
    let (lo, hi) = (y[0], y[y.len() - 1]);
    if 2.0 * amplitude > hi - lo {
        return Err(Error::input(
            "amplitude",
            "larger than half the tabulated range",
        ));
    }
    // Centre c with ∫_{c-ŷ}^{c+ŷ} Δr = 0 (monotonic in c when Δr increases).
    let balance = |c: f64| integral(c + amplitude) - integral(c - amplitude);
    let (mut a, mut b) = (lo + amplitude, hi - amplitude);
    if balance(a) > 0.0 || balance(b) < 0.0 {
        return Err(Error::input(
            "amplitude",
            "Δr gives no restoring oscillation at this amplitude",
        ));
    }
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if balance(m) > 0.0 { b = m } else { a = m }
    }
    let c = 0.5 * (a + b);
    let yb = c + amplitude;
    // Half period (in x): ∫_{-π/2}^{π/2} ŷ cos t / sqrt(S(y)/(e r0)) dt, midpoint rule.
    let n = 2000;
    let mut half = 0.0;
    for k in 0..n {
        let t = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * (k as f64 + 0.5) / n as f64;
        let yy = c + amplitude * t.sin();
        let s = (integral(yb) - integral(yy)) / (e * r0);
        if !(s > 0.0) {
            return Err(Error::input(
                "amplitude",
                "Δr is not restoring over the oscillation",
            ));
        }
        half += amplitude * t.cos() / s.sqrt();
    }
    half *= std::f64::consts::PI / n as f64;
    let lambda = 2.0 * half;
    Ok(e * r0 * (2.0 * std::f64::consts::PI / lambda).powi(2))
}

/// Equivalent conicity of a wheelset on a track at `amplitude` (m): Δr from the rigid
/// solution every 0.05 mm over ±(amplitude + 1 mm), zero yaw; `e` from the contact points
/// of the centred wheelset.
pub fn equivalent_conicity(geom: &ContactGeometry, amplitude: f64) -> Result<f64> {
    positive("amplitude", amplitude)?;
    if amplitude > 0.015 {
        return Err(Error::input("amplitude", "must be <= 0.015 m"));
    }
    let step = 0.05e-3;
    let n = ((amplitude + 1e-3) / step).ceil() as i64;
    let shifts: Vec<f64> = (-n..=n).map(|i| i as f64 * step).collect();
    let mut solver = RigidSolver::new(geom);
    let mut dr = Vec::with_capacity(shifts.len());
    let mut e = 0.0;
    for &s in &shifts {
        let r = solver.solve(s, 0.0)?;
        if s == 0.0 {
            e = 0.5 * (r.contacts[0][0].rail_point[1] - r.contacts[1][0].rail_point[1]);
        }
        dr.push(r.delta_r());
    }
    from_delta_r(&shifts, &dr, amplitude, e, geom.wheelset.wheel_radius)
}
