//! The time domain with the non-steady contact (its traction carried from step to step,
//! `contact::mechanics::nonsteady::march`; the march itself is checked against `H(iω)` in
//! `crates/contact/tests/mechanics_nonsteady.rs`).
//!
//! Not here: the growth rate against the closed-loop pole on an unstable case. With the
//! falling law the fast model has poles of its own in the right half-plane (at the grid's
//! scale) and is refused; with constant friction no unstable case was found in a scan of two
//! coupled modes near 4 kHz (docs/transient.md).

mod common;
use common::*;
use contact::mechanics::{FrictionLaw, Memory, NonsteadyOptions};
use stability::coupling::Directions;
use stability::rail::Rail;
use transient::{NonlinearContact, System};

fn contact(friction: FrictionLaw, memory: Option<Memory>) -> contact::Result<NonlinearContact> {
    NonlinearContact::new(
        fastsim(),
        patch(),
        V,
        [0.0, 0.01, 0.0],
        friction,
        0.0,
        Directions::ALL,
    )?
    .with_nonsteady(
        memory,
        NonsteadyOptions {
            ny: 6,
            ..Default::default()
        },
    )
}

/// At rest the marched contact holds the steady force of its cells: the run keeps the
/// contact force at its steady value to round-off, on fixed steps that resolve the patch.
#[test]
fn marched_contact_at_rest_stays_at_rest() {
    let c = contact(FrictionLaw::Constant { mu: 0.3 }, None).unwrap();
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
    println!("largest force change at rest: {worst:.3e} N");
    // round-off: measured 3.6e-12 N, one ulp of the 1.8e4 N steady force; 10 ulp allowed
    let fmax = f0.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    assert!(worst <= 10.0 * f64::EPSILON * fmax, "{worst}");
}

/// The falling law with friction memory: refused, naming the key and why.
#[test]
fn falling_law_is_refused_in_time() {
    let c = contact(falling(), Some(Memory::REFERENCE)).unwrap();
    let w = wheel(&[4000.0], &[1e-3], &[[0.0, 0.08, 0.03, 0.0]]);
    let sys = System::new(&w, &Rail::Rigid, vec![c]).unwrap();
    let e = transient::simulate(&sys, &options(1e-3, 40_000.0)).unwrap_err();
    let msg = e.to_string();
    println!("{msg}");
    assert!(msg.contains("contact_dynamics") && msg.contains("unstable pole"));
}
