//! [`NonsteadyContact`]: the steady state of one patch and its linearised non-steady response
//! `H(s) = ∂(F/N)/∂c` as a function of complex `s` (1/s).
//!
//! **Grid.** `ny` strips of equal width; along every strip, cells of one length `dx` from the
//! strip's leading edge (the first step is `dx/2`, to the first cell centre, as FASTSIM), the
//! last cell weighted by the part of it inside the ellipse. One `dx` for the whole patch makes
//! the material's travel time per cell `Δt = dx/V` the same everywhere.
//!
//! **Transport.** A material point in cell `k` at time `t` was in cell `k − 1` at `t − Δt`
//! (CONTACT's transient rolling with `DQ = DX`). Linearised, cell `k`'s state
//! `X = (p_x, p_y, μ)` obeys `δX_k = A_k (z δX_{k−1} − h_k φ(s h_k/V) E G_k δc)`,
//! `z = e^{−sΔt}`, with `A_k` the cell's steady Jacobian ([`super::cell`]), `G_k` FASTSIM's
//! rigid slip per unit creepage at the step's midpoint, and `φ(u) = (1 − e^{−u})/u` the
//! average of `e^{st}` over the step (the rigid slip accumulated over it, as CONTACT's
//! step-averaged creepage).
//! At `s = 0`, `H(0)` is the exact Jacobian of the steady march (FASTSIM's forward-mode
//! Jacobian with the local law and the memory). The shift flexibility's uniform term and the
//! loop it closes through the total force: [`super::shift`], where `transfer` lives.
//!
//! **Validity.** The transport is exact between cells; the resolution of a perturbation of
//! wavelength `V/f` needs several cells per wavelength: `valid_up_to` is `V/(dx ·
//! cells_per_wavelength)`. The normal load enters the squeal model quasi-statically
//! (`ΔF = f0 ΔN`, `crate::mechanics::LinearContact`), exact for a saturated patch with
//! constant friction.

use super::cell::{CellParams, solve_cell};
use super::law::{LocalLaw, Memory};
use crate::error::{Error, Result, positive};
use crate::mechanics::fastsim::Fastsim;
use crate::mechanics::patch::Patch;
use num_complex::Complex64 as C64;
use std::f64::consts::PI;

type M3 = [[f64; 3]; 3];

/// Grid controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NonsteadyOptions {
    /// Strips across the patch.
    pub ny: usize,
    /// Cells along the patch's length at least, and at most (the cost is `O(n_y n_x²)` once).
    pub nx_min: usize,
    pub nx_max: usize,
    /// The highest frequency (Hz) to resolve with `cells_per_wavelength` cells per `V/f`.
    pub f_max: f64,
    pub cells_per_wavelength: f64,
}

impl Default for NonsteadyOptions {
    fn default() -> Self {
        Self {
            ny: 16,
            nx_min: 24,
            nx_max: 256,
            f_max: 12_000.0,
            cells_per_wavelength: 8.0,
        }
    }
}

impl NonsteadyOptions {
    pub fn validate(&self) -> Result<()> {
        for (name, v, lo, hi) in [
            ("ny", self.ny, 2, 400),
            ("nx_min", self.nx_min, 2, 4000),
            ("nx_max", self.nx_max, 2, 4000),
        ] {
            if !(lo..=hi).contains(&v) {
                return Err(Error::input(
                    name,
                    format!("must be in {lo}..={hi}, got {v}"),
                ));
            }
        }
        if self.nx_max < self.nx_min {
            return Err(Error::input("nx_max", "must be >= nx_min"));
        }
        positive("f_max", self.f_max)?;
        positive("cells_per_wavelength", self.cells_per_wavelength)?;
        Ok(())
    }
}

/// What the model was built from (kept to build its constant-friction variant).
#[derive(Debug, Clone, PartialEq)]
struct Inputs {
    patch: Patch,
    creepage: [f64; 3],
    law: LocalLaw,
    memory: Option<Memory>,
    speed: f64,
    options: NonsteadyOptions,
    frozen: bool,
    /// A cell length set by the caller (the time domain's step times V) instead of the
    /// options' resolution rule.
    dx: Option<f64>,
}

