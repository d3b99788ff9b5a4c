//! Damped Newton–Raphson with a backtracking line search, and continuation in the curve.

use crate::model::{Model, Scratch};
use crate::pose::Curve;
use crate::secant::Secant;
use contact::{Error, Result};
use faer::Mat;
use faer::linalg::solvers::Solve;

/// Newton settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Convergence when every equation is below `tolerance` × its scale (the mean wheel
    /// load for forces, wheel load × 1 m for moments).
    pub tolerance: f64,
    pub max_iterations: usize,
    /// Largest wheelset translation (m) and rotation (rad) of one Newton step.
    pub max_step: f64,
    /// Smallest continuation step in the curve parameter.
    pub min_continuation_step: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            tolerance: 1e-7,
            max_iterations: 60,
            max_step: 2e-3,
            min_continuation_step: 1.0 / 64.0,
        }
    }
}

/// Counters of a solve.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stats {
    pub iterations: usize,
    pub continuation_steps: usize,
    /// Largest scaled equation residual at the end.
    pub residual: f64,
}

fn scaled_norm(model: &Model, r: &[f64]) -> (f64, usize, f64) {
    let mut worst = 0.0;
    let mut at = 0;
    let mut merit = 0.0;
    for (i, &x) in r.iter().enumerate() {
        let v = x / model.scale(i);
        merit += v * v;
        if v.is_nan() || v.abs() > worst {
            worst = v.abs();
            at = i;
        }
    }
    (worst, at, merit)
}

fn fail(model: &Model, iterations: usize, r: &[f64], why: &str) -> Error {
    let (worst, at, _) = scaled_norm(model, r);
    Error::Convergence {
        what: "quasi-static curving".into(),
        iterations,
        residual: worst,
        detail: format!(
            "{why}; worst equation: {} ({:.3e} N or N m)",
            model.equation_name(at),
            r[at]
        ),
    }
}

/// Newton on one curve; `q` is the start and, on success, the solution.
///
/// The contact blocks of the Jacobian (nearly all of its cost) are refreshed by finite
/// differences only when the last step fell short of its linear prediction (backtracked,
/// Levenberg–Marquardt, or the scaled residual norm fell by less than half the step
/// fraction); otherwise they are Broyden-updated ([`crate::secant`]) and the inertial and
/// suspension part is recomputed. Blocks carry over from the previous converged call (a
/// guess like any stale block). A stale Jacobian that gives no acceptable step is
/// refreshed and the step retried, so every failure is that of a fresh Jacobian, as with
/// plain Newton.
pub fn newton(
    model: &Model,
    curve: &Curve,
    q: &mut [f64],
    opt: &NewtonOptions,
    s: &mut Scratch,
    stats: &mut Stats,
) -> Result<()> {
    let r = quasi_newton(model, curve, q, opt, s, stats);
    if r.is_err() {
        // Blocks from where Newton failed mislead the next attempt (measured: a sweep
        // of 72 cold solves took ~60 % longer keeping them).
        s.blocks.clear();
    }
    r
}

