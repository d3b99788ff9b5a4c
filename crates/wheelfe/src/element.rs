//! The 6-node quadratic axisymmetric triangle with a Fourier harmonic `n` round the axis.
//!
//! Coordinates are `(r, z)`; node DOFs `(U_r, U_θ, U_z)` are the amplitudes of the
//! `Cos` family `u_r = U_r cos nθ`, `u_θ = U_θ sin nθ`, `u_z = U_z cos nθ`.
//! The matrices are per unit of the circumferential integral (`∫ r dr dz` only): the 3-D
//! matrices are `c K`, `c M` with `c = π` for `n ≥ 1` and `2π` for `n = 0` (where the
//! `U_θ` block decouples and is read as the torsional, `u_θ ∝ cos 0` family). The same
//! factor multiplies both, so the eigenvalues are unaffected (Zienkiewicz & Taylor,
//! *The Finite Element Method*, vol. 1, ch. 9 "axisymmetric problems with non-symmetric
//! loading").
//!
//! Node order: corners 0, 1, 2 (counter-clockwise), mid-edge 3 (0-1), 4 (1-2), 5 (2-0).

/// Isotropic linear-elastic material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio (-).
    pub poisson: f64,
    /// Density (kg/m³).
    pub density: f64,
}

impl Material {
    /// Structural steel, the paper's and the default.
    pub const STEEL: Material = Material {
        youngs_modulus: 2.1e11,
        poisson: 0.3,
        density: 7850.0,
    };

    /// Check the constants; the error names the offending one.
    pub fn validated(self) -> crate::Result<Self> {
        contact::error::positive("youngs_modulus", self.youngs_modulus)?;
        contact::error::positive("density", self.density)?;
        if !(self.poisson.is_finite() && self.poisson > -1.0 && self.poisson < 0.5) {
            return Err(crate::Error::input(
                "poisson",
                format!("must lie in (-1, 0.5), got {}", self.poisson),
            ));
        }
        Ok(self)
    }
}

/// Degree-5, 7-point rule on the reference triangle (Dunavant 1985): `(L2, L3, weight)`,
/// weights summing to the reference area 1/2.
pub const GAUSS7: [(f64, f64, f64); 7] = {
    const A1: f64 = 0.059_715_871_789_770;
    const B1: f64 = 0.470_142_064_105_115;
    const W1: f64 = 0.5 * 0.132_394_152_788_506;
    const A2: f64 = 0.797_426_985_353_087;
    const B2: f64 = 0.101_286_507_323_456;
    const W2: f64 = 0.5 * 0.125_939_180_544_827;
    [
        (1.0 / 3.0, 1.0 / 3.0, 0.5 * 0.225),
        (B1, B1, W1),
        (A1, B1, W1),
        (B1, A1, W1),
        (B2, B2, W2),
        (A2, B2, W2),
        (B2, A2, W2),
    ]
};

/// Shape functions and their derivatives in `(ξ, η) = (L2, L3)`.
pub fn shape(xi: f64, eta: f64) -> ([f64; 6], [f64; 6], [f64; 6]) {
    let l1 = 1.0 - xi - eta;
    let (l2, l3) = (xi, eta);
    let n = [
        l1 * (2.0 * l1 - 1.0),
        l2 * (2.0 * l2 - 1.0),
        l3 * (2.0 * l3 - 1.0),
        4.0 * l1 * l2,
        4.0 * l2 * l3,
        4.0 * l3 * l1,
    ];
    // d/dξ with dL1/dξ = -1, dL2/dξ = 1; d/dη with dL1/dη = -1, dL3/dη = 1.
    let dxi = [
        -(4.0 * l1 - 1.0),
        4.0 * l2 - 1.0,
        0.0,
        4.0 * (l1 - l2),
        4.0 * l3,
        -4.0 * l3,
    ];
    let deta = [
        -(4.0 * l1 - 1.0),
        0.0,
        4.0 * l3 - 1.0,
        -4.0 * l2,
        4.0 * l2,
        4.0 * (l1 - l3),
    ];
    (n, dxi, deta)
}

/// Shape functions and physical derivatives `(N, ∂N/∂r, ∂N/∂z, r, det J)` at `(ξ, η)`.
pub fn physical(x: &[[f64; 2]; 6], xi: f64, eta: f64) -> ([f64; 6], [f64; 6], [f64; 6], f64, f64) {
    let (n, dxi, deta) = shape(xi, eta);
    let (mut j11, mut j12, mut j21, mut j22, mut r) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for a in 0..6 {
        j11 += dxi[a] * x[a][0];
        j12 += dxi[a] * x[a][1];
        j21 += deta[a] * x[a][0];
        j22 += deta[a] * x[a][1];
        r += n[a] * x[a][0];
    }
    let det = j11 * j22 - j12 * j21;
    let mut dr = [0.0; 6];
    let mut dz = [0.0; 6];
    for a in 0..6 {
        dr[a] = (j22 * dxi[a] - j12 * deta[a]) / det;
        dz[a] = (-j21 * dxi[a] + j11 * deta[a]) / det;
    }
    (n, dr, dz, r, det)
}