/// One cell of the linearised march: its Jacobian, its step's input matrix `−h G` (rows
/// `p_x, p_y`, columns `ξ, η, φ`), its output weights and whether it is the strip's first.
/// The cell's steady state (`pn`, `p`, `mu`) is what the time march ([`super::march`])
/// starts from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LinCell {
    pub(super) jac: M3,
    pub(super) input: [[f64; 3]; 2],
    /// `[w, w·x, −w·y]/N`: `Fx/N += w p_x`, `Fy/N += w p_y`, `Mz/N += w (x p_y − y p_x)`.
    pub(super) out: [f64; 3],
    pub(super) first: bool,
    pub(super) pn: f64,
    pub(super) h: f64,
    pub(super) p: [f64; 2],
    pub(super) mu: f64,
}

/// Steady state and linearised non-steady response of one patch (see the module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct NonsteadyContact {
    inputs: Inputs,
    dx: f64,
    pub(super) dt: f64,
    /// Time-scale ratios `r_i = L_shift,i / L_i` of the traction components (x, y).
    pub(super) ratio: [f64; 2],
    force: [f64; 3],
    adhesion: f64,
    pub(super) cells: Vec<LinCell>,
}

/// `(1 − e^{−u})/u`, the mean of `e^{s t}` over a step of `u = s Δt` ending at `t = 0`.
pub fn step_average(u: C64) -> C64 {
    if u.norm() < 1e-3 {
        C64::new(1.0, 0.0) - u / 2.0 + u * u / 6.0 - u * u * u / 24.0
    } else {
        (C64::new(1.0, 0.0) - (-u).exp()) / u
    }
}

/// Tangential (shift) stiffness `[k_x, k_y]` (N/m) of an elliptic patch in full adhesion,
/// two bodies of equal material (combined `G`, ν): Mindlin (1949), the elliptic case as in
/// Johnson (1985, §7.2): `k = π G a₁ / (K(e) − ν B(e))` along the major semi-axis `a₁`,
/// `π G a₁ / (K(e) − ν D(e))` along the minor, `e² = 1 − (b₁/a₁)²`, `B = (E − (1 − e²)K)/e²`,
/// `D = (K − E)/e²`. Checked against Cerruti's influence coefficients in
/// `tests/mechanics_nonsteady.rs` (0.3 % on a 60 × 60 grid, the grid's own error).
pub fn shift_stiffness(a: f64, b: f64, g: f64, nu: f64) -> [f64; 2] {
    let (a1, b1) = (a.max(b), a.min(b));
    let m = 1.0 - (b1 / a1).powi(2);
    let (k, e) = crate::mechanics::elliptic::complete_ke(m);
    let (bb, dd) = if m > 1e-12 {
        let d = crate::mechanics::elliptic::carlson_rd(0.0, 1.0 - m, 1.0) / 3.0; // (K − E)/m
        (k - d, d)
    } else {
        (PI / 4.0, PI / 4.0)
    };
    let _ = e;
    let major = PI * g * a1 / (k - nu * bb);
    let minor = PI * g * a1 / (k - nu * dd);
    if a >= b {
        [major, minor]
    } else {
        [minor, major]
    }
}

impl NonsteadyContact {
    /// Build for a Hertzian patch (elliptic pressure, Kalker's per-direction flexibilities
    /// as the project's FASTSIM) at the steady creepages `[ξ, η, φ]` (-, -, 1/m).
    pub fn new(
        patch: &Patch,
        creepage: [f64; 3],
        law: LocalLaw,
        memory: Option<Memory>,
        speed: f64,
        options: NonsteadyOptions,
    ) -> Result<Self> {
        Self::checked(patch, creepage, law, memory, speed, options, None)
    }

