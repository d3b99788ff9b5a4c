//! FASTSIM (Kalker 1982), Kalker's simplified theory with three flexibilities
//! `L1 = 8a/(3 G C11)`, `L2 = 8a/(3 G C22)`, `L3 = π a √(a/b)/(4 G C23)`.
//!
//! Grid: `ny` strips of equal width across `y`; each strip `|x| ≤ a(y)` is divided into
//! `nx` equal cells (Kalker's layout: every strip resolves its own length). Tractions live
//! at the cell centres. Marching from the leading edge `x = a(y)` the traction is updated
//! with the rigid slip at the middle of each step, `p ← p - Δx (ξ/L1 - φ y/L3, η/L2 + φ x/L3)`
//! (exact for the linear slip field), projected on the traction bound `μ p_N` at the
//! centre, and integrated by the midpoint rule. No centre lies on the trailing edge, so the
//! linear regime carries no O(1/nx) loss there.
//! Bound: parabolic `p_N = 2N/(πab)(1 - x²/a² - y²/b²)` (Kalker's FASTSIM) or the Hertz
//! ellipsoid `p_N = 3N/(2πab)√(…)`, scaled by the grid's quadrature so that the discrete
//! pressures sum to exactly N.
//!
//! [`Fastsim`] holds the normalised grid (its only allocation, made once); evaluating
//! forces allocates nothing, so one grid is reused for every patch and call.

use super::patch::Patch;
use crate::error::{Error, Result};
use std::f64::consts::PI;

/// The traction bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    Parabolic,
    Elliptic,
}

impl Bound {
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "parabolic" => Ok(Bound::Parabolic),
            "elliptic" => Ok(Bound::Elliptic),
            _ => Err(Error::input(
                "bound",
                format!("must be \"parabolic\" or \"elliptic\", got {s:?}"),
            )),
        }
    }
}

/// A reusable FASTSIM grid (normalised to the unit circle).
#[derive(Debug, Clone, PartialEq)]
pub struct Fastsim {
    nx: usize,
    ny: usize,
    bound: Bound,
    /// Per strip: `ŷ`, half-length `ŝ = √(1 - ŷ²)`.
    strips: Vec<(f64, f64)>,
    /// Continuum/discrete integral of the bound: scales it so that the discrete normal
    /// pressure carries exactly N (full slip then gives exactly μN on any grid).
    bound_scale: f64,
    /// Per strip and cell centre: normalised bound `q = 1 - x̂² - ŷ²` (or its root).
    bound_q: Vec<f64>,
}

impl Fastsim {
    /// Grid with `nx` steps per strip and `ny` strips (each 2 … 2000).
    pub fn new(nx: usize, ny: usize, bound: Bound) -> Result<Self> {
        for (name, v) in [("nx", nx), ("ny", ny)] {
            if !(2..=2000).contains(&v) {
                return Err(Error::input(name, format!("must be in 2..=2000, got {v}")));
            }
        }
        let mut strips = Vec::with_capacity(ny);
        let mut bound_q = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            let y = -1.0 + (j as f64 + 0.5) * 2.0 / ny as f64;
            let s = (1.0 - y * y).sqrt();
            strips.push((y, s));
            let dx = 2.0 * s / nx as f64;
            for k in 0..nx {
                let x = s - (k as f64 + 0.5) * dx;
                let q = (1.0 - x * x - y * y).max(0.0);
                bound_q.push(match bound {
                    Bound::Parabolic => q,
                    Bound::Elliptic => q.sqrt(),
                });
            }
        }
        // ∫∫ over the unit disc: (1 - r²) -> π/2, √(1 - r²) -> 2π/3.
        let exact = match bound {
            Bound::Parabolic => PI / 2.0,
            Bound::Elliptic => 2.0 * PI / 3.0,
        };
        let dy = 2.0 / ny as f64;
        let discrete: f64 = strips
            .iter()
            .enumerate()
            .map(|(j, &(_, s))| {
                bound_q[j * nx..(j + 1) * nx].iter().sum::<f64>() * 2.0 * s / nx as f64 * dy
            })
            .sum();
        let bound_scale = exact / discrete;
        Ok(Self {
            nx,
            ny,
            bound,
            strips,
            bound_q,
            bound_scale,
        })
    }

    pub fn nx(&self) -> usize {
        self.nx
    }
    pub fn ny(&self) -> usize {
        self.ny
    }
    pub fn bound(&self) -> Bound {
        self.bound
    }

    /// Kalker's flexibilities `[L1, L2, L3]` (m/Pa) of a patch.
    pub fn flexibilities(patch: &Patch) -> [f64; 3] {
        let (a, b, g) = (patch.a, patch.b, patch.shear_modulus);
        let c = patch.stiffness.c;
        [
            8.0 * a / (3.0 * g * c[0]),
            8.0 * a / (3.0 * g * c[1]),
            PI * a * (a / b).sqrt() / (4.0 * g * c[2]),
        ]
    }

    /// `[Fx, Fy, Mz]` (forces on the wheel, Kalker's signs) for Coulomb friction μ.
    pub fn force(&self, patch: &Patch, creepage: [f64; 3], mu: f64) -> [f64; 3] {
        self.force_flex(patch, creepage, mu, Self::flexibilities(patch))
    }

    /// As [`Fastsim::force`] with the flexibilities `[L1, L2, L3]` (m/Pa) given, e.g. to
    /// reproduce another code's (CONTACT blends them with creepage) or a reduced slope.
    pub fn force_flex(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        mu: f64,
        flex: [f64; 3],
    ) -> [f64; 3] {
        let [xi, eta, phi] = creepage;
        let (a, b, n) = (patch.a, patch.b, patch.normal_force);
        let [l1, l2, l3] = flex;
        let p0 = match self.bound {
            Bound::Parabolic => 2.0 * n / (PI * a * b),
            Bound::Elliptic => 1.5 * n / (PI * a * b),
        };
        let gmax = mu.max(0.0) * p0 * self.bound_scale;
        let dy = 2.0 * b / self.ny as f64;
        let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
        for (j, &(yh, sh)) in self.strips.iter().enumerate() {
            let y = b * yh;
            let dx = 2.0 * a * sh / self.nx as f64;
            let wx = dx * (xi / l1 - phi * y / l3); // constant along the strip
            let wy0 = dx * eta / l2;
            let wyx = dx * phi / l3;
            let q = &self.bound_q[j * self.nx..(j + 1) * self.nx];
            let (mut px, mut py) = (0.0_f64, 0.0_f64);
            let (mut sx, mut sy, mut sm) = (0.0, 0.0, 0.0);
            let x_lead = a * sh;
            for (k, &qk) in q.iter().enumerate() {
                let xc = x_lead - (k as f64 + 0.5) * dx;
                if k == 0 {
                    // half step from the leading edge, slip at its middle
                    px -= 0.5 * wx;
                    py -= 0.5 * (wy0 + wyx * (x_lead - 0.25 * dx));
                } else {
                    px -= wx;
                    py -= wy0 + wyx * (xc + 0.5 * dx);
                }
                let g = gmax * qk;
                let t2 = px * px + py * py;
                if t2 > g * g {
                    let s = g / t2.sqrt();
                    px *= s;
                    py *= s;
                }
                sx += px;
                sy += py;
                sm += xc * py;
            }
            let da = dx * dy;
            fx += sx * da;
            fy += sy * da;
            mz += (sm - y * sx) * da;
        }
        [fx, fy, mz]
    }
}
