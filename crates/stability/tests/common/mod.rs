//! Helpers shared by the integration tests: hand-built modal systems on a rigid rail.
#![allow(dead_code)]

use stability::LinearContact;
use stability::coupling::{Contact, Model};
use stability::nyquist::{NyquistOptions, NyquistResult, Scratch, nyquist};
use stability::rail::Rail;
use stability::wheel::WheelModes;

pub fn contact(n: f64, v: f64, kn: f64, j: [[f64; 3]; 3], f0: [f64; 3]) -> Contact {
    Contact {
        linear: LinearContact::new(n, v, kn, j, f0).unwrap(),
        angle: 0.0,
        dynamics: None,
    }
}

pub fn model(freq: &[f64], zeta: &[f64], shapes: &[[f64; 4]], c: Contact, rail: Rail) -> Model {
    let w = WheelModes::new(
        freq.to_vec(),
        zeta.to_vec(),
        1,
        shapes.iter().flatten().copied().collect(),
    )
    .unwrap();
    Model::new(w, rail, vec![c]).unwrap()
}

pub fn sweep(m: &Model, f_min: f64, f_max: f64) -> NyquistResult {
    let o = NyquistOptions {
        f_min,
        f_max,
        ..Default::default()
    };
    nyquist(m, &o, &mut Scratch::new(m.dim())).unwrap()
}

pub fn lateral_slope(s: f64) -> [[f64; 3]; 3] {
    [[0.0; 3], [0.0, s, 0.0], [0.0; 3]]
}

/// The paper's falling friction, eq. (1): μ(γ) = μ0 (1 − λ e^(−κ/γ)), and dμ/dγ.
pub fn falling(mu0: f64, lambda: f64, kappa: f64, g: f64) -> (f64, f64) {
    let e = (-kappa / g).exp();
    (
        mu0 * (1.0 - lambda * e),
        -mu0 * lambda * e * kappa / (g * g),
    )
}

/// ∂(F/N)/∂(ξ, η) of the isotropic fully sliding law `F/N = −μ(γ) γ̂` (μ0 0.35, λ 0.65,
/// κ 0.009), in the 3×3 (ξ, η, φ) layout: `−(μ/γ)(I − γ̂γ̂ᵀ) − μ'(γ) γ̂γ̂ᵀ`, symmetric, its
/// falling part acting along the creep direction only.
pub fn sliding_jacobian(xi: f64, eta: f64) -> [[f64; 3]; 3] {
    let g = xi.hypot(eta);
    let (mu, dmu) = falling(0.35, 0.65, 0.009, g);
    let u = [xi / g, eta / g];
    let mut j = [[0.0; 3]; 3];
    for p in 0..2 {
        for q in 0..2 {
            let delta = if p == q { 1.0 } else { 0.0 };
            j[p][q] = -(mu / g) * (delta - u[p] * u[q]) - dmu * u[p] * u[q];
        }
    }
    j
}

/// Near-threshold check of Nyquist against the exact poles for a family of models scaled by
/// α (`build(α)`): `None` if the family is not stable at 0 and unstable at 1e3; otherwise
/// the onset α_c by bisection on the poles, after asserting that the sweep is stable at
/// 0.97 α_c and finds as many instabilities as unstable poles at 1.03 α_c, each within 2 %
/// of a pole frequency.
pub fn check_onset(build: &dyn Fn(f64) -> Model, what: &str) -> Option<f64> {
    use stability::poles::unstable_poles;
    let n_unst = |alpha: f64| unstable_poles(&build(alpha)).unwrap().len();
    if n_unst(0.0) != 0 || n_unst(1e3) == 0 {
        return None;
    }
    let (mut lo, mut hi) = (0.0, 1e3);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if n_unst(mid) > 0 { hi = mid } else { lo = mid }
    }
    let ac = 0.5 * (lo + hi);
    let below = sweep(&build(0.97 * ac), 50.0, 10_000.0);
    assert_eq!(below.net_count, 0, "{what}: below onset {below:?}");
    let m = build(1.03 * ac);
    let above = sweep(&m, 50.0, 10_000.0);
    let poles = unstable_poles(&m).unwrap();
    assert_eq!(
        above.net_count as usize,
        poles.len(),
        "{what}: {above:?} vs {poles:?}"
    );
    for i in &above.instabilities {
        let near = poles
            .iter()
            .map(|p| (p.frequency - i.frequency).abs() / p.frequency)
            .fold(f64::INFINITY, f64::min);
        assert!(
            near < 0.02,
            "{what}: crossing {} Hz, poles {poles:?}",
            i.frequency
        );
    }
    Some(ac)
}

/// A random creep Jacobian (entries in ±1), steady force ratios (±0.2, ±0.35, 0) and normal
/// stiffness (1e7–1e9 N/m, log-uniform) for the near-threshold tests.
pub fn random_contact_law(rng: &mut rand_chacha::ChaCha8Rng) -> ([[f64; 3]; 3], [f64; 3], f64) {
    use rand::RngExt;
    let mut j0 = [[0.0; 3]; 3];
    for row in &mut j0 {
        for v in row.iter_mut() {
            *v = rng.random_range(-1.0..1.0);
        }
    }
    let f0 = [
        rng.random_range(-0.2..0.2),
        rng.random_range(-0.35..0.35),
        0.0,
    ];
    (j0, f0, 10f64.powf(rng.random_range(7.0..9.0)))
}
