//! The wheel-rail gap of a wheelset in any pose, and its local minima.
//!
//! # Method
//! The rail is a cylinder along track `x`; the wheel a body of revolution. For each wheel
//! profile slice (lateral wheel coordinate `y_w`) the candidate contact point is the point
//! of that circle where the wheel surface normal has no `x` component (the contact *trace
//! line*): exact for any yaw, it reduces the 3-D problem to the plane curve of trace points
//! against the rail profile. The gap is measured along the rail's own vertical axis
//! (normal to the inclined rail base): `gap = z_r(trace point) - h_rail(y_r)`. Its local
//! minima over `y_w` are bracketed on a 1 mm scan and refined as roots of the gap slope
//! (Brent-Dekker), falling back to Brent's minimisation.
//! Positive gap: separation; negative: interpenetration (for multi-Hertzian contact).
//! `normal_gap = gap cos α` (α the local rail slope angle) is the distance along the
//! contact normal when the surfaces are locally parallel.
//!
//! # Signs
//! * `contact_angle` δ (rad): angle of the rail tangent at the contact in the vertical
//!   track plane, side-independent and positive when the rail surface rises towards the
//!   gauge side (flange contact ≈ +70° on S1002). As a rotation about track `x`
//!   ([`crate::frames`]) it is `+δ` on the left rail and `-δ` on the right.
//! * Curvatures (1/m) are lateral profile curvatures, positive where the surface is
//!   convex towards the other body (rail crown +1/0.3; S1002 flange root negative), so the
//!   lateral relative curvature of Hertz theory is `wheel_curvature + rail_curvature`.
//!
//! # Example: penetrations of a lowered, yawed wheelset (inside a Newton loop)
//! ```
//! use contact::geometry::{ContactGeometry, GapScratch, Pose, RigidSolver, Side, Track, Wheelset};
//! use contact::profiles::Profile;
//!
//! let g = ContactGeometry::new(&Profile::s1002(), &Profile::rail_60e1(),
//!                              Track::default(), Wheelset::default())?;
//! // Start from the rigid solution at 4 mm shift (towards the right rail), 2 mrad yaw ...
//! let rigid = RigidSolver::new(&g).solve(0.004, 0.002)?;
//! // ... and lower the wheelset by 50 µm, as an elastic solve would.
//! let pose = Pose { vertical: rigid.pose.vertical - 50e-6, ..rigid.pose };
//! let (mut scratch, mut minima) = (GapScratch::new(), Vec::new()); // reuse across calls
//! g.gap_minima(&pose, Side::Right, &mut scratch, &mut minima)?;
//! let m = &minima[0]; // deepest first
//! assert!(m.gap < 0.0); // 50 µm lowered: interpenetration
//! let penetration = -m.normal_gap;                        // along the contact normal (m)
//! let b_lateral = m.wheel_curvature + m.rail_curvature;   // Hertz lateral curvature (1/m)
//! # assert!(penetration > 0.0 && b_lateral > 0.0 && m.contact_angle > 0.0);
//! # Ok::<(), contact::Error>(())
//! ```

use super::setup::{ContactGeometry, Side};
use super::solve1d::{brent_min, zero_in};
use crate::Result;
use crate::error::finite;

/// Wheelset pose relative to the track (track frame, [`crate::frames`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// Lateral displacement of the axle centre (m, positive to the left). The tables'
    /// `lateral_shift` is `-lateral`.
    pub lateral: f64,
    /// Vertical displacement (m, up) of the axle centre from `wheel_radius` above the rail tops.
    pub vertical: f64,
    /// Roll about track `x` (rad, positive lifts the left wheel).
    pub roll: f64,
    /// Yaw about track `z` (rad, positive turns the leading side to the left).
    pub yaw: f64,
}

impl Pose {
    pub fn check(&self) -> Result<()> {
        finite("lateral", self.lateral)?;
        finite("vertical", self.vertical)?;
        finite("roll", self.roll)?;
        finite("yaw", self.yaw)?;
        Ok(())
    }
}

/// One local minimum of the gap on one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GapMinimum {
    /// Gap along the rail's vertical axis (m); negative = interpenetration.
    pub gap: f64,
    /// `gap · cos α`: the gap along the contact normal (m).
    pub normal_gap: f64,
    /// Lateral position on the wheel profile (m, wheel convention).
    pub wheel_y: f64,
    /// Lateral position on the rail profile (m, rail convention).
    pub rail_y: f64,
    /// Contact angle δ (rad, positive towards the flange; see the module doc).
    pub contact_angle: f64,
    /// Rolling radius at the contact point (m).
    pub rolling_radius: f64,
    /// Lateral curvature of the wheel profile (1/m, convex positive).
    pub wheel_curvature: f64,
    /// Lateral curvature of the rail profile (1/m, convex positive).
    pub rail_curvature: f64,
    /// Wheel point in the track frame `[x, y, z]` (m); `x` is the contact lead under yaw.
    pub wheel_point: [f64; 3],
    /// Rail point below it in the track frame (m).
    pub rail_point: [f64; 3],
}

