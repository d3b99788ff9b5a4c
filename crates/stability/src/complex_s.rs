//! The open loop at complex `s` (1/s; `s = iω` on the frequency axis): the analytic
//! continuation of every mobility the sweep uses, and the characteristic function
//! `f(s, k) = det(I − k G(s))` whose roots at `k = 1` are the closed-loop poles.
//!
//! - Wheel (and modal rail) modes, mass-normalised: `Y(s) = s Ψ (s² I + s C + K)⁻¹ Ψᵀ` with
//!   `C = diag(2ζω_r)`, `K = diag(ω_r²)` plus a rotating wheel's gyroscopic and circulatory
//!   terms, taken from the same `WheelModes::rotation_terms` that the exact poles use
//!   (`crate::poles`), so that the two routes cannot disagree on the model. Modes without
//!   such terms are the scalar `s ψψᵀ/(s² + 2ζω_r s + ω_r²)`; coupled modes are solved as
//!   small dense blocks.
//! - Beam rails: [`crate::beam::BeamSupport::receptance_s`].
//! - Contact law: `A(s) = A_v + A_u / s` (`A_u/(iω)` on the axis, `crate::coupling`).
//! - An FRF-table rail has no continuation: [`SPlane::new`] returns `None`.

use crate::coupling::{Law, Model};
use crate::rail::Rail;
use crate::wheel::{DOF, WheelModes};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;

const ZERO: C64 = C64::new(0.0, 0.0);

/// Determinant of the row-major `n × n` matrix `a` (overwritten) by Gaussian elimination
/// with partial pivoting.
pub fn det_in_place(a: &mut [C64], n: usize) -> C64 {
    let mut det = C64::new(1.0, 0.0);
    for col in 0..n {
        let p = (col..n)
            .max_by(|&x, &y| {
                a[x * n + col]
                    .norm_sqr()
                    .total_cmp(&a[y * n + col].norm_sqr())
            })
            .unwrap_or(col);
        let d = a[p * n + col];
        if d == ZERO {
            return ZERO;
        }
        if p != col {
            for j in 0..n {
                a.swap(col * n + j, p * n + j);
            }
            det = -det;
        }
        det *= d;
        for r in col + 1..n {
            let f = a[r * n + col] / d;
            if f == ZERO {
                continue;
            }
            for j in col + 1..n {
                let u = a[col * n + j];
                a[r * n + j] -= f * u;
            }
        }
    }
    det
}

/// Solve `a x = b` in place (`a` row-major `n × n`, `b` `n × nrhs`), partial pivoting.
fn solve_in_place(a: &mut [C64], b: &mut [C64], n: usize, nrhs: usize) {
    for col in 0..n {
        let p = (col..n)
            .max_by(|&x, &y| {
                a[x * n + col]
                    .norm_sqr()
                    .total_cmp(&a[y * n + col].norm_sqr())
            })
            .unwrap_or(col);
        if p != col {
            for j in 0..n {
                a.swap(col * n + j, p * n + j);
            }
            for j in 0..nrhs {
                b.swap(col * nrhs + j, p * nrhs + j);
            }
        }
        let d = a[col * n + col];
        for r in col + 1..n {
            let f = a[r * n + col] / d;
            for j in col..n {
                let u = a[col * n + j];
                a[r * n + j] -= f * u;
            }
            for j in 0..nrhs {
                let u = b[col * nrhs + j];
                b[r * nrhs + j] -= f * u;
            }
        }
    }
    for col in (0..n).rev() {
        let d = a[col * n + col];
        for j in 0..nrhs {
            let mut v = b[col * nrhs + j];
            for k in col + 1..n {
                v -= a[col * n + k] * b[k * nrhs + j];
            }
            b[col * nrhs + j] = v / d;
        }
    }
}

/// A rotation term: (row mode, column mode, value, velocity?), see `WheelModes::rotation_terms`.
type Term = (usize, usize, f64, bool);

