//! The coupled wheel/rail/contact model in the frequency domain.
//!
//! Forces on the wheel `F = [Fx, Fy, N, Mz]` per contact; wheel velocity `Y_w F`, rail
//! velocity `−Y_r F` (the rail carries the opposite force), so the wheel-minus-rail
//! velocity is `Δv = (Y_w + Y_r) F`. The linearised contact closes the loop,
//! `F = A(ω) Δv` with, per contact,
//! `A_tt = (N/V)·J` on (x, y, spin), `A_zz = −k_N/(iω)` (Hertz spring, `Δu_n = Δv_z/(iω)`)
//! and `A_tz = f0·A_zz` (steady force ratios times ΔN). The open loop is
//! `G(ω) = A(ω)·Y(ω) = −K_c·Y(ω)` and the closed loop is unstable where `det(I − G) = 0`
//! has roots in the right half plane.
//!
//! [`Directions`] selects which of the four contact directions are dynamically coupled; an
//! excluded direction keeps its steady force and its relative velocity does not feed back
//! (its row and column of `A` are zero), which is the same as a wheel and rail that are rigid
//! in that direction at the contact.

use crate::contact_dynamics::ContactDynamics;
use crate::rail::{M4, Rail, rotate};
use crate::wheel::{DOF, WheelModes};
use contact::error::finite;
use contact::mechanics::LinearContact;
use contact::{Error, Result};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;
use std::sync::Arc;

/// Index of each contact-law DOF in the 4-vector `[x, y, z, spin]`.
pub const TANGENTIAL: [usize; 3] = [0, 1, 3];

/// One contact patch of the coupled model.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    pub linear: LinearContact,
    /// Contact angle (rad), used to rotate the rail mobility.
    pub angle: f64,
    /// The non-steady tangential law `H(s)` replacing `J` (`None`: quasi-static, `J` at
    /// every frequency). Its `H(0)` is the contact's own steady slope.
    pub dynamics: Option<Arc<ContactDynamics>>,
}

impl Contact {
    /// A quasi-static contact.
    pub fn steady(linear: LinearContact, angle: f64) -> Self {
        Self {
            linear,
            angle,
            dynamics: None,
        }
    }
}

/// The complex law `A(s) = A_v(s) + A_u/s` (4×4) of a contact: [`contact_law`] with the
/// tangential block `(N/V) H(s)` where the contact has dynamics (`axis`: `s = i 2π f` with `f`
/// given, from the dynamics' table).
pub fn contact_law_s(
    c: &Contact,
    directions: Directions,
    s: C64,
    axis: Option<f64>,
) -> [[C64; DOF]; DOF] {
    let (av, au) = contact_law(&c.linear, directions);
    let inv_s = 1.0 / s;
    let mut a: [[C64; DOF]; DOF] =
        std::array::from_fn(|i| std::array::from_fn(|j| C64::from(av[i][j]) + inv_s * au[i][j]));
    if let Some(d) = &c.dynamics {
        let h = match axis {
            Some(f) => d.on_axis(f),
            None => d.at(s),
        };
        let g = c.linear.normal_load / c.linear.speed;
        let mask = directions.mask();
        for (p, &i) in TANGENTIAL.iter().enumerate() {
            for (q, &j) in TANGENTIAL.iter().enumerate() {
                if mask[i] && mask[j] {
                    a[i][j] = g * h[p][q] + inv_s * au[i][j];
                }
            }
        }
    }
    a
}

/// The contact directions `[x, y, z, spin]` that take part in the vibration.
///
/// All four by default. The paper's model (Alfi et al.; detailed in its ref. 9) works with the
/// wheel's axial and radial receptances (its Fig. 2) and the lateral creep curve (its Fig. 4):
/// [`Directions::WITHOUT_LONGITUDINAL`] is that model; the difference matters where a
/// degenerate (cos/sin) mode pair can align its motion with the creep direction
/// (docs/stability.md, "Coupled directions").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Directions {
    pub longitudinal: bool,
    pub lateral: bool,
    pub normal: bool,
    pub spin: bool,
}

