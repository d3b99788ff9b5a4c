//! The element problem of the tangential solver: one element's traction on Coulomb's disc
//! (or under a slip-velocity-dependent friction law), given the traction that would make its
//! slip vanish, with its analytic Jacobian.

/// Friction law applied element by element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LocalFriction {
    /// Coulomb, one μ.
    Coulomb { mu: f64 },
    /// μ of the local slip speed `w = V|s|` (m/s), Polach's form
    /// `μ = μ0 ((1 - A) e^(-B w) + A)`, `A = μ∞/μ0`, `B` (s/m) = ln 2/s½ for CONTACT's
    /// exponential law `μ∞ + (μ0 - μ∞) e^(-ln2 w/s½)`; `speed` `V` (m/s).
    SlipVelocity {
        mu0: f64,
        a_ratio: f64,
        b_decay: f64,
        speed: f64,
    },
}

impl LocalFriction {
    /// `(μ, dμ/dt)` at the dimensionless slip `t = |s|`.
    #[inline]
    pub(crate) fn mu(&self, t: f64) -> (f64, f64) {
        match *self {
            LocalFriction::Coulomb { mu } => (mu, 0.0),
            LocalFriction::SlipVelocity {
                mu0,
                a_ratio,
                b_decay,
                speed,
            } => {
                let k = b_decay * speed;
                let e = (-k * t).exp();
                (
                    mu0 * ((1.0 - a_ratio) * e + a_ratio),
                    -mu0 * (1.0 - a_ratio) * k * e,
                )
            }
        }
    }

    pub fn mu_static(&self) -> f64 {
        self.mu(0.0).0
    }
}

/// A friction bound as the element problem sees it: `μ(t)` and `∂μ/∂t` at the slip `t = |s|`,
/// an upper bound of μ over `t ≥ 0` (for the root bracket), and `∂μ/∂m`, the sensitivity to
/// the memory state `m` (the previous μ of the material point; zero without memory).
pub(crate) trait ElementLaw {
    fn mu_t(&self, t: f64) -> (f64, f64);
    fn mu_bound(&self) -> f64;
    fn mu_m(&self, _t: f64) -> f64 {
        0.0
    }
}

impl ElementLaw for LocalFriction {
    #[inline]
    fn mu_t(&self, t: f64) -> (f64, f64) {
        self.mu(t)
    }
    fn mu_bound(&self) -> f64 {
        // Coulomb or falling (a_ratio ≤ 1): μ(0) is the largest
        self.mu(0.0).0
    }
}

/// The element problem. `q`: traction that would make the slip vanish, `d`: diagonal of the
/// element's own slip response, `pn`: pressure. Returns `(p, |s|, slipping)`.
#[inline]
pub(crate) fn element<L: ElementLaw>(
    q: [f64; 2],
    d: [f64; 2],
    pn: f64,
    fr: &L,
) -> ([f64; 2], f64, bool) {
    let e = element_lin(q, d, pn, fr, false);
    (e.p, e.t, e.slip)
}

/// The element problem with its full linearisation (memory included).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ElementLin {
    pub p: [f64; 2],
    pub t: f64,
    pub slip: bool,
    /// μ at the solution.
    pub mu: f64,
    /// `∂p/∂q` (row-major 2 × 2).
    pub jq: [f64; 4],
    /// `∂p/∂m` at fixed `q`.
    pub jm: [f64; 2],
    /// `∂μ/∂q` and `∂μ/∂m` of the solution's μ (total, through `t(q, m)`).
    pub mu_q: [f64; 2],
    pub mu_m: f64,
}

