"""Rail models (public through :mod:`squeal.stability`): each holds a native ``_Rail``
handle, built and checked once in Rust."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from functools import cached_property

import numpy as np

from squeal import _squeal
from squeal._modes import WheelModes
from squeal._validate import _bad, _finite_array, _scalar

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
        return BeamParameters(**_squeal._Rail.uic60()[0])

    @staticmethod
    def uic60_lateral() -> "BeamParameters":
        return BeamParameters(**_squeal._Rail.uic60()[1])


class _Rail:
    """A rail model; ``_native`` is its ``_squeal._Rail`` handle, built (and checked) once."""

    @cached_property
    def _native(self):
        return _squeal._Rail.rigid()

    @property
    def model(self) -> str:
        """The model name, one of ``squeal._squeal.RAIL_MODELS``."""
        return self._native.model

    def mobility(self, frequency, contact_angle: float = 0.0) -> np.ndarray:
        """Point mobility (m/(N·s)) in the contact frame, complex ``(n, 4, 4)``."""
        f = _finite_array("frequency", frequency, (0, 1)).reshape(-1)
        if np.any(f <= 0):
            raise _bad("frequency", "must be > 0 Hz")
        a = _scalar("contact_angle", contact_angle)
        out = self._native.mobility(np.ascontiguousarray(f), a)
        return np.asarray(out).reshape(-1, 4, 4)


class RigidRail(_Rail):
    """An immobile rail."""


@dataclass(frozen=True)
class _BeamRail(_Rail):
    vertical: BeamParameters = field(default_factory=BeamParameters.uic60_vertical)
    lateral: BeamParameters = field(default_factory=BeamParameters.uic60_lateral)

    def __post_init__(self):
        for name, p in (("vertical", self.vertical), ("lateral", self.lateral)):
            if not isinstance(p, BeamParameters):
                raise _bad(name, f"must be BeamParameters, got {type(p).__name__}")
        self._native  # built (and checked) now: the error names the parameter

    @cached_property
    def _native(self):
        return _squeal._Rail.beam(self._kind, asdict(self.vertical), asdict(self.lateral))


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

    def __init__(self, frequency, mobility):
        f = _finite_array("frequency", frequency, 1)
        try:
            y = np.ascontiguousarray(mobility, dtype=complex)
        except (TypeError, ValueError) as e:
            raise _bad("mobility", f"not a complex array ({e})") from None
        if y.ndim != 3:
            raise _bad("mobility", f"must have shape ({f.size}, 4, 4), got {y.shape}")
        self.frequency, self.values = f, y
        self._native = _squeal._Rail.table(np.ascontiguousarray(f), y)


class ModalRail(_Rail):
    """Rail modes at the rail head (e.g. a finite track section from an FE model):
    ``frequency`` (Hz) and ``damping`` (ζ) per mode, mass-normalised ``shapes`` (n, 4) in the
    track frame ``[x, y, z, spin]`` (z vertical), rotated into each contact frame by its
    contact angle. The exact poles (``method="poles"``) accept it, as they do the rigid rail."""

    def __init__(self, frequency, damping, shapes):
        self.modes = WheelModes(frequency, damping, shapes)  # same checks as wheel modes
        if self.modes.n_contacts != 1:
            raise _bad("shapes", "modal rail shapes are (n_modes, 4) at the rail head")
        m = self.modes
        self._native = _squeal._Rail.modal(m.frequency, m.damping, np.ascontiguousarray(m.shapes[:, 0, :]))


def _rail(rail) -> _Rail:
    if rail is None:
        return RigidRail()
    if not isinstance(rail, _Rail):
        raise _bad("rail", f"must be a rail model (RigidRail, TimoshenkoRail, ...), got {type(rail).__name__}")
    return rail
