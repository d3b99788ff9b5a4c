//! Analytic S1002 wheel profile (EN 13715 / UIC 510-2, the 8-section definition).
//!
//! The standard defines `F(S)` in millimetres with `S` the lateral coordinate from the
//! tread datum, negative towards the flange, and `F` the radius increase: exactly the
//! wheel convention of [`crate::frames`], so `y = S / 1000`, `height = F / 1000`.

/// Section bounds (mm), from the flange back (-70) to the field side (+60).
const BOUNDS: [f64; 9] = [
    -70.0,
    -62.764705882,
    -49.662510381,
    -39.764473993,
    -38.426669071,
    -35.0,
    -26.0,
    32.15796,
    60.0,
];

/// Section B polynomial, coefficients of S^0..S^8 with the standard's signs applied.
const B: [f64; 9] = [
    0.0,
    -3.358537058e-02,
    1.565681624e-03,
    -2.810427944e-05,
    5.844240864e-08,
    -1.562379023e-08,
    5.309217349e-15,
    -5.957839843e-12,
    2.646656573e-13,
];
/// Section C polynomial, S^0..S^7 (all terms negative in the standard).
const C: [f64; 8] = [
    -4.320221063e+03,
    -1.038384026e+03,
    -1.065501873e+02,
    -6.051367875,
    -2.054332446e-01,
    -4.169739389e-03,
    -4.687195829e-05,
    -2.252755540e-07,
];

/// Lateral domain of the analytic profile (m).
pub const DOMAIN: (f64, f64) = (-0.070, 0.060);

/// Polynomial value, first and second derivative (Horner).
fn poly(c: &[f64], s: f64) -> (f64, f64, f64) {
    let (mut p, mut dp, mut ddp) = (0.0, 0.0, 0.0);
    for &a in c.iter().rev() {
        ddp = ddp * s + 2.0 * dp;
        dp = dp * s + p;
        p = p * s + a;
    }
    (p, dp, ddp)
}

/// Circle arc `a + sign * sqrt(r^2 - (s + c)^2)` and its derivatives.
fn arc(a: f64, r: f64, c: f64, sign: f64, s: f64) -> (f64, f64, f64) {
    let d = s + c;
    let q = (r * r - d * d).max(0.0).sqrt();
    // At the very end of the flange-back arc the tangent is vertical: slopes become infinite.
    let f = a + sign * q;
    let df = -sign * d / q;
    let ddf = -sign * r * r / (q * q * q);
    (f, df, ddf)
}

/// `(height, slope, d2height/dy2)` in SI at `y` (m), or `None` outside [`DOMAIN`].
pub fn eval(y: f64) -> Option<(f64, f64, f64)> {
    let s = y * 1e3;
    if !(BOUNDS[0]..=BOUNDS[8]).contains(&s) {
        return None;
    }
    let (f, df, ddf) = if s < BOUNDS[1] {
        arc(9.519259302, 20.5, 49.5, 1.0, s) // H: flange back
    } else if s < BOUNDS[2] {
        arc(16.0, 12.0, 55.0, 1.0, s) // G: flange tip
    } else if s < BOUNDS[3] {
        arc(8.834924130, 20.0, 58.558326413, 1.0, s) // F: flange face
    } else if s < BOUNDS[4] {
        (-93.576667419 - 2.747477419 * s, -2.747477419, 0.0) // E: the 70° flank
    } else if s < BOUNDS[5] {
        arc(16.446, 13.0, 26.210665, -1.0, s) // D: flange root
    } else if s < BOUNDS[6] {
        poly(&C, s) // C: throat
    } else if s < BOUNDS[7] {
        poly(&B, s) // B: tread
    } else {
        (1.364323640 - 0.066666667 * s, -0.066666667, 0.0) // A: 1:15 chamfer
    };
    Some((f * 1e-3, df, ddf * 1e3))
}

/// Section boundaries in metres (for tests and sampling).
pub fn section_bounds() -> [f64; 9] {
    BOUNDS.map(|b| b * 1e-3)
}
