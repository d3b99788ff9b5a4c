//! From the Nyquist crossings to the instabilities: how many (the net count), and for each its
//! closed-loop frequency and growth rate, the root of `det(I − G(s)) = 0` in the right half
//! plane.
//!
//! **Count.** The generalised Nyquist criterion counts encirclements of +1 by all eigenvalue
//! loci together: the number of unstable pairs is the number of downward crossings of the ray
//! (1, +∞) minus the number of upward ones, summed over all branches. Which branch a crossing
//! lies on depends on how eigenvalues are connected where they pass close, so no per-branch
//! rule may change this number.
//!
//! **Root.** A crossing at `iω_c` with real part `r > 1` means that `s = iω_c` is a root of
//! `f(s, k) = det(I − k G(s))` at the loop gain `k₀ = 1/r`. Following that root while the gain
//! rises from `k₀` to 1 (a root locus, parameter `ln k`) ends on a closed-loop pole: in the right
//! half plane unless the root crosses back (an upward crossing of larger gain). Each step is an
//! Euler predictor `ds/d ln k = −f_k/f_s` with a Newton corrector on `f(·, k)` (derivatives by
//! central differences; `f` is analytic in `s`); a step is halved when Newton does not converge
//! or lands far from the prediction (a jump to another root). Why not Newton on `f(s, 1)` from
//! `iω_c` directly: for strongly coupled modes the pole lies 20 % or more from the crossing,
//! outside Newton's basin, and Newton then converges on whichever pole is nearest (often a
//! stable one). The continuation is the root locus itself, so the pole it reaches is the one
//! that crossed at `iω_c`.
//!
//! **Selection.** Every downward crossing is followed (the uncancelled ones first, the others
//! only if those do not give the net count); distinct right-half-plane roots are the
//! instabilities. If fewer than the net count are found (a failed track), the remaining
//! uncancelled crossings are reported at their crossing frequency with a NaN growth rate; if
//! more, the fastest-growing ones are kept. An FRF-table rail (no continuation) reports the
//! uncancelled crossings that way.

use crate::complex_s::SPlane;
use crate::coupling::Model;
use crate::instability::{Crossing, Instability};
use crate::mechanism::describe;
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;

/// Newton converged when the step is below this times |s|: along the track, and at the end
/// (the growth rate is ≥ ~1e-5 |s| for the poles of interest, so the final tolerance keeps
/// it to ≤ 1e-6 relative).
const TRACK_TOL: f64 = 1e-9;
const FINAL_TOL: f64 = 1e-11;
const NEWTON_ITER: usize = 12;
const FALLBACK_ITER: usize = 60;
/// The corrector may move the root by at most this fraction of the predicted step.
const JUMP: f64 = 0.3;
/// Two roots closer than this times |s| are the same pole.
const SAME_ROOT: f64 = 1e-7;
const MAX_STEPS: usize = 4000;

/// Crossings left after cancelling opposite crossings: adjacent ones on one branch first,
/// then each remaining upward crossing with the remaining downward crossing nearest in
/// frequency on another branch (two close modes whose loci exchange identity). Returns the
/// uncancelled downward crossings; their number is the net count when it is ≥ 0.
pub fn uncancelled_downward(crossings: &[Crossing]) -> Vec<Crossing> {
    let mut sorted = crossings.to_vec();
    sorted.sort_by(|a, b| {
        a.branch
            .cmp(&b.branch)
            .then(a.frequency.total_cmp(&b.frequency))
    });
    let mut left: Vec<Crossing> = Vec::new();
    let mut stack: Vec<Crossing> = Vec::new();
    for c in &sorted {
        if stack.last().is_some_and(|t| t.branch != c.branch) {
            left.append(&mut stack);
        }
        match stack.last() {
            Some(t) if t.downward != c.downward => {
                stack.pop();
            }
            _ => stack.push(*c),
        }
    }
    left.append(&mut stack);
    let (mut down, up): (Vec<Crossing>, Vec<Crossing>) = left.into_iter().partition(|c| c.downward);
    for u in &up {
        if let Some(k) = (0..down.len()).min_by(|&a, &b| {
            (down[a].frequency - u.frequency)
                .abs()
                .total_cmp(&(down[b].frequency - u.frequency).abs())
        }) {
            down.remove(k);
        }
    }
    down.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    down
}

/// `∂f/∂s` by central differences.
fn d_ds(p: &mut SPlane, s: C64, k: f64) -> C64 {
    let h = 1e-7 * s.norm();
    (p.char_fn(s + h, k) - p.char_fn(s - h, k)) / (2.0 * h)
}

/// Newton on `f(·, k)` from `s` (at most `iterations` steps, converged at `tol`·|s|); the
/// derivative is refreshed every third step (a chord step costs one evaluation, a full one
/// three); `None` if not converged.
fn newton(p: &mut SPlane, s: C64, k: f64, iterations: usize, tol: f64) -> Option<C64> {
    newton_from(p, s, k, iterations, tol, None)
}

