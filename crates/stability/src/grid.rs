//! Adaptive frequency grid: a logarithmic base grid plus, around every wheel (and modal rail) mode, points
//! spaced in units of its half-power half-bandwidth `ζ_r f_r` (0.5 Hz at 5 kHz for
//! ζ = 1e-4), dense at the peak and geometric away from it. A uniform grid resolving such
//! peaks would need ~10⁶ points over 50 Hz–10 kHz.

use crate::rail::Rail;
use crate::wheel::WheelModes;

/// Offsets from a resonance in half-bandwidths (one side; mirrored).
/// Beyond the last offset, the sweep's step halving adds points where branches move fast.
const OFFSETS: [f64; 9] = [0.0, 0.3, 0.6, 1.0, 1.6, 2.5, 4.0, 7.0, 12.0];

/// Grid options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridOptions {
    /// Points of the logarithmic base grid over the band.
    pub base_points: usize,
    /// Smallest half-bandwidth used for refinement, relative to the mode frequency
    /// (guards against ζ = 0).
    pub min_relative_halfwidth: f64,
}

impl Default for GridOptions {
    fn default() -> Self {
        Self {
            base_points: 400,
            min_relative_halfwidth: 1e-6,
        }
    }
}

/// Sorted, de-duplicated grid over `[f_min, f_max]` (Hz), refined around the wheel's
/// resonances and those of a modal rail.
pub fn frequency_grid(
    wheel: &WheelModes,
    rail: &Rail,
    f_min: f64,
    f_max: f64,
    o: &GridOptions,
) -> Vec<f64> {
    let mut peaks = wheel.peaks();
    if let Rail::Modal(r) = rail {
        peaks.extend(r.peaks());
    }
    let mut f = Vec::with_capacity(o.base_points + peaks.len() * 2 * OFFSETS.len());
    let n = o.base_points.max(2);
    let ratio = (f_max / f_min).ln() / (n - 1) as f64;
    f.extend((0..n).map(|k| f_min * (ratio * k as f64).exp()));
    for (fr, z) in peaks {
        let h = fr * z.max(o.min_relative_halfwidth);
        for &t in &OFFSETS {
            for x in [fr - t * h, fr + t * h] {
                if x > f_min && x < f_max {
                    f.push(x);
                }
            }
        }
    }
    f.push(f_max);
    f.sort_by(|a, b| a.total_cmp(b));
    // Drop points closer than 1e-9 relative (coincident offsets, overlapping modes).
    f.dedup_by(|b, a| (*b - *a) <= 1e-9 * *a);
    f
}
