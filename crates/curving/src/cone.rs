//! Analytic stand-in geometry: two-cone wheels (tread cone + flange cone) on rails reduced
//! to two knife edges (crown and gauge corner).
//!
//! The real profiles are in [`crate::profile_geometry`]; this model exists for the
//! closed-form validations (conical wheels) and is selectable with
//! `GeometryModel::TwoCone`.
//!
//! Wheel profile (local `u` from the tread datum, positive towards the field side):
//! `r(u) = r0 - λu` on the tread (`u ≥ -u_r`), and on the flange `r(u) = r0 + λu_r +
//! tan δ_f (-u - u_r)`. The flange root `u_r` is placed so that the flange touches the
//! gauge-corner point when the wheelset is shifted by `flange_clearance` towards that rail.
//! Rail: a crown point at `±l0` (the tread datum at zero shift) and a gauge-corner point
//! `corner_offset` towards the track centre and `corner_drop` below the crown. The rail
//! inclination is not represented.

use crate::wheelrail::{ContactGeometry, Curvatures, GeometryPoint, WheelsetPose};
use contact::error::{non_negative, positive};
use contact::{Error, Result};

/// Parameters of the two-cone geometry (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoConeParams {
    /// Tread conicity `λ`.
    pub conicity: f64,
    /// Flange angle `δ_f` (rad); `None`-like behaviour with `flange_clearance = inf`.
    pub flange_angle: f64,
    /// Lateral shift at which the flange touches (m); `f64::INFINITY` for flangeless.
    pub flange_clearance: f64,
    /// Half distance between the nominal contact points `l0` (m).
    pub half_distance: f64,
    /// Transverse radius of the rail crown (m), for the Hertz patch.
    pub crown_radius: f64,
    /// Lateral distance of the gauge corner from the crown, towards the track centre (m).
    pub corner_offset: f64,
    /// Depth of the gauge corner below the crown (m).
    pub corner_drop: f64,
    /// Transverse radius of the gauge corner (m).
    pub corner_radius: f64,
}

impl Default for TwoConeParams {
    /// Plausible values for a new S1002-like wheel on a 60E1-like rail: these are not the
    /// real profiles (their equivalent conicity varies with the shift).
    fn default() -> Self {
        TwoConeParams {
            conicity: 0.05,
            flange_angle: 70f64.to_radians(),
            flange_clearance: 0.006,
            half_distance: 0.75,
            crown_radius: 0.3,
            corner_offset: 0.030,
            corner_drop: 0.010,
            corner_radius: 0.013,
        }
    }
}

/// The two-cone geometry of one wheelset.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoCone {
    p: TwoConeParams,
    r0: f64,
    /// Flange root distance `u_r` from the datum (m); infinite when flangeless.
    root: f64,
}

impl TwoCone {
    pub fn new(p: TwoConeParams, nominal_radius: f64) -> Result<TwoCone> {
        positive("nominal_radius", nominal_radius)?;
        non_negative("conicity", p.conicity)?;
        positive("half_distance", p.half_distance)?;
        positive("crown_radius", p.crown_radius)?;
        let root = if p.flange_clearance.is_infinite() {
            f64::INFINITY
        } else {
            positive("flange_clearance", p.flange_clearance)?;
            positive("corner_offset", p.corner_offset)?;
            non_negative("corner_drop", p.corner_drop)?;
            positive("corner_radius", p.corner_radius)?;
            let tf = p.flange_angle.tan();
            if !(p.flange_angle > p.conicity.atan() && p.flange_angle < 89f64.to_radians()) {
                return Err(Error::input(
                    "flange_angle",
                    "must lie between atan(conicity) and 89°",
                ));
            }
            let root =
                (tf * (p.corner_offset + p.flange_clearance) - p.corner_drop) / (tf - p.conicity);
            if !(root > 0.0 && root < p.corner_offset + p.flange_clearance) {
                return Err(Error::input(
                    "flange_clearance",
                    "incompatible with corner_offset/corner_drop (flange root outside the wheel)",
                ));
            }
            root
        };
        Ok(TwoCone {
            p,
            r0: nominal_radius,
            root,
        })
    }

    /// Radius and slope `dr/du` of the wheel at local coordinate `u`.
    fn radius(&self, u: f64) -> (f64, f64) {
        if u >= -self.root {
            (self.r0 - self.p.conicity * u, -self.p.conicity)
        } else {
            let tf = self.p.flange_angle.tan();
            (
                self.r0 + self.p.conicity * self.root + tf * (-u - self.root),
                -tf,
            )
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn point(
        &self,
        side: usize,
        pose: &WheelsetPose,
        rail: [f64; 2],
        rail_y: f64,
        rail_radius: f64,
    ) -> GeometryPoint {
        let sigma = if side == 0 { 1.0 } else { -1.0 };
        let (sp, cp) = pose.roll.sin_cos();
        let dy = rail[0] - pose.y;
        let dz = rail[1] - (self.r0 + pose.z);
        // Rail point in wheelset axes: along the axle and below it.
        let s = dy * cp + dz * sp;
        let below = dy * sp - dz * cp;
        let u = sigma * s - self.p.half_distance;
        let (r, slope) = self.radius(u);
        let gamma = (-slope).atan();
        GeometryPoint {
            side,
            gap: (below - r) * gamma.cos(),
            contact_angle: sigma * gamma + pose.roll,
            rolling_radius: r,
            // The wheel's contact point lies in its (yawed) plane, `s` along the axle.
            position: [-s * pose.yaw.sin(), rail[0], rail[1]],
            wheel_y: u,
            rail_y,
            curvatures: Curvatures {
                wheel_long: gamma.cos() / r,
                wheel_lat: 0.0,
                rail_long: 0.0,
                rail_lat: 1.0 / rail_radius,
            },
        }
    }
}

impl ContactGeometry for TwoCone {
    fn points(&self, pose: &WheelsetPose, out: &mut Vec<GeometryPoint>) -> Result<()> {
        for side in 0..2 {
            let sigma = if side == 0 { 1.0 } else { -1.0 };
            let l0 = self.p.half_distance;
            out.push(self.point(side, pose, [sigma * l0, 0.0], 0.0, self.p.crown_radius));
            if self.root.is_finite() {
                let c = [sigma * (l0 - self.p.corner_offset), -self.p.corner_drop];
                out.push(self.point(side, pose, c, -self.p.corner_offset, self.p.corner_radius));
            }
        }
        Ok(())
    }

    fn nominal_radius(&self) -> f64 {
        self.r0
    }
}
