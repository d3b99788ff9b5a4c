//! The rolling wheel with its projected gyroscopic and centrifugal terms
//! (`stability::gyro`, rotation model "gyroscopic"): against an independent rotating-frame
//! computation, the direct frequency-domain solve, and Nyquist against the exact poles.
use stability::montecarlo::ContactDynamicsChoice;

mod common;
use common::*;
use faer::{Mat, c64};
use stability::C64;
use stability::gyro::RotationModel;
use stability::modal::RotationBlock;
use stability::poles::{closed_loop_poles, unstable_poles};
use stability::rail::Rail;
use stability::rotation::Pair;
use stability::wheel::WheelModes;
use std::f64::consts::TAU;

/// 86 km/h on a 0.43 m rolling radius.
const OMEGA: f64 = 86.0 / 3.6 / 0.43;
const N: u32 = 3;
/// Modes: 0, 1 = (cos, sin) at 1121 Hz; 2, 3 = (cos, sin) at 1500 Hz, both n = 3;
/// 4, 5 = n = 0 at 340 and 660 Hz.
const FREQ: [f64; 6] = [1121.0, 1121.0, 1500.0, 1500.0, 340.0, 660.0];
const SHAPES: [[f64; 4]; 6] = [
    [0.0, 0.12, 0.05, 0.0],
    [0.09, 0.0, 0.0, 0.02],
    [0.0, -0.04, 0.11, 0.0],
    [0.07, 0.0, 0.0, -0.03],
    [0.0, 0.08, 0.02, 0.0],
    [0.10, 0.0, 0.0, 0.01],
];
const G3: [f64; 4] = [-0.12, 0.31, 0.31, 0.05];
const K3: [f64; 4] = [1.2, 0.4, 0.4, 2.0];
const G0: [f64; 4] = [0.0, 0.2, -0.2, 0.0];
const K0: [f64; 4] = [0.5, 0.1, 0.1, 0.3];

fn blocks() -> Vec<RotationBlock> {
    vec![
        RotationBlock {
            n: N,
            modes: vec![0, 2],
            gyroscopic: G3.to_vec(),
            centrifugal: K3.to_vec(),
        },
        RotationBlock {
            n: 0,
            modes: vec![4, 5],
            gyroscopic: G0.to_vec(),
            centrifugal: K0.to_vec(),
        },
    ]
}

fn wheel(zeta: f64, omega: f64, gyro: bool) -> WheelModes {
    wheel_with(zeta, omega, gyro, &SHAPES)
}

fn wheel_with(zeta: f64, omega: f64, gyro: bool, shapes: &[[f64; 4]; 6]) -> WheelModes {
    let w = WheelModes::new(
        FREQ.to_vec(),
        vec![zeta; 6],
        1,
        shapes.iter().flatten().copied().collect(),
    )
    .unwrap()
    .with_pairs(vec![
        Pair {
            cos: 0,
            sin: 1,
            n: N,
        },
        Pair {
            cos: 2,
            sin: 3,
            n: N,
        },
    ])
    .unwrap();
    let w = if gyro {
        w.with_rotation_blocks(&blocks()).unwrap()
    } else {
        w
    };
    w.with_rotation(omega).unwrap()
}

/// Roots of `s²I + C s + K` (complex m × m, row-major) by the companion matrix.
fn quadratic_roots(c: &[C64], k: &[C64], m: usize) -> Vec<C64> {
    let mut a = Mat::<c64>::zeros(2 * m, 2 * m);
    for i in 0..m {
        a[(i, m + i)] = c64::new(1.0, 0.0);
        for j in 0..m {
            a[(m + i, j)] = c64::new(-k[i * m + j].re, -k[i * m + j].im);
            a[(m + i, m + j)] = c64::new(-c[i * m + j].re, -c[i * m + j].im);
        }
    }
    a.eigenvalues()
        .unwrap()
        .into_iter()
        .map(|s| C64::new(s.re, s.im))
        .collect()
}

