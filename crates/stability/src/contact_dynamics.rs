//! The contact as it responds at 1–10 kHz: the tangential law of one contact as a function of
//! `s`, from the non-steady contact of `contact::mechanics::nonsteady`.
//!
//! The quasi-static law feeds back `(N/V) J` at every frequency (`crate::coupling`); the
//! non-steady one feeds back `(N/V) H(s)` with `H(0) = J`: at `f·2a/V ≫ 1` the patch acts
//! mostly as a tangential spring. `H(s)` is evaluated exactly for complex `s` (the
//! closed-loop poles, `crate::complex_s`); on the frequency axis the sweep interpolates a
//! table of `H` (cubic Lagrange, [`TABLE_POINTS_PER_TRANSIT`] points per `1/T`, `T` the
//! slowest transit time through the patch), whose error against the exact evaluation is
//! held by `tests/contact_dynamics.rs`.

use crate::montecarlo::SampledInputs;
use contact::Result;
use contact::mechanics::nonsteady::law::eq1_as_local_law;
use contact::mechanics::{LinearContact, Memory, NonsteadyContact, NonsteadyOptions, Patch};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;
use std::sync::{Arc, OnceLock};

type H3 = [[C64; 3]; 3];

/// Table spacing: `Δf = 1/(TABLE_POINTS_PER_TRANSIT · T)`.
pub const TABLE_POINTS_PER_TRANSIT: f64 = 6.0;

/// A tangential law with a finite state: `H(s) = D + Σ_k c_k b_kᵀ/(s − a_k)` (real poles
/// `a_k < 0`, `c_k` outputs × `b_k` inputs): for checks against the eigenvalues of a state
/// matrix that includes the contact's states (`tests/contact_dynamics.rs`).
#[derive(Debug, Clone, PartialEq)]
pub struct RationalLaw {
    pub d: [[f64; 3]; 3],
    pub poles: Vec<f64>,
    pub outputs: Vec<[f64; 3]>,
    pub inputs: Vec<[f64; 3]>,
    /// Direction of the steady creepage `[ξ, η]` (for the contact gain).
    pub creep: [f64; 2],
}

impl RationalLaw {
    fn transfer(&self, s: C64) -> H3 {
        let mut h: H3 = self.d.map(|r| r.map(C64::from));
        for ((&a, c), b) in self.poles.iter().zip(&self.outputs).zip(&self.inputs) {
            let f = 1.0 / (s - a);
            for i in 0..3 {
                for j in 0..3 {
                    h[i][j] += f * (c[i] * b[j]);
                }
            }
        }
        h
    }
}

/// What gives `H(s)`.
#[derive(Debug, Clone, PartialEq)]
pub enum DynamicLaw {
    /// The non-steady contact of `contact::mechanics::nonsteady` (the squeal model's).
    Nonsteady(NonsteadyContact),
    /// A finite-state law (checks).
    Rational(RationalLaw),
}

impl DynamicLaw {
    fn transfer(&self, s: C64) -> H3 {
        match self {
            DynamicLaw::Nonsteady(m) => m.transfer(s),
            DynamicLaw::Rational(r) => r.transfer(s),
        }
    }

    /// The slowest time scale (s): the transit time through the patch, or `1/|a_k|`.
    fn time_scale(&self) -> f64 {
        match self {
            DynamicLaw::Nonsteady(m) => {
                let (dx, dt) = m.cell();
                let r = m.time_ratio();
                r[0].max(r[1]).max(1.0) * dt * (2.0 * m.semi_axes()[0] / dx)
            }
            DynamicLaw::Rational(r) => r.poles.iter().fold(1e-6, |t, a| t.max(1.0 / a.abs())),
        }
    }

    fn creep(&self) -> [f64; 2] {
        match self {
            DynamicLaw::Nonsteady(m) => [m.creepage()[0], m.creepage()[1]],
            DynamicLaw::Rational(r) => r.creep,
        }
    }
}

/// One contact's frequency-dependent tangential law.
#[derive(Debug, Clone)]
pub struct ContactDynamics {
    law: DynamicLaw,
    f_max: f64,
    /// The constant-friction variant, built on first use and shared by every clone of the
    /// model (the mechanism test of each instability of a run asks for it).
    frozen: Arc<OnceLock<Option<Arc<ContactDynamics>>>>,
    df: f64,
    /// `H(i 2π k Δf)` for `k = −1 ..` (index `k + 1`; `k = −1` is the conjugate of `k = 1`).
    table: Vec<H3>,
    steady: [[f64; 3]; 3],
}

impl ContactDynamics {
    /// Tabulate the non-steady contact `model` on `[0, f_max]` (Hz).
    pub fn new(model: NonsteadyContact, f_max: f64) -> Self {
        Self::from_law(DynamicLaw::Nonsteady(model), f_max)
    }

    /// Tabulate any `law` on `[0, f_max]` (Hz).
    pub fn from_law(law: DynamicLaw, f_max: f64) -> Self {
        let transit = law.time_scale();
        let df = 1.0 / (TABLE_POINTS_PER_TRANSIT * transit);
        let n = (f_max / df).ceil() as usize + 3;
        let mut table: Vec<H3> = (0..=n)
            .map(|k| law.transfer(C64::new(0.0, TAU * df * k as f64)))
            .collect();
        // H(−iω) = conj H(iω): the point before 0 for the first interval's stencil
        let before = table[1].map(|r| r.map(|v| v.conj()));
        table.insert(0, before);
        let steady = law.transfer(C64::new(0.0, 0.0)).map(|r| r.map(|v| v.re));
        Self {
            law,
            f_max,
            frozen: Arc::new(OnceLock::new()),
            df,
            table,
            steady,
        }
    }