/// Groups of modes coupled by rotation terms (each term joins its row and column mode).
fn rotation_blocks(wheel: &WheelModes) -> (Vec<Vec<usize>>, Vec<Term>) {
    let terms = wheel.rotation_terms();
    let n = wheel.n_modes();
    let mut root: Vec<usize> = (0..n).collect();
    fn find(root: &mut [usize], mut x: usize) -> usize {
        while root[x] != x {
            root[x] = root[root[x]];
            x = root[x];
        }
        x
    }
    let mut involved = vec![false; n];
    for &(r, k, _, _) in &terms {
        involved[r] = true;
        involved[k] = true;
        let (a, b) = (find(&mut root, r), find(&mut root, k));
        root[a] = b;
    }
    let mut blocks: Vec<Vec<usize>> = Vec::new();
    let mut index = vec![usize::MAX; n];
    for r in (0..n).filter(|&r| involved[r]) {
        let g = find(&mut root, r);
        if index[g] == usize::MAX {
            index[g] = blocks.len();
            blocks.push(Vec::new());
        }
        blocks[index[g]].push(r);
    }
    (blocks, terms)
}

/// Wheel (or modal rail) mobility at complex `s` into `out` (row-major `m × m`, `m = 4
/// n_contacts`).
pub fn wheel_mobility_s(wheel: &WheelModes, s: C64, out: &mut [C64]) {
    wheel_mobility_s_with(wheel, &Blocks::new(wheel), s, out, &mut Vec::new())
}

/// The modes coupled by rotation terms, found once per model, with each block's terms in
/// the block's own (local) indices: the mobility is evaluated hundreds of times per root
/// locus, so nothing is searched per evaluation.
pub struct Blocks {
    blocks: Vec<Vec<usize>>,
    /// Per block: `(local row, local column, value, velocity?)`.
    local: Vec<Vec<(usize, usize, f64, bool)>>,
    in_block: Vec<bool>,
}

impl Blocks {
    pub fn new(wheel: &WheelModes) -> Self {
        let (blocks, terms) = rotation_blocks(wheel);
        let n = wheel.n_modes();
        let (mut in_block, mut block_of, mut local_index) =
            (vec![false; n], vec![usize::MAX; n], vec![0; n]);
        for (k, b) in blocks.iter().enumerate() {
            for (a, &r) in b.iter().enumerate() {
                in_block[r] = true;
                block_of[r] = k;
                local_index[r] = a;
            }
        }
        let mut local = vec![Vec::new(); blocks.len()];
        for &(r, k, v, velocity) in &terms {
            // r and k are in one block by construction (union of the terms' endpoints)
            local[block_of[r]].push((local_index[r], local_index[k], v, velocity));
        }
        // Blocks of the gyroscopic model are summed over their complex modes instead (exact
        // and cheap); only the first-order pairs' blocks are solved densely.
        let gyro =
            |b: &Vec<usize>| !wheel.gyro_modes.is_empty() && b.iter().all(|&r| wheel.in_block[r]);
        let keep: Vec<bool> = blocks.iter().map(|b| !gyro(b)).collect();
        let (blocks, local): (Vec<_>, Vec<_>) = blocks
            .into_iter()
            .zip(local)
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(bl, _)| bl)
            .unzip();
        if !wheel.gyro_modes.is_empty() {
            for r in 0..n {
                in_block[r] |= wheel.in_block[r];
            }
        }
        Self {
            blocks,
            local,
            in_block,
        }
    }
}

