//! The time domain with the non-steady contact (its traction carried from step to step,
//! `contact::mechanics::nonsteady::march`; the march itself is checked against `H(iω)` in
//! `crates/contact/tests/mechanics_nonsteady.rs`) against the closed-loop pole of the same
//! contact's `H(s)` in the squeal model, where the contact's dynamics matter (`f·2a/V > 2`).
//!
//! The two are independent: the time march replaces `φ(sΔt)` and `1 − e^{−sΔt/2}` by
//! second-order differences and integrates the modes exactly with the force linear over the
//! step; the pole is a root of `det(I − G(s))` with the exact `H(s)` on the same cells
//! (`stability::nyquist`).

mod common;
use common::*;
use contact::mechanics::{FrictionLaw, LinearContact, Memory, NonsteadyOptions};
use stability::contact_dynamics::ContactDynamics;
use stability::coupling::{Contact, Directions, Model};
use stability::nyquist::{NyquistOptions, Scratch, nyquist};
use stability::rail::Rail;
use std::sync::Arc;
use transient::{NonlinearContact, System};

fn contact(friction: FrictionLaw, memory: Option<Memory>) -> NonlinearContact {
    contact_at(V, friction, memory)
}

fn contact_at(v: f64, friction: FrictionLaw, memory: Option<Memory>) -> NonlinearContact {
    NonlinearContact::new(
        fastsim(),
        patch(),
        v,
        [0.0, 0.01, 0.0],
        friction,
        0.0,
        Directions::ALL,
    )
    .unwrap()
    .with_nonsteady(
        memory,
        NonsteadyOptions {
            ny: 6,
            ..Default::default()
        },
    )
    .unwrap()
}

/// The leading pole of the squeal model with `c`'s non-steady contact on the cells of step
/// `h`.
fn pole(
    c: &NonlinearContact,
    w: &stability::wheel::WheelModes,
    rail: &Rail,
    h: f64,
    dynamic: bool,
) -> Option<(f64, f64)> {
    let v = c.speed();
    let m = c.nonsteady_on(v * h).unwrap().unwrap();
    let linear = LinearContact::new(
        N0,
        v,
        c.linear().normal_stiffness,
        m.steady_jacobian(),
        m.force().map(|x| x / N0),
    )
    .unwrap();
    let model = Model::new(
        w.clone(),
        rail.clone(),
        vec![Contact {
            linear,
            angle: 0.0,
            dynamics: dynamic.then(|| Arc::new(ContactDynamics::new(m, 10_000.0))),
        }],
    )
    .unwrap();
    let o = NyquistOptions {
        f_min: 50.0,
        f_max: 10_000.0,
        ..Default::default()
    };
    let r = nyquist(&model, &o, &mut Scratch::new(model.dim())).unwrap();
    r.instabilities
        .iter()
        .max_by(|a, b| a.growth_rate.total_cmp(&b.growth_rate))
        .map(|i| (i.growth_rate, i.frequency))
}

/// One wheel mode (1500 Hz, lateral and normal at the contact) on the three-mode modal rail,
/// eq. (1) with CONTACT's friction memory, lateral creepage 1 %, at 2 m/s: the rail's lateral
/// mode goes unstable at 358 Hz with `f·2a/V = 2.15`, where the quasi-static slope would put
/// the pole elsewhere (printed). Growth rate and frequency at small amplitude against the
/// non-steady pole: measured −8.4e-3 and +1.5e-3; tolerances 2.5e-2 and 5e-3 (3×).
#[test]
fn growth_equals_the_nonsteady_pole() {
    let v = 2.0;
    let c = contact_at(v, falling(), Some(Memory::REFERENCE));
    let w = wheel(&[1500.0], &[1e-3], &[[0.0, 0.08, 0.03, 0.0]]);
    let rail = modal_rail();
    let sys = System::new(&w, &rail, vec![c.clone()]).unwrap();
    let mut o = options(0.03, 40_000.0);
    o.initial_velocity = 1e-7;
    let out = transient::simulate(&sys, &o).unwrap();
    let h = out.max_step;
    let s = out.summary();
    let (g, fp) = pole(&c, &w, &rail, h, true).expect("an instability");
    let steady = pole(&c, &w, &rail, h, false);
    let eg = (s.growth_rate - g) / g.abs();
    let ef = (s.onset_frequency - fp) / fp;
    println!(
        "f·2a/V = {:.2}, step {h:.3e} s: growth {:.3} vs pole {g:.3} ({eg:+.2e}), frequency {:.2} vs {fp:.2} \
         ({ef:+.2e}); the quasi-static slope's pole: {steady:?}",
        fp * 2.0 * patch().a / v,
        s.growth_rate,
        s.onset_frequency
    );
    assert!(fp * 2.0 * patch().a / v > 2.0);
    assert!(eg.abs() <= 2.5e-2 && ef.abs() <= 5e-3, "{eg} {ef}");
}

