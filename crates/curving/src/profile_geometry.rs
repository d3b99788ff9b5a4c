//! The real wheel/rail geometry: profiled wheels on inclined rails, from
//! `contact::geometry` (the gap primitive), adapted to the solver's [`ContactGeometry`].
//!
//! Convention mapping (both crates follow `contact::frames`, checked in the tests below):
//! * pose: curving's `WheelsetPose {y, z, roll, yaw}` is the geometry's `Pose {lateral,
//!   vertical, roll, yaw}` one to one (`y`/`lateral` positive to the left, `z`/`vertical`
//!   from `r0` above the rail tops, roll lifting the left wheel, yaw nose left);
//! * gap: the geometry's `normal_gap` (along the contact normal, negative = overlap);
//! * contact angle: the geometry's `δ` is side-independent (positive rising towards the
//!   gauge side); as the rotation about track `x` it is `+δ` on the left wheel and `-δ` on
//!   the right one, which is the solver's convention;
//! * position: the wheel point of the trace line, which carries the longitudinal lead `x`
//!   of a yawed wheelset;
//! * curvatures: lateral ones of the profiles (convex positive); the wheel's rolling
//!   direction normal curvature `cos δ / r` (Meusnier), the rail straight.

use crate::track::Track;
use crate::vehicle::WheelsetData;
use crate::wheelrail::{
    ContactGeometry, Curvatures, GeometryPoint, GeometryProvider, WheelsetPose,
};
use contact::geometry::{self as geom, GapMinimum, GapScratch, MAX_MINIMA, Pose, Side};
use contact::profiles::Profile;
use contact::{Error, Result};
use std::cell::RefCell;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Gap minima farther apart than this (m) are not reported: they carry no force and are
/// not refined (cheaper). A point that closes from this gap starts at zero force with
/// zero slope (`N ∝ δ^1.5`), so forces stay continuous when contact points appear.
pub const MAX_REPORTED_GAP: f64 = 0.5e-3;

/// Height of the gauge point below the rail crown (m), EN 13848-1.
pub const GAUGE_HEIGHT: f64 = 0.014;

/// Flange-back position in the S1002 profile coordinate (m): the tread datum lies 70 mm
/// from the flange back (EN 13715).
pub const FLANGE_BACK: f64 = -0.070;

/// Wheel profile of a name (`"S1002"`, case-insensitive).
pub fn wheel_profile(name: &str) -> Result<Profile> {
    match name.trim().to_ascii_uppercase().as_str() {
        "S1002" => Ok(Profile::s1002()),
        other => Err(Error::input(
            "profile",
            format!("unknown wheel profile {other:?} (known: \"S1002\")"),
        )),
    }
}

/// Rail profile of a name (`"60E1"` or its old name `"UIC60"`, case-insensitive).
pub fn rail_profile(name: &str) -> Result<Profile> {
    match name.trim().to_ascii_uppercase().as_str() {
        "60E1" | "UIC60" => Ok(Profile::rail_60e1()),
        other => Err(Error::input(
            "rail",
            format!("unknown rail profile {other:?} (known: \"60E1\", \"UIC60\")"),
        )),
    }
}

/// One wheelset on its track, with the profiles of `contact::geometry`.
#[derive(Debug, Clone)]
pub struct ProfileGeometry {
    geometry: geom::ContactGeometry,
    /// Flange flank of the wheels (both sides carry the same profile).
    flank: geom::FlangeFlank,
    /// Unique per construction (never reused, unlike an address): the key of [`LAST`].
    id: usize,
}

static NEXT_ID: AtomicUsize = AtomicUsize::new(1);

thread_local! {
    /// Scratch of the gap scan, per thread (the trait takes `&self`; no allocation once grown).
    static SCRATCH: RefCell<(GapScratch, Vec<GapMinimum>)> =
        RefCell::new((GapScratch::new(), Vec::new()));
    /// The last pose evaluated on this thread, its geometry and its points: the Jacobian's
    /// longitudinal and spin columns repeat the pose exactly (2 of a wheelset's 7).
    static LAST: RefCell<(usize, Pose, Vec<GeometryPoint>)> =
        RefCell::new((0, Pose { lateral: f64::NAN, ..Pose::default() }, Vec::new()));
}

