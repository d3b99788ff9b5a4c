//! Monte Carlo over the paper's Table 4 inputs (Alfi et al.): uniform distributions
//! centred on the nominal values, one linearisation per contact and one Nyquist sweep per run
//! (one contact per wheel as in the paper, or more: [`ContactNominal`]).
//!
//! Run `i` draws its inputs from ChaCha8 seeded with `seed` on stream `i`, in a fixed order,
//! so every run is reproducible on its own and the whole result is bit-identical for any
//! number of threads or any chunking of the run range.

pub use crate::contact_dynamics::{ContactDynamicsChoice, nonsteady_contact};
use crate::coupling::{Contact, Directions, Model};
use crate::modal::ModalTable;
use crate::nyquist::{GridCache, NyquistOptions, NyquistResult, Scratch, nyquist_cached};
use crate::rail::Rail;
use crate::tread::{ContactPoint, Damping, Side};
use crate::wheel::{DOF, WheelModes};
pub use crate::wheel_scatter::WheelSample;
use crate::wheel_scatter::{self, check_range};
use contact::error::{finite, non_negative, positive};
use contact::mechanics::LinearContact;
use contact::{Error, Result};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};

/// Nominal (steady curving) inputs of the squeal model, the paper's Table 3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nominal {
    /// Normal load N (N).
    pub normal_load: f64,
    /// Rolling speed V (m/s).
    pub speed: f64,
    /// κ of the falling-friction factor `1 − λ e^{−κ/γ}` (creepage at saturation).
    pub kappa: f64,
    /// λ of the same factor (the paper fixes 0.65).
    pub lambda: f64,
    /// Contact angle (rad).
    pub contact_angle: f64,
    /// Creepages ξ, η (–) and φ (1/m).
    pub creepage: [f64; 3],
    /// Lateral contact position on the wheel profile (m, `modal::TreadPoint::y` convention).
    pub lateral_position: f64,
    /// μ0 of the contact's falling-friction law (its curving friction coefficient).
    pub mu: f64,
    /// Semi-axes `[a, b]` (m, rolling and lateral) of the patch at `normal_load`; a sampled
    /// load scales them as `(N/N_nominal)^(1/3)` (Hertz with fixed curvatures).
    pub semi_axes: [f64; 2],
}

/// Another contact patch of the same wheel (e.g. the flange-root and flange contacts of an
/// outer wheel): its own load, κ, contact angle, creepages and position on the profile; the
/// speed and λ are the wheel's ([`Nominal`]). Sampled with the same [`Ranges`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactNominal {
    pub normal_load: f64,
    pub kappa: f64,
    pub contact_angle: f64,
    pub creepage: [f64; 3],
    pub lateral_position: f64,
    /// μ0 of this patch's friction (e.g. the gauge-face μ of a flange patch).
    pub mu: f64,
    /// Semi-axes `[a, b]` (m) at `normal_load`, as in [`Nominal::semi_axes`].
    pub semi_axes: [f64; 2],
}

/// Half-widths of the uniform distributions (Table 4 by default).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ranges {
    /// Relative, ±5 %.
    pub normal_load: f64,
    /// Relative, ±5 %.
    pub speed: f64,
    /// Relative, ±5 %.
    pub kappa: f64,
    /// Absolute (rad), ±0.5°.
    pub contact_angle: f64,
    /// Relative, ±10 % each.
    pub creepage: [f64; 3],
    /// Absolute (m), ±5 mm.
    pub lateral_position: f64,
    /// Relative range of each contact's μ0; 0 (the paper's Table 4 does not vary μ). Drawn
    /// after every other input of the run, so it leaves their draws unchanged.
    pub mu: f64,
    /// Relative half-width of the uniform factor on every wheel mode's natural frequency
    /// (0: off; `crate::wheel_scatter`, whose default when on is ±1.5 %). Drawn after μ0.
    pub frequency_scatter: f64,
    /// ζ range `[low, high]` (log-uniform) of the wheel modes with n ≥ 2 nodal diameters
    /// (`None`: the nominal damping). Drawn after the frequency factors.
    pub damping: Option<[f64; 2]>,
    /// The same for n < 2 (the modes coupled with the axle).
    pub low_order_damping: Option<[f64; 2]>,
}