/// At rest the marched contact holds the steady force of its cells: the run keeps the
/// contact force at its steady value to round-off, on fixed steps that resolve the patch.
#[test]
fn marched_contact_at_rest_stays_at_rest() {
    for (law, mem) in [
        (FrictionLaw::Constant { mu: 0.3 }, None),
        (falling(), Some(Memory::REFERENCE)),
    ] {
        let c = contact(law, mem);
        let w = wheel(&[4000.0], &[1e-3], &[[0.0, 0.08, 0.03, 0.0]]);
        let sys = System::new(&w, &Rail::Rigid, vec![c.clone()]).unwrap();
        let mut o = options(2e-3, 40_000.0);
        o.initial_modal_velocity = Some(vec![0.0; 1]);
        let out = transient::simulate(&sys, &o).unwrap();
        // the largest output-aligned step (25 µs / 2^k) within the options' cell transit time
        assert_eq!(out.rejected, 0);
        let (_, dt) = c.nonsteady().unwrap().model.cell();
        assert!(
            out.max_step <= dt && out.max_step > dt / 2.0,
            "{} vs {dt}",
            out.max_step
        );
        assert_eq!(out.max_step, out.min_step);
        let n = out.time.len();
        let f0: Vec<f64> = out.force[..4].to_vec();
        let worst = (0..n)
            .flat_map(|k| (0..4).map(move |i| (k, i)))
            .map(|(k, i)| (out.force[4 * k + i] - f0[i]).abs())
            .fold(0.0, f64::max);
        println!("{law:?}: largest force change at rest: {worst:.3e} N");
        // round-off: measured 0 (both laws); 10 ulp of the 1.8e4 N steady force allowed
        let fmax = f0.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        assert!(worst <= 10.0 * f64::EPSILON * fmax, "{worst}");
    }
}

/// The same case at full amplitude: started at 2 mm/s, the march holds through 40 ms of cells
/// changing between adhesion and slip every period (measured: 8.9e-3 m/s at the end, 372 Hz;
/// grown from 1e-4 m/s over 0.12 s it settles in a limit cycle at 8.2e-3 m/s, 375 Hz — that run
/// takes ~4 min here, so it is `--ignored`).
#[test]
fn nonsteady_contact_holds_at_full_amplitude() {
    let s = full_amplitude(0.04, 2e-3);
    assert!(
        s.limit_cycle_amplitude > 2e-3 && s.limit_cycle_amplitude < 2e-2,
        "{s:?}"
    );
}

#[test]
#[ignore]
fn nonsteady_contact_reaches_a_limit_cycle() {
    let s = full_amplitude(0.12, 1e-4);
    assert!(s.limit_cycle_reached, "{s:?}");
}

fn full_amplitude(duration: f64, v0: f64) -> transient::Summary {
    let c = contact_at(2.0, falling(), Some(Memory::REFERENCE));
    let w = wheel(&[1500.0], &[1e-3], &[[0.0, 0.08, 0.03, 0.0]]);
    let sys = System::new(&w, &modal_rail(), vec![c]).unwrap();
    let mut o = options(duration, 40_000.0);
    o.initial_velocity = v0;
    let out = transient::simulate(&sys, &o).unwrap();
    let s = out.summary();
    println!(
        "limit cycle {} at {:.3e} m/s, {:.1} Hz",
        s.limit_cycle_reached, s.limit_cycle_amplitude, s.dominant_frequency
    );
    s
}
