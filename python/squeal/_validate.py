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


def _finite_array(name: str, value, ndim: int | tuple[int, ...]) -> np.ndarray:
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


def _scalar(name: str, value, *, positive: bool = False) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise _bad(name, f"must be a number, got {value!r}") from None
    if not math.isfinite(v) or (positive and v <= 0):
        raise _bad(name, f"must be finite{' and > 0' if positive else ''}, got {value!r}")
    return v


def _band(f_min, f_max):
    a, b = _scalar("f_min", f_min, positive=True), _scalar("f_max", f_max, positive=True)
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
