//! The vehicle file format (TOML, or the same structure as a dict from Python).
//!
//! Every table rejects unknown keys so that a typo is an error naming the key, never a
//! silently ignored parameter. Coordinates are the *nominal* positions of the vehicle
//! standing on straight level track: `x` forward along the train (front end = 0,
//! negative backwards), `y` to the left, `z` up from the plane of the rails.

use serde::Deserialize;

/// A whole vehicle or train.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// Car bodies and bogie frames.
    #[serde(default)]
    pub bodies: Vec<BodySpec>,
    /// Wheelsets, numbered from the front in the results in the order given here.
    pub wheelsets: Vec<WheelsetSpec>,
    #[serde(default)]
    pub suspension: Vec<SuspensionSpec>,
}

/// A rigid body other than a wheelset.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    pub name: String,
    /// Mass (kg).
    pub mass: f64,
    /// Principal moments of inertia about the centre of gravity `[Ixx, Iyy, Izz]` (kg m²).
    pub inertia: [f64; 3],
    /// Longitudinal position of the centre of gravity (m).
    pub x: f64,
    /// Height of the centre of gravity above the rail plane (m).
    pub cog_height: f64,
    /// Degrees of freedom solved for; default `["y", "z", "roll", "pitch", "yaw"]`.
    /// A body without `x` is towed at the train speed (its longitudinal balance is the
    /// traction/drawbar reaction).
    #[serde(default)]
    pub dofs: Option<Vec<String>>,
}

/// A wheelset: a rigid body carrying two wheels.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelsetSpec {
    pub name: String,
    pub mass: f64,
    /// `[Ixx, Iyy, Izz]` (kg m²); `Iyy` is the spin inertia (gyroscopic moment in curves).
    pub inertia: [f64; 3],
    pub x: f64,
    /// Wheel profile name (e.g. `S1002`), resolved by the contact geometry provider.
    pub profile: String,
    /// Nominal rolling radius (m); the axle centre height.
    pub nominal_radius: f64,
    /// Back-to-back distance of the wheels (m).
    pub back_to_back: f64,
    /// Degrees of freedom; default `["x", "y", "z", "roll", "yaw", "spin"]`. A wheelset
    /// with no longitudinal suspension (a free wheelset) must omit `x`.
    #[serde(default)]
    pub dofs: Option<Vec<String>>,
    /// Driving (+) or braking (−) torque about the axle (N m); 0 = free rolling.
    #[serde(default)]
    pub torque: f64,
}

/// A linear spring element (bushing) between two bodies at one nominal point.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuspensionSpec {
    #[serde(default)]
    pub name: String,
    /// Names of the two bodies (`"ground"` is not allowed: quasi-static curving has no
    /// ground springs other than the wheel/rail contact).
    pub between: [String; 2],
    /// Nominal attachment point `[x, y, z]` (m) in vehicle coordinates.
    pub at: [f64; 3],
    /// Translational stiffness along the track axes `[kx, ky, kz]` (N/m).
    #[serde(default)]
    pub stiffness: [f64; 3],
    /// Rotational stiffness `[k_roll, k_pitch, k_yaw]` (N m/rad).
    #[serde(default)]
    pub rotational: [f64; 3],
    /// Also create the element mirrored in `y` (the other side of the vehicle).
    #[serde(default)]
    pub mirror: bool,
    #[serde(default)]
    pub bump_stops: Vec<BumpStopSpec>,
}

/// A symmetric piecewise-linear bump stop on one axis of an element: no force within
/// `±clearance`, then `stiffness` per metre of further deflection (the corner is rounded
/// over ±0.5 mm so that the equations stay continuously differentiable).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BumpStopSpec {
    /// `"x"`, `"y"` or `"z"`.
    pub axis: String,
    /// Free play (m).
    pub clearance: f64,
    /// Stiffness once in contact (N/m).
    pub stiffness: f64,
}
