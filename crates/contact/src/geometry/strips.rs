//! The gap on a grid fixed in the wheel's profile coordinate: the strips of strip-wise
//! contact (`contact::mechanics::strips`).
//!
//! The nodes are the wheel's scan grid ([`SCAN_STEP`](super::setup::SCAN_STEP)) subdivided [`STRIP_DIVISIONS`]
//! times, so a node is the same wheel slice in every pose and the strip loads vary
//! continuously with the pose. Only nodes that can overlap are evaluated: a scan cell is
//! refined when one of its ends has a gap below [`SCREEN_GAP`]. Between two scan nodes
//! 1 mm apart the gap cannot dip by that much below its chord (it would need a relative
//! curvature of 4000 1/m, a 0.25 mm radius; new profiles have none below 10 mm).

use super::gap::{Frame, GapMinimum, GapScratch, Pose};
use super::setup::{ContactGeometry, Side};
use crate::Result;

/// Strip nodes per scan cell: strips `SCAN_STEP / 4 = 0.25 mm` wide in the wheel's
/// lateral coordinate (0.73 mm of surface on a 70° flange).
pub const STRIP_DIVISIONS: usize = 4;

/// A scan cell is refined into strips when one of its ends has a gap below this (m).
pub const SCREEN_GAP: f64 = 0.5e-3;

/// One strip node.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StripNode {
    /// Index on the strip grid (consecutive nodes of one run differ by 1).
    pub index: usize,
    /// The gap and contact quantities of the node's wheel slice.
    pub point: GapMinimum,
}

impl ContactGeometry {
    /// Width of a strip in the wheel's lateral coordinate on `side` (m): the scan step
    /// (a hair under [`SCAN_STEP`](super::setup::SCAN_STEP), the profile width divided evenly) over
    /// [`STRIP_DIVISIONS`].
    pub fn strip_step(&self, side: Side) -> f64 {
        let y = &self.grid[side.index()].y;
        (y[y.len() - 1] - y[0]) / ((y.len() - 1) * STRIP_DIVISIONS) as f64
    }

    /// The strip nodes of `side` in `pose` that overlap (gap < 0), each run of them
    /// extended by the open node on either side (the load between an overlapping and an
    /// open node is interpolated), in grid order, into `out` (cleared). Nodes off either
    /// profile end a run. Allocation-free once `scratch` and `out` have grown.
    pub fn strips(
        &self,
        pose: &Pose,
        side: Side,
        scratch: &mut GapScratch,
        out: &mut Vec<StripNode>,
    ) -> Result<()> {
        pose.check()?;
        out.clear();
        let f = Frame::new(self, pose);
        self.scan(&f, side, scratch);
        let grid = &self.grid[side.index()];
        let n = grid.y.len();
        let h = self.strip_step(side);
        let node_y = |j: usize| grid.y[0] + j as f64 * h;
        let gap = |j: usize| self.gap_exact(&f, side, node_y(j));
        // The strip nodes of every screened scan cell, in order; a node's gap is computed
        // once (runs may span several cells).
        let mut last: Option<(usize, Option<f64>)> = None;
        let mut pending: Option<usize> = None; // open node before a run
        let mut in_run = false;
        let describe = |j: usize| {
            self.describe(&f, side, node_y(j))
                .map(|point| StripNode { index: j, point })
        };
        for i in 0..n.saturating_sub(1) {
            let (g0, g1) = (scratch.gap[i], scratch.gap[i + 1]);
            if !(g0.min(g1) < SCREEN_GAP) {
                continue;
            }
            for j in i * STRIP_DIVISIONS..=(i + 1) * STRIP_DIVISIONS {
                if last.is_some_and(|(l, _)| l >= j) {
                    continue;
                }
                // A gap between screened cells: the run (if any) ends there.
                if last.is_some_and(|(l, _)| l + 1 < j) && in_run {
                    in_run = false;
                }
                let g = gap(j);
                let overlap = g.is_some_and(|g| g < 0.0);
                if overlap {
                    if !in_run {
                        if let Some(p) = pending.filter(|&p| p + 1 == j) {
                            out.extend(describe(p));
                        }
                        in_run = true;
                    }
                    out.extend(describe(j));
                } else {
                    if in_run && g.is_some() {
                        out.extend(describe(j)); // the open node closing the run
                    }
                    in_run = false;
                    pending = g.map(|_| j);
                }
                last = Some((j, g));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{RigidSolver, Track, Wheelset};
    use crate::profiles::Profile;

    fn geometry() -> ContactGeometry {
        ContactGeometry::new(
            &Profile::s1002(),
            &Profile::rail_60e1(),
            Track::default(),
            Wheelset::default(),
        )
        .unwrap()
    }

    #[test]
    fn runs_cover_the_overlap_with_an_open_node_at_each_end() {
        let g = geometry();
        let rigid = RigidSolver::new(&g).solve(0.0, 0.0).unwrap();
        let pose = Pose {
            vertical: rigid.pose.vertical - 50e-6,
            ..rigid.pose
        };
        let (mut scratch, mut out) = (GapScratch::new(), Vec::new());
        for side in Side::BOTH {
            g.strips(&pose, side, &mut scratch, &mut out).unwrap();
            assert!(out.len() > 10, "{} nodes", out.len());
            assert!(out.first().unwrap().point.gap >= 0.0);
            assert!(out.last().unwrap().point.gap >= 0.0);
            for w in out.windows(2) {
                assert_eq!(w[1].index, w[0].index + 1, "one run on the tread");
                let dy = w[1].point.wheel_y - w[0].point.wheel_y;
                assert!((dy - g.strip_step(side)).abs() < 1e-12);
            }
            let inner = &out[1..out.len() - 1];
            assert!(inner.iter().all(|s| s.point.gap < 0.0));
            // Every overlapping node of a fine brute-force scan is in the run.
            let deepest = inner.iter().map(|s| s.point.gap).fold(0.0, f64::min);
            let mut minima = Vec::new();
            g.gap_minima(&pose, side, &mut scratch, &mut minima).unwrap();
            assert!((deepest - minima[0].gap).abs() < 2e-7, "{deepest} vs {}", minima[0].gap);
        }
    }

    #[test]
    fn nothing_when_the_wheelset_is_lifted() {
        let g = geometry();
        let rigid = RigidSolver::new(&g).solve(0.003, 0.0).unwrap();
        let pose = Pose {
            vertical: rigid.pose.vertical + 1e-5,
            ..rigid.pose
        };
        let (mut scratch, mut out) = (GapScratch::new(), Vec::new());
        g.strips(&pose, Side::Left, &mut scratch, &mut out).unwrap();
        assert!(out.is_empty());
    }
}