/// `h` is scratch for the modal transfer functions `[Re, Im]`.
fn wheel_mobility_s_with(
    wheel: &WheelModes,
    bl: &Blocks,
    s: C64,
    out: &mut [C64],
    h: &mut Vec<[f64; 2]>,
) {
    let m = wheel.n_contacts() * DOF;
    if bl.blocks.is_empty() && wheel.gyro_modes.is_empty() && wheel.n_contacts() <= 2 {
        // No rotation terms: the sweep's vectorised sum over packed outer products, with the
        // transfer functions at s instead of iω (the frequency argument is then unused).
        h.clear();
        let s2 = s * s;
        h.extend(
            wheel
                .frequency()
                .iter()
                .zip(wheel.damping())
                .map(|(&f, &z)| {
                    let wr = TAU * f;
                    let t = s / (s2 + 2.0 * z * wr * s + wr * wr);
                    [t.re, t.im]
                }),
        );
        wheel.mobility_with_transfer(1.0, h, out);
        return;
    }
    out[..m * m].fill(ZERO);
    let (blocks, in_block) = (&bl.blocks, &bl.in_block);
    for r in (0..wheel.n_modes()).filter(|&r| !in_block[r]) {
        let wr = TAU * wheel.frequency()[r];
        let h = s / (s * s + 2.0 * wheel.damping()[r] * wr * s + wr * wr);
        let p = wheel.stacked_shape(r);
        for i in 0..m {
            if p[i] == 0.0 {
                continue;
            }
            for j in 0..m {
                out[i * m + j] += h * (p[i] * p[j]);
            }
        }
    }
    for g in &wheel.gyro_modes {
        g.add_mobility_s(s, out);
    }
    for (b, terms) in blocks.iter().zip(&bl.local) {
        let c = b.len();
        let mut d = vec![ZERO; c * c];
        for (a, &r) in b.iter().enumerate() {
            let wr = TAU * wheel.frequency()[r];
            d[a * c + a] = s * s + 2.0 * wheel.damping()[r] * wr * s + wr * wr;
        }
        // q̈_r += v q_k (or v q̇_k): the term leaves the left-hand side with a minus sign.
        for &(a, bk, v, velocity) in terms {
            d[a * c + bk] -= if velocity { s * v } else { C64::from(v) };
        }
        // X = D⁻¹ Ψ_bᵀ (c × m), then Y += s Ψ_b X.
        let mut x = vec![ZERO; c * m];
        for (a, &r) in b.iter().enumerate() {
            for (j, &p) in wheel.stacked_shape(r).iter().enumerate() {
                x[a * m + j] = C64::from(p);
            }
        }
        solve_in_place(&mut d, &mut x, c, m);
        for (a, &r) in b.iter().enumerate() {
            let p = wheel.stacked_shape(r);
            for i in 0..m {
                if p[i] == 0.0 {
                    continue;
                }
                for j in 0..m {
                    out[i * m + j] += s * p[i] * x[a * m + j];
                }
            }
        }
    }
}

/// What two models of a homotopy (`crate::cause`) have in common, so that it is evaluated
/// once per `s`: the same wheel and rail (the constant-friction variant), or the same contacts
/// (a reduced wheel). The shared part is computed by the same code on the same inputs, so
/// sharing it gives the same bits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shared {
    Mobility,
    Laws,
}

/// Evaluator of `f(s, k) = det(I − k G(s))` for one model, with its scratch. It keeps the
/// mobility, the contact laws and `G` of the last `s` it evaluated: the root loci ask for the
/// same `s` at several gains (`f` is affine in `k`), and for the contact's non-steady `H(s)`
/// that evaluation is most of the cost.
pub struct SPlane<'a> {
    model: &'a Model,
    laws: Vec<Law>,
    blocks: Blocks,
    rail_blocks: Option<Blocks>,
    h: Vec<[f64; 2]>,
    y: Vec<C64>,
    /// The contact laws `A(s)` per contact.
    a: Vec<[[C64; DOF]; DOF]>,
    g: Vec<C64>,
    /// The `s` that `y`, `a` and `g` hold.
    last: Option<C64>,
    work: Vec<C64>,
}

impl<'a> SPlane<'a> {
    /// `None` if the rail has no analytic continuation (an FRF table).
    pub fn new(model: &'a Model) -> Option<Self> {
        if !model.rail.is_analytic() {
            return None;
        }
        let m = model.dim();
        Some(Self {
            laws: (0..model.contacts.len()).map(|c| model.law(c)).collect(),
            blocks: Blocks::new(&model.wheel),
            rail_blocks: match &model.rail {
                Rail::Modal(r) => Some(Blocks::new(r)),
                _ => None,
            },
            model,
            h: Vec::new(),
            y: vec![ZERO; m * m],
            a: vec![[[ZERO; DOF]; DOF]; model.contacts.len()],
            g: vec![ZERO; m * m],
            last: None,
            work: vec![ZERO; m * m],
        })
    }

