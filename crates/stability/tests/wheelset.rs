//! Both wheels of one axle in one modal model (`WheelModes::from_table_wheelset`), from the
//! x60 wheelset's FE table (`wheelfe`): the inner wheel's patches couple with the outer
//! wheel's through the wheelset's n = 0, 1 modes, and through nothing else.

use num_complex::Complex64 as C64;
use stability::tread::{ContactPoint, Damping, Side, WheelsetContacts};
use stability::wheel::{DOF, WheelModes};
use wheelfe::analysis::{WheelBoundary, wheel_modes_on};
use wheelfe::element::Material;
use wheelfe::table::Damping as FeDamping;
use wheelfe::wheel::WheelGeometry;
use wheelfe::wheelset::Wheelset;

fn table() -> squeal_core::modal::ModalTable {
    wheel_modes_on(
        &WheelGeometry::x60(),
        &WheelBoundary::Wheelset(Wheelset::x60()),
        &Material::STEEL,
        (0..=4).collect(),
        3000.0,
        None,
        FeDamping::default(),
        squeal_core::Interrupt::default(),
    )
    .unwrap()
    .table
}

fn mobility(w: &WheelModes, f: f64) -> Vec<C64> {
    let m = w.n_contacts() * DOF;
    let mut y = vec![C64::new(0.0, 0.0); m * m];
    w.mobility_into(f, &mut y);
    y
}

/// The driving-point blocks are each wheel's own table model (bit for bit up to summation
/// order); the transfer block between the wheels is reciprocal, is the sum over the n ≤ 1
/// modes only (zero if every mode is declared a mode of one wheel), and is of the order of
/// the driving-point mobility below the first elastic wheel modes, where the wheelset moves
/// nearly as a whole.
#[test]
fn the_two_wheels_couple_through_the_wheelset_modes_only() {
    let t = table();
    let a = [ContactPoint { y: 0.0, angle: 0.0 }];
    let b = [ContactPoint {
        y: -0.01,
        angle: 0.05,
    }];
    let contacts = WheelsetContacts {
        this: (&a, Side::Left),
        other: (&b, Side::Right),
    };
    let rule = Damping::Paper { low: 1e-3 };
    let both = WheelModes::from_table_wheelset(&t, &contacts, &rule).unwrap();
    let left = WheelModes::from_table(&t, &a, Side::Left, &rule).unwrap();
    let right = WheelModes::from_table(&t, &b, Side::Right, &rule).unwrap();
    assert_eq!(both.n_contacts(), 2);
    let alone = t.other_wheel.iter().filter(|&&v| v == 0.0).count();
    assert_eq!(both.n_modes(), t.modes.len() + alone);
    let m = 2 * DOF;
    let mut ratio_max: f64 = 0.0;
    for f in [60.0, 120.0, 700.0, 1500.0, 2500.0] {
        let y = mobility(&both, f);
        let (yl, yr) = (mobility(&left, f), mobility(&right, f));
        let scale = yl.iter().chain(&yr).fold(0.0f64, |s, v| s.max(v.norm()));
        for i in 0..DOF {
            for j in 0..DOF {
                // Driving points: the same modal sums (1e-12: summation order only).
                assert!((y[i * m + j] - yl[i * DOF + j]).norm() <= 1e-12 * scale);
                let (ii, jj) = (DOF + i, DOF + j);
                assert!((y[ii * m + jj] - yr[i * DOF + j]).norm() <= 1e-12 * scale);
                // Reciprocity.
                assert!((y[i * m + jj] - y[jj * m + i]).norm() <= 1e-12 * scale);
            }
        }
        // The transfer block from the n ≤ 1 modes alone.
        for i in 0..DOF {
            for j in 0..DOF {
                let mut sum = C64::new(0.0, 0.0);
                let w = std::f64::consts::TAU * f;
                for r in 0..both.n_modes() {
                    let info = both.info(r).unwrap();
                    if info.nodal_diameters > 1 {
                        continue;
                    }
                    let wr = std::f64::consts::TAU * both.frequency()[r];
                    let h = C64::new(0.0, w)
                        / C64::new(wr * wr - w * w, 2.0 * both.damping()[r] * wr * w);
                    sum += h * both.shape(r, 0)[i] * both.shape(r, 1)[j];
                }
                assert!((y[i * m + DOF + j] - sum).norm() <= 1e-10 * scale);
            }
        }
        // Lateral (u_y) transfer against the driving point.
        let ratio = y[m + DOF + 1].norm() / y[m + 1].norm();
        println!("f = {f:6.0} Hz: |Y_12,yy| / |Y_11,yy| = {ratio:.3}");
        if f < 100.0 {
            ratio_max = ratio_max.max(ratio);
        }
    }
    // Below the wheels' first elastic axial modes (314 Hz symmetric) the transfer is of the
    // order of the driving point (measured 2.06 at 60 Hz, 1.89 at 120 Hz: the rigid wheelset's
    // mass line and the elastic modes' stiffness line add at the other wheel, subtract at
    // this one); without the wheelset (below) it is exactly zero.
    assert!(ratio_max > 1.0, "{ratio_max}");
    // A table whose modes all belong to one wheel: no coupling at all.
    let mut single = t.clone();
    single.other_wheel.iter_mut().for_each(|v| *v = 0.0);
    let apart = WheelModes::from_table_wheelset(&single, &contacts, &rule).unwrap();
    let y = mobility(&apart, 700.0);
    for i in 0..DOF {
        for j in 0..DOF {
            assert_eq!(y[i * m + DOF + j], C64::new(0.0, 0.0));
        }
    }
    // A table without wheelset information is refused.
    single.other_wheel.clear();
    assert!(WheelModes::from_table_wheelset(&single, &contacts, &rule).is_err());
}
