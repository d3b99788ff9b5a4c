//! Eigenvalues with faer, with the workspace allocated once and reused (one per thread).
//!
//! Every result is checked against two invariants, `Σλ = tr A` and `Σλ² = tr A²`: faer 0.24.4's
//! real non-symmetric solver (also `Mat::eigenvalues`) returns `Ok` with all eigenvalues zero
//! for some small matrices (a 4×4 closed-loop state matrix of a degenerate mode pair; which ones
//! flips with the last bits of an entry). The real solver then falls back to the complex one;
//! a result that still fails is a `Convergence` error, never silent zeros.

use contact::{Error, Result};
use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{Mat, Par, c64};
use num_complex::Complex64 as C64;

/// Complex `n × n` eigenvalue solver with its scratch.
pub struct ComplexEig {
    n: usize,
    a: Mat<c64>,
    s: Diag<c64>,
    mem: MemBuffer,
}

impl ComplexEig {
    pub fn new(n: usize) -> Self {
        let req = evd::evd_scratch::<c64>(
            n,
            ComputeEigenvectors::No,
            ComputeEigenvectors::No,
            Par::Seq,
            Default::default(),
        );
        Self {
            n,
            a: Mat::zeros(n, n),
            s: Diag::zeros(n),
            mem: MemBuffer::new(req),
        }
    }

    pub fn dim(&self) -> usize {
        self.n
    }

    /// Eigenvalues of the row-major matrix `m` into `out`.
    pub fn eigenvalues(&mut self, m: &[C64], out: &mut [C64]) -> Result<()> {
        let n = self.n;
        for i in 0..n {
            for j in 0..n {
                self.a[(i, j)] = m[i * n + j];
            }
        }
        evd::evd_cplx(
            self.a.as_ref(),
            self.s.as_mut(),
            None,
            None,
            Par::Seq,
            MemStack::new(&mut self.mem),
            Default::default(),
        )
        .map_err(|e| failed("complex eigenvalue solver", e))?;
        for (k, o) in out.iter_mut().enumerate().take(n) {
            *o = self.s[k];
        }
        consistent(
            n,
            |i, j| m[i * n + j],
            &out[..n],
            "complex eigenvalue solver",
        )
    }
}

/// faer's own failure report as a `Convergence` error.
fn failed(what: &str, e: impl std::fmt::Debug) -> Error {
    Error::Convergence {
        what: what.into(),
        iterations: 0,
        residual: f64::NAN,
        detail: format!("{e:?}"),
    }
}

/// Checks `Σλ = tr A` and `Σλ² = tr A²` to round-off (backward error ~ ε‖A‖ per eigenvalue,
/// so the tolerances are 1e-9·n·‖A‖_F and 1e-9·n·‖A‖_F²).
fn consistent(n: usize, a: impl Fn(usize, usize) -> C64, lam: &[C64], what: &str) -> Result<()> {
    let (mut tr, mut tr2, mut fro) = (C64::new(0.0, 0.0), C64::new(0.0, 0.0), 0.0);
    for i in 0..n {
        tr += a(i, i);
        for j in 0..n {
            tr2 += a(i, j) * a(j, i);
            fro += a(i, j).norm_sqr();
        }
    }
    let sum: C64 = lam.iter().sum();
    let sum2: C64 = lam.iter().map(|l| l * l).sum();
    let (e1, e2) = ((sum - tr).norm(), (sum2 - tr2).norm());
    let tol = 1e-9 * n as f64;
    if e1 <= tol * fro.sqrt() && e2 <= tol * fro {
        Ok(())
    } else {
        Err(Error::Convergence {
            what: what.into(),
            iterations: 0,
            residual: e2 / fro.max(f64::MIN_POSITIVE),
            detail: format!(
                "eigenvalues fail Σλ = tr A (error {e1:.3e}) or Σλ² = tr A² (error {e2:.3e})"
            ),
        })
    }
}