/// Element stiffness and consistent mass (18×18, row-major, DOF `3a + {r, θ, z}`) for
/// harmonic `n`, written into the scratch arrays.
pub fn matrices(x: &[[f64; 2]; 6], n: u32, mat: &Material, k: &mut [f64; 324], m: &mut [f64; 324]) {
    k.fill(0.0);
    m.fill(0.0);
    let e = mat.youngs_modulus;
    let nu = mat.poisson;
    let lam = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    let mu = e / (2.0 * (1.0 + nu));
    let nf = n as f64;
    // Strain rows [ε_r, ε_θ, ε_z, γ_rz, γ_rθ, γ_θz] (see module doc for the harmonic split).
    let mut b = [[0.0f64; 18]; 6];
    for &(xi, eta, w) in &GAUSS7 {
        let (nn, dr, dz, r, det) = physical(x, xi, eta);
        let wr = w * det * r;
        for a in 0..6 {
            let (na, ra, za) = (nn[a], dr[a], dz[a]);
            let c = 3 * a;
            let nr = na / r;
            b[0][c] = ra;
            b[1][c] = nr;
            b[1][c + 1] = nf * nr;
            b[2][c + 2] = za;
            b[3][c] = za;
            b[3][c + 2] = ra;
            b[4][c] = -nf * nr;
            b[4][c + 1] = ra - nr;
            b[5][c + 1] = za;
            b[5][c + 2] = -nf * nr;
        }
        // D B without forming D: normals couple through λ, shears are diagonal in μ.
        let mut db = [[0.0f64; 18]; 6];
        for j in 0..18 {
            let tr = b[0][j] + b[1][j] + b[2][j];
            for i in 0..3 {
                db[i][j] = lam * tr + 2.0 * mu * b[i][j];
            }
            for i in 3..6 {
                db[i][j] = mu * b[i][j];
            }
        }
        for i in 0..18 {
            for j in i..18 {
                let mut s = 0.0;
                for q in 0..6 {
                    s += b[q][i] * db[q][j];
                }
                k[i * 18 + j] += wr * s;
            }
        }
        let wm = wr * mat.density;
        for a in 0..6 {
            for c in a..6 {
                let v = wm * nn[a] * nn[c];
                for d in 0..3 {
                    m[(3 * a + d) * 18 + 3 * c + d] += v;
                }
            }
        }
    }
    for i in 0..18 {
        for j in 0..i {
            k[i * 18 + j] = k[j * 18 + i];
            m[i * 18 + j] = m[j * 18 + i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle() -> [[f64; 2]; 6] {
        let c = [[0.30, 0.01], [0.34, 0.02], [0.31, 0.05]];
        let mid = |a: [f64; 2], b: [f64; 2]| [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        [
            c[0],
            c[1],
            c[2],
            mid(c[0], c[1]),
            mid(c[1], c[2]),
            mid(c[2], c[0]),
        ]
    }

    /// Rigid motions carry no strain energy: axial translation (n = 0), rotation about the
    /// axis (n = 0, U_θ = r) and lateral translation (n = 1, U_r = -U_θ = 1).
    #[test]
    fn rigid_body_motions_are_strain_free() {
        let x = triangle();
        let (mut k, mut m) = ([0.0; 324], [0.0; 324]);
        let energy = |k: &[f64; 324], u: &[f64; 18]| {
            let mut s = 0.0;
            for i in 0..18 {
                for j in 0..18 {
                    s += u[i] * k[i * 18 + j] * u[j];
                }
            }
            s
        };
        matrices(&x, 0, &Material::STEEL, &mut k, &mut m);
        let scale = k[0] * 1e-12;
        let mut u = [0.0; 18];
        for a in 0..6 {
            u[3 * a + 2] = 1.0;
        }
        assert!(energy(&k, &u).abs() < scale);
        let mut u = [0.0; 18];
        for a in 0..6 {
            u[3 * a + 1] = x[a][0];
        }
        assert!(energy(&k, &u).abs() < scale);
        matrices(&x, 1, &Material::STEEL, &mut k, &mut m);
        let mut u = [0.0; 18];
        for a in 0..6 {
            u[3 * a] = 1.0;
            u[3 * a + 1] = -1.0;
        }
        assert!(energy(&k, &u).abs() < scale);
        // ... and a radial translation at n = 0 is not rigid (hoop strain).
        matrices(&x, 0, &Material::STEEL, &mut k, &mut m);
        let mut u = [0.0; 18];
        for a in 0..6 {
            u[3 * a] = 1.0;
        }
        assert!(energy(&k, &u) > 1e3 * scale);
    }

    #[test]
    fn bad_material_constants_are_input_errors() {
        let bad = [
            (
                Material {
                    youngs_modulus: 0.0,
                    ..Material::STEEL
                },
                "youngs_modulus",
            ),
            (
                Material {
                    density: -1.0,
                    ..Material::STEEL
                },
                "density",
            ),
            (
                Material {
                    poisson: 0.5,
                    ..Material::STEEL
                },
                "poisson",
            ),
            (
                Material {
                    poisson: f64::NAN,
                    ..Material::STEEL
                },
                "poisson",
            ),
        ];
        for (m, name) in bad {
            match m.validated() {
                Err(crate::Error::Input { name: got, .. }) => assert_eq!(got, name),
                other => panic!("{other:?}"),
            }
        }
    }

    /// The consistent mass integrates ρ r over the element exactly: uᵀ M u for a unit
    /// translation is ρ ∫ r dA = ρ A r̄ (Pappus).
    #[test]
    fn mass_matches_pappus() {
        let x = triangle();
        let (mut k, mut m) = ([0.0; 324], [0.0; 324]);
        matrices(&x, 3, &Material::STEEL, &mut k, &mut m);
        let mut total = 0.0;
        for a in 0..6 {
            for c in 0..6 {
                total += m[(3 * a) * 18 + 3 * c];
            }
        }
        let (p, q, s) = (x[0], x[1], x[2]);
        let area = 0.5 * ((q[0] - p[0]) * (s[1] - p[1]) - (s[0] - p[0]) * (q[1] - p[1]));
        let rbar = (p[0] + q[0] + s[0]) / 3.0;
        let expected = 7850.0 * area * rbar;
        assert!((total - expected).abs() < 1e-12 * expected);
    }
}
