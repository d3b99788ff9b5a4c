//! Annular plate clamped at the inner radius b, free at the outer radius a, against the
//! Kirchhoff thin-plate solution (A. W. Leissa, *Vibration of Plates*, NASA SP-160, 1969,
//! §2.2: `W = A J_n(kr) + B Y_n(kr) + C I_n(kr) + D K_n(kr)`, `k⁴ = ρ t ω² / D`,
//! clamped `W = W' = 0` at b, free `M_r = V_r = 0` at a with
//! `M_r ∝ W'' + ν (W'/r − n² W/r²)` and
//! `V_r ∝ (∇²W)' + (1 − ν) n² (W − r W') / r³`).
//! The roots `λ = k a` of the 4×4 determinant are found here by scanning and bisection,
//! with the Bessel functions from their integral representations (Abramowitz & Stegun
//! 9.1.21, 9.1.22, 9.6.19, 9.6.24).
//!
//! Plate a = 0.5 m, b = 0.15 m, t = 10 mm (a/t = 50): transverse shear and rotary inertia
//! lower Kirchhoff's frequencies by ≈ (k t)²/(6(1−ν)) ≲ 0.5 % for these modes (Mindlin);
//! measured ≤ 0.43 %, tolerance 0.5 % (1.2×, the Mindlin bound).

use squeal_core::modal::ModeType;
use std::f64::consts::PI;
use wheelfe::assembly::Boundary;
use wheelfe::element::Material;
use wheelfe::mesh::Mesh;
use wheelfe::modes::{Options, solve};
use wheelfe::outline::Outline;

/// Composite Simpson on [lo, hi] with `m` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, lo: f64, hi: f64, m: usize) -> f64 {
    let h = (hi - lo) / m as f64;
    let mut s = f(lo) + f(hi);
    for i in 1..m {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(lo + i as f64 * h);
    }
    s * h / 3.0
}

fn jn(n: i32, x: f64) -> f64 {
    simpson(|t| (n as f64 * t - x * t.sin()).cos(), 0.0, PI, 2000) / PI
}
fn yn(n: i32, x: f64) -> f64 {
    let nf = n as f64;
    let a = simpson(|t| (x * t.sin() - nf * t).sin(), 0.0, PI, 4000) / PI;
    let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
    let b = simpson(
        |t| ((nf * t).exp() + sign * (-nf * t).exp()) * (-x * t.sinh()).exp(),
        0.0,
        8.0,
        4000,
    ) / PI;
    a - b
}
fn in_(n: i32, x: f64) -> f64 {
    simpson(
        |t| (x * t.cos()).exp() * (n as f64 * t).cos(),
        0.0,
        PI,
        2000,
    ) / PI
}
fn kn(n: i32, x: f64) -> f64 {
    simpson(
        |t| (-x * t.cosh()).exp() * (n as f64 * t).cosh(),
        0.0,
        8.0,
        4000,
    )
}

/// `[Z, Z', Z'', Z''']` at x of a Bessel (`modified = false`) or modified Bessel function.
fn derivs(f: fn(i32, f64) -> f64, n: i32, x: f64, modified: bool, k_like: bool) -> [f64; 4] {
    let z = f(n, x);
    let (lo, hi) = (f((n - 1).abs(), x), f(n + 1, x));
    // Z_{-1} = -Z_1 for J, Y; I_{-1} = I_1, K_{-1} = K_1.
    let lo = if n == 0 && !modified { -hi } else { lo };
    let d1 = if !modified {
        0.5 * (lo - hi)
    } else if k_like {
        -0.5 * (lo + hi)
    } else {
        0.5 * (lo + hi)
    };
    let nn = (n * n) as f64;
    // Higher derivatives from the (modified) Bessel equation and its derivative.
    let d2 = if modified {
        -d1 / x + (1.0 + nn / (x * x)) * z
    } else {
        -d1 / x - (1.0 - nn / (x * x)) * z
    };
    let d3 = if modified {
        -d2 / x + d1 / (x * x) + (1.0 + nn / (x * x)) * d1 - 2.0 * nn / x.powi(3) * z
    } else {
        -d2 / x + d1 / (x * x) - (1.0 - nn / (x * x)) * d1 - 2.0 * nn / x.powi(3) * z
    };
    [z, d1, d2, d3]
}

fn determinant(mut m: [[f64; 4]; 4]) -> f64 {
    let mut det = 1.0;
    for c in 0..4 {
        let p = (c..4)
            .max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))
            .unwrap();
        if p != c {
            m.swap(p, c);
            det = -det;
        }
        det *= m[c][c];
        for r in c + 1..4 {
            let f = m[r][c] / m[c][c];
            for k in c..4 {
                m[r][k] -= f * m[c][k];
            }
        }
    }
    det
}