impl Default for Directions {
    fn default() -> Self {
        Self::ALL
    }
}

impl Directions {
    pub const ALL: Self = Self {
        longitudinal: true,
        lateral: true,
        normal: true,
        spin: true,
    };
    pub const WITHOUT_LONGITUDINAL: Self = Self {
        longitudinal: false,
        ..Self::ALL
    };
    /// Names in DOF order, as accepted by [`Directions::from_names`].
    pub const NAMES: [&'static str; DOF] = ["longitudinal", "lateral", "normal", "spin"];

    /// Coupled flag per DOF `[x, y, z, spin]`.
    pub fn mask(self) -> [bool; DOF] {
        [self.longitudinal, self.lateral, self.normal, self.spin]
    }

    /// From direction names (each of [`Directions::NAMES`] at most once, at least one).
    pub fn from_names<S: AsRef<str>>(names: &[S]) -> Result<Self> {
        let mut m = [false; DOF];
        for n in names {
            let n = n.as_ref();
            let k = Self::NAMES.iter().position(|&x| x == n).ok_or_else(|| {
                Error::input(
                    "directions",
                    format!(
                        "unknown direction {n:?} (expected some of {:?})",
                        Self::NAMES
                    ),
                )
            })?;
            if m[k] {
                return Err(Error::input("directions", format!("{n:?} given twice")));
            }
            m[k] = true;
        }
        if !m.contains(&true) {
            return Err(Error::input(
                "directions",
                "at least one direction must be coupled",
            ));
        }
        Ok(Self {
            longitudinal: m[0],
            lateral: m[1],
            normal: m[2],
            spin: m[3],
        })
    }
}

/// Wheel, rail and contacts.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub wheel: WheelModes,
    pub rail: Rail,
    pub contacts: Vec<Contact>,
    pub directions: Directions,
}

/// `(A_v, A_u)` of one contact, see [`contact_law`].
pub type Law = ([[f64; DOF]; DOF], [[f64; DOF]; DOF]);

/// Velocity-proportional (`A_v`) and displacement-proportional (`A_u`) parts of the contact
/// law of one contact: `F = A_v Δv + A_u Δu`, 4×4 each; rows and columns of the directions
/// that are not coupled are zero.
pub fn contact_law(c: &LinearContact, directions: Directions) -> Law {
    let mut av = [[0.0; 4]; 4];
    let mut au = [[0.0; 4]; 4];
    let g = c.normal_load / c.speed;
    for (a, &i) in TANGENTIAL.iter().enumerate() {
        for (b, &j) in TANGENTIAL.iter().enumerate() {
            av[i][j] = g * c.jacobian[a][b];
        }
        au[i][2] = -c.normal_stiffness * c.steady_force[a];
    }
    au[2][2] = -c.normal_stiffness;
    for (k, on) in directions.mask().into_iter().enumerate() {
        if !on {
            for i in 0..DOF {
                av[k][i] = 0.0;
                av[i][k] = 0.0;
                au[k][i] = 0.0;
                au[i][k] = 0.0;
            }
        }
    }
    (av, au)
}

impl Model {
    pub fn new(wheel: WheelModes, rail: Rail, contacts: Vec<Contact>) -> Result<Self> {
        if contacts.len() != wheel.n_contacts() {
            return Err(Error::input(
                "contact",
                format!(
                    "{} contacts given but the wheel shapes are for {} contact point(s)",
                    contacts.len(),
                    wheel.n_contacts()
                ),
            ));
        }
        for c in &contacts {
            finite("contact_angle", c.angle)?;
            let l = &c.linear;
            LinearContact::new(
                l.normal_load,
                l.speed,
                l.normal_stiffness,
                l.jacobian,
                l.steady_force,
            )?;
        }
        Ok(Self {
            wheel,
            rail,
            contacts,
            directions: Directions::ALL,
        })
    }

