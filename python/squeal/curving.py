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
from typing import Any, Mapping, Sequence

import polars as pl

from squeal import _squeal
from squeal.errors import InputError

__all__ = ["Vehicle", "Track", "TwoCone", "CurvingResult", "solve", "balance_speed", "builtin_names"]


def _bad(name: str, reason: str) -> InputError:
    return InputError(f"invalid argument `{name}`: {reason}")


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


def _toml_value(v: Any, where: str) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return repr(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, Mapping):
        return "{ " + ", ".join(f"{_toml_key(k, where)} = {_toml_value(x, f'{where}.{k}')}" for k, x in v.items()) + " }"
    if isinstance(v, Sequence):
        return "[" + ", ".join(_toml_value(x, f"{where}[{i}]") for i, x in enumerate(v)) + "]"
    try:  # numpy scalars
        return _toml_value(v.item(), where)
    except AttributeError:
        raise _bad(where, f"unsupported value {v!r}") from None


def _toml_key(k: Any, where: str) -> str:
    if not isinstance(k, str):
        raise _bad(where, f"keys must be strings, got {k!r}")
    return k if k.replace("_", "").replace("-", "").isalnum() else _toml_value(k, where)


def _dict_to_toml(d: Mapping[str, Any]) -> str:
    """Top-level scalars first, then each list of tables as ``[[key]]`` blocks."""
    head, blocks = [], []
    for k, v in d.items():
        key = _toml_key(k, "vehicle")
        if isinstance(v, Sequence) and not isinstance(v, str) and v and all(isinstance(x, Mapping) for x in v):
            for i, item in enumerate(v):
                lines = [f"[[{key}]]"]
                lines += [f"{_toml_key(a, f'{k}[{i}]')} = {_toml_value(b, f'{k}[{i}].{a}')}" for a, b in item.items()]
                blocks.append("\n".join(lines))
        else:
            head.append(f"{key} = {_toml_value(v, k)}")
    return "\n".join(head) + "\n\n" + "\n\n".join(blocks) + "\n"


class Vehicle:
    """A vehicle or train: rigid bodies, wheelsets and suspension elements (see
    ``docs/curving.md`` for the format). Build with :meth:`builtin`, :meth:`from_toml` or
    :meth:`from_dict`; the data are validated on construction."""

    def __init__(self, text: str, source: str) -> None:
        info = _squeal.curving_parse_vehicle(text, source)
        self._text = text
        self._source = source
        self.name: str = info["name"]
        self.description: str = info["description"]
        self.bodies: list[str] = list(info["bodies"])
        self.wheelsets: list[str] = list(info["wheelsets"])
        self.mass: float = float(info["mass"])
        """Total mass (kg)."""

    @classmethod
    def builtin(cls, name: str) -> "Vehicle":
        """A built-in vehicle: ``x60``, ``manchester-v1``, ``wheelset``, ``bogie``."""
        if not isinstance(name, str):
            raise _bad("name", f"must be a string, got {name!r}")
        return cls(_squeal.curving_builtin_text(name), f"builtin:{name}")

    @classmethod
    def from_toml(cls, path: str | os.PathLike[str]) -> "Vehicle":
        """Read a TOML vehicle file."""
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise _bad("path", str(e)) from None
        return cls(text, os.fspath(path))

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Vehicle":
        """The same structure as the TOML file, as nested dicts and lists."""
        if not isinstance(d, Mapping):
            raise _bad("d", f"must be a mapping, got {type(d).__name__}")
        return cls(_dict_to_toml(d), "<dict>")

    def to_toml(self) -> str:
        """The vehicle's TOML text."""
        return self._text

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
    direction: str = "left"
    gauge: float = 1.435
    rail: str | None = None
    inclination: float = 1 / 40
    friction: float | tuple[float, float] = 0.35
    gauge_face_friction: float | None = None
    rail_distance: float = 1.5

    def __init__(self, radius: float, cant: float, *, direction: str = "left", gauge: float = 1.435,
                 rail: str | None = None, inclination: float = 1 / 40,
                 friction: float | tuple[float, float] = 0.35, gauge_face_friction: float | None = None,
                 rail_distance: float = 1.5) -> None:
        if isinstance(radius, bool) or not isinstance(radius, (int, float)) or math.isnan(radius) or radius <= 0:
            raise _bad("radius", f"must be > 0 (math.inf for tangent track), got {radius!r}")
        cant = _real("cant", cant, non_negative=True)
        rail_distance = _real("rail_distance", rail_distance, positive=True)
        if cant >= rail_distance:
            raise _bad("cant", "must be smaller than rail_distance")
        if direction not in ("left", "right"):
            raise _bad("direction", f'must be "left" or "right", got {direction!r}')
        if rail is not None and (not isinstance(rail, str) or not rail.strip()):
            raise _bad("rail", f"must be a profile name or None, got {rail!r}")
        if isinstance(friction, (tuple, list)):
            if len(friction) != 2:
                raise _bad("friction", "must be a number or a (left, right) pair")
            mu = (_real("friction", friction[0], non_negative=True), _real("friction", friction[1], non_negative=True))
        else:
            m = _real("friction", friction, non_negative=True)
            mu = (m, m)
        gff = None if gauge_face_friction is None else _real("gauge_face_friction", gauge_face_friction, non_negative=True)
        for k, v in (("radius", float(radius)), ("cant", cant), ("direction", direction),
                     ("gauge", _real("gauge", gauge, positive=True)), ("rail", rail or "60E1"),
                     ("inclination", _real("inclination", inclination)), ("friction", mu),
                     ("gauge_face_friction", gff), ("rail_distance", rail_distance)):
            object.__setattr__(self, k, v)

    @property
    def cant_angle(self) -> float:
        """Cant angle ``asin(cant / rail_distance)`` (rad, unsigned)."""
        return math.asin(self.cant / self.rail_distance)