fn quasi_newton(
    model: &Model,
    curve: &Curve,
    q: &mut [f64],
    opt: &NewtonOptions,
    s: &mut Scratch,
    stats: &mut Stats,
) -> Result<()> {
    let n = model.size();
    let mut r = vec![0.0; n];
    let mut jac = Mat::<f64>::zeros(n, n);
    let mut dx = Mat::<f64>::zeros(n, 1);
    let mut trial = vec![0.0; n];
    let mut saved = vec![0.0; n];
    let mut rt = vec![0.0; n];
    let mut secant = Secant::default();
    model.fill_states(q, curve, s);
    model.residual(curve, s, &mut r)?;
    let mut refresh = s.blocks.len() != s.contact_terms.len();
    let mut fresh = false;
    let mut stalls = 0;
    for _ in 0..opt.max_iterations {
        let (worst, _, merit) = scaled_norm(model, &r);
        stats.residual = worst;
        if !worst.is_finite() {
            return Err(fail(model, stats.iterations, &r, "non-finite residual"));
        }
        if worst < opt.tolerance {
            return Ok(());
        }
        stats.iterations += 1;
        if refresh {
            model.contact_blocks(curve, s)?;
            fresh = true;
        }
        model.suspension_jacobian(curve, s, &mut jac)?;
        model.add_contact_blocks(&s.blocks, &mut jac);
        secant.save(model, s);
        let lu = jac.partial_piv_lu();
        for i in 0..n {
            dx[(i, 0)] = -r[i];
        }
        lu.solve_in_place(dx.as_mut());
        let mut cap: f64 = 1.0;
        let mut finite = true;
        for i in 0..n {
            let v = dx[(i, 0)];
            if !v.is_finite() {
                finite = false;
                break;
            }
            // Only wheelset steps are capped: the contact is the strongly non-linear part,
            // the suspension is linear and its first Newton step is exact.
            let (b, d) = model.unknowns[i];
            let limit = match d {
                _ if model.vehicle.bodies[b].wheelset.is_none() => f64::INFINITY,
                crate::vehicle::Dof::Spin => 1e-2,
                _ => opt.max_step,
            };
            if v.abs() > limit {
                cap = cap.min(limit / v.abs());
            }
        }
        let mut alpha = cap;
        let mut accepted = false;
        let mut m_new = f64::NAN;
        if finite {
            for _ in 0..30 {
                for i in 0..n {
                    trial[i] = q[i] + alpha * dx[(i, 0)];
                }
                model.fill_states(&trial, curve, s);
                model.residual(curve, s, &mut rt)?;
                let (_, _, m) = scaled_norm(model, &rt);
                if m.is_finite() && m <= (1.0 - 1e-4 * alpha) * merit {
                    accepted = true;
                    m_new = m;
                    break;
                }
                alpha *= 0.5;
            }
        }
        if !accepted && !fresh {
            // A stale Jacobian misled: retry from `q` with a fresh one.
            model.fill_states(q, curve, s);
            secant.restore(s);
            refresh = true;
            continue;
        }
        if !finite {
            return Err(fail(
                model,
                stats.iterations,
                &r,
                "singular Jacobian (a body without stiffness or a wheel off the rail)",
            ));
        }
        let mut lm = false;
        // Newton stalls where its direction is near-singular and only a sliver of it is
        // accepted (a contact at its onset), for up to all remaining iterations (measured:
        // 50 on the Manchester vehicle's Case 1): after two such fresh steps in a row,
        // Levenberg-Marquardt, if it does better.
        stalls = if fresh && accepted && m_new > 0.999 * merit {
            stalls + 1
        } else {
            0
        };
        if !accepted {
            accepted =
                levenberg_marquardt(model, curve, q, &r, &jac, merit, &mut trial, &mut rt, s)?;
            lm = true;
        } else if stalls >= 2 {
            stalls = 0;
            saved.copy_from_slice(&trial);
            // An evaluation error there only means no better point.
            let better =
                levenberg_marquardt(model, curve, q, &r, &jac, m_new, &mut trial, &mut rt, s);
            if matches!(better, Ok(true)) {
                lm = true;
                m_new = scaled_norm(model, &rt).2;
            } else {
                // Back to the line search's point, in `s` too.
                trial.copy_from_slice(&saved);
                model.fill_states(&trial, curve, s);
                model.residual(curve, s, &mut rt)?;
            }
        }
        if !accepted {
            model.fill_states(q, curve, s);
            return Err(fail(
                model,
                stats.iterations,
                &r,
                "line search and Levenberg-Marquardt failed",
            ));
        }
        // `s` holds the accepted point: its residual was the last one evaluated.
        secant.update(model, s);
        refresh = lm || alpha < cap || (m_new / merit).sqrt() > 1.0 - 0.5 * alpha;
        fresh = false;
        q.copy_from_slice(&trial);
        std::mem::swap(&mut r, &mut rt);
    }
    Err(fail(model, stats.iterations, &r, "iteration limit reached"))
}

