//! Restarted GMRES with right preconditioning (Saad & Schultz 1986; modified Gram–Schmidt,
//! Givens rotations), for the Newton steps of the tangential solver.

/// A linear operator with a (right) preconditioner.
pub trait Operator {
    /// `y = J x`.
    fn apply(&mut self, x: &[f64], y: &mut [f64]);
    /// `y ≈ J⁻¹ x`.
    fn precondition(&mut self, x: &[f64], y: &mut [f64]);
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Krylov vectors kept between solves (grown on demand, so a short solve touches little
/// memory).
#[derive(Debug, Default, Clone)]
pub struct GmresWork {
    v: Vec<Vec<f64>>,
    z: Vec<Vec<f64>>,
    w: Vec<f64>,
    r: Vec<f64>,
}

/// Solve `J x = b` from `x = 0` until `‖b - J x‖ ≤ rtol ‖b‖` or `max_iter` products.
/// Returns `(products, relative residual)`.
pub fn gmres<O: Operator>(
    op: &mut O,
    b: &[f64],
    x: &mut [f64],
    restart: usize,
    max_iter: usize,
    rtol: f64,
    work: &mut GmresWork,
) -> (usize, f64) {
    let n = b.len();
    x.iter_mut().for_each(|v| *v = 0.0);
    let bn = dot(b, b).sqrt();
    if bn == 0.0 {
        return (0, 0.0);
    }
    let m = restart.max(1);
    if work.v.first().is_some_and(|v| v.len() != n) {
        *work = GmresWork::default();
    }
    work.w.resize(n, 0.0);
    work.r.clear();
    work.r.extend_from_slice(b);
    let GmresWork { v, z, w, r } = work;
    let mut h = vec![vec![0.0; m]; m + 1];
    let (mut cs, mut sn, mut g) = (vec![0.0; m], vec![0.0; m], vec![0.0; m + 1]);
    let mut total = 0;
    let mut rel;
    loop {
        let beta = dot(r, r).sqrt();
        rel = beta / bn;
        if rel <= rtol || total >= max_iter {
            return (total, rel);
        }
        if v.is_empty() {
            v.push(vec![0.0; n]);
        }
        for (vi, ri) in v[0].iter_mut().zip(r.iter()) {
            *vi = ri / beta;
        }
        g.iter_mut().for_each(|x| *x = 0.0);
        g[0] = beta;
        let mut k_used = 0;
        for k in 0..m {
            while v.len() <= k + 1 {
                v.push(vec![0.0; n]);
            }
            while z.len() <= k {
                z.push(vec![0.0; n]);
            }
            op.precondition(&v[k], &mut z[k]);
            op.apply(&z[k], w);
            total += 1;
            for i in 0..=k {
                let hik = dot(w, &v[i]);
                h[i][k] = hik;
                for (wj, vj) in w.iter_mut().zip(&v[i]) {
                    *wj -= hik * vj;
                }
            }
            let hn = dot(w, w).sqrt();
            h[k + 1][k] = hn;
            if hn > 0.0 {
                for (vj, wj) in v[k + 1].iter_mut().zip(w.iter()) {
                    *vj = wj / hn;
                }
            }
            for i in 0..k {
                let t = cs[i] * h[i][k] + sn[i] * h[i + 1][k];
                h[i + 1][k] = -sn[i] * h[i][k] + cs[i] * h[i + 1][k];
                h[i][k] = t;
            }
            let den = h[k][k].hypot(h[k + 1][k]);
            let (c, s) = if den > 0.0 {
                (h[k][k] / den, h[k + 1][k] / den)
            } else {
                (1.0, 0.0)
            };
            cs[k] = c;
            sn[k] = s;
            h[k][k] = den;
            h[k + 1][k] = 0.0;
            g[k + 1] = -s * g[k];
            g[k] *= c;
            k_used = k + 1;
            rel = g[k + 1].abs() / bn;
            if rel <= rtol || total >= max_iter || hn == 0.0 {
                break;
            }
        }
        // y = H⁻¹ g, x += Z y
        let mut y = vec![0.0; k_used];
        for i in (0..k_used).rev() {
            let mut s = g[i];
            for j in i + 1..k_used {
                s -= h[i][j] * y[j];
            }
            y[i] = if h[i][i] != 0.0 { s / h[i][i] } else { 0.0 };
        }
        for (j, yj) in y.iter().enumerate() {
            for (xi, zi) in x.iter_mut().zip(&z[j]) {
                *xi += yj * zi;
            }
        }
        if rel <= rtol || total >= max_iter {
            return (total, rel);
        }
        op.apply(x, w);
        for i in 0..n {
            r[i] = b[i] - w[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Tri;
    impl Operator for Tri {
        fn apply(&mut self, x: &[f64], y: &mut [f64]) {
            let n = x.len();
            for i in 0..n {
                y[i] = 3.0 * x[i] - if i > 0 { 2.0 * x[i - 1] } else { 0.0 }
                    + if i + 1 < n { 0.5 * x[i + 1] } else { 0.0 };
            }
        }
        fn precondition(&mut self, x: &[f64], y: &mut [f64]) {
            y.copy_from_slice(x);
        }
    }

    #[test]
    fn solves_a_nonsymmetric_system() {
        let n = 40;
        let b: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let mut x = vec![0.0; n];
        let (_, rel) = gmres(
            &mut Tri,
            &b,
            &mut x,
            10,
            400,
            1e-12,
            &mut GmresWork::default(),
        );
        assert!(rel < 1e-12);
        let mut y = vec![0.0; n];
        Tri.apply(&x, &mut y);
        for i in 0..n {
            assert!((y[i] - b[i]).abs() < 1e-10);
        }
    }
}
