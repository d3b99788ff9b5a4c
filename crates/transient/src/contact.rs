//! The nonlinear contact of one patch, evaluated at the instantaneous relative motion.
//!
//! Normal: Hertz spring `N = N0 (δ/δ0)^{3/2}` for an approach `δ = δ0 − Δu_z > 0`, `N = 0`
//! (loss of contact) otherwise, with `δ0 = 3N0/(2k_N)` so that its slope at the steady state
//! is the linearised stiffness `k_N` of [`LinearContact`]. Tangential: `[Fx, Fy, Mz] = N·f(c)`
//! with `f(c) = F(c; patch0, μ(c))/N0` the creep model on the steady patch (semi-axes fixed)
//! with the friction law, at the instantaneous creepages `c = c0 + [Δv_x, Δv_y, Δω_z]/V`.
//! This is the law that the frequency-domain model linearises (`ΔF = (N/V)·J·Δv + f0·ΔN`,
//! `contact::mechanics::linear`), so the small-amplitude dynamics of the two coincide; the
//! growth of the patch with the load (`a, b ∝ N^{1/3}`) is not in either.
//!
//! A direction that is not coupled ([`Directions`]) keeps its steady force and its relative
//! motion does not enter the law, as in `stability::coupling::contact_law`.
//!
//! **Non-steady** ([`NonlinearContact::with_nonsteady`]): the tangential forces are
//! `N/N0 · F(t)` with `F` the non-steady contact of `contact::mechanics::nonsteady` marched in
//! time (its traction and friction memory carried from step to step, one cell per step,
//! [`contact::mechanics::nonsteady::march`]), eq. (1) carried over as the local law of the
//! squeal model (`eq1_as_local_law`). Its linearisation is the squeal model's `(N/V) H(s)`
//! with the normal load quasi-static (`f0 ΔN`), as there.

use contact::error::{finite, positive};
use contact::mechanics::nonsteady::law::eq1_as_local_law;
use contact::mechanics::{
    CreepModel, FrictionLaw, LinearContact, LocalLaw, Memory, NonsteadyContact, NonsteadyOptions,
    Patch, linearise,
};
use contact::{Error, Result};
use stability::coupling::Directions;

/// Contact DOFs per patch: `[x, y, z, spin]`.
pub const DOF: usize = 4;

/// One nonlinear contact patch (SI units, contact frame of `contact::frames`).
#[derive(Debug, Clone)]
pub struct NonlinearContact {
    model: CreepModel,
    patch: Patch,
    friction: FrictionLaw,
    speed: f64,
    creepage: [f64; 3],
    /// Contact angle (rad): rotates the rail shapes into this contact's frame.
    pub angle: f64,
    mask: [bool; DOF],
    linear: LinearContact,
    delta0: f64,
    /// Steady forces `[Fx, Fy, N, Mz]` on the wheel.
    steady: [f64; DOF],
    nonsteady: Option<Nonsteady>,
}

/// What the time domain's non-steady contact is built from (its cells follow the step).
#[derive(Debug, Clone, PartialEq)]
pub struct Nonsteady {
    pub law: LocalLaw,
    pub memory: Option<Memory>,
    pub options: NonsteadyOptions,
    /// The model on the options' own grid: the steady state and `H(0)`.
    pub model: NonsteadyContact,
}

impl NonlinearContact {
    /// Validate the steady state and linearise it once (the linear law seeds the implicit
    /// solve and is what the exact closed-loop poles of the same state use).
    pub fn new(
        model: CreepModel,
        patch: Patch,
        speed: f64,
        creepage: [f64; 3],
        friction: FrictionLaw,
        angle: f64,
        directions: Directions,
    ) -> Result<Self> {
        positive("speed", speed)?;
        finite("contact_angle", angle)?;
        friction.check_speed(speed)?;
        let linear = linearise(&model, &patch, speed, creepage, &friction)?;
        let n0 = linear.normal_load;
        let f0 = linear.steady_force;
        let steady = [n0 * f0[0], n0 * f0[1], n0, n0 * f0[2]];
        if steady.iter().any(|v| !v.is_finite()) {
            return Err(Error::input(
                "model",
                "the creep model gave a non-finite steady force",
            ));
        }
        Ok(Self {
            model,
            patch,
            friction,
            speed,
            creepage,
            angle,
            mask: directions.mask(),
            delta0: 1.5 * n0 / linear.normal_stiffness,
            linear,
            steady,
            nonsteady: None,
        })
    }

    /// The same contact with the non-steady tangential law (see the module): eq. (1) as the
    /// local law with the same steady `|F|/N`, or constant friction; `memory` as in the
    /// squeal model. The steady forces and the linearisation become the model's own.
    pub fn with_nonsteady(
        mut self,
        memory: Option<Memory>,
        options: NonsteadyOptions,
    ) -> Result<Self> {
        let n0 = self.patch.normal_force;
        let f0 = self.linear.steady_force;
        let law = match self.friction {
            FrictionLaw::Constant { mu } => LocalLaw::Coulomb { mu },
            FrictionLaw::Falling {
                mu0, lambda, kappa, ..
            } => eq1_as_local_law(
                &self.patch,
                self.creepage,
                f0[0].hypot(f0[1]),
                (mu0, lambda, kappa),
                memory,
                self.speed,
                options,
            )?,
            FrictionLaw::Exponential { .. } => {
                return Err(Error::input(
                    "friction",
                    "the non-steady contact takes constant or falling (eq. (1)) friction",
                ));
            }
        };
        let model =
            NonsteadyContact::new(&self.patch, self.creepage, law, memory, self.speed, options)?;
        let f = model.force();
        self.linear = LinearContact::new(
            self.linear.normal_load,
            self.speed,
            self.linear.normal_stiffness,
            model.steady_jacobian(),
            f.map(|x| x / n0),
        )?;
        self.steady = [f[0], f[1], n0, f[2]];
        self.nonsteady = Some(Nonsteady {
            law,
            memory,
            options,
            model,
        });
        Ok(self)
    }