def balance_speed(track: Track) -> float:
    """Speed (m/s) with no resultant of gravity and centrifugal force in the plane of the
    rails: ``V² = g R tan(asin(h/s))``."""
    return math.sqrt(9.81 * track.radius * math.tan(track.cant_angle))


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
    normal_force (N), angle_of_attack (rad), contact_angle (rad), rolling_radius, wheel_y,
    rail_y, y, z (m), penetration (m), a, b (m), friction, xi, eta (-), phi (1/m), fx, fy
    (N), mz (N m), t_gamma (N)."""
    wheels: pl.DataFrame
    """Per wheel: axle, side, inner, y_force, q_force (N, track axes, rail on wheel) and
    y_over_q (positive when the rail pushes the wheel towards the track centre)."""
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


_CREEP_MODELS = ("she", "linear", "fastsim", "polach")


def solve(vehicle: Vehicle, track: Track, speed: float, *, creep_model: str = "she",
          geometry: TwoCone | None = None, tolerance: float = 1e-7, max_iterations: int = 60,
          level: bool = True) -> CurvingResult:
    """Steady curving of ``vehicle`` on ``track`` at ``speed`` (m/s).

    ``creep_model`` (laws of :mod:`squeal.contact`): ``"she"`` (Shen–Hedrick–Elkins),
    ``"linear"`` (Kalker), ``"fastsim"`` (20 × 20, parabolic bound) or ``"polach"``
    (Polach 1999). ``geometry``: ``None`` for the wheelsets' profiles (S1002) on the
    track's rail (60E1/UIC60) at its gauge and inclination, or a :class:`TwoCone`
    stand-in (closed-form validations). ``level``: preload the springs so that every body sits at its
    nominal height in the tangent-track static equilibrium (air-spring levelling); body
    displacements are then counted from that equilibrium. ``tolerance`` is relative to the
    mean wheel load, ``max_iterations`` per Newton solve. Raises :class:`squeal.ConvergenceError` with the residual,
    iteration count and worst equation if the solve fails."""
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
    flange = g.flange_clearance
    if not (isinstance(flange, (int, float)) and (math.isinf(flange) or flange > 0)):
        raise _bad("flange_clearance", f"must be > 0 or inf, got {flange!r}")
    r = _squeal.curving_solve(
        vehicle._text, vehicle._source, track.radius, track.direction, track.cant, track.gauge,
        track.rail_distance, track.rail, track.inclination, track.friction, track.gauge_face_friction,
        speed, creep_model, two_cone, _real("conicity", g.conicity, non_negative=True),
        _real("flange_angle", g.flange_angle, positive=True), float(flange), tolerance, max_iterations,
        bool(level))
    side = pl.col("side").replace_strict({0: "left", 1: "right"}, return_dtype=pl.String)
    contacts = pl.DataFrame(r["contacts"]).with_columns(side)
    wheels = pl.DataFrame(r["wheels"]).with_columns(side)
    return CurvingResult(
        wheelsets=pl.DataFrame(r["wheelsets"]), contacts=contacts, wheels=wheels,
        bodies=pl.DataFrame(r["bodies"]), elements=pl.DataFrame(r["elements"]), iterations=int(r["iterations"]), residual=float(r["residual"]),
        continuation_steps=int(r["continuation_steps"]), unknowns=int(r["unknowns"]),
        lateral_contact_force=float(r["lateral_contact_force"]),
        lateral_inertial_force=float(r["lateral_inertial_force"]))
