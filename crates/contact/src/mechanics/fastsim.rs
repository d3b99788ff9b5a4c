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

/// How FASTSIM's flexibilities are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Flexibility {
    /// `L1` for ξ, `L2` for η, `L3` for φ (the project's default; the Monte Carlo results
    /// are computed with it).
    #[default]
    PerDirection,
    /// CONTACT's FASTSIM (Vollebregt's blending of Kalker's proposal for combined creepage):
    /// Kalker's combined flexibility `L_c = (ξ² + η² + ψ²)/(ξ²/L1 + η²/L2 + ψ²/L3)`, with the
    /// spin scaled as `ψ = φ (πa²/4)/(8a/3)`, replaces the three flexibilities gradually with
    /// the creepage: `L_i ← (1 - w) L_i + w L_c`, `w = min(1, r/3)`,
    /// `r = √((ξ² + η²)/(ξ_c² + η_c²))`, with the characteristic creepages
    /// `ξ_c = μN/(G c² C11)`, `η_c = μN/(G c² C22)`, `c² = ab` (μ: the one passed to the force).
    Blended,
}

impl Flexibility {
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "per_direction" => Ok(Flexibility::PerDirection),
            "blended" => Ok(Flexibility::Blended),
            _ => Err(Error::input(
                "flexibility",
                format!("must be \"per_direction\" or \"blended\", got {s:?}"),
            )),
        }
    }
}

/// Strips marched in lockstep: independent dependency chains the CPU overlaps (and
/// vectorises); a strip alone is latency-bound by its sqrt/div chain.
const LANES: usize = 8;

/// A reusable FASTSIM grid (normalised to the unit circle).
#[derive(Debug, Clone, PartialEq)]
pub struct Fastsim {
    nx: usize,
    ny: usize,
    bound: Bound,
    /// Per group of [`LANES`] strips (padded with empty strips): `ŷ` and half-length `ŝ = √(1 - ŷ²)`.
    groups: Vec<([f64; LANES], [f64; LANES])>,
    /// Continuum/discrete integral of the bound: scales it so that the discrete normal
    /// pressure carries exactly N (full slip then gives exactly μN on any grid).
    bound_scale: f64,
    /// Per group, cell centre and lane: normalised bound `q = 1 - x̂² - ŷ²` (or its root).
    bound_q: Vec<[f64; LANES]>,
    flexibility: Flexibility,
}

impl Fastsim {
    /// Grid with `nx` cells per strip and `ny` strips (each 2 … 2000).
    pub fn new(nx: usize, ny: usize, bound: Bound) -> Result<Self> {
        for (name, v) in [("nx", nx), ("ny", ny)] {
            if !(2..=2000).contains(&v) {
                return Err(Error::input(name, format!("must be in 2..=2000, got {v}")));
            }
        }
        let ngroups = ny.div_ceil(LANES);
        let mut groups = Vec::with_capacity(ngroups);
        let mut bound_q = vec![[0.0; LANES]; ngroups * nx];
        let mut discrete = 0.0;
        for gi in 0..ngroups {
            let (mut ys, mut ss) = ([0.0; LANES], [0.0; LANES]);
            for l in 0..LANES {
                let j = gi * LANES + l;
                if j >= ny {
                    continue; // empty padding strip: ŝ = 0 contributes nothing
                }
                let y = -1.0 + (j as f64 + 0.5) * 2.0 / ny as f64;
                let s = (1.0 - y * y).sqrt();
                ys[l] = y;
                ss[l] = s;
                let dx = 2.0 * s / nx as f64;
                for k in 0..nx {
                    let x = s - (k as f64 + 0.5) * dx;
                    let q = (1.0 - x * x - y * y).max(0.0);
                    let q = match bound {
                        Bound::Parabolic => q,
                        Bound::Elliptic => q.sqrt(),
                    };
                    bound_q[gi * nx + k][l] = q;
                    discrete += q * dx * 2.0 / ny as f64;
                }
            }
            groups.push((ys, ss));
        }
        // ∫∫ over the unit disc: (1 - r²) -> π/2, √(1 - r²) -> 2π/3.
        let exact = match bound {
            Bound::Parabolic => PI / 2.0,
            Bound::Elliptic => 2.0 * PI / 3.0,
        };
        Ok(Self {
            nx,
            ny,
            bound,
            groups,
            bound_scale: exact / discrete,
            bound_q,
            flexibility: Flexibility::PerDirection,
        })
    }

    /// The same grid with another choice of flexibilities.
    pub fn with_flexibility(mut self, flexibility: Flexibility) -> Self {
        self.flexibility = flexibility;
        self
    }

