//! Contact regime of a wheel: tread, flange, two-point, climbing or beyond the profile.
//!
//! Definitions (from the contact angle δ of [`super::gap`] and the profiles' domains):
//! * **beyond the profile**: no contact, the contact within [`EDGE`] of an end of the
//!   wheel's or the rail's profile domain, or on the flange tip (within 1 mm of its
//!   highest point, or past it): the wheel rides on the last of its tread-side profile,
//!   i.e. it has derailed;
//! * **climbing**: a contact past the steepest point of the flange towards its tip. Nadal's criterion (Nadal 1908; EN 14363 uses it as the
//!   flange-climbing limit) bounds `Y/Q ≤ (tan δ − μ)/(1 + μ tan δ)`, largest at the
//!   steepest flange angle; past that point δ falls as the wheel rises, the limit falls
//!   with it, and nothing stops the climb;
//! * **two-point**: a second gap minimum within [`TWO_POINT_GAP`] of the deepest one
//!   (rigid geometry: both touch; elastic contact: both carry load);
//! * **flange**: the (single) contact steeper than [`FLANGE_ANGLE`];
//! * **tread** otherwise.

use super::gap::GapMinimum;
use super::setup::{ContactGeometry, Side};

/// Contact angle (rad) above which a contact is on the flange: 45°, the gauge-face
/// threshold of the curving crate (a contact steeper than the friction cone of any
/// service μ ≤ 1 pushes the wheel sideways more than it carries it).
pub const FLANGE_ANGLE: f64 = std::f64::consts::FRAC_PI_4;

/// Distance (m) from a profile end within which a contact is beyond the profile.
pub const EDGE: f64 = 0.5e-3;

/// Gap (m) within which a second minimum makes a two-point contact: 50 µm, below the
/// Hertzian approach of a nominal wheel load (≈ 60–90 µm at 50–80 kN on S1002/60E1), so
/// an elastic solve loads it.
pub const TWO_POINT_GAP: f64 = 50e-6;

/// Contact regime of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Regime {
    Tread = 0,
    Flange = 1,
    TwoPoint = 2,
    Climbing = 3,
    BeyondProfile = 4,
}

impl Regime {
    /// Every regime, in discriminant order.
    pub const ALL: [Regime; 5] = [
        Regime::Tread,
        Regime::Flange,
        Regime::TwoPoint,
        Regime::Climbing,
        Regime::BeyondProfile,
    ];

    /// `"tread"`, `"flange"`, `"two-point"`, `"climbing"`, `"beyond the profile"`.
    pub fn name(self) -> &'static str {
        match self {
            Regime::Tread => "tread",
            Regime::Flange => "flange",
            Regime::TwoPoint => "two-point",
            Regime::Climbing => "climbing",
            Regime::BeyondProfile => "beyond the profile",
        }
    }
}

/// The steepest point of a wheel's flange.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlangeFlank {
    /// Wheel coordinate (m) of the flange tip (largest radius).
    pub tip_y: f64,
    /// Wheel coordinate (m) of the steepest point nearest the tip (within 0.5° of the
    /// steepest angle: S1002's flank is straight at 70°, its tip-side end counts).
    pub steepest_y: f64,
    /// Steepest flange angle (rad) relative to the axle, the angle of Nadal's limit.
    pub angle: f64,
}

/// Nadal's flange-climbing limit `(tan δ − μ)/(1 + μ tan δ)` of `Y/Q`.
pub fn nadal_limit(flange_angle: f64, friction: f64) -> f64 {
    let t = flange_angle.tan();
    (t - friction) / (1.0 + friction * t)
}

impl ContactGeometry {
    /// The flange flank of the wheel on `side`, from its profile sampled every 0.05 mm.
    pub fn flange_flank(&self, side: Side) -> FlangeFlank {
        let w = &self.wheels[side.index()];
        let (lo, hi) = w.domain();
        let n = ((hi - lo) / 5e-5) as usize;
        let pts: Vec<(f64, f64, f64)> = (0..=n)
            .filter_map(|i| {
                let y = lo + (hi - lo) * i as f64 / n as f64;
                w.eval(y).map(|e| (y, e.z, e.dz))
            })
            .collect();
        let tip =
            pts.iter().copied().fold(
                (lo, f64::NEG_INFINITY, 0.0),
                |a, p| if p.1 > a.1 { p } else { a },
            );
        // Slope rising towards the tip, on the tread side of the tip only.
        let towards = |p: &(f64, f64, f64)| p.2 * (tip.0 - p.0).signum();
        let tread_side = |p: &&(f64, f64, f64)| (p.0 - tip.0) * (hi + lo - 2.0 * tip.0) > 0.0;
        let steepest = pts
            .iter()
            .filter(tread_side)
            .map(towards)
            .fold(0.0, f64::max);
        let angle = steepest.atan();
        let limit = (angle - 0.5f64.to_radians()).tan();
        let steepest_y = pts
            .iter()
            .filter(tread_side)
            .filter(|p| towards(p) >= limit)
            .min_by(|a, b| (a.0 - tip.0).abs().total_cmp(&(b.0 - tip.0).abs()))
            .map_or(tip.0, |p| p.0);
        FlangeFlank {
            tip_y: tip.0,
            steepest_y,
            angle,
        }
    }

