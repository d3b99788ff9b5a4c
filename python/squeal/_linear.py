"""The linearised contact of one patch: what ``squeal.contact.linearise`` returns and the
squeal model (``squeal.stability``) consumes. Mirrors ``contact::mechanics::LinearContact``.

``ΔF = (N/V)·J·Δv + f0·ΔN`` with ``F = [Fx, Fy, Mz]`` (forces on the wheel),
``Δv = [v_x, v_y, ω_z]`` the wheel-minus-rail slip velocity and ``ΔN = -k_N·Δu_n``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from squeal.errors import InputError


@dataclass(frozen=True)
class LinearContact:
    normal_load: float
    """Steady normal load N (N)."""
    speed: float
    """Rolling speed V (m/s)."""
    normal_stiffness: float
    """Linearised Hertz stiffness k_N = 3N/(2δ) (N/m)."""
    jacobian: np.ndarray = field(repr=False)
    """3×3, J[i, j] = ∂(F_i/N)/∂c_j, F = (Fx, Fy, Mz), c = (ξ, η, φ) with φ in 1/m."""
    steady_force: np.ndarray = field(repr=False)
    """(Fx/N, Fy/N, Mz/N) at the steady state."""
    constant_friction_jacobian: np.ndarray | None = field(default=None, repr=False)
    """3×3, the Jacobian with μ held at the state's value (λ = 0: the law without its falling
    part), for the mechanism test (docs/stability.md); None: estimated from ``jacobian``."""

    def __post_init__(self) -> None:
        for name in ("normal_load", "speed", "normal_stiffness"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                raise InputError(f"invalid argument `{name}`: must be finite and > 0, got {v!r}")
            object.__setattr__(self, name, float(v))
        for name, shape in (("jacobian", (3, 3)), ("steady_force", (3,))):
            a = np.asarray(getattr(self, name), dtype=float)
            if a.shape != shape:
                raise InputError(f"invalid argument `{name}`: shape must be {shape}, got {a.shape}")
            if not np.all(np.isfinite(a)):
                raise InputError(f"invalid argument `{name}`: must be finite")
            a = a.copy()
            a.setflags(write=False)
            object.__setattr__(self, name, a)
        if self.constant_friction_jacobian is not None:
            a = np.asarray(self.constant_friction_jacobian, dtype=float)
            if a.shape != (3, 3) or not np.all(np.isfinite(a)):
                raise InputError("invalid argument `constant_friction_jacobian`: must be a finite 3×3 array or None")
            a = a.copy()
            a.setflags(write=False)
            object.__setattr__(self, "constant_friction_jacobian", a)
