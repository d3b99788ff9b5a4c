//! Discrete convolution `u_I = Σ_J K(I - J) p_J` on an `nx × ny` grid by the FFT
//! (rustfft), with the kernel embedded in a `2nx × 2ny` periodic array (zero padding), so
//! that the circular convolution equals the linear one on the grid exactly (no wrap-around).
//!
//! Two real fields are transformed in one complex FFT (`z = a + i b`), and the two outputs
//! of a 2 × 2 kernel matrix are returned in one inverse FFT, so a tangential product costs
//! one forward and one inverse 2-D transform.

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::fmt;
use std::sync::Arc;

type C = Complex<f64>;

/// FFT plans and buffers for one grid size.
#[derive(Clone)]
pub struct Convolver {
    nx: usize,
    ny: usize,
    mx: usize,
    my: usize,
    fwd_x: Arc<dyn Fft<f64>>,
    inv_x: Arc<dyn Fft<f64>>,
    fwd_y: Arc<dyn Fft<f64>>,
    inv_y: Arc<dyn Fft<f64>>,
    buf: Vec<C>,
    tbuf: Vec<C>,
    scratch: Vec<C>,
}

impl fmt::Debug for Convolver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Convolver({} x {})", self.nx, self.ny)
    }
}

/// A kernel's spectrum on the padded grid.
#[derive(Clone, Debug)]
pub struct Spectrum(Vec<C>);

/// The inverse of the symmetric 2 × 2 kernel matrix `[[xx, xy], [xy, yy]]` wavenumber by
/// wavenumber (the periodic deconvolution on the padded grid), as spectra for
/// [`Convolver::apply2`]: a preconditioner (the padded inverse is not the grid's).
pub(crate) fn invert2(
    conv: &Convolver,
    xx: &Spectrum,
    xy: &Spectrum,
    yy: &Spectrum,
) -> [Spectrum; 3] {
    // stored spectra carry 1/(mx my); so must the inverse: S⁻¹ = 1/(S (mx my)²)
    let m2 = ((conv.mx * conv.my) as f64).powi(2);
    let n = xx.0.len();
    let (mut a, mut b, mut c) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    for k in 0..n {
        let (p, q, r) = (xx.0[k], xy.0[k], yy.0[k]);
        let det = (p * r - q * q) * m2;
        a.push(r / det);
        b.push(-q / det);
        c.push(p / det);
    }
    [Spectrum(a), Spectrum(b), Spectrum(c)]
}

/// The smallest `2^a 3^b ≥ n`: rustfft's fastest (AVX radix-2/3) lengths; a prime factor such
/// as 13 (104 = 8·13 for CONTACT's 52 rows) runs a scalar butterfly several times slower.
fn smooth_size(n: usize) -> usize {
    let mut best = usize::MAX;
    let mut p3 = 1usize;
    while p3 < 2 * n {
        let mut v = p3;
        while v < n {
            v *= 2;
        }
        best = best.min(v);
        p3 *= 3;
    }
    best
}

impl Convolver {
    pub fn new(nx: usize, ny: usize) -> Self {
        // ≥ 2n - 1 periodic cells hold every offset -(n-1) … n-1 without wrap-around
        let (mx, my) = (smooth_size(2 * nx - 1), smooth_size(2 * ny - 1));
        let mut planner = FftPlanner::<f64>::new();
        let fwd_x = planner.plan_fft_forward(mx);
        let inv_x = planner.plan_fft_inverse(mx);
        let fwd_y = planner.plan_fft_forward(my);
        let inv_y = planner.plan_fft_inverse(my);
        let ns = [&fwd_x, &inv_x, &fwd_y, &inv_y]
            .iter()
            .map(|f| f.get_inplace_scratch_len())
            .max()
            .unwrap_or(0);
        Self {
            nx,
            ny,
            mx,
            my,
            fwd_x,
            inv_x,
            fwd_y,
            inv_y,
            buf: vec![C::new(0.0, 0.0); mx * my],
            tbuf: vec![C::new(0.0, 0.0); mx * my],
            scratch: vec![C::new(0.0, 0.0); ns],
        }
    }