    /// Regime of the wheel on `side` from its gap minima (`contacts`, deepest first, as
    /// [`ContactGeometry::gap_minima`] or a rigid solution gives them).
    pub fn regime(&self, side: Side, contacts: &[GapMinimum]) -> Regime {
        let Some(main) = contacts.first() else {
            return Regime::BeyondProfile;
        };
        let near_end = |(lo, hi): (f64, f64), y: f64| y < lo + EDGE || y > hi - EDGE;
        let k = side.index();
        if near_end(self.wheels[k].domain(), main.wheel_y)
            || near_end(self.rails[k].domain(), main.rail_y)
        {
            return Regime::BeyondProfile;
        }
        let flank = self.flange_flank(side);
        // On the flange tip (within `EDGE` + 0.5 mm of it) or past it: derailed.
        if (main.wheel_y - flank.tip_y) * (flank.steepest_y - flank.tip_y).signum() < 1e-3 {
            return Regime::BeyondProfile;
        }
        // Anywhere between the steepest point and the tip (the angle falls to 0 there).
        let past_steepest = |m: &GapMinimum| {
            (m.wheel_y - flank.steepest_y) * (flank.tip_y - flank.steepest_y) > 0.0
        };
        let touching: Vec<&GapMinimum> = contacts
            .iter()
            .filter(|m| m.gap <= main.gap + TWO_POINT_GAP)
            .collect();
        if touching.iter().any(|m| past_steepest(m)) {
            Regime::Climbing
        } else if touching.len() > 1 {
            Regime::TwoPoint
        } else if main.contact_angle > FLANGE_ANGLE {
            Regime::Flange
        } else {
            Regime::Tread
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::RigidSolver;

    fn geometry() -> ContactGeometry {
        crate::geometry::setup::s1002_on_60e1()
    }

    /// S1002's flange flank is 70° (EN 13715), its tip ~28 mm above the tread datum on the
    /// flange side; Nadal at 70°, μ = 0.35 is 1.22 (closed form).
    #[test]
    fn s1002_flank_is_seventy_degrees() {
        let f = geometry().flange_flank(Side::Right);
        assert!(
            (f.angle.to_degrees() - 70.0).abs() < 0.2,
            "{}",
            f.angle.to_degrees()
        );
        assert!(f.tip_y < f.steepest_y && f.steepest_y < -0.026, "{f:?}");
        let n = nadal_limit(70f64.to_radians(), 0.35);
        assert!((n - 1.2224).abs() < 1e-3, "{n}");
    }

    /// Along the rigid table of S1002/60E1 (shift every 0.1 mm) the right wheel goes from
    /// the tread (including the tread/tread and tread/flange-root two-point contacts, all
    /// below 45°) to the flange, climbing and beyond the profile, in that order and never
    /// back. The flange touches at 70° at 6–7 mm (S1002 on 60E1 at 1435 mm gauge and
    /// 1360 mm back-to-back: flange clearance ≈ 6.5 mm, Manchester benchmark), and a
    /// rigid wheelset pushed further climbs at once: its contact runs past the 70° flank.
    #[test]
    fn regimes_follow_the_shift() {
        let g = geometry();
        let mut solver = RigidSolver::new(&g);
        let mut last = 0;
        let mut seen = [None; 4];
        for i in 0..=700 {
            let shift = i as f64 * 1e-4;
            let Ok(c) = solver.solve(shift, 0.0) else {
                break;
            };
            let m = &c.contacts[1];
            let steep = m
                .iter()
                .any(|x| x.gap <= m[0].gap + TWO_POINT_GAP && x.contact_angle > FLANGE_ANGLE);
            let r = g.regime(Side::Right, m);
            let order = match r {
                Regime::Tread => 0,
                Regime::TwoPoint if !steep => 0,
                Regime::TwoPoint | Regime::Flange => 1,
                Regime::Climbing => 2,
                Regime::BeyondProfile => 3,
            };
            assert!(order >= last, "{shift}: {r:?} after {last}");
            last = order;
            seen[order].get_or_insert(shift);
        }
        let s = seen.map(|x| x.unwrap_or(f64::NAN));
        assert!(s[0] == 0.0, "{s:?}");
        assert!(s[1] > 6e-3 && s[1] < 7e-3, "flange onset {s:?}");
        assert!(s[2] > s[1] && s[2] < s[1] + 0.5e-3, "{s:?}");
        // S1002's tip lies ~27 mm outboard of the flank: beyond it from ~45 mm of shift.
        assert!(s[3] > 0.03 && s[3] < 0.06, "{s:?}");
    }
}
