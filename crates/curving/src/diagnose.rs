//! Why a train cannot take a curve: wheel lift, flange climbing, Nadal's limit, and the
//! service envelope of the solver.
//!
//! A steady state in which a wheel carries no load (wheel lift) or a flange contact has
//! passed the steepest point of the flange towards its tip (flange climbing, see
//! `contact::geometry::regime`) is not a way through the curve: the continuation stops
//! there and says so, instead of following the wheelset up its flange until the Jacobian
//! turns singular. Nadal's `Y/Q` limit is reported beside it (it is conservative for a
//! steady state: it assumes the flange contact slides fully upwards).

use crate::model::{Model, Scratch};
use crate::pose::Curve;
use crate::track::Track;
use crate::vehicle::Dof;
use crate::wheelrail::{Patch, WheelsetContact};
use contact::geometry::regime::{FLANGE_ANGLE, FlangeFlank, nadal_limit};

/// Service envelope of the solver (docs/curving.md): outside it a failure names the limit.
pub const MIN_RADIUS: f64 = 80.0;
pub const MAX_CANT: f64 = 0.16;
pub const MAX_CANT_DEFICIENCY: f64 = 1.5;
pub const MAX_CANT_EXCESS: f64 = 1.0;
pub const FRICTION_RANGE: (f64, f64) = (0.1, 0.6);

/// The service-envelope limits `track` at `speed` exceeds, as text ("" inside).
pub fn envelope(track: &Track, speed: f64) -> String {
    let mut out = Vec::new();
    let a = track.cant_deficiency_acceleration(speed);
    if track.radius < MIN_RADIUS {
        out.push(format!(
            "radius {:.0} m below the service envelope's {MIN_RADIUS} m",
            track.radius
        ));
    }
    if track.cant > MAX_CANT + 1e-12 {
        out.push(format!(
            "cant {:.3} m beyond the service envelope's {MAX_CANT} m",
            track.cant
        ));
    }
    if a > MAX_CANT_DEFICIENCY {
        out.push(format!(
            "cant deficiency {a:.2} m/s² beyond the service envelope's {MAX_CANT_DEFICIENCY} m/s²"
        ));
    }
    if -a > MAX_CANT_EXCESS {
        out.push(format!(
            "cant excess {:.2} m/s² beyond the service envelope's {MAX_CANT_EXCESS} m/s²",
            -a
        ));
    }
    let (lo, hi) = FRICTION_RANGE;
    for mu in track.friction {
        if !(lo..=hi).contains(&mu) {
            out.push(format!(
                "friction {mu} outside the service envelope's {lo}–{hi}"
            ));
            break;
        }
    }
    out.join("; ")
}

/// Name of unknown `i` as `body.dof` (e.g. `ws3.y`).
pub fn unknown_name(model: &Model, i: usize) -> String {
    let (b, d) = model.unknowns[i];
    let dof = match d {
        Dof::X => "x",
        Dof::Y => "y",
        Dof::Z => "z",
        Dof::Roll => "roll",
        Dof::Pitch => "pitch",
        Dof::Yaw => "yaw",
        Dof::Spin => "spin",
    };
    format!("{}.{dof}", model.vehicle.bodies[b].name)
}

/// `(Y, Q)` of the rail on one wheel, track axes, `Y` positive towards the track centre.
pub fn wheel_forces<'a>(side: usize, patches: impl Iterator<Item = &'a Patch>) -> (f64, f64) {
    let (mut y, mut q) = (0.0, 0.0);
    for p in patches.filter(|p| p.point.side == side) {
        let (sd, cd) = p.point.contact_angle.sin_cos();
        y += p.fy * cd - p.normal_force * sd;
        q += p.fy * sd + p.normal_force * cd;
    }
    let toward_centre = if side == 0 { -1.0 } else { 1.0 };
    (toward_centre * y, q)
}

/// Nadal's limit of a wheel in flange contact (its steepest flange angle, the flange
/// patch's μ), NaN without flange contact or flange data.
pub fn wheel_nadal<'a>(
    side: usize,
    patches: impl Iterator<Item = &'a Patch>,
    flank: Option<FlangeFlank>,
) -> f64 {
    let Some(f) = flank else {
        return f64::NAN;
    };
    patches
        .filter(|p| p.point.side == side && p.flank_angle.abs() > FLANGE_ANGLE)
        .map(|p| nadal_limit(f.angle, p.friction))
        .fold(f64::NAN, f64::min)
}

fn inner_outer(model: &Model, side: usize) -> &'static str {
    let inner = if model.track.direction.sign() > 0.0 {
        0
    } else {
        1
    };
    if side == inner { "inner" } else { "outer" }
}

