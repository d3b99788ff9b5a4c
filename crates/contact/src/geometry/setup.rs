//! Placement of the profiles: rails at the gauge, wheels on the axle.

use crate::error::{finite, non_negative, positive};
use crate::profiles::{Kind, Profile};
use crate::{Error, Result};

pub use squeal_core::names::Side;

/// Track: gauge (m) measured `gauge_height` (m) below the crown, rail inclination (rad,
/// the head leaning towards the track centre, e.g. `atan(1/40)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Track {
    pub gauge: f64,
    pub gauge_height: f64,
    pub inclination: f64,
}

impl Default for Track {
    /// Standard gauge 1435 mm at 14 mm, rails inclined 1:40.
    fn default() -> Self {
        Track {
            gauge: 1.435,
            gauge_height: 0.014,
            inclination: (1.0_f64 / 40.0).atan(),
        }
    }
}

/// Wheelset: back-to-back distance (m), flange-back position in the wheel profile
/// coordinate (m, negative: towards the flange), nominal rolling radius (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheelset {
    pub back_to_back: f64,
    pub flange_back: f64,
    pub wheel_radius: f64,
}

impl Default for Wheelset {
    fn default() -> Self {
        Wheelset {
            back_to_back: 1.360,
            flange_back: -0.070,
            wheel_radius: 0.46,
        }
    }
}

/// Pre-sampled wheel profile: the scan grid of the gap search.
#[derive(Debug, Clone)]
pub(crate) struct WheelGrid {
    pub y: Vec<f64>,
    pub h: Vec<f64>,
    pub dh: Vec<f64>,
}

/// Everything fixed for a wheelset on a track: profiles and their placement.
#[derive(Debug, Clone)]
pub struct ContactGeometry {
    pub(crate) wheels: [Profile; 2],
    pub(crate) rails: [Profile; 2],
    pub track: Track,
    pub wheelset: Wheelset,
    /// Lateral offset of each wheel's tread datum from the axle centre (m, > 0).
    pub(crate) datum: f64,
    /// Track `|y|` of each rail's profile origin (m) and its height (m) in the track frame.
    pub(crate) rail_origin: [(f64, f64); 2],
    pub(crate) grid: [WheelGrid; 2],
    pub(crate) cos_b: f64,
    pub(crate) sin_b: f64,
}

/// Spacing of the scan that brackets the gap minima (m). Minima less than two steps apart
/// merge into one; the tread, flange-root and flange minima of new profiles lie 10-30 mm
/// apart, and the minima themselves are refined on the exact profiles.
pub const SCAN_STEP: f64 = 1.0e-3;

impl ContactGeometry {
    /// The same wheel and rail profile on both sides.
    pub fn new(wheel: &Profile, rail: &Profile, track: Track, wheelset: Wheelset) -> Result<Self> {
        Self::with_profiles(
            [wheel.clone(), wheel.clone()],
            [rail.clone(), rail.clone()],
            track,
            wheelset,
        )
    }

    /// Individual profiles, `[left, right]`, each in its side-independent convention.
    pub fn with_profiles(
        wheels: [Profile; 2],
        rails: [Profile; 2],
        track: Track,
        wheelset: Wheelset,
    ) -> Result<Self> {
        positive("gauge", track.gauge)?;
        non_negative("gauge_height", track.gauge_height)?;
        finite("inclination", track.inclination)?;
        if track.inclination.abs() > 0.2 {
            return Err(Error::input("inclination", "must be within ±0.2 rad"));
        }
        positive("back_to_back", wheelset.back_to_back)?;
        finite("flange_back", wheelset.flange_back)?;
        positive("wheel_radius", wheelset.wheel_radius)?;
        for (i, w) in wheels.iter().enumerate() {
            if w.kind() != Kind::Wheel {
                return Err(Error::input(
                    "wheel",
                    format!("profile {i} is a rail profile"),
                ));
            }
        }
        for (i, r) in rails.iter().enumerate() {
            if r.kind() != Kind::Rail {
                return Err(Error::input(
                    "rail",
                    format!("profile {i} is a wheel profile"),
                ));
            }
        }
        let datum = 0.5 * wheelset.back_to_back - wheelset.flange_back;
        if !(datum > 0.0 && datum < 0.5 * track.gauge + 0.2) {
            return Err(Error::input(
                "back_to_back",
                "wheels do not fit on the track with this flange_back",
            ));
        }
        let (sin_b, cos_b) = track.inclination.sin_cos();
        let mut rail_origin = [(0.0, 0.0); 2];
        for (k, r) in rails.iter().enumerate() {
            rail_origin[k] = place_rail(r, &track, sin_b, cos_b)?;
        }
        let grid = [sample(&wheels[0])?, sample(&wheels[1])?];
        Ok(ContactGeometry {
            wheels,
            rails,
            track,
            wheelset,
            datum,
            rail_origin,
            grid,
            cos_b,
            sin_b,
        })
    }

