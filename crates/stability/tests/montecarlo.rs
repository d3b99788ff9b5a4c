//! Monte Carlo driver: sampling, reproducibility, failure recording, and the single-mode
//! closed form run by run, with an analytic falling friction law written here.
use stability::montecarlo::ContactDynamicsChoice;

mod common;
use common::lateral_slope;
use stability::coupling::Directions;
use stability::montecarlo::{MonteCarlo, Nominal, Ranges, SampledInputs, WheelSource};
use stability::nyquist::NyquistOptions;
use stability::rail::Rail;
use stability::wheel::WheelModes;
use stability::{Error, LinearContact, Result};
use std::f64::consts::TAU;

const MU0: f64 = 0.35;
const ETA_S: f64 = 0.002;

/// Lateral friction curve `f(η) = −μ0 tanh(η/η_s)·(1 − λ e^{−κ/η})` (η > 0: the paper's
/// Eq. (1) falling factor on a saturating curve), and its exact slope `∂f/∂η`.
fn law(eta: f64, kappa: f64, lambda: f64) -> (f64, f64) {
    let t = (eta / ETA_S).tanh();
    let e = (-kappa / eta).exp();
    let g = 1.0 - lambda * e;
    let dg = -lambda * e * kappa / (eta * eta);
    (-MU0 * t * g, -MU0 * ((1.0 - t * t) / ETA_S * g + t * dg))
}

fn linearise(i: &SampledInputs) -> Result<LinearContact> {
    let (f, slope) = law(i.creepage[1], i.kappa, i.lambda);
    let delta = 1e-4 * (i.normal_load / 7e4f64).cbrt(); // Hertz approach scale
    LinearContact::new(
        i.normal_load,
        i.speed,
        1.5 * i.normal_load / delta,
        lateral_slope(slope),
        [0.0, f, 0.0],
    )
}

/// Case 1 of the paper (Table 3): N = 69.7 kN, 60 km/h, creepages (0.0045, 0.0087, −0.0355),
/// contact angle −1°, κ = 0.007 (saturation creepage), λ = 0.65.
fn case1() -> Nominal {
    Nominal {
        normal_load: 69.7e3,
        speed: 60.0 / 3.6,
        kappa: 0.007,
        lambda: 0.65,
        contact_angle: (-1.0f64).to_radians(),
        creepage: [0.0045, 0.0087, -0.0355],
        lateral_position: 0.0,
        mu: MU0,
        semi_axes: [6.196e-3, 4.875e-3],
    }
}

fn study(wheel: WheelModes, seed: u64) -> MonteCarlo {
    MonteCarlo {
        contact_dynamics: ContactDynamicsChoice::Steady,
        nominal: case1(),
        ranges: Ranges::default(),
        seed,
        wheel: WheelSource::Modes(wheel),
        rail: Rail::Rigid,
        options: NyquistOptions::default(),
        directions: Directions::ALL,
        rotation: false,
        others: Vec::new(),
    }
}

const FREQ: [f64; 4] = [420.0, 1100.0, 2300.0, 5000.0];
/// Damping of each mode relative to its nominal threshold: two modes sit within the
/// spread of the sampled inputs, one safely stable, one safely unstable.
const MARGIN: [f64; 4] = [0.5, 0.97, 1.03, 2.0];

fn zeta() -> Vec<f64> {
    let n = case1();
    let (_, slope) = law(n.creepage[1], n.kappa, n.lambda);
    let feedback = n.normal_load * slope * 0.01 / n.speed;
    FREQ.iter()
        .zip(MARGIN)
        .map(|(f, m)| m * feedback / (2.0 * TAU * f))
        .collect()
}

fn lateral_modes() -> WheelModes {
    // Decoupled lateral (axial) modes with ψ_y = 0.1 1/√kg.
    let n = FREQ.len();
    WheelModes::new(
        FREQ.to_vec(),
        zeta(),
        1,
        (0..n).flat_map(|_| [0.0, 0.1, 0.0, 0.0]).collect(),
    )
    .unwrap()
}

/// Per run, the single-mode closed form `N·∂f/∂η·ψ²/V > 2ζω` decides each mode; the sweep
/// must report exactly those modes (decoupled lateral modes: the criterion is exact).
#[test]
fn runs_follow_the_closed_form() {
    let mc = study(lateral_modes(), 42);
    let res = mc.run(&linearise, 0..40, 2).unwrap();
    let mut n_unstable = 0;
    let mut n_stable = 0;
    for r in &res {
        let i = &r.inputs;
        let (_, slope) = law(i.creepage[1], i.kappa, i.lambda);
        let out = r.outcome.as_ref().unwrap();
        let mut expect: Vec<f64> = Vec::new();
        for (&f, z) in FREQ.iter().zip(zeta()) {
            if i.normal_load * slope * 0.01 / i.speed > 2.0 * z * TAU * f {
                expect.push(f);
            }
        }
        let got: Vec<f64> = out.instabilities.iter().map(|x| x.mode_frequency).collect();
        assert_eq!(got, expect, "run {}: slope {slope}", i.run);
        n_unstable += expect.len();
        n_stable += 4 - expect.len();
    }
    // The test is only meaningful if both outcomes occur.
    assert!(n_unstable > 0 && n_stable > 0, "{n_unstable} {n_stable}");
}