    pub fn law(&self) -> &DynamicLaw {
        &self.law
    }

    /// `H(0)`, the steady slope `J` of this model.
    pub fn steady(&self) -> [[f64; 3]; 3] {
        self.steady
    }

    /// `H(s)` exactly.
    pub fn at(&self, s: C64) -> H3 {
        self.law.transfer(s)
    }

    /// `H(i 2π f)` from the table (cubic Lagrange on the four nearest points; exact beyond it).
    pub fn on_axis(&self, frequency: f64) -> H3 {
        let x = frequency / self.df;
        let k = x.floor() as usize; // interval [k, k + 1], table index k + 1
        if !(frequency >= 0.0) || k + 3 >= self.table.len() {
            return self.law.transfer(C64::new(0.0, TAU * frequency));
        }
        let t = x - k as f64;
        let w = [
            -t * (t - 1.0) * (t - 2.0) / 6.0,
            (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0,
            -(t + 1.0) * t * (t - 2.0) / 2.0,
            (t + 1.0) * t * (t - 1.0) / 6.0,
        ];
        let p = &self.table[k..k + 4];
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                p[0][i][j] * w[0] + p[1][i][j] * w[1] + p[2][i][j] * w[2] + p[3][i][j] * w[3]
            })
        })
    }

    /// `Re(γ̂ᵀ H γ̂) / γ̂ᵀ H(0) γ̂` at `frequency`, `γ̂` the direction of the steady `[ξ, η]`:
    /// how much of the steady slope along the creep direction the contact keeps there.
    pub fn gain(&self, frequency: f64) -> f64 {
        let creep = self.law.creep();
        let g = creep[0].hypot(creep[1]);
        if g == 0.0 {
            return f64::NAN;
        }
        let u = [creep[0] / g, creep[1] / g];
        let h = self.on_axis(frequency);
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..2 {
            for j in 0..2 {
                num += u[i] * h[i][j].re * u[j];
                den += u[i] * self.steady[i][j] * u[j];
            }
        }
        num / den
    }

    /// The same contact with constant friction (μ frozen per cell at its steady value), built
    /// once; `None` for a law without a friction law to hold constant (a rational law).
    pub fn constant_friction(&self) -> Option<Arc<ContactDynamics>> {
        self.frozen
            .get_or_init(|| match &self.law {
                DynamicLaw::Nonsteady(m) => m
                    .constant_friction()
                    .ok()
                    .map(|c| Arc::new(ContactDynamics::new(c, self.f_max))),
                DynamicLaw::Rational(_) => None,
            })
            .clone()
    }
}

impl PartialEq for ContactDynamics {
    /// The law and its table (the cached variant is derived from them).
    fn eq(&self, o: &Self) -> bool {
        self.law == o.law && self.f_max == o.f_max && self.df == o.df && self.table == o.table
    }
}

/// How each run's contact responds in frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactDynamicsChoice {
    /// Quasi-static: the run's linearisation `J` at every frequency.
    Steady,
    /// The non-steady contact (`contact::mechanics::nonsteady`) at the run's state: eq. (1)
    /// as a law of the local slip (μ0, λ, κ of the run), with friction memory; `J` of the
    /// linearisation is replaced by `H(s)`, the steady forces by the model's own.
    NonSteady {
        shear_modulus: f64,
        poisson: f64,
        memory: Option<Memory>,
        options: NonsteadyOptions,
    },
}

impl ContactDynamicsChoice {
    pub fn name(&self) -> &'static str {
        match self {
            ContactDynamicsChoice::Steady => "steady",
            ContactDynamicsChoice::NonSteady { .. } => "nonsteady",
        }
    }
}

/// The non-steady contact of one run at one contact, and its linear part (`J = H(0)`, the
/// model's steady forces; `k_N`, N, V from the run's linearisation).
pub fn nonsteady_contact(
    choice: &ContactDynamicsChoice,
    i: &SampledInputs,
    linear: LinearContact,
    f_max: f64,
) -> Result<(LinearContact, Option<Arc<ContactDynamics>>)> {
    let ContactDynamicsChoice::NonSteady {
        shear_modulus,
        poisson,
        memory,
        options,
    } = *choice
    else {
        return Ok((linear, None));
    };
    let [a, b] = i.semi_axes;
    let patch = Patch::new(i.normal_load, a, b, shear_modulus, poisson)?;
    // eq. (1) as a local law: the one with the same steady force as eq. (1) at this state
    let target = linear.steady_force[0].hypot(linear.steady_force[1]);
    let law = eq1_as_local_law(
        &patch,
        i.creepage,
        target,
        (i.mu, i.lambda, i.kappa),
        memory,
        i.speed,
        options,
    )?;
    let model = NonsteadyContact::new(&patch, i.creepage, law, memory, i.speed, options)?;
    let n = i.normal_load;
    let lin = LinearContact::new(
        linear.normal_load,
        linear.speed,
        linear.normal_stiffness,
        model.steady_jacobian(),
        model.force().map(|f| f / n),
    )?;
    Ok((lin, Some(Arc::new(ContactDynamics::new(model, f_max)))))
}
