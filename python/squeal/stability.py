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

from typing import Sequence

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._linear import LinearContact
from squeal._modes import MODE_TYPES, WheelModes, _label_modes
from squeal._montecarlo import (
    DAMPING,
    FREQUENCY_SCATTER,
    LOW_ORDER_DAMPING,
    ContactNominal,
    FallingFrictionContact,
    MonteCarloResult,
    MonteCarloStudy,
    Nominal,
    Ranges,
    SampledInputs,
    TableWheel,
    monte_carlo,
)
from squeal._rails import (
    BeamParameters,
    EulerBernoulliRail,
    ModalRail,
    RigidRail,
    TableRail,
    TimoshenkoRail,
    _rail,
)
from squeal._validate import DIRECTIONS, PAPER_DIRECTIONS, _bad, _band, _directions, _scalar

__all__ = [
    "BeamParameters",
    "DAMPING",
    "FREQUENCY_SCATTER",
    "LOW_ORDER_DAMPING",
    "ContactNominal",
    "DIRECTIONS",
    "EulerBernoulliRail",
    "FallingFrictionContact",
    "LinearContact",
    "ModalRail",
    "MonteCarloResult",
    "MonteCarloStudy",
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

# --- analysis --------------------------------------------------------------------------


def _contact_spec(c, angle: float):
    if not isinstance(c, LinearContact):
        raise _bad("contact", f"must be a LinearContact, got {type(c).__name__}")
    jc = c.constant_friction_jacobian
    return (c.normal_load, c.speed, c.normal_stiffness, c.jacobian.ravel().tolist(), c.steady_force.tolist(), angle,
            None if jc is None else jc.ravel().tolist())


def _contacts(contact, contact_angle, n_contacts: int):
    cs = list(contact) if isinstance(contact, (list, tuple)) else [contact]
    angles = list(contact_angle) if isinstance(contact_angle, (list, tuple, np.ndarray)) else [contact_angle] * len(cs)
    if len(cs) != n_contacts:
        raise _bad("contact", f"{len(cs)} contact(s) given, the wheel shapes are for {n_contacts}")
    if len(angles) != len(cs):
        raise _bad("contact_angle", "one angle per contact")
    return [_contact_spec(c, _scalar("contact_angle", a)) for c, a in zip(cs, angles)]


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

    ``method="nyquist"``: one row per predicted instability, as many as the net count of the
    generalised Nyquist criterion over all branches — ``frequency`` (Hz) and ``growth_rate``
    (1/s) of its closed-loop pole, solved in complex s from the crossing (NaN growth rate for
    an FRF-table rail, which has no continuation to complex s: ``frequency`` is then the
    crossing's), ``crossing_frequency`` (Hz, where the locus crosses the real axis beyond +1),
    ``margin`` (real part of the eigenvalue there, > 1), ``mode``
    (index of the dominant wheel mode), ``mode_frequency``, ``nodal_diameters``,
    ``mode_type``, ``effective_damping`` (ζ − Re ψᵀKψ/2ω_r of that mode alone on the rail,
    K = (I − A·Y_rail)⁻¹A the contact law closed through the rail; for a degenerate cos/sin
    pair, its most negatively damped combination; informative) and ``mechanism``, decided by
    tests on the model (docs/stability.md): ``mode_coupling`` if the instability survives
    with constant friction (each contact's Jacobian without its falling part), else
    ``falling_friction`` if it survives with only its dominant mode (its cos/sin pair) kept
    in the wheel, else ``falling_friction_shared``.
    ``directions``: the contact directions coupled (:data:`DIRECTIONS`, default all four;
    :data:`PAPER_DIRECTIONS` is the paper's model without longitudinal coupling).
    ``rotation``: angular speed of the wheel (rad/s, V/r; > 0 rolling forward; default 0, at
    rest): its cos/sin pairs (``wheel.pairs``) split into waves at f ∓ nΩ/2π.
    ``method="poles"`` (rigid or :class:`ModalRail`): unstable closed-loop eigenvalues as ``frequency``
    (Hz) and ``growth_rate`` (1/s), ``crossing_frequency`` NaN (no sweep). ``contact`` may be a list (two contacts on one wheel).
    """
    if not isinstance(wheel, WheelModes):
        raise _bad("wheel", f"must be WheelModes, got {type(wheel).__name__}")
    rail = _rail(rail)
    a, b = _band(f_min, f_max)
    cs = _contacts(contact, contact_angle, wheel.n_contacts)
    dirs = _directions(directions)
    if method == "poles":
        f, g = _squeal._stability_poles(wheel._native, _scalar("rotation", rotation), cs, rail._native, dirs)
        keep = (np.asarray(g) > 0) & (np.asarray(f) >= 0)
        f, g = np.asarray(f)[keep], np.asarray(g)[keep]
        return pl.DataFrame({"frequency": f, "growth_rate": g, "crossing_frequency": np.full(len(f), np.nan)})
    if method != "nyquist":
        raise _bad("method", f'must be "nyquist" or "poles", got {method!r}')
    if not isinstance(base_points, int) or base_points < 2:
        raise _bad("base_points", "must be an integer >= 2")
    d = _squeal._stability_nyquist(wheel._native, _scalar("rotation", rotation), cs, rail._native, a, b,
                                   base_points, dirs)
    df = pl.DataFrame(
        {k: d[k] for k in ("frequency", "growth_rate", "crossing_frequency", "margin", "mode", "mode_frequency",
                           "effective_damping", "mechanism", "branch")},
        schema={"frequency": pl.Float64, "growth_rate": pl.Float64, "crossing_frequency": pl.Float64,
                "margin": pl.Float64, "mode": pl.Int64, "mode_frequency": pl.Float64,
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
    d = _squeal._stability_nyquist(wheel._native, _scalar("rotation", rotation), cs, rail._native, a, b,
                                   base_points, _directions(directions))
    return pl.DataFrame(
        {"frequency": d["crossings_frequency"], "real": d["crossings_real"], "branch": d["crossings_branch"],
         "downward": d["crossings_downward"]},
        schema={"frequency": pl.Float64, "real": pl.Float64, "branch": pl.Int64, "downward": pl.Boolean},
    )