impl ProfileGeometry {
    /// `wheel` on `rail` at the track's gauge and inclination (`track.inclination` is the
    /// tangent, e.g. 1/40), wheels at `back_to_back`, nominal radius `nominal_radius`.
    pub fn new(
        wheel: &Profile,
        rail: &Profile,
        track: &Track,
        back_to_back: f64,
        nominal_radius: f64,
    ) -> Result<Self> {
        let geometry = geom::ContactGeometry::new(
            wheel,
            rail,
            geom::Track {
                gauge: track.gauge,
                gauge_height: GAUGE_HEIGHT,
                inclination: track.inclination.atan(),
            },
            geom::Wheelset {
                back_to_back,
                flange_back: FLANGE_BACK,
                wheel_radius: nominal_radius,
            },
        )?;
        Ok(ProfileGeometry {
            flank: geometry.flange_flank(Side::Right),
            geometry,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        })
    }

    /// Flange minima the geometry's 1 mm scan can miss: a narrow minimum on the steep
    /// flange is bracketed only once it is well formed, so it would appear with a finite
    /// penetration (a force jump that stalls Newton). When the wheel touches in its flange
    /// region, that region is rescanned every [`FLANGE_SCAN_STEP`] and new minima are
    /// refined (golden section on the geometry's own gap function, `gap_at`).
    fn add_flange_minima(&self, pose: &Pose, side: Side, minima: &mut Vec<GapMinimum>) {
        let (lo, hi) = FLANGE_REGION;
        if !minima
            .iter()
            .any(|m| m.gap < 0.0 && m.wheel_y < hi + 5e-3 && m.wheel_y > lo - 5e-3)
        {
            return;
        }
        let gap = |y: f64| {
            self.geometry
                .gap_at(pose, side, y)
                .map_or(f64::INFINITY, |m| m.gap)
        };
        let n = ((hi - lo) / FLANGE_SCAN_STEP) as usize;
        let y = |i: usize| lo + i as f64 * FLANGE_SCAN_STEP;
        let (mut g0, mut g1) = (gap(y(0)), gap(y(1)));
        for i in 1..n {
            let g2 = gap(y(i + 1));
            if g1 <= g0 && g1 < g2 && g1 <= MAX_REPORTED_GAP && minima.len() < MAX_MINIMA {
                let (a, b) = (y(i - 1), y(i + 1));
                if !minima
                    .iter()
                    .any(|m| m.wheel_y > a - 1e-4 && m.wheel_y < b + 1e-4)
                {
                    let (ym, gm) = golden(|x| -gap(x), a, b);
                    // A true interior minimum only (not a bracket end or a kink).
                    let h = 1e-5;
                    let interior =
                        ym > a + h && ym < b - h && gap(ym - h) > -gm && gap(ym + h) > -gm;
                    if let Some(m) = self.geometry.gap_at(pose, side, ym).filter(|_| interior) {
                        if !minima.iter().any(|o| (o.wheel_y - m.wheel_y).abs() < 1e-4) {
                            minima.push(m);
                        }
                    }
                }
            }
            (g0, g1) = (g1, g2);
        }
    }

    /// Highest gap (m, along the rail's vertical) between two neighbouring minima: golden
    /// section on the gap function (unimodal between two neighbouring minima).
    fn saddle(&self, pose: &Pose, side: Side, a: &GapMinimum, b: &GapMinimum) -> f64 {
        let gap = |y: f64| {
            self.geometry
                .gap_at(pose, side, y)
                .map_or(f64::INFINITY, |m| m.gap)
        };
        golden(gap, a.wheel_y.min(b.wheel_y), a.wheel_y.max(b.wheel_y)).1
    }

    /// The underlying geometry of `contact::geometry`.
    /// From a rigid contact geometry built by the caller (any gauge height, flange back,
    /// inclination angle; `squeal.contact.patch_table`).
    pub fn from_geometry(geometry: geom::ContactGeometry) -> Self {
        ProfileGeometry {
            flank: geometry.flange_flank(Side::Right),
            geometry,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        }
    }

