"""Wheel radiation: radiation efficiencies and sound power per mode.

**Model.** ``W = ρ c Σ_f σ_f S_f ⟨v_n²⟩_f`` over the two surface families of the FE outline
(``f`` = axial faces: web, rim and hub sides; radial faces: tread, rim underside), with the
normal velocity from the FE mode shapes over the whole surface (``wheelfe::surface``).

**Radiation efficiency** ``σ``: the multipole of a sphere whose surface velocity has the
angular order of the wheel motion, radius = the wheel's tread radius ``a``:

    σ_l(ka) = 1 / ((ka)² |h_l′(ka)|²)          (h_l = j_l + i y_l)

(Morse & Ingard, *Theoretical Acoustics*, 1968, §7.2; Junger & Feit, *Sound, Structures
and Their Interaction*, 1986, ch. 6). Axial motion with ``n`` nodal diameters is odd
through the wheel plane, so its lowest multipole is ``l = n + 1`` (n = 0: the dipole of a
disc moving axially); radial motion is even, ``l = n`` (n = 0: the pulsating monopole).
These are the low-frequency slopes ``σ ∝ (ka)^{2l+2}`` Thompson & Jones (2002, J. Sound
Vib. 253, 401–419) report from their axisymmetric BEM and on which their fitted formulae
for railway wheels (used in TWINS; Thompson, *Railway Noise and Vibration*, 2009, §5.4)
are built. Their fitted formulae themselves are **not** implemented: their coefficients
could not be checked against the paper here, and a formula typed from memory is not a
cited model. At squeal frequencies the choice hardly matters: ``ka ≈ 40`` at 4.9 kHz for
the x60 wheel, where every ``σ_l`` with ``l ≤ 13`` is within 0.3 dB of 1 (tests).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._validate import _bad, _finite_array, _scalar

from ._levels import AIR, Air


def sphere_radiation_efficiency(order: int, ka) -> np.ndarray:
    """``σ_l(ka)`` of a sphere vibrating with the surface pattern of the Legendre order
    ``order`` (0 pulsating, 1 oscillating, ...), per unit mean-square normal velocity."""
    from scipy.special import spherical_jn, spherical_yn

    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 0:
        raise _bad("order", f"must be an integer >= 0, got {order!r}")
    x = _finite_array("ka", ka, (0, 1))
    if np.any(x <= 0):
        raise _bad("ka", "must be > 0")
    with np.errstate(over="ignore", invalid="ignore"):
        dj = spherical_jn(order, x, derivative=True)
        dy = spherical_yn(order, x, derivative=True)
        s = 1.0 / (x * x * (dj * dj + dy * dy))
    return np.where(np.isfinite(s), s, 0.0)


def wheel_radiation_efficiency(family: str, n: int, frequency, radius: float, air: Air = AIR):
    """``σ`` of the wheel's ``family`` (``"axial"`` or ``"radial"``) motion with ``n`` nodal
    diameters at ``frequency`` (Hz), for a wheel of tread ``radius`` (m); see module doc."""
    if family not in ("axial", "radial"):
        raise _bad("family", f"must be 'axial' or 'radial', got {family!r}")
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        raise _bad("n", f"must be an integer >= 0, got {n!r}")
    a = _scalar("radius", radius, positive=True)
    f = _finite_array("frequency", frequency, (0, 1))
    ka = 2.0 * math.pi * f * a / air.speed_of_sound
    return sphere_radiation_efficiency(int(n) + (1 if family == "axial" else 0), ka)


@dataclass(frozen=True)
class WheelRadiator:
    """What the sound model needs of each wheel mode: ``frequency`` (Hz), ``n``, the
    surface integrals ``∫ u_n² dS`` of the 3-D mass-normalised shape on the axial and
    radial faces (m⁴/kg) and their areas (m²), and the tread ``radius`` (m). One row per
    mode shape; for n ≥ 1 the ``cos`` and ``sin`` members have the same integrals."""

    frequency: np.ndarray
    n: np.ndarray
    axial_normal_square: np.ndarray
    radial_normal_square: np.ndarray
    axial_area: float
    radial_area: float
    radius: float

    def __post_init__(self):
        k = len(self.frequency)
        for name in ("n", "axial_normal_square", "radial_normal_square"):
            if len(getattr(self, name)) != k:
                raise _bad(name, f"must have one entry per mode ({k})")

    def efficiencies(self, frequency=None, air: Air = AIR) -> tuple[np.ndarray, np.ndarray]:
        """``(σ_axial, σ_radial)`` per mode, at the mode's frequency unless given."""
        f = self.frequency if frequency is None else np.asarray(frequency, float)
        ax = np.array([float(wheel_radiation_efficiency("axial", int(n), fi, self.radius, air))
                       for n, fi in zip(self.n, f)])  # fmt: skip
        rad = np.array([float(wheel_radiation_efficiency("radial", int(n), fi, self.radius, air))
                        for n, fi in zip(self.n, f)])  # fmt: skip
        return ax, rad

    def power_per_unit_velocity(self, air: Air = AIR) -> tuple[np.ndarray, np.ndarray]:
        """``(W_axial, W_radial)`` per mode (W) for a unit mean-square modal velocity
        ``⟨q̇²⟩ = 1``: ``ρ c σ ∫ u_n² dS`` per family."""
        sa, sr = self.efficiencies(air=air)
        rc = air.impedance
        return rc * sa * self.axial_normal_square, rc * sr * self.radial_normal_square

    def table(self) -> pl.DataFrame:
        wa, wr = self.power_per_unit_velocity()
        sa, sr = self.efficiencies()
        return pl.DataFrame({
            "mode": np.arange(len(self.frequency)), "n": np.asarray(self.n, np.int64),
            "frequency": self.frequency, "sigma_axial": sa, "sigma_radial": sr,
            "axial_normal_square": self.axial_normal_square,
            "radial_normal_square": self.radial_normal_square,
            "power_axial": wa, "power_radial": wr,
        })  # fmt: skip


