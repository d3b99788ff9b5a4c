//! The input of every creep-force model: one elliptic patch.

use super::kalker::CreepStiffness;
use crate::error::{Result, positive};

/// An elliptic contact patch with Kalker's linear stiffnesses precomputed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Patch {
    /// Normal load `N` (N).
    pub normal_force: f64,
    /// Semi-axes (m): `a` rolling direction, `b` lateral.
    pub a: f64,
    pub b: f64,
    /// Combined shear modulus `G` (Pa) and Poisson ratio ν.
    pub shear_modulus: f64,
    pub poisson: f64,
    /// Kalker's `f11, f22, f23, f33`.
    pub stiffness: CreepStiffness,
    /// Polach's spin shape factor `1 + 6.3 (1 - e^(-a/b))`, precomputed for the hot path.
    pub spin_shape: f64,
}

impl Patch {
    pub fn new(
        normal_force: f64,
        a: f64,
        b: f64,
        shear_modulus: f64,
        poisson: f64,
    ) -> Result<Self> {
        positive("normal_force", normal_force)?;
        let stiffness = CreepStiffness::new(a, b, shear_modulus, poisson)?;
        let spin_shape = 1.0 + 6.3 * (1.0 - (-a / b).exp());
        Ok(Self {
            spin_shape,
            normal_force,
            a,
            b,
            shear_modulus,
            poisson,
            stiffness,
        })
    }

    /// Kalker's combined elastic constants of two materials: `2/G = 1/G1 + 1/G2`,
    /// `ν/G = (ν1/G1 + ν2/G2)/2` (Kalker 1990, §1.6; the Dundurs coupling term is neglected).
    pub fn combined_material(g1: f64, nu1: f64, g2: f64, nu2: f64) -> Result<(f64, f64)> {
        positive("shear_modulus", g1)?;
        positive("shear_modulus_rail", g2)?;
        let g = 2.0 / (1.0 / g1 + 1.0 / g2);
        let nu = g * 0.5 * (nu1 / g1 + nu2 / g2);
        Ok((g, nu))
    }
}
