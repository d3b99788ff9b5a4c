//! Exact closed-loop poles for a rigid or a modal rail: state-space matrix of the wheel (and
//! rail) modes with the linearised contact, eigenvalues with faer.
//!
//! With modal coordinates `q`, `u = Ψ q` at the contacts and `F = A_v u̇ + A_u u`
//! (see [`crate::coupling::contact_law`]):
//! `q̈ + C q̇ + K q = Ψᵀ F`, i.e. `ẋ = [[0, I], [−K + ΨᵀA_uΨ, −C + ΨᵀA_vΨ]] x`; a rotating
//! wheel adds its pairs' gyroscopic and circulatory terms to `C` and `K` ([`crate::rotation`]).

use crate::coupling::Model;
use crate::eig::RealEig;
use crate::rail::Rail;
use crate::wheel::DOF;
use contact::{Error, Result};
use std::f64::consts::TAU;

/// One closed-loop eigenvalue `s` (one member of each conjugate pair, Im s ≥ 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pole {
    /// `Im s / 2π` (Hz).
    pub frequency: f64,
    /// `Re s` (1/s); positive means unstable.
    pub growth_rate: f64,
}

/// All closed-loop poles with `Im s ≥ 0`, sorted by frequency.
pub fn closed_loop_poles(model: &Model) -> Result<Vec<Pole>> {
    let wheel = &model.wheel;
    // Rail modes join the wheel modes with the opposite sign of shape: the rail carries −F
    // and the contact sees the relative motion u_w − u_r (the sign of a modal coordinate is
    // arbitrary, so only the rotation into each contact frame matters).
    let rail = match &model.rail {
        Rail::Rigid => None,
        Rail::Modal(r) => Some(r),
        _ => {
            return Err(Error::input(
                "rail",
                "exact closed-loop poles need a rigid or a modal rail (use method=\"nyquist\" otherwise)",
            ));
        }
    };
    if model.has_dynamics() {
        return Err(Error::input(
            "contact_dynamics",
            "the exact state-space poles need a finite-state contact: use contact_dynamics=\"steady\" (the non-steady contact's poles come from det(I - G(s)), method=\"nyquist\")",
        ));
    }
    let nw = wheel.n_modes();
    let nr = rail.map_or(0, |r| r.n_modes());
    let n = nw + nr;
    if n == 0 {
        return Ok(Vec::new());
    }
    let (mut freq, mut zeta) = (wheel.frequency().to_vec(), wheel.damping().to_vec());
    if let Some(r) = rail {
        freq.extend_from_slice(r.frequency());
        zeta.extend_from_slice(r.damping());
    }
    let shape = |k: usize, c: usize| -> [f64; DOF] {
        match rail {
            Some(r) if k >= nw => {
                let s = Rail::shape_in_contact_frame(r.shape(k - nw, 0), model.contacts[c].angle);
                s.map(|x| -x)
            }
            _ => {
                let s = wheel.shape(k, c);
                [s[0], s[1], s[2], s[3]]
            }
        }
    };
    let laws: Vec<_> = (0..model.contacts.len()).map(|c| model.law(c)).collect();
    let mut eig = RealEig::new(2 * n);
    let a = eig.matrix();
    for r in 0..n {
        a[(r, n + r)] = 1.0;
        let wr = TAU * freq[r];
        a[(n + r, r)] = -wr * wr;
        a[(n + r, n + r)] = -2.0 * zeta[r] * wr;
    }
    // A rotating wheel's pairs: gyroscopic and circulatory terms (crate::rotation).
    for (r, k, v, velocity) in wheel.rotation_terms() {
        a[(n + r, if velocity { n + k } else { k })] += v;
    }
    for (ci, (av, au)) in laws.iter().enumerate() {
        for r in 0..n {
            let pr = shape(r, ci);
            for k in 0..n {
                let pk = shape(k, ci);
                let (mut sv, mut su) = (0.0, 0.0);
                for i in 0..DOF {
                    if pr[i] == 0.0 {
                        continue;
                    }
                    for j in 0..DOF {
                        sv += pr[i] * av[i][j] * pk[j];
                        su += pr[i] * au[i][j] * pk[j];
                    }
                }
                a[(n + r, k)] += su;
                a[(n + r, n + k)] += sv;
            }
        }
    }
    let mut poles: Vec<Pole> = eig
        .eigenvalues()?
        .into_iter()
        .filter(|s| s.im >= 0.0)
        .map(|s| Pole {
            frequency: s.im / TAU,
            growth_rate: s.re,
        })
        .collect();
    poles.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    Ok(poles)
}

/// The unstable ones (growth rate > 0).
pub fn unstable_poles(model: &Model) -> Result<Vec<Pole>> {
    Ok(closed_loop_poles(model)?
        .into_iter()
        .filter(|p| p.growth_rate > 0.0)
        .collect())
}
