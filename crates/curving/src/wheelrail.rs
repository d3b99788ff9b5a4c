//! The wheel/rail contact boundary of the curving solver.
//!
//! The solver only needs [`WheelRailContact`]: for a wheelset pose in its local track
//! frame and the kinematics of the curve, the contact patches and the resultant force and
//! moment on the wheelset. [`ProfileContact`] builds it from three pluggable parts, so the
//! S1002/60E1 geometry ([`crate::profile_geometry`]) and the laws of `contact::mechanics`
//! ([`crate::laws`]) plug in through small adapters:
//! * [`ContactGeometry`]: pose → candidate contact points (local minima of the gap);
//! * [`NormalLaw`]: penetration and curvatures → normal force and semi-axes;
//! * [`CreepLaw`]: patch and creepages → `Fx, Fy, Mz`.
//!
//! Frames and signs are those of `contact::frames`: local track frame `x` forward, `y`
//! left, `z` up (canted); contact frame rotated by the contact angle `δ` about `x`,
//! normal into the wheel; forces on the wheel; creepages wheel minus rail.

use crate::track::Track;
use contact::Result;
use std::sync::Arc;

/// Pose of a wheelset in its local track frame; `z` from the nominal axle height `r0`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetPose {
    pub y: f64,
    pub z: f64,
    pub roll: f64,
    pub yaw: f64,
}

/// Curve kinematics seen by one wheelset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Train speed along the track centreline (m/s), `> 0`.
    pub speed: f64,
    /// Signed track curvature (1/m), positive for a left-hand curve.
    pub curvature: f64,
    /// Signed cant angle (rad), see [`Track::cant_angle`].
    pub cant_angle: f64,
    /// Wheelset rotation speed about its axle (rad/s), positive rolling forward.
    pub spin: f64,
}

/// Principal curvatures at a contact point (1/m), positive convex.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Curvatures {
    /// Wheel, in the rolling direction (normal curvature `cos γ / r`).
    pub wheel_long: f64,
    /// Wheel profile, transverse (negative for a concave flange root).
    pub wheel_lat: f64,
    /// Rail, along the track (0 for a straight rail).
    pub rail_long: f64,
    /// Rail profile, transverse.
    pub rail_lat: f64,
}

/// One candidate contact point of the rigid geometry.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GeometryPoint {
    /// 0 = left wheel, 1 = right wheel.
    pub side: usize,
    /// Normal gap (m); negative = interpenetration.
    pub gap: f64,
    /// Contact angle `δ` (rad), rotation about `x` from the track to the contact frame.
    pub contact_angle: f64,
    /// Rolling radius at the point (m).
    pub rolling_radius: f64,
    /// Contact point `[x, y, z]` in the local track frame (origin on the centreline at
    /// rail level).
    pub position: [f64; 3],
    /// Lateral coordinate on the wheel profile (m, per `contact::frames`).
    pub wheel_y: f64,
    /// Lateral coordinate on the rail profile (m).
    pub rail_y: f64,
    pub curvatures: Curvatures,
}

/// Rigid wheel/rail geometry of one wheelset on the track.
pub trait ContactGeometry: Send + Sync {
    /// Append the candidate contact points of both wheels for `pose` to `out`.
    fn points(&self, pose: &WheelsetPose, out: &mut Vec<GeometryPoint>) -> Result<()>;
    /// Nominal rolling radius `r0` (m), the axle height at zero pose.
    fn nominal_radius(&self) -> f64;
    /// The flange flank of the wheels (steepest point and angle), if the geometry knows
    /// one: flange-climbing diagnosis and Nadal's limit.
    fn flange(&self) -> Option<contact::geometry::FlangeFlank> {
        None
    }
}

/// Normal contact of one patch.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NormalPatch {
    /// Normal force (N).
    pub force: f64,
    /// Semi-axis in the rolling direction (m).
    pub a: f64,
    /// Lateral semi-axis (m).
    pub b: f64,
}

/// Normal force from penetration.
pub trait NormalLaw: Send + Sync {
    /// `penetration > 0` (m); returns the patch.
    fn patch(&self, penetration: f64, curvatures: &Curvatures) -> Result<NormalPatch>;
}

