//! The wheel-rail gap of a wheelset in any pose, and its local minima.
//!
//! # Method
//! The rail is a cylinder along track `x`; the wheel a body of revolution. For each wheel
//! profile slice (lateral wheel coordinate `y_w`) the candidate contact point is the point
//! of that circle where the wheel surface normal has no `x` component (the contact *trace
//! line*): exact for any yaw, it reduces the 3-D problem to the plane curve of trace points
//! against the rail profile. The gap is measured along the rail's own vertical axis
//! (normal to the inclined rail base): `gap = z_r(trace point) - h_rail(y_r)`. Its local
//! minima over `y_w` are bracketed on a 0.5 mm scan and refined by Brent's method.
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

use super::setup::{ContactGeometry, Side};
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
    gap: Vec<f64>,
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
    rho: f64,
    phase: f64,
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
            rho: a.hypot(b),
            phase: b.atan2(a),
            c: -sp * cf,
        }
    }

    /// Wheel trace point of slice `y_w` (height `h`, slope `dh`) on side `s`.
    #[inline]
    fn point(&self, g: &ContactGeometry, s: f64, y_w: f64, h: f64, dh: f64) -> [f64; 3] {
        let eta = s * (g.datum + y_w);
        let r = g.wheelset.wheel_radius + h;
        let (st, ct) = if self.yawed {
            // dr/dη = s·h'; the trace angle solves n·ex = 0 (clamped on a vertical flank).
            let q = (self.c * s * dh / self.rho).clamp(-1.0, 1.0);
            (q.asin() - self.phase).sin_cos()
        } else {
            (0.0, 1.0)
        };
        let mut p = [0.0; 3];
        for i in 0..3 {
            p[i] = self.o[i] + eta * self.e2[i] + r * (st * self.e1[i] - ct * self.e3[i]);
        }
        p
    }
}

/// Rail-local coordinates `(y_r, z_r)` of a track point on side `s`.
#[inline]
fn to_rail(g: &ContactGeometry, side: usize, s: f64, p: &[f64; 3]) -> (f64, f64) {
    let (off, z0) = g.rail_origin[side];
    let u = s * p[1] - off;
    let w = p[2] - z0;
    (u * g.cos_b + w * g.sin_b, -u * g.sin_b + w * g.cos_b)
}

impl ContactGeometry {
    /// Gap at wheel coordinate `y_w` with the exact profile (`None` off either profile).
    #[inline]
    fn gap_exact(&self, f: &Frame, side: Side, y_w: f64) -> Option<f64> {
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
        pose.check()?;
        let f = Frame::new(self, pose);
        self.minima_in_frame(&f, side, scratch, out);
        Ok(())
    }

    pub(crate) fn minima_in_frame(
        &self,
        f: &Frame,
        side: Side,
        scratch: &mut GapScratch,
        out: &mut Vec<GapMinimum>,
    ) {
        out.clear();
        let k = side.index();
        let s = side.sign();
        let grid = &self.grid[k];
        let rail = &self.rails[k];
        let n = grid.y.len();
        scratch.gap.clear();
        scratch.gap.resize(n, f64::INFINITY);
        for i in 0..n {
            let p = f.point(self, s, grid.y[i], grid.h[i], grid.dh[i]);
            let (yr, zr) = to_rail(self, k, s, &p);
            if let Some(e) = rail.eval(yr) {
                scratch.gap[i] = zr - e.z;
            }
        }
        let gap = &scratch.gap;
        for i in 1..n.saturating_sub(1) {
            if gap[i].is_finite()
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

    /// Refine a bracketed minimum and describe it.
    pub(crate) fn refine(&self, f: &Frame, side: Side, a: f64, b: f64) -> Option<GapMinimum> {
        let y = brent_min(
            |y| self.gap_exact(f, side, y).unwrap_or(f64::INFINITY),
            a,
            b,
            1e-10,
        );
        self.describe(f, side, y)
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

/// Brent's minimisation (parabolic steps with golden-section safeguard) on `[a, b]`.
pub(crate) fn brent_min(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> f64 {
    const CG: f64 = 0.381_966_011_250_105;
    let mut x = a + CG * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0_f64, 0.0_f64);
    for _ in 0..100 {
        let xm = 0.5 * (a + b);
        let tol1 = tol + 1e-12 * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = if xm >= x { tol1 } else { -tol1 };
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CG * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                a = x
            } else {
                b = x
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u
            } else {
                b = u
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    x
}
