"""The paper's Table 4 Monte Carlo (public through :mod:`squeal.stability`): uniform inputs
around the nominal steady state, one linearisation per contact and one Nyquist sweep per run,
in Rust worker threads with the GIL released.

The study is one native object (``_squeal._MonteCarlo``), built and checked once; its chunks
share the grid cache, the worker pool and the modal table. The contact of each run is
linearised natively (:class:`FallingFrictionContact`, the default); a Python callable is the
escape hatch for a user's own contact law, and then the only Python code called per run.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from functools import cached_property
from typing import Callable, NamedTuple, Sequence

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._linear import LinearContact
from squeal._validate import _bad, _band, _scalar
from squeal._modes import WheelModes, _label_modes
from squeal._rails import _rail
from squeal._validate import _directions

#: Steel (E = 210 GPa, ν = 0.3): the elastic constants of the native linearisation.
_STEEL_NU = 0.3
_STEEL_G = 2.1e11 / (2.0 * (1.0 + _STEEL_NU))

@dataclass(frozen=True)
class Nominal:
    """Nominal inputs (the paper's Table 3): N (N), V (m/s), κ and λ of the falling factor
    ``1 − λ e^{−κ/γ}``, contact angle (rad), creepages (ξ, η, φ [1/m]), lateral position (m);
    for the native linearisation also μ0 of the patch's friction and its semi-axes ``a``,
    ``b`` (m) at ``normal_load`` (they scale as N^(1/3) with the sampled load)."""

    normal_load: float
    speed: float
    kappa: float
    contact_angle: float
    creepage: tuple[float, float, float]
    lambda_: float = 0.65
    lateral_position: float = 0.0
    mu: float | None = None
    a: float | None = None
    b: float | None = None

    def _dict(self) -> dict:
        return {"normal_load": self.normal_load, "speed": self.speed, "kappa": self.kappa, "lambda": self.lambda_,
                "contact_angle": self.contact_angle, "creepage": tuple(self.creepage),
                "lateral_position": self.lateral_position, **_patch(self)}


@dataclass(frozen=True)
class ContactNominal:
    """Another contact patch of the same wheel for :func:`monte_carlo` (e.g. an outer wheel's
    flange-root and flange contacts): N (N), κ, contact angle (rad), creepages (ξ, η, φ) and
    lateral position (m); the speed and λ are the wheel's (:class:`Nominal`). Sampled with
    the same :class:`Ranges`."""

    normal_load: float
    kappa: float
    contact_angle: float
    creepage: tuple[float, float, float]
    lateral_position: float = 0.0
    mu: float | None = None
    a: float | None = None
    b: float | None = None

    def _dict(self) -> dict:
        return {"normal_load": self.normal_load, "kappa": self.kappa, "contact_angle": self.contact_angle,
                "creepage": tuple(self.creepage), "lateral_position": self.lateral_position, **_patch(self)}


def _patch(c) -> dict:
    """μ0 and semi-axes for the native side; NaN stands for "not given"."""
    nan = float("nan")
    return {"mu": nan if c.mu is None else c.mu, "a": nan if c.a is None else c.a, "b": nan if c.b is None else c.b}


@dataclass(frozen=True)
class Ranges:
    """Half-widths of the uniform distributions, the paper's Table 4 by default: relative for
    N, V, κ and the creepages; absolute for the contact angle (rad) and lateral position (m)."""

    normal_load: float = 0.05
    speed: float = 0.05
    kappa: float = 0.05
    contact_angle: float = math.radians(0.5)
    creepage: tuple[float, float, float] = (0.1, 0.1, 0.1)
    lateral_position: float = 0.005
    mu: float = 0.0
    """Relative range of each contact's μ0 (0: the paper's Table 4 does not vary μ)."""
    frequency_scatter: float = 0.0
    """Relative half-width of the uniform factor on each wheel mode's natural frequency (0: off;
    :data:`FREQUENCY_SCATTER` = 0.015 is the stated default when on). A degenerate cos/sin pair
    shares its factor."""
    damping: tuple[float, float] | None = None
    """ζ range ``(low, high)``, log-uniform, of the wheel modes with n ≥ 2 nodal diameters (None:
    nominal damping; :data:`DAMPING` is the stated default when on)."""
    low_order_damping: tuple[float, float] | None = None
    """The same for n < 2, the modes coupled with the axle (:data:`LOW_ORDER_DAMPING`)."""

    def _dict(self) -> dict:
        return {"normal_load": self.normal_load, "speed": self.speed, "kappa": self.kappa,
                "contact_angle": self.contact_angle, "creepage": tuple(self.creepage),
                "lateral_position": self.lateral_position, "mu": self.mu,
                "frequency_scatter": self.frequency_scatter,
                "damping": None if self.damping is None else tuple(self.damping),
                "low_order_damping": None if self.low_order_damping is None else tuple(self.low_order_damping)}


FREQUENCY_SCATTER = 0.015
"""Default wheel frequency scatter when on: the FE's agreement with the paper's Table 1 (~1 %)
plus wear (crates/stability/src/wheel_scatter.rs)."""
DAMPING = (0.5e-4, 3e-4)
"""Default ζ range for n ≥ 2 when on, around the TWINS/paper value 1e-4 (Thompson, *Railway
Noise and Vibration*, 2009, ch. 5)."""
LOW_ORDER_DAMPING = (1e-3, 1e-2)
"""Default ζ range for n < 2 when on: the TWINS values for n = 1 (1e-3) and n = 0 (1e-2)."""


@dataclass(frozen=True)
class SampledInputs:
    """One run's inputs at one contact, passed to the user's linearisation (``contact`` 0 is
    the :class:`Nominal` contact, ``k`` the k-th of ``others``)."""

    run: int
    normal_load: float
    speed: float
    kappa: float
    lambda_: float
    contact_angle: float
    creepage: tuple[float, float, float]
    lateral_position: float
    contact: int = 0
    mu: float = float("nan")
    """μ0 of the contact's friction (NaN if the nominal state has none)."""
    a: float = float("nan")
    b: float = float("nan")
    """Semi-axes (m) at the sampled load (NaN if the nominal state has none)."""


