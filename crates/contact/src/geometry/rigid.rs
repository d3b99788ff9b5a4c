//! The rigid contact solution: roll and vertical position such that both wheels touch.
//!
//! With the vertical gap the problem is two equations `g_L(z, φ) = g_R(z, φ) = 0` on the
//! global gap minima. Newton's method uses the envelope theorem: at a minimum the gap's
//! derivative with respect to a pose parameter is that of the wheel point held fixed on
//! the wheel (`∂P/∂z = e_z`, `∂P/∂φ = e_1 × (P − O)`). Each minimum is tracked by a local
//! Brent search; a final scan at the solution lists all minima and, if one that was not
//! tracked penetrates, the solve restarts on it (a contact-point jump).

use super::gap::{Frame, GapMinimum, GapScratch, Pose};
use super::setup::{ContactGeometry, SCAN_STEP, Side};
use crate::error::finite;
use crate::{Error, Result};

/// The rigid solution at one lateral shift.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RigidContact {
    /// Lateral shift (m, positive towards the right rail).
    pub lateral_shift: f64,
    /// The solved pose (roll, vertical; lateral = -shift; yaw as given).
    pub pose: Pose,
    /// Gap minima `[left, right]`, deepest first: index 0 is the contact (gap 0), the rest
    /// are further local minima (gap > 0 up to the tolerance), e.g. a flange about to touch.
    pub contacts: [Vec<GapMinimum>; 2],
}

impl RigidContact {
    /// Rolling-radius difference `r_right - r_left` of the main contacts (m): positive
    /// for a positive (rightward) shift on conical treads.
    /// NaN for a default (unsolved) value.
    pub fn delta_r(&self) -> f64 {
        match (self.contacts[0].first(), self.contacts[1].first()) {
            (Some(l), Some(r)) => r.rolling_radius - l.rolling_radius,
            _ => f64::NAN,
        }
    }
}

/// Convergence tolerance on both gaps (m).
const TOL: f64 = 1e-10;
/// Penetration of an untracked minimum that triggers a restart on it (m).
const JUMP: f64 = 1e-8;

/// Solves shift after shift, warm-starting from the previous solution.
#[derive(Debug, Clone)]
pub struct RigidSolver<'a> {
    geom: &'a ContactGeometry,
    scratch: GapScratch,
    /// Previous solution and its tracked wheel coordinates.
    warm: Option<(Pose, [f64; 2])>,
    max_gap: f64,
}

/// Default of [`RigidSolver::with_max_gap`]: minima up to 1 mm of gap are reported.
pub const DEFAULT_MAX_GAP: f64 = 1e-3;

impl<'a> RigidSolver<'a> {
    pub fn new(geom: &'a ContactGeometry) -> Self {
        RigidSolver {
            geom,
            scratch: GapScratch::new(),
            warm: None,
            max_gap: DEFAULT_MAX_GAP,
        }
    }

    /// Report the local gap minima with `gap <= max_gap` (m) besides the contact; all
    /// minima with `f64::INFINITY`.
    pub fn with_max_gap(mut self, max_gap: f64) -> Result<Self> {
        crate::error::non_negative(
            "max_gap",
            if max_gap == f64::INFINITY {
                0.0
            } else {
                max_gap
            },
        )?;
        self.max_gap = max_gap;
        Ok(self)
    }

    /// Solve at `lateral_shift` (m, towards the right rail) and `yaw` (rad).
    pub fn solve(&mut self, lateral_shift: f64, yaw: f64) -> Result<RigidContact> {
        let mut out = RigidContact::default();
        self.solve_into(lateral_shift, yaw, &mut out)?;
        Ok(out)
    }

    /// As [`RigidSolver::solve`], reusing `out`'s storage.
    pub fn solve_into(
        &mut self,
        lateral_shift: f64,
        yaw: f64,
        out: &mut RigidContact,
    ) -> Result<()> {
        finite("lateral_shift", lateral_shift)?;
        finite("yaw", yaw)?;
        if let Some((w, tracked)) = self.warm {
            // A warm start from a distant shift can bracket the wrong minima: retry cold.
            if self
                .attempt(lateral_shift, yaw, w, Some(tracked), out)
                .is_ok()
            {
                return Ok(());
            }
        }
        self.attempt(lateral_shift, yaw, Pose::default(), None, out)
    }