    pub fn inner(&self) -> &geom::ContactGeometry {
        &self.geometry
    }
}

fn point(side: Side, m: &GapMinimum) -> GeometryPoint {
    GeometryPoint {
        side: side.index(),
        gap: m.normal_gap,
        contact_angle: side.sign() * m.contact_angle,
        rolling_radius: m.rolling_radius,
        position: m.wheel_point,
        wheel_y: m.wheel_y,
        rail_y: m.rail_y,
        curvatures: Curvatures {
            wheel_long: m.contact_angle.cos() / m.rolling_radius,
            wheel_lat: m.wheel_curvature,
            rail_long: 0.0,
            rail_lat: m.rail_curvature,
        },
    }
}

impl ContactGeometry for ProfileGeometry {
    fn points(&self, pose: &WheelsetPose, out: &mut Vec<GeometryPoint>) -> Result<()> {
        let pose = Pose {
            lateral: pose.y,
            vertical: pose.z,
            roll: pose.roll,
            yaw: pose.yaw,
        };
        let id = self.id;
        let hit = LAST.with(|l| {
            let l = l.borrow();
            (l.0 == id && l.1 == pose).then(|| out.extend_from_slice(&l.2))
        });
        if hit.is_some() {
            return Ok(());
        }
        let start = out.len();
        SCRATCH.with(|s| {
            let (scratch, minima) = &mut *s.borrow_mut();
            for side in Side::BOTH {
                self.geometry
                    .gap_minima_below(&pose, side, MAX_REPORTED_GAP, scratch, minima)?;
                self.add_flange_minima(&pose, side, minima);
                // Geometry order along the wheel (tread first, flange last), so that the
                // contact index of a patch does not change with which one is deeper.
                minima.sort_by(|a, b| b.wheel_y.total_cmp(&a.wheel_y));
                let n = minima.len();
                let mut saddle = [f64::INFINITY; MAX_MINIMA];
                for j in 0..n.saturating_sub(1) {
                    if minima[j].gap < 0.0 && minima[j + 1].gap < 0.0 {
                        saddle[j] = self.saddle(&pose, side, &minima[j], &minima[j + 1]);
                    }
                }
                let mut depth = [0.0; MAX_MINIMA];
                zone_depths(
                    &minima[..n],
                    &saddle[..n.saturating_sub(1)],
                    0.0,
                    0.0,
                    &mut depth,
                );
                out.extend(minima.iter().zip(depth).map(|(m, d)| {
                    let mut p = point(side, m);
                    // Zone penetration along the normal (`normal_gap / gap` = cos α).
                    p.gap = if m.gap < 0.0 {
                        -d * m.normal_gap / m.gap
                    } else {
                        m.normal_gap
                    };
                    p
                }));
            }
            Ok::<_, Error>(())
        })?;
        LAST.with(|l| {
            let l = &mut *l.borrow_mut();
            (l.0, l.1) = (id, pose);
            l.2.clear();
            l.2.extend_from_slice(&out[start..]);
        });
        Ok(())
    }

    fn nominal_radius(&self) -> f64 {
        self.geometry.wheelset.wheel_radius
    }

    fn flange(&self) -> Option<geom::FlangeFlank> {
        Some(self.flank)
    }
}

/// Resolves the wheelsets' profile names and the track's rail name into
/// [`ProfileGeometry`]; wheelsets with the same profile, radius and back-to-back share one.
#[derive(Default)]
pub struct ProfileProvider {
    cache: Mutex<Vec<(Key, Arc<ProfileGeometry>)>>,
}

/// Wheel profile, rail profile, gauge, inclination, back-to-back, nominal radius.
type Key = (String, String, f64, f64, f64, f64);