/// Bit-identical for 1 and 2 threads and for a chunked run range.
#[test]
fn thread_count_and_chunking_independent() {
    let mc = study(lateral_modes(), 7);
    let a = mc.run(&linearise, 0..12, 1).unwrap();
    let b = mc.run(&linearise, 0..12, 2).unwrap();
    let mut c = mc.run(&linearise, 0..5, 2).unwrap();
    c.extend(mc.run(&linearise, 5..12, 1).unwrap());
    assert_eq!(a, b);
    assert_eq!(a, c);
    // Another seed gives other inputs.
    let d = study(lateral_modes(), 8).run(&linearise, 0..1, 1).unwrap();
    assert_ne!(a[0].inputs, d[0].inputs);
}

/// The cancellation token, set from inside run 10 (no clock, no signal): on one thread the
/// runs go in index order, so exactly runs 0..=10 are done; on two, which others finish is
/// the scheduler's (the runs under way finish), but run 10 does and every finished run is
/// the uncancelled study's.
#[test]
fn cancel_from_a_run_skips_the_runs_not_started() {
    use std::sync::atomic::{AtomicBool, Ordering};
    let mc = study(lateral_modes(), 7);
    mc.validate().unwrap();
    let full = mc.run(&linearise, 0..40, 1).unwrap();
    for threads in [1, 2] {
        let cancel = AtomicBool::new(false);
        let law = |i: &SampledInputs| {
            if i.run == 10 {
                cancel.store(true, Ordering::Release);
            }
            linearise(i)
        };
        let pool = stability::montecarlo::thread_pool(threads).unwrap();
        let cache = mc.grid_cache().unwrap();
        let done = mc.run_cancellable(&law, 0..40, &pool, cache.as_ref(), &cancel);
        let runs: Vec<usize> = done.iter().map(|r| r.inputs.run).collect();
        if threads == 1 {
            assert_eq!(runs, (0..=10).collect::<Vec<_>>());
        }
        assert!(
            runs.contains(&10) && cancel.load(Ordering::Acquire),
            "{runs:?}"
        );
        for r in &done {
            assert_eq!(*r, full[r.inputs.run]);
        }
    }
}

/// Samples stay within Table 4's ranges, λ is fixed, and the extremes approach the bounds:
/// for 2000 uniform draws the maximum stays below 98 % of the half-width with probability
/// 0.99^2000 ≈ 2e-9 (per side), so the check cannot fail by chance.
#[test]
fn sampling_follows_table_4() {
    let mc = study(lateral_modes(), 1);
    let nom = case1();
    let s: Vec<SampledInputs> = (0..2000).map(|i| mc.sample(i)).collect();
    let check = |name: &str, v: &dyn Fn(&SampledInputs) -> f64, c: f64, h: f64| {
        let lo = s.iter().map(v).fold(f64::INFINITY, f64::min);
        let hi = s.iter().map(v).fold(f64::NEG_INFINITY, f64::max);
        assert!(lo >= c - h && hi <= c + h, "{name}: {lo}..{hi}");
        assert!(lo < c - 0.98 * h && hi > c + 0.98 * h, "{name}: {lo}..{hi}");
    };
    check(
        "N",
        &|x| x.normal_load,
        nom.normal_load,
        0.05 * nom.normal_load,
    );
    check("V", &|x| x.speed, nom.speed, 0.05 * nom.speed);
    check("kappa", &|x| x.kappa, nom.kappa, 0.05 * nom.kappa);
    check(
        "angle",
        &|x| x.contact_angle,
        nom.contact_angle,
        0.5f64.to_radians(),
    );
    check("xi", &|x| x.creepage[0], 0.0045, 0.00045);
    check("eta", &|x| x.creepage[1], 0.0087, 0.00087);
    check("phi", &|x| x.creepage[2], -0.0355, 0.00355);
    check("y", &|x| x.lateral_position, 0.0, 0.005);
    assert!(s.iter().all(|x| x.lambda == 0.65));
    assert_eq!(mc.sample(17), s[17]);
}

/// A failing linearisation is recorded for that run; the others are kept.
#[test]
fn failed_runs_are_recorded() {
    let mc = study(lateral_modes(), 3);
    let picky = |i: &SampledInputs| -> Result<LinearContact> {
        if i.normal_load > 69.7e3 {
            Err(Error::Convergence {
                what: "test linearisation".into(),
                iterations: 1,
                residual: 1.0,
                detail: "refused".into(),
            })
        } else {
            linearise(i)
        }
    };
    let res = mc.run(&picky, 0..20, 2).unwrap();
    let failed = res.iter().filter(|r| r.outcome.is_err()).count();
    assert!(failed > 0 && failed < 20);
    for r in &res {
        assert_eq!(r.outcome.is_err(), r.inputs.normal_load > 69.7e3);
    }
}

