"""The paper's Table 4 Monte Carlo around a user linearisation (public through
:mod:`squeal.stability`): uniform inputs around the nominal steady state, one linearisation
per contact and one Nyquist sweep per run, in Rust worker threads with the GIL released.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Callable, NamedTuple, Sequence

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._linear import LinearContact
from squeal.stability import WheelModes, _bad, _band, _directions, _finite_array, _label_modes, _rail, _scalar

@dataclass(frozen=True)
class Nominal:
    """Nominal inputs (the paper's Table 3): N (N), V (m/s), κ and λ of the falling factor
    ``1 − λ e^{−κ/γ}``, contact angle (rad), creepages (ξ, η, φ [1/m]), lateral position (m)."""

    normal_load: float
    speed: float
    kappa: float
    contact_angle: float
    creepage: tuple[float, float, float]
    lambda_: float = 0.65
    lateral_position: float = 0.0

    def _list(self) -> list[float]:
        c = _finite_array("creepage", self.creepage, 1)
        if c.shape != (3,):
            raise _bad("creepage", "must be (xi, eta, phi)")
        return [_scalar("normal_load", self.normal_load, positive=True), _scalar("speed", self.speed, positive=True),
                _scalar("kappa", self.kappa, positive=True), _scalar("lambda_", self.lambda_),
                _scalar("contact_angle", self.contact_angle), *c.tolist(),
                _scalar("lateral_position", self.lateral_position)]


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

    def _list(self) -> list[float]:
        c = _finite_array("others.creepage", self.creepage, 1)
        if c.shape != (3,):
            raise _bad("others.creepage", "must be (xi, eta, phi)")
        return [_scalar("others.normal_load", self.normal_load, positive=True),
                _scalar("others.kappa", self.kappa, positive=True), _scalar("others.contact_angle", self.contact_angle),
                *c.tolist(), _scalar("others.lateral_position", self.lateral_position)]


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

    def _list(self) -> list[float]:
        c = _finite_array("ranges.creepage", self.creepage, 1)
        return [self.normal_load, self.speed, self.kappa, self.contact_angle, *c.tolist(), self.lateral_position]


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


@dataclass(frozen=True)
class TableWheel:
    """A wheel given by its modal-table CSV file, for :func:`monte_carlo`: every run takes the
    modes at its own sampled lateral contact position and contact angle (Table 4's ±5 mm and
    ±0.5°) by interpolation across the tread and rigid transport (``WheelModes.from_table``).
    ``damping``: ``"paper"`` (ζ = 1e-4 for n ≥ 2, ``low_damping`` below) or ``"table"``."""

    path: str
    side: str = "left"
    damping: str = "paper"
    low_damping: float = 1e-3

    def at(self, y, contact_angle) -> "WheelModes":
        """The modes at contact position(s) ``y`` (m) and angle(s) (rad)."""
        return WheelModes.from_table(self.path, y, contact_angle, side=self.side, damping=self.damping,
                                     low_damping=self.low_damping)


class MonteCarloResult(NamedTuple):
    runs: pl.DataFrame
    """One row per run: sampled inputs, ``n_unstable`` (−1 if failed) and ``error``."""
    instabilities: pl.DataFrame
    """One row per instability: ``run``, ``frequency``, ``margin``, mode, mechanism."""


def _adapter(linearise: Callable[[SampledInputs], LinearContact]):
    def call(d: dict):
        i = SampledInputs(d["run"], d["normal_load"], d["speed"], d["kappa"], d["lambda"], d["contact_angle"],
                          tuple(d["creepage"]), d["lateral_position"], d["contact"])
        c = linearise(i)
        if not isinstance(c, LinearContact):
            raise TypeError(f"linearise must return a LinearContact, got {type(c).__name__}")
        return (c.normal_load, c.speed, c.normal_stiffness, c.jacobian.ravel().tolist(), c.steady_force.tolist())

    return call


def monte_carlo(
    wheel: "WheelModes | TableWheel",
    linearise: Callable[[SampledInputs], LinearContact],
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

    ``linearise(inputs: SampledInputs) -> LinearContact`` is called once per run (from worker
    threads, with the GIL); an exception fails that run only (recorded in ``runs.error``).
    Run ``i`` uses ChaCha stream ``i`` of ``seed``: results are identical for any ``threads``
    (0 = all cores). Runs go in chunks with a tqdm progress bar; Ctrl-C stops after the
    current chunk and raises KeyboardInterrupt. ``wheel``: fixed modes at the contact point
    (:class:`WheelModes`), or a :class:`TableWheel` whose contact point follows each run.
    ``directions``: the coupled contact directions, as in :func:`analyse`. ``rotation``: the
    wheel turns at each run's speed over the rolling radius (``WheelModes.rolling_radius``;
    a :class:`TableWheel` knows it). ``others``: further contacts of the same wheel (the
    wheel modes then have 1 + len(others) contact points; a :class:`TableWheel` places them
    at each run's sampled positions); their sampled inputs are the runs table's columns with
    suffix ``_1``, ``_2``, ….
    """
    table = None
    if isinstance(wheel, TableWheel):
        table = (str(wheel.path), wheel.side, wheel.damping, _scalar("low_damping", wheel.low_damping))
    if not all(isinstance(o, ContactNominal) for o in others):
        raise _bad("others", "must be ContactNominal values")
    if isinstance(wheel, TableWheel):
        wheel = wheel.at([nominal.lateral_position, *(o.lateral_position for o in others)],
                         [nominal.contact_angle, *(o.contact_angle for o in others)])  # labels; same mode order
    if not isinstance(wheel, WheelModes) or wheel.n_contacts != 1 + len(others):
        raise _bad("wheel", f"must be WheelModes with {1 + len(others)} contact point(s) or a TableWheel")
    if not callable(linearise):
        raise _bad("linearise", "must be callable")
    if not isinstance(nominal, Nominal):
        raise _bad("nominal", "must be a Nominal")
    for name, v in (("runs", runs), ("threads", threads), ("seed", seed)):
        if not isinstance(v, int) or v < 0:
            raise _bad(name, f"must be a non-negative integer, got {v!r}")
    rail = _rail(rail)
    a, b = _band(f_min, f_max)
    dirs = _directions(directions)
    nom, rng = nominal._list(), (ranges or Ranges())._list()
    # Each chunk is one native call (GIL released, threads joined): large enough to keep the
    # workers busy, small enough for the progress bar and Ctrl-C.
    chunk = chunk or max(16, 4 * (threads or os.cpu_count() or 2))
    fn = _adapter(linearise)
    parts = []
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=runs, desc="squeal Monte Carlo", unit="run")
    try:
        for start in range(0, runs, chunk):
            stop = min(runs, start + chunk)
            parts.append(_squeal._stability_monte_carlo(
                wheel.frequency.tolist(), wheel.damping.tolist(), wheel.shapes.ravel().tolist(), fn, nom, rng,
                rail._spec(), a, b, base_points, seed, start, stop, threads, table, dirs, wheel._rot(), bool(rotation),
                [o._list() for o in others]))
            if bar is not None:
                bar.update(stop - start)
    finally:
        if bar is not None:
            bar.close()
    return _collect(parts, wheel, len(others))


