//! Rail mobility against closed forms: free infinite Euler–Bernoulli beam
//! `Y = (1 − i)/(4 m c_B)` (Cremer, Heckl & Petersson, *Structure-borne Sound*), the static
//! deflection of a beam on an elastic foundation `w = Fβ/(2s)` with `β⁴ = s/(4EI)`
//! (Hetényi, *Beams on Elastic Foundation*), and the track resonances where `ρAω² = s(ω)`.

use num_complex::Complex64 as C64;
use stability::beam::{BeamSupport, BeamTheory};
use stability::rail::{Rail, uic60_concrete};
use std::f64::consts::TAU;

fn free(b: BeamSupport) -> BeamSupport {
    BeamSupport {
        pad_stiffness: 0.0,
        sleeper_mass: 0.0,
        ballast_stiffness: 0.0,
        ..b
    }
}

/// Exact formula, so the tolerance is round-off (1e-12 relative).
#[test]
fn free_euler_bernoulli_matches_closed_form() {
    let (v, _) = uic60_concrete();
    let b = free(v);
    let m = b.mass_per_length();
    let ei = b.young * b.inertia;
    for &f in &[50.0, 400.0, 3000.0, 10000.0] {
        let w = TAU * f;
        let cb = (ei / m).sqrt().sqrt() * w.sqrt(); // c_B = (EI/m)^{1/4} √ω
        let expect = C64::new(1.0, -1.0) / (4.0 * m * cb);
        let y = C64::new(0.0, w) * b.receptance(BeamTheory::EulerBernoulli, w);
        assert!(
            (y - expect).norm() < 1e-12 * expect.norm(),
            "{f}: {y} vs {expect}"
        );
    }
}

/// Timoshenko tends to Euler–Bernoulli at low frequency: the shear and rotary-inertia
/// corrections scale as (k r_g)²(1 + E/κG) ∝ f, about 6e-3 at 10 Hz and 6e-4 at 1 Hz for UIC60
/// (bounds 1 % and 0.1 %), and Timoshenko is more flexible at high frequency.
#[test]
fn timoshenko_tends_to_euler_bernoulli() {
    let (v, _) = uic60_concrete();
    let b = free(v);
    let r = |f: f64| {
        let w = TAU * f;
        (
            b.receptance(BeamTheory::Timoshenko, w),
            b.receptance(BeamTheory::EulerBernoulli, w),
        )
    };
    let (t, e) = r(10.0);
    assert!((t - e).norm() < 1e-2 * e.norm(), "{t} vs {e}");
    let (t, e) = r(1.0);
    assert!((t - e).norm() < 1e-3 * e.norm(), "{t} vs {e}");
    let (t, e) = r(3000.0);
    assert!(t.norm() > 1.1 * e.norm());
}

/// Static (ω → 0) receptance on a massless two-spring support: `β/(2s)` with `s` the pad and
/// ballast in series. At 1e-3 Hz the inertia terms are ~1e-10 of the stiffness: 1e-8 tolerance.
#[test]
fn static_deflection_on_elastic_foundation() {
    let (v, _) = uic60_concrete();
    let b = BeamSupport {
        sleeper_mass: 0.0,
        pad_loss: 0.0,
        ballast_loss: 0.0,
        ..v
    };
    let s = b.pad_stiffness * b.ballast_stiffness / (b.pad_stiffness + b.ballast_stiffness);
    let beta = (s / (4.0 * b.young * b.inertia)).powf(0.25);
    let expect = beta / (2.0 * s);
    // Timoshenko with a (near) shear-rigid section (κ = 1e6) must reduce to the same; its
    // shear deflection is then ~ s/(κGA β²) ≈ 1e-7 relative, hence 1e-6.
    let stiff = BeamSupport {
        shear_coefficient: 1e6,
        ..b
    };
    for (theory, beam, tol) in [
        (BeamTheory::EulerBernoulli, b, 1e-8),
        (BeamTheory::Timoshenko, stiff, 1e-6),
    ] {
        let a = beam.receptance(theory, TAU * 1e-3);
        assert!(
            (a.re - expect).abs() < tol * expect && a.im.abs() < tol * expect,
            "{theory:?}: {a} vs {expect}"
        );
    }
    // With the real UIC60 shear stiffness the deflection is larger (shear adds to bending).
    assert!(b.receptance(BeamTheory::Timoshenko, TAU * 1e-3).re > 1.02 * expect);
}

/// The two track resonances (rail bouncing on the ballast, rail on the pads against the
/// sleeper) are the roots of `ρAω² = s(ω)`, where the point receptance of a lightly damped
/// beam diverges. Peak of |Y| found on a 0.05 Hz grid must lie within 0.5 % of each root
/// (the 1 % loss factors move the peak by less than that).
#[test]
fn support_resonances() {
    let (v, _) = uic60_concrete();
    let b = BeamSupport {
        pad_loss: 0.01,
        ballast_loss: 0.01,
        ..v
    };
    // Roots of the undamped two-DOF frequency equation, by bisection on q(ω).
    let q = |f: f64| {
        let w = TAU * f;
        let (kp, kb, ms) = (b.pad_stiffness, b.ballast_stiffness, b.sleeper_mass);
        b.mass_per_length() * w * w - kp * (kb - ms * w * w) / (kp + kb - ms * w * w)
    };
    let root = |mut lo: f64, mut hi: f64| {
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if q(lo).signum() == q(mid).signum() {
                lo = mid
            } else {
                hi = mid
            }
        }
        0.5 * (lo + hi)
    };
    // The pole of s(ω) at kp + kb = ms ω² separates the two roots.
    let pole = ((b.pad_stiffness + b.ballast_stiffness) / b.sleeper_mass).sqrt() / TAU;
    let f1 = root(1.0, pole * 0.999);
    let f2 = root(pole * 1.001, 5000.0);
    assert!(
        f1 > 50.0 && f1 < 150.0 && f2 > 400.0 && f2 < 900.0,
        "{f1} {f2}"
    );
    for theory in [BeamTheory::EulerBernoulli, BeamTheory::Timoshenko] {
        for (f0, lo, hi) in [(f1, 0.5 * f1, pole * 0.99), (f2, pole * 1.01, 2.0 * f2)] {
            let mut best = (0.0, 0.0);
            let mut f = lo;
            while f < hi {
                let a = (b.receptance(theory, TAU * f) * (TAU * f)).norm();
                if a > best.1 {
                    best = (f, a);
                }
                f += 0.05;
            }
            assert!(
                (best.0 - f0).abs() < 5e-3 * f0,
                "{theory:?}: peak {} vs root {f0}",
                best.0
            );
        }
    }
}

/// Contact-angle rotation: the normal mobility mixes vertical and lateral as cos²/sin².
#[test]
fn contact_angle_rotation() {
    let rail = Rail::uic60_timoshenko();
    let f = 800.0;
    let t = rail.track_mobility(f);
    let d: f64 = 0.3;
    let c = rail.contact_mobility(f, d, d);
    let (s, co) = d.sin_cos();
    let expect = t[1][1] * s * s + t[2][2] * co * co;
    assert!((c[2][2] - expect).norm() < 1e-14 * expect.norm());
    assert!((c[1][2] - c[2][1]).norm() < 1e-14 * expect.norm());
    // Passive: the real part of the mobility is positive.
    assert!(t[1][1].re > 0.0 && t[2][2].re > 0.0);
}
