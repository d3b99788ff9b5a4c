"""Curve-squeal stability: wheel and rail dynamics coupled through the linearised contact.

Conventions (``contact::frames``): contact frame x forward, y lateral (left), z normal into
the wheel; forces on the wheel; relative velocity wheel minus rail. Every quantity is SI,
frequencies in Hz.

* :class:`WheelModes` — mass-normalised modes at the contact point(s), contact frame.
* :class:`RigidRail`, :class:`EulerBernoulliRail`, :class:`TimoshenkoRail`, :class:`TableRail`
  — rail mobilities, ``.mobility(frequency, contact_angle=0.0)`` → complex ``(n, 4, 4)``.
* :func:`analyse` — generalised Nyquist (``method="nyquist"``) or exact closed-loop poles
  (``method="poles"``, rigid rail).
* :func:`monte_carlo` — the paper's Table 4 Monte Carlo around a user linearisation.
"""

from __future__ import annotations

import math
from dataclasses import astuple, dataclass, field
from typing import Sequence

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._linear import LinearContact
from squeal.case import DIRECTIONS
from squeal.errors import InputError

__all__ = [
    "BeamParameters",
    "ContactNominal",
    "DIRECTIONS",
    "EulerBernoulliRail",
    "LinearContact",
    "ModalRail",
    "MonteCarloResult",
    "Nominal",
    "PAPER_DIRECTIONS",
    "Ranges",
    "RigidRail",
    "SampledInputs",
    "TableRail",
    "TableWheel",
    "TimoshenkoRail",
    "WheelModes",
    "analyse",
    "monte_carlo",
]

MODE_TYPES = ("axial", "radial", "circumferential")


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


# --- wheel -----------------------------------------------------------------------------


class WheelModes:
    """Wheel modes at the contact point(s).

    ``frequency`` (Hz) and ``damping`` (viscous ratio ζ, 0 ≤ ζ < 1) of shape ``(n_modes,)``;
    ``shapes`` mass-normalised ``[u_x, u_y, u_z, θ_z]`` (1/√kg, rad/(m·√kg)) in the contact
    frame, ``(n_modes, 4)`` for one contact or ``(n_modes, n_contacts, 4)``. Optional
    ``nodal_diameters`` and ``mode_type`` (axial/radial/circumferential) label the results.
    ``pairs``: the degenerate cos/sin pairs as ``(cos, sin, n)`` mode indices (the sin member
    is the cos member turned by π/(2n) in the direction of rotation), needed for a rotating
    wheel (``rotation=`` of :func:`analyse`); ``rolling_radius`` (m) for the Monte Carlo's
    ``rotation=True``. Both are filled in by :meth:`from_table`.
    """

    def __init__(self, frequency, damping, shapes, *, nodal_diameters=None, mode_type=None, pairs=(),
                 rolling_radius=None):
        f = _finite_array("frequency", frequency, 1)
        z = _finite_array("damping", damping, 1)
        s = _finite_array("shapes", shapes, (2, 3))
        if s.ndim == 2:
            s = s[:, None, :]
        if s.shape[0] != f.size or s.shape[2] != 4:
            raise _bad("shapes", f"must be (n_modes, 4) or (n_modes, n_contacts, 4) with n_modes = {f.size}, got {np.shape(shapes)}")
        if z.shape != f.shape:
            raise _bad("damping", f"shape {z.shape} differs from frequency {f.shape}")
        if np.any(f <= 0):
            raise _bad("frequency", "natural frequencies must be > 0 Hz")
        if np.any(z < 0) or np.any(z >= 1):
            raise _bad("damping", "damping ratios must satisfy 0 <= ζ < 1")
        self.frequency, self.damping, self.shapes = f, z, np.ascontiguousarray(s)
        n = f.size
        self.nodal_diameters = None if nodal_diameters is None else np.asarray(nodal_diameters, dtype=np.int64)
        if self.nodal_diameters is not None and self.nodal_diameters.shape != (n,):
            raise _bad("nodal_diameters", f"must have shape ({n},)")
        try:
            self.pairs = [(int(c), int(s_), int(k)) for c, s_, k in pairs]
        except (TypeError, ValueError):
            raise _bad("pairs", f"must be (cos, sin, n) index triples, got {pairs!r}") from None
        self.rolling_radius = None if rolling_radius is None else _scalar("rolling_radius", rolling_radius,
                                                                          positive=True)
        self.mode_type = None if mode_type is None else [str(t) for t in mode_type]
        if self.mode_type is not None:
            if len(self.mode_type) != n or any(t not in MODE_TYPES for t in self.mode_type):
                raise _bad("mode_type", f"one of {MODE_TYPES} per mode")

    @classmethod
    def from_table(cls, path, y, contact_angle=0.0, *, side: str = "left", damping="paper",
                   low_damping: float = 1e-3) -> "WheelModes":
        """Modes at contact point(s) from a modal-table CSV file (format: docs/stability.md).

        ``y``: lateral position(s) on the wheel profile (m); ``contact_angle`` (rad) per
        contact. Shapes are interpolated across the tread, carried rigidly to the contact
        point and rotated into the contact frame. ``damping``: ``"table"``, ``"paper"``
        (ζ = 1e-4 for n ≥ 2, ``low_damping`` below) or one ratio per mode.
        """
        ys = np.atleast_1d(_finite_array("y", y, (0, 1))).tolist()
        angles = np.broadcast_to(_finite_array("contact_angle", contact_angle, (0, 1)), (len(ys),)).tolist()
        per_mode: list[float] = []
        if not isinstance(damping, str):
            per_mode, damping = _finite_array("damping", damping, 1).tolist(), "per_mode"
        f, z, s, nd, kind, pairs, radius = _squeal._stability_modes_from_table(
            str(path), ys, angles, side, damping, _scalar("low_damping", low_damping), per_mode)
        return cls(f, z, np.asarray(s).reshape(len(f), len(ys), 4), nodal_diameters=nd, mode_type=kind,
                   pairs=pairs, rolling_radius=radius)

    @property
    def n_modes(self) -> int:
        return self.frequency.size

    @property
    def n_contacts(self) -> int:
        return self.shapes.shape[1]

    def _args(self):
        return self.frequency.tolist(), self.damping.tolist(), self.n_contacts, self.shapes.ravel().tolist()

    def _rot(self, rotation: float = 0.0):
        return self.pairs, _scalar("rotation", rotation), self.rolling_radius

    def mobility(self, frequency, rotation: float = 0.0) -> np.ndarray:
        """Y(ω) = Σ iω ψψᵀ/(ω_r² − ω² + 2iζω_rω), complex ``(n, 4·n_contacts, 4·n_contacts)``;
        with ``rotation`` (rad/s) the pairs as travelling waves (see :func:`analyse`)."""
        f = _finite_array("frequency", frequency, (0, 1)).reshape(-1)
        m = 4 * self.n_contacts
        y = _squeal._stability_wheel_mobility(*self._args(), self._rot(rotation), f)
        return np.asarray(y).reshape(f.size, m, m)


