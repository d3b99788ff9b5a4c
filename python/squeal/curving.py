"""Quasi-static curving: the steady state of a whole train in a constant curve.

Replaces the multibody run to steady state of the paper's first step by a direct solve
(Newton–Raphson with continuation from tangent track) and returns what the squeal model
needs per contact patch: angle of attack, contact position and angle, normal force,
semi-axes, creepages and creep forces.

Frames and signs (``contact::frames``): track ``x`` forward, ``y`` to the left, ``z`` up in
the canted plane; contact frame rotated by the contact angle about ``x`` with the normal
into the wheel; forces on the wheel; creepages of the wheel relative to the rail. The
angle of attack is the wheelset yaw towards the outer rail. All quantities are SI.

Contact geometry: by default the vehicle's wheel profiles (S1002) on the track's rails
(60E1) from :mod:`squeal.contact` (multi-Hertzian zones at every gap minimum); the
two-cone stand-in (:class:`TwoCone`) stays selectable for closed-form checks.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Mapping

import polars as pl

from squeal import _squeal
from squeal.errors import InputError

#: Track defaults (gauge, rail distance, rail, inclination, μ), defined once in the curving crate.
_TRACK: dict = dict(_squeal.TRACK_DEFAULTS)

__all__ = ["Vehicle", "Track", "TwoCone", "CurvingResult", "solve", "balance_speed", "builtin_names"]


def _bad(name: str, reason: str) -> InputError:
    return InputError(f"invalid argument `{name}`: {reason}")


def _number(name: str, value: Any) -> float:
    """A real number (its value is checked in Rust)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _bad(name, f"must be a number, got {value!r}")
    return float(value)


