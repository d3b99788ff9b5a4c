"""Signals: A-weighting by FFT, spectra, WAV files, peaks of a recording."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import polars as pl

from squeal._validate import _bad, _finite_array, _scalar

from ._levels import P_REF, a_weighting, level


def a_weighted(signal, sample_rate: float) -> np.ndarray:
    """The signal through the A-weighting (magnitude of IEC 61672-1 Annex E applied to its
    FFT; zero phase, so a steady tone keeps its phase)."""
    x = _finite_array("signal", signal, 1)
    spec = np.fft.rfft(x)
    f = np.fft.rfftfreq(x.size, 1.0 / sample_rate)
    gain = np.zeros_like(f)
    gain[1:] = 10.0 ** (a_weighting(f[1:]) / 20.0)
    return np.fft.irfft(spec * gain, n=x.size)


def spectrum(signal, sample_rate: float, *, resolution: float = 2.0) -> pl.DataFrame:
    """Power spectrum of a pressure signal (Pa) by Welch's method with a flat-top window
    (``scaling="spectrum"``: a steady tone's peak bin reads its mean square within
    0.02 dB), bins ``resolution`` Hz apart: ``frequency``, ``level`` (dB re 20 µPa per bin),
    ``level_a`` (A-weighted)."""
    from scipy.signal import welch

    x = _finite_array("signal", signal, 1)
    fs = _scalar("sample_rate", sample_rate, positive=True)
    nper = min(x.size, int(round(fs / _scalar("resolution", resolution, positive=True))))
    f, pxx = welch(x, fs=fs, window="flattop", nperseg=nper, scaling="spectrum")
    lv = level(pxx)
    la = np.full_like(lv, -np.inf)
    la[1:] = lv[1:] + a_weighting(f[1:])
    return pl.DataFrame({"frequency": f, "level": lv, "level_a": la})


def write_wav(path, pressure, sample_rate: int = 44100, *, subtype: str = "PCM_24",
              headroom_db: float = 1.0) -> float:
    """Write ``pressure`` (Pa) as a mono WAV (soundfile), peak at ``−headroom_db`` dBFS.
    Returns the calibration: the pressure (Pa) of digital full scale 1.0."""
    import soundfile as sf

    p = _finite_array("pressure", pressure, 1)
    if subtype not in ("PCM_16", "PCM_24"):
        raise _bad("subtype", f"must be 'PCM_16' or 'PCM_24', got {subtype!r}")
    if isinstance(sample_rate, bool) or not isinstance(sample_rate, (int, np.integer)) \
            or not 1000 <= sample_rate <= 384_000:
        raise _bad("sample_rate", f"must be an integer in 1000..=384000 Hz, got {sample_rate!r}")
    headroom = _scalar("headroom_db", headroom_db, low=0.0, high=60.0)
    target = Path(path)
    if not target.parent.is_dir():
        raise _bad("path", f"{target}: the folder {target.parent} does not exist")
    peak = float(np.max(np.abs(p))) if p.size else 0.0
    full_scale = peak * 10 ** (headroom / 20.0) if peak > 0 else 1.0
    try:
        sf.write(str(target), p / full_scale, int(sample_rate), subtype=subtype)
    except (RuntimeError, OSError, sf.LibsndfileError) as e:  # type: ignore[attr-defined]
        raise _bad("path", f"cannot write {target} as WAV ({e})") from None
    return full_scale


def read_wav(path, full_scale: float = 1.0) -> tuple[np.ndarray, int]:
    """``(pressure, sample_rate)`` of a WAV file (first channel), scaled by ``full_scale``."""
    import soundfile as sf

    try:
        x, fs = sf.read(str(Path(path)), dtype="float64", always_2d=True)
    except (RuntimeError, sf.LibsndfileError) as e:  # type: ignore[attr-defined]
        raise _bad("path", f"cannot read {path} as audio ({e})") from None
    return x[:, 0] * full_scale, int(fs)


PEAK_PROMINENCE_DB = 10.0
"""Peak rule of :func:`recording_peaks`: local maxima of the Welch spectrum standing
10 dB above their surroundings (``scipy.signal.find_peaks`` prominence, in dB)."""


def recording_peaks(path, *, full_scale: float = 1.0, f_min: float = 1000.0,
                    prominence_db: float = PEAK_PROMINENCE_DB, resolution: float = 2.0):
    """Spectrum and squeal peaks of a measured recording (WAV): ``(spectrum, peaks)``,
    peaks by ``scipy.signal.find_peaks(level, prominence=prominence_db)`` above ``f_min``
    (Hz), strongest first. Levels are dB re ``full_scale`` (Pa of digital 1.0; 1 if unknown,
    then only differences mean anything)."""
    from scipy.signal import find_peaks

    p, fs = read_wav(path, full_scale)
    s = spectrum(p, fs, resolution=resolution)
    lv = s["level"].to_numpy()
    lv = np.where(np.isfinite(lv), lv, np.nanmin(lv[np.isfinite(lv)]))
    idx, props = find_peaks(lv, prominence=_scalar("prominence_db", prominence_db, positive=True))
    f = s["frequency"].to_numpy()
    keep = f[idx] >= f_min
    peaks = pl.DataFrame({
        "frequency": f[idx][keep], "level": lv[idx][keep],
        "prominence": props["prominences"][keep],
    }).sort("level", descending=True)  # fmt: skip
    return s, peaks


def compare_peaks(peaks: pl.DataFrame, predicted: pl.DataFrame) -> pl.DataFrame:
    """Each measured peak beside the nearest predicted mode (``predicted``: columns
    ``frequency`` and any labels, e.g. the unstable and winning modes)."""
    pf = predicted["frequency"].to_numpy()
    rows = []
    for f, lv in zip(peaks["frequency"], peaks["level"]):
        k = int(np.argmin(np.abs(pf - f))) if pf.size else -1
        row = {"measured_frequency": f, "measured_level": lv}
        if k >= 0:
            row.update({f"predicted_{c}": predicted[c][k] for c in predicted.columns})
            row["difference"] = float(pf[k] - f)
        rows.append(row)
    return pl.DataFrame(rows)


def rms_level(signal) -> float:
    """``L_p`` (dB re 20 µPa) of a whole signal."""
    x = np.asarray(signal, float)
    return float(10.0 * math.log10(np.mean(x * x) / P_REF**2))
