//! Non-steady exact rolling (`exact::transient`, `exact::transfer`) against CONTACT's
//! transient runs on the Case 1 patch (`../shared/reference/contact-transient`, or
//! `$SQUEAL_REFERENCE/../contact-transient`), the steady solver and closed forms.

use contact::mechanics::exact::*;
use contact::mechanics::*;
use std::path::PathBuf;

fn refdir() -> PathBuf {
    std::env::var_os("SQUEAL_REFERENCE")
        .map(|p| PathBuf::from(p).join("../contact-transient"))
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../../shared/reference/contact-transient"
            ))
        })
}

/// One row of transient_c1.csv.
#[derive(Debug, Clone)]
struct Row {
    law: String,
    input: usize,
    output: usize,
    f: f64,
    dq_mm: f64,
    h: Complex64,
    delta: f64,
    hold_dev: f64,
    run: String,
}

fn read_csv() -> Vec<Row> {
    let path = refdir().join("transient_c1.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let idx = |s: &str| match s {
        "xi" | "fx" => 0,
        "eta" | "fy" => 1,
        _ => panic!("{s}"),
    };
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            let f = |n: &str| v[col(n)].parse::<f64>().unwrap();
            Row {
                law: v[col("law")].into(),
                input: idx(v[col("input")]),
                output: idx(v[col("output")]),
                f: f("frequency_hz"),
                dq_mm: f("dq_mm"),
                h: Complex64::new(f("re_h"), f("im_h")),
                delta: f("delta"),
                hold_dev: f("hold_dev"),
                run: v[col("run")].into(),
            }
        })
        .collect()
}

// The Case 1 patch of the reference: FN = 69.7 kN, G = 81 GPa, ν = 0.28, CONTACT's Hertz
// semi-axes a = 6.196 mm, b = 4.875 mm (from A1 = 1/(2·430 mm), B1 = 1/(2·300 mm)),
// 66 × 52 on 1.05 (a, b), V = 16.667 m/s, ξ0 = 0.0045, η0 = 0.0087, φ = −3.55e-5 1/mm.
const N: f64 = 69_700.0;
const G: f64 = 81e9;
const NU: f64 = 0.28;
const MU: f64 = 0.35;
const SPEED: f64 = 16.667;
const CREEP: [f64; 3] = [0.0045, 0.0087, -0.0355];

fn case1() -> Patch {
    let es = contact_modulus_shear(G, NU).unwrap();
    let hz = hertz(N, 1.0 / (2.0 * 0.43), 1.0 / (2.0 * 0.3), es).unwrap();
    Patch::new(N, hz.a, hz.b, G, NU).unwrap()
}

fn solver() -> ExactSolver {
    ExactSolver::new(66, 52, 1.05).unwrap()
}

/// CONTACT's falling law (`L = 4`): μ(s) = 0.1225 + 0.2275·exp(−ln2·s/116.67 mm/s).
fn falling() -> LocalFriction {
    LocalFriction::SlipVelocity {
        mu0: MU,
        a_ratio: 0.35,
        b_decay: std::f64::consts::LN_2 / 0.116_67,
        speed: SPEED,
    }
}

fn coulomb() -> TransientFriction {
    TransientFriction::new(LocalFriction::Coulomb { mu: MU }, None)
}

fn fallmem() -> TransientFriction {
    TransientFriction::new(falling(), Some(FrictionMemory::CONTACT_REFERENCE))
}

fn setup(dq: Option<f64>) -> TransientSetup {
    TransientSetup::hertz(&solver(), &case1(), SPEED, dq).unwrap()
}

fn linear(s: &mut TransientSetup, fr: &TransientFriction, f: &[f64]) -> Vec<[[Complex64; 3]; 3]> {
    frequency_response_with(s, CREEP, fr, f, &TransferOptions::default()).unwrap()
}

#[test]
fn explore() {
    let rows = read_csv();
    let mut s = setup(None);
    for (law, fr) in [("coulomb", coulomb()), ("falling_mem10um", fallmem())] {
        let mut fs: Vec<f64> = rows
            .iter()
            .filter(|r| r.law == law && r.dq_mm > 0.1)
            .map(|r| r.f)
            .collect();
        fs.dedup();
        let t = std::time::Instant::now();
        let h = linear(&mut s, &fr, &fs);
        println!("{law}: {:?} for {} freqs", t.elapsed(), fs.len());
        for r in rows.iter().filter(|r| r.law == law && r.dq_mm > 0.1) {
            let k = fs.iter().position(|f| *f == r.f).unwrap();
            let h0 = rows
                .iter()
                .find(|q| q.law == law && q.f == 0.0 && q.input == r.input && q.output == r.output)
                .unwrap()
                .h
                .norm();
            let ours = h[k][r.output][r.input];
            println!(
                "{law} {} {} {:6} ours {:9.4} {:9.4}  contact {:9.4} {:9.4}  err {:.4}",
                r.input,
                r.output,
                r.f,
                ours.re,
                ours.im,
                r.h.re,
                r.h.im,
                (ours - r.h).norm() / h0
            );
        }
    }
}
