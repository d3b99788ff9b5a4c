//! The dominant wheel mode of an instability and its effective damping, an informative
//! number; the mechanism itself is decided by tests on the model (`crate::cause`).
//!
//! The modal equation of mode `r` alone is `(ω_r² − ω² + 2iζω_rω) q = iω ψᵀK(ω)ψ q`, where
//! `K = (I − A Y_r)⁻¹ A` is the contact law `A(ω)` (creep velocity *and* normal-load terms)
//! closed through the rail mobility `Y_r`: the force per wheel contact velocity. Near ω_r,
//! `Re ψᵀKψ` acts as negative damping, so the effective damping ratio is
//! `ζ − Re ψᵀKψ / (2ω_r)`; for a degenerate group, `ψᵀKψ` is the group's matrix and its
//! eigenvalue of largest real part is taken (degenerate perturbation: each eigenvector is a
//! mode of the group). A sign of this number used to decide the label (negative: falling
//! friction, else mode coupling); it called "mode coupling" instabilities that vanish with
//! constant friction (issue 25), so it is now reported only.

use crate::coupling::Model;

/// A contact's complex 4×4 law at one frequency.
type Law4 = [[C64; DOF]; DOF];
use crate::eig::ComplexEig;
pub use crate::instability::Mechanism;
use crate::instability::{Crossing, Instability};
use crate::wheel::{DOF, WheelModes};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;

/// Relative frequency difference below which two modes are one degenerate group (the cos and
/// sin members of an axisymmetric wheel's (n, m) mode have equal frequencies by symmetry).
const DEGENERATE: f64 = 1e-6;

/// `K = (I − A Y_r)⁻¹ A` at angular frequency `w` (row-major `dim × dim`): the contact force
/// per unit wheel velocity at the contacts with the rail's response condensed in (`K = A` on a
/// rigid rail). If `I − A Y_r` is singular the rail is left out (`K = A`).
fn condensed_law(model: &Model, laws: &[Law4], w: f64) -> Vec<C64> {
    let m = model.dim();
    let mut a = vec![C64::new(0.0, 0.0); m * m];
    for (c, l) in laws.iter().enumerate() {
        for i in 0..DOF {
            for j in 0..DOF {
                a[(c * DOF + i) * m + c * DOF + j] = l[i][j];
            }
        }
    }
    if model.rail.is_rigid() {
        return a;
    }
    let mut yr = vec![C64::new(0.0, 0.0); m * m];
    model.add_rail(&model.rail.track_mobility(w / TAU), &mut yr);
    // Solve (I − A Y_r) K = A by Gaussian elimination with partial pivoting (m ≤ 8 or so).
    let mut lhs = vec![C64::new(0.0, 0.0); m * m];
    for i in 0..m {
        for j in 0..m {
            let mut v = if i == j {
                C64::new(1.0, 0.0)
            } else {
                C64::new(0.0, 0.0)
            };
            for k in 0..m {
                v -= a[i * m + k] * yr[k * m + j];
            }
            lhs[i * m + j] = v;
        }
    }
    let mut rhs = a.clone();
    for col in 0..m {
        let p = (col..m)
            .max_by(|&x, &y| lhs[x * m + col].norm().total_cmp(&lhs[y * m + col].norm()))
            .unwrap_or(col);
        if lhs[p * m + col].norm() == 0.0 {
            return a;
        }
        for j in 0..m {
            lhs.swap(col * m + j, p * m + j);
            rhs.swap(col * m + j, p * m + j);
        }
        let d = lhs[col * m + col];
        for r in col + 1..m {
            let f = lhs[r * m + col] / d;
            if f == C64::new(0.0, 0.0) {
                continue;
            }
            for j in 0..m {
                let (u, v) = (lhs[col * m + j], rhs[col * m + j]);
                lhs[r * m + j] -= f * u;
                rhs[r * m + j] -= f * v;
            }
        }
    }
    for col in (0..m).rev() {
        let d = lhs[col * m + col];
        for j in 0..m {
            let mut v = rhs[col * m + j];
            for k in col + 1..m {
                v -= lhs[col * m + k] * rhs[k * m + j];
            }
            rhs[col * m + j] = v / d;
        }
    }
    rhs
}