    /// Whether the scratch holds `s` (bit for bit).
    fn holds(&self, s: C64) -> bool {
        self.last
            .is_some_and(|l| l.re.to_bits() == s.re.to_bits() && l.im.to_bits() == s.im.to_bits())
    }

    /// Total mobility `Y_w(s) + Y_r(s)` into the scratch.
    fn mobility(&mut self, s: C64) {
        let model = self.model;
        wheel_mobility_s_with(&model.wheel, &self.blocks, s, &mut self.y, &mut self.h);
        let track = match (&model.rail, &self.rail_blocks) {
            (Rail::Rigid, _) => None,
            (Rail::Modal(r), Some(b)) => {
                let mut flat = [ZERO; 16];
                wheel_mobility_s_with(r, b, s, &mut flat, &mut self.h);
                Some(std::array::from_fn(|i| {
                    std::array::from_fn(|j| flat[i * 4 + j])
                }))
            }
            (rail, _) => rail.track_mobility_s(s),
        };
        if let Some(r) = track {
            model.add_rail(&r, &mut self.y);
        }
    }

    /// Every contact's law `A(s)` into the scratch.
    fn contact_laws(&mut self, s: C64) {
        let inv_s = 1.0 / s;
        for (c, (av, au)) in self.laws.iter().enumerate() {
            // a frequency-dependent contact: its law at this s (exact, off the axis too)
            self.a[c] = if self.model.contacts[c].dynamics.is_some() {
                self.model.law_s(c, s, None)
            } else {
                std::array::from_fn(|i| std::array::from_fn(|k| av[i][k] + inv_s * au[i][k]))
            };
        }
    }

    /// `G = A Y` from the scratch.
    fn close(&mut self, s: C64) {
        let m = self.model.dim();
        self.g.fill(ZERO);
        for (c, a) in self.a.iter().enumerate() {
            for i in 0..DOF {
                let row = c * DOF + i;
                for k in 0..DOF {
                    let a = a[i][k];
                    if a == ZERO {
                        continue;
                    }
                    let yrow = (c * DOF + k) * m;
                    for j in 0..m {
                        self.g[row * m + j] += a * self.y[yrow + j];
                    }
                }
            }
        }
        self.last = Some(s);
    }

    /// The open loop `G(s) = A(s) Y(s)` (row-major `dim × dim`).
    pub fn open_loop(&mut self, s: C64) -> &[C64] {
        if !self.holds(s) {
            self.mobility(s);
            self.contact_laws(s);
            self.close(s);
        }
        &self.g
    }

    /// [`SPlane::open_loop`] of a model that has `shared` in common with `other`'s, which
    /// holds `s` (evaluated just before): the shared part is copied from `other`.
    pub fn open_loop_sharing(&mut self, s: C64, other: &SPlane, shared: Shared) -> &[C64] {
        debug_assert!(other.holds(s));
        if !self.holds(s) {
            match shared {
                Shared::Mobility => {
                    self.y.copy_from_slice(&other.y);
                    self.contact_laws(s);
                }
                Shared::Laws => {
                    self.mobility(s);
                    self.a.copy_from_slice(&other.a);
                }
            }
            self.close(s);
        }
        &self.g
    }

    /// `det(I − k G(s))`.
    pub fn char_fn(&mut self, s: C64, k: f64) -> C64 {
        let m = self.model.dim();
        self.open_loop(s);
        for (idx, (v, &g)) in self.work.iter_mut().zip(&self.g).enumerate() {
            *v = -k * g;
            if idx / m == idx % m {
                *v += 1.0;
            }
        }
        det_in_place(&mut self.work, m)
    }
}
