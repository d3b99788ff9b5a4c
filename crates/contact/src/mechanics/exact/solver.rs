//! [`ExactSolver`]: the normal and steady-rolling tangential problems of one elliptic
//! (Hertzian) patch or of a gap given on a grid, with reusable FFT plans, kernels and the
//! last normal solution (a creep curve at one load solves the normal problem once).

use super::convolution::{Convolver, Spectrum};
use super::grid::Grid;
use super::influence::{InfluenceTable, coefficients};
use super::normal::{NormalSolution, solve_normal_with};
use super::tangential::{
    LocalFriction, RollingKernel, TangentialOptions, TangentialSolution, solve_tangential,
};
use crate::error::{Error, Result, positive};
use crate::mechanics::friction::FrictionLaw;
use crate::mechanics::hertz::{contact_modulus_shear, hertz_from_semi_axes, poisson_check};
use crate::mechanics::patch::Patch;
use std::fmt;
use std::sync::Mutex;

/// Kernels of one grid geometry and material.
struct Kernels {
    key: [f64; 4], // dx, dy, G, ν
    an: Spectrum,
    rolling: RollingKernel,
}

/// Reusable state: FFT plans of the grid size, kernels, last normal solution.
struct Workspace {
    conv: Convolver,
    kernels: Option<Kernels>,
    normal: Option<([f64; 5], NormalSolution)>, // N, a, b, G, ν
    tangential: TangentialSolution,
}

impl Workspace {
    fn new(nx: usize, ny: usize) -> Self {
        Self {
            conv: Convolver::new(nx, ny),
            kernels: None,
            normal: None,
            tangential: TangentialSolution::default(),
        }
    }

    fn kernels(&mut self, grid: &Grid, g: f64, nu: f64) -> &Kernels {
        let key = [grid.dx, grid.dy, g, nu];
        if self.kernels.as_ref().is_none_or(|k| k.key != key) {
            let (dx, dy) = (grid.dx, grid.dy);
            let table = InfluenceTable::new(grid.nx, grid.ny, dx, dy, g, nu);
            let a = |kx: i64, ky: i64| table.get(kx, ky);
            let an = self.conv.spectrum(|x, y| a(x, y)[0]);
            let rolling = RollingKernel::new(&mut self.conv, dx, a);
            self.kernels = Some(Kernels { key, an, rolling });
        }
        self.kernels.as_ref().expect("set above")
    }
}

/// Exact (Kalker/CONTACT) steady rolling contact on a grid of `nx × ny` elements covering
/// `factor × (a, b)` of the Hertzian patch (CONTACT's potential contact area, default 1.05).
/// Equal materials (combined `G`, ν of the patch). `Clone`, `PartialEq` and `Debug` see the
/// options only; the workspace behind a mutex is scratch (a clone starts empty; a call that
/// finds it busy in another thread uses a temporary one).
pub struct ExactSolver {
    nx: usize,
    ny: usize,
    factor: f64,
    options: TangentialOptions,
    work: Mutex<Option<Box<Workspace>>>,
}

impl Clone for ExactSolver {
    fn clone(&self) -> Self {
        Self {
            nx: self.nx,
            ny: self.ny,
            factor: self.factor,
            options: self.options,
            work: Mutex::new(None),
        }
    }
}

impl PartialEq for ExactSolver {
    fn eq(&self, o: &Self) -> bool {
        self.nx == o.nx && self.ny == o.ny && self.factor == o.factor && self.options == o.options
    }
}

impl fmt::Debug for ExactSolver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ExactSolver")
            .field("nx", &self.nx)
            .field("ny", &self.ny)
            .field("factor", &self.factor)
            .field("options", &self.options)
            .finish()
    }
}

/// Normal and tangential solution of one patch.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactSolution {
    pub grid: Grid,
    pub normal: NormalSolution,
    pub tangential: TangentialSolution,
}