    /// [`NonsteadyContact::new`] on cells of length `dx` (m) instead of the options' rule
    /// (`ny` still from the options): the time domain marches one cell per step of `dx/V`.
    #[allow(clippy::too_many_arguments)]
    pub fn with_cell_length(
        patch: &Patch,
        creepage: [f64; 3],
        law: LocalLaw,
        memory: Option<Memory>,
        speed: f64,
        options: NonsteadyOptions,
        dx: f64,
    ) -> Result<Self> {
        positive("dx", dx)?;
        let n = 2.0 * patch.a / dx;
        if !(2.0..=4000.0).contains(&n) {
            return Err(Error::input(
                "dx",
                format!("gives {n:.1} cells along the patch; 2..=4000 allowed"),
            ));
        }
        Self::checked(patch, creepage, law, memory, speed, options, Some(dx))
    }

    #[allow(clippy::too_many_arguments)]
    fn checked(
        patch: &Patch,
        creepage: [f64; 3],
        law: LocalLaw,
        memory: Option<Memory>,
        speed: f64,
        options: NonsteadyOptions,
        dx: Option<f64>,
    ) -> Result<Self> {
        positive("speed", speed)?;
        law.validate()?;
        if let Some(m) = &memory {
            m.validate()?;
        }
        options.validate()?;
        crate::mechanics::creep::check_creepage(creepage)?;
        Self::build(Inputs {
            patch: *patch,
            creepage,
            law,
            memory,
            speed,
            options,
            frozen: false,
            dx,
        })
    }

    /// The same state with μ frozen at each cell's steady value: the response without the
    /// falling part (the `λ = 0` test of an instability's mechanism).
    pub fn constant_friction(&self) -> Result<Self> {
        let mut i = self.inputs.clone();
        i.frozen = true;
        Self::build(i)
    }

    fn build(i: Inputs) -> Result<Self> {
        let p = &i.patch;
        let (a, b, n) = (p.a, p.b, p.normal_force);
        let o = &i.options;
        let v = i.speed;
        let [l1, l2, l3] = Fastsim::flexibilities(p);
        let ks = shift_stiffness(a, b, p.shear_modulus, p.poisson);
        let area = PI * a * b;
        let ratio = [area / ks[0] / l1, area / ks[1] / l2];
        // A traction perturbation travels at V/r: its wavelength is V/(r f).
        let rmax = ratio[0].max(ratio[1]).max(1.0);
        let nx = (2.0 * a * o.f_max * o.cells_per_wavelength * rmax / v)
            .ceil()
            .clamp(o.nx_min as f64, o.nx_max as f64) as usize;
        let dx = i.dx.unwrap_or(2.0 * a / nx as f64);
        let dt = dx / v;
        let params = CellParams {
            law: &i.law,
            memory: i.memory.as_ref(),
            flex: [l1, l2],
            speed: v,
        };
        let [xi, eta, phi] = i.creepage;
        let dy = 2.0 * b / o.ny as f64;
        // Strips: (y, leading edge, cell count); Hertz pressure normalised to carry exactly N.
        let strips: Vec<(f64, f64, usize)> = (0..o.ny)
            .map(|j| {
                let y = -b + (j as f64 + 0.5) * dy;
                let lead = a * (1.0 - (y / b).powi(2)).max(0.0).sqrt();
                (y, lead, ((2.0 * lead / dx + 0.5).floor() as usize).max(1))
            })
            .collect();
        let shape = |x: f64, y: f64| (1.0 - (x / a).powi(2) - (y / b).powi(2)).max(0.0).sqrt();
        let cell_len = |lead: f64, x: f64| (x + 0.5 * dx + lead).min(dx).max(0.0);
        let mut total = 0.0;
        for &(y, lead, nc) in &strips {
            for k in 0..nc {
                let x = lead - (k as f64 + 0.5) * dx;
                total += shape(x, y) * cell_len(lead, x) * dy;
            }
        }
        if total <= 0.0 {
            return Err(Error::input("a", "the patch has no cell inside"));
        }
        let p0 = n / total; // pressure scale: Σ p_n dA = N exactly
        let mut force = [0.0; 3];
        let (mut adh, mut tot) = (0.0, 0.0);
        let mut cells = Vec::with_capacity(strips.iter().map(|s| s.2).sum());
        for &(y, lead, nc) in &strips {
            let (mut pp, mut mp) = ([0.0; 2], i.law.mu_static());
            for k in 0..nc {
                let x = lead - (k as f64 + 0.5) * dx;
                let (h, xm) = if k == 0 {
                    (0.5 * dx, lead - 0.25 * dx)
                } else {
                    (dx, x + 0.5 * dx)
                };
                let pt = [
                    pp[0] - h * (xi / l1 - phi * y / l3),
                    pp[1] - h * (eta / l2 + phi * xm / l3),
                ];
                let c = solve_cell(&params, h, p0 * shape(x, y), pt, mp, i.frozen)?;
                let w = cell_len(lead, x) * dy;
                force[0] += w * c.p[0];
                force[1] += w * c.p[1];
                force[2] += w * (x * c.p[1] - y * c.p[0]);
                if !c.slip {
                    adh += w;
                }
                tot += w;
                pp = c.p;
                mp = c.mu;
                cells.push(LinCell {
                    jac: c.jac,
                    input: [[-h / l1, 0.0, h * y / l3], [0.0, -h / l2, -h * xm / l3]],
                    out: [w / n, w * x / n, -w * y / n],
                    first: k == 0,
                    pn: p0 * shape(x, y),
                    h,
                    p: c.p,
                    mu: c.mu,
                });
            }
        }
        Ok(Self {
            inputs: i,
            dx,
            dt,
            ratio,
            force,
            adhesion: adh / tot,
            cells,
        })
    }
}