impl ProfileProvider {
    /// The geometry of a wheelset on the track (shared between equal wheelsets).
    pub fn profile_geometry(
        &self,
        ws: &WheelsetData,
        track: &Track,
    ) -> Result<Arc<ProfileGeometry>> {
        let key = (
            ws.profile.clone(),
            track.rail.clone(),
            track.gauge,
            track.inclination,
            ws.back_to_back,
            ws.nominal_radius,
        );
        let mut cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, g)) = cache.iter().find(|(k, _)| *k == key) {
            return Ok(g.clone());
        }
        let g = Arc::new(ProfileGeometry::new(
            &wheel_profile(&ws.profile)?,
            &rail_profile(&track.rail)?,
            track,
            ws.back_to_back,
            ws.nominal_radius,
        )?);
        cache.push((key, g.clone()));
        Ok(g)
    }
}

impl GeometryProvider for ProfileProvider {
    fn geometry(&self, ws: &WheelsetData, track: &Track) -> Result<Arc<dyn ContactGeometry>> {
        Ok(self.profile_geometry(ws, track)?)
    }
}

/// Wheel profile range of the flange root and flange of S1002 (m, wheel coordinate).
pub const FLANGE_REGION: (f64, f64) = (-0.044, -0.026);

/// Rescan step of [`FLANGE_REGION`] (m).
pub const FLANGE_SCAN_STEP: f64 = 0.25e-3;