    pub fn wheel(&self, side: Side) -> &Profile {
        &self.wheels[side.index()]
    }

    pub fn rail(&self, side: Side) -> &Profile {
        &self.rails[side.index()]
    }
}

fn sample(w: &Profile) -> Result<WheelGrid> {
    let (lo, hi) = w.domain();
    let n = ((hi - lo) / SCAN_STEP).ceil() as usize;
    if n < 3 {
        return Err(Error::input(
            "wheel",
            "profile is narrower than the scan step",
        ));
    }
    let mut g = WheelGrid {
        y: Vec::new(),
        h: Vec::new(),
        dh: Vec::new(),
    };
    // Stay a hair inside the ends: the S1002 flange back has a vertical tangent.
    let (a, b) = (lo + 1e-7, hi - 1e-7);
    for i in 0..=n {
        let y = a + (b - a) * i as f64 / n as f64;
        if let Some(e) = w.eval(y) {
            g.y.push(y);
            g.h.push(e.z);
            g.dh.push(e.dz);
        }
    }
    Ok(g)
}

/// Place a rail: returns the field-positive offset of its origin from the track centre
/// and the origin height, such that the gauge point (the most gauge-side point
/// `gauge_height` below the highest point of the inclined head) is at `gauge / 2` and the
/// highest point at track height 0.
fn place_rail(r: &Profile, track: &Track, sin_b: f64, cos_b: f64) -> Result<(f64, f64)> {
    let (lo, hi) = r.domain();
    // Inclined head: u = y cos β - h sin β, Z = y sin β + h cos β (rotation towards the gauge).
    let at = |y: f64| {
        let h = r.height(y);
        (y * cos_b - h * sin_b, y * sin_b + h * cos_b)
    };
    let n = 4000;
    let ys: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    let itop = (0..=n).fold(0, |m, i| if at(ys[i]).1 > at(ys[m]).1 { i } else { m });
    // Refine the top by golden section on the bracketing samples.
    let (mut a, mut b) = (ys[itop.saturating_sub(1)], ys[(itop + 1).min(n)]);
    for _ in 0..80 {
        let (m1, m2) = (b - (b - a) * 0.618_034, a + (b - a) * 0.618_034);
        if at(m1).1 > at(m2).1 { b = m2 } else { a = m1 }
    }
    let ztop = at(0.5 * (a + b)).1;
    let target = ztop - track.gauge_height;
    // Gauge point: walking from the top towards the gauge side (y decreasing), the first
    // crossing of the gauge level.
    let mut k = itop;
    while k > 0 && at(ys[k]).1 > target {
        k -= 1;
    }
    if at(ys[k]).1 > target {
        return Err(Error::input("gauge_height", "deeper than the rail profile"));
    }
    let (mut a, mut b) = (ys[k], ys[(k + 1).min(n)]);
    for _ in 0..80 {
        let m = 0.5 * (a + b);
        if at(m).1 > target { b = m } else { a = m }
    }
    let ug = at(0.5 * (a + b)).0;
    Ok((0.5 * track.gauge - ug, -ztop))
}

/// S1002 on 60E1 at the default track and wheelset: the unit tests' geometry.
#[cfg(test)]
pub(crate) fn s1002_on_60e1() -> ContactGeometry {
    ContactGeometry::new(
        &Profile::s1002(),
        &Profile::rail_60e1(),
        Track::default(),
        Wheelset::default(),
    )
    .unwrap()
}
