//! Non-physical input is an `Input` error naming the argument; a blow-up stops the run with
//! a `Convergence` error that says what grew, never NaN.

mod common;
use common::*;
use contact::Error;
use contact::mechanics::Patch;
use stability::coupling::Directions;
use stability::rail::Rail;
use transient::NonlinearContact;

fn name(e: Error) -> String {
    match e {
        Error::Input { name, .. } => name,
        other => panic!("expected an input error, got {other}"),
    }
}

#[test]
fn non_physical_states_are_input_errors() {
    assert_eq!(
        name(Patch::new(-1.0, 6e-3, 4e-3, G, NU).unwrap_err()),
        "normal_force"
    );
    let nl = |v: f64, c: [f64; 3], angle: f64| {
        NonlinearContact::new(fastsim(), patch(), v, c, falling(), angle, Directions::ALL)
    };
    assert_eq!(name(nl(-20.0, [0.0, 0.01, 0.0], 0.0).unwrap_err()), "speed");
    assert_eq!(
        name(nl(20.0, [0.0, f64::NAN, 0.0], 0.0).unwrap_err()),
        "eta"
    );
    assert_eq!(
        name(nl(20.0, [0.0, 0.01, 0.0], f64::INFINITY).unwrap_err()),
        "contact_angle"
    );
    let w = wheel(&[1500.0], &[1e-3], &[[0.0, 0.08, 0.03, 0.0]]);
    let c = Case::new(
        w,
        Rail::Rigid,
        fastsim(),
        [0.0, 0.01, 0.0],
        falling(),
        Directions::ALL,
    );
    let sys = c.system();
    for (field, set) in [
        (
            "duration",
            Box::new(|o: &mut transient::Options| o.duration = 0.0)
                as Box<dyn Fn(&mut transient::Options)>,
        ),
        (
            "duration",
            Box::new(|o: &mut transient::Options| o.duration = f64::NAN),
        ),
        (
            "output_rate",
            Box::new(|o: &mut transient::Options| o.output_rate = -1.0),
        ),
        (
            "tolerance",
            Box::new(|o: &mut transient::Options| o.tolerance = 0.5),
        ),
        (
            "max_step",
            Box::new(|o: &mut transient::Options| o.max_step = Some(0.0)),
        ),
        (
            "initial_velocity",
            Box::new(|o: &mut transient::Options| o.initial_velocity = -1e-6),
        ),
    ] {
        let mut o = options(0.01, 20_000.0);
        set(&mut o);
        assert_eq!(name(transient::simulate(&sys, &o).unwrap_err()), field);
    }
}

/// The bound is stated (`max_velocity_ratio`, default 1: a relative slip velocity of V):
/// with it lowered to 1e-3·V below the falling-friction limit cycle (~0.19 m/s = 0.0095·V,
/// `limit_cycle.rs`) the growing vibration crosses it and the run stops with a message.
#[test]
fn blow_up_stops_with_a_clear_message() {
    let w = wheel(&[1500.0], &[1e-3], &[[0.0, 0.08, 0.0, 0.0]]);
    let lat = Directions {
        longitudinal: false,
        lateral: true,
        normal: false,
        spin: false,
    };
    let c = Case::new(w, Rail::Rigid, fastsim(), [0.0, 0.01, 0.0], falling(), lat);
    let mut o = options(1.0, 20_000.0);
    o.initial_velocity = 1e-4;
    o.max_velocity_ratio = 1e-3;
    match transient::simulate(&c.system(), &o) {
        Err(Error::Convergence {
            detail, residual, ..
        }) => {
            println!("{detail}");
            assert!(detail.contains("blow-up"), "{detail}");
            assert!(residual.is_finite() && residual > 1e-3 * V);
        }
        Err(other) => panic!("expected a blow-up, got {other}"),
        Ok(_) => panic!("expected a blow-up, the run finished"),
    }
}

/// The monitor sees every output sample; `false` stops the run at that sample with the
/// `interrupted` input error (the binding's Ctrl-C), and nothing after it is computed.
#[test]
fn monitor_stops_the_run_at_its_sample() {
    let w = wheel(&[1500.0], &[1e-3], &[[0.0, 0.08, 0.03, 0.0]]);
    let c = Case::new(
        w,
        Rail::Rigid,
        contact::mechanics::CreepModel::ShenHedrickElkins,
        [0.0, 0.01, 0.0],
        falling(),
        Directions::ALL,
    );
    let sys = c.system();
    let o = options(0.01, 20e3); // 200 output samples
    let mut seen = Vec::new();
    let e = transient::simulate_monitored(&sys, &o, &mut |t| {
        seen.push(t);
        seen.len() < 50
    })
    .unwrap_err();
    assert_eq!(name(e), "interrupted");
    assert_eq!(seen.len(), 50);
    assert!((seen[49] - 50.0 / 20e3).abs() < 1e-12, "{}", seen[49]);
    let mut all = 0;
    transient::simulate_monitored(&sys, &o, &mut |_| {
        all += 1;
        true
    })
    .unwrap();
    assert_eq!(all, 200);
}