@dataclass(frozen=True)
class TableWheel:
    """A wheel given by its modal-table CSV file, for :func:`monte_carlo`: every run takes the
    modes at its own sampled lateral contact position and contact angle (Table 4's ±5 mm and
    ±0.5°) by interpolation across the tread and rigid transport (``WheelModes.from_table``).
    ``damping``: ``"paper"`` (ζ = 1e-4 for n ≥ 2, ``low_damping`` below) or ``"table"``.
    ``rotation_model``: for ``rotation=True``, ``"gyroscopic"`` (the default when the table
    carries the rotating terms, as tables of :mod:`squeal.wheel` do) or ``"first_order"``."""

    path: str
    side: str = "left"
    damping: str = "paper"
    low_damping: float = 1e-3
    rotation_model: str | None = None

    @cached_property
    def _native(self):
        """The table, read and checked once for every use of this object."""
        t = _squeal._ModalTable.read(str(self.path))
        return t if self.rotation_model is None else t.with_rotation_model(self.rotation_model)

    def at(self, y, contact_angle) -> "WheelModes":
        """The modes at contact position(s) ``y`` (m) and angle(s) (rad)."""
        return WheelModes.from_table(self._native, y, contact_angle, side=self.side, damping=self.damping,
                                     low_damping=self.low_damping)