/// Fallback when the Newton direction gives no descent (near-singular Jacobian: fully
/// sliding patches, contacts at their onset): Levenberg–Marquardt steps on the scaled
/// equations, `(JᵀJ + μ diag JᵀJ) Δ = -Jᵀr`, with `μ` raised from 1e-6 until the merit
/// decreases. On success `trial`/`rt` hold the new point and its residual.
#[allow(clippy::too_many_arguments)]
fn levenberg_marquardt(
    model: &Model,
    curve: &Curve,
    q: &[f64],
    r: &[f64],
    jac: &Mat<f64>,
    merit: f64,
    trial: &mut [f64],
    rt: &mut [f64],
    s: &mut Scratch,
) -> Result<bool> {
    let n = model.size();
    let scale: Vec<f64> = (0..n).map(|i| 1.0 / model.scale(i)).collect();
    let js = Mat::<f64>::from_fn(n, n, |i, j| scale[i] * jac[(i, j)]);
    let jtj = js.transpose() * &js;
    let rs = Mat::<f64>::from_fn(n, 1, |i, _| scale[i] * r[i]);
    let g = js.transpose() * &rs;
    let mut mu = 1e-6;
    while mu < 1e8 {
        let a = Mat::<f64>::from_fn(n, n, |i, j| {
            if i == j {
                jtj[(i, i)] * (1.0 + mu) + 1e-300
            } else {
                jtj[(i, j)]
            }
        });
        let mut dx = Mat::<f64>::from_fn(n, 1, |i, _| -g[(i, 0)]);
        a.partial_piv_lu().solve_in_place(dx.as_mut());
        if (0..n).all(|i| dx[(i, 0)].is_finite()) {
            for i in 0..n {
                trial[i] = q[i] + dx[(i, 0)];
            }
            model.fill_states(trial, curve, s);
            model.residual(curve, s, rt)?;
            let (_, _, m) = scaled_norm(model, rt);
            if m.is_finite() && m < merit {
                return Ok(true);
            }
        }
        mu *= 10.0;
    }
    Ok(false)
}

/// `e` (a Newton failure) as an [`Error::Continuation`] at `fraction` of the path, with
/// the last converged state `q` and the `limit` that stopped it; other errors unchanged.
pub fn stopped(model: &Model, e: Error, fraction: f64, q: &[f64], limit: String) -> Error {
    let state = (0..model.size())
        .map(|i| (crate::diagnose::unknown_name(model, i), q[i]))
        .collect();
    match e {
        Error::Convergence {
            what,
            iterations,
            residual,
            detail,
        } => Error::Continuation {
            what,
            iterations,
            residual,
            detail: if limit.is_empty() {
                detail
            } else {
                format!("{limit}; {detail}")
            },
            fraction,
            limit,
            state,
        },
        other => other,
    }
}

trait WithLimit {
    fn with_limit(self, limit: String) -> Self;
}

impl WithLimit for Error {
    fn with_limit(mut self, l: String) -> Self {
        if let Error::Continuation { limit, .. } = &mut self {
            *limit = l;
        }
        self
    }
}

/// The curve `c` in words: radius, cant and speed.
pub fn describe(model: &Model, c: &Curve) -> String {
    let radius = if c.curvature == 0.0 {
        "tangent track".to_string()
    } else {
        format!("R = {:.0} m", 1.0 / c.curvature.abs())
    };
    format!(
        "{radius}, cant {:.3} m, {:.1} km/h",
        model.track.rail_distance * c.cant_angle.abs().sin(),
        c.speed * 3.6
    )
}

