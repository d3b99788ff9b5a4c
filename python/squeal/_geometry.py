"""Rigid wheelset-on-track contact geometry (re-exported by :mod:`squeal.contact`).

Track frame: ``x`` forward, ``y`` to the left, ``z`` up. The tables use the Manchester
benchmark's ``lateral_shift``, positive towards the right rail (the right wheel flanges).
"""

from __future__ import annotations

import math

import numpy as np
import polars as pl

from squeal import _squeal
from squeal.errors import InputError
from squeal.profiles import Profile

__all__ = ["equivalent_conicity", "geometry_table", "patch_table"]

_COLUMNS = (
    "lateral_shift", "side", "contact", "wheel_y", "rail_y", "rolling_radius", "contact_angle",
    "roll", "gap", "yaw", "vertical", "delta_r", "normal_gap", "wheel_curvature",
    "rail_curvature", "x", "y", "z", "regime",
)

#: Regime names in the order of the native codes (``contact::geometry::Regime``).
REGIMES = ("tread", "flange", "two-point", "climbing", "beyond the profile")


def _check(name: str, v, *, positive: bool = False) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise InputError(f"invalid argument `{name}`: must be a finite number, got {v!r}")
    if positive and v <= 0:
        raise InputError(f"invalid argument `{name}`: must be > 0, got {v!r}")
    return float(v)


def _profiles(wheel, rail):
    if not isinstance(wheel, Profile) or wheel.kind != "wheel":
        raise InputError("invalid argument `wheel`: must be a wheel squeal.profiles.Profile")
    if not isinstance(rail, Profile) or rail.kind != "rail":
        raise InputError("invalid argument `rail`: must be a rail squeal.profiles.Profile")
    return wheel._native, rail._native


def _track(gauge, gauge_height, back_to_back, flange_back, wheel_radius, inclination):
    return (
        _check("gauge", gauge, positive=True),
        _check("gauge_height", gauge_height),
        _check("back_to_back", back_to_back, positive=True),
        _check("flange_back", flange_back),
        _check("wheel_radius", wheel_radius, positive=True),
        _check("inclination", inclination),
    )


def geometry_table(
    wheel: Profile,
    rail: Profile,
    lateral_shift,
    *,
    yaw=0.0,
    gauge: float = 1.435,
    gauge_height: float = 0.014,
    back_to_back: float = 1.360,
    flange_back: float = -0.070,
    wheel_radius: float = 0.46,
    inclination: float = 1 / 40,
    max_gap: float = 1e-3,
) -> pl.DataFrame:
    """Rigid contact geometry of a wheelset on a track, one row per contact point.

    For each ``lateral_shift`` (m, positive towards the right rail) and ``yaw`` (rad,
    scalar or one per shift) the roll and vertical position are solved so that both
    wheels touch. Each wheel lists its gap minima: ``contact`` 0 is the contact (gap 0),
    1, 2, ... further local minima with ``gap <= max_gap`` (m), e.g. a flange about to
    touch (two-point contact). ``inclination`` is the rail inclination angle (rad).

    Columns (SI): ``lateral_shift, side ("left"/"right"), contact, wheel_y, rail_y``
    (positions on the profiles), ``rolling_radius, contact_angle`` (rad, positive towards
    the flange), ``roll`` (rad, positive lifts the left wheel), ``gap``, plus ``yaw,
    vertical, delta_r`` (r_right - r_left of the contacts), ``normal_gap``,
    ``wheel_curvature, rail_curvature`` (lateral, 1/m, convex positive), the wheel
    contact point ``x, y, z`` in the track frame and the wheel's ``regime`` (same on every
    row of a wheel): ``"tread"``, ``"flange"`` (contact steeper than 45°), ``"two-point"``
    (a second minimum within 50 µm), ``"climbing"`` (the contact past the steepest point of
    the flange towards its tip, where Nadal's limit falls: the wheel climbs) or ``"beyond
    the profile"`` (on the flange tip or at the end of a profile: derailed). See
    ``docs/geometry.md``.
    """
    w, r = _profiles(wheel, rail)
    try:
        shifts = np.ascontiguousarray(np.atleast_1d(np.asarray(lateral_shift, dtype=float)).ravel())
    except (TypeError, ValueError):
        raise InputError("invalid argument `lateral_shift`: must be numeric") from None
    if shifts.size == 0 or not np.all(np.isfinite(shifts)):
        raise InputError("invalid argument `lateral_shift`: must be non-empty and finite")
    try:
        yaws = np.asarray(yaw, dtype=float)
    except (TypeError, ValueError):
        raise InputError("invalid argument `yaw`: must be numeric") from None
    if yaws.ndim == 0:
        yaws = np.full(shifts.shape, float(yaws))
    yaws = np.ascontiguousarray(yaws.ravel())
    if yaws.shape != shifts.shape or not np.all(np.isfinite(yaws)):
        raise InputError("invalid argument `yaw`: must be finite, a scalar or one per shift")
    mg = float(max_gap) if isinstance(max_gap, (int, float)) else math.nan
    if not (mg >= 0):
        raise InputError(f"invalid argument `max_gap`: must be >= 0, got {max_gap!r}")
    cols = _squeal.geometry_table(
        w, r, shifts, yaws, *_track(gauge, gauge_height, back_to_back, flange_back, wheel_radius, inclination), mg
    )
    side = np.where(cols.pop("side") == 0, "left", "right")
    regime = np.asarray(REGIMES, dtype=object)[cols.pop("regime")]
    data = {"side": side, "regime": regime, **cols}
    return pl.DataFrame({k: data[k] for k in _COLUMNS})


