//! Body poses on the curve.
//!
//! The level (inertial) frame has its origin on the track centreline at rail level of the
//! train's reference point, `X` forward, `Y` left, `Z` vertical up. The centreline is the
//! circle of signed curvature `κ` through the origin; the local track frame at arc `s` is
//! `F(s) = Rz(κs) Rx(α)` at `c(s)`. A body at nominal arc `x_b` with displacements
//! `(u_x, y, z, φ, θ, ψ)` sits at `c(s) + F(s)(0, y, h + z)` with `s = x_b + u_x` and is
//! oriented as `F(s) Rz(ψ) Ry(θ) Rx(φ)`: displacements are measured in the body's own local
//! track frame, so the curve itself produces no displacement.

use nalgebra::{Matrix3, Vector3};

/// Geometry of the curve being solved (possibly scaled by continuation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curve {
    pub curvature: f64,
    pub cant_angle: f64,
    pub speed: f64,
}

pub fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

pub fn rot_y(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

pub fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

impl Curve {
    /// Centreline point `c(s)`, stable as `κ → 0`.
    pub fn centre(&self, s: f64) -> Vector3<f64> {
        let t = self.curvature * s;
        if t.abs() < 1e-8 {
            Vector3::new(s, 0.5 * self.curvature * s * s, 0.0)
        } else {
            let h = 0.5 * t;
            Vector3::new(
                t.sin() / self.curvature,
                2.0 * h.sin() * h.sin() / self.curvature,
                0.0,
            )
        }
    }

    /// Local track frame `F(s)` (columns = local axes in level coordinates).
    pub fn frame(&self, s: f64) -> Matrix3<f64> {
        rot_z(self.curvature * s) * rot_x(self.cant_angle)
    }
}

/// Pose of a body in level coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Centre of gravity (wheelset: axle centre).
    pub position: Vector3<f64>,
    /// Body axes in level coordinates.
    pub rotation: Matrix3<f64>,
    /// The body's local track frame at its displaced arc position.
    pub frame: Matrix3<f64>,
    /// Arc position `x_b + u_x`.
    pub arc: f64,
}

/// Displacements of a body: `[u_x, y, z, roll, pitch, yaw, spin β]`.
pub type State = [f64; 7];

pub fn pose(curve: &Curve, x_nominal: f64, height: f64, u: &State) -> Pose {
    let s = x_nominal + u[0];
    let frame = curve.frame(s);
    let position = curve.centre(s) + frame * Vector3::new(0.0, u[1], height + u[2]);
    let rotation = frame * rot_z(u[5]) * rot_y(u[4]) * rot_x(u[3]);
    Pose {
        position,
        rotation,
        frame,
        arc: s,
    }
}
