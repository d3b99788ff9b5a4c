//! Spinning bodies against closed forms no one here wrote.
//!
//! * Thin ring, in-plane flexural pair (G. H. Bryan, "On the beats in the vibrations of a
//!   revolving cylinder or bell", Proc. Camb. Phil. Soc. 7, 1890): in the rotating frame the
//!   n-th pair splits by `4nΩ/(n² + 1)` rad/s (Coriolis only, first order in Ω); the
//!   out-of-plane pair does not split to first order (its motion is axial, and
//!   `e_z × u̇` only couples the in-plane components).
//! * Thin full disc, free edge, spinning fast enough that bending is negligible (H. Lamb &
//!   R. V. Southwell, "The vibrations of a spinning disk", Proc. R. Soc. A 99, 1921): with the
//!   plane-stress spin stresses, the transverse modes with n diameters and s circles have, in
//!   the rotating frame, `ω² = Ω² [(3+ν)(n+2s)(n+2s+2) − (1+3ν) n²] / 8`
//!   (the membrane operator is triangular on the polynomials r^(n+2k), so its eigenvalues are
//!   the diagonal entries; n = 1, s = 0 gives ω = Ω, the rigid tilt).

use squeal_core::modal::ModeType;
use std::f64::consts::{PI, TAU};
use wheelfe::assembly::Boundary;
use wheelfe::campbell::{Wave, campbell};
use wheelfe::eigen::{self, Method};
use wheelfe::element::Material;
use wheelfe::mesh::Mesh;
use wheelfe::modes::{Options, solve};
use wheelfe::outline::Outline;
use wheelfe::rotating::{centrifugal_matrix, prestress, project};

fn ring() -> Outline {
    let (big_r, a) = (0.4, 0.01);
    let pts: Vec<[f64; 2]> = (0..=64)
        .map(|i| {
            let t = 2.0 * PI * (i % 64) as f64 / 64.0;
            [big_r + a * t.cos(), a * t.sin()]
        })
        .collect();
    Outline::new(&pts).unwrap()
}

/// Ring R = 0.4 m, circular section a = 10 mm, Ω = 1 rad/s, centrifugal off. The closed
/// form assumes an inextensional ring (error O((a/R)²) ≈ 0.1 %). Measured (printed): in-plane
/// −0.048 % (n = 2), −0.149 % (n = 3); out-of-plane split 1.4e-3 and 3.1e-3 of Bryan's.
/// Tolerances ≤ 3× those: 1.4e-3 / 4.4e-3 in-plane, 9e-3 out-of-plane.
#[test]
fn spinning_ring_in_plane_pairs_split_as_bryan() {
    let mesh = Mesh::new(&ring(), 0.004).unwrap();
    let opts = Options {
        harmonics: vec![2, 3],
        f_max: 400.0,
        boundary: Boundary::free(),
        rim_radius: Some(0.0),
        ..Options::default()
    };
    let sol = solve(&mesh, &Material::STEEL, &opts).unwrap();
    let rot = project(&sol, &Boundary::free()).unwrap();
    let omega = 1.0;
    let pts = campbell(&sol, &rot, &[omega], false).unwrap();
    for h in &sol.harmonics {
        let n = h.n as f64;
        let bryan = 4.0 * n * omega / (n * n + 1.0);
        let tol = if h.n == 2 { 1.4e-3 } else { 4.4e-3 };
        let split = |kind: ModeType| {
            let rows: Vec<_> = pts
                .iter()
                .filter(|p| p.n == h.n && p.kind == kind && p.nodal_circles == 0)
                .collect();
            // The lowest pair of this type: its body-forward and body-backward waves.
            let f: Vec<f64> = rows.iter().map(|p| p.frequency_rotating).collect();
            assert!(f.len() >= 2, "n = {}: {kind:?} rows {f:?}", h.n);
            assert!(rows[0].wave != rows[1].wave || rows[0].wave == Wave::Forward);
            TAU * (f[1] - f[0]).abs()
        };
        let (s_in, s_out) = (split(ModeType::Radial), split(ModeType::Axial));
        println!(
            "n = {}: in-plane split {s_in:.5} rad/s vs Bryan {bryan:.5} ({:+.3} %), out-of-plane {s_out:.2e}",
            h.n,
            100.0 * (s_in / bryan - 1.0)
        );
        assert!((s_in / bryan - 1.0).abs() < tol, "n = {}", h.n);
        assert!(s_out < 9e-3 * bryan, "n = {}: {s_out}", h.n);
    }
}

/// Ground-frame picture of the same ring: at Ω the body waves λ appear at |λ + nΩ|,
/// forward when turning with the wheel.
#[test]
fn ground_frame_frequencies_follow_the_wave_convention() {
    let mesh = Mesh::new(&ring(), 0.004).unwrap();
    let opts = Options {
        harmonics: vec![2],
        f_max: 100.0,
        boundary: Boundary::free(),
        rim_radius: Some(0.0),
        ..Options::default()
    };
    let sol = solve(&mesh, &Material::STEEL, &opts).unwrap();
    let rot = project(&sol, &Boundary::free()).unwrap();
    let omega = 10.0;
    for p in campbell(&sol, &rot, &[omega], true).unwrap() {
        let shift = 2.0 * omega / TAU;
        let expected = match p.wave {
            Wave::Forward => p.frequency_rotating + shift,
            _ => (p.frequency_rotating - shift).abs(),
        };
        assert!((p.frequency_stationary - expected).abs() < 1e-9 * expected);
    }
}