/// Most minima kept per wheel (deepest first); new profiles have at most three.
pub const MAX_MINIMA: usize = 8;

/// Reusable scratch of the scan: the sampled gap.
#[derive(Debug, Clone, Default)]
pub struct GapScratch {
    pub(crate) gap: Vec<f64>,
}

impl GapScratch {
    pub fn new() -> Self {
        Self::default()
    }
}

/// The wheelset body frame of a pose, precomputed once per pose.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frame {
    pub(crate) o: [f64; 3],
    pub(crate) e1: [f64; 3],
    e2: [f64; 3],
    e3: [f64; 3],
    /// Trace-line coefficients: `A sin θ + B cos θ = -k sin ψ cos φ`, `k = dr/dη`.
    yawed: bool,
    /// cos and sin of the phase `atan2(B, A)`.
    cph: f64,
    sph: f64,
    c: f64,
}

impl Frame {
    pub(crate) fn new(g: &ContactGeometry, p: &Pose) -> Frame {
        let (sf, cf) = p.roll.sin_cos();
        let (sp, cp) = p.yaw.sin_cos();
        // R = Rz(ψ) Rx(φ): e1 = R ex, e2 = R ey (axle, to the left), e3 = R ez.
        let e1 = [cp, sp, 0.0];
        let e2 = [-sp * cf, cp * cf, sf];
        let e3 = [sp * sf, -cp * sf, cf];
        let (a, b) = (cp, -sp * sf);
        Frame {
            o: [0.0, p.lateral, g.wheelset.wheel_radius + p.vertical],
            e1,
            e2,
            e3,
            yawed: p.yaw != 0.0,
            cph: a / a.hypot(b),
            sph: b / a.hypot(b),
            c: -sp * cf / a.hypot(b),
        }
    }

    /// Trace point and its derivative along `y_w` at fixed trace angle.
    #[inline]
    fn point_and_tangent(
        &self,
        g: &ContactGeometry,
        s: f64,
        y_w: f64,
        h: f64,
        dh: f64,
    ) -> ([f64; 3], [f64; 3]) {
        let (st, ct) = self.trace(s, dh);
        let eta = s * (g.datum + y_w);
        let r = g.wheelset.wheel_radius + h;
        let mut p = [0.0; 3];
        let mut dp = [0.0; 3];
        for i in 0..3 {
            let radial = st * self.e1[i] - ct * self.e3[i];
            p[i] = self.o[i] + eta * self.e2[i] + r * radial;
            dp[i] = s * self.e2[i] + dh * radial;
        }
        (p, dp)
    }

    /// `(sin θ, cos θ)` of the trace angle for wheel slope `dh` on side `s`.
    #[inline]
    fn trace(&self, s: f64, dh: f64) -> (f64, f64) {
        if self.yawed {
            // θ = asin(q) - phase, expanded to avoid the trigonometric calls.
            let q = (self.c * s * dh).clamp(-1.0, 1.0);
            let cq = (1.0 - q * q).sqrt();
            (q * self.cph - cq * self.sph, cq * self.cph + q * self.sph)
        } else {
            (0.0, 1.0)
        }
    }

    /// Wheel trace point of slice `y_w` (height `h`, slope `dh`) on side `s`.
    #[inline]
    pub(crate) fn point(&self, g: &ContactGeometry, s: f64, y_w: f64, h: f64, dh: f64) -> [f64; 3] {
        let eta = s * (g.datum + y_w);
        let r = g.wheelset.wheel_radius + h;
        let (st, ct) = self.trace(s, dh);
        std::array::from_fn(|i| {
            self.o[i] + eta * self.e2[i] + r * (st * self.e1[i] - ct * self.e3[i])
        })
    }
}

/// Rail-local coordinates `(y_r, z_r)` of a track point on side `s`.
#[inline]
pub(crate) fn to_rail(g: &ContactGeometry, side: usize, s: f64, p: &[f64; 3]) -> (f64, f64) {
    let (off, z0) = g.rail_origin[side];
    let u = s * p[1] - off;
    let w = p[2] - z0;
    (u * g.cos_b + w * g.sin_b, -u * g.sin_b + w * g.cos_b)
}

