"""Modal velocities of the whole wheel from the contact history, and the mode matching.

The time-domain simulation reports the contact point only (``vx, vy, vz``; ``fx, fy, fz,
mz``). The wheel's whole-surface vibration is rebuilt from the contact **force** history
through the modal model: every mode is a damped oscillator driven by the generalised
force ``φ_k(contact) · F(t)``,

    q̈_k + 2 ζ_k ω_k q̇_k + ω_k² q_k = φ_k · F,

integrated exactly for a force linear between samples (first-order hold). Limits: the wheel
is the free-standing modal model of the table (the same the simulation uses; rail and
other contacts act only through ``F``); a velocity history cannot be inverted this way (a
point velocity does not fix the modal amplitudes).
"""

from __future__ import annotations

import math

import numpy as np
import polars as pl

from squeal._validate import _bad, _finite_array, _scalar

from ._radiation import WheelRadiator


def modal_velocities_from_forces(table, time, forces, *, point: int = 8, moment=None):
    """``q̇[mode, sample]`` (√kg·m/s) of every mode of ``table`` (a
    :class:`squeal.wheel.ModalTable`) driven at shape point ``point`` by ``forces``
    ``[sample, 3]`` (``fx, fy, fz`` on the wheel, N, in the table's contact frame) and the
    optional spin moment ``moment`` (``mz``, N·m) at uniformly spaced ``time`` (s)."""
    from scipy.signal import cont2discrete, lfilter, ss2tf

    t = _finite_array("time", time, 1)
    f = _finite_array("forces", forces, 2)
    if f.shape != (t.size, 3):
        raise _bad("forces", f"must be [time={t.size}, 3], got {f.shape}")
    dt = np.diff(t)
    if t.size < 2 or np.any(dt <= 0) or not np.allclose(dt, dt[0], rtol=1e-6):
        raise _bad("time", "must be uniformly increasing, >= 2 samples")
    shapes = np.asarray(table.shapes)
    if not 0 <= point < shapes.shape[1]:
        raise _bad("point", f"must be in [0, {shapes.shape[1]})")
    gen = f @ shapes[:, point, 0:3].T  # [sample, mode]
    if moment is not None:
        m = _finite_array("moment", moment, 1)
        if m.size != t.size:
            raise _bad("moment", "needs one value per sample")
        gen = gen + m[:, None] * shapes[None, :, point, 5]
    fr = table.frequencies
    out = np.empty((shapes.shape[0], t.size))
    for k, (fk, zk) in enumerate(zip(fr["frequency"], fr["damping"])):
        w = 2 * math.pi * fk
        a = np.array([[0.0, 1.0], [-w * w, -2 * zk * w]])
        ad, bd, cd, dd, _ = cont2discrete((a, np.array([[0.0], [1.0]]), np.array([[0.0, 1.0]]),
                                           np.zeros((1, 1))), dt[0], method="foh")  # fmt: skip
        num, den = ss2tf(ad, bd, cd, dd)  # exact for piecewise-linear input
        y = lfilter(num[0], den, gen[:, k])
        out[k] = y
    return out


def radiator_for_table(surface: pl.DataFrame, table, radius: float) -> WheelRadiator:
    """A :class:`WheelRadiator` whose rows follow the modes of ``table`` (a
    :class:`squeal.wheel.ModalTable`): each table mode takes the surface integrals of the
    :func:`squeal.sound.surface_modes` row of the same ``n`` nearest in frequency (the
    ``cos`` and ``sin`` members alike). Raises if a match is off by more than 0.1 %."""
    fr = table.frequencies
    ax, rd = [], []
    for n, f in zip(fr["n"], fr["frequency"]):
        s = surface.filter(pl.col("n") == n)
        if s.height == 0:
            raise _bad("surface", f"has no harmonic n = {n}")
        k = int(np.argmin(np.abs(s["frequency"].to_numpy() - f)))
        if abs(s["frequency"][k] - f) > 1e-3 * max(f, 1.0):
            raise _bad("surface", f"no mode of n = {n} at {f:.1f} Hz (same mesh and material?)")
        ax.append(s["axial_normal_square"][k])
        rd.append(s["radial_normal_square"][k])
    return WheelRadiator(
        frequency=fr["frequency"].to_numpy(), n=fr["n"].to_numpy(),
        axial_normal_square=np.array(ax), radial_normal_square=np.array(rd),
        axial_area=float(surface["axial_area"][0]), radial_area=float(surface["radial_area"][0]),
        radius=float(radius),
    )  # fmt: skip


