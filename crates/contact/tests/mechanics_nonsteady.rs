//! The fast non-steady contact (linearised non-steady FASTSIM, `contact::mechanics::nonsteady`)
//! against CONTACT's transient rolling on the paper's Case 1 patch
//! (`../shared/reference/contact-transient/`, or `$SQUEAL_REFERENCE/contact-transient`).

use contact::mechanics::{LocalLaw, Memory, NonsteadyContact, NonsteadyOptions, Patch};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;
use std::path::PathBuf;

fn reference_dir() -> PathBuf {
    std::env::var_os("SQUEAL_REFERENCE")
        .map_or_else(
            || PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/reference")),
            PathBuf::from,
        )
        .join("contact-transient")
}

/// `(law, input, output, f, H)` rows of `transient_c1.csv`.
fn reference() -> Vec<(String, String, String, f64, C64)> {
    let text = std::fs::read_to_string(reference_dir().join("transient_c1.csv"))
        .expect("contact-transient/transient_c1.csv (set SQUEAL_REFERENCE)");
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (cl, ci, co, cf, cr, cim, crun) = (
        col("law"),
        col("input"),
        col("output"),
        col("frequency_hz"),
        col("re_h"),
        col("im_h"),
        col("run"),
    );
    lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|r| !r[crun].contains("dq0p5") && !r[crun].contains("_d1e-4") || r[cl] != "coulomb")
        .map(|r| {
            (
                r[cl].to_string(),
                r[ci].to_string(),
                r[co].to_string(),
                r[cf].parse().unwrap(),
                C64::new(r[cr].parse().unwrap(), r[cim].parse().unwrap()),
            )
        })
        .collect()
}

const MU0: f64 = 0.35;
const V: f64 = 16.667;
const CREEP: [f64; 3] = [0.0045, 0.0087, -3.55e-2];

fn case1() -> Patch {
    Patch::new(69_700.0, 6.196e-3, 4.875e-3, 81e9, 0.28).unwrap()
}

fn model(law: LocalLaw, memory: Option<Memory>, o: NonsteadyOptions) -> NonsteadyContact {
    NonsteadyContact::new(&case1(), CREEP, law, memory, V, o).unwrap()
}

fn idx(s: &str) -> usize {
    match s {
        "xi" | "fx" => 0,
        "eta" | "fy" => 1,
        _ => 2,
    }
}

#[test]
fn print_comparison() {
    let rows = reference();
    for (lawname, law, mem) in [
        ("coulomb", LocalLaw::Coulomb { mu: MU0 }, None),
        (
            "falling_mem10um",
            LocalLaw::SlipVelocity {
                mu0: MU0,
                a_ratio: 0.1225 / 0.35,
                b_decay: std::f64::consts::LN_2 / 0.11667,
            },
            Some(Memory::REFERENCE),
        ),
    ] {
        let m = model(law, mem, NonsteadyOptions::default());
        println!("{lawname}: dx {:?} adhesion {} F/muN {:?} valid {}", m.cell(), m.adhesion_fraction(), m.force().map(|f| f / (MU0 * 69700.0)), m.valid_up_to());
        for (l, i, o, f, h) in rows.iter().filter(|r| r.0 == lawname) {
            let r: f64 = std::env::var("RSCALE").map(|v| v.parse().unwrap()).unwrap_or(1.0);
            let ours = m.transfer(C64::new(0.0, TAU * f * r))[idx(o)][idx(i)] / MU0;
            let h0 = rows.iter().find(|r| r.0 == *l && r.1 == *i && r.2 == *o && r.3 == 0.0).unwrap().4;
            println!("{l} {i}->{o} f={f:6} ref {:9.3} {:9.3}  ours {:9.3} {:9.3}  err/|H0| {:.3}", h.re, h.im, ours.re, ours.im, (ours - h).norm() / h0.norm());
        }
    }
}

/// Shift stiffness of an elliptic patch in full adhesion from Cerruti's influence
/// coefficients (uniform displacement difference, dense CG on the cells inside).
fn shift_stiffness_numeric(a: f64, b: f64, g: f64, nu: f64, n: usize, dir: usize) -> f64 {
    use contact::mechanics::exact::influence::coefficients;
    let (dx, dy) = (2.0 * a / n as f64, 2.0 * b / n as f64);
    let mut pts = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let x = -a + (i as f64 + 0.5) * dx;
            let y = -b + (j as f64 + 0.5) * dy;
            if (x / a).powi(2) + (y / b).powi(2) < 1.0 {
                pts.push((x, y));
            }
        }
    }
    let m = pts.len();
    let mut am = vec![0.0; m * m];
    for (r, &(xr, yr)) in pts.iter().enumerate() {
        for (c, &(xc, yc)) in pts.iter().enumerate() {
            am[r * m + c] = coefficients(xr - xc, yr - yc, dx, dy, g, nu)[1 + 2 * dir];
        }
    }
    // CG for A p = 1
    let mut p = vec![0.0; m];
    let mut r = vec![1.0; m];
    let mut d = r.clone();
    let mut rr: f64 = r.iter().map(|v| v * v).sum();
    for _ in 0..2000 {
        let ad: Vec<f64> = (0..m).map(|i| (0..m).map(|j| am[i * m + j] * d[j]).sum()).collect();
        let alpha = rr / d.iter().zip(&ad).map(|(x, y)| x * y).sum::<f64>();
        for i in 0..m {
            p[i] += alpha * d[i];
            r[i] -= alpha * ad[i];
        }
        let rn: f64 = r.iter().map(|v| v * v).sum();
        if rn.sqrt() < 1e-12 * (m as f64).sqrt() {
            break;
        }
        for i in 0..m {
            d[i] = r[i] + rn / rr * d[i];
        }
        rr = rn;
    }
    p.iter().sum::<f64>() * dx * dy
}