    /// The same model with only `directions` coupled.
    pub fn with_directions(mut self, directions: Directions) -> Self {
        self.directions = directions;
        self
    }

    /// Contact law of contact `c` with this model's directions (quasi-static part).
    pub fn law(&self, c: usize) -> Law {
        contact_law(&self.contacts[c].linear, self.directions)
    }

    /// Whether any contact has a frequency-dependent law.
    pub fn has_dynamics(&self) -> bool {
        self.contacts.iter().any(|c| c.dynamics.is_some())
    }

    /// The complex law of contact `c` at `s` ([`contact_law_s`]).
    pub fn law_s(&self, c: usize, s: C64, axis: Option<f64>) -> [[C64; DOF]; DOF] {
        contact_law_s(&self.contacts[c], self.directions, s, axis)
    }

    /// Size of the open loop: 4 per contact.
    pub fn dim(&self) -> usize {
        DOF * self.contacts.len()
    }

    /// Total mobility `Y_w + Y_r` into `y` (row-major `dim × dim`).
    pub fn mobility_into(&self, frequency: f64, y: &mut [C64]) {
        self.wheel.mobility_into(frequency, y);
        if !self.rail.is_rigid() {
            self.add_rail(&self.rail.track_mobility(frequency), y);
        }
    }

    /// Add the rail mobility, given in the track frame, for every contact pair (same rail
    /// section for every contact: rotated by each pair of contact angles).
    pub fn add_rail(&self, track: &M4, y: &mut [C64]) {
        let m = self.dim();
        for (c, cc) in self.contacts.iter().enumerate() {
            for (d, cd) in self.contacts.iter().enumerate() {
                let r = rotate(track, cc.angle, cd.angle);
                for i in 0..DOF {
                    for j in 0..DOF {
                        y[(c * DOF + i) * m + d * DOF + j] += r[i][j];
                    }
                }
            }
        }
    }

    /// Open loop `G = A(ω) Y(ω)` into `g`, using `y` as scratch (both `dim × dim`).
    pub fn open_loop_into(&self, frequency: f64, y: &mut [C64], g: &mut [C64]) {
        self.mobility_into(frequency, y);
        self.close_with_contact(frequency, y, g);
    }

    /// `g = A(ω) y` for a given total mobility `y`.
    pub fn close_with_contact(&self, frequency: f64, y: &[C64], g: &mut [C64]) {
        let m = self.dim();
        let s = C64::new(0.0, TAU * frequency);
        g[..m * m].fill(C64::new(0.0, 0.0));
        for c in 0..self.contacts.len() {
            let law = self.law_s(c, s, Some(frequency));
            for i in 0..DOF {
                let row = c * DOF + i;
                for k in 0..DOF {
                    let a = law[i][k];
                    if a == C64::new(0.0, 0.0) {
                        continue;
                    }
                    let yrow = (c * DOF + k) * m;
                    for j in 0..m {
                        g[row * m + j] += a * y[yrow + j];
                    }
                }
            }
        }
    }
}

impl Model {
    /// The same model with constant friction: every contact's creep Jacobian replaced by
    /// its constant-friction one (μ held at the state's value, λ = 0 in eq. (1);
    /// [`LinearContact::constant_friction`]); steady forces and normal terms unchanged.
    pub fn with_constant_friction(&self) -> Model {
        let mut m = self.clone();
        for c in &mut m.contacts {
            c.linear.jacobian = c.linear.constant_friction();
            if let Some(d) = &c.dynamics {
                // the non-steady law with μ frozen per cell; its H(0) is the constant-friction J
                c.dynamics = d.constant_friction();
                if let Some(f) = &c.dynamics {
                    c.linear.jacobian = f.steady();
                }
            }
        }
        m
    }
}
