//! Helpers shared by the integration tests: hand-built modal systems on a rigid rail.
#![allow(dead_code)]

use stability::LinearContact;
use stability::coupling::{Contact, Model};
use stability::nyquist::{NyquistOptions, NyquistResult, Scratch, nyquist};
use stability::rail::Rail;
use stability::wheel::WheelModes;

pub fn contact(n: f64, v: f64, kn: f64, j: [[f64; 3]; 3], f0: [f64; 3]) -> Contact {
    Contact {
        linear: LinearContact::new(n, v, kn, j, f0).unwrap(),
        angle: 0.0,
    }
}

pub fn model(freq: &[f64], zeta: &[f64], shapes: &[[f64; 4]], c: Contact, rail: Rail) -> Model {
    let w = WheelModes::new(
        freq.to_vec(),
        zeta.to_vec(),
        1,
        shapes.iter().flatten().copied().collect(),
    )
    .unwrap();
    Model::new(w, rail, vec![c]).unwrap()
}

pub fn sweep(m: &Model, f_min: f64, f_max: f64) -> NyquistResult {
    let o = NyquistOptions {
        f_min,
        f_max,
        ..Default::default()
    };
    nyquist(m, &o, &mut Scratch::new(m.dim())).unwrap()
}

pub fn lateral_slope(s: f64) -> [[f64; 3]; 3] {
    [[0.0; 3], [0.0, s, 0.0], [0.0; 3]]
}
