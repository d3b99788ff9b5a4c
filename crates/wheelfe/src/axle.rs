//! The axle of a wheelset as a beam: axial bar, torsion and Timoshenko bending elements.
//!
//! Half an axle, from the wheelset's mid-plane out to its end, in the wheel's frame (`z`
//! axial towards the field side, zero at the tread datum). A stepped solid round section
//! (`segments`), the bearing restraint at the journal (`restraint`, springs per journal).
//!
//! Elements (2 nodes, physical 3-D matrices):
//! * axial bar and torsion: linear, `EA/L`, `ρAL/6 [2 1; 1 2]`; `GJ/L`, `ρJL/6 [2 1; 1 2]`;
//! * bending: Timoshenko, the interdependent-interpolation element of Friedman & Kosmatka
//!   ("An improved two-node Timoshenko beam finite element", Computers & Structures 47, 1993):
//!   exact static stiffness (Przemieniecki, *Theory of Matrix Structural Analysis*, 1968,
//!   §5.6) with `Φ = 12EI/(κGAL²)`, consistent mass from the same shape functions
//!   (translation and rotary inertia), shear coefficient of a solid circle
//!   `κ = 6(1 + ν)/(7 + 6ν)` (Cowper, J. Appl. Mech. 33, 1966).
//!
//! DOFs per node: `[u, φ]` (axial, twist) for n = 0, `[w, ψ]` (lateral, section rotation
//! `ψ ≈ dw/dz`) for n = 1.

use crate::element::Material;
use crate::{Error, Result};
use std::f64::consts::PI;

/// Springs of one journal's bearing and primary suspension (N/m), to ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Restraint {
    /// Along the axle (n = 0).
    pub axial: f64,
    /// Normal to the axle, the same in every direction (n = 1: the axisymmetric model
    /// cannot hold different vertical and longitudinal springs).
    pub radial: f64,
}

impl Restraint {
    /// A free–free wheelset.
    pub const FREE: Restraint = Restraint {
        axial: 0.0,
        radial: 0.0,
    };

    /// The x60's primary suspension per axlebox (`crates/curving/src/vehicles/x60.toml`,
    /// itself an assumption): 5 MN/m lateral (axial here), and the mean of 20 MN/m
    /// longitudinal and 1.2 MN/m vertical (radial here, one value for both directions).
    pub const X60: Restraint = Restraint {
        axial: 5.0e6,
        radial: 0.5 * (20.0e6 + 1.2e6),
    };
}

/// Half a stepped solid axle, mid-plane to end.
#[derive(Debug, Clone, PartialEq)]
pub struct Axle {
    /// `z` of the wheelset's mid-plane (m; on the gauge side of the wheel, `z < hub`).
    pub mid_plane: f64,
    /// `[z_from, z_to, radius]` (m), contiguous from `mid_plane` outwards.
    pub segments: Vec<[f64; 3]>,
    pub material: Material,
    /// `z` of the bearing centre, where the restraint acts.
    pub journal: f64,
    pub restraint: Restraint,
    /// Largest element length (m).
    pub element_length: f64,
}

impl Axle {
    /// A plausible solid EMU axle for the x60 wheel (the drawing is not published): back to
    /// back 1360 mm (x60.toml), so the mid-plane is 750 mm from the tread datum; body Ø170,
    /// wheel seat Ø195 (the wheel's bore) under the hub z = −120 … +55 mm, dust-guard seat
    /// Ø165, journal Ø130 with the bearing centre 1.0 m from the track centre (x60.toml's
    /// axlebox position), axle end 85 mm beyond it. Brake discs, gears and axleboxes are not
    /// modelled.
    pub fn x60() -> Self {
        let mid = -0.750;
        Axle {
            mid_plane: mid,
            segments: vec![
                [mid, -0.120, 0.085],
                [-0.120, 0.055, 0.0975],
                [0.055, 0.165, 0.0825],
                [0.165, 0.335, 0.065],
            ],
            material: Material::STEEL,
            journal: mid + 1.0,
            restraint: Restraint::X60,
            element_length: 0.01,
        }
    }