impl ExactSolver {
    /// Default grid of CONTACT's Case 1 run: 66 × 52 elements, factor 1.05.
    pub const DEFAULT_NX: usize = 66;
    pub const DEFAULT_NY: usize = 52;
    pub const DEFAULT_FACTOR: f64 = 1.05;

    /// `nx` elements along the rolling direction, `ny` laterally (2 … 1024 each), potential
    /// contact area `factor × (a, b)` (`factor` in [1, 4]).
    pub fn new(nx: usize, ny: usize, factor: f64) -> Result<Self> {
        Grid::new(nx, ny, 1.0, 1.0)?;
        if !(factor.is_finite() && (1.0..=4.0).contains(&factor)) {
            return Err(Error::input(
                "factor",
                format!("must be in [1, 4], got {factor}"),
            ));
        }
        Ok(Self {
            nx,
            ny,
            factor,
            options: TangentialOptions::default(),
            work: Mutex::new(None),
        })
    }

    /// Change the tangential iteration controls (`tol`, `gmres_rtol` > 0, counts ≥ 1,
    /// `spin_offset` finite).
    pub fn with_options(mut self, options: TangentialOptions) -> Result<Self> {
        positive("tol", options.tol)?;
        crate::error::finite("spin_offset", options.spin_offset)?;
        positive("gmres_rtol", options.gmres_rtol)?;
        for (name, v) in [
            ("max_newton", options.max_newton),
            ("gmres_restart", options.gmres_restart),
            ("gmres_max", options.gmres_max),
        ] {
            if v == 0 {
                return Err(Error::input(name, "must be >= 1"));
            }
        }
        self.options = options;
        Ok(self)
    }

    pub fn nx(&self) -> usize {
        self.nx
    }
    pub fn ny(&self) -> usize {
        self.ny
    }
    pub fn factor(&self) -> f64 {
        self.factor
    }
    pub fn options(&self) -> TangentialOptions {
        self.options
    }

    /// The grid this solver lays over a patch with semi-axes `a`, `b` (m).
    pub fn grid(&self, a: f64, b: f64) -> Result<Grid> {
        Grid::new(self.nx, self.ny, self.factor * a, self.factor * b)
    }

    fn with_work<T>(&self, f: impl FnOnce(&mut Workspace) -> T) -> T {
        match self.work.try_lock() {
            Ok(mut guard) => {
                let w = guard.get_or_insert_with(|| Box::new(Workspace::new(self.nx, self.ny)));
                f(w)
            }
            Err(_) => f(&mut Workspace::new(self.nx, self.ny)),
        }
    }

    /// Solve the Hertzian patch (curvatures from the semi-axes, load and `E* = G/(1-ν)`;
    /// the normal problem is solved on the grid, so the discrete area differs slightly from
    /// the ellipse) for the creepages `[ξ, η, φ]` (-, -, 1/m). Validated.
    pub fn solve(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        friction: &LocalFriction,
    ) -> Result<ExactSolution> {
        self.check(patch, creepage, friction)?;
        self.with_work(|w| {
            let grid = normal_for(self, w, patch)?;
            w.kernels(&grid, patch.shear_modulus, patch.poisson);
            let Workspace {
                conv,
                kernels,
                normal,
                ..
            } = w;
            let k = kernels.as_ref().expect("built above");
            let normal = &normal.as_ref().expect("solved above").1;
            let mut tang = TangentialSolution::default();
            solve_tangential(
                &grid,
                &normal.pressure,
                &k.rolling,
                conv,
                creepage,
                friction,
                &self.options,
                &mut tang,
            )?;
            Ok(ExactSolution {
                grid,
                normal: normal.clone(),
                tangential: tang,
            })
        })
    }

