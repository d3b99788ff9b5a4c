"""Argument checks shared by the stability modules (each error names the argument)."""

from __future__ import annotations

import math

import numpy as np

from squeal import _squeal
from squeal.errors import InputError

#: The contact directions in DOF order and the paper's coupled set, defined once in Rust.
DIRECTIONS: tuple[str, ...] = tuple(_squeal.DIRECTIONS)
PAPER_DIRECTIONS: tuple[str, ...] = tuple(_squeal.PAPER_DIRECTIONS)
"""The paper's model: axial and radial receptances (its Fig. 2), no longitudinal coupling."""


def _bad(name: str, reason: str) -> InputError:
    return InputError(f"invalid argument `{name}`: {reason}")


def _has_none(value) -> bool:
    """``None`` anywhere in a (nested) Python sequence: numpy would make it NaN."""
    if value is None:
        return True
    if isinstance(value, (list, tuple)):
        return any(_has_none(v) for v in value)
    return False


def _finite_array(name: str, value, ndim: int | tuple[int, ...]) -> np.ndarray:
    if _has_none(value):
        raise _bad(name, "is missing (None); give numbers")
    try:
        a = np.array(value, dtype=float)
    except (TypeError, ValueError) as e:
        raise _bad(name, f"not a numeric array ({e})") from None
    dims = (ndim,) if isinstance(ndim, int) else ndim
    if a.ndim not in dims:
        raise _bad(name, f"must have {' or '.join(map(str, dims))} dimensions, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise _bad(name, "must be finite (no NaN or inf)")
    return a


def _scalar(name: str, value, *, positive: bool = False, low: float | None = None,
            high: float | None = None) -> float:
    """A finite number (``None`` is "missing", not NaN), optionally > 0 and within [low, high]."""
    if value is None:
        raise _bad(name, "is missing (None); give a number")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise _bad(name, f"must be a number, got {value!r}") from None
    if not math.isfinite(v) or (positive and v <= 0):
        raise _bad(name, f"must be finite{' and > 0' if positive else ''}, got {value!r}")
    if low is not None and v < low:
        raise _bad(name, f"must be >= {low:g}, got {value!r}")
    if high is not None and v > high:
        raise _bad(name, f"must be <= {high:g}, got {value!r}")
    return v


def _count(name: str, value, *, low: int = 1, high: int) -> int:
    """An integer in [low, high] (no bool, no float)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise _bad(name, f"must be an integer, got {value!r}")
    if not low <= int(value) <= high:
        raise _bad(name, f"must be in {low}..={high:g}, got {value!r}")
    return int(value)


# Stated ranges of the models' inputs (docs/outputs.md, "Ranges"): beyond them a request is
# refused, not run for hours or answered out of the models' validity.
F_MAX = 12_000.0
"""Hz: the top of every band (FE modes, Nyquist sweep, time domain). The creep models are
quasi-static, valid while the patch's transit time is short against a period (the non-steady
contact, issue 24); the paper's own band ends at 10 kHz."""
SPEED_MAX = 150.0
"""m/s (540 km/h): above every rail vehicle in service."""
SEMI_AXIS_MAX = 0.05
"""m: a wheel/rail contact patch is a few mm to ~20 mm across; 50 mm is a generous bound."""
RUNS_MAX = 1_000_000
"""Monte Carlo runs per case or point."""
CURVES_MAX = 1_000_000
"""Curves of a network."""
DURATION_MAX = 10.0
"""s of simulated time in the time domain (a limit cycle settles within ~0.5 s)."""
MODES_MAX = 5_000
"""Modes of a modal wheel (the built-in wheel has ~350 below 12 kHz)."""


RUN_COST = 0.03
"""Core-seconds of one Monte Carlo run of the faithful default (docs/speed.md: 31.8 ms on one
thread, dev build), for up-front time estimates."""
TIME_MAX = 7 * 24 * 3600.0
"""s: a request estimated to run longer than a week on this machine is refused (split it)."""


def check_time(what: str, name: str, runs: float) -> None:
    """Refuse up front ``runs`` Monte Carlo runs that would take longer than TIME_MAX here."""
    import os

    est = runs * RUN_COST / (os.cpu_count() or 1)
    if est > TIME_MAX:
        raise _bad(name, f"{what} would take about {est / 86400:.0f} days on {os.cpu_count()} cores "
                         f"({runs:.3g} runs at {RUN_COST * 1e3:.0f} ms each), more than a week; ask for less")


def available_memory() -> int:
    """Bytes the machine can give now (Linux MemAvailable; otherwise 4 GiB)."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 4 << 30


def check_memory(what: str, name: str, estimate: float) -> None:
    """Refuse up front a request whose estimated memory exceeds half of what is available."""
    budget = available_memory() / 2
    if estimate > budget:
        raise _bad(name, f"{what} would need about {estimate / 2**30:.1f} GiB, more than half of the "
                         f"{2 * budget / 2**30:.1f} GiB available; ask for less")


def _band(f_min, f_max):
    a = _scalar("f_min", f_min, positive=True)
    b = _scalar("f_max", f_max, positive=True, low=0.0, high=F_MAX)
    if a >= b:
        raise _bad("f_min", f"must be < f_max, got {a} >= {b}")
    return a, b


def _directions(directions) -> list[str]:
    """Validated direction names (``None``: all four); Rust checks names and repeats again."""
    if directions is None:
        return list(DIRECTIONS)
    if isinstance(directions, str) or not all(isinstance(d, str) for d in directions):
        raise _bad("directions", f"must be a sequence of names from {DIRECTIONS}, got {directions!r}")
    bad = [d for d in directions if d not in DIRECTIONS]
    if bad:
        raise _bad("directions", f"unknown direction(s) {bad}; expected some of {DIRECTIONS}")
    return list(directions)