class FallingFrictionContact:
    """The native linearisation of each run (the default of :func:`monte_carlo`): the creep
    ``model`` (``"fastsim"``, ``"exact"``, ``"she"``, ``"polach"``, ``"linear"``, with its
    ``options`` as in :func:`squeal.contact.creep_force`) with the paper's falling friction
    μ0 (1 − λ e^{−κ/γ}) at the run's sampled state; μ0 and the semi-axes come from each
    contact's nominal state, the semi-axes scaled as N^(1/3) with the sampled load; steel
    ``shear_modulus`` (Pa) and ``poisson``. ``dynamics``: ``"steady"`` (the quasi-static slope at
    every frequency) or ``"nonsteady"`` (FASTSIM only: the linearised non-steady FASTSIM with eq. (1)
    as a law of the local slip and CONTACT's friction memory of ``memory_distance`` (m) and
    ``memory_velocity`` (m/s); docs/mechanics.md). The model is built and checked here, once."""

    def __init__(self, model: str = "fastsim", *, shear_modulus: float = _STEEL_G, poisson: float = _STEEL_NU,
                 dynamics: str = "steady", memory_distance: float = 1e-5, memory_velocity: float = 1e-3,
                 **options):
        from squeal._mechanics import _options

        self.model, self.options = model, dict(options)
        self.shear_modulus, self.poisson = _scalar("shear_modulus", shear_modulus), _scalar("poisson", poisson)
        if dynamics not in ("steady", "nonsteady"):
            raise _bad("dynamics", f'must be "nonsteady" or "steady", got {dynamics!r}')
        if dynamics == "nonsteady" and model != "fastsim":
            raise _bad("dynamics", '"nonsteady" is the non-steady FASTSIM: it needs model="fastsim"')
        self.dynamics = dynamics
        self.memory = (_scalar("memory_distance", memory_distance), _scalar("memory_velocity", memory_velocity))
        self._native = _options(model, self.options)

    def _kwargs(self) -> dict:
        return {"contact_model": self._native, "shear_modulus": self.shear_modulus, "poisson": self.poisson,
                "contact_dynamics": self.dynamics, "memory_distance": self.memory[0],
                "memory_velocity": self.memory[1]}

    def __repr__(self) -> str:
        opts = "".join(f", {k}={v!r}" for k, v in self.options.items())
        return f"FallingFrictionContact({self.model!r}{opts})"


class MonteCarloResult(NamedTuple):
    runs: pl.DataFrame
    """One row per run: sampled inputs, ``n_unstable`` (−1 if failed) and ``error``."""
    instabilities: pl.DataFrame
    """One row per instability: ``run``, closed-loop ``frequency`` (Hz) and ``growth_rate`` (1/s),
    ``crossing_frequency`` (Hz), ``margin``, mode, mechanism."""


def _adapter(linearise: Callable[[SampledInputs], LinearContact]):
    def call(d: dict):
        i = SampledInputs(d["run"], d["normal_load"], d["speed"], d["kappa"], d["lambda"], d["contact_angle"],
                          tuple(d["creepage"]), d["lateral_position"], d["contact"], d["mu"], d["a"], d["b"])
        c = linearise(i)
        if not isinstance(c, LinearContact):
            raise TypeError(f"linearise must return a LinearContact, got {type(c).__name__}")
        jc = c.constant_friction_jacobian
        return (c.normal_load, c.speed, c.normal_stiffness, tuple(c.jacobian.ravel().tolist()),
                tuple(c.steady_force.tolist()), None if jc is None else tuple(jc.ravel().tolist()))

    return call


