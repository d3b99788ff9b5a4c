"""A seeded example network with speeds and cants from EN 13803's relations.

Radii: log-uniform between 150 m and 3000 m with a third of the curves below 400 m — an
assumption for a mixed suburban/mainline network (tight curves in stations and junctions),
not a fit to a published inventory: no such data set is in this project's references.
Speeds and cants follow EN 13803-1 (track alignment design parameters): the equilibrium cant
of 1435 mm track is D_eq = 11.8 V²/R (mm, V in km/h, R in m); the applied cant D and the
cant deficiency I = D_eq − D are kept within the standard's recommended limits D ≤ 160 mm
and I ≤ 130 mm (here D ≤ 150 mm and I ≤ 100 mm, a margin below them). The line speed is
drawn from 80/100/120/160 km/h and lowered, in 5 km/h steps, to what the curve allows.
"""

from __future__ import annotations

import numpy as np
import polars as pl

KMH = 3.6
D_MAX, I_MAX = 150.0, 100.0  # mm: below EN 13803-1's recommended 160 mm / 130 mm
LINE_SPEEDS = (80.0, 100.0, 120.0, 160.0)  # km/h


def example_network(curves: int, seed: int = 0) -> pl.DataFrame:
    """``curves`` curves as a table in the network input format (SI units)."""
    from squeal._validate import CURVES_MAX

    if isinstance(curves, bool) or not isinstance(curves, int) or not 1 <= curves <= CURVES_MAX:
        from squeal.errors import InputError

        raise InputError(f"--curves must be an integer in 1..={CURVES_MAX}, got {curves!r}")
    rng = np.random.default_rng(seed)
    tight = rng.random(curves) < 1 / 3
    radius = np.where(tight, np.exp(rng.uniform(np.log(150), np.log(400), curves)),
                      np.exp(rng.uniform(np.log(400), np.log(3000), curves)))
    radius = np.round(radius, -1)  # design radii in 10 m steps
    line = rng.choice(LINE_SPEEDS, curves)
    v_max = np.sqrt((D_MAX + I_MAX) * radius / 11.8)  # km/h at D = D_max, I = I_max
    v = np.minimum(line, np.floor(v_max / 5) * 5)
    deficiency = rng.uniform(40.0, I_MAX, curves)  # mm, the designer's choice within the limit
    cant = np.clip(np.round((11.8 * v**2 / radius - deficiency) / 5) * 5, 0.0, D_MAX)
    length = np.round(np.clip(radius * rng.uniform(0.1, 0.5, curves), 50, 1500), -1)
    return pl.DataFrame({
        "curve_id": [f"C{i:05d}" for i in range(curves)],
        "radius": radius,
        "cant": cant / 1000.0,
        "direction": rng.choice(["left", "right"], curves).tolist(),
        "length": length,
        "speed": v / KMH,
        "rail": ["60E1"] * curves,
        "gauge": [1.435] * curves,
        "inclination": [0.025] * curves,
    })
