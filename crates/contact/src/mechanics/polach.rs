//! Polach's creep-force model: 1999 (VSD 33 suppl., with spin) and its 2005 extension
//! (Wear 258) with the reduction factors `kA` (adhesion) and `kS` (slip), `kS ≤ kA ≤ 1`;
//! `kA = kS = 1` is the 1999 model.
//!
//! * `s_yC = η + φ a` if `|η + φ a| > |η|`, else `η`; `s_C = √(ξ² + s_yC²)`;
//! * `C = (3/8)(G/a) c_jj`, `c_jj = √((C11 ξ/s_C)² + (C22 s_yC/s_C)²)`;
//! * `ε = (2/3) C π a² b s_C/(μN)`, `F = (2μN/π)(kA ε/(1 + (kA ε)²) + atan(kS ε))`;
//! * spin: `ε_M = (8/3) G b √(ab) C23 s_C /(μN (1 + 6.3(1 - e^(-a/b))))`,
//!   `δ = (ε_M² - 1)/(ε_M² + 1)`, `K_M = |ε_M|(δ³/3 - δ²/2 + 1/6) - √((1-δ²)³)/3`,
//!   `F_yS = (9/16) a μN K_M (1 + 6.3(1 - e^(-a/b))) φ/s_C` (K_M ≤ 0: opposes φ);
//! * `Fx = -F ξ/s_C`, `Fy = -F η/s_C + F_yS` (Kalker's signs).
//!
//! Polach gives no spin moment: `Mz` is Kalker's linear moment scaled by
//! `F/F_lin` with `F_lin = G a b c_jj s_C` (heuristic, as for SHE).

use super::patch::Patch;
use std::f64::consts::PI;

#[inline]
pub fn polach_force(patch: &Patch, creepage: [f64; 3], mu: f64, k_a: f64, k_s: f64) -> [f64; 3] {
    let [xi, eta, phi] = creepage;
    let (a, b, g, n) = (patch.a, patch.b, patch.shear_modulus, patch.normal_force);
    let c = patch.stiffness.c;
    let mun = mu * n;
    if mun <= 0.0 {
        return [0.0; 3];
    }
    let syc = if (eta + phi * a).abs() > eta.abs() {
        eta + phi * a
    } else {
        eta
    };
    let sc = (xi * xi + syc * syc).sqrt();
    if sc == 0.0 {
        return [0.0; 3];
    }
    let cjj = ((c[0] * xi / sc).powi(2) + (c[1] * syc / sc).powi(2)).sqrt();
    let cc = 0.375 * g / a * cjj;
    let eps = 2.0 / 3.0 * cc * PI * a * a * b * sc / mun;
    let ka_eps = k_a * eps;
    let f = 2.0 * mun / PI * (ka_eps / (1.0 + ka_eps * ka_eps) + (k_s * eps).atan());
    let shape = patch.spin_shape;
    let eps_m = 8.0 / 3.0 * g * b * (a * b).sqrt() / mun * c[2] * sc / shape;
    let e2 = eps_m * eps_m;
    let d = (e2 - 1.0) / (e2 + 1.0);
    let km = eps_m.abs() * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0) - {
        let u = (1.0 - d * d).max(0.0);
        u * u.sqrt() / 3.0
    };
    let fys = 9.0 / 16.0 * a * mun * km * shape * phi / sc;
    let f_lin = g * a * b * cjj * sc;
    let ratio = if f_lin > 0.0 { f / f_lin } else { 1.0 };
    let mz = (patch.stiffness.f23 * eta - patch.stiffness.f33 * phi) * ratio;
    [-f * xi / sc, -f * eta / sc + fys, mz]
}
