//! Eigenvalues with faer, with the workspace allocated once and reused (one per thread).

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
        .map_err(|e| Error::Convergence {
            what: "complex eigenvalue solver".into(),
            iterations: 0,
            residual: f64::NAN,
            detail: format!("{e:?}"),
        })?;
        for (k, o) in out.iter_mut().enumerate().take(n) {
            *o = self.s[k];
        }
        Ok(())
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
        .map_err(|e| Error::Convergence {
            what: "real eigenvalue solver (closed-loop poles)".into(),
            iterations: 0,
            residual: f64::NAN,
            detail: format!("{e:?}"),
        })?;
        Ok((0..self.n)
            .map(|k| C64::new(self.re[k], self.im[k]))
            .collect())
    }
}
