//! Small test systems: a 1–2 mode wheel on a rigid or a three-mode modal rail, one contact.
#![allow(dead_code)]

use contact::mechanics::{Bound, CreepModel, Fastsim, FrictionLaw, Patch};
use stability::coupling::{Contact, Directions, Model};
use stability::poles::{Pole, closed_loop_poles};
use stability::rail::Rail;
use stability::wheel::WheelModes;
use transient::{NonlinearContact, Options, System};

/// Steel, a 6 × 4 mm patch under 60 kN, 20 m/s (a curving wheel's order of magnitude).
pub const N0: f64 = 60e3;
pub const V: f64 = 20.0;
pub const G: f64 = 8.0e10;
pub const NU: f64 = 0.28;

pub fn patch() -> Patch {
    Patch::new(N0, 6e-3, 4e-3, G, NU).unwrap()
}

pub fn models() -> Vec<(&'static str, CreepModel)> {
    vec![
        ("linear", CreepModel::Linear),
        ("she", CreepModel::ShenHedrickElkins),
        (
            "fastsim",
            CreepModel::Fastsim(Fastsim::new(20, 20, Bound::Parabolic).unwrap()),
        ),
        ("polach", CreepModel::polach_1999()),
    ]
}

pub fn fastsim() -> CreepModel {
    CreepModel::Fastsim(Fastsim::new(20, 20, Bound::Parabolic).unwrap())
}

/// The paper's falling friction, μ0 = 0.3, κ = 3e-3.
pub fn falling() -> FrictionLaw {
    FrictionLaw::paper(0.3, 3e-3)
}

/// Three rail modes at the rail head (track frame): lateral 450 Hz, vertical 700 Hz,
/// lateral 1300 Hz; 60 kg modal masses, ζ = 5 %.
pub fn modal_rail() -> Rail {
    let s = 1.0 / 60f64.sqrt();
    let shapes = vec![
        0.0,
        s,
        0.1 * s,
        0.0,
        0.0,
        0.1 * s,
        s,
        0.0,
        0.0,
        s,
        -0.2 * s,
        0.0,
    ];
    Rail::Modal(WheelModes::new(vec![450.0, 700.0, 1300.0], vec![0.05; 3], 1, shapes).unwrap())
}

pub fn wheel(freq: &[f64], zeta: &[f64], shapes: &[[f64; 4]]) -> WheelModes {
    WheelModes::new(
        freq.to_vec(),
        zeta.to_vec(),
        1,
        shapes.iter().flatten().copied().collect(),
    )
    .unwrap()
}

pub struct Case {
    pub wheel: WheelModes,
    pub rail: Rail,
    pub contact: NonlinearContact,
}

impl Case {
    pub fn new(
        wheel: WheelModes,
        rail: Rail,
        model: CreepModel,
        creepage: [f64; 3],
        friction: FrictionLaw,
        directions: Directions,
    ) -> Self {
        let contact =
            NonlinearContact::new(model, patch(), V, creepage, friction, 0.0, directions).unwrap();
        Self {
            wheel,
            rail,
            contact,
        }
    }

    pub fn system(&self) -> System {
        System::new(&self.wheel, &self.rail, vec![self.contact.clone()]).unwrap()
    }

    /// Exact closed-loop poles of the linearised model (`stability::poles`).
    pub fn poles(&self) -> Vec<Pole> {
        let m = Model::new(
            self.wheel.clone(),
            self.rail.clone(),
            vec![Contact {
                linear: self.contact.linear(),
                angle: self.contact.angle,
                dynamics: None,
            }],
        )
        .unwrap()
        .with_directions(dirs(self.contact.mask()));
        closed_loop_poles(&m).unwrap()
    }
}

fn dirs(m: [bool; 4]) -> Directions {
    Directions {
        longitudinal: m[0],
        lateral: m[1],
        normal: m[2],
        spin: m[3],
    }
}

pub fn options(duration: f64, rate: f64) -> Options {
    Options::new(duration, rate)
}
