//! `transient`: time-domain curve squeal — which mode wins and how large it grows.
//!
//! The wheel as its modes (with a rotating wheel's first-order pair terms), the rail rigid, as
//! its modes or a beam/table rail through its passive modal fit ([`fit`]), and the nonlinear
//! contact ([`contact::NonlinearContact`]: Hertz with loss of
//! contact, creep forces of any `contact::mechanics::CreepModel` at the instantaneous
//! creepages with the friction law). Integration ([`integrate`]): exact modal propagation,
//! contact force linear over the step and solved implicitly, step control on the force's
//! curvature. Results ([`result`]): history at the contacts, modal envelopes, summary.
//! Model, accuracy and validation: `docs/transient.md`.

pub mod contact;
pub mod fit;
pub mod integrate;
mod marched;
pub mod modal;
pub mod options;
pub mod propagator;
pub mod result;

pub use crate::contact::NonlinearContact;
pub use crate::integrate::{Options, System, simulate, simulate_monitored};
pub use crate::result::{Output, Summary};

use ::contact::Result;
use stability::rail::Rail;
use stability::wheel::WheelModes;

/// Band (Hz) over which beam and table rails are fitted ([`fit::modal_fit`]).
pub const FIT_BAND: (f64, f64) = (50.0, 10_000.0);

impl System {
    /// The wheel (its rotation as set on it) and rail with one nonlinear contact per wheel
    /// contact point.
    pub fn new(wheel: &WheelModes, rail: &Rail, contacts: Vec<NonlinearContact>) -> Result<Self> {
        Self::new_monitored(wheel, rail, contacts, &mut |_| true)
    }

    /// [`System::new`] whose rail fit (seconds for a beam rail, the first time) calls
    /// `monitor` at a bounded interval and stops when it says so
    /// ([`fit::modal_fit_monitored`]).
    pub fn new_monitored(
        wheel: &WheelModes,
        rail: &Rail,
        contacts: Vec<NonlinearContact>,
        monitor: &mut dyn FnMut(f64) -> bool,
    ) -> Result<Self> {
        // Beam and table rails enter as their passive modal fit over the squeal band.
        let (fitted, rail_fit_error) = match rail {
            Rail::Rigid | Rail::Modal(_) => (None, None),
            _ => {
                let f = fit::modal_fit_monitored(rail, FIT_BAND.0, FIT_BAND.1, monitor)?;
                (Some(f.rail), Some(f.error))
            }
        };
        let rail = fitted.as_ref().unwrap_or(rail);
        let angles: Vec<f64> = contacts.iter().map(|c| c.angle).collect();
        let coords = modal::coordinates(wheel, rail, &angles)?;
        let trans = |s: &[f64]| -> f64 {
            s.iter()
                .enumerate()
                .filter(|(j, _)| j % contact::DOF != 3)
                .map(|(_, x)| x * x)
                .sum::<f64>()
                .sqrt()
        };
        let mut norms: Vec<((bool, usize), f64)> = (0..wheel.n_modes())
            .map(|r| ((true, r), trans(wheel.stacked_shape(r))))
            .collect();
        if let Rail::Modal(rm) = rail {
            for k in 0..rm.n_modes() {
                let s: Vec<f64> = angles
                    .iter()
                    .flat_map(|&a| Rail::shape_in_contact_frame(rm.shape(k, 0), a))
                    .collect();
                norms.push(((false, k), trans(&s)));
            }
        }
        Ok(Self {
            coords,
            contacts,
            norms,
            rail_fit_error,
        })
    }
}