impl ContactGeometry {
    /// Gap at wheel coordinate `y_w` with the exact profile (`None` off either profile).
    #[inline]
    pub(crate) fn gap_exact(&self, f: &Frame, side: Side, y_w: f64) -> Option<f64> {
        let k = side.index();
        let e = self.wheels[k].eval(y_w)?;
        let p = f.point(self, side.sign(), y_w, e.z, e.dz);
        let (yr, zr) = to_rail(self, k, side.sign(), &p);
        Some(zr - self.rails[k].eval(yr)?.z)
    }

    /// Every local minimum of the gap on `side` for `pose`, deepest first, into `out`
    /// (cleared; at most [`MAX_MINIMA`]). Minima at the ends of either profile are not
    /// contacts and are skipped. Allocation-free once `scratch` and `out` have grown.
    pub fn gap_minima(
        &self,
        pose: &Pose,
        side: Side,
        scratch: &mut GapScratch,
        out: &mut Vec<GapMinimum>,
    ) -> Result<()> {
        self.gap_minima_below(pose, side, f64::INFINITY, scratch, out)
    }

    /// As [`ContactGeometry::gap_minima`], keeping only minima with `gap <= max_gap` (m):
    /// cheaper, as the others are not refined.
    pub fn gap_minima_below(
        &self,
        pose: &Pose,
        side: Side,
        max_gap: f64,
        scratch: &mut GapScratch,
        out: &mut Vec<GapMinimum>,
    ) -> Result<()> {
        pose.check()?;
        if max_gap.is_nan() {
            return Err(crate::Error::input("max_gap", "must not be NaN"));
        }
        let f = Frame::new(self, pose);
        self.minima_in_frame(&f, side, max_gap, scratch, out);
        Ok(())
    }

    /// The gap (m) and rail coordinate at wheel coordinate `wheel_y` for `pose`: the
    /// function whose minima [`ContactGeometry::gap_minima`] returns, for strip-wise
    /// (multi-Hertzian, semi-Hertzian) contact models. `None` off either profile.
    pub fn gap_at(&self, pose: &Pose, side: Side, wheel_y: f64) -> Option<GapMinimum> {
        pose.check().ok()?;
        self.describe(&Frame::new(self, pose), side, wheel_y)
    }

    pub(crate) fn minima_in_frame(
        &self,
        f: &Frame,
        side: Side,
        max_gap: f64,
        scratch: &mut GapScratch,
        out: &mut Vec<GapMinimum>,
    ) {
        out.clear();
        let n = self.grid[side.index()].y.len();
        self.scan(f, side, scratch);
        let grid = &self.grid[side.index()];
        let gap = &scratch.gap;
        for i in 1..n.saturating_sub(1) {
            if gap[i].is_finite()
                && gap[i] <= max_gap
                && gap[i] <= gap[i - 1]
                && gap[i] < gap[i + 1]
                && gap[i + 1].is_finite()
                && gap[i - 1].is_finite()
            {
                if let Some(m) = self.refine(f, side, grid.y[i - 1], grid.y[i + 1]) {
                    push_sorted(out, m);
                }
            }
        }
    }

    /// The gap on the wheel's scan grid ([`SCAN_STEP`]) into `scratch.gap` (infinite off
    /// the rail head).
    pub(crate) fn scan(&self, f: &Frame, side: Side, scratch: &mut GapScratch) {
        let k = side.index();
        let s = side.sign();
        let grid = &self.grid[k];
        let rail = &self.rails[k];
        let n = grid.y.len();
        scratch.gap.clear();
        scratch.gap.resize(n, f64::INFINITY);
        // Only the wheel slices above the rail head: the field-positive offset of a slice
        // is about `datum + y_w + s·lateral` (roll and yaw move it by far less than 5 mm).
        let (rlo, rhi) = rail.domain();
        let (off, _) = self.rail_origin[k];
        let shift = s * f.o[1];
        let w_of = |u: f64| u - self.datum - shift;
        let margin = 5e-3 + 0.1 * f.e2[2].abs();
        let (ylo, yhi) = (
            w_of(off + rlo * self.cos_b) - margin,
            w_of(off + rhi * self.cos_b) + margin,
        );
        let step = (grid.y[n - 1] - grid.y[0]) / (n - 1) as f64;
        let i0 = (((ylo - grid.y[0]) / step).floor().max(0.0) as usize).min(n);
        let i1 = (((yhi - grid.y[0]) / step).ceil().max(0.0) as usize + 1).min(n);
        for i in i0..i1 {
            let p = f.point(self, s, grid.y[i], grid.h[i], grid.dh[i]);
            let (yr, zr) = to_rail(self, k, s, &p);
            if let Some(h) = rail.height_at(yr) {
                scratch.gap[i] = zr - h;
            }
        }
    }

