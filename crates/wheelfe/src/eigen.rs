//! All eigenpairs `K φ = λ M φ` with `λ < λ_max` of one harmonic.
//!
//! Sparse path: shift-invert Lanczos in the M inner product with full
//! reorthogonalisation (Ericsson & Ruhe, "The spectral transformation Lanczos method",
//! Math. Comp. 35, 1980) on a faer sparse LDLᵀ of `K − σM`, `σ < 0` so that the
//! rigid-body modes of a free body (λ = 0) are harmless. How many eigenvalues lie below
//! `λ_max` is known beforehand from Sylvester's law of inertia (the negative pivots of the
//! LDLᵀ of `K − λ_max M`); converged pairs are locked and the iteration restarted until
//! that many are found, which also catches repeated eigenvalues (rigid modes).
//! Dense path (small meshes, cross-check): Cholesky of M and a symmetric eigensolver.

use crate::assembly::{Harmonic, sym_matvec};
use crate::{Error, Result};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::linalg::evd::{
    ComputeEigenvectors, SelfAdjointEvdParams, self_adjoint_evd, self_adjoint_evd_scratch,
};
use faer::sparse::SparseColMat;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LdltRef, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
    factorize_symbolic_cholesky, supernodal::SupernodalLdltRef,
};
use faer::{Conj, Mat, MatMut, Par, Side};

/// Which eigensolver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Dense below [`DENSE_LIMIT`] DOFs, Lanczos above.
    #[default]
    Auto,
    Dense,
    Lanczos,
}

/// Largest problem the `Auto` method solves densely.
pub const DENSE_LIMIT: usize = 600;

/// Eigenvalues `λ = ω²` ascending and M-normalised vectors (`φᵀ M φ = 1`) in reduced DOFs.
#[derive(Debug, Clone)]
pub struct EigenPairs {
    pub lambda: Vec<f64>,
    pub vectors: Vec<Vec<f64>>,
}

pub fn solve(h: &Harmonic, lambda_max: f64, method: Method) -> Result<EigenPairs> {
    let dense = match method {
        Method::Auto => h.dofs.ndof <= DENSE_LIMIT,
        Method::Dense => true,
        Method::Lanczos => false,
    };
    if dense {
        dense_solve(h, lambda_max)
    } else {
        lanczos(h, lambda_max)
    }
}

fn to_dense(a: &SparseColMat<usize, f64>) -> Mat<f64> {
    let n = a.nrows();
    let mut d = Mat::<f64>::zeros(n, n);
    let a = a.as_ref();
    for j in 0..n {
        for p in a.col_ptr()[j]..a.col_ptr()[j + 1] {
            let i = a.row_idx()[p];
            d[(i, j)] = a.val()[p];
            d[(j, i)] = a.val()[p];
        }
    }
    d
}

fn dense_solve(h: &Harmonic, lambda_max: f64) -> Result<EigenPairs> {
    let fail = |what: &str| Error::Convergence {
        what: format!("dense eigensolver (n = {})", h.n),
        iterations: 0,
        residual: f64::NAN,
        detail: what.into(),
    };
    let k = to_dense(&h.k);
    let m = to_dense(&h.m);
    let llt = m
        .llt(Side::Lower)
        .map_err(|_| fail("mass matrix not positive definite"))?;
    let l = llt.L();
    let mut x = k.clone();
    l.solve_lower_triangular_in_place(&mut x);
    let mut c = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(&mut c);
    let (s, mut u) = sym_evd(&c).map_err(|_| fail("no convergence"))?;
    l.transpose().solve_upper_triangular_in_place(&mut u);
    let mut out = EigenPairs {
        lambda: vec![],
        vectors: vec![],
    };
    let n = u.nrows();
    let (mut kx, mut mx) = (vec![0.0; n], vec![0.0; n]);
    for i in 0..s.len() {
        if s[i] < lambda_max {
            // The dense eigenvalues carry an absolute error ~ ε λ_top of the whole mesh;
            // the Rayleigh quotient of the vector removes it to second order.
            let mut x: Vec<f64> = (0..n).map(|r| u[(r, i)]).collect();
            sym_matvec(&h.k, &x, &mut kx);
            sym_matvec(&h.m, &x, &mut mx);
            let xm = dot(&x, &mx);
            x.iter_mut().for_each(|v| *v /= xm.sqrt());
            out.lambda.push(dot(&x, &kx) / xm.sqrt());
            out.vectors.push(x);
        }
    }
    Ok(out)
}

