//! What a Nyquist sweep reports: crossings of the real axis beyond +1, the instabilities
//! they predict and their mechanism (the classifier itself is `crate::mechanism`).

/// Objective mechanism classification of an instability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mechanism {
    /// The dominant wheel mode is negatively damped by the contact: `ψᵀ A_v ψ > 2 ζ ω` (its
    /// effective damping ratio is negative); for a degenerate cos/sin pair, its most
    /// fed-back combination is (see `group_feedback`).
    FallingFriction,
    /// The dominant mode (or degenerate group) alone is stable: the instability needs modes
    /// of different frequencies exchanging energy through the contact coupling.
    ModeCoupling,
}

impl Mechanism {
    pub fn name(self) -> &'static str {
        match self {
            Mechanism::FallingFriction => "falling_friction",
            Mechanism::ModeCoupling => "mode_coupling",
        }
    }
}

/// A crossing of the real axis beyond +1 by one eigenvalue branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// Frequency of the crossing (Hz).
    pub frequency: f64,
    /// Real part of the eigenvalue at the crossing (> 1).
    pub real: f64,
    pub branch: usize,
    /// Downward (Im + → −): destabilising; upward: stabilising.
    pub downward: bool,
}

/// One predicted instability.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instability {
    /// Crossing frequency (Hz).
    pub frequency: f64,
    /// Real part of the eigenvalue at the crossing (> 1; the further above 1 the more unstable).
    pub margin: f64,
    pub branch: usize,
    /// Index of the dominant wheel mode at the crossing (largest contribution to `G`).
    pub mode: usize,
    /// Its natural frequency (Hz).
    pub mode_frequency: f64,
    /// Its damping ratio including the contact's velocity feedback, `ζ − ψᵀA_vψ/(2ω)`; for a
    /// degenerate pair, of its most negatively damped combination.
    pub effective_damping: f64,
    pub mechanism: Mechanism,
}