    pub fn nx(&self) -> usize {
        self.nx
    }
    pub fn ny(&self) -> usize {
        self.ny
    }

    /// Forward 2-D transform of the first `rows` rows of `buf` (the others are zero), the
    /// spectrum left **transposed** in `tbuf` (index `ix·my + iy`).
    fn forward(&mut self, rows: usize) {
        let (mx, my) = (self.mx, self.my);
        self.fwd_x
            .process_with_scratch(&mut self.buf[..rows * mx], &mut self.scratch);
        self.tbuf.fill(C::new(0.0, 0.0));
        for iy in 0..rows {
            for ix in 0..mx {
                self.tbuf[ix * my + iy] = self.buf[iy * mx + ix];
            }
        }
        self.fwd_y
            .process_with_scratch(&mut self.tbuf, &mut self.scratch);
    }

    /// Inverse of [`Self::forward`] from the transposed spectrum in `tbuf`; only the first
    /// `rows` rows of `buf` are formed.
    fn inverse(&mut self, rows: usize) {
        let (mx, my) = (self.mx, self.my);
        self.inv_y
            .process_with_scratch(&mut self.tbuf, &mut self.scratch);
        for iy in 0..rows {
            for ix in 0..mx {
                self.buf[iy * mx + ix] = self.tbuf[ix * my + iy];
            }
        }
        self.inv_x
            .process_with_scratch(&mut self.buf[..rows * mx], &mut self.scratch);
    }

    /// Spectrum of the kernel `k(dx_index, dy_index)` for offsets `-(nx-1)…nx-1`,
    /// `-(ny-1)…ny-1`.
    pub fn spectrum(&mut self, k: impl Fn(i64, i64) -> f64) -> Spectrum {
        let (mx, my) = (self.mx, self.my);
        let (nx, ny) = (self.nx as i64, self.ny as i64);
        self.buf.fill(C::new(0.0, 0.0));
        for oy in -(ny - 1)..ny {
            let iy = oy.rem_euclid(my as i64) as usize;
            for ox in -(nx - 1)..nx {
                let ix = ox.rem_euclid(mx as i64) as usize;
                self.buf[iy * mx + ix] = C::new(k(ox, oy), 0.0);
            }
        }
        self.forward(my);
        // the inverse transform is unnormalised: fold 1/(mx·my) into the kernel
        let s = 1.0 / (mx * my) as f64;
        Spectrum(self.tbuf.iter().map(|c| c * s).collect())
    }

    fn load(&mut self, a: &[f64], b: Option<&[f64]>) {
        let (nx, ny, mx) = (self.nx, self.ny, self.mx);
        self.buf[..ny * mx].fill(C::new(0.0, 0.0));
        for iy in 0..ny {
            for ix in 0..nx {
                let i = iy * nx + ix;
                self.buf[iy * mx + ix] = C::new(a[i], b.map_or(0.0, |b| b[i]));
            }
        }
    }

    /// `out = K * p` (one real kernel, one real field).
    pub fn apply(&mut self, k: &Spectrum, p: &[f64], out: &mut [f64]) {
        self.load(p, None);
        self.forward(self.ny);
        for (z, kk) in self.tbuf.iter_mut().zip(&k.0) {
            *z *= kk;
        }
        self.inverse(self.ny);
        let (nx, ny, mx) = (self.nx, self.ny, self.mx);
        for iy in 0..ny {
            for ix in 0..nx {
                out[iy * nx + ix] = self.buf[iy * mx + ix].re;
            }
        }
    }

