//! The gap on a grid fixed in the wheel's profile coordinate: the strips of strip-wise
//! contact (`contact::mechanics::strips`).
//!
//! The nodes are the wheel's scan grid ([`SCAN_STEP`](super::setup::SCAN_STEP)) subdivided [`STRIP_DIVISIONS`]
//! times, so a node is the same wheel slice in every pose and the strip loads vary
//! continuously with the pose. Only nodes that can overlap are evaluated: a scan cell is
//! refined when the lower of its ends is within reach of zero, `min(g_i, g_{i+1}) <
//! SCREEN_FACTOR · max|Δ²g| + SCREEN_GAP` with `Δ²g` the second differences of the scan
//! around the cell. Between two scan nodes the gap dips at most `h² max|g''|/8 ≈ Δ²g/8`
//! below its chord; the factor 4 on that covers a curvature that changes within the
//! stencil (a profile's arc junction), the floor 5 µm rounding. So every overlapping strip
//! is found, and which cells are refined does not change the loads.

use super::gap::{Frame, GapMinimum, GapScratch, Pose};
use super::setup::{ContactGeometry, Side};
use crate::Result;

/// Strip nodes per scan cell: strips `SCAN_STEP / 4 = 0.25 mm` wide in the wheel's
/// lateral coordinate (0.73 mm of surface on a 70° flange).
pub const STRIP_DIVISIONS: usize = 4;

/// Floor of the refinement threshold (m), see the module doc.
pub const SCREEN_GAP: f64 = 5e-6;

/// Safety factor on the dip bound `Δ²g/8` (0.5 = 4 × 1/8), see the module doc.
pub const SCREEN_FACTOR: f64 = 0.5;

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
        // Each node of the refined cells is described once (runs span cells); the open
        // node before a run is kept until the run starts.
        let mut last: Option<usize> = None;
        let mut pending: Option<StripNode> = None;
        let mut in_run = false;
        let g = &scratch.gap;
        // |Δ²g| at scan node k (infinite next to the rail's ends: refine there).
        let d2 = |k: usize| {
            if k == 0 || k + 1 >= n {
                return 0.0;
            }
            let v = (g[k - 1] - 2.0 * g[k] + g[k + 1]).abs();
            if v.is_nan() { f64::INFINITY } else { v }
        };
        for i in 0..n.saturating_sub(1) {
            let low = g[i].min(g[i + 1]);
            if !(low < 1e-3) {
                continue; // farther than any dip (Δ²g/8 < 1 mm for any profile pair)
            }
            let reach = (i.saturating_sub(1)..=(i + 2).min(n - 1))
                .map(d2)
                .fold(0.0, f64::max);
            if !(low < SCREEN_FACTOR * reach + SCREEN_GAP) {
                continue;
            }
            for j in i * STRIP_DIVISIONS..=(i + 1) * STRIP_DIVISIONS {
                if last.is_some_and(|l| l >= j) {
                    continue;
                }
                if last.is_some_and(|l| l + 1 < j) {
                    // A gap between refined cells: no run continues across it.
                    (in_run, pending) = (false, None);
                }
                last = Some(j);
                let node = self
                    .describe(&f, side, node_y(j))
                    .map(|point| StripNode { index: j, point });
                match node {
                    Some(nd) if nd.point.gap < 0.0 => {
                        if !in_run {
                            out.extend(pending.take().filter(|p| p.index + 1 == j));
                            in_run = true;
                        }
                        out.push(nd);
                    }
                    Some(nd) => {
                        if in_run {
                            out.push(nd); // the open node closing the run
                        }
                        (in_run, pending) = (false, Some(nd));
                    }
                    None => (in_run, pending) = (false, None),
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::RigidSolver;

    fn geometry() -> ContactGeometry {
        crate::geometry::setup::s1002_on_60e1()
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
            g.gap_minima(&pose, side, &mut scratch, &mut minima)
                .unwrap();
            assert!(
                (deepest - minima[0].gap).abs() < 2e-7,
                "{deepest} vs {}",
                minima[0].gap
            );
        }
    }

    #[test]
    fn screening_finds_every_overlapping_strip() {
        // Against every strip of the profile (no screening): the same overlapping nodes,
        // tread to flange (0–9 mm of shift), yawed both ways, lowered 5 µm to 0.15 mm.
        let g = geometry();
        let (mut scratch, mut out) = (GapScratch::new(), Vec::new());
        let mut checked = 0;
        for shift in (0..=36).map(|i| i as f64 * 0.25e-3) {
            for yaw in [-6e-3, 0.0, 6e-3] {
                let rigid = RigidSolver::new(&g).solve(shift, yaw).unwrap();
                for dz in [5e-6, 4e-5, 1.5e-4] {
                    let pose = Pose {
                        vertical: rigid.pose.vertical - dz,
                        ..rigid.pose
                    };
                    for side in Side::BOTH {
                        g.strips(&pose, side, &mut scratch, &mut out).unwrap();
                        let found: Vec<usize> = out
                            .iter()
                            .filter(|s| s.point.gap < 0.0)
                            .map(|s| s.index)
                            .collect();
                        let y = &g.grid[side.index()].y;
                        let all = (y.len() - 1) * STRIP_DIVISIONS + 1;
                        let h = g.strip_step(side);
                        let brute: Vec<usize> = (0..all)
                            .filter(|&j| {
                                g.gap_at(&pose, side, y[0] + j as f64 * h)
                                    .is_some_and(|m| m.gap < 0.0)
                            })
                            .collect();
                        assert_eq!(found, brute, "shift {shift} yaw {yaw} dz {dz} {side:?}");
                        checked += brute.len();
                    }
                }
            }
        }
        assert!(checked > 10_000, "{checked}");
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
