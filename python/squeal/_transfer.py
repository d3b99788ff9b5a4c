"""The contact's frequency response in non-steady rolling (re-exported by :mod:`squeal.contact`).

``H`` is the complex amplitude of ``F/(μ0 N)`` per unit complex amplitude of the creepage
(``c(t) − c0 = Im[δ e^{iωt}]``, ``F(t) − F0 = μ0 N Im[H δ e^{iωt}]``; spin in 1/m, ``Mz`` in m),
the convention of CONTACT's transient reference runs; ``H(0)`` is the steady slope. See
docs/mechanics.md, "Non-steady rolling (exact)".
"""

from __future__ import annotations

import math
import warnings
from typing import Any, Callable

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._mechanics import STEEL_G, STEEL_NU, FrictionLike, _friction, _num
from squeal.errors import InputError

__all__ = ["TRANSFER_MAX_FREQUENCY", "TRANSFER_MODELS", "creep_transfer"]

#: Upper bound of ``frequencies`` (Hz): squeal's band with margin.
TRANSFER_MAX_FREQUENCY = 20_000.0

_INPUTS = ("xi", "eta", "phi")
_OUTPUTS = ("fx", "fy", "mz")


def _int(name: str, v: Any, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
        raise InputError(f"invalid argument `{name}`: an integer, got {v!r}")
    if not lo <= int(v) <= hi:
        raise InputError(f"invalid argument `{name}`: must be in {lo}..={hi}, got {v}")
    return int(v)


def _exact(normal_force: float, a: float, b: float, creepage: tuple[float, float, float], friction: Any,
           speed: float, frequencies: np.ndarray, shear_modulus: float, poisson: float,
           options: dict) -> np.ndarray:
    """The exact model (Kalker's non-steady theory as CONTACT's transient rolling)."""
    known = {"nx", "ny", "factor", "dq", "memory_distance", "memory_velocity", "route", "delta", "hold"}
    unknown = set(options) - known
    if unknown:
        raise InputError(f"invalid argument `{sorted(unknown)[0]}`: not an option of model 'exact'")
    nx = _int("nx", options.get("nx", 66), 4, 256)
    ny = _int("ny", options.get("ny", 52), 4, 256)
    factor = _num("factor", options.get("factor", 1.05))
    dq = options.get("dq")
    dq = math.nan if dq is None else _num("dq", dq)
    md = options.get("memory_distance")
    mv = options.get("memory_velocity")
    if md is None and mv is not None:
        raise InputError("invalid argument `memory_velocity`: only with `memory_distance`")
    md = math.nan if md is None else _num("memory_distance", md)
    # CONTACT's reference value MEM_S0 = 1 mm/s when only the distance is given
    mv = 1e-3 if mv is None else _num("memory_velocity", mv)
    route = options.get("route", "linear")
    if route not in ("linear", "time"):
        raise InputError(f"invalid argument `route`: \"linear\" or \"time\", got {route!r}")
    delta = _num("delta", options.get("delta", 1e-5))
    if not 0.0 < delta <= 1e-2:
        raise InputError(f"invalid argument `delta`: must be in (0, 0.01], got {delta}")
    hold = _int("hold", options.get("hold", 3), 0, 1000)
    out = _squeal.mech_creep_transfer_exact(normal_force, a, b, shear_modulus, poisson, creepage,
                                            _friction(friction), speed, frequencies, nx, ny, factor, dq,
                                            md, mv, route, delta, hold)
    return np.asarray(out).reshape(-1, 3, 3, 2)


def _fastsim(normal_force: float, a: float, b: float, creepage: tuple[float, float, float], friction: Any,
             speed: float, frequencies: np.ndarray, shear_modulus: float, poisson: float,
             options: dict) -> np.ndarray:
    """The fast model: the linearised non-steady FASTSIM of every Monte Carlo run
    (``contact::mechanics::nonsteady``; docs/mechanics.md "Non-steady rolling, fast")."""
    known = {"ny", "cells_per_wavelength", "f_max", "memory_distance", "memory_velocity"}
    unknown = set(options) - known
    if unknown:
        raise InputError(f"invalid argument `{sorted(unknown)[0]}`: not an option of model 'fastsim'")
    md = options.get("memory_distance")
    mv = options.get("memory_velocity")
    if md is None and mv is not None:
        raise InputError("invalid argument `memory_velocity`: only with `memory_distance`")
    out = _squeal._nonsteady_transfer(
        normal_force=normal_force, a=a, b=b, xi=creepage[0], eta=creepage[1], phi=creepage[2],
        friction=_friction(friction), speed=speed, frequencies=frequencies, shear_modulus=shear_modulus,
        poisson=poisson, memory_distance=None if md is None else _num("memory_distance", md),
        memory_velocity=1e-3 if mv is None else _num("memory_velocity", mv),
        ny=_int("ny", options.get("ny", 16), 2, 400),
        cells_per_wavelength=_num("cells_per_wavelength", options.get("cells_per_wavelength", 8.0)),
        f_max=_num("f_max", options.get("f_max", max(12_000.0, float(frequencies.max())))))
    if float(frequencies.max()) > out["valid_up_to"] * 1.001:
        warnings.warn(f"creep_transfer: the fastsim grid resolves up to {out['valid_up_to']:.0f} Hz, below "
                      f"{float(frequencies.max()):g} Hz (raise f_max or cells_per_wavelength)", stacklevel=4)
    return np.stack([np.asarray(out["re"]), np.asarray(out["im"])], axis=-1).reshape(-1, 3, 3, 2)


#: Fewest steps per wavelength V/f for which H is validated (CONTACT's reference: 10 at
#: 8.3 kHz on Case 1); below it the result is flagged with a warning.
MIN_STEPS_PER_WAVELENGTH = 8.0


def _check_resolution(model: str, f: np.ndarray, speed: float, a: float, options: dict) -> None:
    if model != "exact" or f.max() <= 0.0:
        return
    dx = 2.0 * float(options.get("factor", 1.05)) * a / int(options.get("nx", 66))
    dq = options.get("dq") or dx
    steps = speed / (f.max() * dq)
    if steps < MIN_STEPS_PER_WAVELENGTH:
        warnings.warn(f"creep_transfer: {steps:.1f} steps per wavelength V/f at {f.max():g} Hz, fewer than "
                      f"the validated {MIN_STEPS_PER_WAVELENGTH:g} (refine nx or dq)", stacklevel=3)


#: model name → implementation ``(normal_force, a, b, (ξ, η, φ), friction, speed, frequencies,
#: shear_modulus, poisson, options) → array [k, out, in, re/im]``. A new model is one entry.
TRANSFER_MODELS: dict[str, Callable[..., np.ndarray]] = {"exact": _exact, "fastsim": _fastsim}


def creep_transfer(model: str, *, normal_force: float, a: float, b: float, xi: float, eta: float, phi: float,
                   friction: FrictionLike, speed: float, frequencies: Any, shear_modulus: float = STEEL_G,
                   poisson: float = STEEL_NU, **options: Any) -> pl.DataFrame:
    """Frequency response ``H(f)`` of the creep forces about the steady state ``(xi, eta, phi)``.

    One row per frequency and input/output pair: ``frequency`` (Hz), ``input``
    (``"xi"``, ``"eta"``, ``"phi"``), ``output`` (``"fx"``, ``"fy"``, ``"mz"``), ``re``, ``im``
    of ``H`` = complex amplitude of ``F/(μ0 N)`` per unit creepage amplitude (time dependence
    ``e^{iωt}``, CONTACT's convention; ``phi`` in 1/m, ``mz`` in m about the patch centre;
    ``μ0`` the friction law's static value). ``H(0)`` is the steady slope.

    ``model="exact"``: Kalker's non-steady exact theory as CONTACT's transient rolling, on a
    grid of ``nx`` × ``ny`` (66 × 52) elements over ``factor`` (1.05) times the Hertz ellipse,
    rolling ``dq`` (m, default the element length) per step. :class:`ExponentialFriction`
    acts per element on the local slip speed; other laws give one μ for the patch at the
    steady creepages. Friction memory (CONTACT's, ``dμ/dt = −max(s_a, s0)/d_c (μ − μ_s)``):
    ``memory_distance`` ``d_c`` (m) and ``memory_velocity`` ``s0`` (m/s, default 1e-3);
    CONTACT's reference runs use 1e-5 m. ``route="linear"`` (default: the linearised
    frequency-domain solve, exact for a small perturbation) or ``"time"`` (time stepping with
    the harmonic amplitude ``delta`` = 1e-5 after ``hold`` = 3 steps, fitted over two periods:
    a slow reference). ``frequencies``: 1-D, 0 … 20 kHz. Valid while the grid resolves the
    wavelength ``V/f`` (see docs/mechanics.md).

    ``model="fastsim"``: the fast non-steady model of every Monte Carlo run (linearised
    non-steady FASTSIM, Hertz pressure, Kalker's rolling and Mindlin's shift flexibilities;
    :class:`FallingFriction` and :class:`ExponentialFriction` act per cell on the local slip),
    on ``ny`` (16) strips with ``cells_per_wavelength`` (8) cells per traction wavelength at
    ``f_max`` (12 kHz); friction memory as above (none unless ``memory_distance`` is given).
    """
    if not isinstance(model, str) or model not in TRANSFER_MODELS:
        raise InputError(f"invalid argument `model`: must be one of {sorted(TRANSFER_MODELS)}, got {model!r}")
    try:
        f = np.atleast_1d(np.asarray(frequencies, dtype=float))
    except (TypeError, ValueError):
        raise InputError("invalid argument `frequencies`: numbers expected") from None
    if f.ndim != 1 or f.size == 0 or f.size > 10_000:
        raise InputError("invalid argument `frequencies`: a 1-D array of 1 … 10000 values")
    if not np.all(np.isfinite(f)) or f.min() < 0.0 or f.max() > TRANSFER_MAX_FREQUENCY:
        raise InputError(f"invalid argument `frequencies`: must be in [0, {TRANSFER_MAX_FREQUENCY:g}] Hz")
    speed = _num("speed", speed)
    if not speed > 0.0:
        raise InputError(f"invalid argument `speed`: must be > 0 (m/s), got {speed}")
    creepage = (_num("xi", xi), _num("eta", eta), _num("phi", phi))
    h = TRANSFER_MODELS[model](_num("normal_force", normal_force), _num("a", a), _num("b", b), creepage,
                               friction, speed, np.ascontiguousarray(f), _num("shear_modulus", shear_modulus),
                               _num("poisson", poisson), options)
    _check_resolution(model, f, speed, float(a), options)
    nf = f.size
    return pl.DataFrame({
        "frequency": np.repeat(f, 9),
        "input": np.tile(np.array(_INPUTS), 3 * nf),
        "output": np.tile(np.repeat(np.array(_OUTPUTS), 3), nf),
        "re": h[..., 0].ravel(),
        "im": h[..., 1].ravel(),
    })