#[test]
fn bad_study_is_input_error() {
    let mut mc = study(lateral_modes(), 3);
    mc.nominal.speed = 0.0;
    assert!(matches!(
        mc.run(&linearise, 0..2, 1),
        Err(Error::Input { .. })
    ));
    let mut mc = study(lateral_modes(), 3);
    mc.options.f_max = mc.options.f_min;
    assert!(matches!(
        mc.run(&linearise, 0..2, 1),
        Err(Error::Input { .. })
    ));
}

/// The shared grid cache (wheel and rail mobilities reused by every run) changes nothing:
/// each run equals a fresh uncached sweep of the same model, bit for bit.
#[test]
fn cached_runs_equal_fresh_sweeps() {
    use stability::coupling::{Contact, Model};
    use stability::nyquist::{Scratch, nyquist};
    let mut mc = study(lateral_modes(), 5);
    mc.rail = Rail::uic60_timoshenko();
    let res = mc.run(&linearise, 0..4, 2).unwrap();
    for r in &res {
        let i = &r.inputs;
        let c = Contact {
            linear: linearise(i).unwrap(),
            angle: i.contact_angle,
            dynamics: None,
        };
        let m = Model::new(lateral_modes(), mc.rail.clone(), vec![c]).unwrap();
        let fresh = nyquist(&m, &mc.options, &mut Scratch::new(4)).unwrap();
        assert_eq!(r.outcome.as_ref().unwrap(), &fresh);
    }
}

/// Two contacts on one wheel (an outer wheel's flange root and flange): per mode the feedback
/// adds up, `Σ_c N_c ∂f/∂η_c ψ_c²/V > 2ζω`, each contact with its own sampled load, κ and
/// creepage; the modes are as far apart as in `runs_follow_the_closed_form`.
#[test]
fn two_contacts_follow_the_closed_form() {
    use stability::montecarlo::ContactNominal;
    let (psi0, psi1) = (0.1, 0.06);
    let flange = ContactNominal {
        normal_load: 40e3,
        kappa: 0.009,
        contact_angle: 1.0,
        creepage: [0.0, 0.0095, 0.0],
        lateral_position: 0.0,
        mu: MU0,
        semi_axes: [3e-3, 2e-3],
    };
    let feedback = |n0: f64, s0: f64, n1: f64, s1: f64, v: f64| {
        (n0 * s0 * psi0 * psi0 + n1 * s1 * psi1 * psi1) / v
    };
    let nom = case1();
    let (_, s0) = law(nom.creepage[1], nom.kappa, nom.lambda);
    let (_, s1) = law(flange.creepage[1], flange.kappa, nom.lambda);
    let fb = feedback(nom.normal_load, s0, flange.normal_load, s1, nom.speed);
    let zeta: Vec<f64> = FREQ
        .iter()
        .zip(MARGIN)
        .map(|(f, m)| m * fb / (2.0 * TAU * f))
        .collect();
    let shapes = (0..FREQ.len())
        .flat_map(|_| [0.0, psi0, 0.0, 0.0, 0.0, psi1, 0.0, 0.0])
        .collect();
    let w = WheelModes::new(FREQ.to_vec(), zeta.clone(), 2, shapes).unwrap();
    let mut mc = study(w, 9);
    mc.others = vec![flange];
    let res = mc.run(&linearise, 0..40, 2).unwrap();
    let (mut n_unstable, mut n_stable) = (0, 0);
    for r in &res {
        let (i, o) = (&r.inputs, &r.others[0]);
        assert_eq!(o.contact, 1);
        assert_eq!(o.speed, i.speed);
        let (_, s0) = law(i.creepage[1], i.kappa, i.lambda);
        let (_, s1) = law(o.creepage[1], o.kappa, o.lambda);
        let fb = feedback(i.normal_load, s0, o.normal_load, s1, i.speed);
        let expect: Vec<f64> = FREQ
            .iter()
            .zip(&zeta)
            .filter(|&(&f, &z)| fb > 2.0 * z * TAU * f)
            .map(|(&f, _)| f)
            .collect();
        let got: Vec<f64> = r
            .outcome
            .as_ref()
            .unwrap()
            .instabilities
            .iter()
            .map(|x| x.mode_frequency)
            .collect();
        assert_eq!(got, expect, "run {}", i.run);
        n_unstable += expect.len();
        n_stable += FREQ.len() - expect.len();
    }
    assert!(n_unstable > 0 && n_stable > 0, "{n_unstable} {n_stable}");
    // The nominal contact's draws do not change when contacts are added.
    let one = study(lateral_modes(), 9).run(&linearise, 0..40, 1).unwrap();
    for (a, b) in one.iter().zip(&res) {
        assert_eq!(a.inputs, b.inputs);
    }
    // Wheel modes for one contact point with a second contact in the study: an input error.
    mc.wheel = WheelSource::Modes(lateral_modes());
    assert!(
        matches!(mc.run(&linearise, 0..1, 1), Err(Error::Input { name, .. }) if name == "wheel")
    );
}
