//! The built-in `x60` wheel against the paper's Table 1 (Alfi et al., ANSYS axisymmetric
//! model of the Stockholm X60 EMU wheel), and mesh convergence.
//!
//! Tolerance 5 %, as the issue states: the paper's exact cross-section is not published,
//! so ours is a plausible EMU wheel whose dimensions were chosen within real-wheel ranges
//! (docs/wheelfe.md), and a 5 % band is what a dimension-level match can promise.

use squeal_core::modal::ModeType;
use wheelfe::analysis::{Analysis, wheel_modes};
use wheelfe::element::Material;
use wheelfe::table::Damping;
use wheelfe::wheel::WheelGeometry;

/// Paper's Table 1: (n, radial?, f in Hz).
const TABLE1: [(u32, bool, f64); 6] = [
    (5, true, 4708.0),
    (7, false, 5013.0),
    (6, true, 5468.0),
    (8, false, 6063.0),
    (7, true, 6293.0),
    (9, false, 7114.0),
];

fn solve(h: Option<f64>) -> Analysis {
    wheel_modes(
        &WheelGeometry::x60(),
        &Material::STEEL,
        (5..=9).collect(),
        8000.0,
        h,
        Damping::default(),
    )
    .unwrap()
}

/// Lowest (n, 0) axial or (n, R) radial mode of harmonic n.
fn pick(a: &Analysis, n: u32, radial: bool) -> f64 {
    let h = a.solution.harmonics.iter().find(|h| h.n == n).unwrap();
    h.modes
        .iter()
        .find(|m| {
            if radial {
                m.kind == ModeType::Radial
            } else {
                m.kind == ModeType::Axial && m.nodal_circles == 0
            }
        })
        .unwrap_or_else(|| panic!("no ({n}, {}) mode", if radial { "R" } else { "0" }))
        .frequency
}

#[test]
fn x60_matches_paper_table_1_and_converges() {
    let fine = solve(Some(0.0055));
    let default = solve(None);
    let coarse = solve(Some(0.012));
    println!("| mode | paper (Hz) | squeal (Hz) | diff | h = 12 mm | h = 5.5 mm |");
    for (n, radial, paper) in TABLE1 {
        let f = pick(&default, n, radial);
        let (fc, ff) = (pick(&coarse, n, radial), pick(&fine, n, radial));
        let name = if radial {
            format!("({n},R)")
        } else {
            format!("({n},0)")
        };
        println!(
            "| {name} | {paper:.0} | {f:.0} | {:+.1} % | {fc:.0} | {ff:.0} |",
            100.0 * (f / paper - 1.0)
        );
        assert!(
            (f / paper - 1.0).abs() < 0.05,
            "{name}: {f} vs paper {paper}"
        );
        // Convergence: displacement elements converge from above; the default 8 mm mesh is
        // within 0.1 % of the 5.5 mm one, a 12 mm one within 0.5 %.
        assert!(
            fc >= f - 1e-6 * f && f >= ff - 1e-6 * f,
            "{name}: not monotone {fc} {f} {ff}"
        );
        assert!(
            f / ff - 1.0 < 0.001,
            "{name}: default mesh {f} vs fine {ff}"
        );
        assert!(
            fc / ff - 1.0 < 0.005,
            "{name}: coarse mesh {fc} vs fine {ff}"
        );
    }
}