    /// Check the description; errors name the field.
    pub fn check(&self) -> Result<()> {
        use contact::error::{finite, non_negative, positive};
        self.material.validated()?;
        finite("axle.mid_plane", self.mid_plane)?;
        finite("axle.journal", self.journal)?;
        positive("axle.element_length", self.element_length)?;
        non_negative("axle.restraint.axial", self.restraint.axial)?;
        non_negative("axle.restraint.radial", self.restraint.radial)?;
        if self.segments.is_empty() {
            return Err(Error::input("axle.segments", "no segments"));
        }
        let mut z = self.mid_plane;
        for (i, s) in self.segments.iter().enumerate() {
            let tol = 1e-9 * (1.0 + z.abs());
            if (s[0] - z).abs() > tol
                || s[1] <= s[0]
                || s[0].is_nan()
                || s[1].is_nan()
                || !(s[2].is_finite() && s[2] > 0.0)
            {
                return Err(Error::input(
                    "axle.segments",
                    format!(
                        "segment {i} must start where the last ended ({z} m), end beyond its \
                         start and have a radius > 0"
                    ),
                ));
            }
            z = s[1];
        }
        if !(self.journal > self.mid_plane && self.journal <= self.end()) {
            return Err(Error::input(
                "axle.journal",
                "must lie on the axle beyond the mid-plane",
            ));
        }
        Ok(())
    }

    /// `z` of the axle's end.
    pub fn end(&self) -> f64 {
        self.segments.last().map_or(self.mid_plane, |s| s[1])
    }

    /// Radius of the section at `z` (the first segment holding it).
    pub fn radius_at(&self, z: f64) -> f64 {
        self.segments
            .iter()
            .find(|s| z <= s[1])
            .or(self.segments.last())
            .map_or(0.0, |s| s[2])
    }

    /// Beam nodes: the mid-plane, the segment ends, the journal, the given `required`
    /// positions (the bore nodes), subdivided to at most `element_length`; ascending.
    pub fn nodes(&self, required: &[f64]) -> Vec<f64> {
        let mut z: Vec<f64> = vec![self.mid_plane, self.journal];
        z.extend(self.segments.iter().map(|s| s[1]));
        z.extend_from_slice(required);
        z.sort_by(f64::total_cmp);
        let tol = 1e-9;
        z.dedup_by(|a, b| (*a - *b).abs() <= tol);
        let mut out = vec![z[0]];
        for w in z.windows(2) {
            let k = ((w[1] - w[0]) / self.element_length).ceil().max(1.0) as usize;
            for i in 1..=k {
                out.push(w[0] + (w[1] - w[0]) * i as f64 / k as f64);
            }
        }
        out
    }
}

/// Section of a solid circle of radius `r`: area, second moment, polar moment.
fn section(r: f64) -> (f64, f64, f64) {
    let a = PI * r * r;
    let i = 0.25 * PI * r.powi(4);
    (a, i, 2.0 * i)
}

/// Axial and torsion element of length `l`, radius `r`: `(k, m)` of `[u1, u2]` for
/// `torsion = false`, `[φ1, φ2]` for `torsion = true` (2 × 2 row-major).
pub fn bar(l: f64, r: f64, mat: &Material, torsion: bool) -> ([f64; 4], [f64; 4]) {
    let (a, _, j) = section(r);
    let g = mat.youngs_modulus / (2.0 * (1.0 + mat.poisson));
    let (stiff, inertia) = if torsion {
        (g * j, mat.density * j)
    } else {
        (mat.youngs_modulus * a, mat.density * a)
    };
    let k = stiff / l;
    let m = inertia * l / 6.0;
    ([k, -k, -k, k], [2.0 * m, m, m, 2.0 * m])
}