/// Free wheel (no contact feedback): the exact poles of the contact-frame model are the
/// roots of the *rotating-frame* modal equations `c̈ + (D − 2iΩg)ċ + (Λ + Ω²k_c)c = 0`
/// (c = a + ib, solved here independently) shifted by `+inΩ` (seen from the ground), with
/// their conjugates; the n = 0 block is unchanged by the change of frame. Measured 6e-10
/// relative: the round-off of the unbalanced 12-state closed-loop matrix (‖A‖ ~ ω_max²,
/// eigenvector condition ~ ω); tolerance 1e-8.
/// (Shapes without normal component: with J = 0 the contact then exerts no force.)
#[test]
fn free_poles_are_the_rotating_frame_roots_seen_from_the_ground() {
    let zeta = 2e-3;
    let mut shapes = SHAPES;
    shapes.iter_mut().for_each(|s| s[2] = 0.0);
    let m = stability::coupling::Model::new(
        wheel_with(zeta, OMEGA, true, &shapes),
        Rail::Rigid,
        vec![contact(36.7e3, 23.9, 1e9, [[0.0; 3]; 3], [0.0; 3])],
    )
    .unwrap();
    let poles = closed_loop_poles(&m).unwrap();
    let mut expected = Vec::new();
    for (f, g, k, n, idx) in [
        (&FREQ, &G3, &K3, N, [0usize, 2]),
        (&FREQ, &G0, &K0, 0, [4, 5]),
    ] {
        let mut cm = vec![C64::new(0.0, 0.0); 4];
        let mut km = vec![C64::new(0.0, 0.0); 4];
        for i in 0..2 {
            for j in 0..2 {
                let gij = if n == 0 {
                    C64::new(2.0 * OMEGA * g[i * 2 + j], 0.0)
                } else {
                    C64::new(0.0, -2.0 * OMEGA * g[i * 2 + j])
                };
                cm[i * 2 + j] = gij;
                km[i * 2 + j] = C64::new(OMEGA * OMEGA * k[i * 2 + j], 0.0);
            }
            let w0 = TAU * f[idx[i]];
            cm[i * 3] += 2.0 * zeta * w0;
            km[i * 3] += w0 * w0;
        }
        for s in quadratic_roots(&cm, &km, 2) {
            if n == 0 {
                expected.push(s);
            } else {
                let sg = s + C64::new(0.0, n as f64 * OMEGA);
                expected.extend([sg, sg.conj()]);
            }
        }
    }
    let mut expected: Vec<C64> = expected.into_iter().filter(|s| s.im >= 0.0).collect();
    expected.sort_by(|a, b| a.im.total_cmp(&b.im));
    assert_eq!(poles.len(), expected.len(), "{poles:?} vs {expected:?}");
    for (p, e) in poles.iter().zip(&expected) {
        let scale = e.norm();
        assert!(
            (TAU * p.frequency - e.im).abs() < 1e-8 * scale
                && (p.growth_rate - e.re).abs() < 1e-8 * scale,
            "{p:?} vs {e} (Hz {})",
            e.im / TAU
        );
    }
}

