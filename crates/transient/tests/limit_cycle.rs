//! The limit cycle of the single-mode falling-friction system and an energy balance over one
//! cycle (Krylov–Bogoliubov: with `q = A cos ωt`, the work of the creep force on the mode per
//! cycle equals the energy its modal damping dissipates, `2ζω_r·πωA²`). The force curve is
//! the contact crate's creep model, evaluated here by quadrature, independent of the
//! integrator. The first-harmonic assumption errs by the harmonic content of the cycle:
//! measured 1.6–1.7e-4 here (docs/transient.md); tolerance 5e-4 (≤ 3×).

mod common;
use common::*;
use contact::mechanics::CreepModel;
use stability::coupling::Directions;
use stability::rail::Rail;
use std::f64::consts::{PI, TAU};

const F: f64 = 1500.0;
const ZETA: f64 = 1e-3;
const PSI: f64 = 0.08;
const ETA0: f64 = 0.01;

fn lateral() -> Directions {
    Directions {
        longitudinal: false,
        lateral: true,
        normal: false,
        spin: false,
    }
}

fn case(model: CreepModel) -> Case {
    let w = wheel(&[F], &[ZETA], &[[0.0, PSI, 0.0, 0.0]]);
    Case::new(
        w,
        Rail::Rigid,
        model,
        [0.0, ETA0, 0.0],
        falling(),
        lateral(),
    )
}

/// Modal amplitude `A` solving `W(A) = D(A)` at the cycle frequency `w` (bisection on the
/// net energy gain, which is positive at small A on the falling branch).
fn energy_balance(model: &CreepModel, w: f64) -> f64 {
    let p = patch();
    let fr = falling();
    let f0 = model.force_law(&p, [0.0, ETA0, 0.0], &fr, V)[1];
    let net = |a: f64| {
        let n = 4000;
        let mut work = 0.0;
        for k in 0..n {
            let th = (k as f64 + 0.5) * TAU / n as f64;
            let qdot = -a * w * th.sin();
            let df = model.force_law(&p, [0.0, ETA0 + PSI * qdot / V, 0.0], &fr, V)[1] - f0;
            work += PSI * df * qdot / w * (TAU / n as f64);
        }
        work - 2.0 * ZETA * (TAU * F) * PI * w * a * a
    };
    let (mut lo, mut hi) = (1e-9, 1e-2);
    assert!(net(lo) > 0.0 && net(hi) < 0.0);
    for _ in 0..100 {
        let mid = (lo * hi).sqrt();
        if net(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

fn run(c: &Case, max_step: Option<f64>, tol: f64) -> (f64, f64, bool, usize) {
    let mut o = options(1.0, 40_000.0);
    o.initial_velocity = 1e-4;
    o.tolerance = tol;
    o.max_step = max_step;
    let out = transient::simulate(&c.system(), &o).unwrap();
    let s = out.summary();
    let m = out.modes()[s.winner];
    // modal amplitude from the contact velocity amplitude: u = A ω ψ
    let w = TAU * m.final_frequency;
    (
        m.final_amplitude / (w * PSI),
        w,
        s.limit_cycle_reached,
        out.steps,
    )
}

#[test]
fn limit_cycle_matches_energy_balance_and_converges_in_step() {
    for (name, model) in models() {
        if matches!(model, CreepModel::Linear) {
            continue;
        }
        let c = case(model.clone());
        assert!(c.poles().iter().any(|p| p.growth_rate > 0.0));
        let (a1, w, reached, n1) = run(&c, None, 1e-3);
        let (a2, _, _, n2) = run(&c, Some(0.5 / 40_000.0), 0.25e-3);
        let ab = energy_balance(&model, w);
        let e = a1 / ab - 1.0;
        let dh = a2 / a1 - 1.0;
        println!(
            "{name}: A = {a1:.5e} (steps {n1}), half step {a2:.5e} (steps {n2}, {dh:+.2e}), energy balance {ab:.5e} ({e:+.2e}), f = {:.2} Hz",
            w / TAU
        );
        assert!(reached, "{name}: no limit cycle");
        // measured: energy balance ≤ 1.72e-4, half step ≤ 2.5e-5 (she, fastsim, polach);
        // tolerances 5e-4 and 7.5e-5 (≤ 3×)
        assert!(e.abs() < 5e-4, "{name}: energy balance off by {e:.3e}");
        assert!(
            dh.abs() < 7.5e-5,
            "{name}: halving the step changed A by {dh:.3e}"
        );
    }
}