impl Ranges {
    /// Whether the wheel modes are sampled.
    pub fn wheel_sampled(&self) -> bool {
        self.frequency_scatter > 0.0 || self.damping.is_some() || self.low_order_damping.is_some()
    }
}

impl Default for Ranges {
    fn default() -> Self {
        Self {
            normal_load: 0.05,
            speed: 0.05,
            kappa: 0.05,
            contact_angle: 0.5f64.to_radians(),
            creepage: [0.1; 3],
            lateral_position: 5e-3,
            mu: 0.0,
            frequency_scatter: 0.0,
            damping: None,
            low_order_damping: None,
        }
    }
}

/// One run's inputs at one contact (λ is not sampled: it is carried at its nominal value).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledInputs {
    pub run: usize,
    /// 0 for the [`Nominal`] contact, `k` for `MonteCarlo::others[k − 1]`.
    pub contact: usize,
    pub normal_load: f64,
    pub speed: f64,
    pub kappa: f64,
    pub lambda: f64,
    pub contact_angle: f64,
    pub creepage: [f64; 3],
    pub lateral_position: f64,
    /// μ0 of the contact's friction law.
    pub mu: f64,
    /// Semi-axes `[a, b]` (m) at the sampled load.
    pub semi_axes: [f64; 2],
}

/// Where the wheel modes of a run come from.
#[derive(Debug, Clone, PartialEq)]
pub enum WheelSource {
    /// Fixed shapes at the contact point in the contact frame (one contact); the sampled
    /// contact angle rotates the rail only and the lateral position is not used.
    Modes(WheelModes),
    /// A modal table: shapes interpolated at the sampled lateral position and rotated by the
    /// sampled contact angle.
    Table {
        table: ModalTable,
        side: Side,
        damping: Damping,
    },
}

/// A Monte Carlo study.
#[derive(Debug, Clone, PartialEq)]
pub struct MonteCarlo {
    /// The contact's dynamics in every run (native linearisations only).
    pub contact_dynamics: ContactDynamicsChoice,
    pub nominal: Nominal,
    pub ranges: Ranges,
    pub seed: u64,
    pub wheel: WheelSource,
    pub rail: Rail,
    pub options: NyquistOptions,
    /// Contact directions coupled in every run.
    pub directions: Directions,
    /// Wheel rotation at the run's speed over the rolling radius (`crate::rotation`).
    pub rotation: bool,
    /// Further contacts of the same wheel (empty: one contact).
    pub others: Vec<ContactNominal>,
}

/// Outcome of one run: its inputs and either its sweep or why it failed.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Inputs at the nominal contact.
    pub inputs: SampledInputs,
    /// Inputs at the other contacts, in the order of `MonteCarlo::others`.
    pub others: Vec<SampledInputs>,
    /// The wheel's sampled frequency factors and damping (`None` if not sampled or the run
    /// failed before).
    pub wheel: Option<WheelSample>,
    pub outcome: Result<NyquistResult>,
}

/// μ0 and semi-axes: NaN means "not given" (a user linearisation may not need them); a
/// native linearisation then fails with the patch's own error.
fn check_patch(prefix: &str, mu: f64, semi_axes: [f64; 2]) -> Result<()> {
    for (name, v) in [("mu", mu), ("a", semi_axes[0]), ("b", semi_axes[1])] {
        if !v.is_nan() {
            if name == "mu" {
                non_negative(&format!("{prefix}{name}"), v)?;
            } else {
                positive(&format!("{prefix}{name}"), v)?;
            }
        }
    }
    Ok(())
}

fn uniform(rng: &mut ChaCha8Rng, centre: f64, half: f64) -> f64 {
    centre + half * (2.0 * rng.random::<f64>() - 1.0)
}

