//! Degenerate cos/sin pairs of an axisymmetric wheel's modes (needed by the rotating wheel,
//! `crate::rotation`, and found from a modal table's metadata by `crate::wheel`).

use crate::modal::{Mode, ModeFamily};

/// Relative frequency tolerance for the members of one pair.
pub(crate) const SAME: f64 = 1e-6;

/// A degenerate pair: mode indices of its cos and sin members, and its nodal diameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pair {
    pub cos: usize,
    pub sin: usize,
    pub n: u32,
}

/// Pairs from table metadata: each cos member with the next unused sin member of the same n
/// and frequency.
pub(crate) fn pairs_from_info(info: &[Option<Mode>]) -> Vec<Pair> {
    let mut used = vec![false; info.len()];
    let mut out = Vec::new();
    for (c, mc) in info.iter().enumerate() {
        let Some(mc) = mc else { continue };
        if mc.family != ModeFamily::Cos || mc.nodal_diameters == 0 {
            continue;
        }
        let partner = info.iter().enumerate().position(|(s, ms)| {
            !used[s]
                && ms.as_ref().is_some_and(|ms| {
                    ms.family == ModeFamily::Sin
                        && ms.nodal_diameters == mc.nodal_diameters
                        && (ms.frequency - mc.frequency).abs() <= SAME * mc.frequency
                })
        });
        if let Some(s) = partner {
            used[s] = true;
            out.push(Pair {
                cos: c,
                sin: s,
                n: mc.nodal_diameters,
            });
        }
    }
    out
}