/// The mobility as a sum over complex modes equals the direct solve
/// `iωΨ(K − ω²I + iωC)⁻¹Ψᵀ` of the block matrices, typed here again from the documented
/// complex blocks `C̃ = D − 2iΩ(nI + g)`, `K̃ = Λ + Ω²k_c − n²Ω²I − 2nΩ²g − inΩD` and their
/// realification (round-off: 1e-9 of the largest entry).
#[test]
fn mobility_from_complex_modes_is_the_direct_solve() {
    let zeta = 1e-3;
    let w = wheel(zeta, OMEGA, true);
    for f in [300.0, 1100.0, 1121.0 + 3.0 * OMEGA / TAU, 1480.0] {
        let mut y = vec![C64::new(0.0, 0.0); 16];
        w.mobility_into(f, &mut y);
        let om = TAU * f;
        let iw = C64::new(0.0, om);
        let mut direct = vec![C64::new(0.0, 0.0); 16];
        for b in w.rotation_blocks() {
            let (m, nf) = (b.cos.len(), b.n as f64);
            let coords: Vec<usize> = b.cos.iter().chain(&b.sin).copied().collect();
            let d = coords.len();
            // Complex blocks (n ≥ 1) or the real n = 0 ones.
            let (mut ct, mut kt) = (
                vec![C64::new(0.0, 0.0); m * m],
                vec![C64::new(0.0, 0.0); m * m],
            );
            for i in 0..m {
                for j in 0..m {
                    let g = b.gyroscopic[i * m + j];
                    let (dd, w0) = if i == j {
                        let w0 = TAU * FREQ[b.cos[i]];
                        (2.0 * zeta * w0, w0)
                    } else {
                        (0.0, 0.0)
                    };
                    let eye = if i == j { 1.0 } else { 0.0 };
                    if b.n == 0 {
                        ct[i * m + j] = C64::new(dd + 2.0 * OMEGA * g, 0.0);
                        kt[i * m + j] =
                            C64::new(w0 * w0 + OMEGA * OMEGA * b.centrifugal[i * m + j], 0.0);
                    } else {
                        ct[i * m + j] = C64::new(dd, -2.0 * OMEGA * (nf * eye + g));
                        kt[i * m + j] = C64::new(
                            w0 * w0 + OMEGA * OMEGA * b.centrifugal[i * m + j]
                                - nf * nf * OMEGA * OMEGA * eye
                                - 2.0 * nf * OMEGA * OMEGA * g,
                            -nf * OMEGA * dd,
                        );
                    }
                }
            }
            // Dynamic stiffness of the real coordinates: Z = K − ω² + iωC with the realified
            // C, K ([[Re, −Im], [Im, Re]]).
            let mut z = Mat::<c64>::zeros(d, d);
            for i in 0..m {
                for j in 0..m {
                    let eye = if i == j { om * om } else { 0.0 };
                    let re = C64::new(kt[i * m + j].re - eye, 0.0) + iw * ct[i * m + j].re;
                    let im = C64::new(kt[i * m + j].im, 0.0) + iw * ct[i * m + j].im;
                    let put = |z: &mut Mat<c64>, r: usize, c: usize, v: C64| {
                        z[(r, c)] = c64::new(v.re, v.im)
                    };
                    put(&mut z, i, j, re);
                    if b.n > 0 {
                        put(&mut z, m + i, m + j, re);
                        put(&mut z, i, m + j, -im);
                        put(&mut z, m + i, j, im);
                    }
                }
            }
            use faer::linalg::solvers::DenseSolveCore;
            let inv = z.partial_piv_lu().inverse();
            for x in 0..4 {
                for yv in 0..4 {
                    let mut s = C64::new(0.0, 0.0);
                    for (i, &ri) in coords.iter().enumerate() {
                        for (j, &rj) in coords.iter().enumerate() {
                            s += C64::new(inv[(i, j)].re, inv[(i, j)].im)
                                * SHAPES[ri][x]
                                * SHAPES[rj][yv];
                        }
                    }
                    direct[x * 4 + yv] += iw * s;
                }
            }
        }
        let scale = y.iter().fold(0.0f64, |s, v| s.max(v.norm()));
        for q in 0..16 {
            assert!(
                (y[q] - direct[q]).norm() < 1e-9 * scale,
                "f = {f}, entry {q}: {} vs {}",
                y[q],
                direct[q]
            );
        }
    }
}

/// Ω = 0: the rotating terms change nothing (bit for bit).
#[test]
fn at_rest_nothing_changes() {
    let (a, b) = (wheel(1e-3, 0.0, true), wheel(1e-3, 0.0, false));
    for f in [340.0, 1121.0, 1333.0] {
        let (mut ya, mut yb) = (vec![C64::new(0.0, 0.0); 16], vec![C64::new(0.0, 0.0); 16]);
        a.mobility_into(f, &mut ya);
        b.mobility_into(f, &mut yb);
        assert_eq!(ya, yb);
    }
    assert_eq!(a.peaks(), b.peaks());
}

/// The model switch: default gyroscopic with blocks; first order on request (then the
/// mobility is the first-order one, bit for bit); gyroscopic without blocks is an input error.
#[test]
fn rotation_model_switch() {
    let g = wheel(1e-3, OMEGA, true);
    assert_eq!(g.rotation_model(), RotationModel::Gyroscopic);
    let fo = g
        .clone()
        .with_rotation_model(RotationModel::FirstOrder)
        .unwrap();
    let plain = wheel(1e-3, OMEGA, false);
    let (mut ya, mut yb) = (vec![C64::new(0.0, 0.0); 16], vec![C64::new(0.0, 0.0); 16]);
    fo.mobility_into(1200.0, &mut ya);
    plain.mobility_into(1200.0, &mut yb);
    assert_eq!(ya, yb);
    match plain.with_rotation_model(RotationModel::Gyroscopic) {
        Err(stability::Error::Input { name, .. }) => assert_eq!(name, "rotation_model"),
        other => panic!("{other:?}"),
    }
}