def monte_carlo(
    wheel: "WheelModes | TableWheel",
    linearise: "FallingFrictionContact | Callable[[SampledInputs], LinearContact] | None",
    nominal: Nominal,
    *,
    rail=None,
    runs: int = 50,
    seed: int = 0,
    threads: int = 0,
    ranges: Ranges | None = None,
    f_min: float = 50.0,
    f_max: float = 10000.0,
    base_points: int = 400,
    progress: bool = True,
    chunk: int | None = None,
    directions: Sequence[str] | None = None,
    rotation: bool = False,
    others: Sequence[ContactNominal] = (),
) -> MonteCarloResult:
    """Monte Carlo of the Nyquist analysis over the Table 4 inputs.

    ``linearise``: a :class:`FallingFrictionContact` (or ``None`` for its defaults) is done
    natively in the worker threads — the nominal states then need ``mu``, ``a`` and ``b``;
    or a user function ``linearise(inputs: SampledInputs) -> LinearContact``, called once
    per run and contact (from worker threads, with the GIL): the escape hatch for a user's
    own contact law. An exception fails that run only (recorded in ``runs.error``).
    Run ``i`` uses ChaCha stream ``i`` of ``seed``: results are identical for any ``threads``
    (0 = all cores; more than the cores are capped at the cores), ``seed`` in [0, 2**64). Runs go in
    chunks with a tqdm progress bar; Ctrl-C stops after the current chunk and raises
    KeyboardInterrupt (the finished runs in its ``partial``). ``wheel``: fixed modes at the contact point
    (:class:`WheelModes`), or a :class:`TableWheel` whose contact point follows each run.
    ``directions``: the coupled contact directions, as in :func:`analyse`. ``rotation``: the
    wheel turns at each run's speed over the rolling radius (``WheelModes.rolling_radius``;
    a :class:`TableWheel` knows it). ``others``: further contacts of the same wheel (the
    wheel modes then have 1 + len(others) contact points; a :class:`TableWheel` places them
    at each run's sampled positions); their sampled inputs are the runs table's columns with
    suffix ``_1``, ``_2``, ….
    """
    from squeal._validate import RUNS_MAX, _count

    _count("runs", runs, high=RUNS_MAX)  # 0 runs is no study; 10**6 is the stated top
    study = MonteCarloStudy(wheel, linearise, nominal, rail=rail, seed=seed, threads=threads, ranges=ranges,
                            f_min=f_min, f_max=f_max, base_points=base_points, directions=directions,
                            rotation=rotation, others=others)
    return study.run(runs, progress=progress, chunk=chunk)


class MonteCarloStudy:
    """A Monte Carlo study built once (arguments as :func:`monte_carlo`), then run in one or
    more calls of :meth:`run`; the native study keeps the grid cache, the worker pool and the
    modal table between them. ``python_calls`` counts the calls into a user linearisation."""

    def __init__(self, wheel, linearise, nominal: Nominal, *, rail=None, seed: int = 0, threads: int = 0,
                 ranges: Ranges | None = None, f_min: float = 50.0, f_max: float = 10000.0,
                 base_points: int = 400, directions: Sequence[str] | None = None, rotation: bool = False,
                 others: Sequence[ContactNominal] = ()):
        if not all(isinstance(o, ContactNominal) for o in others):
            raise _bad("others", "must be ContactNominal values")
        if not isinstance(nominal, Nominal):
            raise _bad("nominal", "must be a Nominal")
        kw: dict = {}
        if isinstance(wheel, TableWheel):
            kw.update(table=wheel._native, side=wheel.side, damping_rule=wheel.damping,
                      low_damping=_scalar("low_damping", wheel.low_damping))
            # labels; the same mode order as every run's modes
            wheel = wheel.at([nominal.lateral_position, *(o.lateral_position for o in others)],
                             [nominal.contact_angle, *(o.contact_angle for o in others)])
        elif isinstance(wheel, WheelModes):
            kw["modes"] = wheel._native
        if not isinstance(wheel, WheelModes) or wheel.n_contacts != 1 + len(others):
            raise _bad("wheel", f"must be WheelModes with {1 + len(others)} contact point(s) or a TableWheel")
        if linearise is None:
            linearise = FallingFrictionContact()
        if isinstance(linearise, FallingFrictionContact):
            kw.update(linearise._kwargs())
        elif callable(linearise):
            kw["linearise"] = _adapter(linearise)
        else:
            raise _bad("linearise", "must be a FallingFrictionContact or a callable")
        for name, v, top in (("threads", threads, None), ("seed", seed, 2**64)):
            if not isinstance(v, int) or isinstance(v, bool) or v < 0 or (top is not None and v >= top):
                raise _bad(name, f"must be an integer in [0, {'2**64' if top else 'inf'}), got {v!r}")
        a, b = _band(f_min, f_max)
        # capped at the cores, as the native pool is (the results do not depend on it)
        threads = min(threads, os.cpu_count() or 1) if threads else 0
        self.threads, self.wheel, self.n_others = threads, wheel, len(others)
        self._native = _squeal._MonteCarlo(
            nominal=nominal._dict(), others=[o._dict() for o in others], ranges=(ranges or Ranges())._dict(),
            seed=seed, rail=_rail(rail)._native, f_min=a, f_max=b, base_points=base_points,
            directions=_directions(directions), rotation=bool(rotation), threads=threads, **kw)

    @property
    def python_calls(self) -> int:
        return self._native.python_calls

    def cancel(self) -> None:
        """Stops a :meth:`run` under way, from any thread (e.g. from a user linearisation):
        every run checks this token before it starts, so the runs not yet started are
        skipped and those under way finish; :meth:`run` then returns the finished runs (the
        ``run`` column says which) and :attr:`cancelled` is True."""
        self._native.cancel()

    @property
    def cancelled(self) -> bool:
        """Whether the last :meth:`run` was cancelled (:meth:`cancel`, or Ctrl-C)."""
        return self._native.cancelled

    def run(self, runs: int = 50, *, start: int = 0, progress: bool = True, chunk: int | None = None
            ) -> MonteCarloResult:
        """Runs ``start .. start + runs``. Ctrl-C (KeyboardInterrupt) stops after the current
        chunk; the finished runs are kept in :attr:`partial` and the exception's ``partial``."""
        for name, v in (("runs", runs), ("start", start)):
            if not isinstance(v, int) or isinstance(v, bool) or v < 0:
                raise _bad(name, f"must be a non-negative integer, got {v!r}")
        # Each chunk is one native call (GIL released, threads joined): large enough to keep
        # the workers busy, small enough for the progress bar and Ctrl-C.
        chunk = chunk or max(32, 16 * (self.threads or os.cpu_count() or 2))
        parts: list[dict] = []
        self.partial: MonteCarloResult | None = None
        self._native.reset()
        bar = None
        if progress:
            from tqdm.auto import tqdm

            bar = tqdm(total=runs, desc="squeal Monte Carlo", unit="run")
        try:
            for lo in range(start, start + runs, chunk):
                part = self._native.run(lo, min(start + runs, lo + chunk))
                parts.append(part)
                if bar is not None:
                    bar.update(len(part["run"]))
                if "interrupt" in part:  # a signal during the chunk, handled after it
                    raise part["interrupt"]
                if self._native.cancelled:
                    break
        except KeyboardInterrupt as e:
            self.partial = e.partial = _collect(parts, self.wheel, self.n_others)
            raise
        finally:
            if bar is not None:
                bar.close()
        return _collect(parts, self.wheel, self.n_others)