/// [`newton`] with the derivative for the first steps given (e.g. the predictor's).
fn newton_from(
    p: &mut SPlane,
    mut s: C64,
    k: f64,
    iterations: usize,
    tol: f64,
    mut given: Option<C64>,
) -> Option<C64> {
    let mut fs = C64::new(0.0, 0.0);
    for it in 0..iterations {
        if let Some(d) = given.take() {
            fs = d;
        } else if it % 3 == 0 {
            fs = d_ds(p, s, k);
        }
        let f = p.char_fn(s, k);
        if !(f.is_finite() && fs.is_finite()) || fs == C64::new(0.0, 0.0) {
            return None;
        }
        let ds = f / fs;
        s -= ds;
        if ds.norm() <= tol * s.norm() {
            return Some(s);
        }
    }
    None
}

/// Follow the root at `s0` (gain `1/margin`) to gain 1; `None` if the track fails.
pub fn track(p: &mut SPlane, s0: C64, margin: f64) -> Option<C64> {
    let l_end = 0.0;
    let mut l = -margin.ln();
    let mut s = newton(p, s0, l.exp(), NEWTON_ITER, TRACK_TOL)?;
    let mut dl = (l_end - l).min(0.05);
    // (f_s, slope) at the current (s, k): kept when a step fails, as s and k are unchanged
    let mut at: Option<(C64, C64)> = None;
    for _ in 0..MAX_STEPS {
        if l >= l_end {
            return newton(p, s, 1.0, NEWTON_ITER, FINAL_TOL).or(Some(s));
        }
        dl = dl.min(l_end - l);
        let (fs, slope) = *at.get_or_insert_with(|| {
            let k = l.exp();
            let fs = d_ds(p, s, k);
            // f(s, k) = 0 on the track, so a one-sided difference in ln k costs one evaluation.
            let dk: f64 = 1e-6;
            let fl = p.char_fn(s, k * dk.exp()) / dk;
            (fs, -fl / fs)
        });
        let pred = s + slope * dl;
        let step = (pred - s).norm();
        match newton_from(p, pred, (l + dl).exp(), NEWTON_ITER, TRACK_TOL, Some(fs)) {
            Some(sn) if (sn - pred).norm() <= JUMP * step + 1e-9 * s.norm() => {
                s = sn;
                l += dl;
                dl *= 1.5;
                at = None;
            }
            _ => {
                dl *= 0.5;
                if dl < 1e-10 {
                    // Stuck where two roots meet (f_s = 0; e.g. a complex pair reaching
                    // the real axis and splitting into two real, divergent roots): Newton
                    // at the full gain from there.
                    return newton(p, s, 1.0, FALLBACK_ITER, FINAL_TOL);
                }
            }
        }
    }
    newton(p, s, 1.0, FALLBACK_ITER, FINAL_TOL)
}

/// The instabilities of `model` from its sweep's `crossings`, `net` of them (see the module).
pub fn instabilities(model: &Model, crossings: &[Crossing], net: i64) -> Vec<Instability> {
    let count = net.max(0) as usize;
    if count == 0 {
        return Vec::new();
    }
    let candidates = uncancelled_downward(crossings);
    let unsolved = |c: &Crossing| describe(model, c, c.frequency, f64::NAN);
    let Some(mut p) = SPlane::new(model) else {
        return candidates.iter().take(count).map(unsolved).collect();
    };
    // (root, crossing) of distinct right-half-plane roots.
    let mut found: Vec<(C64, Crossing)> = Vec::new();
    let mut tried: Vec<usize> = Vec::new();
    let add = |p: &mut SPlane, c: &Crossing, found: &mut Vec<(C64, Crossing)>| {
        let s0 = C64::new(0.0, TAU * c.frequency);
        if let Some(s) = track(p, s0, c.real)
            && s.re > 0.0
            && !found
                .iter()
                .any(|(r, _)| (r - s).norm() <= SAME_ROOT * s.norm())
        {
            found.push((s, *c));
        }
    };
    for c in &candidates {
        add(&mut p, c, &mut found);
        if let Some(i) = crossings.iter().position(|x| x == c) {
            tried.push(i);
        }
    }
    if found.len() != count {
        for (i, c) in crossings.iter().enumerate() {
            if c.downward && !tried.contains(&i) {
                add(&mut p, c, &mut found);
            }
        }
    }
    found.sort_by(|a, b| b.0.re.total_cmp(&a.0.re));
    found.truncate(count);
    let mut out: Vec<Instability> = found
        .iter()
        .map(|(s, c)| describe(model, c, s.im / TAU, s.re))
        .collect();
    for c in candidates.iter() {
        if out.len() >= count {
            break;
        }
        if !found.iter().any(|(_, x)| x == c) {
            out.push(unsolved(c));
        }
    }
    out.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    out
}