# --- rail ------------------------------------------------------------------------------


@dataclass(frozen=True)
class BeamParameters:
    """Rail bending in one direction on a two-layer support (per unit length of rail)."""

    young: float
    shear: float
    inertia: float
    area: float
    shear_coefficient: float
    density: float
    pad_stiffness: float
    pad_loss: float
    sleeper_mass: float
    ballast_stiffness: float
    ballast_loss: float

    @staticmethod
    def uic60_vertical() -> "BeamParameters":
        """UIC60 on concrete sleepers, vertical (values and sources: docs/stability.md)."""
        return BeamParameters(*_squeal._stability_rail_defaults()[0])

    @staticmethod
    def uic60_lateral() -> "BeamParameters":
        return BeamParameters(*_squeal._stability_rail_defaults()[1])

    def _list(self) -> list[float]:
        return [_scalar(f"{k}", v) for k, v in zip(self.__dataclass_fields__, astuple(self))]


class _Rail:
    _kind = "rigid"

    def _spec(self):
        return (self._kind, [], [], [], [], [])

    def mobility(self, frequency, contact_angle: float = 0.0) -> np.ndarray:
        """Point mobility (m/(N·s)) in the contact frame, complex ``(n, 4, 4)``."""
        f = _finite_array("frequency", frequency, (0, 1)).reshape(-1)
        if np.any(f <= 0):
            raise _bad("frequency", "must be > 0 Hz")
        a = _scalar("contact_angle", contact_angle)
        out = _squeal._stability_rail_mobility(self._spec(), np.ascontiguousarray(f), a)
        return np.asarray(out).reshape(-1, 4, 4)


class RigidRail(_Rail):
    """An immobile rail."""


@dataclass(frozen=True)
class _BeamRail(_Rail):
    vertical: BeamParameters = field(default_factory=BeamParameters.uic60_vertical)
    lateral: BeamParameters = field(default_factory=BeamParameters.uic60_lateral)

    def _spec(self):
        return (self._kind, self.vertical._list(), self.lateral._list(), [], [], [])