/// Frequency determinant in λ = k a for harmonic n, b/a = beta.
fn plate_det(n: i32, lam: f64, beta: f64, nu: f64) -> f64 {
    let a = 1.0;
    let k = lam / a;
    let b = beta * a;
    // (Bessel function, modified (I, K)?, K-like derivative signs?) per term of the solution
    type Term = (fn(i32, f64) -> f64, bool, bool);
    let basis: [Term; 4] = [
        (jn, false, false),
        (yn, false, false),
        (in_, true, false),
        (kn, true, true),
    ];
    let nn = (n * n) as f64;
    let mut m = [[0.0; 4]; 4];
    for (c, &(f, modified, k_like)) in basis.iter().enumerate() {
        // W^(j)(r) = k^j Z^(j)(k r)
        let zb = derivs(f, n, k * b, modified, k_like);
        let za = derivs(f, n, k * a, modified, k_like);
        let w = |z: &[f64; 4], j: usize| k.powi(j as i32) * z[j];
        m[0][c] = w(&zb, 0);
        m[1][c] = w(&zb, 1);
        let r = a;
        m[2][c] = w(&za, 2) + nu * (w(&za, 1) / r - nn * w(&za, 0) / (r * r));
        // (∇²W)' = W''' + W''/r − W'/r² − n² W'/r² + 2 n² W / r³
        let lap_d = w(&za, 3) + w(&za, 2) / r - w(&za, 1) / (r * r) - nn * w(&za, 1) / (r * r)
            + 2.0 * nn * w(&za, 0) / r.powi(3);
        m[3][c] = lap_d + (1.0 - nu) * nn * (w(&za, 0) - r * w(&za, 1)) / r.powi(3);
    }
    // Scale columns (I_n grows, K_n decays) so the sign of the determinant is well defined.
    for c in 0..4 {
        let s = (0..4).fold(0.0f64, |s, r| s.max(m[r][c].abs()));
        for r in 0..4 {
            m[r][c] /= s;
        }
    }
    determinant(m)
}

fn first_root(n: i32, beta: f64, nu: f64) -> f64 {
    let mut lo = 1.0; // x = k b ≥ 0.3: the K, Y integrals on [0, 8] are converged
    let mut dlo = plate_det(n, lo, beta, nu);
    loop {
        let hi = lo + 0.05;
        let dhi = plate_det(n, hi, beta, nu);
        if dlo.signum() != dhi.signum() {
            let (mut a, mut b, mut da) = (lo, hi, dlo);
            for _ in 0..40 {
                let c = 0.5 * (a + b);
                let dc = plate_det(n, c, beta, nu);
                if dc.signum() == da.signum() {
                    a = c;
                    da = dc;
                } else {
                    b = c;
                }
            }
            return 0.5 * (a + b);
        }
        lo = hi;
        dlo = dhi;
        assert!(lo < 20.0, "no root for n = {n}");
    }
}

#[test]
fn bessel_functions_are_right() {
    // A&S Table 9.1 / 9.8 values.
    assert!((jn(0, 1.0) - 0.765_197_686_6).abs() < 1e-9);
    assert!((yn(1, 2.0) - (-0.107_032_431_5)).abs() < 1e-8);
    assert!((in_(2, 1.5) - 0.337_835_2).abs() < 1e-6);
    assert!((kn(0, 1.0) - 0.421_024_438_2).abs() < 1e-9);
}

#[test]
fn clamped_free_annular_plate_matches_kirchhoff() {
    let (a, b, t) = (0.5, 0.15, 0.01);
    let outline = Outline::new(&[[b, 0.0], [a, 0.0], [a, t], [b, t], [b, 0.0]]).unwrap();
    let mesh = Mesh::new(&outline, 0.005).unwrap();
    let mat = Material::STEEL;
    let opts = Options {
        harmonics: (0..=4).collect(),
        f_max: 600.0,
        boundary: Boundary::fixed_radius(b),
        ..Options::default()
    };
    let sol = solve(&mesh, &mat, &opts).unwrap();
    let d = mat.youngs_modulus * t.powi(3) / (12.0 * (1.0 - mat.poisson.powi(2)));
    for h in &sol.harmonics {
        let lam = first_root(h.n as i32, b / a, mat.poisson);
        let f_ref = lam * lam / (a * a) * (d / (mat.density * t)).sqrt() / (2.0 * PI);
        let f = h
            .modes
            .iter()
            .find(|m| m.kind == ModeType::Axial)
            .expect("an axial mode")
            .frequency;
        println!(
            "n = {}: λ² = {:.4}, FE {f:.2} Hz vs Kirchhoff {f_ref:.2} Hz ({:+.2} %)",
            h.n,
            lam * lam,
            100.0 * (f / f_ref - 1.0)
        );
        // Measured ≤ 0.43 % below Kirchhoff (n = 4): the axisymmetric solid has the shear
        // deformation and rotary inertia that the thin plate neglects, which lower the
        // frequencies more as n grows; the README states ≤ 0.5 %.
        assert!(
            (f / f_ref - 1.0).abs() < 0.005,
            "n = {}: {f} vs {f_ref}",
            h.n
        );
    }
}
