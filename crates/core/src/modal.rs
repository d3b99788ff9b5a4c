//! The wheel modal table: the interface between the wheel FE (`wheelfe`) and the squeal model.
//!
//! Shapes are given for a wheel modelled as a **left** wheel, at the circumferential
//! position of the contact (θ = 0, bottom of the wheel), in the frame
//! `x` forward (circumferential), `y` axial positive towards the **field side** (= left for a
//! left wheel), `z` radial **up**, towards the axle (into the wheel for a tread contact).
//! A consumer treating a right wheel mirrors `y` (which flips `u_y`, `rot_x` and `rot_z`).
//!
//! Each mode is mass-normalised as a 3-D mode of the whole wheel (`ψᵀ M ψ = 1` with the
//! circumferential integral included: a factor π for n ≥ 1, 2π for n = 0), so the shapes are
//! in 1/√kg (translations) and rad/(m·√kg) (rotations).
//! For n ≥ 1 both members of each pair are present: the `Cos` family has `u_r, u_z ∝ cos nθ`,
//! `u_θ ∝ sin nθ`; the `Sin` family the swap. At θ = 0 a `Cos` mode therefore has no
//! circumferential displacement and a `Sin` mode only circumferential displacement.

use crate::error::{Error, Result};
use crate::named;
use crate::validate::finite;

/// Which member of a pair of modes with `n ≥ 1` nodal diameters (`Axisymmetric` for `n = 0`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ModeFamily {
    Axisymmetric,
    Cos,
    Sin,
}

named!(ModeFamily, "family", Axisymmetric => "axisymmetric", Cos => "cos", Sin => "sin");

/// Dominant motion of the rim, as in the paper's Table 1 naming: axial `(n, m)`,
/// radial `(n, R)`, circumferential `(n, C)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ModeType {
    Axial,
    Radial,
    Circumferential,
}

named!(ModeType, "mode_type", Axial => "axial", Radial => "radial", Circumferential => "circumferential");

/// One mode of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Natural frequency (Hz).
    pub frequency: f64,
    /// Viscous damping ratio ζ.
    pub damping: f64,
    /// Number of nodal diameters n.
    pub nodal_diameters: u32,
    /// Number of nodal circles m (for axial modes).
    pub nodal_circles: u32,
    pub family: ModeFamily,
    pub kind: ModeType,
}

/// A point across the tread where the shapes are given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TreadPoint {
    /// Lateral coordinate on the wheel profile, from the tread datum (m, negative towards
    /// the flange; same convention as `contact::profiles`).
    pub y: f64,
    /// Radius of the point on the running surface (m).
    pub r: f64,
}

/// Mass-normalised shape at one point: `[u_x, u_y, u_z, rot_x, rot_y, rot_z]`.
pub type Shape = [f64; 6];

/// Modes of one wheel and their shapes at points across the tread.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalTable {
    pub modes: Vec<Mode>,
    pub points: Vec<TreadPoint>,
    /// `shapes[mode][point]`.
    pub shapes: Vec<Vec<Shape>>,
}

/// Check the table's consistency: dimensions, finiteness, strictly increasing `y`, pairs.
pub fn validate_table(t: &ModalTable) -> Result<()> {
    if t.points.is_empty() {
        return Err(Error::input("table.points", "no tread points"));
    }
    if t.shapes.len() != t.modes.len() {
        return Err(Error::input(
            "table.shapes",
            format!("{} shape rows for {} modes", t.shapes.len(), t.modes.len()),
        ));
    }
    for (r, row) in t.shapes.iter().enumerate() {
        if row.len() != t.points.len() {
            return Err(Error::input(
                "table.shapes",
                format!(
                    "mode {r}: {} points, expected {}",
                    row.len(),
                    t.points.len()
                ),
            ));
        }
        for s in row {
            for &v in s {
                finite("table.shapes", v)?;
            }
        }
    }
    for w in t.points.windows(2) {
        if w[1].y.partial_cmp(&w[0].y) != Some(std::cmp::Ordering::Greater) {
            return Err(Error::input(
                "table.points",
                "tread points must have strictly increasing y",
            ));
        }
    }
    for p in &t.points {
        finite("table.points.y", p.y)?;
        if !(p.r.is_finite() && p.r > 0.0) {
            return Err(Error::input(
                "table.points.r",
                "radii must be finite and > 0",
            ));
        }
    }
    let mut n_max = 0;
    for m in &t.modes {
        n_max = n_max.max(m.nodal_diameters);
    }
    for n in 1..=n_max {
        let count = |f: ModeFamily| {
            t.modes
                .iter()
                .filter(|m| m.nodal_diameters == n && m.family == f)
                .count()
        };
        if count(ModeFamily::Cos) != count(ModeFamily::Sin) {
            return Err(Error::input(
                "table.modes",
                format!("n = {n}: cos and sin members of the pairs do not match"),
            ));
        }
    }
    Ok(())
}