impl MonteCarlo {
    pub fn validate(&self) -> Result<()> {
        let n = &self.nominal;
        positive("normal_load", n.normal_load)?;
        positive("speed", n.speed)?;
        positive("kappa", n.kappa)?;
        finite("lambda", n.lambda)?;
        finite("contact_angle", n.contact_angle)?;
        finite("lateral_position", n.lateral_position)?;
        for &c in &n.creepage {
            finite("creepage", c)?;
        }
        check_patch("", n.mu, n.semi_axes)?;
        let r = &self.ranges;
        for (name, v, max) in [
            ("ranges.normal_load", r.normal_load, 1.0),
            ("ranges.speed", r.speed, 1.0),
            ("ranges.kappa", r.kappa, 1.0),
            ("ranges.contact_angle", r.contact_angle, f64::INFINITY),
            ("ranges.lateral_position", r.lateral_position, f64::INFINITY),
            ("ranges.mu", r.mu, 1.0),
            ("ranges.frequency_scatter", r.frequency_scatter, 1.0),
        ] {
            non_negative(name, v)?;
            if v >= max {
                return Err(Error::input(
                    name,
                    "relative range must be < 1 (keeps the value positive)",
                ));
            }
        }
        for &c in &r.creepage {
            non_negative("ranges.creepage", c)?;
        }
        check_range("ranges.damping", r.damping)?;
        check_range("ranges.low_order_damping", r.low_order_damping)?;
        for o in &self.others {
            positive("others.normal_load", o.normal_load)?;
            positive("others.kappa", o.kappa)?;
            finite("others.contact_angle", o.contact_angle)?;
            finite("others.lateral_position", o.lateral_position)?;
            for &c in &o.creepage {
                finite("others.creepage", c)?;
            }
            check_patch("others.", o.mu, o.semi_axes)?;
        }
        if let WheelSource::Modes(w) = &self.wheel
            && self.rotation
            && (w.rolling_radius().is_none() || w.pairs().is_empty())
        {
            return Err(Error::input(
                "rotation",
                "the wheel modes need their cos/sin pairs and rolling radius (a modal table has both)",
            ));
        }
        if let WheelSource::Modes(w) = &self.wheel
            && w.n_contacts() != 1 + self.others.len()
        {
            return Err(Error::input(
                "wheel",
                format!(
                    "the wheel modes are for {} contact point(s), the study has {}",
                    w.n_contacts(),
                    1 + self.others.len()
                ),
            ));
        }
        self.options.validate()?;
        self.rail.validate(self.options.f_min, self.options.f_max)
    }

    /// Inputs of run `run` at the nominal contact (independent of every other run).
    pub fn sample(&self, run: usize) -> SampledInputs {
        self.sample_all(run).swap_remove(0)
    }

    /// Inputs of run `run` at every contact: the nominal contact's draws first, in the
    /// one-contact order (so adding contacts leaves them unchanged), then per other contact
    /// load, κ, angle, creepages and position from the same stream.
    pub fn sample_all(&self, run: usize) -> Vec<SampledInputs> {
        self.sample_stream(run).0
    }

    /// [`Self::sample_all`] and the run's stream after those draws (the wheel's come next).
    fn sample_stream(&self, run: usize) -> (Vec<SampledInputs>, ChaCha8Rng) {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(run as u64);
        let n = &self.nominal;
        let nominal = ContactNominal {
            normal_load: n.normal_load,
            kappa: n.kappa,
            contact_angle: n.contact_angle,
            creepage: n.creepage,
            lateral_position: n.lateral_position,
            mu: n.mu,
            semi_axes: n.semi_axes,
        };
        // The wheel's speed is drawn once, second in the nominal contact's order.
        let first = self.draw(&mut rng, &nominal, run, 0, |g| {
            uniform(g, n.speed, self.ranges.speed * n.speed)
        });
        let mut out = vec![first];
        for (k, o) in self.others.iter().enumerate() {
            out.push(self.draw(&mut rng, o, run, k + 1, |_| first.speed));
        }
        // μ0 last, so that a μ range leaves every earlier draw as it was.
        for x in &mut out {
            x.mu = uniform(&mut rng, x.mu, self.ranges.mu * x.mu);
        }
        (out, rng)
    }

