//! The mechanism of an instability, decided by two tests on the model (issue 25):
//!
//! 1. **Constant friction.** The closed-loop pole is followed while the falling part of each
//!    contact's creep Jacobian is scaled away, `J_ε = J_const + ε (J − J_const)` from ε = 1
//!    to 0 (`J_const` with μ held at the state's value, [`Model::with_constant_friction`]).
//!    A pole still in the right half plane at ε = 0 is [`Mechanism::ModeCoupling`]: it lives
//!    on the constant-friction law, whose creep block is dissipative, so on its
//!    non-symmetric (circulatory) part.
//! 2. **The dominant mode alone.** Otherwise the pole is followed while every wheel mode but
//!    the dominant one's group (its degenerate cos/sin group or its rotating pair) is faded
//!    out, `Y_ε = Y_group + ε (Y − Y_group)`, rail and contacts unchanged: still unstable at
//!    ε = 0 is [`Mechanism::FallingFriction`], else [`Mechanism::FallingFrictionShared`].
//!
//! Both families are affine in the open loop, `G_ε = G₀ + ε (G₁ − G₀)`, so one continuation
//! serves: `f(s, ε) = det(I − G_ε(s))`, Euler predictor `ds/dε = −f_ε/f_s` and Newton
//! corrector, as the root locus of `crate::closed_loop`. Where the pole is not known (an
//! FRF-table rail, a failed solve) or a continuation fails, the reduced model (ε = 0) is
//! swept instead over an octave either side of the instability: it survives if that sweep
//! finds an instability.

use crate::complex_s::{SPlane, Shared, det_in_place};
use crate::coupling::Model;
use crate::instability::Mechanism;
use crate::nyquist::{NyquistOptions, Scratch, nyquist};
use num_complex::Complex64 as C64;
use std::cell::Cell;
use std::f64::consts::TAU;

thread_local! {
    /// Set while a fallback sweep runs: that sweep's own instabilities are only counted, so
    /// they are not classified (which would sweep again, without end, on an FRF-table rail).
    static IN_FALLBACK: Cell<bool> = const { Cell::new(false) };
}

/// Resets [`IN_FALLBACK`] when the fallback sweep ends.
struct Fallback;

impl Fallback {
    fn enter() -> Self {
        IN_FALLBACK.with(|f| f.set(true));
        Fallback
    }
}

impl Drop for Fallback {
    fn drop(&mut self) {
        IN_FALLBACK.with(|f| f.set(false));
    }
}

const ZERO: C64 = C64::new(0.0, 0.0);
/// Newton tolerances relative to |s| (as `crate::closed_loop`).
const TRACK_TOL: f64 = 1e-9;
const FINAL_TOL: f64 = 1e-11;
const NEWTON_ITER: usize = 12;
const FALLBACK_ITER: usize = 60;
/// The corrector may move the root by at most this fraction of the predicted step.
const JUMP: f64 = 0.3;
const MAX_STEPS: usize = 4000;
/// Relative frequency difference below which two modes are one degenerate group.
const DEGENERATE: f64 = 1e-6;

/// `f(s, ε) = det(I − G₀(s) − ε (G₁(s) − G₀(s)))` of a full model (1) and a reduced one (0).
/// Each [`SPlane`] keeps its last `s`, so `f` at one `s` for two ε (the predictor's `f_ε`)
/// evaluates the models once; `shared` is what the reduced model has in common with the full
/// one, evaluated once per `s`.
struct Homotopy<'a> {
    full: SPlane<'a>,
    reduced: SPlane<'a>,
    shared: Option<Shared>,
    g: Vec<C64>,
    m: usize,
}

