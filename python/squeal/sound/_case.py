"""Per-case sound outputs: spectrum at 7.5 m (figure, parquet), L_pA, pass-by WAV files."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import polars as pl

from squeal._validate import _bad, _scalar

from ._levels import AIR, P_REF, a_weighting, band_levels, level, third_octave_bands
from ._passby import (
    Trackside,
    broadband_source,
    passby_levels,
    receiver_pressure,
    stationary_lines,
    tone_history,
)
from ._radiation import WheelRadiator
from ._signal import a_weighted, rms_level, spectrum, write_wav

PAPER_PEAKS = (4870.0, 5870.0, 6580.0)
"""Measured trackside peaks (Hz), Alfi et al. Fig. 1: Stockholm, R = 300 m, 60 km/h."""
PAPER_SPEED = 60.0 / 3.6

LITERATURE = (
    {"source": "CNOSSOS-EU, Commission Directive (EU) 2015/996, Annex II §2.3.2 (squeal)",
     "excess_db": (5.0, 8.0),
     "note": "added to rolling noise: +8 dB for R < 300 m, +5 dB for 300 m <= R < 500 m "
             "(the 'simple approach'; two curvature classes, cf. Verheijen & Van Beek, "
             "Inter-Noise 2019)"},
    {"source": "'Squealing noise in light-rail transport systems' (Porto), POMA 8, 040001 (2009)",
     "excess_db": (0.0, 17.0),
     "note": "noise maps with measured squeal up to 17 dB(A) above maps without it"},
)  # fmt: skip
"""Curve squeal reported in the literature as an excess over the squeal-free (rolling)
level, dB; compared with ``L_pA_max − squeal_free_lpa`` by :func:`case_sound`. Absolute
L_pA ranges of squeal measurements are not transcribed here (docs/sound.md)."""

SQUEAL_FREE_LPA = 75.0
"""L_pA (dB, abreast of the receiver at 7.5 m) of the squeal-free pass-by's
rolling-noise-like broadband source: a stated level, 5 dB under the TSI Noise pass-by
limit for EMUs at 80 km/h (80 dB, Commission Regulation (EU) No 1304/2014)."""


def case_sound(
    case: str,
    out_dir,
    radiator: WheelRadiator,
    *,
    time=None,
    modal_velocity=None,
    tone_mode: int | None = None,
    tone_amplitude: float | None = None,
    speed: float = PAPER_SPEED,
    trackside: Trackside = Trackside(),
    half_length: float = 30.0,
    sample_rate: int = 44100,
    squeal_free_lpa: float = SQUEAL_FREE_LPA,
    seed: int = 0,
    figure: bool = True,
) -> dict:
    """Write ``<case>_spectrum_7m5.png``, ``<case>_spectrum.parquet``, ``<case>_passby.wav``
    and ``<case>_passby_squeal_free.wav`` into ``out_dir``; return the levels.

    Vibration: a time-domain modal-velocity history (``time``, ``modal_velocity``
    ``[mode, sample]`` of the radiator's modes), or, without one, a tone of mode
    ``tone_mode`` (the frequency-domain instability) with stated peak modal velocity
    ``tone_amplitude`` (√kg·m/s). Squeal-free: the same pass-by with the squealing modes
    removed and a broadband source (:func:`broadband_source`, 400 Hz–4 kHz) at
    ``squeal_free_lpa`` in their place.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    k_modes = len(radiator.frequency)
    if modal_velocity is None:
        if tone_mode is None or tone_amplitude is None:
            raise _bad("modal_velocity", "give a history, or tone_mode and tone_amplitude")
        if not 0 <= int(tone_mode) < k_modes:
            raise _bad("tone_mode", f"must be in [0, {k_modes})")
        tt, q1 = tone_history(radiator.frequency[tone_mode], tone_amplitude, 1.0)
        q = np.zeros((k_modes, tt.size))
        q[tone_mode] = q1[0]
    else:
        tt, q = np.asarray(time, float), np.asarray(modal_velocity, float)
    v = _scalar("speed", speed, positive=True)
    t, p = receiver_pressure(radiator, q, tt, speed=v, trackside=trackside,
                             sample_rate=sample_rate, half_length=half_length)  # fmt: skip
    rms = np.sqrt(np.mean(q[:, q.shape[1] // 2:] ** 2, axis=1))  # steady second half
    lv = passby_levels(radiator, rms, speed=v, trackside=trackside, half_length=half_length)
    lines = stationary_lines(radiator, rms, trackside)
    spec = spectrum(p, sample_rate)
    from squeal import outputs

    outputs.write(_table(spec, radiator.frequency, lines), out / f"{case}_spectrum.parquet")
    wav = write_wav(out / f"{case}_passby.wav", p, sample_rate)
    # Squeal-free: broadband moving monopole scaled to the stated L_pA abreast.
    _, noise = broadband_source((tt[-1] - tt[0]) or 1.0, 1.0 / (tt[1] - tt[0]), seed=seed)
    flat = WheelRadiator(np.array([1000.0]), np.array([0]), np.zeros(1), np.ones(1),
                         radiator.axial_area, radiator.radial_area, 1e3)  # fmt: skip
    _, pn = receiver_pressure(flat, noise[None, : tt.size], tt[: noise.size], speed=v,
                              trackside=trackside, sample_rate=sample_rate, half_length=half_length)
    mid = slice(max(0, t.size // 2 - sample_rate // 4), t.size // 2 + sample_rate // 4)
    pn *= 10 ** ((squeal_free_lpa - rms_level(a_weighted(pn, sample_rate)[mid])) / 20.0)
    squealing = rms > 0.01 * rms.max() if rms.max() > 0 else np.zeros(k_modes, bool)
    q_free = np.where(squealing[:, None], 0.0, q)
    _, pf = receiver_pressure(radiator, q_free, tt, speed=v, trackside=trackside,
                              sample_rate=sample_rate, half_length=half_length)
    free = pn[: pf.size] + pf[: pn.size]
    wav_free = write_wav(out / f"{case}_passby_squeal_free.wav", free, sample_rate)
    if figure:
        _figure(out / f"{case}_spectrum_7m5.png", case, spec, radiator.frequency, lines)
    lp_a = float(lv["L_pA"].max())
    return {
        "L_p_max": float(lv["L_p"].max()), "L_pA_max": lp_a, "L_pAF_max": float(lv["L_pAF"].max()),
        "L_pAeq": float(10 * math.log10(np.mean(10 ** (lv["L_pA"] / 10)))),
        "lines": pl.DataFrame({"frequency": radiator.frequency, "L_p": level(lines)}),
        "wav_full_scale_pa": wav, "squeal_free_full_scale_pa": wav_free,
        "excess_over_squeal_free": lp_a - squeal_free_lpa,
        "paper_peaks": PAPER_PEAKS, "literature": LITERATURE, "speed": v,
        "sound_speed": AIR.speed_of_sound,
    }  # fmt: skip


def _table(spec: pl.DataFrame, freqs, lines) -> pl.DataFrame:
    """One table: ``kind`` = ``passby`` (the Welch spectrum), ``third_octave`` (its bins
    summed in the IEC 61260-1 bands, at the nominal mid-band frequencies), ``tone`` (each
    mode's line abreast, no Doppler), ``paper_peak`` (the measured peaks, no level)."""
    f = np.asarray(freqs, float)
    nominal, *_ = third_octave_bands()
    p2 = 10.0 ** (spec["level"].to_numpy() / 10.0) * P_REF**2
    bands = band_levels(spec["frequency"].to_numpy(), p2)
    third = pl.DataFrame({"frequency": nominal, "level": bands, "level_a": bands + a_weighting(nominal)})
    lv = level(lines)
    tone = pl.DataFrame({"frequency": f, "level": lv, "level_a": lv + a_weighting(f)})
    paper = pl.DataFrame({"frequency": list(PAPER_PEAKS), "level": [None] * 3, "level_a": [None] * 3},
                         schema={"frequency": pl.Float64, "level": pl.Float64, "level_a": pl.Float64})
    return pl.concat([
        spec.with_columns(pl.lit("passby").alias("kind")),
        third.with_columns(pl.lit("third_octave").alias("kind")),
        tone.with_columns(pl.lit("tone").alias("kind")),
        paper.with_columns(pl.lit("paper_peak").alias("kind")),
    ]).select("kind", "frequency", "level", "level_a")  # fmt: skip


def _figure(path: Path, case: str, spec: pl.DataFrame, freqs, lines) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.6))
    f = spec["frequency"].to_numpy()
    ax.plot(f / 1e3, spec["level"].to_numpy(), lw=0.7, label="pass-by spectrum (Welch, 2 Hz)")
    lv = level(lines)
    ok = np.isfinite(lv)
    ax.plot(np.asarray(freqs)[ok] / 1e3, lv[ok], "v", ms=5, label="tones abreast (no Doppler)")
    for i, pk in enumerate(PAPER_PEAKS):
        ax.axvline(pk / 1e3, color="0.4", ls="--", lw=0.8, label="measured peaks (paper Fig. 1)" if i == 0 else None)
    top = max(np.nanmax(spec["level"].to_numpy()[np.isfinite(spec["level"].to_numpy())]),
              np.max(lv[ok]) if ok.any() else -np.inf)  # fmt: skip
    ax.set_ylim(top - 80, top + 10)
    ax.set_xlim(0, 10)
    ax.set_xlabel("frequency (kHz)")
    ax.set_ylabel("L_p (dB re 20 µPa per bin)")
    ax.set_title(f"{case}: trackside spectrum at 7.5 m")
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