    /// One contact's draws: load, then `speed` (drawn or given), κ, angle, creepages, position.
    fn draw(
        &self,
        rng: &mut ChaCha8Rng,
        c: &ContactNominal,
        run: usize,
        contact: usize,
        speed: impl FnOnce(&mut ChaCha8Rng) -> f64,
    ) -> SampledInputs {
        let r = &self.ranges;
        let normal_load = uniform(rng, c.normal_load, r.normal_load * c.normal_load);
        let speed = speed(rng);
        let kappa = uniform(rng, c.kappa, r.kappa * c.kappa);
        let contact_angle = uniform(rng, c.contact_angle, r.contact_angle);
        let mut creepage = [0.0; 3];
        for ((x, &nom), &half) in creepage.iter_mut().zip(&c.creepage).zip(&r.creepage) {
            *x = uniform(rng, nom, half * nom.abs());
        }
        let lateral_position = uniform(rng, c.lateral_position, r.lateral_position);
        // Hertz with fixed curvatures: a, b ∝ N^(1/3).
        let scale = (normal_load / c.normal_load).powf(1.0 / 3.0);
        SampledInputs {
            run,
            contact,
            normal_load,
            speed,
            kappa,
            lambda: self.nominal.lambda,
            contact_angle,
            creepage,
            lateral_position,
            mu: c.mu,
            semi_axes: [c.semi_axes[0] * scale, c.semi_axes[1] * scale],
        }
    }

    fn one<L>(
        &self,
        linearise: &L,
        inputs: &[SampledInputs],
        rng: &mut ChaCha8Rng,
        s: &mut Scratch,
        cache: Option<&GridCache>,
    ) -> (Option<WheelSample>, Result<NyquistResult>)
    where
        L: Fn(&SampledInputs) -> Result<LinearContact> + Sync,
    {
        let mut sampled = None;
        let outcome = self.one_inner(linearise, inputs, rng, s, cache, &mut sampled);
        (sampled, outcome)
    }

    fn one_inner<L>(
        &self,
        linearise: &L,
        inputs: &[SampledInputs],
        rng: &mut ChaCha8Rng,
        s: &mut Scratch,
        cache: Option<&GridCache>,
        sampled: &mut Option<WheelSample>,
    ) -> Result<NyquistResult>
    where
        L: Fn(&SampledInputs) -> Result<LinearContact> + Sync,
    {
        let mut contacts = Vec::with_capacity(inputs.len());
        for i in inputs {
            let (linear, dynamics) =
                nonsteady_contact(&self.contact_dynamics, i, linearise(i)?, self.options.f_max)?;
            contacts.push(Contact {
                linear,
                angle: i.contact_angle,
                dynamics,
            });
        }
        let wheel = match &self.wheel {
            WheelSource::Modes(w) => w.clone(),
            WheelSource::Table {
                table,
                side,
                damping,
            } => {
                let points: Vec<ContactPoint> = inputs
                    .iter()
                    .map(|i| ContactPoint {
                        y: i.lateral_position,
                        angle: i.contact_angle,
                    })
                    .collect();
                WheelModes::from_table(table, &points, *side, damping)?
            }
        };
        let r = &self.ranges;
        let (wheel, drawn) = wheel_scatter::sample(
            rng,
            wheel,
            r.frequency_scatter,
            r.damping,
            r.low_order_damping,
        )?;
        *sampled = drawn;
        let wheel = if self.rotation {
            // The wheel's angular speed from the nominal contact's rolling radius.
            let r = wheel.rolling_radius().ok_or_else(|| {
                Error::input(
                    "rotation",
                    "needs the rolling radius: a modal table, or WheelModes::with_rolling_radius",
                )
            })?;
            wheel.with_rotation(inputs[0].speed / r)?
        } else {
            wheel
        };
        let model =
            Model::new(wheel, self.rail.clone(), contacts)?.with_directions(self.directions);
        nyquist_cached(&model, &self.options, s, cache)
    }