_PER_CONTACT = ("normal_load", "kappa", "contact_angle", "xi", "eta", "phi", "lateral_position")


def _collect(parts: list[dict], wheel: WheelModes, n_others: int = 0) -> MonteCarloResult:
    cols = ("run", "normal_load", "speed", "kappa", "lambda", "contact_angle", "xi", "eta", "phi",
            "lateral_position", *(f"{c}_{k}" for k in range(1, n_others + 1) for c in _PER_CONTACT), "n_unstable")
    runs = pl.DataFrame(
        {**{c: np.concatenate([p[c] for p in parts]) if parts else [] for c in cols},
         "error": [e for p in parts for e in p["error"]]},
        schema={**{c: pl.Int64 if c in ("run", "n_unstable") else pl.Float64 for c in cols}, "error": pl.Utf8},
    )
    icols = ("run", "frequency", "margin", "mode", "mode_frequency", "effective_damping")
    inst = pl.DataFrame(
        {**{c: np.concatenate([p["instabilities"][c] for p in parts]) if parts else [] for c in icols},
         "mechanism": [m for p in parts for m in p["instabilities"]["mechanism"]]},
        schema={**{c: pl.Int64 if c in ("run", "mode") else pl.Float64 for c in icols}, "mechanism": pl.Utf8},
    )
    return MonteCarloResult(runs, _label_modes(inst, wheel))