/// Wheel lift or flange climbing in the state `q` on `curve`: the diagnosis, or `None`.
pub fn negotiation(model: &Model, curve: &Curve, q: &[f64], s: &mut Scratch) -> Option<String> {
    model.fill_states(q, curve, s);
    let v = model.vehicle;
    let mut c = WheelsetContact::default();
    for b in v.first_wheelset..v.bodies.len() {
        let axle = b - v.first_wheelset + 1;
        let st = s.states[b];
        if model.evaluate_contact(b, curve, &st, &mut c).is_err() {
            continue;
        }
        let flank = model.contacts[b - v.first_wheelset].flange();
        for side in 0..2 {
            let (y, qf) = wheel_forces(side, c.patches.iter());
            if qf <= 0.0 {
                return Some(format!(
                    "wheel lift at axle {axle} ({} wheel unloaded, Q = {:.1} kN)",
                    inner_outer(model, side),
                    qf / 1e3
                ));
            }
            let Some(f) = flank else { continue };
            let climbing = c.patches.iter().find(|p| {
                p.point.side == side
                    && p.flank_angle.abs() > FLANGE_ANGLE
                    && (p.point.wheel_y - f.steepest_y) * (f.tip_y - f.steepest_y) > 0.0
            });
            if let Some(p) = climbing {
                let limit = nadal_limit(f.angle, p.friction);
                return Some(format!(
                    "flange climbing at axle {axle} ({} wheel: contact at {:.1} mm, past the \
                     flange's steepest point at {:.1} mm; Y/Q = {:.2}, Nadal limit {limit:.2} \
                     at {:.1}°, μ = {})",
                    inner_outer(model, side),
                    p.point.wheel_y * 1e3,
                    f.steepest_y * 1e3,
                    y / qf,
                    f.angle.to_degrees(),
                    p.friction
                ));
            }
        }
    }
    None
}

/// `Y/Q` over Nadal's limit above which a steady state that cannot be continued is flange
/// climbing: at the limit the flange holds no more lateral force, so no steady state lies
/// beyond (the Manchester vehicle on R 80 m at μ 0.6 stalls at 0.99 of it).
/// Nadal's formula assumes full upward sliding, the solve's own creep is below it: 5 %.
pub const CLIMBING_RATIO: f64 = 0.95;

/// The wheel nearest Nadal's limit in the state `q` (`Y/Q` over the limit), as text:
/// "Nadal limit exceeded at axle k (Y/Q = …, limit …)" above it, "flange climbing at axle k
/// (… at Nadal's limit …)" above [`CLIMBING_RATIO`] of it, "" without flange contact.
pub fn nadal(model: &Model, curve: &Curve, q: &[f64], s: &mut Scratch) -> String {
    let (_, text) = nadal_ratio(model, curve, q, s);
    text
}

/// As [`nadal`], with the highest `Y/Q` over Nadal's limit itself (NaN without flange
/// contact): what the continuation decides on, the text what it reports.
pub fn nadal_ratio(model: &Model, curve: &Curve, q: &[f64], s: &mut Scratch) -> (f64, String) {
    model.fill_states(q, curve, s);
    let v = model.vehicle;
    let mut c = WheelsetContact::default();
    let mut worst: Option<(f64, usize, usize, f64, f64)> = None;
    for b in v.first_wheelset..v.bodies.len() {
        let st = s.states[b];
        if model.evaluate_contact(b, curve, &st, &mut c).is_err() {
            continue;
        }
        let flank = model.contacts[b - v.first_wheelset].flange();
        for side in 0..2 {
            let (y, qf) = wheel_forces(side, c.patches.iter());
            let limit = wheel_nadal(side, c.patches.iter(), flank);
            let ratio = y / qf / limit;
            if ratio.is_finite() && worst.is_none_or(|w| ratio > w.0) {
                worst = Some((ratio, b - v.first_wheelset + 1, side, y / qf, limit));
            }
        }
    }
    let text = match worst {
        Some((r, axle, side, yq, limit)) if r > 1.0 => format!(
            "Nadal limit exceeded at axle {axle} ({} wheel, Y/Q = {yq:.2}, limit {limit:.2})",
            inner_outer(model, side)
        ),
        Some((r, axle, side, yq, limit)) if r > CLIMBING_RATIO => format!(
            "flange climbing at axle {axle} ({} wheel at Nadal's limit: Y/Q = {yq:.2}, \
             limit {limit:.2})",
            inner_outer(model, side)
        ),
        Some((_, axle, side, yq, limit)) => format!(
            "highest Y/Q at axle {axle} ({} wheel, Y/Q = {yq:.2}, Nadal limit {limit:.2})",
            inner_outer(model, side)
        ),
        None => String::new(),
    };
    (worst.map_or(f64::NAN, |w| w.0), text)
}