    /// `[ox, oy] = [[Kxx, Kxy], [Kyx, Kyy]] * [px, py]` for real kernels.
    #[allow(clippy::too_many_arguments)]
    pub fn apply2(
        &mut self,
        kxx: &Spectrum,
        kxy: &Spectrum,
        kyx: &Spectrum,
        kyy: &Spectrum,
        px: &[f64],
        py: &[f64],
        ox: &mut [f64],
        oy: &mut [f64],
    ) {
        self.load(px, Some(py));
        self.forward(self.ny);
        let (mx, my) = (self.mx, self.my);
        // split Z = P + iQ: P_k = (Z_k + conj Z_-k)/2, Q_k = (Z_k - conj Z_-k)/(2i); the
        // spectra are transposed (index ix·my + iy). Each pair (k, -k) is formed once.
        let half = C::new(0.5, 0.0);
        let mhalf_i = C::new(0.0, -0.5);
        let i1 = C::new(0.0, 1.0);
        for ix in 0..mx {
            let jx = (mx - ix) % mx;
            for iy in 0..my {
                let jy = (my - iy) % my;
                let a = ix * my + iy;
                let b = jx * my + jy;
                if b < a {
                    continue;
                }
                let (za, zb) = (self.tbuf[a], self.tbuf[b]);
                let pa = (za + zb.conj()) * half;
                let qa = (za - zb.conj()) * mhalf_i;
                let sa = kxx.0[a] * pa + kxy.0[a] * qa + i1 * (kyx.0[a] * pa + kyy.0[a] * qa);
                if b != a {
                    let pb = pa.conj();
                    let qb = qa.conj();
                    let sb = kxx.0[b] * pb + kxy.0[b] * qb + i1 * (kyx.0[b] * pb + kyy.0[b] * qb);
                    self.tbuf[b] = sb;
                }
                self.tbuf[a] = sa;
            }
        }
        self.inverse(self.ny);
        let nx = self.nx;
        for iy in 0..self.ny {
            for ix in 0..nx {
                let z = self.buf[iy * mx + ix];
                ox[iy * nx + ix] = z.re;
                oy[iy * nx + ix] = z.im;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn direct(k: &dyn Fn(i64, i64) -> f64, nx: usize, ny: usize, p: &[f64]) -> Vec<f64> {
        let mut u = vec![0.0; nx * ny];
        for iy in 0..ny {
            for ix in 0..nx {
                for jy in 0..ny {
                    for jx in 0..nx {
                        u[iy * nx + ix] +=
                            k(ix as i64 - jx as i64, iy as i64 - jy as i64) * p[jy * nx + jx];
                    }
                }
            }
        }
        u
    }

    #[test]
    fn smooth_sizes() {
        assert_eq!(smooth_size(131), 144);
        assert_eq!(smooth_size(103), 108);
        assert_eq!(smooth_size(13), 16);
        assert_eq!(smooth_size(3), 3);
    }

    #[test]
    fn fft_equals_direct_sum() {
        let (nx, ny) = (7, 5);
        let ka =
            |x: i64, y: i64| 1.0 / (1.0 + (x * x) as f64 + 2.0 * (y * y) as f64) + 0.1 * x as f64;
        let kb = |x: i64, y: i64| (x * y) as f64 / (1.0 + (x * x + y * y) as f64);
        let kc = |x: i64, y: i64| 0.3 / (2.0 + (x - 1).abs() as f64 + y.abs() as f64);
        let px: Vec<f64> = (0..nx * ny).map(|i| ((i * 7) % 11) as f64 - 5.0).collect();
        let py: Vec<f64> = (0..nx * ny).map(|i| ((i * 3) % 5) as f64 * 0.5).collect();
        let mut c = Convolver::new(nx, ny);
        let (sa, sb, sc) = (c.spectrum(ka), c.spectrum(kb), c.spectrum(kc));
        let mut u = vec![0.0; nx * ny];
        c.apply(&sa, &px, &mut u);
        let want = direct(&ka, nx, ny, &px);
        for i in 0..nx * ny {
            assert!((u[i] - want[i]).abs() < 1e-12, "{i}");
        }
        let (mut ox, mut oy) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
        c.apply2(&sa, &sb, &sb, &sc, &px, &py, &mut ox, &mut oy);
        let (a1, b1) = (direct(&ka, nx, ny, &px), direct(&kb, nx, ny, &py));
        let (b2, c2) = (direct(&kb, nx, ny, &px), direct(&kc, nx, ny, &py));
        for i in 0..nx * ny {
            assert!((ox[i] - a1[i] - b1[i]).abs() < 1e-12);
            assert!((oy[i] - b2[i] - c2[i]).abs() < 1e-12);
        }
    }
}
