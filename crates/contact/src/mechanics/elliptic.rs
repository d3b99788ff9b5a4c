//! Carlson's symmetric elliptic integrals R_F and R_D (Carlson 1995, duplication
//! algorithm). The complete integrals follow exactly: `K(m) = R_F(0, 1-m, 1)` and
//! `K - E = (m/3) R_D(0, 1-m, 1)`, which keeps the Hertz ratios free of the
//! cancellation that `(K - E)/e²` suffers near the circular contact.

/// `R_F(x, y, z)`, at most one argument zero, all non-negative.
pub fn carlson_rf(x: f64, y: f64, z: f64) -> f64 {
    let (mut x, mut y, mut z) = (x, y, z);
    for _ in 0..60 {
        let a = (x + y + z) / 3.0;
        let dx = 1.0 - x / a;
        let dy = 1.0 - y / a;
        let dz = 1.0 - z / a;
        if dx.abs().max(dy.abs()).max(dz.abs()) < 1e-4 {
            // Fifth-order Taylor tail: error ~ (1e-4)^6.
            let e2 = dx * dy - dz * dz;
            let e3 = dx * dy * dz;
            return (1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0 - 3.0 * e2 * e3 / 44.0)
                / a.sqrt();
        }
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let l = sx * (sy + sz) + sy * sz;
        x = 0.25 * (x + l);
        y = 0.25 * (y + l);
        z = 0.25 * (z + l);
    }
    f64::NAN
}

/// `R_D(x, y, z)`, `x, y` non-negative (not both zero), `z > 0`.
pub fn carlson_rd(x: f64, y: f64, z: f64) -> f64 {
    let (mut x, mut y, mut z) = (x, y, z);
    let mut sum = 0.0;
    let mut fac = 1.0;
    for _ in 0..60 {
        let a = (x + y + 3.0 * z) / 5.0;
        let dx = 1.0 - x / a;
        let dy = 1.0 - y / a;
        let dz = 1.0 - z / a;
        if dx.abs().max(dy.abs()).max(dz.abs()) < 1e-4 {
            let ea = dx * dy;
            let eb = dz * dz;
            let ec = ea - eb;
            let ed = ea - 6.0 * eb;
            let ee = ed + ec + ec;
            let s = 1.0
                + ed * (-3.0 / 14.0 + 9.0 / 88.0 * ed - 4.5 / 26.0 * dz * ee)
                + dz * (ee / 6.0 + dz * (-9.0 / 22.0 * ec + dz * 3.0 / 26.0 * ea));
            return 3.0 * sum + fac * s / (a * a.sqrt());
        }
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let l = sx * (sy + sz) + sy * sz;
        sum += fac / (sz * (z + l));
        fac *= 0.25;
        x = 0.25 * (x + l);
        y = 0.25 * (y + l);
        z = 0.25 * (z + l);
    }
    f64::NAN
}

/// Complete elliptic integrals `(K(m), E(m))` of parameter `m = k²` in `[0, 1)`.
pub fn complete_ke(m: f64) -> (f64, f64) {
    let k = carlson_rf(0.0, 1.0 - m, 1.0);
    let e = k - m / 3.0 * carlson_rd(0.0, 1.0 - m, 1.0);
    (k, e)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_forms() {
        // K(0) = E(0) = π/2; K(1/2), E(1/2) from Abramowitz & Stegun table 17.1.
        let (k, e) = complete_ke(0.0);
        assert!((k - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
        assert!((e - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
        let (k, e) = complete_ke(0.5);
        assert!((k - 1.854_074_677_301_372).abs() < 1e-13);
        assert!((e - 1.350_643_881_047_675).abs() < 1e-13);
        // R_D(0, 2, 1) = 1.797_210_352_103_4 (Carlson 1995, test values).
        assert!((carlson_rd(0.0, 2.0, 1.0) - 1.797_210_352_103_388).abs() < 1e-12);
    }
}
