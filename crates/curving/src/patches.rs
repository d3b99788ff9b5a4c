//! The loaded patches of a wheelset in its rigid pose, each wheel lowered onto its rail
//! until it carries a given load: the patch sizes the squeal step can be handed, checked
//! against CONTACT in `tests/strips_contact.rs` (`squeal.contact.patch_table`).
//!
//! Per shift (and yaw) the wheelset takes the rigid pose of `contact::geometry` (both wheels
//! touching) and is lowered, by bisection, until the wheel on `side` carries
//! `normal_force`; that wheel's patches are reported with three candidate sizes: the Hertz
//! ellipse equivalent to the patch (`a`, `b`: what the creep law and the squeal step use),
//! Hertz on the patch's load-weighted curvatures, and the strips' rigid overlap.

use crate::laws::{Material, MechanicsCreep, MultiHertz};
use crate::profile_geometry::ProfileGeometry;
use crate::solve::ContactModel;
use crate::strips::StripContact;
use crate::track::{Direction, Track};
use crate::wheelrail::{
    Kinematics, Patch, ProfileContact, WheelRailContact, WheelsetContact, WheelsetPose,
};
use contact::geometry::{RigidSolver, Side};
use contact::mechanics::hertz::hertz;
use contact::mechanics::strips::StripLaw;
use contact::{Error, Result};
use std::sync::Arc;

/// One loaded patch of one wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadedPatch {
    pub side: Side,
    /// Index on its wheel (tread first, as the curving solve lists them).
    pub index: usize,
    pub patch: Patch,
    /// Hertz on the patch's load-weighted curvatures: `(a, b)` (m), NaN where the lateral
    /// curvature sum is not positive (conformal).
    pub hertz: (f64, f64),
}

/// The contact of one wheelset of `geometry` with `model`, SHE creep, `material`.
pub fn wheelset_contact(
    geometry: Arc<ProfileGeometry>,
    model: ContactModel,
    material: &Material,
) -> Result<Arc<dyn WheelRailContact>> {
    let creep = Arc::new(MechanicsCreep {
        model: contact::mechanics::CreepModel::ShenHedrickElkins,
        shear_modulus: material.shear_modulus(),
        poisson: material.poisson,
    });
    Ok(match model {
        ContactModel::Strips => Arc::new(StripContact {
            geometry,
            law: StripLaw::new(material.contact_modulus()?)?,
            creep,
        }),
        ContactModel::MultiHertz => Arc::new(ProfileContact {
            geometry,
            normal: Arc::new(MultiHertz::new(material)?),
            creep,
        }),
    })
}

/// The patches of the wheel on `side` at lateral shift `shift` (m, positive towards the
/// right rail, as `contact::geometry`) and yaw `yaw` (rad), lowered to carry
/// `normal_force` (N) on that wheel.
pub fn loaded_patches(
    geometry: &ProfileGeometry,
    contact: &dyn WheelRailContact,
    material: &Material,
    shift: f64,
    yaw: f64,
    side: Side,
    normal_force: f64,
) -> Result<Vec<LoadedPatch>> {
    contact::error::positive("normal_force", normal_force)?;
    let rigid = RigidSolver::new(geometry.inner()).solve(shift, yaw)?.pose;
    let kin = Kinematics {
        speed: 2.0,
        curvature: 0.0,
        cant_angle: 0.0,
        spin: 2.0 / geometry.inner().wheelset.wheel_radius,
    };
    let track = Track::new(1e9, Direction::Left, 0.0)?;
    let mut out = WheelsetContact::default();
    let load = |dz: f64, out: &mut WheelsetContact| -> Result<f64> {
        let pose = WheelsetPose {
            y: rigid.lateral,
            z: rigid.vertical - dz,
            roll: rigid.roll,
            yaw: rigid.yaw,
        };
        contact.evaluate(&pose, &kin, &track, out)?;
        Ok(out
            .patches
            .iter()
            .filter(|p| p.point.side == side.index())
            .map(|p| p.normal_force)
            .sum())
    };
    // Bracket, then bisect on the lowering (the load grows monotonically with it).
    let mut hi = 2e-5;
    while load(hi, &mut out)? < normal_force {
        hi *= 2.0;
        if hi > 1e-2 {
            return Err(Error::input(
                "normal_force",
                format!("{normal_force} N not reached within 10 mm of lowering"),
            ));
        }
    }
    let mut lo = 0.0;
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if load(mid, &mut out)? < normal_force {
            lo = mid
        } else {
            hi = mid
        }
    }
    load(hi, &mut out)?;
    let e_star = material.contact_modulus()?;
    Ok(out
        .patches
        .iter()
        .filter(|p| p.point.side == side.index())
        .enumerate()
        .map(|(index, p)| {
            let c = &p.point.curvatures;
            let (along, across) = (
                0.5 * (c.wheel_long + c.rail_long),
                0.5 * (c.wheel_lat + c.rail_lat),
            );
            let hertz = hertz(p.normal_force, along, across, e_star)
                .map_or((f64::NAN, f64::NAN), |h| (h.a, h.b));
            LoadedPatch {
                side,
                index,
                patch: *p,
                hertz,
            }
        })
        .collect())
}
