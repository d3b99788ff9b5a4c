//! A wheel with some of its modes only (the mechanism test of `crate::cause` keeps the
//! dominant mode, its degenerate group or its rotating pair).

use super::WheelModes;
use crate::gyro::{GyroBlock, RotationModel};
use crate::pairs::Pair;
use contact::Result;

impl WheelModes {
    /// The modes `keep` (indices, any order, no repeats) with their shapes, metadata,
    /// rotation and rolling radius; the pairs whose two members are kept; each gyroscopic
    /// block restricted to its kept pairs (the Coriolis and centrifugal terms among them).
    pub fn restricted(&self, keep: &[usize]) -> Result<WheelModes> {
        let new_index = |r: usize| keep.iter().position(|&k| k == r);
        let shapes = keep
            .iter()
            .flat_map(|&r| self.stacked_shape(r).iter().copied())
            .collect();
        let mut w = WheelModes::new(
            keep.iter().map(|&r| self.frequency[r]).collect(),
            keep.iter().map(|&r| self.damping[r]).collect(),
            self.n_contacts,
            shapes,
        )?;
        w.info = keep.iter().map(|&r| self.info[r].clone()).collect();
        w.rolling_radius = self.rolling_radius;
        w.rotation = self.rotation;
        let pairs: Vec<Pair> = self
            .pairs
            .iter()
            .filter_map(|p| {
                Some(Pair {
                    cos: new_index(p.cos)?,
                    sin: new_index(p.sin)?,
                    n: p.n,
                })
            })
            .collect();
        for b in &self.gyro {
            let kept: Vec<usize> = (0..b.cos.len())
                .filter(|&i| {
                    new_index(b.cos[i]).is_some()
                        && b.sin.get(i).is_none_or(|&s| new_index(s).is_some())
                })
                .collect();
            if kept.is_empty() {
                continue;
            }
            let m = b.cos.len();
            let sub = |a: &[f64]| -> Vec<f64> {
                kept.iter()
                    .flat_map(|&i| kept.iter().map(move |&j| a[i * m + j]))
                    .collect()
            };
            w.gyro.push(GyroBlock {
                n: b.n,
                cos: kept.iter().filter_map(|&i| new_index(b.cos[i])).collect(),
                sin: kept
                    .iter()
                    .filter_map(|&i| b.sin.get(i).and_then(|&s| new_index(s)))
                    .collect(),
                gyroscopic: sub(&b.gyroscopic),
                centrifugal: sub(&b.centrifugal),
            });
        }
        w.rotation_model = match self.rotation_model {
            Some(RotationModel::Gyroscopic) if w.gyro.is_empty() => None,
            m => m,
        };
        // with_pairs validates them and sets up the rotating terms
        w.with_pairs(pairs)
    }
}