impl Homotopy<'_> {
    fn f(&mut self, s: C64, e: f64) -> C64 {
        self.full.open_loop(s);
        let g0 = match self.shared {
            Some(shared) => self.reduced.open_loop_sharing(s, &self.full, shared),
            None => self.reduced.open_loop(s),
        };
        let g1 = self.full.open_loop(s); // held: no evaluation
        let m = self.m;
        for (idx, ((g, &full), &r)) in self.g.iter_mut().zip(g1).zip(g0).enumerate() {
            *g = -(r + e * (full - r));
            if idx / m == idx % m {
                *g += 1.0;
            }
        }
        det_in_place(&mut self.g, m)
    }

    fn d_ds(&mut self, s: C64, e: f64) -> C64 {
        let h = 1e-7 * s.norm();
        (self.f(s + h, e) - self.f(s - h, e)) / (2.0 * h)
    }

    fn newton(&mut self, mut s: C64, e: f64, iterations: usize, tol: f64) -> Option<C64> {
        let mut fs = ZERO;
        for it in 0..iterations {
            if it % 3 == 0 {
                fs = self.d_ds(s, e);
            }
            let f = self.f(s, e);
            if !(f.is_finite() && fs.is_finite()) || fs == ZERO {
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

    /// Follow the root at `s0` (ε = 1) to ε = 0; `None` if the track fails.
    fn follow(&mut self, s0: C64) -> Option<C64> {
        let mut e = 1.0;
        let mut s = self.newton(s0, e, NEWTON_ITER, TRACK_TOL)?;
        let mut de: f64 = 0.05;
        // ds/dε at the current (s, ε): kept when a step fails, as s and ε are unchanged
        let mut slope: Option<C64> = None;
        for _ in 0..MAX_STEPS {
            if e <= 0.0 {
                return self.newton(s, 0.0, NEWTON_ITER, FINAL_TOL).or(Some(s));
            }
            de = de.min(e);
            let ds_de = *slope.get_or_insert_with(|| {
                let fs = self.d_ds(s, e);
                let h = 1e-6;
                let fe = (self.f(s, e) - self.f(s, e - h)) / h;
                fe / fs
            });
            let pred = s + ds_de * de;
            let step = (pred - s).norm();
            let target = (e - de).max(0.0);
            match self.newton(pred, target, NEWTON_ITER, TRACK_TOL) {
                Some(sn) if (sn - pred).norm() <= JUMP * step + 1e-9 * s.norm() => {
                    s = sn;
                    e = target;
                    de *= 1.5;
                    slope = None;
                }
                _ => {
                    de *= 0.5;
                    if de < 1e-10 {
                        return self.newton(s, 0.0, FALLBACK_ITER, FINAL_TOL);
                    }
                }
            }
        }
        self.newton(s, 0.0, FALLBACK_ITER, FINAL_TOL)
    }
}

/// Does the pole `pole` of `full` (or, without it, the instability near `frequency`)
/// survive in `reduced` (which has `shared` in common with `full`)?
fn survives(
    full: &Model,
    reduced: &Model,
    shared: Shared,
    pole: Option<C64>,
    frequency: f64,
) -> bool {
    if let Some(s0) = pole
        && let (Some(a), Some(b)) = (SPlane::new(full), SPlane::new(reduced))
    {
        let m = full.dim();
        let mut h = Homotopy {
            full: a,
            reduced: b,
            shared: Some(shared),
            g: vec![ZERO; m * m],
            m,
        };
        if let Some(s) = h.follow(s0) {
            return s.re > 0.0;
        }
    }
    let o = NyquistOptions {
        f_min: 0.5 * frequency,
        f_max: 2.0 * frequency,
        ..Default::default()
    };
    let _guard = Fallback::enter();
    nyquist(reduced, &o, &mut Scratch::new(reduced.dim())).is_ok_and(|r| r.net_count > 0)
}

/// The dominant mode `r`'s group: its degenerate cos/sin group (equal frequencies) and the
/// partner of its pair.
pub fn mode_group(model: &Model, r: usize) -> Vec<usize> {
    let w = &model.wheel;
    let fr = w.frequency()[r];
    let mut g: Vec<usize> = (0..w.n_modes())
        .filter(|&k| (w.frequency()[k] - fr).abs() <= DEGENERATE * fr)
        .collect();
    for p in w.pairs().iter().filter(|p| p.cos == r || p.sin == r) {
        for k in [p.cos, p.sin] {
            if !g.contains(&k) {
                g.push(k);
            }
        }
    }
    g.sort_unstable();
    g
}

/// The mechanism of the instability at closed-loop pole `s = growth_rate + 2πi frequency`
/// (growth rate NaN: not solved) whose dominant wheel mode is `r` (module doc).
pub fn classify(model: &Model, r: usize, frequency: f64, growth_rate: f64) -> Mechanism {
    if IN_FALLBACK.with(|f| f.get()) {
        // an instability of a fallback sweep: counted, never reported
        return Mechanism::FallingFriction;
    }
    let pole = growth_rate
        .is_finite()
        .then(|| C64::new(growth_rate, TAU * frequency));
    // the constant-friction variant: the same wheel and rail
    let frozen = model.with_constant_friction();
    if survives(model, &frozen, Shared::Mobility, pole, frequency) {
        return Mechanism::ModeCoupling;
    }
    let group = mode_group(model, r);
    if group.len() == model.wheel.n_modes() {
        return Mechanism::FallingFriction;
    }
    let Ok(wheel) = model.wheel.restricted(&group) else {
        return Mechanism::FallingFrictionShared;
    };
    let alone = Model {
        wheel,
        ..model.clone()
    };
    // the same contacts
    if survives(model, &alone, Shared::Laws, pole, frequency) {
        Mechanism::FallingFriction
    } else {
        Mechanism::FallingFrictionShared
    }
}