/// `ψ_kᵀ K ψ_l` over the stacked contact shapes of modes `k` and `l`.
fn modal_k(wheel: &WheelModes, k_mat: &[C64], k: usize, l: usize) -> C64 {
    let (pk, pl) = (wheel.stacked_shape(k), wheel.stacked_shape(l));
    let m = pk.len();
    let mut v = C64::new(0.0, 0.0);
    for i in 0..m {
        if pk[i] == 0.0 {
            continue;
        }
        for j in 0..m {
            v += pk[i] * k_mat[i * m + j] * pl[j];
        }
    }
    v
}

/// Largest real part of the feedback `ψᵀKψ` over the degenerate group of mode `r` (itself
/// alone: `Re ψᵀKψ`): the eigenvalues of the group's matrix `ΨᵀKΨ`, each belonging to a
/// combination of the group that is a mode. On a rotating wheel the pair is split and
/// vibrates as two travelling waves (ψ_c ± iψ_s)/√2 at different frequencies; the feedback
/// of each is the mean of the members' (the cross terms cancel for a quadrature pair).
fn group_feedback(wheel: &WheelModes, k_mat: &[C64], r: usize) -> f64 {
    let fr = wheel.frequency()[r];
    if wheel.pair_shift(r).is_some() {
        if let Some(p) = wheel.pairs().iter().find(|p| p.cos == r || p.sin == r) {
            return 0.5
                * (modal_k(wheel, k_mat, p.cos, p.cos) + modal_k(wheel, k_mat, p.sin, p.sin)).re;
        }
    }
    let group: Vec<usize> = (0..wheel.n_modes())
        .filter(|&k| (wheel.frequency()[k] - fr).abs() <= DEGENERATE * fr)
        .collect();
    let g = group.len();
    let own = modal_k(wheel, k_mat, r, r).re;
    if g <= 1 {
        return own;
    }
    let mut d = vec![C64::new(0.0, 0.0); g * g];
    for (p, &k) in group.iter().enumerate() {
        for (q, &l) in group.iter().enumerate() {
            d[p * g + q] = modal_k(wheel, k_mat, k, l);
        }
    }
    let mut out = vec![C64::new(0.0, 0.0); g];
    // A solver failure (not seen for g = 2) falls back to the dominant mode alone.
    match ComplexEig::new(g).eigenvalues(&d, &mut out) {
        Ok(()) => out.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max),
        Err(_) => own,
    }
}

/// Dominant mode, effective damping and mechanism of the instability at closed-loop
/// `frequency` (Hz) with `growth_rate` (1/s), tracked from crossing `c`.
pub(crate) fn describe(
    model: &Model,
    c: &Crossing,
    frequency: f64,
    growth_rate: f64,
) -> Instability {
    let w = TAU * frequency;
    let wheel = &model.wheel;
    let s = C64::new(0.0, w);
    let laws: Vec<Law4> = (0..model.contacts.len())
        .map(|c| model.law_s(c, s, Some(frequency)))
        .collect();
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
        for (ci, l) in laws.iter().enumerate() {
            let p = wheel.shape(r, ci);
            for i in 0..DOF {
                let mut acc = C64::new(0.0, 0.0);
                for j in 0..DOF {
                    acc += l[i][j] * p[j];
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
    let k_mat = condensed_law(model, &laws, w);
    let effective_damping = wheel.damping()[r] - group_feedback(wheel, &k_mat, r) / (2.0 * wr);
    Instability {
        frequency,
        growth_rate,
        crossing_frequency: c.frequency,
        margin: c.real,
        branch: c.branch,
        mode: r,
        mode_frequency: wheel.frequency()[r],
        effective_damping,
        contact_gain: model.contacts.first().map_or(f64::NAN, |c| {
            c.dynamics.as_ref().map_or(1.0, |d| d.gain(frequency))
        }),
        mechanism: crate::cause::classify(model, r, frequency, growth_rate),
    }
}
