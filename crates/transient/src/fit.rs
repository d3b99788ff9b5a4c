//! Beam and table rails as modal rails: a passive modal fit of their point mobility.
//!
//! The infinite beam's mobility has a continuous spectrum (its support resonances are broad
//! and above them the free-rail mobility falls as ω^{-1/2} at −45°), so it is represented by
//! a fixed set of overlapping damped modes, `Y(ω) ≈ Σ_k iω r_k / (ω_k² − ω² + 2iζω_kω)`:
//! [`PER_DECADE`] pole frequencies log-spaced from a quarter of the band's lowest frequency to
//! four times its highest, each with the damping ratios [`ZETAS`]. The residues `r_k = ψ_k²` are fitted
//! non-negative (a passive rail: no mode with negative mass), by coordinate descent on the
//! normal equations of the relative error at 400 log-spaced frequencies over the band.
//! Lateral (y) and vertical (z) are fitted separately (the beam rails have no cross mobility,
//! nor longitudinal or spin mobility; a table rail's cross terms are dropped). The fit error
//! is the largest (and the RMS) relative error over the band on a grid 4× denser than the fit's.

use contact::{Error, Result};
use num_complex::Complex64 as C64;
use stability::rail::Rail;
use stability::wheel::WheelModes;
use std::f64::consts::TAU;

/// Pole frequencies per decade and the damping ratios each carries (three widths: sharp
/// support resonances and the smooth free-rail mobility both need representing; chosen by
/// the error of the UIC60 beams over 50 Hz–10 kHz: 16/decade with ζ = 0.1 alone erred 11–12 %).
pub const PER_DECADE: f64 = 24.0;
pub const ZETAS: [f64; 3] = [0.04, 0.15, 0.5];

/// A fitted rail and its largest relative mobility error over the band (per direction y, z).
#[derive(Debug, Clone)]
pub struct RailFit {
    pub rail: Rail,
    pub error: [f64; 2],
    /// RMS relative error over the band (y, z).
    pub rms: [f64; 2],
    pub band: (f64, f64),
}

fn term(w: f64, wk: f64, z: f64) -> C64 {
    C64::new(0.0, w) / C64::new(wk * wk - w * w, 2.0 * z * wk * w)
}

/// Fit `rail` (beam or table) over `[f_min, f_max]` (Hz).
pub fn modal_fit(rail: &Rail, f_min: f64, f_max: f64) -> Result<RailFit> {
    modal_fit_monitored(rail, f_min, f_max, &mut |_| true)
}

/// Fits already made in this process (rail, band): a fit is a pure function of them and
/// costs seconds (2000 track mobilities), while a study simulates one rail many times.
type Remembered = Vec<(Rail, (f64, f64), RailFit)>;
static FITS: std::sync::Mutex<Remembered> = std::sync::Mutex::new(Vec::new());
const FITS_KEPT: usize = 8;

/// [`modal_fit`], remembered per (rail, band), calling `monitor(fraction done)` after each
/// mobility evaluation and every 100 NNLS sweeps; `false` stops the fit with
/// [`squeal_core::Interrupt::error`].
pub fn modal_fit_monitored(
    rail: &Rail,
    f_min: f64,
    f_max: f64,
    monitor: &mut dyn FnMut(f64) -> bool,
) -> Result<RailFit> {
    let lock = || FITS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, _, fit)) = lock()
        .iter()
        .find(|(r, b, _)| r == rail && *b == (f_min, f_max))
    {
        return Ok(fit.clone());
    }
    let fit = fit_impl(rail, f_min, f_max, PER_DECADE, &ZETAS, monitor)?;
    let mut fits = lock();
    if fits.len() >= FITS_KEPT {
        fits.remove(0);
    }
    fits.push((rail.clone(), (f_min, f_max), fit.clone()));
    Ok(fit)
}

/// [`modal_fit`] with `per_decade` poles per decade, each with every damping in `zetas`.
pub fn modal_fit_with(
    rail: &Rail,
    f_min: f64,
    f_max: f64,
    per_decade: f64,
    zetas: &[f64],
) -> Result<RailFit> {
    fit_impl(rail, f_min, f_max, per_decade, zetas, &mut |_| true)
}