/// [`element`] with the derivatives of [`ElementLin`] (if `jac`).
pub(crate) fn element_lin<L: ElementLaw>(
    q: [f64; 2],
    d: [f64; 2],
    pn: f64,
    fr: &L,
    jac: bool,
) -> ElementLin {
    let g0 = fr.mu_t(0.0).0 * pn;
    let qn = q[0].hypot(q[1]);
    if qn <= g0 {
        return ElementLin {
            p: q,
            t: 0.0,
            slip: false,
            mu: fr.mu_t(0.0).0,
            jq: [1.0, 0.0, 0.0, 1.0],
            jm: [0.0; 2],
            mu_q: [0.0; 2],
            mu_m: fr.mu_m(0.0),
        };
    }
    // Σ (d_k q_k/(t + g(t) d_k))² = 1 for the slip t = |s| > 0. With g(t) ≤ gmax = μ_bound pn,
    // t0 = |Dq| - gmax max d gives f(t0) ≥ 0, and f(|Dq|) ≤ 0: a bracket.
    let gmax = fr.mu_bound() * pn;
    let dq = [d[0] * q[0], d[1] * q[1]];
    let f = |t: f64| -> (f64, f64) {
        let (mu, dmu) = fr.mu_t(t);
        let g = mu * pn;
        let dg = dmu * pn;
        let (mut v, mut dv) = (-1.0, 0.0);
        for k in 0..2 {
            let den = t + g * d[k];
            let z = dq[k] / den;
            v += z * z;
            dv += -2.0 * z * z / den * (1.0 + dg * d[k]);
        }
        (v, dv)
    };
    let dqn = dq[0].hypot(dq[1]);
    let (mut lo, mut hi) = ((dqn - gmax * d[0].max(d[1])).max(0.0), dqn);
    let mut t = lo;
    for _ in 0..100 {
        let (v, dv) = f(t);
        if v > 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        let mut tn = if dv < 0.0 { t - v / dv } else { f64::NAN };
        if !(tn >= lo && tn <= hi) {
            tn = 0.5 * (lo + hi);
        }
        let done = (tn - t).abs() <= 1e-14 * tn || hi - lo <= 1e-14 * hi || v.abs() < 1e-15;
        t = tn;
        if done {
            break;
        }
    }
    let (mu, dmu) = fr.mu_t(t);
    let (g, dg) = (mu * pn, dmu * pn);
    let den = [t + g * d[0], t + g * d[1]];
    let z = [dq[0] / den[0], dq[1] / den[1]];
    let p = [g * z[0], g * z[1]];
    let mut out = ElementLin {
        p,
        t,
        slip: true,
        mu,
        ..Default::default()
    };
    if !jac {
        return out;
    }
    // ∂t/∂q_j = -Φ_qj/Φ_t; ∂z_k/∂q_j = δ_kj d_k/den_k - z_k (1 + g' d_k)/den_k ∂t/∂q_j
    let phi_t: f64 = (0..2)
        .map(|k| -2.0 * z[k] * z[k] * (1.0 + dg * d[k]) / den[k])
        .sum();
    for j in 0..2 {
        let phi_q = 2.0 * z[j] * d[j] / den[j];
        let dt = if phi_t != 0.0 { -phi_q / phi_t } else { 0.0 };
        out.mu_q[j] = dmu * dt;
        for k in 0..2 {
            let delta = if k == j { d[k] / den[k] } else { 0.0 };
            let dz = delta - z[k] * (1.0 + dg * d[k]) / den[k] * dt;
            out.jq[2 * k + j] = dg * z[k] * dt + g * dz;
        }
    }
    // memory state m: g_m = pn ∂μ/∂m at fixed t; ∂z_k/∂m|_t = -z_k d_k g_m/den_k
    let mum = fr.mu_m(t);
    if mum != 0.0 {
        let gm = pn * mum;
        let phi_m: f64 = (0..2)
            .map(|k| -2.0 * z[k] * z[k] * d[k] * gm / den[k])
            .sum();
        let dt = if phi_t != 0.0 { -phi_m / phi_t } else { 0.0 };
        out.mu_m = mum + dmu * dt;
        for k in 0..2 {
            let dz = -z[k] / den[k] * (dt * (1.0 + dg * d[k]) + d[k] * gm);
            out.jm[k] = (gm + dg * dt) * z[k] + g * dz;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn element_problem_on_the_circle() {
        let fr = LocalFriction::Coulomb { mu: 0.3 };
        let d = [2.0, 1.5];
        // inside: adhesion, p = q
        let (p, t, slip) = element([0.1, 0.1], d, 1.0, &fr);
        assert!(!slip && t == 0.0 && p == [0.1, 0.1]);
        // outside: |p| = g and s = D(p - q) ∥ -p
        let q = [1.0, -0.4];
        let (p, t, slip) = element(q, d, 1.0, &fr);
        assert!(slip && t > 0.0);
        assert!((p[0].hypot(p[1]) - 0.3).abs() < 1e-13);
        let s = [d[0] * (p[0] - q[0]), d[1] * (p[1] - q[1])];
        assert!((s[0].hypot(s[1]) - t).abs() < 1e-12);
        assert!((s[0] * p[1] - s[1] * p[0]).abs() < 1e-12 && s[0] * p[0] < 0.0);
        // falling friction: the bound is μ(t)
        let ff = LocalFriction::SlipVelocity {
            mu0: 0.35,
            a_ratio: 0.35,
            b_decay: 5.94,
            speed: 16.667,
        };
        let (p, t, _) = element([2.0, 0.5], d, 1.0, &ff);
        assert!((p[0].hypot(p[1]) - ff.mu(t).0).abs() < 1e-12);
        // analytic Jacobian against central differences (Coulomb and falling)
        for fr in [fr, ff] {
            let q = [1.3, -0.7];
            let j = element_lin(q, d, 1.0, &fr, true).jq;
            for c in 0..2 {
                let h = 1e-6;
                let (mut qp, mut qm) = (q, q);
                qp[c] += h;
                qm[c] -= h;
                let (a, _, _) = element(qp, d, 1.0, &fr);
                let (b, _, _) = element(qm, d, 1.0, &fr);
                for k in 0..2 {
                    let fd = (a[k] - b[k]) / (2.0 * h);
                    assert!(
                        (j[2 * k + c] - fd).abs() < 1e-7,
                        "{k}{c}: {} vs {fd}",
                        j[2 * k + c]
                    );
                }
            }
        }
    }
}
