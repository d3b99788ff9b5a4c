//! CONTACT's **friction memory** (user guide, "Friction memory"; E.A.H. Vollebregt, "The
//! quasi-steady approach for transient rolling with velocity-dependent friction", 2012):
//! the friction coefficient of a material point relaxes towards the steady law,
//! `dμ/dt = −max(s_a, s0)/d_c · (μ − μ_s(s_a))`, `s_a` the local slip speed, `d_c` the memory
//! distance, `s0` a small speed that lets μ change in adhesion too.
//!
//! Discretised as CONTACT (`m_stang`): over a step `dt = dq/V`,
//! `θ = d_c/(d_c + dt·max(s_a, s0))`, `μ = θ μ_prev + (1 − θ) μ_s(s_a)`, with `μ_prev` the
//! previous step's μ at the same material point (the element `dq` upstream) and, in steady
//! rolling, the upstream element's μ marched from the grid's leading edge, where it is the
//! static value `μ_s(0)`. With the slip per unit rolled distance `t = |s|`, `s_a = V t`, so
//! `dt·s_a = dq·t` and `θ = 1/(1 + (dq/d_c) max(t, s0/V))`.

use super::element::{ElementLaw, LocalFriction};
use crate::error::{Error, Result};

/// The memory parameters: `distance` `d_c` (m, > 0), `velocity` `s0` (m/s, ≥ 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionMemory {
    pub distance: f64,
    pub velocity: f64,
}

impl FrictionMemory {
    /// The values of CONTACT's reference runs (`../shared/reference/contact-transient`):
    /// `MEMDST = 0.010 mm`, `MEM_S0 = 1 mm/s`.
    pub const CONTACT_REFERENCE: FrictionMemory = FrictionMemory {
        distance: 1e-5,
        velocity: 1e-3,
    };

    pub fn new(distance: f64, velocity: f64) -> Result<Self> {
        if !(distance.is_finite() && distance > 0.0) {
            return Err(Error::input(
                "memory_distance",
                format!("must be > 0 (m), got {distance}"),
            ));
        }
        if !(velocity.is_finite() && velocity >= 0.0) {
            return Err(Error::input(
                "memory_velocity",
                format!("must be >= 0 (m/s), got {velocity}"),
            ));
        }
        Ok(Self { distance, velocity })
    }

    /// The step constants `(c, t0) = (dq/d_c, s0/V)` of [`MemoryLaw`].
    pub(crate) fn step(&self, dq: f64, speed: f64) -> (f64, f64) {
        (dq / self.distance, self.velocity / speed)
    }
}

/// The element law with memory: `μ(t) = θ(t) m + (1 − θ(t)) μ_s(t)`,
/// `θ = 1/(1 + c max(t, t0))`, `m` the previous μ of the material point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct MemoryLaw<'a> {
    pub base: &'a LocalFriction,
    pub m: f64,
    pub c: f64,
    pub t0: f64,
}

impl MemoryLaw<'_> {
    #[inline]
    fn theta(&self, t: f64) -> (f64, f64) {
        if t > self.t0 {
            let th = 1.0 / (1.0 + self.c * t);
            (th, -self.c * th * th)
        } else {
            (1.0 / (1.0 + self.c * self.t0), 0.0)
        }
    }
}

impl ElementLaw for MemoryLaw<'_> {
    #[inline]
    fn mu_t(&self, t: f64) -> (f64, f64) {
        let (ms, dms) = self.base.mu(t);
        let (th, dth) = self.theta(t);
        (
            th * self.m + (1.0 - th) * ms,
            dth * (self.m - ms) + (1.0 - th) * dms,
        )
    }
    fn mu_bound(&self) -> f64 {
        self.base.mu_bound().max(self.m)
    }
    #[inline]
    fn mu_m(&self, t: f64) -> f64 {
        self.theta(t).0
    }
}

#[cfg(test)]
mod tests {
    use super::super::element::element_lin;
    use super::*;

    #[test]
    fn memory_law_derivatives_match_differences() {
        let base = LocalFriction::SlipVelocity {
            mu0: 0.35,
            a_ratio: 0.35,
            b_decay: std::f64::consts::LN_2 / 0.11667,
            speed: 16.667,
        };
        let d = [2.0, 1.5];
        for m in [0.2, 0.34] {
            let law = |m: f64| MemoryLaw {
                base: &base,
                m,
                c: 19.7,
                t0: 6e-5,
            };
            let q = [1.3, -0.7];
            let e = element_lin(q, d, 1.0, &law(m), true);
            assert!(e.slip);
            let h = 1e-6;
            let ep = element_lin(q, d, 1.0, &law(m + h), false);
            let em = element_lin(q, d, 1.0, &law(m - h), false);
            for k in 0..2 {
                let fd = (ep.p[k] - em.p[k]) / (2.0 * h);
                assert!((e.jm[k] - fd).abs() < 1e-7, "jm {k}: {} vs {fd}", e.jm[k]);
            }
            let fd = (ep.mu - em.mu) / (2.0 * h);
            assert!((e.mu_m - fd).abs() < 1e-7, "mu_m {} vs {fd}", e.mu_m);
            for c in 0..2 {
                let (mut qp, mut qm) = (q, q);
                qp[c] += h;
                qm[c] -= h;
                let a = element_lin(qp, d, 1.0, &law(m), false);
                let b = element_lin(qm, d, 1.0, &law(m), false);
                let fd = (a.mu - b.mu) / (2.0 * h);
                assert!((e.mu_q[c] - fd).abs() < 1e-7, "mu_q {c}");
                for k in 0..2 {
                    let fd = (a.p[k] - b.p[k]) / (2.0 * h);
                    assert!((e.jq[2 * k + c] - fd).abs() < 1e-7, "jq {k}{c}");
                }
            }
        }
    }
}
