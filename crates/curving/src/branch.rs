//! Branch switching at a fold of the tread branch (issue 17).
//!
//! When the lateral demand of a curve exceeds what the treads' creep can carry (cant
//! deficiency above about μg, e.g. 1 m/s² at μ 0.1), the steady state of the tread branch
//! ends in a fold: the wheelsets' lateral creep saturates as they move out, so the lateral
//! balance has no nearby solution and the continuation stalls, however small its step. The
//! steady state then lies on another branch, with the wheelsets on their outer flanges.
//! [`flange_seeds`] gives starting points there: the last state with every body moved
//! outwards by a few millimetres (wheelsets and, by the same amount, the bodies they carry),
//! from which Newton finds the flange branch if it exists.

use crate::model::Model;
use crate::vehicle::Dof;

/// Branch switches tried per continuation: each one that succeeds moves the state on by
/// the smallest continuation step, from where the continuation goes on.
pub const MAX_JUMPS: usize = 4;

/// Outward lateral offsets tried (m): wheelsets start 1–4 mm from the centred position
/// and the flange of S1002 on 60E1 touches near 6–7 mm.
pub const OFFSETS: [f64; 4] = [1e-3, 2e-3, 3e-3, 5e-3];

/// Starting points on the flange side of `q` (the last converged state): `q` with every
/// body's lateral displacement moved by each of [`OFFSETS`] in the direction the wheelsets
/// have moved (their mean lateral displacement); none if they are centred (within 0.5 mm:
/// no outward direction, and no saturated tread either).
pub fn flange_seeds(model: &Model, q: &[f64]) -> Vec<Vec<f64>> {
    let v = model.vehicle;
    let lateral: Vec<(usize, bool)> = model
        .unknowns
        .iter()
        .enumerate()
        .filter(|(_, (_, d))| *d == Dof::Y)
        .map(|(i, (b, _))| (i, *b >= v.first_wheelset))
        .collect();
    let ws: Vec<f64> = lateral.iter().filter(|x| x.1).map(|x| q[x.0]).collect();
    if ws.is_empty() {
        return Vec::new();
    }
    let mean = ws.iter().sum::<f64>() / ws.len() as f64;
    if mean.abs() < 0.5e-3 {
        return Vec::new();
    }
    OFFSETS
        .iter()
        .map(|d| {
            let mut s = q.to_vec();
            for &(i, _) in &lateral {
                s[i] += d * mean.signum();
            }
            s
        })
        .collect()
}
