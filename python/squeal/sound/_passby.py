"""Trackside sound: the wheel as a moving source, pass-by levels and the pressure signal.

Geometry (track frame, m): the train runs along ``+x`` at ``speed``; the receiver is at
``x = 0``, ``distance`` from the track centre and ``height`` above the rail head; the
squealing wheel's acoustic centre is ``wheel_lateral`` from the track centre on the
receiver's side and ``source_height`` above the rail head (the wheel centre).

Each mode radiates from two point sources at the wheel centre: the axial faces as a dipole
with its axis along the axle (power-normalised directivity ``D = 3 cos² ψ``, ψ from the
axle), the radial faces as a monopole (``D = 1``) — the simple characteristics Thompson &
Jones (2002) found to match the measured directivity of wheels. Their powers add (no
cross-terms between families or modes). Optional ground: an image source below the plane
``ground_depth`` under the rail head with pressure reflection coefficient ``ground``
(coherent in the signal, energy-summed in the levels).

Doppler by retarded time: the pressure heard at ``t`` left the source at ``t_e`` with
``c (t − t_e) = R(t_e)`` (solved exactly for uniform motion), so frequency shift and
1/R attenuation come out of the signal itself. Convective amplification
``(1 − M cos θ)⁻²`` is left out (M = 0.05 at 60 km/h: ±0.4 dB).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from squeal._validate import _bad, _finite_array, _scalar, check_memory

from ._levels import AIR, RHO_C_REF, Air, a_weighting, fast_weighting, level
from ._radiation import WheelRadiator


@dataclass(frozen=True)
class Trackside:
    """Receiver and source positions (m); defaults: ISO 3095 pass-by position (7.5 m from
    the track centre, 1.2 m above the rail head), x60 wheel centre (0.43 m), wheel on the
    receiver's side of a standard-gauge track (0.75 m)."""

    distance: float = 7.5
    height: float = 1.2
    wheel_lateral: float = 0.75
    source_height: float = 0.43
    ground: float | None = None
    ground_depth: float = 0.2

    def __post_init__(self):
        _scalar("distance", self.distance, positive=True)
        _scalar("wheel_lateral", self.wheel_lateral)
        if self.wheel_lateral >= self.distance:
            raise _bad("wheel_lateral", "must be less than the receiver distance")
        if self.ground is not None and not 0.0 <= _scalar("ground", self.ground) <= 1.0:
            raise _bad("ground", "a reflection coefficient in [0, 1], or None")

    def sources(self) -> list[tuple[float, float, float]]:
        """``(lateral offset to the receiver, vertical offset, amplitude factor)`` of the
        direct source and, with ground, its image."""
        dy = self.distance - self.wheel_lateral
        out = [(dy, self.height - self.source_height, 1.0)]
        if self.ground:
            out.append((dy, self.height + self.source_height + 2 * self.ground_depth, self.ground))
        return out


def emission_time(t, x0: float, speed: float, b: float, air: Air = AIR) -> np.ndarray:
    """Emission time ``t_e`` of the sound heard at ``t`` at ``x = 0`` from a source at
    ``x0 + speed·t_e`` whose perpendicular distance to the receiver's line is ``b``."""
    c = air.speed_of_sound
    t = np.asarray(t, float)
    a = -x0  # receiver minus source start
    A = c * c - speed * speed
    B = c * c * t - a * speed
    C = c * c * t * t - a * a - b * b
    return (B - np.sqrt(B * B - A * C)) / A


def _geometry(te, x0, speed, dy, dz):
    dx = -(x0 + speed * te)
    r = np.sqrt(dx * dx + dy * dy + dz * dz)
    return r, dy / r, dx / r  # distance, cos ψ (from the axle), cos of approach angle


def _gains(rad: WheelRadiator, r, cos_psi, air: Air) -> np.ndarray:
    """Per mode and time: the pressure per unit modal velocity, √(ρc₀ Σ W D / 4π) / R."""
    wa, wr = rad.power_per_unit_velocity(air)
    d_ax = 3.0 * cos_psi**2
    w = wa[:, None] * d_ax[None, :] + wr[:, None]
    return np.sqrt(RHO_C_REF * w / (4.0 * math.pi)) / r[None, :]


