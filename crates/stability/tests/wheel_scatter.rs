//! Wheel uncertainty in the Monte Carlo: off reproduces the study as it was, bit for bit; on,
//! the contact draws are unchanged, the factors and damping stay in their ranges, degenerate
//! pairs stay degenerate, n < 2 modes take their own range, and results do not depend on the
//! thread count.
use stability::montecarlo::ContactDynamicsChoice;

mod common;
use common::lateral_slope;
use stability::coupling::Directions;
use stability::modal::{Mode, ModeFamily, ModeType};
use stability::montecarlo::{MonteCarlo, Nominal, Ranges, SampledInputs, WheelSource};
use stability::nyquist::NyquistOptions;
use stability::rail::Rail;
use stability::wheel::WheelModes;
use stability::{LinearContact, Result};

/// (frequency Hz, n, family) of six modes: (0,0), (1,0) cos/sin, (2,0) cos/sin, (3,0) cos.
const MODES: [(f64, u32, ModeFamily); 6] = [
    (340.0, 0, ModeFamily::Axisymmetric),
    (260.0, 1, ModeFamily::Cos),
    (260.0, 1, ModeFamily::Sin),
    (450.0, 2, ModeFamily::Cos),
    (450.0, 2, ModeFamily::Sin),
    (1100.0, 3, ModeFamily::Cos),
];

fn wheel() -> WheelModes {
    let shapes = (0..4 * MODES.len())
        .map(|k| ((k * 37 % 11) as f64 - 5.0) * 0.02)
        .collect();
    let info = MODES
        .iter()
        .map(|&(frequency, n, family)| Mode {
            frequency,
            damping: 1e-3,
            nodal_diameters: n,
            nodal_circles: 0,
            family,
            kind: ModeType::Axial,
        })
        .collect();
    WheelModes::new(
        MODES.iter().map(|m| m.0).collect(),
        vec![1e-3; MODES.len()],
        1,
        shapes,
    )
    .unwrap()
    .with_info(info)
    .unwrap()
}

fn linearise(i: &SampledInputs) -> Result<LinearContact> {
    // A falling lateral slope strong enough to make some runs unstable.
    let slope = 40.0 * (i.creepage[1] / 0.0087 - 0.9);
    LinearContact::new(
        i.normal_load,
        i.speed,
        1e9,
        lateral_slope(slope),
        [0.0, -0.3, 0.0],
    )
}

fn study(ranges: Ranges) -> MonteCarlo {
    MonteCarlo {
        contact_dynamics: ContactDynamicsChoice::Steady,
        nominal: Nominal {
            normal_load: 69.7e3,
            speed: 60.0 / 3.6,
            kappa: 0.0113,
            lambda: 0.65,
            contact_angle: 0.0,
            creepage: [0.0045, 0.0087, -0.0355],
            lateral_position: 0.0,
            mu: 0.35,
            semi_axes: [6.196e-3, 4.875e-3],
        },
        ranges,
        seed: 3,
        wheel: WheelSource::Modes(wheel()),
        rail: Rail::Rigid,
        options: NyquistOptions {
            f_min: 100.0,
            f_max: 2000.0,
            ..Default::default()
        },
        directions: Directions::ALL,
        rotation: false,
        others: Vec::new(),
    }
}

fn on() -> Ranges {
    Ranges {
        frequency_scatter: 0.015,
        damping: Some([0.5e-4, 3e-4]),
        low_order_damping: Some([1e-3, 1e-2]),
        ..Ranges::default()
    }
}

#[test]
fn off_reproduces_the_study_bit_for_bit() {
    let explicit = Ranges {
        frequency_scatter: 0.0,
        damping: None,
        low_order_damping: None,
        ..Ranges::default()
    };
    let a = study(Ranges::default()).run(&linearise, 0..24, 1).unwrap();
    let b = study(explicit).run(&linearise, 0..24, 2).unwrap();
    assert_eq!(a, b);
    assert!(a.iter().all(|r| r.wheel.is_none()));
    assert!(
        a.iter().any(|r| r
            .outcome
            .as_ref()
            .is_ok_and(|o| !o.instabilities.is_empty())),
        "the comparison needs some unstable runs"
    );
}

#[test]
fn on_keeps_contact_draws_and_ranges_and_pairs() {
    let (off, with) = (study(Ranges::default()), study(on()));
    let res = with.run(&linearise, 0..40, 2).unwrap();
    assert_eq!(res, with.run(&linearise, 0..40, 1).unwrap(), "thread count");
    for r in &res {
        // The contact inputs are drawn first, unchanged by the wheel's draws after them.
        assert_eq!(r.inputs, off.sample(r.inputs.run));
        let w = r.wheel.as_ref().expect("sampled");
        for (k, (&f, &z)) in w.frequency_factor.iter().zip(&w.damping).enumerate() {
            assert!((f - 1.0).abs() <= 0.015, "{f}");
            let [a, b] = if MODES[k].1 < 2 {
                [1e-3, 1e-2]
            } else {
                [0.5e-4, 3e-4]
            };
            assert!(z >= a && z <= b, "mode {k}: {z}");
        }
        // cos/sin members share their draws; distinct modes do not.
        for (c, s) in [(1, 2), (3, 4)] {
            assert_eq!(w.frequency_factor[c], w.frequency_factor[s]);
            assert_eq!(w.damping[c], w.damping[s]);
        }
        assert_ne!(w.frequency_factor[0], w.frequency_factor[5]);
    }
}

#[test]
fn bad_ranges_name_the_key() {
    for (r, key) in [
        (
            Ranges {
                frequency_scatter: 1.0,
                ..Ranges::default()
            },
            "ranges.frequency_scatter",
        ),
        (
            Ranges {
                damping: Some([3e-4, 1e-4]),
                ..Ranges::default()
            },
            "ranges.damping",
        ),
        (
            Ranges {
                low_order_damping: Some([0.0, 1e-2]),
                ..Ranges::default()
            },
            "ranges.low_order_damping",
        ),
    ] {
        match study(r).validate() {
            Err(stability::Error::Input { name, .. }) => assert_eq!(name, key),
            other => panic!("{other:?}"),
        }
    }
}