/// Nyquist on the gyroscopic mobility against the exact poles of the gyroscopic state-space
/// model, rigid and modal rail, friction falling with the creep (the degenerate-pair
/// system of tests/rotation.rs, here with two pairs coupled by g): the same count in every
/// case (2 unstable of 8: Ω = 0.5 rad/s; at the running speed the split pairs are stable).
/// The crossing frequency is not the closed-loop frequency (issue 12 item 3, solved
/// elsewhere): measured 0.9 % and 1.1 % below the poles, asserted within 1.5 %.
#[test]
fn nyquist_agrees_with_poles_for_the_rolling_wheel() {
    let j = sliding_jacobian(0.0058, 0.0074);
    let rails = [
        Rail::Rigid,
        Rail::Modal(
            WheelModes::new(
                vec![900.0, 2500.0],
                vec![0.02, 0.02],
                1,
                vec![0.0, 0.05, 0.08, 0.0, 0.03, 0.0, 0.1, 0.0],
            )
            .unwrap(),
        ),
    ];
    let mut total = 0;
    for rail in rails {
        for (zeta, omega) in [
            (6.0e-4, 0.5),
            (6.0e-4, OMEGA),
            (2e-4, OMEGA),
            (1e-4, 2.0 * OMEGA),
        ] {
            let c = contact(36.7e3, 23.9, 1e9, j, [0.0; 3]);
            let m =
                stability::coupling::Model::new(wheel(zeta, omega, true), rail.clone(), vec![c])
                    .unwrap();
            let p = unstable_poles(&m).unwrap();
            let r = sweep(&m, 50.0, 10_000.0);
            assert_eq!(
                r.net_count as usize,
                p.len(),
                "ζ = {zeta}, Ω = {omega}: {r:?} {p:?}"
            );
            for (i, q) in r.instabilities.iter().zip(&p) {
                println!(
                    "ζ = {zeta}, Ω = {omega}: crossing {:.2} Hz, pole {:.2} Hz (growth {:.1} 1/s)",
                    i.frequency, q.frequency, q.growth_rate
                );
                assert!(
                    (i.frequency / q.frequency - 1.0).abs() < 0.015,
                    "{i:?} {q:?}"
                );
            }
            total += p.len();
        }
    }
    assert_eq!(total, 2);
}

/// A Monte Carlo study of the rolling wheel (gyroscopic model, Ω = V/r per run, shared grid
/// cache) gives per run exactly the fresh uncached sweep of that run's model, bit for bit.
#[test]
fn monte_carlo_runs_of_the_rolling_wheel_equal_fresh_sweeps() {
    use stability::LinearContact;
    use stability::coupling::{Contact, Directions, Model};
    use stability::montecarlo::{MonteCarlo, Nominal, Ranges, SampledInputs, WheelSource};
    use stability::nyquist::{NyquistOptions, Scratch, nyquist};
    let base = wheel_with(2e-4, 0.0, true, &SHAPES)
        .with_rolling_radius(0.43)
        .unwrap();
    let linearise = |i: &SampledInputs| -> stability::Result<LinearContact> {
        LinearContact::new(
            i.normal_load,
            i.speed,
            1e9,
            sliding_jacobian(i.creepage[0].abs().max(1e-4), i.creepage[1]),
            [0.0; 3],
        )
    };
    let mc = MonteCarlo {
        contact_dynamics: ContactDynamicsChoice::Steady,
        nominal: Nominal {
            normal_load: 69.7e3,
            speed: 60.0 / 3.6,
            kappa: 0.007,
            lambda: 0.65,
            contact_angle: 0.0,
            creepage: [0.0045, 0.0087, -0.0355],
            lateral_position: 0.0,
            mu: 0.35,
            semi_axes: [6.196e-3, 4.875e-3],
        },
        ranges: Ranges::default(),
        seed: 7,
        wheel: WheelSource::Modes(base.clone()),
        rail: Rail::Rigid,
        options: NyquistOptions::default(),
        directions: Directions::ALL,
        rotation: true,
        others: Vec::new(),
    };
    let res = mc.run(&linearise, 0..4, 2).unwrap();
    for r in &res {
        let i = &r.inputs;
        let c = Contact {
            linear: linearise(i).unwrap(),
            angle: i.contact_angle,
            dynamics: None,
        };
        let w = base.clone().with_rotation(i.speed / 0.43).unwrap();
        assert_eq!(w.rotation_model(), RotationModel::Gyroscopic);
        let m = Model::new(w, Rail::Rigid, vec![c]).unwrap();
        let fresh = nyquist(&m, &mc.options, &mut Scratch::new(4)).unwrap();
        assert_eq!(r.outcome.as_ref().unwrap(), &fresh);
    }
}

