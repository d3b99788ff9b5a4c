//! Free thin ring of circular cross-section against the classical ring formulas
//! (R. D. Blevins, *Formulas for Natural Frequency and Mode Shape*, 1979, Table 9-2;
//! in-plane: Hoppe 1871, out-of-plane with torsion: Michell 1890):
//!
//! * in-plane bending   `ω² = (E I / ρ A R⁴) n²(n²−1)² / (n² + 1)`
//! * out-of-plane       `ω² = (E I / ρ A R⁴) n²(n²−1)² / (n² + E I / G J)`,
//!   `E I / G J = 1 + ν` for a circular section (`J = 2 I`).
//!
//! Ring R = 0.4 m, section radius a = 10 mm (R/a = 40): the neglected shear, rotary
//! inertia and curvature terms are of order (n a / 2R)² < 0.3 % for n ≤ 4, the 64-gon
//! section changes √(I/A) by < 0.1 %, so the tolerance is 1 %.

use squeal_core::modal::ModeType;
use std::f64::consts::PI;
use wheelfe::assembly::Boundary;
use wheelfe::element::Material;
use wheelfe::mesh::Mesh;
use wheelfe::modes::{Options, solve};
use wheelfe::outline::Outline;

#[test]
fn free_ring_bending_matches_classical_formulas() {
    let (big_r, a) = (0.4, 0.01);
    let pts: Vec<[f64; 2]> = (0..=64)
        .map(|i| {
            let t = 2.0 * PI * (i % 64) as f64 / 64.0;
            [big_r + a * t.cos(), a * t.sin()]
        })
        .collect();
    let outline = Outline::new(&pts).unwrap();
    let mesh = Mesh::new(&outline, 0.004).unwrap();
    let mat = Material::STEEL;
    let opts = Options {
        harmonics: vec![2, 3, 4],
        f_max: 400.0,
        boundary: Boundary::free(),
        rim_radius: Some(0.0), // the whole section is "rim"
        ..Options::default()
    };
    let sol = solve(&mesh, &mat, &opts).unwrap();
    let i = PI * a.powi(4) / 4.0;
    let area = PI * a * a;
    let base = mat.youngs_modulus * i / (mat.density * area * big_r.powi(4));
    for h in &sol.harmonics {
        let n = h.n as f64;
        let num = n * n * (n * n - 1.0).powi(2);
        let in_plane = (base * num / (n * n + 1.0)).sqrt() / (2.0 * PI);
        let out_plane = (base * num / (n * n + 1.0 + mat.poisson)).sqrt() / (2.0 * PI);
        let first = |kind: ModeType| {
            h.modes
                .iter()
                .find(|m| m.kind == kind)
                .unwrap_or_else(|| {
                    panic!(
                        "n = {}: no {kind:?} mode in {:?}",
                        h.n,
                        h.modes
                            .iter()
                            .map(|m| (m.frequency, m.kind))
                            .collect::<Vec<_>>()
                    )
                })
                .frequency
        };
        let (fr, fa) = (first(ModeType::Radial), first(ModeType::Axial));
        println!(
            "n = {}: in-plane {fr:.2} vs {in_plane:.2} Hz, out-of-plane {fa:.2} vs {out_plane:.2} Hz",
            h.n
        );
        assert!(
            (fr / in_plane - 1.0).abs() < 0.01,
            "n = {}: in-plane {fr} vs {in_plane}",
            h.n
        );
        assert!(
            (fa / out_plane - 1.0).abs() < 0.01,
            "n = {}: out-of-plane {fa} vs {out_plane}",
            h.n
        );
    }
}
