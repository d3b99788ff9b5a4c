//! What a Nyquist sweep reports: crossings of the real axis beyond +1, the instabilities
//! they predict and their mechanism (the classifier itself is `crate::mechanism`).

/// What drives an instability, decided by tests on the model (`crate::cause`), not by a
/// threshold on a mode's damping.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mechanism {
    /// The instability needs the falling friction (it is gone with μ held at the state's
    /// value, λ = 0) and survives with only its dominant wheel mode kept (or that mode's
    /// degenerate cos/sin group or rotating pair): one mode fed by the falling slope.
    FallingFriction,
    /// It needs the falling friction and several wheel modes of different frequencies
    /// sharing the falling slope: it is gone with its dominant mode (group) alone.
    FallingFrictionShared,
    /// It survives with constant friction (λ = 0): the non-symmetric (circulatory) part of
    /// the contact law (e.g. the friction force's normal-load variation f0·ΔN) couples modes
    /// — normal–tangential mode coupling.
    ModeCoupling,
}

squeal_core::named!(Mechanism, "mechanism",
    FallingFriction => "falling_friction",
    FallingFrictionShared => "falling_friction_shared",
    ModeCoupling => "mode_coupling");

impl Mechanism {
    pub fn name(self) -> &'static str {
        squeal_core::names::Named::as_str(self)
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
    /// pair, of its most negatively damped combination. Informative only: it does not
    /// decide [`Mechanism`].
    pub effective_damping: f64,
    pub mechanism: Mechanism,
    /// `Re(γ̂ᵀ H γ̂)/γ̂ᵀ H(0) γ̂` of the nominal contact at `frequency`: the share of the steady
    /// creep slope along the creep direction that the contact keeps there (1 for the
    /// quasi-static law; `crate::contact_dynamics`).
    pub contact_gain: f64,
}