/// Continuation along the straight path from `from` (`q` already in equilibrium there)
/// to `target` in curvature, cant angle and speed: from tangent track (`from` with zero
/// curvature and cant: the cant deficiency grows with the curve), or from a neighbouring
/// solution (warm start). Steps are halved on failure and doubled after success. After
/// every step the state is checked for wheel lift and flange climbing
/// ([`crate::diagnose::negotiation`]): the continuation stops there rather than following
/// a wheelset up its flange. Failures are [`Error::Continuation`] with the fraction of
/// the path reached, the last converged state and the limit (`envelope`: the service
/// limits the target exceeds, "" inside).
#[allow(clippy::too_many_arguments)]
pub fn continuation(
    model: &Model,
    from: &Curve,
    target: &Curve,
    q: &mut [f64],
    opt: &NewtonOptions,
    s: &mut Scratch,
    stats: &mut Stats,
    envelope: &str,
) -> Result<()> {
    let at = |t: f64| Curve {
        curvature: from.curvature + t * (target.curvature - from.curvature),
        cant_angle: from.cant_angle + t * (target.cant_angle - from.cant_angle),
        speed: from.speed + t * (target.speed - from.speed),
    };
    if let Err(e) = newton(model, from, q, opt, s, stats) {
        return Err(stopped(model, e, 0.0, q, envelope.to_string()));
    }
    stats.continuation_steps = 1;
    if from == target {
        return Ok(());
    }
    let mut done = 0.0;
    let mut dt: f64 = 1.0;
    let mut trial = q.to_vec();
    let mut jumps = 0;
    while done < 1.0 {
        let t = (done + dt).min(1.0);
        trial.copy_from_slice(q);
        match newton(model, &at(t), &mut trial, opt, s, stats) {
            Ok(()) => {
                if let Some(why) = crate::diagnose::negotiation(model, &at(t), &trial, s) {
                    // Bisect towards the onset before reporting it.
                    dt *= 0.5;
                    if dt >= opt.min_continuation_step {
                        continue;
                    }
                    let e = Error::Convergence {
                        what: "quasi-static curving".into(),
                        iterations: stats.iterations,
                        residual: stats.residual,
                        detail: format!(
                            "the vehicle cannot negotiate the curve: {why} at {} (last \
                             state without it: {})",
                            describe(model, &at(t)),
                            describe(model, &at(done))
                        ),
                    };
                    let limit = if envelope.is_empty() {
                        why
                    } else {
                        format!("{envelope}; {why}")
                    };
                    return Err(stopped(model, e, done, q, String::new()).with_limit(limit));
                }
                q.copy_from_slice(&trial);
                done = t;
                stats.continuation_steps += 1;
                dt = (2.0 * dt).min(1.0);
            }
            Err(e) => {
                dt *= 0.5;
                if dt < opt.min_continuation_step && jumps < crate::branch::MAX_JUMPS {
                    // The tread branch may end in a fold (saturated treads): look for the
                    // flange branch at the failed curve (`branch`).
                    jumps += 1;
                    let t = (done + 2.0 * dt).min(1.0);
                    let (ratio, _) = crate::diagnose::nadal_ratio(model, &at(done), q, s);
                    // At (or past) Nadal's limit the stall is flange climbing, not a fold.
                    let seeds = if ratio > crate::diagnose::CLIMBING_RATIO {
                        Vec::new()
                    } else {
                        crate::branch::flange_seeds(model, q)
                    };
                    let found = seeds.into_iter().find_map(|mut seed| {
                        let ok = newton(model, &at(t), &mut seed, opt, s, stats).is_ok()
                            && crate::diagnose::negotiation(model, &at(t), &seed, s).is_none();
                        ok.then_some(seed)
                    });
                    if let Some(seed) = found {
                        q.copy_from_slice(&seed);
                        done = t;
                        stats.continuation_steps += 1;
                        dt = 2.0 * opt.min_continuation_step;
                        continue;
                    }
                }
                if dt < opt.min_continuation_step {
                    let nadal = crate::diagnose::nadal(model, &at(done), q, s);
                    let limit = [envelope, nadal.as_str()]
                        .iter()
                        .filter(|x| !x.is_empty() && !x.starts_with("highest"))
                        .copied()
                        .collect::<Vec<_>>()
                        .join("; ");
                    let e = match e {
                        Error::Convergence {
                            what,
                            iterations,
                            residual,
                            detail,
                        } => Error::Convergence {
                            what,
                            iterations,
                            residual,
                            detail: format!(
                                "{detail}; last converged at {} ({nadal})",
                                describe(model, &at(done))
                            ),
                        },
                        other => other,
                    };
                    return Err(stopped(model, e, done, q, limit));
                }
            }
        }
    }
    Ok(())
}