    pub fn nonsteady(&self) -> Option<&Nonsteady> {
        self.nonsteady.as_ref()
    }

    /// The non-steady model on cells of `dx` (m): the one the time march uses at step `dx/V`.
    pub fn nonsteady_on(&self, dx: f64) -> Result<Option<NonsteadyContact>> {
        self.nonsteady
            .as_ref()
            .map(|n| {
                NonsteadyContact::with_cell_length(
                    &self.patch,
                    self.creepage,
                    n.law,
                    n.memory,
                    self.speed,
                    n.options,
                    dx,
                )
            })
            .transpose()
    }

    /// Normal force and the creepages of the relative motion (wheel minus rail) `u`, `v`.
    pub fn normal_and_creepage(&self, u: &[f64], v: &[f64]) -> (f64, [f64; 3]) {
        let m = self.mask;
        let n0 = self.patch.normal_force;
        let n = if m[2] {
            let d = 1.0 - u[2] / self.delta0;
            if d > 0.0 { n0 * d * d.sqrt() } else { 0.0 }
        } else {
            n0
        };
        let mut c = self.creepage;
        for (k, &dof) in [0usize, 1, 3].iter().enumerate() {
            if m[dof] {
                c[k] += v[dof] / self.speed;
            }
        }
        (n, c)
    }

    /// `[Fx, Fy, N, Mz]` from the normal force and the tangential `[Fx, Fy, Mz]/N0` of the
    /// non-steady march (uncoupled directions keep their steady force).
    pub fn assemble(&self, n: f64, t_per_n0: [f64; 3]) -> [f64; DOF] {
        let m = self.mask;
        let s = self.steady;
        let t = t_per_n0.map(|x| x * n);
        let pick = |dof: usize, k: usize| if m[dof] { t[k] } else { s[dof] };
        [pick(0, 0), pick(1, 1), n, pick(3, 2)]
    }

    /// The linearised law of the same state (for `stability::poles`).
    pub fn linear(&self) -> LinearContact {
        self.linear
    }

    pub fn steady_force(&self) -> [f64; DOF] {
        self.steady
    }

    pub fn speed(&self) -> f64 {
        self.speed
    }

    pub fn normal_load(&self) -> f64 {
        self.patch.normal_force
    }

    /// `√(ab)` (m): the lever that makes the spin moment comparable with the forces.
    pub fn lever(&self) -> f64 {
        (self.patch.a * self.patch.b).sqrt()
    }

    /// Static Hertz approach `δ0` (m).
    pub fn approach(&self) -> f64 {
        self.delta0
    }

    pub fn mask(&self) -> [bool; DOF] {
        self.mask
    }

    /// Forces on the wheel `[Fx, Fy, N, Mz]` for the relative (wheel minus rail)
    /// displacement `u` and velocity `v` from the steady state, contact frame.
    /// The quasi-static law; a non-steady contact's force needs its state (`crate::integrate`).
    pub fn force(&self, u: &[f64], v: &[f64]) -> [f64; DOF] {
        let m = self.mask;
        let n0 = self.patch.normal_force;
        let (n, c) = self.normal_and_creepage(u, v);
        let t = if n > 0.0 {
            self.model
                .force_law(&self.patch, c, &self.friction, self.speed)
                .map(|x| x * n / n0)
        } else {
            [0.0; 3]
        };
        let s = self.steady;
        let pick = |dof: usize, k: usize| if m[dof] { t[k] } else { s[dof] };
        [pick(0, 0), pick(1, 1), n, pick(3, 2)]
    }

    /// `∂F/∂u_z` and `∂F/∂[v_x, v_y, ·, ω_z]` of the linearised law (4 rows; columns
    /// `[u_z, v_x, v_y, ω_z]`): the starting Jacobian of the implicit solve.
    pub fn linear_jacobian(&self) -> [[f64; 4]; DOF] {
        let l = &self.linear;
        let g = l.normal_load / l.speed;
        let mut d = [[0.0; 4]; DOF];
        let tang = [0usize, 1, 3];
        if self.mask[2] {
            d[2][0] = -l.normal_stiffness;
            for (a, &i) in tang.iter().enumerate() {
                if self.mask[i] {
                    d[i][0] = -l.normal_stiffness * l.steady_force[a];
                }
            }
        }
        for (a, &i) in tang.iter().enumerate() {
            for (b, &j) in tang.iter().enumerate() {
                if self.mask[i] && self.mask[j] {
                    d[i][1 + b] = g * l.jacobian[a][b];
                }
            }
        }
        d
    }
}
