//! Parametric railway wheel cross-section.
//!
//! Axial coordinate `z` positive towards the field side, zero at the tread datum (taping
//! line, 70 mm from the flange back), so that the profile coordinate is `y = z`. The web is
//! straight between its junctions with the hub and rim (a conical web when the two
//! offsets differ), with 45° chamfers standing in for the fillets.

use crate::outline::Outline;
use crate::{Error, Result};

/// Distance of the tread datum from the flange back (EN 13715).
pub const DATUM_FROM_FLANGE_BACK: f64 = 0.070;

/// Dimensions of a wheel cross-section (m).
#[derive(Debug, Clone, PartialEq)]
pub struct WheelGeometry {
    /// Diameter at the tread datum.
    pub nominal_diameter: f64,
    /// Rim width, flange back to field-side face.
    pub rim_width: f64,
    /// Radial rim thickness at the field-side face: datum radius minus rim inner radius.
    pub rim_thickness: f64,
    /// Web thickness where it meets the rim and the hub.
    pub web_thickness_rim: f64,
    pub web_thickness_hub: f64,
    /// Axial position `z` of the web mid-plane at the rim and at the hub.
    pub web_offset_rim: f64,
    pub web_offset_hub: f64,
    /// Hub bore (axle seat) radius and hub outer radius.
    pub bore_radius: f64,
    pub hub_radius: f64,
    /// Hub axial extent `[z_min, z_max]`.
    pub hub_z: [f64; 2],
    /// Size of the 45° chamfers replacing the web fillets.
    pub fillet: f64,
}

/// The rim's field-side corner `(y, h)` (m) beyond the standard profile, which ends at
/// y = +60 mm on its 1:15 chamfer: a 5 mm chamfer to the face at +65 mm, 5.5 mm below the
/// datum.
const FIELD_CORNER: [f64; 2] = [0.065, -0.0055];
/// Largest distance of the running-surface polyline from the analytic S1002 (m).
const PROFILE_TOLERANCE: f64 = 2e-5;
/// Shortest polyline segment (m), so that the mesher is not forced into slivers.
const MIN_SEGMENT: f64 = 2e-4;

/// The S1002 running surface of `contact::profiles::s1002` (EN 13715) as a polyline `(y, h)`
/// (m; y from the tread datum, negative towards the flange; h = radius above the datum
/// radius), field side first: each of the standard's sections is bisected until every chord
/// is within [`PROFILE_TOLERANCE`] of the curve (measured normal to the chord, so the vertical
/// end of the flange-back arc is handled too).
pub fn s1002_polyline() -> Vec<[f64; 2]> {
    use contact::profiles::s1002;
    let h = |y: f64| s1002::eval(y).map_or(f64::NAN, |e| e.0);
    fn refine(h: &dyn Fn(f64) -> f64, a: f64, b: f64, out: &mut Vec<[f64; 2]>) {
        let m = 0.5 * (a + b);
        let (pa, pb, pm) = ([a, h(a)], [b, h(b)], [m, h(m)]);
        let (dy, dh) = (pb[0] - pa[0], pb[1] - pa[1]);
        let dist = (dy * (pm[1] - pa[1]) - dh * (pm[0] - pa[0])).abs() / dy.hypot(dh);
        if dist > PROFILE_TOLERANCE && (a - b).abs() > 2.0 * MIN_SEGMENT {
            refine(h, a, m, out);
            refine(h, m, b, out);
        } else {
            out.push(pb);
        }
    }
    // The section ends and the datum y = 0 (the nominal rolling radius) are vertices.
    let mut ends: Vec<f64> = s1002::section_bounds().to_vec();
    ends.push(0.0);
    ends.sort_by(|a, b| b.total_cmp(a));
    let mut out = vec![[ends[0], h(ends[0])]];
    for w in ends.windows(2) {
        refine(&h, w[0], w[1], &mut out);
    }
    out
}

impl WheelGeometry {
    /// The built-in wheels: `"x60"`, an EMU wheel of the Stockholm X60 class (see docs).
    pub fn named(name: &str) -> Result<Self> {
        match name {
            "x60" => Ok(Self::x60()),
            other => Err(Error::input(
                "name",
                format!("unknown wheel `{other}` (known: x60)"),
            )),
        }
    }

    /// A plausible new EMU wheel, 860 mm at the tread datum, straight central web; see docs/wheelfe.md for the
    /// choice of each dimension.
    pub fn x60() -> Self {
        WheelGeometry {
            nominal_diameter: 0.860,
            rim_width: 0.135,
            rim_thickness: 0.065,
            web_thickness_rim: 0.034,
            web_thickness_hub: 0.044,
            web_offset_rim: 0.0,
            web_offset_hub: 0.0,
            bore_radius: 0.0975,
            hub_radius: 0.140,
            hub_z: [-0.120, 0.055],
            fillet: 0.012,
        }
    }

    /// Datum (nominal rolling) radius.
    pub fn nominal_radius(&self) -> f64 {
        0.5 * self.nominal_diameter
    }

    /// Radius of the rim's inner surface.
    pub fn rim_inner_radius(&self) -> f64 {
        self.nominal_radius() - self.rim_thickness
    }

