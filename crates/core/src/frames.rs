//! Frames, units and sign conventions, defined once for the whole chain.
//!
//! Everything public in squeal is SI: m, N, s, rad, Pa, kg (spin creepage in 1/m).
//!
//! # Track frame
//! Right-handed, attached to the track centreline and moving with the vehicle:
//! `x` along the track in the direction of travel, `y` lateral **positive to the left**
//! (looking forward), `z` **up**, normal to the plane of the rails (canted with the track).
//! In a curve, the curve-following frame rotates about `z` at the yaw rate `V/R`;
//! a left-hand curve has its centre on `+y`.
//!
//! The geometry tables keep the Manchester contact benchmark's *lateral shift*, which
//! is positive towards the **right** rail (`lateral_shift = -y_wheelset`): the right wheel
//! flanges for a positive shift. This is the only place the opposite sign appears.
//!
//! # Profiles
//! * Wheel: `y` from the tread datum (taping line), negative towards the flange;
//!   `height(y)` = radius increase above the nominal rolling radius.
//! * Rail: `y` from the rail head centreline; `height(y)` = height above the crown top
//!   (crown top 0, negative below).
//! * Both are stored **side-independent**: local `y` is positive towards the **field side**
//!   (away from the track centre) and negative towards the gauge side / flange. The
//!   geometry mirrors them: on the left rail local `y` = `+y_track` offset, on the right
//!   rail local `y` = `-y_track` offset.
//!
//! # Contact frame (per contact patch)
//! `x` longitudinal (forward, as the track `x`), `y` lateral in the tangent plane of the
//! contact (positive to the left), `z` normal, pointing **into the wheel** (up, tilted by
//! the contact angle). The contact angle `δ` is the rotation about `x` from the track frame
//! to the contact frame.
//!
//! # Forces and creepages
//! * Forces are forces **on the wheel** exerted by the rail.
//! * Relative velocity is **wheel minus rail** at the contact point.
//! * Creepages (Kalker): `ξ = v_x / V`, `η = v_y / V`, `φ = ω_z / V` (1/m), with `V` the
//!   rolling speed and `v`, `ω` the rigid slip velocity of the wheel relative to the rail.
//! * Linear creep law (Kalker's convention): `Fx = -f11 ξ`, `Fy = -f22 η - f23 φ`,
//!   `Mz = f23 η - f33 φ`, with `f11 = G a b C11`, `f22 = G a b C22`,
//!   `f23 = G (ab)^1.5 C23`, `f33 = G (ab)^2 C33`; `a` is the semi-axis in the rolling
//!   direction, `b` lateral.
//!
//! The paper's Table 3 uses the same frame (L forward, T left, N into the wheel, spin
//! positive about N), so its creepages compare with ours sign for sign.

/// Standard gravity (m/s²), used for vehicle weights.
pub const GRAVITY: f64 = 9.81;
