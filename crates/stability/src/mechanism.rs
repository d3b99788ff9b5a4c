//! What drives an instability: the dominant wheel mode at a Nyquist crossing and whether it
//! (or the most fed-back combination of its degenerate cos/sin group) is negatively damped by
//! the contact's velocity feedback.

use crate::coupling::{Law, Model};
use crate::eig::RealEig;
pub use crate::instability::Mechanism;
use crate::instability::{Crossing, Instability};
use crate::wheel::{DOF, WheelModes};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;

/// Relative frequency difference below which two modes are one degenerate group (the cos and
/// sin members of an axisymmetric wheel's (n, m) mode have equal frequencies by symmetry).
const DEGENERATE: f64 = 1e-6;

/// Largest velocity feedback `cᵀ(ΨᵀA_vΨ)c` over unit combinations `c` of the modes degenerate
/// with mode `r` (itself alone: `ψᵀA_vψ`). Any combination of a degenerate group is a mode, so
/// the group is negatively damped when its most fed-back combination is — e.g. the
/// combination whose contact motion lies along the creep direction. On a rotating wheel the
/// pair is split and its travelling waves are used instead.
fn group_feedback(wheel: &WheelModes, laws: &[Law], r: usize) -> f64 {
    let fr = wheel.frequency()[r];
    if wheel.pair_shift(r).is_some() {
        // A rotating pair vibrates as two travelling waves (ψ_c ± iψ_s)/√2 of different
        // frequencies; the feedback of each is the mean of the members' (the symmetric part
        // gives no cross term for a quadrature combination).
        let p = wheel.pairs().iter().find(|p| p.cos == r || p.sin == r);
        if let Some(p) = p {
            let fb = |k: usize| -> f64 {
                let mut v = 0.0;
                for (ci, (av, _)) in laws.iter().enumerate() {
                    let pk = wheel.shape(k, ci);
                    for i in 0..DOF {
                        for j in 0..DOF {
                            v += pk[i] * av[i][j] * pk[j];
                        }
                    }
                }
                v
            };
            return 0.5 * (fb(p.cos) + fb(p.sin));
        }
    }
    let group: Vec<usize> = (0..wheel.n_modes())
        .filter(|&k| (wheel.frequency()[k] - fr).abs() <= DEGENERATE * fr)
        .collect();
    let g = group.len();
    let mut m = vec![0.0; g * g];
    for (p, &k) in group.iter().enumerate() {
        for (q, &l) in group.iter().enumerate() {
            for (ci, (av, _)) in laws.iter().enumerate() {
                let (pk, pl) = (wheel.shape(k, ci), wheel.shape(l, ci));
                for i in 0..DOF {
                    for j in 0..DOF {
                        // symmetric part: only it enters the energy balance cᵀ S c
                        m[p * g + q] += 0.5 * (pk[i] * av[i][j] * pl[j] + pl[i] * av[i][j] * pk[j]);
                    }
                }
            }
        }
    }
    let own = group.iter().position(|&k| k == r).unwrap_or(0);
    if g == 1 {
        return m[0];
    }
    let mut eig = RealEig::new(g);
    for p in 0..g {
        for q in 0..g {
            eig.matrix()[(p, q)] = m[p * g + q];
        }
    }
    // Symmetric: real eigenvalues. A solver failure (not seen for g = 2) falls back to the
    // dominant mode alone.
    match eig.eigenvalues() {
        Ok(l) => l.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max),
        Err(_) => m[own * g + own],
    }
}

/// Dominant mode, effective damping and mechanism at a crossing.
pub(crate) fn describe(model: &Model, c: &Crossing) -> Instability {
    let w = TAU * c.frequency;
    let wheel = &model.wheel;
    let laws: Vec<_> = (0..model.contacts.len()).map(|c| model.law(c)).collect();
    let inv_iw = C64::new(0.0, -1.0 / w);
    let mut best = (0usize, -1.0f64);
    for r in 0..wheel.n_modes() {
        let wr = TAU * wheel.frequency()[r];
        let z = wheel.damping()[r];
        let den = |v: f64| C64::new(wr * wr - v * v, 2.0 * z * wr * v).norm();
        // A member of a rotating pair resonates at ω_r ∓ nΩ: the nearer of its two waves.
        let d = match wheel.pair_shift(r) {
            Some(shift) => den(w + shift).min(den(w - shift)),
            None => den(w),
        };
        let mut apsi = 0.0;
        let mut psi2 = 0.0;
        for (ci, (av, au)) in laws.iter().enumerate() {
            let p = wheel.shape(r, ci);
            for i in 0..DOF {
                let mut acc = C64::new(0.0, 0.0);
                for j in 0..DOF {
                    acc += (C64::from(av[i][j]) + inv_iw * au[i][j]) * p[j];
                }
                apsi += acc.norm_sqr();
                psi2 += p[i] * p[i];
            }
        }
        let contribution = (apsi * psi2).sqrt() * w / d;
        if contribution > best.1 {
            best = (r, contribution);
        }
    }
    let r = best.0;
    let wr = TAU * wheel.frequency()[r];
    let effective_damping = wheel.damping()[r] - group_feedback(wheel, &laws, r) / (2.0 * wr);
    Instability {
        frequency: c.frequency,
        margin: c.real,
        branch: c.branch,
        mode: r,
        mode_frequency: wheel.frequency()[r],
        effective_damping,
        mechanism: if effective_damping < 0.0 {
            Mechanism::FallingFriction
        } else {
            Mechanism::ModeCoupling
        },
    }
}