/// Two contacts: with the second contact's shapes half the first's, the 8 × 8 mobility is
/// `[[Y, Y/2], [Y/2, Y/4]]` of the one-contact `Y` (the blocks' projection per contact).
#[test]
fn two_contacts_scale_as_their_shapes() {
    let one = wheel(1e-3, OMEGA, true);
    let shapes: Vec<f64> = SHAPES
        .iter()
        .flat_map(|s| s.iter().copied().chain(s.iter().map(|v| 0.5 * v)))
        .collect();
    let two = WheelModes::new(FREQ.to_vec(), vec![1e-3; 6], 2, shapes)
        .unwrap()
        .with_pairs(vec![
            Pair {
                cos: 0,
                sin: 1,
                n: N,
            },
            Pair {
                cos: 2,
                sin: 3,
                n: N,
            },
        ])
        .unwrap()
        .with_rotation_blocks(&blocks())
        .unwrap()
        .with_rotation(OMEGA)
        .unwrap();
    for f in [350.0, 1121.0 - 3.0 * OMEGA / TAU, 1500.0] {
        let (mut y1, mut y2) = (vec![C64::new(0.0, 0.0); 16], vec![C64::new(0.0, 0.0); 64]);
        one.mobility_into(f, &mut y1);
        two.mobility_into(f, &mut y2);
        let scale = y1.iter().fold(0.0f64, |s, v| s.max(v.norm()));
        for (ci, cj, k) in [(0, 0, 1.0), (0, 1, 0.5), (1, 0, 0.5), (1, 1, 0.25)] {
            for i in 0..4 {
                for j in 0..4 {
                    let v = y2[(4 * ci + i) * 8 + 4 * cj + j];
                    assert!((v - k * y1[i * 4 + j]).norm() < 1e-12 * scale, "f = {f}");
                }
            }
        }
    }
}

/// `WheelModes::restricted` (the mechanism test's "dominant mode alone"): keeping every
/// mode gives the same mobility bit for bit; keeping one pair of the n = 3 block keeps that
/// pair's own Coriolis and centrifugal terms (the block's 1 × 1 corner) and drops the rest.
#[test]
fn restricted_wheel_keeps_the_kept_modes_terms() {
    let w = wheel(1e-3, OMEGA, true);
    let all = w.restricted(&[0, 1, 2, 3, 4, 5]).unwrap();
    let (mut a, mut b) = (vec![C64::new(0.0, 0.0); 16], vec![C64::new(0.0, 0.0); 16]);
    for f in [300.0, 1100.0, 1480.0] {
        w.mobility_into(f, &mut a);
        all.mobility_into(f, &mut b);
        assert_eq!(a, b, "{f} Hz");
    }
    let pair = w.restricted(&[0, 1]).unwrap();
    assert_eq!(pair.n_modes(), 2);
    assert_eq!(pair.pairs().len(), 1);
    let blocks = pair.rotation_blocks();
    assert_eq!(blocks.len(), 1);
    assert_eq!(
        (blocks[0].cos.clone(), blocks[0].sin.clone()),
        (vec![0], vec![1])
    );
    assert_eq!(blocks[0].gyroscopic, vec![G3[0]]);
    assert_eq!(blocks[0].centrifugal, vec![K3[0]]);
    assert_eq!(pair.rotation_model(), RotationModel::Gyroscopic);
    // an axisymmetric (n = 0) mode alone keeps its block too
    let one = w.restricted(&[5]).unwrap();
    assert_eq!(one.rotation_blocks()[0].centrifugal, vec![K0[3]]);
}