class EulerBernoulliRail(_BeamRail):
    """Infinite Euler–Bernoulli rail in vertical and lateral bending (UIC60 defaults).

    Set ``pad_stiffness=0`` in both directions for a free rail: Y = (1 − i)/(4 m c_B).
    """

    _kind = "euler_bernoulli"


class TimoshenkoRail(_BeamRail):
    """Infinite Timoshenko rail on pad / sleeper / ballast, vertical and lateral (UIC60 defaults)."""

    _kind = "timoshenko"


class TableRail(_Rail):
    """User FRF table: ``frequency`` (n,) increasing, ``mobility`` complex (n, 4, 4) in the
    track frame (x, y, z, spin), linearly interpolated and rotated by the contact angle."""

    _kind = "table"

    def __init__(self, frequency, mobility):
        f = _finite_array("frequency", frequency, 1)
        y = np.asarray(mobility, dtype=complex)
        if y.shape != (f.size, 4, 4):
            raise _bad("mobility", f"must have shape ({f.size}, 4, 4), got {y.shape}")
        if not np.all(np.isfinite(y)):
            raise _bad("mobility", "must be finite")
        if f.size < 2 or np.any(np.diff(f) <= 0):
            raise _bad("frequency", "need >= 2 strictly increasing frequencies")
        self.frequency, self.values = f, y

    def _spec(self):
        v = self.values.ravel()
        return (self._kind, [], [], self.frequency.tolist(), v.real.tolist(), v.imag.tolist())


class ModalRail(_Rail):
    """Rail modes at the rail head (e.g. a finite track section from an FE model):
    ``frequency`` (Hz) and ``damping`` (ζ) per mode, mass-normalised ``shapes`` (n, 4) in the
    track frame ``[x, y, z, spin]`` (z vertical), rotated into each contact frame by its
    contact angle. The exact poles (``method="poles"``) accept it, as they do the rigid rail."""

    _kind = "modal"

    def __init__(self, frequency, damping, shapes):
        self.modes = WheelModes(frequency, damping, shapes)  # same checks as wheel modes
        if self.modes.n_contacts != 1:
            raise _bad("shapes", "modal rail shapes are (n_modes, 4) at the rail head")

    def _spec(self):
        m = self.modes
        return (self._kind, m.frequency.tolist(), m.damping.tolist(), [], m.shapes.ravel().tolist(), [])


def _rail(rail) -> _Rail:
    if rail is None:
        return RigidRail()
    if not isinstance(rail, _Rail):
        raise _bad("rail", f"must be a rail model (RigidRail, TimoshenkoRail, ...), got {type(rail).__name__}")
    return rail


# --- analysis --------------------------------------------------------------------------


def _contact_spec(c, angle: float):
    if not isinstance(c, LinearContact):
        raise _bad("contact", f"must be a LinearContact, got {type(c).__name__}")
    return (c.normal_load, c.speed, c.normal_stiffness, c.jacobian.ravel().tolist(), c.steady_force.tolist(), angle)


def _contacts(contact, contact_angle, n_contacts: int):
    cs = list(contact) if isinstance(contact, (list, tuple)) else [contact]
    angles = list(contact_angle) if isinstance(contact_angle, (list, tuple, np.ndarray)) else [contact_angle] * len(cs)
    if len(cs) != n_contacts:
        raise _bad("contact", f"{len(cs)} contact(s) given, the wheel shapes are for {n_contacts}")
    if len(angles) != len(cs):
        raise _bad("contact_angle", "one angle per contact")
    return [_contact_spec(c, _scalar("contact_angle", a)) for c, a in zip(cs, angles)]


def _band(f_min, f_max):
    a, b = _scalar("f_min", f_min, positive=True), _scalar("f_max", f_max, positive=True)
    if a >= b:
        raise _bad("f_min", f"must be < f_max, got {a} >= {b}")
    return a, b


PAPER_DIRECTIONS = ("lateral", "normal", "spin")
"""The paper's model: axial and radial receptances (its Fig. 2), no longitudinal coupling."""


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


def _label_modes(df: pl.DataFrame, wheel: WheelModes) -> pl.DataFrame:
    idx = df["mode"].to_numpy()
    nd = [None] * idx.size if wheel.nodal_diameters is None else wheel.nodal_diameters[idx]
    mt = [None] * idx.size if wheel.mode_type is None else [wheel.mode_type[i] for i in idx]
    return df.with_columns(
        pl.Series("nodal_diameters", nd, dtype=pl.Int64),
        pl.Series("mode_type", mt, dtype=pl.Utf8),
    )