    pub fn flexibility(&self) -> Flexibility {
        self.flexibility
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

    /// The flexibilities `[L1, L2, L3]` (m/Pa) of [`Flexibility::Blended`] at `creepage`
    /// and friction `mu`.
    pub fn blended_flexibilities(patch: &Patch, creepage: [f64; 3], mu: f64) -> [f64; 3] {
        let l = Self::flexibilities(patch);
        let [xi, eta, phi] = creepage;
        let psi = phi * (PI * patch.a * patch.a / 4.0) / (8.0 * patch.a / 3.0);
        let num = xi * xi + eta * eta + psi * psi;
        let den = (xi * xi / l[0] + eta * eta / l[1] + psi * psi / l[2]).max(f64::MIN_POSITIVE);
        let l_c = num / den;
        let c = patch.stiffness.c;
        let scale = mu * patch.normal_force / (patch.shear_modulus * patch.a * patch.b);
        let (xc, ec) = (scale / c[0], scale / c[1]);
        let ch = (xc * xc + ec * ec).sqrt();
        let r = if ch > 0.0 {
            ((xi * xi + eta * eta).sqrt() / ch).max(1e-10)
        } else {
            1e-10
        };
        let w = (r / 3.0).clamp(0.0, 1.0);
        l.map(|li| (1.0 - w) * li + w * l_c)
    }

    /// The flexibilities `[L1, L2, L3]` this grid uses at `creepage` and friction `mu`.
    pub fn flexibilities_for(&self, patch: &Patch, creepage: [f64; 3], mu: f64) -> [f64; 3] {
        match self.flexibility {
            Flexibility::PerDirection => Self::flexibilities(patch),
            Flexibility::Blended => Self::blended_flexibilities(patch, creepage, mu),
        }
    }

    /// `[Fx, Fy, Mz]` (forces on the wheel, Kalker's signs) for Coulomb friction μ.
    pub fn force(&self, patch: &Patch, creepage: [f64; 3], mu: f64) -> [f64; 3] {
        self.force_flex(
            patch,
            creepage,
            mu,
            self.flexibilities_for(patch, creepage, mu),
        )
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
        self.kernel::<false>(patch, creepage, mu, flex).0
    }

    /// Forces and the fraction of the contact area in adhesion (traction inside the bound):
    /// 0 once the patch is saturated ([`super::saturation`]).
    pub fn force_with_adhesion(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        mu: f64,
    ) -> ([f64; 3], f64) {
        self.kernel::<true>(
            patch,
            creepage,
            mu,
            self.flexibilities_for(patch, creepage, mu),
        )
    }

    fn kernel<const STATS: bool>(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        mu: f64,
        flex: [f64; 3],
    ) -> ([f64; 3], f64) {
        let [xi, eta, phi] = creepage;
        let (a, b, n) = (patch.a, patch.b, patch.normal_force);
        let [l1, l2, l3] = flex;
        let p0 = match self.bound {
            Bound::Parabolic => 2.0 * n / (PI * a * b),
            Bound::Elliptic => 1.5 * n / (PI * a * b),
        };
        let gmax = mu.max(0.0) * p0 * self.bound_scale;
        let dy = 2.0 * b / self.ny as f64;
        let nx = self.nx;
        let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
        let (mut adh_area, mut area) = (0.0, 0.0);
        for (gi, (yh, sh)) in self.groups.iter().enumerate() {
            let q = &self.bound_q[gi * nx..(gi + 1) * nx];
            let mut y = [0.0; LANES];
            let mut dx = [0.0; LANES];
            let mut wx = [0.0; LANES];
            let mut wy0 = [0.0; LANES];
            let mut wyx = [0.0; LANES];
            let mut x = [0.0; LANES];
            let mut px = [0.0; LANES];
            let mut py = [0.0; LANES];
            for l in 0..LANES {
                y[l] = b * yh[l];
                dx[l] = 2.0 * a * sh[l] / nx as f64;
                wx[l] = dx[l] * (xi / l1 - phi * y[l] / l3); // constant along the strip
                wy0[l] = dx[l] * eta / l2;
                wyx[l] = dx[l] * phi / l3;
                let lead = a * sh[l];
                x[l] = lead - 0.5 * dx[l]; // first cell centre
                // half step from the leading edge, slip at its middle
                px[l] = -0.5 * wx[l];
                py[l] = -0.5 * (wy0[l] + wyx[l] * (lead - 0.25 * dx[l]));
            }
            let (mut sx, mut sy, mut sm) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            let mut adh = [0.0; LANES];
            // slip increment of the y-traction at step k: wy0 + wyx (x_k + dx/2), decreasing by
            // wyx·dx per step
            let mut iy = [0.0; LANES];
            let mut diy = [0.0; LANES];
            for l in 0..LANES {
                iy[l] = wy0[l] + wyx[l] * (x[l] + 0.5 * dx[l]); // virtual step before the first
                diy[l] = wyx[l] * dx[l];
            }
            // Pre-add the first full step so that one uniform loop yields the half step
            // from the leading edge for the first cell.
            for l in 0..LANES {
                px[l] += wx[l];
                py[l] += iy[l];
            }
            for qk in q {
                for l in 0..LANES {
                    px[l] -= wx[l];
                    py[l] -= iy[l];
                    iy[l] -= diy[l];
                    // projection on the bound; min() maps 0/0 (no bound, no traction) to 1
                    let g = gmax * qk[l];
                    let t = (px[l] * px[l] + py[l] * py[l]).sqrt();
                    let s = (g / t).min(1.0);
                    if STATS && t < g {
                        adh[l] += 1.0;
                    }
                    px[l] *= s;
                    py[l] *= s;
                    sx[l] += px[l];
                    sy[l] += py[l];
                    sm[l] += x[l] * py[l];
                    x[l] -= dx[l];
                }
            }
            for l in 0..LANES {
                let da = dx[l] * dy;
                fx += sx[l] * da;
                fy += sy[l] * da;
                mz += (sm[l] - y[l] * sx[l]) * da;
                adh_area += adh[l] * da;
                area += nx as f64 * da;
            }
        }
        ([fx, fy, mz], if STATS { adh_area / area } else { 0.0 })
    }
    /// Forces and their exact Jacobian `∂[Fx, Fy, Mz]/∂[ξ, η, φ]` at constant μ: forward-mode
    /// differentiation of the same discrete algorithm (the elastic march is linear in the
    /// creepages; a slipping cell maps `dp` by `(g/|p|)(I - n nᵀ)`, `n = p/|p|`). Exact
    /// almost everywhere (the discrete law has kinks where a cell changes state).
    /// The flexibilities are the per-direction ones whatever [`Fastsim::flexibility`] says
    /// (the linearisation differentiates the weighted choice numerically instead).
    pub fn force_jacobian(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        mu: f64,
    ) -> ([f64; 3], [[f64; 3]; 3]) {
        let [xi, eta, phi] = creepage;
        let (a, b, n) = (patch.a, patch.b, patch.normal_force);
        let [l1, l2, l3] = Self::flexibilities(patch);
        let p0 = match self.bound {
            Bound::Parabolic => 2.0 * n / (PI * a * b),
            Bound::Elliptic => 1.5 * n / (PI * a * b),
        };
        let gmax = mu.max(0.0) * p0 * self.bound_scale;
        let dy = 2.0 * b / self.ny as f64;
        let nx = self.nx;
        let mut f = [0.0; 3];
        let mut jac = [[0.0; 3]; 3];
        // Lockstep over LANES strips as in the force kernel; D = ∂p/∂c per lane.
        for (gi, (yh, sh)) in self.groups.iter().enumerate() {
            let q = &self.bound_q[gi * nx..(gi + 1) * nx];
            let (mut y, mut dx, mut x) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            let (mut px, mut py) = ([0.0; LANES], [0.0; LANES]);
            let (mut dpx, mut dpy) = ([[0.0; LANES]; 3], [[0.0; LANES]; 3]);
            let (mut sx, mut sy, mut sm) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            let (mut dsx, mut dsy, mut dsm) =
                ([[0.0; LANES]; 3], [[0.0; LANES]; 3], [[0.0; LANES]; 3]);
            for l in 0..LANES {
                y[l] = b * yh[l];
                dx[l] = 2.0 * a * sh[l] / nx as f64;
                x[l] = a * sh[l] - 0.5 * dx[l];
            }
            for (k, qk) in q.iter().enumerate() {
                for l in 0..LANES {
                    // step to this centre: half a step from the leading edge for the first cell
                    let (h, xm) = if k == 0 {
                        (0.5 * dx[l], x[l] + 0.25 * dx[l])
                    } else {
                        (dx[l], x[l] + 0.5 * dx[l])
                    };
                    px[l] -= h * (xi / l1 - phi * y[l] / l3);
                    py[l] -= h * (eta / l2 + phi * xm / l3);
                    dpx[0][l] -= h / l1;
                    dpx[2][l] += h * y[l] / l3;
                    dpy[1][l] -= h / l2;
                    dpy[2][l] -= h * xm / l3;
                    let g = gmax * qk[l];
                    let t = (px[l] * px[l] + py[l] * py[l]).sqrt();
                    let s = (g / t).min(1.0);
                    let (slip, inv) = if t > g && t > 0.0 {
                        (1.0, 1.0 / t)
                    } else {
                        (0.0, 0.0)
                    };
                    let (nxv, nyv) = (px[l] * inv, py[l] * inv);
                    for j in 0..3 {
                        let dot = slip * (nxv * dpx[j][l] + nyv * dpy[j][l]);
                        dpx[j][l] = s * (dpx[j][l] - nxv * dot);
                        dpy[j][l] = s * (dpy[j][l] - nyv * dot);
                        dsx[j][l] += dpx[j][l];
                        dsy[j][l] += dpy[j][l];
                        dsm[j][l] += x[l] * dpy[j][l];
                    }
                    px[l] *= s;
                    py[l] *= s;
                    sx[l] += px[l];
                    sy[l] += py[l];
                    sm[l] += x[l] * py[l];
                    x[l] -= dx[l];
                }
            }
            for l in 0..LANES {
                let da = dx[l] * dy;
                f[0] += sx[l] * da;
                f[1] += sy[l] * da;
                f[2] += (sm[l] - y[l] * sx[l]) * da;
                for j in 0..3 {
                    jac[0][j] += dsx[j][l] * da;
                    jac[1][j] += dsy[j][l] * da;
                    jac[2][j] += (dsm[j][l] - y[l] * dsx[j][l]) * da;
                }
            }
        }
        (f, jac)
    }
}