    fn attempt(
        &mut self,
        lateral_shift: f64,
        yaw: f64,
        w: Pose,
        warm_tracked: Option<[f64; 2]>,
        out: &mut RigidContact,
    ) -> Result<()> {
        let g = self.geom;
        let mut pose = Pose {
            lateral: -lateral_shift,
            vertical: w.vertical,
            roll: w.roll,
            yaw,
        };
        let mut frame = Frame::new(g, &pose);
        let mut tracked = [0.0; 2];
        match warm_tracked {
            // From the previous shift: the Newton loop's tracking follows the contact and
            // the final scan catches any jump.
            Some(t) => tracked = t,
            None => {
                for side in Side::BOTH {
                    let list = &mut out.contacts[side.index()];
                    g.minima_in_frame(&frame, side, f64::INFINITY, &mut self.scratch, list);
                    tracked[side.index()] = list
                        .first()
                        .map(|m| m.wheel_y)
                        .ok_or_else(|| no_contact(side, &pose))?;
                }
            }
        }
        let mut residual = f64::INFINITY;
        for _restart in 0..6 {
            let mut converged = false;
            for _ in 0..40 {
                let mut m = [GapMinimum::default(); 2];
                for side in Side::BOTH {
                    let k = side.index();
                    m[k] = self
                        .track(&frame, side, tracked[k])
                        .ok_or_else(|| no_contact(side, &pose))?;
                    tracked[k] = m[k].wheel_y;
                }
                residual = m[0].gap.abs().max(m[1].gap.abs());
                if residual < TOL {
                    converged = true;
                    break;
                }
                let (a, b) = (
                    self.jacobian_row(&frame, Side::Left, &m[0]),
                    self.jacobian_row(&frame, Side::Right, &m[1]),
                );
                let det = a[0] * b[1] - a[1] * b[0];
                if !(det.abs() > 1e-12) {
                    break;
                }
                let dz = (-m[0].gap * b[1] + m[1].gap * a[1]) / det;
                let dphi = (-m[1].gap * a[0] + m[0].gap * b[0]) / det;
                pose.vertical += dz.clamp(-0.005, 0.005);
                pose.roll += dphi.clamp(-0.01, 0.01);
                frame = Frame::new(g, &pose);
            }
            if !converged {
                break;
            }
            // Full scan at the solution: every minimum, and a check for a jump.
            let mut jumped = false;
            for side in Side::BOTH {
                let k = side.index();
                let list = &mut out.contacts[k];
                g.minima_in_frame(&frame, side, self.max_gap, &mut self.scratch, list);
                if let Some(deepest) = list.first() {
                    if deepest.gap < -JUMP && (deepest.wheel_y - tracked[k]).abs() > SCAN_STEP {
                        tracked[k] = deepest.wheel_y;
                        jumped = true;
                    }
                }
                // The tracked contact must head the list even if the scan merged it.
                let t = tracked[k];
                if !list.iter().any(|m| (m.wheel_y - t).abs() < 1e-7) {
                    if let Some(mt) = self.track(&frame, side, t) {
                        list.insert(0, mt);
                        list.truncate(super::gap::MAX_MINIMA);
                    }
                }
                list.sort_by(|a, b| a.gap.total_cmp(&b.gap));
            }
            if let Some(side) = Side::BOTH
                .into_iter()
                .find(|s| out.contacts[s.index()].is_empty())
            {
                return Err(no_contact(side, &pose));
            }
            if !jumped {
                out.lateral_shift = lateral_shift;
                out.pose = pose;
                self.warm = Some((pose, tracked));
                return Ok(());
            }
        }
        self.warm = None;
        Err(Error::Convergence {
            what: "rigid wheelset contact (roll and vertical position)".into(),
            iterations: 40,
            residual,
            detail: format!("lateral_shift {lateral_shift} m, yaw {yaw} rad"),
        })
    }

    /// Refine the minimum near wheel coordinate `y`, following it if it leaves the bracket.
    fn track(&self, frame: &Frame, side: Side, mut y: f64) -> Option<GapMinimum> {
        let half = 2.0 * SCAN_STEP;
        let (lo, hi) = self.geom.wheels[side.index()].domain();
        for _ in 0..20 {
            let (a, b) = ((y - half).max(lo + 1e-7), (y + half).min(hi - 1e-7));
            let m = self.geom.refine(frame, side, a, b)?;
            let at_edge = (m.wheel_y - a).abs() < 1e-6 && a > lo + 2e-7
                || (b - m.wheel_y).abs() < 1e-6 && b < hi - 2e-7;
            if !at_edge {
                return Some(m);
            }
            y = m.wheel_y;
        }
        None
    }

    /// `[∂g/∂z, ∂g/∂φ]` at a minimum, by the envelope theorem.
    fn jacobian_row(&self, f: &Frame, side: Side, m: &GapMinimum) -> [f64; 2] {
        let d = self.geom.gradient_in_frame(f, side, m);
        [d[1], d[2]]
    }
}

fn no_contact(side: Side, pose: &Pose) -> Error {
    Error::input(
        "lateral_shift",
        format!(
            "the {} wheel is off its rail at lateral {} m",
            side.name(),
            -pose.lateral
        ),
    )
}

/// Rigid solutions for every shift (m) at yaw `yaw(shift)` (rad), warm-started in order.
pub fn table(
    geom: &ContactGeometry,
    shifts: &[f64],
    yaw: impl Fn(f64) -> f64,
) -> Result<Vec<RigidContact>> {
    let mut solver = RigidSolver::new(geom);
    shifts.iter().map(|&s| solver.solve(s, yaw(s))).collect()
}
