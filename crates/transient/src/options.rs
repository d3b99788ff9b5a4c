//! The integration and output settings of a simulation ([`crate::integrate`]), validated once.

use contact::error::positive;
use contact::{Error, Result};

/// Integration and output settings (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Simulated time (s).
    pub duration: f64,
    /// Samples per second of the history (Hz).
    pub output_rate: f64,
    /// Largest step (s); `None`: the output interval.
    pub max_step: Option<f64>,
    /// Relative local error per step (see the module note).
    pub tolerance: f64,
    /// Contact velocity amplitude given to every mode at t = 0 (m/s), random sign.
    pub initial_velocity: f64,
    pub seed: u64,
    /// Interval of the modal envelope samples (s), rounded to whole output intervals.
    pub envelope_interval: f64,
    /// Blow-up bound: a relative slip velocity above this times `V` stops the run.
    pub max_velocity_ratio: f64,
    /// Modal velocities at t = 0 (wheel modes then rail modes, m·√kg/s) instead of the
    /// seeded random start.
    pub initial_modal_velocity: Option<Vec<f64>>,
    /// Fixed steps of `max_step` (no error control): for speed where the force's content
    /// above ~1/(10 max_step) may be resolved coarsely (docs/transient.md, accuracy).
    pub fixed_step: bool,
}

impl Options {
    pub fn new(duration: f64, output_rate: f64) -> Self {
        Self {
            duration,
            output_rate,
            max_step: None,
            tolerance: 1e-3,
            initial_velocity: 1e-6,
            seed: 0,
            envelope_interval: 2e-4,
            max_velocity_ratio: 1.0,
            fixed_step: false,
            initial_modal_velocity: None,
        }
    }

    pub fn validate(&self) -> Result<()> {
        positive("duration", self.duration)?;
        positive("output_rate", self.output_rate)?;
        positive("tolerance", self.tolerance)?;
        positive("initial_velocity", self.initial_velocity)?;
        positive("envelope_interval", self.envelope_interval)?;
        positive("max_velocity_ratio", self.max_velocity_ratio)?;
        if self.tolerance > 0.1 {
            return Err(Error::input(
                "tolerance",
                format!(
                    "must be <= 0.1 (a coarser step control is not an accuracy), got {}",
                    self.tolerance
                ),
            ));
        }
        if let Some(h) = self.max_step {
            positive("max_step", h)?;
        }
        let n = self.duration * self.output_rate;
        if !(2.0..=5e7).contains(&n) {
            return Err(Error::input(
                "output_rate",
                format!("duration × output_rate must give 2 … 5e7 samples, got {n:.3e}"),
            ));
        }
        Ok(())
    }
}