/// Everything a creep law needs about one patch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CreepInput {
    pub normal_force: f64,
    pub a: f64,
    pub b: f64,
    pub friction: f64,
    pub xi: f64,
    pub eta: f64,
    /// Spin creepage (1/m).
    pub phi: f64,
}

/// Tangential contact: creepages → `[Fx, Fy, Mz]` on the wheel.
pub trait CreepLaw: Send + Sync {
    fn forces(&self, input: &CreepInput) -> Result<[f64; 3]>;
}

/// A contact patch with its creepages and forces.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Patch {
    pub point: GeometryPoint,
    pub normal_force: f64,
    pub a: f64,
    pub b: f64,
    pub friction: f64,
    pub xi: f64,
    pub eta: f64,
    pub phi: f64,
    pub fx: f64,
    pub fy: f64,
    pub mz: f64,
    /// Contact angle (rad, signed as `point.contact_angle`) of the patch's steepest loaded
    /// part: a strip patch running from the flange root onto the flank reports its mean
    /// normal in `point` and the flank here (flange contact, Nadal's limit); a point
    /// patch reports its own angle.
    pub flank_angle: f64,
    /// Rigid-overlap extents of a strip patch: `[width, length, area]` (m, m, m²), the
    /// width along the wheel profile over the loaded strips, the length `2 max √(d/A)` in
    /// the rolling direction, the area `∫ 2√(d⁺/A) dy`; zeros for a point-contact patch.
    pub overlap: [f64; 3],
}

/// The contact state of one wheelset.
#[derive(Debug, Clone, Default)]
pub struct WheelsetContact {
    /// Loaded patches, left wheel first, each wheel in geometry order.
    pub patches: Vec<Patch>,
    /// Resultant force on the wheelset, local track axes (N).
    pub force: [f64; 3],
    /// Resultant moment about the wheelset centre, local track axes (N m).
    pub moment: [f64; 3],
    /// Moment about the axle (N m), positive accelerating the forward rotation.
    pub axle_moment: f64,
    /// Scratch for the geometry.
    pub scratch: Vec<GeometryPoint>,
}

impl WheelsetContact {
    /// Empty, keeping the allocations.
    pub fn reset(&mut self) {
        self.patches.clear();
        self.scratch.clear();
        self.force = [0.0; 3];
        self.moment = [0.0; 3];
        self.axle_moment = 0.0;
    }
}

/// Wheel/rail contact of one wheelset: what the solver calls.
pub trait WheelRailContact: Send + Sync {
    fn evaluate(
        &self,
        pose: &WheelsetPose,
        kin: &Kinematics,
        track: &Track,
        out: &mut WheelsetContact,
    ) -> Result<()>;
    /// The flange flank of the wheels, if known ([`ContactGeometry::flange`]).
    fn flange(&self) -> Option<contact::geometry::FlangeFlank> {
        None
    }
}

/// [`WheelRailContact`] from a geometry, a normal law and a creep law.
#[derive(Clone)]
pub struct ProfileContact {
    pub geometry: Arc<dyn ContactGeometry>,
    pub normal: Arc<dyn NormalLaw>,
    pub creep: Arc<dyn CreepLaw>,
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Axle direction of a wheelset with `roll` then `yaw` (`Rz(ψ) Rx(φ) ŷ`).
pub fn axle_direction(roll: f64, yaw: f64) -> [f64; 3] {
    let (sp, cp) = roll.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    [-sy * cp, cy * cp, sp]
}

impl WheelRailContact for ProfileContact {
    fn flange(&self) -> Option<contact::geometry::FlangeFlank> {
        self.geometry.flange()
    }