_PER_CONTACT = ("normal_load", "kappa", "contact_angle", "xi", "eta", "phi", "lateral_position", "mu")


def _collect(parts: list[dict], wheel: WheelModes, n_others: int = 0) -> MonteCarloResult:
    cols = ("run", "normal_load", "speed", "kappa", "lambda", "contact_angle", "xi", "eta", "phi",
            "lateral_position", "mu", *(f"{c}_{k}" for k in range(1, n_others + 1) for c in _PER_CONTACT), "n_unstable")
    runs = pl.DataFrame(
        {**{c: np.concatenate([p[c] for p in parts]) if parts else [] for c in cols},
         "error": [e for p in parts for e in p["error"]]},
        schema={**{c: pl.Int64 if c in ("run", "n_unstable") else pl.Float64 for c in cols}, "error": pl.Utf8},
    )
    # Sampled wheel modes: per run, one factor and one damping ratio per mode (mode order).
    for c in ("mode_frequency_factor", "mode_damping"):
        if any(c in p for p in parts):
            runs = runs.with_columns(pl.Series(c, [v for p in parts for v in p.get(c, [None] * len(p["run"]))],
                                               dtype=pl.List(pl.Float64)))
    icols = ("run", "frequency", "growth_rate", "crossing_frequency", "margin", "mode", "mode_frequency",
             "effective_damping", "contact_gain")
    inst = pl.DataFrame(
        {**{c: np.concatenate([p["instabilities"][c] for p in parts]) if parts else [] for c in icols},
         "mechanism": [m for p in parts for m in p["instabilities"]["mechanism"]]},
        schema={**{c: pl.Int64 if c in ("run", "mode") else pl.Float64 for c in icols}, "mechanism": pl.Utf8},
    )
    return MonteCarloResult(runs, _label_modes(inst, wheel))