def modal_history_from_result(result, table, *, point: int = 8):
    """``(time, q̇[mode, sample])`` from a time-domain result (``squeal.transient``): its
    ``.history`` DataFrame's ``time, fx, fy, fz, mz`` (forces on the wheel at the contact,
    the table's frame) through :func:`modal_velocities_from_forces`."""
    h = getattr(result, "history", None)
    if h is None or not isinstance(h, pl.DataFrame):
        raise _bad("result", "needs a .history polars DataFrame")
    missing = {"time", "fx", "fy", "fz"} - set(h.columns)
    if missing:
        raise _bad("result", f".history lacks columns {sorted(missing)}")
    t = h["time"].to_numpy()
    forces = np.column_stack([h["fx"].to_numpy(), h["fy"].to_numpy(), h["fz"].to_numpy()])
    mz = h["mz"].to_numpy() if "mz" in h.columns else None
    return t, modal_velocities_from_forces(table, t, forces, point=point, moment=mz)


def modal_amplitude(table, mode: int, velocity: float, *, direction: str = "axial", point: int = 8) -> float:
    """Peak modal velocity (√kg·m/s) of ``mode`` that moves the contact point ``point`` at
    peak ``velocity`` (m/s) in ``direction`` (``"axial"`` = u_y, ``"radial"`` = u_z): how
    a stated contact amplitude becomes the tone of :func:`squeal.sound.case_sound`."""
    col = {"axial": 1, "radial": 2}.get(direction)
    if col is None:
        raise _bad("direction", f"must be 'axial' or 'radial', got {direction!r}")
    shapes = np.asarray(table.shapes)
    if isinstance(mode, bool) or not isinstance(mode, (int, np.integer)) or not 0 <= mode < shapes.shape[0]:
        raise _bad("mode", f"must be a mode index in 0..{shapes.shape[0] - 1}, got {mode!r}")
    if isinstance(point, bool) or not isinstance(point, (int, np.integer)) or not 0 <= point < shapes.shape[1]:
        raise _bad("point", f"must be a tread point index in 0..{shapes.shape[1] - 1}, got {point!r}")
    velocity = _scalar("velocity", velocity)
    phi = float(shapes[mode, point, col])
    if phi == 0.0:
        raise _bad("direction", f"mode {mode} does not move the contact point {direction}ly")
    return abs(float(velocity) / phi)


def wheel_radiator(geometry, table, *, progress=False, **fe) -> WheelRadiator:
    """The :class:`WheelRadiator` of ``table`` (from :func:`squeal.wheel.wheel_modes` of the
    same ``geometry``): solves :func:`squeal.sound.surface_modes` with the table's harmonics
    and frequency range (``fe``: the material, mesh and ``boundary`` keywords, as given to the
    table; ``boundary`` by default ``"wheelset"`` for a wheelset's table, else
    ``"clamped_bore"``)."""
    from ._radiation import surface_modes

    fr = table.frequencies
    harmonics = sorted(set(int(n) for n in fr["n"]))
    f_max = float(fr["frequency"].max()) * 1.001 + 1.0
    fe.setdefault("boundary", "clamped_bore" if table.other_wheel is None else "wheelset")
    surface = surface_modes(geometry, harmonics=harmonics, f_max=f_max, progress=progress, **fe)
    return radiator_for_table(surface, table, 0.5 * geometry.nominal_diameter)