def analyse(
    wheel: WheelModes,
    contact: LinearContact | Sequence[LinearContact],
    *,
    rail=None,
    f_min: float = 50.0,
    f_max: float = 10000.0,
    method: str = "nyquist",
    contact_angle: float | Sequence[float] = 0.0,
    base_points: int = 400,
    directions: Sequence[str] | None = None,
    rotation: float = 0.0,
) -> pl.DataFrame:
    """Stability of the wheel/rail/contact loop.

    ``method="nyquist"``: one row per predicted instability — ``frequency`` (Hz, crossing of
    the real axis beyond +1), ``margin`` (real part of the eigenvalue there, > 1), ``mode``
    (index of the dominant wheel mode), ``mode_frequency``, ``nodal_diameters``,
    ``mode_type``, ``effective_damping`` (ζ − ψᵀA_vψ/2ω of that mode, or of the most
    negatively damped combination of its degenerate cos/sin pair) and ``mechanism``
    (``falling_friction`` if that is negative, else ``mode_coupling``).
    ``directions``: the contact directions coupled (:data:`DIRECTIONS`, default all four;
    :data:`PAPER_DIRECTIONS` is the paper's model without longitudinal coupling).
    ``rotation``: angular speed of the wheel (rad/s, V/r; > 0 rolling forward; default 0, at
    rest): its cos/sin pairs (``wheel.pairs``) split into waves at f ∓ nΩ/2π.
    ``method="poles"`` (rigid or :class:`ModalRail`): unstable closed-loop eigenvalues as ``frequency``
    (Hz) and ``growth_rate`` (1/s). ``contact`` may be a list (two contacts on one wheel).
    """
    if not isinstance(wheel, WheelModes):
        raise _bad("wheel", f"must be WheelModes, got {type(wheel).__name__}")
    rail = _rail(rail)
    a, b = _band(f_min, f_max)
    cs = _contacts(contact, contact_angle, wheel.n_contacts)
    dirs = _directions(directions)
    if method == "poles":
        f, g = _squeal._stability_poles(*wheel._args(), cs, rail._spec(), dirs, wheel._rot(rotation))
        keep = (np.asarray(g) > 0) & (np.asarray(f) >= 0)
        return pl.DataFrame({"frequency": np.asarray(f)[keep], "growth_rate": np.asarray(g)[keep]})
    if method != "nyquist":
        raise _bad("method", f'must be "nyquist" or "poles", got {method!r}')
    if not isinstance(base_points, int) or base_points < 2:
        raise _bad("base_points", "must be an integer >= 2")
    d = _squeal._stability_nyquist(*wheel._args(), cs, rail._spec(), a, b, base_points, dirs, wheel._rot(rotation))
    df = pl.DataFrame(
        {k: d[k] for k in ("frequency", "margin", "mode", "mode_frequency", "effective_damping", "mechanism", "branch")},
        schema={"frequency": pl.Float64, "margin": pl.Float64, "mode": pl.Int64, "mode_frequency": pl.Float64,
                "effective_damping": pl.Float64, "mechanism": pl.Utf8, "branch": pl.Int64},
    )
    return _label_modes(df, wheel)


def crossings(wheel: WheelModes, contact, *, rail=None, f_min=50.0, f_max=10000.0, contact_angle=0.0,
              base_points: int = 400, directions: Sequence[str] | None = None,
              rotation: float = 0.0) -> pl.DataFrame:
    """Every crossing of the real axis beyond +1 by a tracked eigenvalue branch
    (``downward`` destabilising, upward stabilising); their net count is the number of
    unstable closed-loop pairs."""
    rail = _rail(rail)
    a, b = _band(f_min, f_max)
    cs = _contacts(contact, contact_angle, wheel.n_contacts)
    d = _squeal._stability_nyquist(*wheel._args(), cs, rail._spec(), a, b, base_points, _directions(directions),
                                   wheel._rot(rotation))
    return pl.DataFrame(
        {"frequency": d["crossing_frequency"], "real": d["crossing_real"], "branch": d["crossing_branch"],
         "downward": d["crossing_downward"]},
        schema={"frequency": pl.Float64, "real": pl.Float64, "branch": pl.Int64, "downward": pl.Boolean},
    )


# The Monte Carlo of Table 4 lives in its own module; its names are part of this API.
from squeal._montecarlo import (  # noqa: E402  (needs the definitions above)
    ContactNominal,
    MonteCarloResult,
    Nominal,
    Ranges,
    SampledInputs,
    TableWheel,
    monte_carlo,
)
