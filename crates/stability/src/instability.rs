//! What a Nyquist sweep reports: crossings of the real axis beyond +1, the instabilities
//! they predict and their mechanism (the classifier itself is `crate::mechanism`).

/// Objective mechanism classification of an instability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mechanism {
    /// The dominant wheel mode (or a combination of its degenerate cos/sin group), alone on
    /// the rail with the full contact, is negatively damped: a single-mode friction
    /// instability. The energy comes from the falling creep slope or, where that slope is
    /// near zero, from the friction force's normal-load variation through the rail; either
    /// way, in the paper's cases it needs the falling friction (with λ = 0 the creep slope
    /// damps it). Caveat: on a flexible rail a contact with zero creep slope can destabilise
    /// one mode through the normal-load variation alone; it is labelled so too.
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

/// One predicted instability: a closed-loop pole in the right half plane, found from the
/// destabilising crossing it is attributed to (`crate::closed_loop`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instability {
    /// Closed-loop frequency `Im s / 2π` (Hz); the crossing frequency where the rail has no
    /// analytic continuation (an FRF table) or the solve failed (`growth_rate` NaN).
    pub frequency: f64,
    /// Closed-loop growth rate `Re s` (1/s, > 0); NaN where not solved (see `frequency`).
    pub growth_rate: f64,
    /// Frequency of the crossing of the real axis beyond +1 the pole was tracked from (Hz).
    pub crossing_frequency: f64,
    /// Real part of the eigenvalue at the crossing (> 1; the further above 1 the more unstable).
    pub margin: f64,
    pub branch: usize,
    /// Index of the dominant wheel mode at `frequency` (largest contribution to `G`).
    pub mode: usize,
    /// Its natural frequency (Hz).
    pub mode_frequency: f64,
    /// Its damping ratio with the whole contact law closed through the rail,
    /// `ζ − Re ψᵀKψ/(2ω_r)`, `K = (I − A Y_r)⁻¹ A` (`crate::mechanism`); for a degenerate
    /// pair, of its most negatively damped combination.
    pub effective_damping: f64,
    pub mechanism: Mechanism,
    /// `Re(γ̂ᵀ H γ̂)/γ̂ᵀ H(0) γ̂` of the nominal contact at `frequency`: the share of the steady
    /// creep slope along the creep direction that the contact keeps there (1 for the
    /// quasi-static law; `crate::contact_dynamics`).
    pub contact_gain: f64,
}
