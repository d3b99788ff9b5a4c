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
    /// Second spectrum buffer of [`Convolver::apply_complex`] (allocated on first use).
    tbuf2: Vec<C>,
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

impl Spectrum {
    /// `a + c b` of two spectra of the same grid.
    pub(crate) fn combine(a: &Spectrum, b: &Spectrum, c: f64) -> Spectrum {
        Spectrum(a.0.iter().zip(&b.0).map(|(x, y)| x + y * c).collect())
    }

    /// `c a`.
    pub(crate) fn scaled(a: &Spectrum, c: f64) -> Spectrum {
        Spectrum(a.0.iter().map(|x| x * c).collect())
    }
}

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
            tbuf2: Vec::new(),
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

impl Convolver {
    /// A complex 2-vector field `v = (vr_x + i vi_x, vr_y + i vi_y)` convolved with the complex
    /// symmetric kernel matrix `P + iQ` (`P`, `Q` real kernels `[xx, xy, yy]`):
    /// `re = P vr − Q vi`, `im = P vi + Q vr`, in two forward and two inverse transforms
    /// (half of four [`Convolver::apply2`]).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn apply_complex(
        &mut self,
        p: [&Spectrum; 3],
        q: [&Spectrum; 3],
        vr: [&[f64]; 2],
        vi: [&[f64]; 2],
        re: [&mut [f64]; 2],
        im: [&mut [f64]; 2],
    ) {
        let (mx, my) = (self.mx, self.my);
        self.load(vr[0], Some(vr[1]));
        self.forward(self.ny);
        if self.tbuf2.len() != mx * my {
            self.tbuf2 = vec![C::new(0.0, 0.0); mx * my];
        }
        std::mem::swap(&mut self.tbuf, &mut self.tbuf2); // tbuf2 = Z(vr)
        self.load(vi[0], Some(vi[1]));
        self.forward(self.ny); // tbuf = Z(vi)
        let half = C::new(0.5, 0.0);
        let mhalf_i = C::new(0.0, -0.5);
        let i1 = C::new(0.0, 1.0);
        let [pxx, pxy, pyy] = p;
        let [qxx, qxy, qyy] = q;
        // the outputs at k from the fields' parts at k: (re, im) packed as re_x + i re_y, …
        let out = |k: usize, xr: C, yr: C, xi: C, yi: C| -> (C, C) {
            let rx = pxx.0[k] * xr + pxy.0[k] * yr - qxx.0[k] * xi - qxy.0[k] * yi;
            let ry = pxy.0[k] * xr + pyy.0[k] * yr - qxy.0[k] * xi - qyy.0[k] * yi;
            let ix = pxx.0[k] * xi + pxy.0[k] * yi + qxx.0[k] * xr + qxy.0[k] * yr;
            let iy = pxy.0[k] * xi + pyy.0[k] * yi + qxy.0[k] * xr + qyy.0[k] * yr;
            (rx + i1 * ry, ix + i1 * iy)
        };
        for ix in 0..mx {
            let jx = (mx - ix) % mx;
            for iy in 0..my {
                let jy = (my - iy) % my;
                let a = ix * my + iy;
                let b = jx * my + jy;
                if b < a {
                    continue;
                }
                let (za, zb) = (self.tbuf2[a], self.tbuf2[b]);
                let (xr, yr) = ((za + zb.conj()) * half, (za - zb.conj()) * mhalf_i);
                let (wa, wb) = (self.tbuf[a], self.tbuf[b]);
                let (xi, yi) = ((wa + wb.conj()) * half, (wa - wb.conj()) * mhalf_i);
                let (ra, ia) = out(a, xr, yr, xi, yi);
                if b != a {
                    let (rb, ib) = out(b, xr.conj(), yr.conj(), xi.conj(), yi.conj());
                    self.tbuf2[b] = rb;
                    self.tbuf[b] = ib;
                }
                self.tbuf2[a] = ra;
                self.tbuf[a] = ia;
            }
        }
        let nx = self.nx;
        let [imx, imy] = im;
        self.inverse(self.ny);
        for iy in 0..self.ny {
            for ix in 0..nx {
                let z = self.buf[iy * mx + ix];
                imx[iy * nx + ix] = z.re;
                imy[iy * nx + ix] = z.im;
            }
        }
        std::mem::swap(&mut self.tbuf, &mut self.tbuf2);
        let [rex, rey] = re;
        self.inverse(self.ny);
        for iy in 0..self.ny {
            for ix in 0..nx {
                let z = self.buf[iy * mx + ix];
                rex[iy * nx + ix] = z.re;
                rey[iy * nx + ix] = z.im;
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
    fn complex_kernel_product_equals_four_real_ones() {
        let (nx, ny) = (6, 5);
        let k = |s: f64| {
            move |x: i64, y: i64| {
                s / (1.0 + (x * x) as f64 + 2.0 * (y * y) as f64) + 0.1 * s * x as f64
            }
        };
        let kxy = |x: i64, y: i64| (x * y) as f64 / (1.0 + (x * x + y * y) as f64);
        let mut c = Convolver::new(nx, ny);
        let (pxx, pxy, pyy) = (c.spectrum(k(1.0)), c.spectrum(kxy), c.spectrum(k(0.7)));
        let (qxx, qxy, qyy) = (
            c.spectrum(k(0.3)),
            c.spectrum(|x, y| 0.5 * kxy(x, y)),
            c.spectrum(k(-0.4)),
        );
        let n = nx * ny;
        let f = |a: usize, b: usize| -> Vec<f64> {
            (0..n).map(|i| ((i * a) % b) as f64 - 2.0).collect()
        };
        let (vrx, vry, vix, viy) = (f(7, 11), f(3, 5), f(5, 7), f(2, 9));
        let mut o = vec![vec![0.0; n]; 4];
        {
            let (a, b) = o.split_at_mut(2);
            let (r0, r1) = a.split_at_mut(1);
            let (i0, i1) = b.split_at_mut(1);
            c.apply_complex(
                [&pxx, &pxy, &pyy],
                [&qxx, &qxy, &qyy],
                [&vrx, &vry],
                [&vix, &viy],
                [&mut r0[0], &mut r1[0]],
                [&mut i0[0], &mut i1[0]],
            );
        }
        let mut t = vec![vec![0.0; n]; 8];
        let (a, b) = t.split_at_mut(4);
        let [t0, t1, t2, t3] = a else { unreachable!() };
        let [t4, t5, t6, t7] = b else { unreachable!() };
        c.apply2(&pxx, &pxy, &pxy, &pyy, &vrx, &vry, t0, t1); // P vr
        c.apply2(&qxx, &qxy, &qxy, &qyy, &vix, &viy, t2, t3); // Q vi
        c.apply2(&pxx, &pxy, &pxy, &pyy, &vix, &viy, t4, t5); // P vi
        c.apply2(&qxx, &qxy, &qxy, &qyy, &vrx, &vry, t6, t7); // Q vr
        for i in 0..n {
            assert!((o[0][i] - (t[0][i] - t[2][i])).abs() < 1e-12);
            assert!((o[1][i] - (t[1][i] - t[3][i])).abs() < 1e-12);
            assert!((o[2][i] - (t[4][i] + t[6][i])).abs() < 1e-12);
            assert!((o[3][i] - (t[5][i] + t[7][i])).abs() < 1e-12);
        }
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