    fn check(&self, patch: &Patch, creepage: [f64; 3], friction: &LocalFriction) -> Result<()> {
        positive("normal_force", patch.normal_force)?;
        positive("a", patch.a)?;
        positive("b", patch.b)?;
        positive("shear_modulus", patch.shear_modulus)?;
        poisson_check("poisson", patch.poisson)?;
        crate::mechanics::creep::check_creepage(creepage)?;
        match *friction {
            LocalFriction::Coulomb { mu } => {
                crate::error::non_negative("friction", mu)?;
            }
            LocalFriction::SlipVelocity {
                mu0,
                a_ratio,
                b_decay,
                speed,
            } => {
                crate::error::non_negative("mu0", mu0)?;
                crate::error::unit_interval("a_ratio", a_ratio)?;
                crate::error::non_negative("b_decay", b_decay)?;
                positive("speed", speed)?;
            }
        }
        Ok(())
    }

    /// `[Fx, Fy, Mz]` (N, N, N·m) only: reuses the workspace's traction as the initial guess
    /// and allocates nothing after the first call at a given patch. Validated.
    pub fn force(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        friction: &LocalFriction,
    ) -> Result<[f64; 3]> {
        self.check(patch, creepage, friction)?;
        self.with_work(|w| {
            let grid = normal_for(self, w, patch)?;
            w.kernels(&grid, patch.shear_modulus, patch.poisson);
            let Workspace {
                conv,
                kernels,
                normal,
                tangential,
            } = w;
            let k = kernels.as_ref().expect("built above");
            let pn = &normal.as_ref().expect("solved above").1.pressure;
            let warm = tangential.px.len() == grid.len();
            if !warm {
                tangential.px.clear();
                tangential.py.clear();
            }
            let mut run = |t: &mut TangentialSolution| {
                solve_tangential(
                    &grid,
                    pn,
                    &k.rolling,
                    conv,
                    creepage,
                    friction,
                    &self.options,
                    t,
                )
            };
            if let Err(e) = run(tangential) {
                if !warm {
                    return Err(e);
                }
                // a warm start from a far state can fail where the FASTSIM start does not
                tangential.px.clear();
                tangential.py.clear();
                run(tangential)?;
            }
            Ok(tangential.force)
        })
    }

    /// The grid and the (cached) normal solution of a Hertzian patch, for the transient
    /// and frequency-response solvers. Validated.
    pub(crate) fn normal_of(&self, patch: &Patch) -> Result<(Grid, NormalSolution)> {
        self.check(patch, [0.0; 3], &LocalFriction::Coulomb { mu: 0.0 })?;
        self.with_work(|w| {
            let grid = normal_for(self, w, patch)?;
            let normal = w.normal.as_ref().expect("solved above").1.clone();
            Ok((grid, normal))
        })
    }

    /// Validate a patch, creepages and friction law as [`ExactSolver::solve`] does.
    pub(crate) fn validate(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        friction: &LocalFriction,
    ) -> Result<()> {
        self.check(patch, creepage, friction)
    }

    /// [`ExactSolver::force`] with Coulomb friction μ.
    pub fn force_coulomb(&self, patch: &Patch, creepage: [f64; 3], mu: f64) -> Result<[f64; 3]> {
        self.force(patch, creepage, &LocalFriction::Coulomb { mu })
    }

    /// Forces with a [`FrictionLaw`]: [`FrictionLaw::Exponential`] becomes the local
    /// slip-velocity law ([`LocalFriction::SlipVelocity`], slip speed `V|s|` per element, `speed`
    /// = `V` required); the other laws give one μ for the patch from the creepages (Coulomb).
    pub fn force_law(
        &self,
        patch: &Patch,
        creepage: [f64; 3],
        friction: &FrictionLaw,
        speed: f64,
    ) -> Result<[f64; 3]> {
        self.force(
            patch,
            creepage,
            &local_friction(friction, patch, creepage, speed)?,
        )
    }

