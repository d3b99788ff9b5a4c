//! The non-steady contacts of a simulation, marched in time
//! (`contact::mechanics::nonsteady::march`): each on cells one step long (`dx = V h`), its
//! state advanced once per accepted step ([`crate::integrate`]).

use crate::contact::{DOF, NonlinearContact};
use contact::Result;
use contact::mechanics::NonsteadyContact;
use contact::mechanics::nonsteady::MarchState;

/// A non-steady contact's model on the step's cells, its state at the step's start and the
/// scratch of a trial end state.
struct March {
    model: NonsteadyContact,
    state: MarchState,
    trial: MarchState,
}

/// Per contact, its march if non-steady.
pub(crate) struct Marches(Vec<Option<March>>);

impl Marches {
    pub(crate) fn new(n: usize) -> Self {
        Self((0..n).map(|_| None).collect())
    }

    /// Build the march of every non-steady contact on cells of `V h`; `steady` (`[Fx, Fy, N,
    /// Mz]` per contact) becomes the steady force of these cells.
    pub(crate) fn start(
        &mut self,
        contacts: &[NonlinearContact],
        h: f64,
        steady: &mut [f64],
    ) -> Result<()> {
        for (ci, c) in contacts.iter().enumerate() {
            if let Some(model) = c.nonsteady_on(c.speed() * h)? {
                // at rest on these cells: the steady force of this grid, not the options'
                let n0 = c.normal_load();
                let f0 = c.assemble(n0, model.force().map(|x| x / n0));
                steady[ci * DOF..(ci + 1) * DOF].copy_from_slice(&f0);
                model.check_marchable()?;
                let state = model.steady_state()?;
                self.0[ci] = Some(March {
                    trial: state.clone(),
                    state,
                    model,
                });
            }
        }
        Ok(())
    }

    /// Contact `ci`'s force at the end of the step for the motion `u`, `v`: the quasi-static
    /// law, or marched from the state at the step's start.
    pub(crate) fn force(
        &mut self,
        ci: usize,
        c: &NonlinearContact,
        u: &[f64],
        v: &[f64],
    ) -> Result<[f64; DOF]> {
        match &mut self.0[ci] {
            None => Ok(c.force(u, v)),
            Some(mr) => {
                let (n, cr) = c.normal_and_creepage(u, v);
                let t = mr.model.march(&mr.state, cr, &mut mr.trial)?;
                Ok(c.assemble(n, t))
            }
        }
    }

    /// Advance the states to the accepted end-of-step motion `y` (stacked `[u; v]`).
    pub(crate) fn commit(&mut self, contacts: &[NonlinearContact], y: &[f64]) -> Result<()> {
        let m = DOF * contacts.len();
        for (ci, c) in contacts.iter().enumerate() {
            let o = ci * DOF;
            if let Some(mr) = &mut self.0[ci] {
                let (_, cr) = c.normal_and_creepage(&y[o..o + DOF], &y[m + o..m + o + DOF]);
                mr.model.march(&mr.state, cr, &mut mr.trial)?;
                std::mem::swap(&mut mr.state, &mut mr.trial);
            }
        }
        Ok(())
    }
}