def _real(name: str, value: Any, *, positive: bool = False, non_negative: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _bad(name, f"must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise _bad(name, f"must be finite, got {v}")
    if positive and v <= 0:
        raise _bad(name, f"must be > 0, got {v}")
    if non_negative and v < 0:
        raise _bad(name, f"must be >= 0, got {v}")
    return v


# --- vehicles ----------------------------------------------------------------------------


class Vehicle:
    """A vehicle or train: rigid bodies, wheelsets and suspension elements (see
    ``docs/curving.md`` for the format). Build with :meth:`builtin`, :meth:`from_toml` or
    :meth:`from_dict`; the data are parsed and validated once, in Rust (``_native``)."""

    def __init__(self, native: "_squeal._Vehicle") -> None:
        if not isinstance(native, _squeal._Vehicle):
            raise _bad("vehicle", "build it with Vehicle.builtin, Vehicle.from_toml or Vehicle.from_dict")
        self._native = native
        self.name: str = native.name
        self.description: str = native.description
        self.bodies: list[str] = list(native.bodies)
        self.wheelsets: list[str] = list(native.wheelsets)
        self.mass: float = native.mass
        """Total mass (kg)."""

    @classmethod
    def builtin(cls, name: str) -> "Vehicle":
        """A built-in vehicle: ``x60``, ``manchester-v1``, ``wheelset``, ``bogie``."""
        if not isinstance(name, str):
            raise _bad("name", f"must be a string, got {name!r}")
        return cls(_squeal._Vehicle.builtin(name))

    @classmethod
    def from_toml(cls, path: str | os.PathLike[str]) -> "Vehicle":
        """Read a TOML vehicle file."""
        if not isinstance(path, (str, os.PathLike)):
            raise _bad("path", f"must be a file path, got {path!r}")
        return cls(_squeal._Vehicle.read(os.fspath(path)))

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Vehicle":
        """The same structure as the TOML file, as nested dicts and lists."""
        if not isinstance(d, Mapping):
            raise _bad("d", f"must be a mapping, got {type(d).__name__}")
        return cls(_squeal._Vehicle.from_dict(dict(d)))

    def to_toml(self) -> str:
        """The vehicle's TOML text."""
        return self._native.toml

    def __repr__(self) -> str:
        return (f"Vehicle({self.name!r}: {len(self.bodies)} bodies, {len(self.wheelsets)} wheelsets, "
                f"{self.mass:.0f} kg)")


def builtin_names() -> list[str]:
    """Names accepted by :meth:`Vehicle.builtin`."""
    return list(_squeal.curving_builtin_names())


# --- track -------------------------------------------------------------------------------


@dataclass(frozen=True)
class Track:
    """A constant curve. ``radius`` (m, ``math.inf`` for tangent track), ``cant`` (m, height
    of the outer rail), ``direction`` ``"left"`` or ``"right"``, ``gauge`` (m), ``rail``
    profile name (``None`` = 60E1), ``inclination`` (tan), ``friction`` on both rails or
    ``(left, right)``, optional ``gauge_face_friction`` for contacts steeper than 45°,
    ``rail_distance`` between rail centres for the cant angle (m)."""

    radius: float
    cant: float
    direction: str = _TRACK["direction"]
    gauge: float = _TRACK["gauge"]
    rail: str | None = None
    inclination: float = _TRACK["inclination"]
    friction: float | tuple[float, float] = _TRACK["friction"]
    gauge_face_friction: float | None = None
    rail_distance: float = _TRACK["rail_distance"]

    def __init__(self, radius: float, cant: float, *, direction: str = _TRACK["direction"],
                 gauge: float = _TRACK["gauge"], rail: str | None = None, inclination: float = _TRACK["inclination"],
                 friction: float | tuple[float, float] = _TRACK["friction"], gauge_face_friction: float | None = None,
                 rail_distance: float = _TRACK["rail_distance"]) -> None:
        # Only types are checked here; every value is checked once, by the Rust track.
        mu = tuple(friction) if isinstance(friction, (tuple, list)) else (friction, friction)
        if len(mu) != 2:
            raise _bad("friction", "must be a number or a (left, right) pair")
        if not isinstance(direction, str):
            raise _bad("direction", f'must be "left" or "right", got {direction!r}')
        if rail is not None and not isinstance(rail, str):
            raise _bad("rail", f"must be a profile name or None, got {rail!r}")
        values = {"radius": _number("radius", radius), "cant": _number("cant", cant), "direction": direction,
                  "gauge": _number("gauge", gauge), "rail": rail or _TRACK["rail"],
                  "inclination": _number("inclination", inclination),
                  "friction": (_number("friction", mu[0]), _number("friction", mu[1])),
                  "gauge_face_friction": None if gauge_face_friction is None
                  else _number("gauge_face_friction", gauge_face_friction),
                  "rail_distance": _number("rail_distance", rail_distance)}
        native = _squeal._Track(values["radius"], values["cant"], **{k: v for k, v in values.items()
                                                                   if k not in ("radius", "cant")})
        for k, v in values.items():
            object.__setattr__(self, k, v)
        object.__setattr__(self, "_native", native)

    @property
    def cant_angle(self) -> float:
        """Cant angle ``asin(cant / rail_distance)`` (rad, unsigned)."""
        return self._native.cant_angle

    def cant_deficiency(self, speed: float) -> float:
        """Non-compensated lateral acceleration in the track plane at ``speed`` (m/s²),
        positive towards the outside of the curve."""
        return self._native.cant_deficiency_acceleration(_real("speed", speed, positive=True))


def balance_speed(track: Track) -> float:
    """Speed (m/s) with no resultant of gravity and centrifugal force in the plane of the
    rails: ``V² = g R tan(asin(h/s))`` (the curving crate's ``Track::balance_speed``)."""
    if not isinstance(track, Track):
        raise _bad("track", f"must be a squeal.curving.Track, got {type(track).__name__}")
    return track._native.balance_speed


@dataclass(frozen=True)
class TwoCone:
    """Stand-in wheel/rail geometry: tread cone of ``conicity`` and a flange cone of
    ``flange_angle`` (rad) touching the rail's gauge corner at a lateral shift of
    ``flange_clearance`` (m; ``math.inf`` for flangeless wheels)."""

    conicity: float = 0.05
    flange_angle: float = math.radians(70.0)
    flange_clearance: float = 0.006


# --- solve -------------------------------------------------------------------------------


@dataclass(frozen=True)
class CurvingResult:
    wheelsets: pl.DataFrame
    """Per wheelset: axle (1 = front), name, lateral (m), vertical (m), roll (rad), yaw (rad),
    angle_of_attack (rad, towards the outer rail), spin (rad/s)."""
    contacts: pl.DataFrame
    """Per contact patch: axle, side ("left"/"right"), inner, contact (index on the wheel),
    normal_force (N), angle_of_attack (rad), contact_angle (rad; strip-wise: of the patch's
    load-weighted normal), flank_angle (rad, the patch's steepest loaded strip: flange
    contact when above 45°), rolling_radius, wheel_y, rail_y, y, z (m; strip-wise: the load
    centre), penetration (m; strip-wise: the deepest strip's), a, b (m; strip-wise: of the
    equivalent Hertz ellipse), friction, xi, eta (-), phi (1/m), fx, fy (N), mz (N m),
    t_gamma (N)."""
    wheels: pl.DataFrame
    """Per wheel: axle, side, inner, y_force, q_force (N, track axes, rail on wheel),
    y_over_q (positive when the rail pushes the wheel towards the track centre) and
    nadal_limit (Nadal's flange-climbing limit of y_over_q at the steepest flange angle and
    the flange contact's μ; NaN without flange contact)."""
    bodies: pl.DataFrame
    """Per body: name, wheelset, x, y, z (m), roll, pitch, yaw (rad) in its local track frame."""
    elements: pl.DataFrame
    """Per suspension element: name, body_a, body_b, deflection dx, dy, dz of b relative to
    a (m, static part included) and force fx, fy, fz on a (N, bump stops included), in the
    element's track axes."""
    iterations: int
    """Newton iterations, all continuation steps together."""
    residual: float
    """Largest equation residual relative to the mean wheel load (N/N, N m/(N m))."""
    continuation_steps: int
    unknowns: int
    lateral_contact_force: float
    """Sum of the lateral contact forces on the wheelsets (N)."""
    lateral_inertial_force: float
    """Sum of gravity + centrifugal force along the bodies' lateral axes (N)."""
    state: Any = None
    """Opaque native state: pass the result as ``start=`` to warm-start a neighbouring solve."""


_CREEP_MODELS = ("she", "linear", "fastsim", "polach")


def solve(vehicle: Vehicle, track: Track, speed: float, *, creep_model: str = "she",
          geometry: TwoCone | None = None, tolerance: float = 1e-7, max_iterations: int = 60,
          level: bool = True, start: CurvingResult | None = None,
          contact: str = "strips") -> CurvingResult:
    """Steady curving of ``vehicle`` on ``track`` at ``speed`` (m/s).

    ``creep_model`` (laws of :mod:`squeal.contact`): ``"she"`` (Shen–Hedrick–Elkins),
    ``"linear"`` (Kalker), ``"fastsim"`` (20 × 20, parabolic bound) or ``"polach"``
    (Polach 1999). ``geometry``: ``None`` for the wheelsets' profiles (S1002) on the
    track's rail (60E1/UIC60) at its gauge and inclination, or a :class:`TwoCone`
    stand-in (closed-form validations). ``level``: preload the springs so that every body sits at its
    nominal height in the tangent-track static equilibrium (air-spring levelling); body
    displacements are then counted from that equilibrium. ``tolerance`` is relative to the
    mean wheel load, ``max_iterations`` per Newton solve. ``start``: a neighbouring
    result of the same vehicle on the same rails (other radius, cant, speed, μ): the solve
    continues from it instead of from tangent track (same steady state, a fraction of the
    time). Raises :class:`squeal.ConvergenceError` with the residual, iteration count,
    worst equation, the continuation ``fraction`` reached, the ``limit`` that stopped it
    (wheel lift, flange climbing, Nadal's limit, a service-envelope limit) and the last
    converged ``state``. ``contact`` (real profiles only): ``"strips"`` (strip-wise,
    Hertz-calibrated, continuous in the pose; one patch per connected contact region) or
    ``"multi-hertz"`` (one Hertz zone per gap minimum, the model before issue 17)."""
    if not isinstance(vehicle, Vehicle):
        raise _bad("vehicle", f"must be a squeal.curving.Vehicle, got {type(vehicle).__name__}")
    if not isinstance(track, Track):
        raise _bad("track", f"must be a squeal.curving.Track, got {type(track).__name__}")
    speed = _real("speed", speed, positive=True)
    if creep_model not in _CREEP_MODELS:
        raise _bad("creep_model", f"must be one of {_CREEP_MODELS}, got {creep_model!r}")
    two_cone = geometry is not None
    g = geometry if geometry is not None else TwoCone()
    if not isinstance(g, TwoCone):
        raise _bad("geometry", f"must be a TwoCone or None, got {type(g).__name__}")
    tolerance = _real("tolerance", tolerance, positive=True)
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, int) or max_iterations < 1:
        raise _bad("max_iterations", f"must be a positive integer, got {max_iterations!r}")
    if start is not None and not (isinstance(start, CurvingResult) and start.state is not None):
        raise _bad("start", f"must be a CurvingResult of squeal.curving.solve or None, got {type(start).__name__}")
    if not isinstance(contact, str):
        raise _bad("contact", f"must be 'strips' or 'multi-hertz', got {contact!r}")
    flange = g.flange_clearance
    if not (isinstance(flange, (int, float)) and (math.isinf(flange) or flange > 0)):
        raise _bad("flange_clearance", f"must be > 0 or inf, got {flange!r}")
    r = _squeal.curving_solve(
        vehicle._native, track._native, speed, creep_model, two_cone, _real("conicity", g.conicity, non_negative=True),
        _real("flange_angle", g.flange_angle, positive=True), float(flange), tolerance, max_iterations,
        bool(level), None if start is None else start.state, contact)
    side = pl.col("side").replace_strict({0: "left", 1: "right"}, return_dtype=pl.String)
    contacts = pl.DataFrame(r["contacts"]).with_columns(side)
    wheels = pl.DataFrame(r["wheels"]).with_columns(side)
    return CurvingResult(
        wheelsets=pl.DataFrame(r["wheelsets"]), contacts=contacts, wheels=wheels,
        bodies=pl.DataFrame(r["bodies"]), elements=pl.DataFrame(r["elements"]), iterations=int(r["iterations"]), residual=float(r["residual"]),
        continuation_steps=int(r["continuation_steps"]), unknowns=int(r["unknowns"]),
        lateral_contact_force=float(r["lateral_contact_force"]),
        lateral_inertial_force=float(r["lateral_inertial_force"]), state=r["state"])