/// Real non-symmetric `n × n` eigenvalue solver with its scratch.
pub struct RealEig {
    n: usize,
    a: Mat<f64>,
    re: Diag<f64>,
    im: Diag<f64>,
    mem: MemBuffer,
}

impl RealEig {
    pub fn new(n: usize) -> Self {
        let req = evd::evd_scratch::<f64>(
            n,
            ComputeEigenvectors::No,
            ComputeEigenvectors::No,
            Par::Seq,
            Default::default(),
        );
        Self {
            n,
            a: Mat::zeros(n, n),
            re: Diag::zeros(n),
            im: Diag::zeros(n),
            mem: MemBuffer::new(req),
        }
    }

    /// Mutable access to the matrix to decompose.
    pub fn matrix(&mut self) -> &mut Mat<f64> {
        &mut self.a
    }

    /// Eigenvalues of [`Self::matrix`] (which is overwritten only on the faer side copy).
    pub fn eigenvalues(&mut self) -> Result<Vec<C64>> {
        evd::evd_real(
            self.a.as_ref(),
            self.re.as_mut(),
            self.im.as_mut(),
            None,
            None,
            Par::Seq,
            MemStack::new(&mut self.mem),
            Default::default(),
        )
        .map_err(|e| failed("real eigenvalue solver (closed-loop poles)", e))?;
        let n = self.n;
        let lam: Vec<C64> = (0..n).map(|k| C64::new(self.re[k], self.im[k])).collect();
        let a = &self.a;
        if consistent(
            n,
            |i, j| C64::from(a[(i, j)]),
            &lam,
            "real eigenvalue solver",
        )
        .is_ok()
        {
            return Ok(lam);
        }
        // faer's real solver gave an inconsistent answer (see the module note): complex solver.
        let flat: Vec<C64> = (0..n * n).map(|k| C64::from(a[(k / n, k % n)])).collect();
        let mut out = vec![C64::new(0.0, 0.0); n];
        ComplexEig::new(n).eigenvalues(&flat, &mut out)?;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 4×4 closed-loop state matrix (bit-exact) on which faer 0.24.4's real solver returns
    /// `Ok` with four zero eigenvalues: a degenerate pair at 1121 Hz, ζ = 6.0136e-4, whose exact
    /// eigenvalues follow from `s² + (2ζω − μ_k) s + ω² = 0` for the two eigenvalues μ_k of
    /// the 2×2 velocity block (tests/degenerate_pair.rs).
    #[test]
    fn real_solver_zero_result_is_caught_and_recovered() {
        let bits: [[u64; 4]; 4] = [
            [0, 0, 4607182418800017408, 0],
            [0, 0, 0, 4607182418800017408],
            [
                13945299414796599232,
                0,
                13861039077674770259,
                4642318969300041807,
            ],
            [
                0,
                13945299414796599232,
                4642318969300041807,
                13861637896325435105,
            ],
        ];
        let mut e = RealEig::new(4);
        for (i, row) in bits.iter().enumerate() {
            for (j, &b) in row.iter().enumerate() {
                e.matrix()[(i, j)] = f64::from_bits(b);
            }
        }
        let m = |i: usize, j: usize| f64::from_bits(bits[i][j]);
        let lam = e.eigenvalues().unwrap();
        // Closed form: block [[c00, c01], [c01, c11]] (c = velocity block), ω² = −m(2, 0).
        let (c00, c01, c11, w2) = (m(2, 2), m(2, 3), m(3, 3), -m(2, 0));
        let mid = 0.5 * (c00 + c11);
        let rad = (0.25 * (c00 - c11).powi(2) + c01 * c01).sqrt();
        for mu in [mid + rad, mid - rad] {
            // s² − μ s + ω² = 0 (the block already holds −2ζω on its diagonal)
            let s = C64::new(mu / 2.0, (w2 - mu * mu / 4.0).sqrt());
            let best = lam
                .iter()
                .map(|l| (l - s).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(best < 1e-9 * s.norm(), "{s} not in {lam:?}");
        }
    }
}