impl NonsteadyContact {
    /// Steady `[Fx, Fy, Mz]` (N, N, N·m) on the wheel.
    pub fn force(&self) -> [f64; 3] {
        self.force
    }

    /// Fraction of the patch area in adhesion.
    pub fn adhesion_fraction(&self) -> f64 {
        self.adhesion
    }

    /// Cell length (m) and the material's travel time per cell (s).
    pub fn cell(&self) -> (f64, f64) {
        (self.dx, self.dt)
    }

    /// `r_i = L_shift,i / L_i`: how much slower than the material a traction perturbation
    /// travels (x, y).
    pub fn time_ratio(&self) -> [f64; 2] {
        self.ratio
    }

    pub fn normal_force(&self) -> f64 {
        self.inputs.patch.normal_force
    }

    /// The steady creepages `[ξ, η, φ]`.
    pub fn creepage(&self) -> [f64; 3] {
        self.inputs.creepage
    }

    /// `[a, b]` (m).
    pub fn semi_axes(&self) -> [f64; 2] {
        [self.inputs.patch.a, self.inputs.patch.b]
    }

    pub fn speed(&self) -> f64 {
        self.inputs.speed
    }

    /// Frequency (Hz) up to which a perturbation is resolved by the options'
    /// `cells_per_wavelength` (lower than `f_max` where `nx_max` capped the grid).
    pub fn valid_up_to(&self) -> f64 {
        let r = self.ratio[0].max(self.ratio[1]).max(1.0);
        self.inputs.speed / (r * self.dx * self.inputs.options.cells_per_wavelength)
    }

    /// The cells' constant inputs (the time march's, [`super::march`]).
    pub(super) fn cell_params(&self) -> CellParams<'_> {
        let [l1, l2, _] = Fastsim::flexibilities(&self.inputs.patch);
        CellParams {
            law: &self.inputs.law,
            memory: self.inputs.memory.as_ref(),
            flex: [l1, l2],
            speed: self.inputs.speed,
        }
    }

    /// `H(0)`: the steady Jacobian `∂(F/N)/∂c` of this model.
    pub fn steady_jacobian(&self) -> M3 {
        self.transfer(C64::new(0.0, 0.0)).map(|r| r.map(|v| v.re))
    }
}
