//! Shen, Hedrick & Elkins (1983): Kalker's linear forces scaled so that the resultant
//! saturates at μN: with `β = |F_lin|/(μN)`, `|F|/(μN) = β - β²/3 + β³/27` for β < 3,
//! 1 beyond. The spin moment (not in the original model) is scaled by the same factor.

use super::patch::Patch;

/// `[Fx, Fy, Mz]` (forces on the wheel, Kalker's signs).
#[inline]
pub fn she_force(patch: &Patch, creepage: [f64; 3], mu: f64) -> [f64; 3] {
    let lin = patch
        .stiffness
        .linear(creepage[0], creepage[1], creepage[2]);
    let fr = (lin[0] * lin[0] + lin[1] * lin[1]).sqrt();
    let mun = mu * patch.normal_force;
    if mun <= 0.0 {
        return [0.0; 3];
    }
    let beta = fr / mun;
    let eps = if beta < 3.0 {
        1.0 - beta / 3.0 + beta * beta / 27.0
    } else {
        1.0 / beta
    };
    [lin[0] * eps, lin[1] * eps, lin[2] * eps]
}