def passby_span(speed: float, half_length: float, trackside: Trackside, air: Air = AIR):
    """Reception times (s) while the source runs from ``−half_length`` to ``+half_length``."""
    dy, dz, _ = trackside.sources()[0]
    b = math.hypot(dy, dz)
    t0 = -half_length / speed + math.hypot(half_length, b) / air.speed_of_sound
    t1 = half_length / speed + math.hypot(half_length, b) / air.speed_of_sound
    return t0, t1


def receiver_pressure(
    radiator: WheelRadiator,
    modal_velocity,
    time,
    *,
    speed: float,
    trackside: Trackside = Trackside(),
    sample_rate: int = 44100,
    half_length: float = 50.0,
    wheel_positions=(0.0,),
    air: Air = AIR,
):
    """Sound pressure (Pa) at the receiver, sampled at ``sample_rate``, over a pass-by of
    the source from ``x = −half_length`` to ``+half_length`` (m).

    ``modal_velocity``: ``[mode, sample]`` modal velocities ``q̇`` (the modal table's
    mass-normalised coordinates, √kg·m/s) of the radiator's modes at ``time`` (s, uniform,
    the source's own clock). The history must cover the emission times, which run from
    ``time[0]`` on; if it is shorter, its second half is taken as a limit cycle and looped
    (a 5 ms raised-cosine cross-fade at each joint). ``wheel_positions``: distances (m)
    behind the first squealing wheel of further wheels with the same vibration (each its
    own source, summed coherently). Returns ``(t, p)``, ``t`` the reception times (s)."""
    q = _finite_array("modal_velocity", modal_velocity, 2)
    tt = _finite_array("time", time, 1)
    v = _scalar("speed", speed, positive=True)
    if q.shape != (len(radiator.frequency), tt.size):
        raise _bad("modal_velocity", f"must be [modes={len(radiator.frequency)}, time={tt.size}], got {q.shape}")
    if tt.size < 4 or np.any(np.diff(tt) <= 0):
        raise _bad("time", "must increase, >= 4 samples")
    t0, t1 = passby_span(v, half_length, trackside, air)
    offsets = [_scalar("wheel_positions", w) for w in wheel_positions]
    t1 += max(offsets) / v
    t = np.arange(t0, t1, 1.0 / sample_rate)
    p = np.zeros_like(t)
    for off in offsets:
        x0 = -off
        for dy, dz, amp in trackside.sources():
            te = emission_time(t, x0, v, math.hypot(dy, dz), air)
            r, cpsi, _ = _geometry(te, x0, v, dy, dz)
            g = _gains(radiator, r, cpsi, air)
            src = _sample(q, tt, te - te[0] + tt[0])  # the history starts at the first emission
            p += amp * np.sum(g * src, axis=0)
    return t, p