    /// Grid and mobilities shared by all runs, built once per study (`None` for a rotating
    /// wheel, whose grid follows the resonances that each run's speed moves, and for sampled
    /// wheel modes, whose grid and transfer functions are each run's own): the grid
    /// depends on the mode frequencies and damping only (the same for every run), the wheel
    /// mobility also on the shapes (fixed unless re-interpolated from a table per run), the
    /// rail's on nothing sampled.
    pub fn grid_cache(&self) -> Result<Option<GridCache>> {
        if self.rotation || self.ranges.wheel_sampled() {
            return Ok(None);
        }
        self.cache().map(Some)
    }

    fn cache(&self) -> Result<GridCache> {
        match &self.wheel {
            WheelSource::Modes(w) => GridCache::new(w, &self.rail, &self.options, true),
            WheelSource::Table {
                table,
                side,
                damping,
            } => {
                let n = &self.nominal;
                let mut points = vec![ContactPoint {
                    y: n.lateral_position,
                    angle: n.contact_angle,
                }];
                points.extend(self.others.iter().map(|o| ContactPoint {
                    y: o.lateral_position,
                    angle: o.contact_angle,
                }));
                let w = WheelModes::from_table(table, &points, *side, damping)?;
                GridCache::new(&w, &self.rail, &self.options, false)
            }
        }
    }

    /// Runs `runs` on `threads` worker threads (0: rayon's default). Results in run order.
    pub fn run<L>(
        &self,
        linearise: &L,
        runs: Range<usize>,
        threads: usize,
    ) -> Result<Vec<RunResult>>
    where
        L: Fn(&SampledInputs) -> Result<LinearContact> + Sync,
    {
        self.validate()?;
        let cache = self.grid_cache()?;
        let pool = thread_pool(threads)?;
        Ok(self.run_in(linearise, runs, &pool, cache.as_ref()))
    }

    /// Runs `runs` in `pool` with a grid cache from [`MonteCarlo::grid_cache`] (a study
    /// object keeps both for all its chunks). The caller has validated the study.
    pub fn run_in<L>(
        &self,
        linearise: &L,
        runs: Range<usize>,
        pool: &rayon::ThreadPool,
        cache: Option<&GridCache>,
    ) -> Vec<RunResult>
    where
        L: Fn(&SampledInputs) -> Result<LinearContact> + Sync,
    {
        self.run_cancellable(linearise, runs, pool, cache, &AtomicBool::new(false))
    }

    /// [`MonteCarlo::run_in`] with a cancellation token, checked by every run before it
    /// starts: once `cancel` is set (from any thread, e.g. a linearisation or a signal
    /// handler), the runs not yet started are skipped and the ones under way finish. The
    /// finished runs are returned in run order (each carries its index in `inputs.run`), and
    /// each is the same as in an uncancelled study. On one thread the runs go in index order,
    /// so a cancel set during run `k` returns exactly the runs up to `k`.
    pub fn run_cancellable<L>(
        &self,
        linearise: &L,
        runs: Range<usize>,
        pool: &rayon::ThreadPool,
        cache: Option<&GridCache>,
        cancel: &AtomicBool,
    ) -> Vec<RunResult>
    where
        L: Fn(&SampledInputs) -> Result<LinearContact> + Sync,
    {
        let done: Vec<Option<RunResult>> = pool.install(|| {
            runs.into_par_iter()
                .map_init(
                    || Scratch::new(DOF * (1 + self.others.len())),
                    |s, i| {
                        if cancel.load(Ordering::Acquire) {
                            return None;
                        }
                        let (mut all, mut rng) = self.sample_stream(i);
                        let (wheel, outcome) = self.one(linearise, &all, &mut rng, s, cache);
                        let others = all.split_off(1);
                        Some(RunResult {
                            inputs: all[0],
                            others,
                            wheel,
                            outcome,
                        })
                    },
                )
                .collect()
        });
        done.into_iter().flatten().collect()
    }
}

/// A worker pool of `threads` threads (0: one per core), capped at the machine's cores: runs
/// are CPU-bound and independent of the thread count, so more threads than cores only add
/// scheduling cost (10 000 requested threads used to take over a minute to start).
pub fn thread_pool(threads: usize) -> Result<rayon::ThreadPool> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = if threads == 0 {
        cores
    } else {
        threads.min(cores)
    };
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::input("threads", e.to_string()))
}