    fn check(&self) -> Result<()> {
        use contact::error::{finite, positive};
        positive("nominal_diameter", self.nominal_diameter)?;
        positive("rim_width", self.rim_width)?;
        positive("rim_thickness", self.rim_thickness)?;
        positive("web_thickness_rim", self.web_thickness_rim)?;
        positive("web_thickness_hub", self.web_thickness_hub)?;
        finite("web_offset_rim", self.web_offset_rim)?;
        finite("web_offset_hub", self.web_offset_hub)?;
        positive("bore_radius", self.bore_radius)?;
        positive("hub_radius", self.hub_radius)?;
        finite("hub_z", self.hub_z[0])?;
        finite("hub_z", self.hub_z[1])?;
        contact::error::non_negative("fillet", self.fillet)?;
        let bad = |name: &str, why: &str| Err(Error::input(name, why.to_string()));
        let field = self.rim_width - DATUM_FROM_FLANGE_BACK;
        if field < 0.065 - 1e-9 {
            return bad(
                "rim_width",
                "must be at least 135 mm to hold the S1002 tread (y up to +65 mm)",
            );
        }
        if self.hub_radius <= self.bore_radius {
            return bad("hub_radius", "must exceed bore_radius");
        }
        if self.rim_inner_radius() <= self.hub_radius + 2.0 * self.fillet {
            return bad(
                "rim_thickness",
                "leaves no room for the web between hub and rim",
            );
        }
        if self.rim_thickness <= 0.0155 {
            return bad(
                "rim_thickness",
                "must exceed the field-side chamfer depth (5.5 mm) by 10 mm",
            );
        }
        if self.hub_z[1] <= self.hub_z[0] {
            return bad("hub_z", "needs z_min < z_max");
        }
        let (wr, wh) = (0.5 * self.web_thickness_rim, 0.5 * self.web_thickness_hub);
        let f = self.fillet;
        if self.web_offset_rim - wr - f <= -DATUM_FROM_FLANGE_BACK
            || self.web_offset_rim + wr + f >= field
        {
            return bad(
                "web_offset_rim",
                "the web (with fillets) must meet the rim within its width",
            );
        }
        if self.web_offset_hub - wh - f <= self.hub_z[0]
            || self.web_offset_hub + wh + f >= self.hub_z[1]
        {
            return bad(
                "web_offset_hub",
                "the web (with fillets) must meet the hub within its width",
            );
        }
        Ok(())
    }

    /// The closed cross-section `(r, z)`.
    pub fn outline(&self) -> Result<Outline> {
        self.check()?;
        let r0 = self.nominal_radius();
        let (rb, rh, ri) = (self.bore_radius, self.hub_radius, self.rim_inner_radius());
        let (wr, wh, f) = (
            0.5 * self.web_thickness_rim,
            0.5 * self.web_thickness_hub,
            self.fillet,
        );
        let (zr, zh) = (self.web_offset_rim, self.web_offset_hub);
        let z_back = -DATUM_FROM_FLANGE_BACK;
        let z_field = self.rim_width - DATUM_FROM_FLANGE_BACK;
        let mut p: Vec<[f64; 2]> = vec![
            [rb, self.hub_z[0]],
            [rb, self.hub_z[1]],
            [rh, self.hub_z[1]],
        ];
        // Field-side web face, hub to rim.
        if f > 0.0 {
            p.push([rh, zh + wh + f]);
        }
        p.push([rh + f, zh + wh]);
        p.push([ri - f, zr + wr]);
        if f > 0.0 {
            p.push([ri, zr + wr + f]);
        }
        p.push([ri, z_field]);
        // Running surface, field side to flange back.
        if z_field > FIELD_CORNER[0] + 1e-9 {
            p.push([r0 + FIELD_CORNER[1], z_field]);
        }
        p.push([r0 + FIELD_CORNER[1], FIELD_CORNER[0]]);
        for q in s1002_polyline() {
            p.push([r0 + q[1], q[0]]);
        }
        // Flange back and the gauge side of the rim.
        p.push([ri, z_back]);
        if f > 0.0 {
            p.push([ri, zr - wr - f]);
        }
        p.push([ri - f, zr - wr]);
        p.push([rh + f, zh - wh]);
        if f > 0.0 {
            p.push([rh, zh - wh - f]);
        }
        p.push([rh, self.hub_z[0]]);
        p.push(p[0]);
        Outline::new(&p)
    }

    /// Profile positions `y` (m) where the modal table samples the shapes: −40 … +40 mm in
    /// 5 mm steps, from the flange flank across the tread (index 8 is the datum, y = 0).
    pub fn tread_positions() -> Vec<f64> {
        (-8..=8).map(|i| i as f64 * 0.005).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn x60_outline_is_valid_and_profile_keys_hold() {
        let g = WheelGeometry::x60();
        let o = g.outline().unwrap();
        let r0 = g.nominal_radius();
        assert!((o.outer_radius_at(0.0).unwrap() - r0).abs() < 1e-12);
        // EN 13715: flange thickness 32.5 mm at 10 mm above the datum, flange height 28 mm
        // (the tip at y = −55 mm), the flange back at y = −70 mm; the polyline is within
        // 0.02 mm of the analytic profile, plus the analytic profile's own 0.01 mm.
        let h10 = o.outer_radius_at(-0.0375).unwrap() - r0;
        assert!((h10 - 0.010).abs() < 3e-5, "{h10}");
        let top = o.outer_radius_at(-0.055).unwrap() - r0;
        assert!((top - 0.028).abs() < 3e-5, "{top}");
        // Every polyline vertex lies on the analytic profile.
        let line = s1002_polyline();
        assert!(line.len() > 20 && line.len() < 400, "{}", line.len());
        for q in &line {
            let z = contact::profiles::s1002::eval(q[0]).unwrap().0;
            assert!((q[1] - z).abs() < 1e-12);
        }
        assert!(WheelGeometry::named("nope").is_err());
        let mut bad = g.clone();
        bad.web_offset_rim = 0.06;
        assert!(
            matches!(bad.outline(), Err(Error::Input { name, .. }) if name == "web_offset_rim")
        );
    }
}