/// Timoshenko bending element of length `l`, radius `r`, DOFs `[w1, ψ1, w2, ψ2]`:
/// `(k, m, m_translation)` (4 × 4 row-major; `m_translation` the `ρA` part of the mass
/// alone, which the spinning terms need).
pub fn timoshenko(l: f64, r: f64, mat: &Material) -> ([f64; 16], [f64; 16], [f64; 16]) {
    let (a, i, _) = section(r);
    let (e, nu, rho) = (mat.youngs_modulus, mat.poisson, mat.density);
    let g = e / (2.0 * (1.0 + nu));
    let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
    let phi = 12.0 * e * i / (kappa * g * a * l * l);
    let c = e * i / ((1.0 + phi) * l.powi(3));
    let l2 = l * l;
    let k = [
        12.0,
        6.0 * l,
        -12.0,
        6.0 * l,
        6.0 * l,
        (4.0 + phi) * l2,
        -6.0 * l,
        (2.0 - phi) * l2,
        -12.0,
        -6.0 * l,
        12.0,
        -6.0 * l,
        6.0 * l,
        (2.0 - phi) * l2,
        -6.0 * l,
        (4.0 + phi) * l2,
    ]
    .map(|v| c * v);
    // Shape functions of w and ψ (Friedman & Kosmatka 1993), ξ = x/L.
    let d = 1.0 / (1.0 + phi);
    let nw = |x: f64| {
        [
            d * (2.0 * x.powi(3) - 3.0 * x * x - phi * x + 1.0 + phi),
            d * l * (x.powi(3) - (2.0 + 0.5 * phi) * x * x + (1.0 + 0.5 * phi) * x),
            -d * (2.0 * x.powi(3) - 3.0 * x * x - phi * x),
            d * l * (x.powi(3) - (1.0 - 0.5 * phi) * x * x - 0.5 * phi * x),
        ]
    };
    let npsi = |x: f64| {
        [
            6.0 * d / l * (x * x - x),
            d * (3.0 * x * x - (4.0 + phi) * x + 1.0 + phi),
            -6.0 * d / l * (x * x - x),
            d * (3.0 * x * x - (2.0 - phi) * x),
        ]
    };
    // 4-point Gauss–Legendre on [0, 1]: exact for the degree-6 products.
    const G: [(f64, f64); 4] = [
        (0.069_431_844_202_973_7, 0.173_927_422_568_726_9),
        (0.330_009_478_207_571_9, 0.326_072_577_431_273_1),
        (0.669_990_521_792_428_1, 0.326_072_577_431_273_1),
        (0.930_568_155_797_026_3, 0.173_927_422_568_726_9),
    ];
    let (mut m, mut mt) = ([0.0; 16], [0.0; 16]);
    for (x, w) in G {
        let (a_w, a_p) = (nw(x), npsi(x));
        for p in 0..4 {
            for q in 0..4 {
                let t = w * l * rho * a * a_w[p] * a_w[q];
                mt[p * 4 + q] += t;
                m[p * 4 + q] += t + w * l * rho * i * a_p[p] * a_p[q];
            }
        }
    }
    (k, m, mt)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One element: cantilever tip deflection `PL³/3EI + PL/κGA` (exact for the
    /// interdependent interpolation), rigid translation carries the mass `ρAL`, rigid
    /// rotation is strain-free.
    #[test]
    fn timoshenko_element_is_exact_statically() {
        let mat = Material::STEEL;
        let (l, r) = (0.3, 0.05);
        let (k, m, mt) = timoshenko(l, r, &mat);
        let (a, i, _) = section(r);
        let g = mat.youngs_modulus / 2.6;
        let kappa = 6.0 * 1.3 / (7.0 + 1.8);
        // Clamp node 1, tip load P at w2: solve the 2 × 2 block of (w2, ψ2).
        let (k22, k23, k33) = (k[10], k[11], k[15]);
        let det = k22 * k33 - k23 * k23;
        let w2 = k33 / det;
        let exact = l.powi(3) / (3.0 * mat.youngs_modulus * i) + l / (kappa * g * a);
        assert!((w2 - exact).abs() < 1e-12 * exact, "{w2} vs {exact}");
        let t = [1.0, 0.0, 1.0, 0.0];
        let mass: f64 = (0..4)
            .flat_map(|p| (0..4).map(move |q| (p, q)))
            .map(|(p, q)| t[p] * mt[p * 4 + q] * t[q])
            .sum();
        let exact_mass = mat.density * a * l;
        assert!((mass - exact_mass).abs() < 1e-12 * exact_mass);
        let rot = [-0.5 * l, 1.0, 0.5 * l, 1.0];
        for p in 0..4 {
            let f: f64 = (0..4).map(|q| k[p * 4 + q] * rot[q]).sum();
            assert!(f.abs() < 1e-6 * k[0] * l, "{f}");
            let s: f64 = (0..4).map(|q| m[p * 4 + q] - m[q * 4 + p]).sum();
            assert!(s.abs() < 1e-15 * m[0]);
        }
    }

    #[test]
    fn x60_axle_is_valid_and_nodes_hold_the_required_points() {
        let a = Axle::x60();
        a.check().unwrap();
        let z = a.nodes(&[-0.1, 0.0123]);
        assert!(
            z.windows(2)
                .all(|w| w[1] > w[0] && w[1] - w[0] <= 0.01 + 1e-12)
        );
        for p in [-0.75, -0.1, 0.0123, 0.25, 0.335] {
            assert!(z.iter().any(|&q| (q - p).abs() < 1e-9), "{p}");
        }
        assert_eq!(a.radius_at(0.0), 0.0975);
        let mut bad = a.clone();
        bad.segments[1][0] = -0.1;
        assert!(matches!(bad.check(), Err(Error::Input { name, .. }) if name == "axle.segments"));
    }
}
