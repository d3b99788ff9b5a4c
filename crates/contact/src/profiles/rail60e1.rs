//! Analytic 60E1 (UIC60) rail head, EN 13674-1: crown R300, then R80, the R13 gauge
//! corner and the 1:20 flank, symmetric about the head centreline.
//!
//! The drawing gives the radii, the 1:20 flank and the widths of the arc transitions
//! (20.456 mm for the R300 crown, 52.053 mm between the R80/R13 tangent points); the arc
//! centres follow from tangency. The R13/flank tangent point then falls at a head width of
//! 72.0 mm, the standard's head width, which the tests check as a consequence.

/// Crown radius, R80 and R13 corner radii (m).
pub const R_CROWN: f64 = 0.300;
pub const R_SIDE: f64 = 0.080;
pub const R_CORNER: f64 = 0.013;
/// Half widths of the R300/R80 and R80/R13 tangent points (m).
pub const Y_CROWN: f64 = 0.020456 / 2.0;
pub const Y_SIDE: f64 = 0.052053 / 2.0;
/// Flank inclination (horizontal over vertical).
pub const FLANK: f64 = 1.0 / 20.0;
/// Depth below the crown where the profile stops (m): the flank continues to the head
/// underside, which no wheel reaches.
pub const DEPTH: f64 = 0.035;

/// The arc centres and the flank tangent point, derived once from tangency.
#[derive(Debug, Clone, Copy)]
pub struct Rail60E1 {
    c80: (f64, f64),
    c13: (f64, f64),
    /// R13/flank tangent point (half head width, height).
    t3: (f64, f64),
    /// Half width of the profile at [`DEPTH`].
    y_end: f64,
}

impl Default for Rail60E1 {
    fn default() -> Self {
        Self::new()
    }
}

impl Rail60E1 {
    pub fn new() -> Self {
        // R300 centre at (0, -R300); the R80 centre lies on the normal at the tangent point.
        let z1 = (R_CROWN * R_CROWN - Y_CROWN * Y_CROWN).sqrt() - R_CROWN;
        let k = (R_CROWN - R_SIDE) / R_CROWN;
        let c80 = (Y_CROWN * k, -R_CROWN + (z1 + R_CROWN) * k);
        let dz = (R_SIDE * R_SIDE - (Y_SIDE - c80.0).powi(2)).sqrt();
        let t2 = (Y_SIDE, c80.1 + dz);
        let k = (R_SIDE - R_CORNER) / R_SIDE;
        let c13 = (c80.0 + (t2.0 - c80.0) * k, c80.1 + (t2.1 - c80.1) * k);
        // The flank y = t3.y + (t3.z - z) * FLANK has outward normal (1, FLANK)/|.|.
        let g = FLANK.atan();
        let t3 = (c13.0 + R_CORNER * g.cos(), c13.1 + R_CORNER * g.sin());
        let y_end = t3.0 + (t3.1 + DEPTH) * FLANK;
        Rail60E1 {
            c80,
            c13,
            t3,
            y_end,
        }
    }

    /// Half width of the domain (m).
    pub fn half_width(&self) -> f64 {
        self.y_end
    }

    /// Head width at the R13/flank tangent point (m).
    pub fn head_width(&self) -> f64 {
        2.0 * self.t3.0
    }

    /// Transition abscissae |y| (m): R300/R80, R80/R13, R13/flank.
    pub fn transitions(&self) -> [f64; 3] {
        [Y_CROWN, Y_SIDE, self.t3.0]
    }

    /// Height only (the scan of the gap search needs no derivatives).
    #[inline]
    pub fn height(&self, y: f64) -> Option<f64> {
        let a = y.abs();
        if !(a <= self.y_end) {
            return None;
        }
        let arc = |c: (f64, f64), r: f64| c.1 + (r * r - (a - c.0) * (a - c.0)).max(0.0).sqrt();
        Some(if a <= Y_CROWN {
            arc((0.0, -R_CROWN), R_CROWN)
        } else if a <= Y_SIDE {
            arc(self.c80, R_SIDE)
        } else if a <= self.t3.0 {
            arc(self.c13, R_CORNER)
        } else {
            self.t3.1 - (a - self.t3.0) / FLANK
        })
    }

    /// `(height, slope, d2height/dy2)` at `y`, or `None` outside the domain.
    pub fn eval(&self, y: f64) -> Option<(f64, f64, f64)> {
        let a = y.abs();
        if !(a <= self.y_end) {
            return None;
        }
        let upper = |c: (f64, f64), r: f64| {
            let d = a - c.0;
            let q = (r * r - d * d).max(0.0).sqrt();
            (c.1 + q, -d / q, -r * r / (q * q * q))
        };
        let (h, dh, ddh) = if a <= Y_CROWN {
            upper((0.0, -R_CROWN), R_CROWN)
        } else if a <= Y_SIDE {
            upper(self.c80, R_SIDE)
        } else if a <= self.t3.0 {
            upper(self.c13, R_CORNER)
        } else {
            (self.t3.1 - (a - self.t3.0) / FLANK, -1.0 / FLANK, 0.0)
        };
        // Even function: the slope changes sign with y.
        Some((h, dh * y.signum(), ddh))
    }
}