/// Disc a = 0.2 m, t = 4 mm (a/t = 50), free, Ω = 10⁵ rad/s (bending below 0.2 % of ω², the
/// membrane limit): the stationary bending
/// frequencies are subtracted in the Southwell sense (ω² − ω₀²), what is left is the
/// centrifugal membrane term; the remaining bending–membrane interaction, plate-vs-solid
/// (O((t/a)²) = 4e-4) and spin softening of the small in-plane part of bending modes are of
/// the order of the bending share (≤ 6e-4): measured ≤ 0.17 %, tolerance 0.5 %.
#[test]
fn thin_spinning_disc_matches_lamb_southwell_membrane_limit() {
    let (a, t) = (0.2, 0.004);
    let outline = Outline::new(&[[0.0, 0.0], [a, 0.0], [a, t], [0.0, t], [0.0, 0.0]]).unwrap();
    let mesh = Mesh::new(&outline, 0.004).unwrap();
    let mat = Material::STEEL;
    let nu = mat.poisson;
    let free = Boundary::free();
    let pre = prestress(&mesh, &mat, &free).unwrap();
    let omega: f64 = 1e5;
    for n in [1u32, 2, 3] {
        let base = wheelfe::assembly::Harmonic::assemble(&mesh, &mat, &free, n).unwrap();
        let mut spun = wheelfe::assembly::Harmonic::assemble(&mesh, &mat, &free, n).unwrap();
        let kc = centrifugal_matrix(&mesh, &mat, &free, n, &pre).unwrap();
        assert_eq!(kc.k.symbolic().row_idx(), spun.k.symbolic().row_idx());
        let vals: Vec<f64> = spun
            .k
            .val()
            .iter()
            .zip(kc.k.val())
            .map(|(k, c)| k + omega * omega * c)
            .collect();
        spun.k = faer::sparse::SparseColMat::new(spun.k.symbolic().to_owned().unwrap(), vals);
        let lmax = 16.0 * omega * omega;
        let transverse = |h: &wheelfe::assembly::Harmonic, lmax: f64, method: Method| -> Vec<f64> {
            let p = eigen::solve(h, lmax, method).unwrap();
            p.lambda
                .iter()
                .zip(&p.vectors)
                .filter(|(_, v)| {
                    // Axial fraction of the (lumped) kinetic energy.
                    let (mut z, mut all) = (0.0, 0.0);
                    for (g, x) in v.iter().enumerate() {
                        all += x * x;
                        let node_dof = h.dofs.reduced.iter().position(|&r| r == g).unwrap();
                        if node_dof % 3 == 2 {
                            z += x * x;
                        }
                    }
                    z > 0.9 * all
                })
                .map(|(l, _)| *l)
                .collect()
        };
        // Stationary bending modes only (ω < 10⁴ rad/s, below the in-plane ones); the spun
        // matrix is indefinite (spin softening of the in-plane modes), so dense.
        let w0 = transverse(&base, 1e8, Method::Auto);
        let ws = transverse(&spun, lmax, Method::Dense);
        for s in 0..2u32 {
            let k = (n + 2 * s) as f64;
            let nf = n as f64;
            let exact = ((3.0 + nu) * k * (k + 2.0) - (1.0 + 3.0 * nu) * nf * nf) / 8.0;
            let fe = (ws[s as usize] - w0[s as usize]) / (omega * omega);
            println!(
                "n = {n}, s = {s}: FE {fe:.4} vs Lamb-Southwell {exact:.4} ({:+.3} %), bending share {:.1e}",
                100.0 * (fe / exact - 1.0),
                w0[s as usize] / ws[s as usize]
            );
            assert!((fe / exact - 1.0).abs() < 0.005, "n = {n}, s = {s}");
        }
    }
}

/// The contact-frame (Eulerian) blocks: undamped roots `iμ` are the signed ground-frame
/// frequencies of the Campbell diagram (`+` forward, `−` backward), for n = 0, 2, 3 of the
/// ring with centrifugal terms on; a check of the change of variables, to round-off.
#[test]
fn eulerian_roots_are_the_ground_frame_waves() {
    use wheelfe::eulerian::{eulerian, roots};
    let mesh = Mesh::new(&ring(), 0.004).unwrap();
    let opts = Options {
        harmonics: vec![0, 2, 3],
        f_max: 300.0,
        boundary: Boundary::free(),
        rim_radius: Some(0.0),
        ..Options::default()
    };
    let sol = solve(&mesh, &Material::STEEL, &opts).unwrap();
    let rot = project(&sol, &Boundary::free()).unwrap();
    let omega = 30.0;
    let pts = campbell(&sol, &rot, &[omega], true).unwrap();
    for (h, r) in sol.harmonics.iter().zip(&rot) {
        let f: Vec<f64> = h.modes.iter().map(|m| m.frequency).collect();
        let z = vec![0.0; f.len()];
        let block = eulerian(r, &f, &z, omega, true).unwrap();
        let mut mu: Vec<f64> = roots(&block).unwrap().iter().map(|s| s.im / TAU).collect();
        let mut expected: Vec<f64> = pts
            .iter()
            .filter(|p| p.n == h.n)
            .flat_map(|p| match p.wave {
                Wave::Forward => vec![p.frequency_stationary],
                Wave::Backward => vec![-p.frequency_stationary],
                Wave::Standing => vec![p.frequency_stationary, -p.frequency_stationary],
            })
            .collect();
        mu.sort_by(f64::total_cmp);
        expected.sort_by(f64::total_cmp);
        assert_eq!(mu.len(), expected.len(), "n = {}", h.n);
        for (a, b) in mu.iter().zip(&expected) {
            // Rigid modes of the free ring (n = 0) sit at 0 Hz: absolute floor 1e-6 Hz.
            assert!(
                (a - b).abs() < 1e-9 * b.abs() + 1e-6,
                "n = {}: {a} vs {b}",
                h.n
            );
        }
    }
}
