//! The service envelope (issue 17): every point converges; a vehicle that cannot take a
//! curve, or a point outside the envelope, gets a diagnosis, never "singular Jacobian";
//! warm starts reach the same steady state as cold solves.

use curving::*;

const G: f64 = contact::frames::GRAVITY;

fn track(radius: f64, cant: f64, mu: f64, direction: Direction) -> Track {
    let mut t = Track::new(radius, direction, cant).unwrap();
    t.friction = [mu, mu];
    t
}

/// Speeds from the cant-excess limit (1.0 m/s², or 10 km/h) to the cant-deficiency limit
/// (1.5 m/s²), `n` of them, just inside both.
fn speeds(radius: f64, cant: f64, n: usize) -> Vec<f64> {
    let a = (cant / 1.5).asin();
    let lo = (radius * (G * a.sin() - 1.0) / a.cos()).max(0.0).sqrt();
    let hi = (radius * (1.5 + G * a.sin()) / a.cos()).sqrt();
    let (lo, hi) = (lo.max(10.0 / 3.6) * 1.001, hi.min(200.0 / 3.6) * 0.999);
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

/// A wheel that does lift is diagnosed: the x60 on R 300 m without cant at 150 km/h (cant
/// deficiency 5.79 m/s², outside the envelope) unloads its inner wheels. The continuation
/// scales the curvature, so the lift comes at the lateral acceleration `f V²/R`. Hand
/// check: the train as one rigid body tips at `g b0/h̄ = 5.09 m/s²` (`h̄ = 1.445 m`, the
/// mass-weighted height), `f = 0.88`; the suspension's roll lowers it (at cant excess it
/// raises the load transfer by 1.5×: `f ≈ 0.59`). Measured 0.578. (Before issue 25 the
/// x60 "lifted" its inner wheel at R 110 m near balance: an artefact of cars held at their
/// arcs, `x60_cant_excess.rs`.)
#[test]
fn x60_overturning_reports_wheel_lift() {
    let v = builtin::vehicle("x60").unwrap();
    let t = track(300.0, 0.0, 0.35, Direction::Left);
    match solve(&v, &t, 150.0 / 3.6, &SolveOptions::default()).unwrap_err() {
        Error::Continuation {
            detail,
            fraction,
            limit,
            state,
            ..
        } => {
            assert!(limit.contains("wheel lift at axle"), "{limit}");
            assert!(limit.contains("inner wheel unloaded"), "{limit}");
            assert!(!detail.contains("singular"), "{detail}");
            // Below the rigid-body bound, within 15 % of the roll-amplified estimate.
            assert!(fraction > 0.5 && fraction < 0.88, "{fraction}");
            assert_eq!(state.len(), 161);
        }
        other => panic!("{other}"),
    }
}

/// Far outside the envelope (Manchester vehicle, R = 150 m, no cant, 150 km/h: cant
/// deficiency 11.6 m/s²) the failure names the limit and the fraction reached.
#[test]
fn outside_the_envelope_names_the_limit() {
    let v = builtin::vehicle("manchester-v1").unwrap();
    let t = track(150.0, 0.0, 0.35, Direction::Right);
    match solve(&v, &t, 150.0 / 3.6, &SolveOptions::default()).unwrap_err() {
        Error::Continuation {
            detail,
            fraction,
            limit,
            ..
        } => {
            assert!(
                limit.contains("cant deficiency 11.57 m/s² beyond"),
                "{limit}"
            );
            assert!(fraction < 1.0, "{fraction}");
            assert!(!detail.contains("singular"), "{detail}");
        }
        other => panic!("{other}"),
    }
}

/// A warm start from a neighbouring solution (62 → 60 km/h) reaches the cold solve's
/// steady state: normal forces equal within 1e-5 of the mean wheel load (the solver stops
/// at residuals below 1e-7 of it; measured difference 3e-8), in under half the Newton
/// iterations (measured 4 against 28).
#[test]
fn warm_start_matches_cold() {
    let v = builtin::vehicle("manchester-v1").unwrap();
    let t = track(300.0, 0.14, 0.35, Direction::Left);
    let o = SolveOptions::default();
    let cold = solve(&v, &t, 60.0 / 3.6, &o).unwrap();
    let neighbour = solve(&v, &t, 62.0 / 3.6, &o).unwrap();
    let warm = solve_from(&v, &t, 60.0 / 3.6, &o, &neighbour).unwrap();
    let w = v.mass() * G / 8.0;
    assert_eq!(cold.patches.len(), warm.patches.len());
    for (a, b) in cold.patches.iter().zip(&warm.patches) {
        assert!(
            (a.patch.normal_force - b.patch.normal_force).abs() < 1e-5 * w,
            "{} {}",
            a.patch.normal_force,
            b.patch.normal_force
        );
    }
    assert!(
        2 * warm.iterations < cold.iterations,
        "{} {}",
        warm.iterations,
        cold.iterations
    );
    // Another vehicle's solution is refused, naming the argument.
    let bogie = builtin::vehicle("bogie").unwrap();
    let e = solve_from(&bogie, &t, 60.0 / 3.6, &o, &neighbour).unwrap_err();
    assert!(
        matches!(e, Error::Input { ref name, .. } if name == "previous"),
        "{e}"
    );
}

/// A coarse sweep of the service envelope, both built-in vehicles (the full sweep of
/// ≥ 300 points is `benches/curving_sweep.py`): R from 80 m (Manchester vehicle) or 150 m
/// (x60), cant 0 and 0.16 m, μ 0.1 and 0.6, both
/// directions, three speeds per chain from the cant-excess (1.0 m/s²) to the cant-
/// deficiency (1.5 m/s²) limit, each warm-started from the previous one. Every point
/// converges, or fails with the continuation's diagnosis (`Error::Continuation`, never a
/// panic or a bare "singular Jacobian").
///
/// With the strip-wise contact (the default) 95 of 96 converge; the one that does not is
/// diagnosed: the Manchester vehicle on R 80 m at 0.16 m cant, μ 0.6, 10 km/h (cant excess
/// 0.95 m/s²) climbs its leading outer flange near R 98 m: the continuation stalls with
/// Y/Q = 0.80 against Nadal's 0.81 (`diagnose::CLIMBING_RATIO`), as a steady state must
/// when the flange holds no more. With the multi-Hertzian zones 4 of 96 stalled
/// (discontinuities instrumented in docs/curving.md). No failure may be a stall: every
/// one must name wheel lift or flange climbing.
#[test]
fn coarse_service_envelope_sweep() {
    let mut failures = Vec::new();
    let (mut total, mut stalls) = (0, 0);
    let o = SolveOptions::default();
    for (name, radii) in [
        ("manchester-v1", [80.0, 300.0, 1200.0, 5000.0]),
        ("x60", [150.0, 300.0, 1200.0, 5000.0]),
    ] {
        let v = builtin::vehicle(name).unwrap();
        let mut k = 0;
        for r in radii {
            for cant in [0.0, 0.16] {
                for mu in [0.1, 0.6] {
                    k += 1;
                    let dir = if k % 2 == 0 {
                        Direction::Left
                    } else {
                        Direction::Right
                    };
                    let t = track(r, cant, mu, dir);
                    let mut prev: Option<Solution> = None;
                    for s in speeds(r, cant, 3) {
                        total += 1;
                        let res = match &prev {
                            Some(p) => solve_from(&v, &t, s, &o, p),
                            None => solve(&v, &t, s, &o),
                        };
                        match res {
                            Ok(sol) => prev = Some(sol),
                            Err(e) => {
                                let Error::Continuation { limit, .. } = &e else {
                                    panic!("{e}");
                                };
                                if !(limit.contains("flange climbing")
                                    || limit.contains("wheel lift"))
                                {
                                    stalls += 1;
                                }
                                failures.push(format!(
                                    "{name} R {r} h {cant} mu {mu} {:.1} km/h: {e}",
                                    s * 3.6
                                ));
                                prev = None;
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(total, 96);
    eprintln!(
        "{} of {total} fail:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(
        stalls == 0 && failures.len() <= 1,
        "{} of {total} fail, {stalls} stall:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