    fn evaluate(
        &self,
        pose: &WheelsetPose,
        kin: &Kinematics,
        track: &Track,
        out: &mut WheelsetContact,
    ) -> Result<()> {
        out.reset();
        self.geometry.points(pose, &mut out.scratch)?;
        let slip = Slip::new(pose, kin, self.geometry.nominal_radius());
        for k in 0..out.scratch.len() {
            let p = out.scratch[k];
            if p.gap >= 0.0 {
                continue;
            }
            let np = self.normal.patch(-p.gap, &p.curvatures)?;
            if np.force <= 0.0 {
                continue;
            }
            let pos = p.position;
            let (rel, [xi, eta, phi], [ex, ey, en]) = slip.at(pos, p.contact_angle);
            let mu = track.friction_at(p.side, p.contact_angle);
            let [fx, fy, mz] = self.creep.forces(&CreepInput {
                normal_force: np.force,
                a: np.a,
                b: np.b,
                friction: mu,
                xi,
                eta,
                phi,
            })?;
            let f = [
                fx * ex[0] + fy * ey[0] + np.force * en[0],
                fx * ex[1] + fy * ey[1] + np.force * en[1],
                fx * ex[2] + fy * ey[2] + np.force * en[2],
            ];
            let m = cross(rel, f);
            for i in 0..3 {
                out.force[i] += f[i];
                out.moment[i] += m[i] + mz * en[i];
            }
            out.axle_moment += dot(m, slip.axle) + mz * dot(en, slip.axle);
            out.patches.push(Patch {
                point: p,
                normal_force: np.force,
                a: np.a,
                b: np.b,
                friction: mu,
                xi,
                eta,
                phi,
                fx,
                fy,
                mz,
                flank_angle: p.contact_angle,
                overlap: [0.0; 3],
            });
        }
        Ok(())
    }
}

/// Rigid-body slip of the wheel material relative to the rail (`contact::frames`): the
/// velocity `Ω × (P − O) + ω â × (P − C)` of a wheel point and the angular slip `Ω + ω â`,
/// with `Ω` the yaw rate of the curve-following frame.
pub(crate) struct Slip {
    /// Wheelset centre in the local track frame (m).
    pub centre: [f64; 3],
    /// Axle direction.
    pub axle: [f64; 3],
    omega: [f64; 3],
    kin: Kinematics,
    /// `(sin, cos)` of the cant angle.
    cant: (f64, f64),
}

impl Slip {
    pub fn new(pose: &WheelsetPose, kin: &Kinematics, nominal_radius: f64) -> Slip {
        let axle = axle_direction(pose.roll, pose.yaw);
        let v = kin.speed;
        let (sa, ca) = kin.cant_angle.sin_cos();
        // Yaw rate of the curve-following frame about the vertical, in local axes.
        let omega_frame = [0.0, kin.curvature * v * sa, kin.curvature * v * ca];
        Slip {
            centre: [0.0, pose.y, nominal_radius + pose.z],
            axle,
            omega: std::array::from_fn(|i| omega_frame[i] + kin.spin * axle[i]),
            kin: *kin,
            cant: (sa, ca),
        }
    }

    /// At contact point `pos` with contact angle `delta` (rotation about `x`): the lever
    /// `pos − centre`, the creepages `[ξ, η, φ]` and the contact frame `[ex, ey, en]`.
    #[inline]
    pub fn at(&self, pos: [f64; 3], delta: f64) -> ([f64; 3], [f64; 3], [[f64; 3]; 3]) {
        let kin = &self.kin;
        let v = kin.speed;
        let (sa, ca) = self.cant;
        // Velocity of the point fixed in the curve-following frame: rotation about the
        // curve's vertical axis, V(1 - κY, κX, 0) in the level frame (Y, X level coords).
        let gy = ca * pos[1] - sa * pos[2];
        let vg = [
            v * (1.0 - kin.curvature * gy),
            kin.curvature * v * pos[0],
            0.0,
        ];
        let vframe = [vg[0], ca * vg[1] + sa * vg[2], -sa * vg[1] + ca * vg[2]];
        let c = self.centre;
        let rel = [pos[0] - c[0], pos[1] - c[1], pos[2] - c[2]];
        let vspin = cross(self.axle, rel);
        let slip: [f64; 3] = std::array::from_fn(|i| vframe[i] + kin.spin * vspin[i]);
        let (sd, cd) = delta.sin_cos();
        let ex = [1.0, 0.0, 0.0];
        let ey = [0.0, cd, sd];
        let en = [0.0, -sd, cd];
        let creep = [
            dot(slip, ex) / v,
            dot(slip, ey) / v,
            dot(self.omega, en) / v,
        ];
        (rel, creep, [ex, ey, en])
    }
}

/// Builds the rigid contact geometry of a wheelset from its profile names.
pub trait GeometryProvider: Send + Sync {
    fn geometry(
        &self,
        wheelset: &crate::vehicle::WheelsetData,
        track: &crate::track::Track,
    ) -> Result<std::sync::Arc<dyn ContactGeometry>>;
}