/// Maximum of a unimodal `f` on `[lo, hi]` by golden section: `(x, f(x))`. 32 steps
/// shrink a 10 mm bracket to 2 nm; the value at a smooth extremum is then exact to
/// `κ dx² ≈ 1e-15` m, far below the gap resolution that matters.
fn golden(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> (f64, f64) {
    let r = 0.618_033_988_749_894_9;
    let (mut x1, mut x2) = (hi - r * (hi - lo), lo + r * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..32 {
        if f1 > f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - r * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + r * (hi - lo);
            f2 = f(x2);
        }
    }
    if f1 > f2 { (x1, f1) } else { (x2, f2) }
}

/// Penetrations of the zones of one wheel (`depth`, m, ≥ 0; along the rail's vertical),
/// continuous in the pose although local minima of the gap are born and merge inside
/// overlapping regions. Minima whose overlap regions connect (the `saddles` between
/// neighbours below zero) form one region; it is split recursively at its highest saddle
/// `L` (the merge tree): the depth between the current level `level` and `L` is shared
/// between the two sides in proportion to their deepest excess `L - g` below the saddle,
/// and each side continues from `L`. A lone minimum gets `level - g`. A minimum born (or
/// vanishing) at a saddle has zero excess and so zero depth, hence zero force and zero
/// slope (`N ∝ δ^1.5`); two separate regions (saddle ≥ 0) are independent zones with
/// `δ = -g`. For a pair: `δ_i = p_i + (-L) p_i/(p_1 + p_2)`, `p_i = L - g_i`.
fn zone_depths(minima: &[GapMinimum], saddles: &[f64], level: f64, share: f64, depth: &mut [f64]) {
    match minima.len() {
        0 => {}
        1 => depth[0] = share + (level - minima[0].gap).max(0.0),
        n => {
            // Highest saddle below the level splits the region; none: independent parts.
            let (j, l) =
                saddles
                    .iter()
                    .copied()
                    .enumerate()
                    .fold(
                        (0, f64::NEG_INFINITY),
                        |b, (i, v)| if v > b.1 { (i, v) } else { b },
                    );
            if l >= level {
                // Disconnected at this level: each side starts afresh (same level, share
                // to the side holding the deepest point, i.e. both keep it if connected above).
                let deep = |m: &[GapMinimum]| m.iter().map(|x| x.gap).fold(f64::INFINITY, f64::min);
                let (left, right) = (deep(&minima[..=j]), deep(&minima[j + 1..]));
                let (sl, sr) = if left <= right {
                    (share, 0.0)
                } else {
                    (0.0, share)
                };
                let _ = n;
                zone_depths(&minima[..=j], &saddles[..j], level, sl, &mut depth[..=j]);
                zone_depths(
                    &minima[j + 1..],
                    &saddles[j + 1..],
                    level,
                    sr,
                    &mut depth[j + 1..],
                );
                return;
            }
            let excess =
                |m: &[GapMinimum]| m.iter().map(|x| (l - x.gap).max(0.0)).fold(0.0, f64::max);
            let (pl, pr) = (excess(&minima[..=j]), excess(&minima[j + 1..]));
            let common = share + (level - l);
            let (sl, sr) = if pl + pr > 0.0 {
                (common * pl / (pl + pr), common * pr / (pl + pr))
            } else {
                (0.5 * common, 0.5 * common)
            };
            zone_depths(&minima[..=j], &saddles[..j], l, sl, &mut depth[..=j]);
            zone_depths(
                &minima[j + 1..],
                &saddles[j + 1..],
                l,
                sr,
                &mut depth[j + 1..],
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::Direction;

    fn geometry() -> ProfileGeometry {
        let t = Track::new(300.0, Direction::Left, 0.0).unwrap();
        ProfileGeometry::new(&Profile::s1002(), &Profile::rail_60e1(), &t, 1.360, 0.46).unwrap()
    }

    fn main_contacts(g: &ProfileGeometry, pose: &WheelsetPose) -> [GeometryPoint; 2] {
        let mut pts = Vec::new();
        g.points(pose, &mut pts).unwrap();
        let deepest = |side: usize| {
            *pts.iter()
                .filter(|p| p.side == side)
                .min_by(|a, b| a.gap.total_cmp(&b.gap))
                .expect("a contact on each wheel")
        };
        [deepest(0), deepest(1)]
    }

    /// A centred wheelset has mirror-symmetric contacts: equal gaps, radii and profile
    /// coordinates, opposite contact angles (rotations about `x`) and lateral positions;
    /// the tread angle is the rail inclination plus the S1002 tread slope, ~+0.03 rad on
    /// the left wheel.
    #[test]
    fn centred_wheelset_is_symmetric() {
        let g = geometry();
        let [l, r] = main_contacts(&g, &WheelsetPose::default());
        assert!((l.gap - r.gap).abs() < 1e-12);
        assert!((l.rolling_radius - r.rolling_radius).abs() < 1e-12);
        assert!((l.wheel_y - r.wheel_y).abs() < 1e-9 && (l.rail_y - r.rail_y).abs() < 1e-9);
        assert!((l.contact_angle + r.contact_angle).abs() < 1e-12);
        assert!(
            l.contact_angle > 0.01 && l.contact_angle < 0.06,
            "{}",
            l.contact_angle
        );
        assert!((l.position[1] + r.position[1]).abs() < 1e-9 && l.position[1] > 0.7);
        assert!(l.position[0].abs() < 1e-12, "no lead without yaw");
        assert!(l.curvatures.rail_lat > 3.0, "60E1 crown R300 region or R80");
    }

    /// Shifting the wheelset towards the right rail (`y < 0`) makes the right wheel's
    /// contact angle grow in magnitude (towards its flange; negative as a rotation about
    /// `x` on the right side), its rolling radius grow and the left one shrink; at 8 mm
    /// the right wheel touches its flange (|δ| ≈ 1.2 rad).
    #[test]
    fn shift_to_the_right_grows_the_right_contact_angle() {
        let g = geometry();
        let mut last = main_contacts(&g, &WheelsetPose::default());
        for y in [-0.002, -0.004] {
            let now = main_contacts(
                &g,
                &WheelsetPose {
                    y,
                    ..Default::default()
                },
            );
            assert!(now[1].contact_angle < last[1].contact_angle, "{y}");
            assert!(now[1].rolling_radius > last[1].rolling_radius);
            assert!(now[0].rolling_radius < last[0].rolling_radius);
            last = now;
        }
        // Lowered so that the flange overlaps: a flange minimum at ~70° on the right wheel.
        let mut pts = Vec::new();
        g.points(
            &WheelsetPose {
                y: -0.009,
                z: -1e-4,
                ..Default::default()
            },
            &mut pts,
        )
        .unwrap();
        let flange = pts
            .iter()
            .filter(|p| p.side == 1)
            .map(|p| p.contact_angle)
            .fold(0.0f64, f64::min);
        assert!(flange < -1.0, "{flange}");
    }

    /// A wheelset yawed nose left (ψ > 0): the left wheel's contact point lies behind the
    /// axle (`x = -l ψ` for a wheel at `+l`), the right one ahead, as the solver needs
    /// (the point lies in the wheel plane).
    #[test]
    fn yawed_wheelset_has_contact_lead() {
        let g = geometry();
        let psi = 5e-3;
        let [l, r] = main_contacts(
            &g,
            &WheelsetPose {
                yaw: psi,
                ..Default::default()
            },
        );
        let expect = -psi * l.position[1];
        assert!(
            (l.position[0] / expect - 1.0).abs() < 0.05,
            "{} {expect}",
            l.position[0]
        );
        assert!((r.position[0] + l.position[0]).abs() < 1e-6);
    }

    /// The zone forces are continuous in the pose across the flange onset, where gap
    /// minima are born and merge inside overlapping regions: a wheelset lowered 80 µm
    /// below its rigid pose at 6.25 mm shift (yaw 0 and ±6 mrad) is swept laterally
    /// ±0.5 mm in 1 µm steps with vertical and roll held. Without the merge-tree depths and
    /// the flange rescan the total normal force of the right wheel jumps by up to 40 % of
    /// itself in one step (a minimum reported with 40 µm penetration at birth). Bound per
    /// step: 5 % + 1.5 kN (the steepest physical variations: the flange root contact
    /// running across the throat, ~2 %/µm, and a zone growing from zero as `δ^1.5`).
    /// One exception remains and is asserted as such: where the deepest point jumps along
    /// a nearly flat valley of the gap (> 2 mm in one step: the S1002 throat conformal with
    /// the 60E1 gauge corner, at yaw 0 here), the minimum-based zone's normal and
    /// curvatures jump with it (a limitation of the multi-Hertzian model).
    #[test]
    fn zone_forces_are_continuous_through_the_flange_onset() {
        use crate::laws::{Material, MultiHertz};
        use crate::wheelrail::NormalLaw;
        let g = geometry();
        let law = MultiHertz::new(&Material::default()).unwrap();
        let mut pts = Vec::new();
        let mut valley_jumps = 0;
        for yaw in [-6e-3, 0.0, 6e-3] {
            let p0 = geom::RigidSolver::new(g.inner())
                .solve(6.25e-3, yaw)
                .unwrap()
                .pose;
            let mut last: Option<(f64, f64)> = None;
            let mut loaded = 0;
            for i in 0..1000 {
                let shift = 5.8e-3 + i as f64 * 1e-6;
                pts.clear();
                g.points(
                    &WheelsetPose {
                        y: -shift,
                        z: p0.vertical - 8e-5,
                        roll: p0.roll,
                        yaw,
                    },
                    &mut pts,
                )
                .unwrap();
                let right = || pts.iter().filter(|p| p.side == 1 && p.gap < 0.0);
                let n: f64 = right()
                    .map(|p| law.patch(-p.gap, &p.curvatures).unwrap().force)
                    .sum();
                let deepest = right()
                    .min_by(|a, b| a.gap.total_cmp(&b.gap))
                    .map_or(0.0, |p| p.wheel_y);
                if let Some((l, ly)) = last.filter(|&(l, _)| l > 1e3) {
                    loaded += 1;
                    if (n - l).abs() >= 0.05 * l + 1.5e3 {
                        assert!(
                            (deepest - ly).abs() > 2e-3,
                            "yaw {yaw} shift {shift}: {l} -> {n}"
                        );
                        valley_jumps += 1;
                    }
                }
                last = Some((n, deepest));
            }
            assert!(loaded > 500, "the sweep must load the wheel: {loaded}");
        }
        assert!(valley_jumps <= 1, "{valley_jumps}");
    }

    #[test]
    fn profile_names() {
        assert!(wheel_profile("s1002").is_ok());
        assert!(rail_profile("UIC60").is_ok() && rail_profile("60e1").is_ok());
        assert!(matches!(wheel_profile("P8"), Err(Error::Input { name, .. }) if name == "profile"));
        assert!(matches!(rail_profile("54E1"), Err(Error::Input { name, .. }) if name == "rail"));
    }
}