def surface_modes(
    geometry,
    *,
    youngs_modulus: float = 2.1e11,
    poisson: float = 0.3,
    density: float = 7850.0,
    harmonics=range(0, 13),
    f_max: float = 12000.0,
    mesh_size: float = 0.008,
    boundary: str = "wheelset",
    progress=False,
) -> pl.DataFrame:
    """The wheel FE modes (held as ``boundary`` of :func:`squeal.wheel.wheel_modes`) integrated
    over the whole outer surface (on a wheelset, less the bore, which moves with the axle):
    one row per mode of each harmonic (``n, index, frequency, type, nodal_circles``, and per
    family ``*_area`` (m²), ``*_normal_square`` = ``∫ u_n² dS`` of the 3-D mass-normalised
    shape, m⁴/kg). The GIL is released; Ctrl-C and ``progress`` as in
    :func:`squeal.wheel.axisymmetric_modes`."""
    from dataclasses import asdict

    from squeal.wheel import BOUNDARIES, WheelGeometry, _bar, _f_max, _harmonics, _positive

    if not isinstance(geometry, WheelGeometry):
        raise _bad("geometry", f"must be a WheelGeometry, got {type(geometry).__name__}")
    rim = 0.5 * geometry.nominal_diameter - geometry.rim_thickness
    hs = _harmonics(harmonics)
    with _bar(progress, len(hs)) as hook:
        raw = _squeal.sound_surface_modes(
            geometry.outline(),
            _positive("youngs_modulus", youngs_modulus),
            float(poisson),
            _positive("density", density),
            hs,
            _f_max(f_max),
            geometry.bore_radius,
            _positive("mesh_size", mesh_size),
            rim,
            asdict(geometry),
            boundary if boundary in BOUNDARIES else _bad_boundary(boundary),
            progress=hook,
        )
    return pl.DataFrame({k: np.asarray(v) if k != "type" else list(v) for k, v in raw.items()})


def _bad_boundary(boundary) -> str:
    from squeal.wheel import BOUNDARIES

    raise _bad("boundary", f"must be one of {BOUNDARIES}, got {boundary!r}")


def radiator_from_surface(surface: pl.DataFrame, radius: float, *, pairs: bool = True) -> WheelRadiator:
    """A :class:`WheelRadiator` from :func:`surface_modes` (rigid-body rows at 0 Hz dropped).
    ``pairs``: list both members of each n ≥ 1 pair (the modal table's order per n)."""
    s = surface.filter(pl.col("frequency") > 1.0)
    if pairs:
        s = pl.concat([s, s.filter(pl.col("n") >= 1)]).sort(["n", "index"], maintain_order=True)
    return WheelRadiator(
        frequency=s["frequency"].to_numpy(), n=s["n"].to_numpy(),
        axial_normal_square=s["axial_normal_square"].to_numpy(),
        radial_normal_square=s["radial_normal_square"].to_numpy(),
        axial_area=float(surface["axial_area"][0]), radial_area=float(surface["radial_area"][0]),
        radius=_scalar("radius", radius, positive=True),
    )  # fmt: skip