def _sample(q: np.ndarray, tt: np.ndarray, te: np.ndarray) -> np.ndarray:
    """``q`` at times ``te`` (linear interpolation); beyond the end, the second half of the
    history is looped, each pass cross-faded over its last 5 ms into the samples that
    precede the loop's start (so the joint is continuous)."""
    end = tt[-1]
    if te[-1] <= end:
        return np.stack([np.interp(te, tt, row) for row in q])
    mid = tt[tt.size // 2]
    period = end - mid
    fade = min(0.005, 0.25 * period, mid - tt[0])
    looped = te >= mid
    phase = np.where(looped, np.mod(te - mid, period), 0.0)
    folded = np.where(looped, mid + phase, te)
    out = np.stack([np.interp(folded, tt, row) for row in q])
    zone = looped & (phase > period - fade)
    if np.any(zone) and fade > 0:
        w = 0.5 - 0.5 * np.cos(math.pi * (phase[zone] - (period - fade)) / fade)
        before = mid + phase[zone] - period  # runs into mid as the phase reaches the period
        for k, row in enumerate(q):
            out[k, zone] = (1 - w) * out[k, zone] + w * np.interp(before, tt, row)
    return out


def passby_levels(
    radiator: WheelRadiator,
    modal_velocity_rms,
    *,
    speed: float,
    trackside: Trackside = Trackside(),
    half_length: float = 50.0,
    step: float = 1e-3,
    wheel_positions=(0.0,),
    air: Air = AIR,
):
    """Pass-by levels of tones: mode ``k`` steady with r.m.s. modal velocity
    ``modal_velocity_rms[k]``. Returns a dict of arrays over reception time ``time``:
    ``L_p`` and ``L_pA`` (energy sum of the modes, A-weighting at the Doppler-shifted
    frequency ``f / (1 − M cos θ)``) and ``L_pAF`` (fast time weighting, IEC 61672-1).
    Wheels at ``wheel_positions`` add in energy (their tones differ in phase)."""
    u = _finite_array("modal_velocity_rms", modal_velocity_rms, 1)
    if u.size != len(radiator.frequency):
        raise _bad("modal_velocity_rms", f"needs one value per mode ({len(radiator.frequency)})")
    v = _scalar("speed", speed, positive=True)
    t0, t1 = passby_span(v, half_length, trackside, air)
    offsets = [_scalar("wheel_positions", w) for w in wheel_positions]
    t = np.arange(t0, t1 + max(offsets) / v, step)
    p2 = np.zeros_like(t)
    p2a = np.zeros_like(t)
    for off in offsets:
        for dy, dz, amp in trackside.sources():
            te = emission_time(t, -off, v, math.hypot(dy, dz), air)
            r, cpsi, capp = _geometry(te, -off, v, dy, dz)
            g2 = (amp * _gains(radiator, r, cpsi, air)) ** 2 * (u**2)[:, None]
            f_heard = radiator.frequency[:, None] / (1.0 - v * capp[None, :] / air.speed_of_sound)
            p2 += g2.sum(axis=0)
            p2a += (g2 * 10.0 ** (a_weighting(f_heard) / 10.0)).sum(axis=0)
    return {"time": t, "L_p": level(p2), "L_pA": level(p2a), "L_pAF": level(fast_weighting(t, p2a))}


def stationary_lines(radiator: WheelRadiator, modal_velocity_rms, trackside: Trackside = Trackside(),
                     air: Air = AIR):
    """Mean square pressure (Pa²) of each mode's tone with the source abreast of the
    receiver (no Doppler shift): the trackside line spectrum at 7.5 m."""
    u = _finite_array("modal_velocity_rms", modal_velocity_rms, 1)
    p2 = np.zeros(len(radiator.frequency))
    for dy, dz, amp in trackside.sources():
        r = np.array([math.hypot(dy, dz)])
        g = _gains(radiator, r, np.array([dy / r[0]]), air)[:, 0]
        p2 += (amp * g * u) ** 2
    return p2


def tone_history(frequency: float, amplitude, duration: float, sample_rate: float = 200_000.0):
    """A steady tone as a modal-velocity history: ``(time, q̇[1, time])`` with peak modal
    velocity ``amplitude`` — the stand-in when no time-domain result exists."""
    f = _scalar("frequency", frequency, positive=True)
    a = _scalar("amplitude", amplitude)
    fs = _scalar("sample_rate", sample_rate, positive=True, high=1e7)
    d = _scalar("duration", duration, positive=True)
    check_memory("the tone history", "duration", 3 * 8 * d * fs)
    t = np.arange(0.0, d, 1.0 / fs)
    return t, (a * np.sin(2 * math.pi * f * t))[None, :]


def broadband_source(duration: float, sample_rate: float, *, band=(400.0, 4000.0), seed: int = 0):
    """Unit-r.m.s. band-limited noise (4th-order Butterworth band-pass of white noise from
    ``numpy.random.Generator(PCG64(seed))``): the rolling-noise-like source of the
    squeal-free pass-by. Same seed, same samples."""
    from scipy.signal import butter, sosfilt

    fs = _scalar("sample_rate", sample_rate, positive=True, high=1e7)
    n = int(_scalar("duration", duration, positive=True) * fs)
    check_memory("the noise history", "duration", 4 * 8 * n)
    x = np.random.Generator(np.random.PCG64(seed)).standard_normal(n)
    sos = butter(4, band, btype="bandpass", fs=sample_rate, output="sos")
    y = sosfilt(sos, x)
    return np.arange(n) / sample_rate, y / np.sqrt(np.mean(y * y))