/// A sparse LDLᵀ of `K − s M` on the pattern's symbolic analysis.
struct Factor<'a> {
    sym: &'a SymbolicCholesky<usize>,
    values: Vec<f64>,
}

impl<'a> Factor<'a> {
    fn new(sym: &'a SymbolicCholesky<usize>, h: &Harmonic, s: f64) -> Option<Self> {
        let kv = h.k.val();
        let mv = h.m.val();
        let vals: Vec<f64> = kv.iter().zip(mv).map(|(k, m)| k - s * m).collect();
        let a = SparseColMat::new(h.k.symbolic().to_owned().ok()?, vals);
        let mut values = vec![0.0; sym.len_val()];
        let mut mem =
            MemBuffer::new(sym.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default()));
        sym.factorize_numeric_ldlt(
            &mut values,
            a.as_ref(),
            Side::Lower,
            LdltRegularization::default(),
            Par::Seq,
            MemStack::new(&mut mem),
            Default::default(),
        )
        .ok()?;
        Some(Factor { sym, values })
    }

    /// Number of negative pivots of D (= eigenvalues below the shift, by Sylvester).
    fn negative_pivots(&self) -> usize {
        match self.sym.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => {
                // Each column of L starts with its diagonal entry, which holds D.
                let cp = s.col_ptr();
                (0..s.ncols()).filter(|&j| self.values[cp[j]] < 0.0).count()
            }
            SymbolicCholeskyRaw::Supernodal(s) => {
                let f = SupernodalLdltRef::new(s, &self.values);
                let mut neg = 0;
                for k in 0..s.n_supernodes() {
                    let v = f.supernode(k).val();
                    neg += (0..v.ncols()).filter(|&j| v[(j, j)] < 0.0).count();
                }
                neg
            }
        }
    }

    fn solve(&self, x: &mut [f64], mem: &mut MemBuffer) {
        let n = x.len();
        let f = LdltRef::new(self.sym, &self.values);
        f.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(x, n, 1),
            Par::Seq,
            MemStack::new(mem),
        );
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Deterministic start vectors (xorshift), so that runs are reproducible.
fn start_vector(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

fn lanczos(h: &Harmonic, lambda_max: f64) -> Result<EigenPairs> {
    let n = h.dofs.ndof;
    let conv = |iterations: usize, residual: f64, detail: String| Error::Convergence {
        what: format!("shift-invert Lanczos (n = {})", h.n),
        iterations,
        residual,
        detail,
    };
    let sym = factorize_symbolic_cholesky(
        h.k.symbolic(),
        Side::Lower,
        SymmetricOrdering::Amd,
        CholeskySymbolicParams::default(),
    )
    .map_err(|e| conv(0, f64::NAN, format!("symbolic factorisation: {e:?}")))?;
    // How many eigenvalues below λ_max (nudge the shift off an exact eigenvalue).
    let mut count = None;
    for bump in [0.0, 1e-9, 1e-6] {
        if let Some(f) = Factor::new(&sym, h, lambda_max * (1.0 + bump)) {
            count = Some(f.negative_pivots());
            break;
        }
    }
    let count = count.ok_or_else(|| conv(0, f64::NAN, "LDLᵀ at λ_max failed".into()))?;
    if count == 0 {
        return Ok(EigenPairs {
            lambda: vec![],
            vectors: vec![],
        });
    }
    let sigma = -0.01 * lambda_max;
    let op = Factor::new(&sym, h, sigma)
        .ok_or_else(|| conv(0, f64::NAN, "LDLᵀ of K − σM failed".into()))?;
    let mut mem = MemBuffer::new(sym.solve_in_place_scratch::<f64>(1, Par::Seq));
    let theta_min = 1.0 / (lambda_max - sigma);
    // Locked pairs: vectors X and M X.
    let mut lam_found: Vec<f64> = Vec::new();
    let mut x_found: Vec<Vec<f64>> = Vec::new();
    let mut mx_found: Vec<Vec<f64>> = Vec::new();
    let mut w = vec![0.0; n];
    let mut mw = vec![0.0; n];
    let mut total_steps = 0;
    let mut last_res = f64::NAN;
    for restart in 0..12u64 {
        let need = count.saturating_sub(lam_found.len());
        if need == 0 {
            break;
        }
        let m_max = (n - lam_found.len()).min(2 * need + 40);
        let mut q: Vec<Vec<f64>> = Vec::with_capacity(m_max);
        let mut mq: Vec<Vec<f64>> = Vec::with_capacity(m_max);
        let (mut alpha, mut beta) = (Vec::<f64>::new(), Vec::<f64>::new());
        let mut v = start_vector(n, restart + 1);
        // M-orthogonalise against the locked vectors, then normalise.
        let mut mv = vec![0.0; n];
        for _ in 0..2 {
            for (x, mx) in x_found.iter().zip(&mx_found) {
                let c = dot(mx, &v);
                v.iter_mut().zip(x).for_each(|(vi, xi)| *vi -= c * xi);
            }
        }
        sym_matvec(&h.m, &v, &mut mv);
        let nv = dot(&v, &mv).sqrt();
        v.iter_mut().for_each(|x| *x /= nv);
        mv.iter_mut().for_each(|x| *x /= nv);
        q.push(v);
        mq.push(mv);
        let mut ritz: Option<(Vec<f64>, Mat<f64>, f64)> = None;
        loop {
            let j = q.len() - 1;
            w.copy_from_slice(&mq[j]);
            op.solve(&mut w, &mut mem);
            total_steps += 1;
            let a = dot(&mq[j], &w);
            alpha.push(a);
            // Full reorthogonalisation (twice is enough, Parlett) against Q and the locked X.
            for _ in 0..2 {
                for (qi, mqi) in q.iter().zip(&mq) {
                    let c = dot(mqi, &w);
                    w.iter_mut().zip(qi).for_each(|(wi, qv)| *wi -= c * qv);
                }
                for (x, mx) in x_found.iter().zip(&mx_found) {
                    let c = dot(mx, &w);
                    w.iter_mut().zip(x).for_each(|(wi, xi)| *wi -= c * xi);
                }
            }
            sym_matvec(&h.m, &w, &mut mw);
            let b = dot(&w, &mw).max(0.0).sqrt();
            let steps = alpha.len();
            let breakdown = b <= 1e-12 * a.abs().max(f64::MIN_POSITIVE);
            let full = steps >= m_max;
            if steps >= need.min(m_max) && (steps % 4 == 0 || breakdown || full) {
                let (theta, s) = tridiagonal_eigen(&alpha, &beta)?;
                let mut converged = 0;
                let mut worst: f64 = 0.0;
                for i in 0..steps {
                    if theta[i] > theta_min {
                        let res = (b * s[(steps - 1, i)]).abs();
                        worst = worst.max(res / theta[i]);
                        if res <= 1e-10 * theta[i] {
                            converged += 1;
                        }
                    }
                }
                last_res = worst;
                if converged >= need || breakdown || full {
                    ritz = Some((theta, s, b));
                    break;
                }
            }
            if breakdown {
                break;
            }
            beta.push(b);
            w.iter_mut().for_each(|x| *x /= b);
            mw.iter_mut().for_each(|x| *x /= b);
            q.push(w.clone());
            mq.push(mw.clone());
        }
        let Some((theta, s, b)) = ritz else { continue };
        let steps = theta.len();
        for i in 0..steps {
            let res = (b * s[(steps - 1, i)]).abs();
            if theta[i] > theta_min && res <= 1e-10 * theta[i] {
                let mut x = vec![0.0; n];
                for (k, qk) in q.iter().enumerate() {
                    let c = s[(k, i)];
                    x.iter_mut().zip(qk).for_each(|(xi, qv)| *xi += c * qv);
                }
                let mut mx = vec![0.0; n];
                sym_matvec(&h.m, &x, &mut mx);
                let nx = dot(&x, &mx).sqrt();
                x.iter_mut().for_each(|v| *v /= nx);
                mx.iter_mut().for_each(|v| *v /= nx);
                // Rayleigh quotient: λ to twice the digits of the vector.
                sym_matvec(&h.k, &x, &mut w);
                lam_found.push(dot(&x, &w));
                x_found.push(x);
                mx_found.push(mx);
            }
        }
    }
    if lam_found.len() < count {
        return Err(conv(
            total_steps,
            last_res,
            format!(
                "found {} of the {count} eigenvalues below {:.1} Hz",
                lam_found.len(),
                lambda_max.sqrt() / (2.0 * std::f64::consts::PI)
            ),
        ));
    }
    let mut order: Vec<usize> = (0..lam_found.len()).collect();
    order.sort_by(|&a, &b| lam_found[a].total_cmp(&lam_found[b]));
    order.truncate(count);
    Ok(EigenPairs {
        lambda: order.iter().map(|&i| lam_found[i]).collect(),
        vectors: order
            .into_iter()
            .map(|i| std::mem::take(&mut x_found[i]))
            .collect(),
    })
}

/// Eigen-decomposition of the Lanczos tridiagonal (small, dense).
fn tridiagonal_eigen(alpha: &[f64], beta: &[f64]) -> Result<(Vec<f64>, Mat<f64>)> {
    let m = alpha.len();
    let mut t = Mat::<f64>::zeros(m, m);
    for i in 0..m {
        t[(i, i)] = alpha[i];
        if i + 1 < m {
            t[(i + 1, i)] = beta[i];
            t[(i, i + 1)] = beta[i];
        }
    }
    sym_evd(&t).map_err(|_| Error::Convergence {
        what: "Lanczos tridiagonal eigenproblem".into(),
        iterations: 0,
        residual: f64::NAN,
        detail: format!("size {m}"),
    })
}

/// Symmetric eigen-decomposition (ascending), by faer's QR iteration: its default
/// divide-and-conquer (faer 0.24.4) returned residuals ~1e-3 ‖A‖ for some n ≳ 450.
fn sym_evd(a: &Mat<f64>) -> std::result::Result<(Vec<f64>, Mat<f64>), ()> {
    let n = a.nrows();
    let mut params: SelfAdjointEvdParams = faer::Auto::<f64>::auto();
    params.recursion_threshold = usize::MAX;
    let mut s = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let mut mem = MemBuffer::new(self_adjoint_evd_scratch::<f64>(
        n,
        ComputeEigenvectors::Yes,
        Par::Seq,
        params.into(),
    ));
    self_adjoint_evd(
        a.as_ref(),
        s.as_mut(),
        Some(u.as_mut()),
        Par::Seq,
        MemStack::new(&mut mem),
        params.into(),
    )
    .map_err(|_| ())?;
    Ok(((0..n).map(|i| s[i]).collect(), u))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::Boundary;
    use crate::element::Material;
    use crate::mesh::Mesh;
    use crate::outline::Outline;

    fn disc() -> Mesh {
        let o =
            Outline::new(&[[0.1, 0.0], [0.4, 0.0], [0.4, 0.03], [0.1, 0.03], [0.1, 0.0]]).unwrap();
        Mesh::new(&o, 0.025).unwrap()
    }

    /// Lanczos and the dense solver agree, free body (rigid modes at n = 0, 1) and clamped.
    #[test]
    fn lanczos_matches_dense() {
        let mesh = disc();
        for (boundary, n) in [
            (Boundary::free(), 0),
            (Boundary::free(), 1),
            (Boundary::free(), 3),
            (Boundary::fixed_radius(0.1), 2),
        ] {
            let h =
                crate::assembly::Harmonic::assemble(&mesh, &Material::STEEL, &boundary, n).unwrap();
            let lmax = (2.0 * std::f64::consts::PI * 8000.0f64).powi(2);
            let d = solve(&h, lmax, Method::Dense).unwrap();
            let l = solve(&h, lmax, Method::Lanczos).unwrap();
            assert_eq!(
                d.lambda.len(),
                l.lambda.len(),
                "n = {n}: {:?} vs {:?}",
                d.lambda,
                l.lambda
            );
            assert!(d.lambda.len() >= 3);
            for (a, b) in d.lambda.iter().zip(&l.lambda) {
                // Dense rounding is absolute, ~ ε λ_top of the whole mesh: it leaves rigid
                // modes at up to ~1e-5 λ_max (a few Hz); elastic ones agree closely.
                if b.abs() < 1e-8 * lmax {
                    assert!(a.abs() < 1e-4 * lmax, "n = {n}: rigid {a} vs {b}");
                } else {
                    assert!((a - b).abs() <= 1e-7 * a.abs(), "n = {n}: {a} vs {b}");
                }
            }
        }
    }
}
