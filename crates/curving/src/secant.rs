//! Secant (Broyden) upkeep of the contact blocks of the Jacobian between Newton iterations.
//!
//! The contact terms cost ~95 % of a finite-difference Jacobian (a contact evaluation per
//! wheelset state component), the inertial and suspension terms little. Each contact term
//! depends on the state of its own wheelset only, so after a step its block gets the exact
//! secant information of that wheelset (Schubert's sparse Broyden update): `B += (Δg −
//! B Δx) Δxᵀ / Δxᵀ Δx` per wheelset, from the residual evaluations the line search makes
//! anyway. The suspension part is recomputed exactly every iteration.

use crate::model::{ContactTerm, Model, Scratch};
use crate::pose::State;

/// The wheelset states and contact terms at the last accepted point.
#[derive(Default)]
pub struct Secant {
    states: Vec<State>,
    terms: Vec<ContactTerm>,
}

impl Secant {
    /// Remember the point whose states and contact terms `s` holds.
    pub fn save(&mut self, model: &Model, s: &Scratch) {
        let first = model.vehicle.first_wheelset;
        self.states.clear();
        self.states.extend_from_slice(&s.states[first..]);
        self.terms.clear();
        self.terms.extend_from_slice(&s.contact_terms);
    }

    /// The contact terms of the saved point back into `s` (whose states are refilled).
    pub fn restore(&self, s: &mut Scratch) {
        s.contact_terms.clear();
        s.contact_terms.extend_from_slice(&self.terms);
    }

    /// Broyden-update `s.blocks` with the step from the saved point to the one `s` holds
    /// (its states and contact terms). Patches born or lost on the way get no special
    /// treatment: refreshing such a wheelset's block at once cost more iterations than it
    /// saved (measured), the progress test of [`crate::newton::newton`] catches a bad one.
    pub fn update(&self, model: &Model, s: &mut Scratch) {
        let first = model.vehicle.first_wheelset;
        for (w, block) in s.blocks.iter_mut().enumerate() {
            let (old, new) = (&self.terms[w], &s.contact_terms[w]);
            let mut dx = [0.0; 7];
            for (c, d) in dx.iter_mut().enumerate() {
                if model.index[first + w][c].is_some() {
                    *d = s.states[first + w][c] - self.states[w][c];
                }
            }
            let norm2: f64 = dx.iter().map(|d| d * d).sum();
            if norm2 == 0.0 || !norm2.is_finite() {
                continue;
            }
            for rc in 0..7 {
                let predicted: f64 = (0..7).map(|c| block[rc][c] * dx[c]).sum();
                let miss = (new.force[rc] - old.force[rc] - predicted) / norm2;
                for c in 0..7 {
                    block[rc][c] += miss * dx[c];
                }
            }
        }
    }
}
