//! Mass normalisation and orthogonality of the modes.
//!
//! The rigid-body modes of a free body give an exact check of the 3-D normalisation with
//! the circumferential integral (π for n ≥ 1, 2π for n = 0) and of the frame mapping:
//! summed over any M-orthonormal basis of the rigid modes, `Σ ψ(p)²` is basis-invariant
//! and equals `1/m` for a translation, `d²/I` for a rotation about an axis at distance d.

use squeal_core::modal::ModeFamily;
use std::f64::consts::PI;
use wheelfe::analysis::axisymmetric_modes;
use wheelfe::assembly::{Boundary, Harmonic, sym_matvec};
use wheelfe::eigen::{Method, solve};
use wheelfe::element::{GAUSS7, Material, physical};
use wheelfe::mesh::Mesh;
use wheelfe::modes::Options;
use wheelfe::outline::Outline;
use wheelfe::table::Damping;

fn section() -> Outline {
    // A disc with an off-centre rim, so that z_G ≠ 0 and all terms are exercised.
    Outline::new(&[
        [0.10, -0.02],
        [0.30, -0.01],
        [0.30, -0.03],
        [0.36, -0.03],
        [0.36, 0.04],
        [0.30, 0.04],
        [0.30, 0.01],
        [0.10, 0.02],
        [0.10, -0.02],
    ])
    .unwrap()
}

#[test]
fn rigid_modes_carry_the_3d_mass_normalisation() {
    let outline = section();
    let opts = Options {
        harmonics: vec![0, 1],
        f_max: 3000.0,
        boundary: Boundary::free(),
        method: Method::Lanczos,
        rim_radius: None,
        ..Options::default()
    };
    let y_p = 0.02;
    let a = axisymmetric_modes(
        &outline,
        &Material::STEEL,
        &opts,
        Some(0.01),
        Some(&[y_p]),
        Damping::default(),
    )
    .unwrap();
    let mesh = &a.solution.mesh;
    let rho = Material::STEEL.density;
    // ∫ r dA, ∫ r z dA, ∫ r z² dA, ∫ r³ dA over the mesh (exact for straight T6).
    let mut s = [0.0f64; 4];
    for e in 0..mesh.elements.len() {
        let x = mesh.element_coords(e);
        for &(xi, eta, w) in &GAUSS7 {
            let (n, _, _, r, det) = physical(&x, xi, eta);
            let z: f64 = (0..6).map(|k| n[k] * x[k][1]).sum();
            let wr = w * det * r;
            s[0] += wr;
            s[1] += wr * z;
            s[2] += wr * z * z;
            s[3] += wr * r * r;
        }
    }
    let m = 2.0 * PI * rho * s[0];
    let zg = s[1] / s[0];
    let j_axis = 2.0 * PI * rho * s[3];
    let i_diam = rho * (PI * s[3] + 2.0 * PI * (s[2] - 2.0 * zg * s[1] + zg * zg * s[0]));
    let r_p = a.table.points[0].r;
    let (z_p, t) = (y_p, &a.table);
    let sum = |n: u32, fam: ModeFamily, c: usize| -> f64 {
        t.modes
            .iter()
            .zip(&t.shapes)
            .filter(|(md, _)| md.nodal_diameters == n && md.family == fam && md.frequency < 1.0)
            .map(|(_, sh)| sh[0][c].powi(2))
            .sum()
    };
    let check = |got: f64, want: f64, what: &str| {
        println!("{what}: {got:.6e} vs {want:.6e}");
        assert!((got / want - 1.0).abs() < 1e-6, "{what}: {got} vs {want}");
    };
    // n = 0: axial translation and rotation about the axle.
    check(sum(0, ModeFamily::Axisymmetric, 1), 1.0 / m, "n=0 u_y");
    check(
        sum(0, ModeFamily::Axisymmetric, 0),
        r_p * r_p / j_axis,
        "n=0 u_x",
    );
    // n = 1, Cos: vertical translation and rotation about the horizontal (x) diameter.
    check(
        sum(1, ModeFamily::Cos, 2),
        1.0 / m + (z_p - zg).powi(2) / i_diam,
        "n=1 cos u_z",
    );
    check(
        sum(1, ModeFamily::Cos, 1),
        r_p * r_p / i_diam,
        "n=1 cos u_y",
    );
    // n = 1, Sin: longitudinal translation and rotation about the vertical diameter.
    check(
        sum(1, ModeFamily::Sin, 0),
        1.0 / m + (z_p - zg).powi(2) / i_diam,
        "n=1 sin u_x",
    );
    let rigid = t.modes.iter().filter(|md| md.frequency < 1.0).count();
    assert_eq!(rigid, 6, "a free body has 6 rigid modes");
}

#[test]
fn lanczos_modes_are_mass_orthonormal() {
    let mesh = Mesh::new(&section(), 0.008).unwrap();
    let h = Harmonic::assemble(&mesh, &Material::STEEL, &Boundary::fixed_radius(0.1), 3).unwrap();
    let lmax = (2.0 * PI * 12000.0f64).powi(2);
    let e = solve(&h, lmax, Method::Lanczos).unwrap();
    assert!(e.lambda.len() >= 4);
    let n = h.dofs.ndof;
    let (mut mx, mut kx) = (vec![0.0; n], vec![0.0; n]);
    for (i, xi) in e.vectors.iter().enumerate() {
        sym_matvec(&h.m, xi, &mut mx);
        sym_matvec(&h.k, xi, &mut kx);
        for (j, xj) in e.vectors.iter().enumerate() {
            let m: f64 = xj.iter().zip(&mx).map(|(a, b)| a * b).sum();
            let k: f64 = xj.iter().zip(&kx).map(|(a, b)| a * b).sum();
            let (mw, kw) = if i == j {
                (1.0, e.lambda[i])
            } else {
                (0.0, 0.0)
            };
            assert!((m - mw).abs() < 1e-9, "M[{i}{j}] = {m}");
            assert!((k - kw).abs() < 1e-8 * lmax, "K[{i}{j}] = {k}");
        }
    }
}