_PATCH_COLUMNS = (
    "lateral_shift", "side", "patch", "normal_force", "area", "length", "width", "contact_angle", "y",
    "wheel_y", "hertz_length", "hertz_width", "overlap_area", "overlap_length", "overlap_width",
)


def _shifts(lateral_shift, yaw):
    try:
        shifts = np.ascontiguousarray(np.atleast_1d(np.asarray(lateral_shift, dtype=float)).ravel())
    except (TypeError, ValueError):
        raise InputError("invalid argument `lateral_shift`: must be numeric") from None
    if shifts.size == 0 or not np.all(np.isfinite(shifts)):
        raise InputError("invalid argument `lateral_shift`: must be non-empty and finite")
    try:
        yaws = np.asarray(yaw, dtype=float)
    except (TypeError, ValueError):
        raise InputError("invalid argument `yaw`: must be numeric") from None
    if yaws.ndim == 0:
        yaws = np.full(shifts.shape, float(yaws))
    yaws = np.ascontiguousarray(yaws.ravel())
    if yaws.shape != shifts.shape or not np.all(np.isfinite(yaws)):
        raise InputError("invalid argument `yaw`: must be finite, a scalar or one per shift")
    return shifts, yaws


def patch_table(
    wheel: Profile,
    rail: Profile,
    lateral_shift,
    *,
    normal_force: float,
    contact: str = "strips",
    yaw=0.0,
    gauge: float = 1.435,
    gauge_height: float = 0.014,
    back_to_back: float = 1.360,
    flange_back: float = -0.070,
    wheel_radius: float = 0.46,
    inclination: float = 1 / 40,
    youngs_modulus: float = 2.1e11,
    poisson: float = 0.28,
) -> pl.DataFrame:
    """The contact patches of each wheel, one row per shift, wheel side and patch.

    For each ``lateral_shift`` (m, positive towards the right rail, as
    :func:`geometry_table`) and ``yaw`` the wheelset takes its rigid pose and is lowered,
    for each wheel in turn, until that wheel carries ``normal_force`` (N, along the patch
    normals) with the ``contact`` of the curving solve (``"strips"`` or ``"multi-hertz"``).
    Columns (SI): ``lateral_shift, side, patch`` (0 = tread side), ``normal_force``;
    ``area, length, width``: the Hertz ellipse equivalent to the patch (``π a b``, ``2a``
    in the rolling direction, ``2b`` along the profile), the semi-axes the creep law and
    the squeal step use; ``contact_angle`` (rad, positive towards the flange), ``y`` (the
    load centre in the track frame), ``wheel_y`` (on the wheel profile); the alternatives
    ``hertz_length, hertz_width`` (Hertz on the patch's load-weighted curvatures, NaN
    where conformal) and ``overlap_area, overlap_length, overlap_width`` (the strips' rigid
    overlap, about twice the elastic area). Checked against CONTACT in docs/curving.md
    ("The patch against CONTACT"). Track keywords as :func:`geometry_table`.
    """
    w, r = _profiles(wheel, rail)
    shifts, yaws = _shifts(lateral_shift, yaw)
    n = _check("normal_force", normal_force, positive=True)
    if contact not in ("strips", "multi-hertz"):
        raise InputError(f"invalid argument `contact`: must be 'strips' or 'multi-hertz', got {contact!r}")
    cols = _squeal.patch_table(
        w, r, shifts, yaws, n, contact,
        *_track(gauge, gauge_height, back_to_back, flange_back, wheel_radius, inclination),
        _check("youngs_modulus", youngs_modulus, positive=True), _check("poisson", poisson),
    )
    cols["side"] = np.where(cols["side"] == 0, "left", "right")
    return pl.DataFrame({k: cols[k] for k in _PATCH_COLUMNS})


def equivalent_conicity(
    wheel: Profile,
    rail: Profile,
    amplitude: float,
    *,
    gauge: float = 1.435,
    gauge_height: float = 0.014,
    back_to_back: float = 1.360,
    flange_back: float = -0.070,
    wheel_radius: float = 0.46,
    inclination: float = 1 / 40,
) -> float:
    """Equivalent conicity at ``amplitude`` (m), EN 15302 integration method (Annex B).

    Δr(y) is tabulated from the rigid solution every 0.05 mm (zero yaw); the kinematic
    oscillation is integrated and Klingel's formula inverted.
    """
    w, r = _profiles(wheel, rail)
    a = _check("amplitude", amplitude, positive=True)
    return _squeal.equivalent_conicity(
        w, r, a, *_track(gauge, gauge_height, back_to_back, flange_back, wheel_radius, inclination)
    )