fn fit_impl(
    rail: &Rail,
    f_min: f64,
    f_max: f64,
    per_decade: f64,
    zetas: &[f64],
    monitor: &mut dyn FnMut(f64) -> bool,
) -> Result<RailFit> {
    if !(f_min > 0.0 && f_max > f_min && f_max.is_finite()) {
        return Err(Error::input(
            "f_max",
            format!("band must satisfy 0 < f_min < f_max, got {f_min}, {f_max}"),
        ));
    }
    let (lo, hi) = (f_min / 4.0, f_max * 4.0);
    let nk = ((hi / lo).log10() * per_decade).ceil() as usize + 1;
    let poles: Vec<(f64, f64)> = (0..nk)
        .flat_map(|k| {
            let w = TAU * lo * (hi / lo).powf(k as f64 / (nk - 1) as f64);
            zetas.iter().map(move |&z| (w, z))
        })
        .collect();
    let grid = |n: usize| -> Vec<f64> {
        (0..n)
            .map(|i| f_min * (f_max / f_min).powf(i as f64 / (n - 1) as f64))
            .collect()
    };
    let (fit_f, check_f) = (grid(400), grid(1600));
    let stopped = || squeal_core::Interrupt::error("rail modal fit");
    let total = (fit_f.len() + check_f.len()) as f64;
    let mut done = 0.0;
    let mut target = |f: &[f64]| -> Result<Vec<[C64; 2]>> {
        f.iter()
            .map(|&x| {
                let m = rail.track_mobility(x);
                done += 1.0;
                if !monitor(done / total) {
                    return Err(stopped());
                }
                Ok([m[1][1], m[2][2]])
            })
            .collect()
    };
    let (y_fit, y_check) = (target(&fit_f)?, target(&check_f)?);
    let mut freq = Vec::new();
    let mut zeta = Vec::new();
    let mut shapes = Vec::new();
    let mut error = [0.0; 2];
    let mut rms = [0.0; 2];
    for d in 0..2 {
        let r = nnls_fit(
            &fit_f,
            &y_fit.iter().map(|y| y[d]).collect::<Vec<_>>(),
            &poles,
            &mut || monitor(1.0),
        )
        .ok_or_else(stopped)?;
        // error on the denser grid
        let mut e: f64 = 0.0;
        let mut sq = 0.0;
        for (x, y) in check_f.iter().zip(&y_check) {
            let w = TAU * x;
            let model: C64 = poles
                .iter()
                .zip(&r)
                .map(|(&(wk, z), &rk)| term(w, wk, z) * rk)
                .sum();
            let rel = (model - y[d]).norm() / y[d].norm().max(f64::MIN_POSITIVE);
            e = e.max(rel);
            sq += rel * rel;
        }
        error[d] = e;
        rms[d] = (sq / check_f.len() as f64).sqrt();
        for (k, &rk) in r.iter().enumerate() {
            if rk > 0.0 {
                freq.push(poles[k].0 / TAU);
                zeta.push(poles[k].1);
                let s = rk.sqrt();
                shapes.extend(if d == 0 {
                    [0.0, s, 0.0, 0.0]
                } else {
                    [0.0, 0.0, s, 0.0]
                });
            }
        }
    }
    let modes = WheelModes::new(freq, zeta, 1, shapes)?;
    Ok(RailFit {
        rail: Rail::Modal(modes),
        error,
        rms,
        band: (f_min, f_max),
    })
}

/// Non-negative least squares of the relative error: coordinate descent on `AᵀA r = Aᵀb`.
/// `None` if `go` says stop (checked every 100 sweeps).
fn nnls_fit(
    f: &[f64],
    y: &[C64],
    poles: &[(f64, f64)],
    go: &mut dyn FnMut() -> bool,
) -> Option<Vec<f64>> {
    let nk = poles.len();
    // real rows: Re and Im of term/|y| per frequency
    let mut ata = vec![0.0; nk * nk];
    let mut atb = vec![0.0; nk];
    let mut cols = vec![C64::new(0.0, 0.0); nk];
    for (&x, &yy) in f.iter().zip(y) {
        let w = TAU * x;
        let s = 1.0 / yy.norm().max(f64::MIN_POSITIVE);
        for (k, &(wk, z)) in poles.iter().enumerate() {
            cols[k] = term(w, wk, z) * s;
        }
        let b = yy * s;
        for i in 0..nk {
            atb[i] += cols[i].re * b.re + cols[i].im * b.im;
            for j in 0..nk {
                ata[i * nk + j] += cols[i].re * cols[j].re + cols[i].im * cols[j].im;
            }
        }
    }
    let mut r = vec![0.0; nk];
    for sweep in 0..20_000 {
        if sweep % 100 == 0 && !go() {
            return None;
        }
        let mut change: f64 = 0.0;
        for i in 0..nk {
            let g: f64 = atb[i] - (0..nk).map(|j| ata[i * nk + j] * r[j]).sum::<f64>();
            let new = (r[i] + g / ata[i * nk + i]).max(0.0);
            change = change.max((new - r[i]).abs() * ata[i * nk + i].sqrt());
            r[i] = new;
        }
        if change < 1e-12 {
            break;
        }
    }
    Some(r)
}