    /// Derivatives of a minimum's gap with respect to the pose, `[∂/∂lateral,
    /// ∂/∂vertical, ∂/∂roll, ∂/∂yaw]` (m/m, m/rad), for a Newton solve on the pose. By the
    /// envelope theorem they are those of the wheel point held fixed on the wheel
    /// (translations; `e₁ × (P − O)` for roll, `e_z × (P − O)` for yaw), exact to first
    /// order at the minimum; `m` must come from [`ContactGeometry::gap_minima`] at `pose`.
    pub fn gap_gradient(&self, pose: &Pose, side: Side, m: &GapMinimum) -> [f64; 4] {
        self.gradient_in_frame(&Frame::new(self, pose), side, m)
    }

    pub(crate) fn gradient_in_frame(&self, f: &Frame, side: Side, m: &GapMinimum) -> [f64; 4] {
        let s = side.sign();
        let slope = (m.contact_angle - self.track.inclination).tan();
        let dg = |d: [f64; 3]| {
            let dyr = s * d[1] * self.cos_b + d[2] * self.sin_b;
            let dzr = -s * d[1] * self.sin_b + d[2] * self.cos_b;
            dzr - slope * dyr
        };
        let p = m.wheel_point;
        let r = [p[0] - f.o[0], p[1] - f.o[1], p[2] - f.o[2]];
        let e = f.e1;
        let roll = [
            e[1] * r[2] - e[2] * r[1],
            e[2] * r[0] - e[0] * r[2],
            e[0] * r[1] - e[1] * r[0],
        ];
        let yaw = [-r[1], r[0], 0.0];
        [dg([0.0, 1.0, 0.0]), dg([0.0, 0.0, 1.0]), dg(roll), dg(yaw)]
    }

    /// Refine a bracketed minimum and describe it.
    pub(crate) fn refine(&self, f: &Frame, side: Side, a: f64, b: f64) -> Option<GapMinimum> {
        // The minimum is the root of the gap slope along the wheel (trace angle held
        // fixed: its own derivative vanishes at the minimum, where the normals are
        // parallel). Bracketed, a Brent-Dekker root search needs ~6 evaluations; without
        // a sign change fall back to Brent's minimisation of the gap itself.
        let d = |y: f64| self.gap_slope(f, side, y);
        let y = match (d(a), d(b)) {
            (Some(da), Some(db)) if da < 0.0 && db > 0.0 => zero_in(d, a, b, da, db, 1e-10),
            _ => brent_min(
                |y| self.gap_exact(f, side, y).unwrap_or(f64::INFINITY),
                a,
                b,
                1e-10,
            ),
        };
        self.describe(f, side, y)
    }

    /// `d gap / d y_w` at fixed trace angle.
    #[inline]
    fn gap_slope(&self, f: &Frame, side: Side, y_w: f64) -> Option<f64> {
        let k = side.index();
        let s = side.sign();
        let e = self.wheels[k].eval(y_w)?;
        let (p, dp) = f.point_and_tangent(self, s, y_w, e.z, e.dz);
        let (yr, _) = to_rail(self, k, s, &p);
        let r = self.rails[k].eval(yr)?;
        let dyr = s * dp[1] * self.cos_b + dp[2] * self.sin_b;
        let dzr = -s * dp[1] * self.sin_b + dp[2] * self.cos_b;
        Some(dzr - r.dz * dyr)
    }

    /// The contact quantities at wheel coordinate `y_w`.
    pub(crate) fn describe(&self, f: &Frame, side: Side, y_w: f64) -> Option<GapMinimum> {
        let k = side.index();
        let s = side.sign();
        let w = self.wheels[k].eval(y_w)?;
        let p = f.point(self, s, y_w, w.z, w.dz);
        let (yr, zr) = to_rail(self, k, s, &p);
        let r = self.rails[k].eval(yr)?;
        let gap = zr - r.z;
        let alpha = r.dz.atan();
        // Rail point back to the track frame (inverse of `to_rail`).
        let (off, z0) = self.rail_origin[k];
        let u = yr * self.cos_b - r.z * self.sin_b + off;
        let rz = yr * self.sin_b + r.z * self.cos_b + z0;
        Some(GapMinimum {
            gap,
            normal_gap: gap * alpha.cos(),
            wheel_y: y_w,
            rail_y: yr,
            contact_angle: alpha + self.track.inclination,
            rolling_radius: self.wheelset.wheel_radius + w.z,
            wheel_curvature: -w.curvature(),
            rail_curvature: -r.curvature(),
            wheel_point: p,
            rail_point: [p[0], s * u, rz],
        })
    }
}

fn push_sorted(out: &mut Vec<GapMinimum>, m: GapMinimum) {
    let pos = out.partition_point(|o| o.gap <= m.gap);
    if pos < MAX_MINIMA {
        if out.len() == MAX_MINIMA {
            out.pop();
        }
        out.insert(pos, m);
    }
}