#[test]
fn print_shift() {
    use contact::mechanics::elliptic::complete_ke;
    for (a, b, nu) in [(1.0, 1.0, 0.28), (6.196e-3, 4.875e-3, 0.28), (1.0, 0.5, 0.28), (0.5, 1.0, 0.28), (1.0, 0.3, 0.0)] {
        let g = 81e9;
        for dir in 0..2 {
            let kn: Vec<f64> = [40, 80].iter().map(|&n| shift_stiffness_numeric(a, b, g, nu, n, dir)).collect();
            // candidate closed form, two equal bodies: δ = 2 · Q/(2πG a1) [K − ν D] (along the major axis)
            let (a1, b1) = (a.max(b), a.min(b));
            let m = 1.0 - (b1 / a1).powi(2);
            let (k, e) = complete_ke(m);
            let dd = if m > 0.0 { (k - e) / m } else { std::f64::consts::PI / 4.0 };
            let bb = if m > 0.0 { (e - (1.0 - m) * k) / m } else { std::f64::consts::PI / 4.0 };
            let along_major = (dir == 0) == (a >= b);
            let bracket = if along_major { k - nu * dd } else { k - nu * bb };
            let kc = std::f64::consts::PI * g * a1 / bracket;
            println!("a {a} b {b} dir {dir}: numeric {:.4e} {:.4e} closed {:.4e} ratio {:.4}", kn[0], kn[1], kc, kn[1] / kc);
        }
    }
}

#[test]
fn print_ratios() {
    use contact::mechanics::Fastsim;
    for (a, b) in [(6.196e-3, 4.875e-3), (5.18e-3, 3.62e-3), (6.23e-3, 4.78e-3), (3e-3, 6e-3), (8e-3, 2e-3)] {
        let p = Patch::new(69_700.0, a, b, 81e9, 0.28).unwrap();
        let l = Fastsim::flexibilities(&p);
        let kx = shift_stiffness_numeric(a, b, 81e9, 0.28, 60, 0);
        let ky = shift_stiffness_numeric(a, b, 81e9, 0.28, 60, 1);
        let area = std::f64::consts::PI * a * b;
        println!("a {a} b {b}: rx {:.4} ry {:.4}", area / kx / l[0], area / ky / l[1]);
    }
}

#[test]
fn print_convergence() {
    let law = LocalLaw::SlipVelocity { mu0: MU0, a_ratio: 0.1225 / 0.35, b_decay: std::f64::consts::LN_2 / 0.11667 };
    for (lname, law, mem) in [("coulomb", LocalLaw::Coulomb { mu: MU0 }, None), ("falling", law, Some(Memory::REFERENCE))] {
        let fine = model(law, mem, NonsteadyOptions { ny: 48, cells_per_wavelength: 24.0, nx_max: 2000, ..Default::default() });
        for (ny, cpw) in [(8, 4.0), (8, 6.0), (8, 8.0), (12, 6.0), (16, 8.0), (24, 12.0)] {
            let m = model(law, mem, NonsteadyOptions { ny, cells_per_wavelength: cpw, ..Default::default() });
            let mut worst: f64 = 0.0;
            for f in [0.0, 1000.0, 2000.0, 3000.0, 5000.0, 8300.0, 10000.0, 12000.0] {
                let s = C64::new(0.0, TAU * f);
                let (a, b) = (m.transfer(s), fine.transfer(s));
                let h0 = fine.steady_jacobian();
                for i in 0..2 { for j in 0..2 {
                    worst = worst.max((a[i][j] - b[i][j]).norm() / h0[i][j].abs());
                }}
            }
            let t0 = std::time::Instant::now();
            for k in 0..200 { std::hint::black_box(m.transfer(C64::new(0.0, 100.0 * k as f64))); }
            println!("{lname} ny {ny} cpw {cpw}: cells {:?} worst {worst:.4} per eval {:.1} us", m.cell(), t0.elapsed().as_secs_f64() / 200.0 * 1e6);
        }
    }
}

#[test]
fn print_falling_grid() {
    let law = LocalLaw::SlipVelocity { mu0: MU0, a_ratio: 0.1225 / 0.35, b_decay: std::f64::consts::LN_2 / 0.11667 };
    for cpw in [2.0, 4.0, 8.0, 16.0, 24.0] {
        let m = model(law, Some(Memory::REFERENCE), NonsteadyOptions { ny: 8, cells_per_wavelength: cpw, nx_max: 2000, ..Default::default() });
        let j = m.steady_jacobian();
        let h = m.transfer(C64::new(0.0, TAU * 5000.0));
        println!("cpw {cpw} dx {:.3e} F/N {:?} adh {:.3} J {:?} H5k xx {:.3} yy {:.3}", m.cell().0, m.force().map(|f| f / 69700.0), m.adhesion_fraction(), j.map(|r| r.map(|v| (v / MU0 * 10.0).round() / 10.0)), h[0][0] / MU0, h[1][1] / MU0);
    }
}