    /// The normal problem of an arbitrary gap `h` (m, at the element centres of `grid`,
    /// index `j·nx + i`) under the load `normal_force`, equal materials `G`, ν.
    pub fn solve_normal_gap(
        grid: &Grid,
        gap: &[f64],
        normal_force: f64,
        shear_modulus: f64,
        poisson: f64,
    ) -> Result<NormalSolution> {
        positive("normal_force", normal_force)?;
        positive("shear_modulus", shear_modulus)?;
        poisson_check("poisson", poisson)?;
        let mut conv = Convolver::new(grid.nx, grid.ny);
        let (dx, dy) = (grid.dx, grid.dy);
        let an = conv.spectrum(|x, y| {
            coefficients(x as f64 * dx, y as f64 * dy, dx, dy, shear_modulus, poisson)[0]
        });
        solve_normal_with(grid, gap, normal_force, &mut conv, &an)
    }

    /// Normal and steady-rolling problem of an arbitrary gap `h` (m) on `grid` (any
    /// non-Hertzian patch, e.g. a gap from `contact::geometry` sampled at the element
    /// centres; `x` rolling, leading edge at `+x`, `Mz` about the grid centre), equal
    /// materials `G`, ν, creepages `[ξ, η, φ]` (-, -, 1/m). This solver's iteration options
    /// apply; its grid size and factor do not (the grid is given). Validated.
    #[allow(clippy::too_many_arguments)]
    pub fn solve_gap(
        &self,
        grid: &Grid,
        gap: &[f64],
        normal_force: f64,
        shear_modulus: f64,
        poisson: f64,
        creepage: [f64; 3],
        friction: &LocalFriction,
    ) -> Result<ExactSolution> {
        // validates the load and materials, and the friction law and creepages on a dummy patch
        let dummy = Patch::new(
            normal_force,
            grid.x_half,
            grid.y_half,
            shear_modulus,
            poisson,
        )?;
        self.check(&dummy, creepage, friction)?;
        let mut ws = Workspace::new(grid.nx, grid.ny);
        ws.kernels(grid, shear_modulus, poisson);
        let Workspace { conv, kernels, .. } = &mut ws;
        let k = kernels.as_ref().expect("built above");
        let normal = solve_normal_with(grid, gap, normal_force, conv, &k.an)?;
        let mut tang = TangentialSolution::default();
        solve_tangential(
            grid,
            &normal.pressure,
            &k.rolling,
            conv,
            creepage,
            friction,
            &self.options,
            &mut tang,
        )?;
        Ok(ExactSolution {
            grid: *grid,
            normal,
            tangential: tang,
        })
    }
}

/// The element-wise law that a [`FrictionLaw`] stands for in the exact model.
pub fn local_friction(
    friction: &FrictionLaw,
    patch: &Patch,
    creepage: [f64; 3],
    speed: f64,
) -> Result<LocalFriction> {
    friction.validate()?;
    Ok(match *friction {
        FrictionLaw::Exponential {
            mu0,
            a_ratio,
            b_decay,
            ..
        } => LocalFriction::SlipVelocity {
            mu0,
            a_ratio,
            b_decay,
            speed: positive("speed", speed)?,
        },
        _ => LocalFriction::Coulomb {
            mu: friction.mu(creepage, patch.a, patch.b, speed),
        },
    })
}

/// The grid and (cached) normal solution of a Hertzian patch.
fn normal_for(s: &ExactSolver, w: &mut Workspace, patch: &Patch) -> Result<Grid> {
    let grid = s.grid(patch.a, patch.b)?;
    let key = [
        patch.normal_force,
        patch.a,
        patch.b,
        patch.shear_modulus,
        patch.poisson,
    ];
    if w.normal.as_ref().is_some_and(|(k, _)| *k == key) {
        return Ok(grid);
    }
    let es = contact_modulus_shear(patch.shear_modulus, patch.poisson)?;
    let hz = hertz_from_semi_axes(patch.normal_force, patch.a, patch.b, es)?;
    let gap = grid.hertz_gap(hz.curvature[0], hz.curvature[1]);
    let an = w
        .kernels(&grid, patch.shear_modulus, patch.poisson)
        .an
        .clone();
    let sol = solve_normal_with(&grid, &gap, patch.normal_force, &mut w.conv, &an)?;
    w.normal = Some((key, sol));
    Ok(grid)
}
