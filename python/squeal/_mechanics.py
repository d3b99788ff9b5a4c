"""Contact mechanics (re-exported by :mod:`squeal.contact`).

Hertz (exact elliptic integrals), the multi-Hertzian zone law, Kalker's creep
coefficients, creep-force models (``"linear"``, ``"she"``, ``"fastsim"``, ``"polach"``),
friction laws, the saturation creepage of the paper's eq. (1), creep curves and the
linearisation consumed by :mod:`squeal.stability`.

SI units everywhere (N, m, Pa, m/s; spin creepage ``phi`` in 1/m). Forces are forces on
the wheel with Kalker's signs: in the linear regime ``Fx = -f11 ξ``, ``Fy = -f22 η - f23 φ``,
``Mz = f23 η - f33 φ``.
"""

from __future__ import annotations

import functools

import math
from dataclasses import dataclass
from typing import Any, Union

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._linear import LinearContact
from squeal._validate import _has_none
from squeal.errors import InputError

__all__ = [
    "ConstantFriction",
    "ExponentialFriction",
    "FallingFriction",
    "HertzContact",
    "HertzZone",
    "contact_modulus",
    "creep_curve",
    "creep_force",
    "hertz",
    "hertz_from_semi_axes",
    "hertz_zone",
    "kalker_coefficients",
    "linearise",
    "linearise_fastsim_falling",
    "saturation_creepage",
]

#: Steel defaults (E = 210 GPa, ν = 0.3, G = E / 2.6).
STEEL_E = 2.1e11
STEEL_NU = 0.3
STEEL_G = STEEL_E / (2.0 * (1.0 + STEEL_NU))


# --- friction laws --------------------------------------------------------------------


@dataclass(frozen=True)
class ConstantFriction:
    """Constant friction coefficient ``mu``."""

    mu: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "_native", _squeal._FrictionLaw.constant(_num("mu", self.mu)))


@dataclass(frozen=True)
class FallingFriction:
    """The paper's eq. (1): ``μ = μ0 (1 - λ exp(-κ/γ_tot))``.

    ``γ_tot = √(ξ² + η²)``, or with ``include_spin`` ``√(ξ² + η² + (√(ab) φ)²)``.
    ``kappa`` is the saturation creepage (see :func:`saturation_creepage`), ``lambda_``
    defaults to the paper's 0.65.
    """

    mu0: float
    kappa: float
    lambda_: float = 0.65
    include_spin: bool = False

    def __post_init__(self) -> None:
        # the values are checked once, by the Rust law (errors name mu0, kappa, lambda)
        object.__setattr__(self, "_native", _squeal._FrictionLaw.falling(
            _num("mu0", self.mu0), _num("kappa", self.kappa), _num("lambda_", self.lambda_), bool(self.include_spin)))


@dataclass(frozen=True)
class ExponentialFriction:
    """Polach (2005): ``μ = μ0 ((1 - A) exp(-B w) + A)`` with the slip velocity
    ``w = V γ_tot`` (m/s); needs ``speed``. ``a_ratio`` = A = μ∞/μ0, ``b_decay`` = B (s/m)."""

    mu0: float
    a_ratio: float
    b_decay: float
    include_spin: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "_native", _squeal._FrictionLaw.exponential(
            _num("mu0", self.mu0), _num("a_ratio", self.a_ratio), _num("b_decay", self.b_decay),
            bool(self.include_spin)))


FrictionLike = Union[float, ConstantFriction, FallingFriction, ExponentialFriction]


def _friction(friction: Any) -> "_squeal._FrictionLaw":
    """The native law of a friction argument (a number is a constant μ)."""
    if isinstance(friction, (ConstantFriction, FallingFriction, ExponentialFriction)):
        return friction._native
    if isinstance(friction, (int, float, np.floating)) and not isinstance(friction, bool):
        return ConstantFriction(float(friction))._native
    raise InputError(f"invalid argument `friction`: a number or a friction law, got {type(friction).__name__}")


def _static_mu(friction: Any) -> float:
    return _friction(friction).static_mu


# --- normal contact -------------------------------------------------------------------


@dataclass(frozen=True)
class HertzContact:
    """A Hertzian patch: semi-axes ``a`` (rolling) and ``b`` (lateral) in m, ``approach`` (m),
    ``max_pressure`` (Pa), linearised ``stiffness`` = 3N/(2δ) (N/m), curvature sums (1/m)."""

    normal_force: float
    a: float
    b: float
    approach: float
    max_pressure: float
    stiffness: float
    curvature_long: float
    curvature_lat: float


@dataclass(frozen=True)
class HertzZone:
    """One zone of the multi-Hertzian contact: ``normal_force = coefficient · δ^1.5``."""

    penetration: float
    normal_force: float
    coefficient: float
    stiffness: float
    a: float
    b: float
    max_pressure: float


def contact_modulus(youngs_modulus: float = STEEL_E, poisson: float = STEEL_NU,
                    youngs_modulus_rail: float | None = None, poisson_rail: float | None = None) -> float:
    """``E*`` with ``1/E* = (1-ν1²)/E1 + (1-ν2²)/E2`` (rail defaults to the wheel's material)."""
    e2 = youngs_modulus if youngs_modulus_rail is None else youngs_modulus_rail
    n2 = poisson if poisson_rail is None else poisson_rail
    return _squeal.mech_contact_modulus(_num("youngs_modulus", youngs_modulus), _num("poisson", poisson),
                                        _num("youngs_modulus_rail", e2), _num("poisson_rail", n2))


def _hertz(normal_force: float, t: tuple) -> HertzContact:
    return HertzContact(float(normal_force), *t)


def hertz(normal_force: float, curvature_long: float, curvature_lat: float, *,
          youngs_modulus: float = STEEL_E, poisson: float = STEEL_NU,
          youngs_modulus_rail: float | None = None, poisson_rail: float | None = None) -> HertzContact:
    """Hertz contact for the gap ``h = A x² + B y²`` (``A = curvature_long``, ``B = curvature_lat``, 1/m)."""
    es = contact_modulus(youngs_modulus, poisson, youngs_modulus_rail, poisson_rail)
    return _hertz(normal_force, _squeal.mech_hertz(_num("normal_force", normal_force),
                                                   _num("curvature_long", curvature_long),
                                                   _num("curvature_lat", curvature_lat), es))


def hertz_from_semi_axes(normal_force: float, a: float, b: float, *, youngs_modulus: float = STEEL_E,
                         poisson: float = STEEL_NU, youngs_modulus_rail: float | None = None,
                         poisson_rail: float | None = None) -> HertzContact:
    """Hertz contact with the semi-axes prescribed: curvatures and approach follow."""
    es = contact_modulus(youngs_modulus, poisson, youngs_modulus_rail, poisson_rail)
    return _hertz(normal_force, _squeal.mech_hertz_from_semi_axes(_num("normal_force", normal_force),
                                                                  _num("a", a), _num("b", b), es))


def hertz_zone(penetration: float, curvature_long: float, curvature_lat: float, *,
               youngs_modulus: float = STEEL_E, poisson: float = STEEL_NU,
               youngs_modulus_rail: float | None = None, poisson_rail: float | None = None) -> HertzZone:
    """Multi-Hertzian zone law: ``penetration`` δ = -min(gap) of the undeformed profiles over
    the zone along its normal (δ ≤ 0: open zone, zero force)."""
    es = contact_modulus(youngs_modulus, poisson, youngs_modulus_rail, poisson_rail)
    t = _squeal.mech_hertz_zone(_num("penetration", penetration), _num("curvature_long", curvature_long),
                                _num("curvature_lat", curvature_lat), es)
    return HertzZone(float(penetration), *t)


# --- tangential contact ---------------------------------------------------------------


def kalker_coefficients(a_over_b: float, poisson: float) -> tuple[float, float, float, float]:
    """Kalker's ``(C11, C22, C23, C33)`` (Kalker 1990 Table E.3, linear in a/b, quadratic in
    ν on 1/C, Kalker's asymptotes below 0.1)."""
    return _squeal.mech_kalker_coefficients(_num("a_over_b", a_over_b), _num("poisson", poisson))


_MODEL_OPTIONS = {
    "linear": set(),
    "she": set(),
    "fastsim": {"nx", "ny", "bound", "flexibility"},
    "polach": {"k_a", "k_s"},
    "exact": {"nx", "ny", "factor"},
}


def _options(model: Any, options: dict) -> "_squeal._CreepModel":
    """The native creep model for ``model`` and its options (built and checked once per
    distinct set of options: the FASTSIM and exact grids are reused)."""
    if not isinstance(model, str) or model not in _MODEL_OPTIONS:
        raise InputError(f"invalid argument `model`: must be one of {sorted(_MODEL_OPTIONS)}, got {model!r}")
    unknown = set(options) - _MODEL_OPTIONS[model]
    if unknown:
        raise InputError(f"invalid argument `{sorted(unknown)[0]}`: not an option of model {model!r}")
    for name in ("nx", "ny"):
        v = options.get(name)
        if v is not None and (not isinstance(v, (int, np.integer)) or isinstance(v, bool)):
            raise InputError(f"invalid argument `{name}`: an integer, got {v!r}")
    for name in ("bound", "flexibility"):
        if name in options and not isinstance(options[name], str):
            raise InputError(f"invalid argument `{name}`: a name, got {options[name]!r}")
    key = (model, *sorted((k, int(v) if k in ("nx", "ny") else v) for k, v in options.items()))
    try:
        return _creep_model(key)
    except TypeError:  # an unhashable option value
        raise InputError(f"invalid argument `{sorted(options)[0]}`: not a valid option value") from None


@functools.lru_cache(maxsize=64)
def _creep_model(key: tuple) -> "_squeal._CreepModel":
    name, *opts = key
    return _squeal._CreepModel(name, **dict(opts))


def _num(name: str, v: Any) -> float:
    if v is None:
        raise InputError(f"invalid argument `{name}`: is missing (None); give a number")
    if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
        raise InputError(f"invalid argument `{name}`: a number, got {type(v).__name__}")
    return float(v)


def _speed(speed: Any) -> float:
    return math.nan if speed is None else _num("speed", speed)


def _creep_arrays(xi: Any, eta: Any, phi: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple, bool]:
    arrays = []
    for name, v in (("xi", xi), ("eta", eta), ("phi", phi)):
        if _has_none(v):
            raise InputError(f"invalid argument `{name}`: is missing (None); give a number")
        try:
            arrays.append(np.asarray(v, dtype=float))
        except (TypeError, ValueError):
            raise InputError(f"invalid argument `{name}`: numbers expected") from None
    try:
        b = np.broadcast_arrays(*arrays)
    except ValueError:
        raise InputError("invalid argument `eta`: xi, eta and phi do not broadcast") from None
    scalar = all(a.ndim == 0 for a in arrays)
    shape = b[0].shape
    return (*(np.ascontiguousarray(a.ravel()) for a in b), shape, scalar)


def _semi_axis(name: str, v: Any) -> float:
    from squeal._validate import SEMI_AXIS_MAX

    x = _num(name, v)
    if x > SEMI_AXIS_MAX:
        raise InputError(f"invalid argument `{name}`: a contact semi-axis of at most {SEMI_AXIS_MAX} m "
                         f"(wheel/rail patches are a few mm), got {v!r}")
    return x


def _forces(model: str, normal_force, a, b, xi, eta, phi, friction, shear_modulus, poisson, speed, options):
    opts = _options(model, options)
    x, e, p, shape, scalar = _creep_arrays(xi, eta, phi)
    out = _squeal.mech_creep_forces(opts, _num("normal_force", normal_force), _semi_axis("a", a), _semi_axis("b", b),
                                    _num("shear_modulus", shear_modulus), _num("poisson", poisson),
                                    x, e, p, _friction(friction), _speed(speed))
    return np.asarray(out).reshape(-1, 4), shape, scalar


def creep_force(model: str, *, normal_force: float, a: float, b: float, xi: Any, eta: Any, phi: Any,
                friction: FrictionLike, shear_modulus: float = STEEL_G, poisson: float = STEEL_NU,
                speed: float | None = None, **options: Any):
    """Creep force ``(fx, fy, mz)`` (N, N, N·m) on the wheel.

    ``model``: ``"linear"``, ``"she"``, ``"fastsim"`` (options ``nx``, ``ny`` = 50,
    ``bound="parabolic"|"elliptic"``, ``flexibility="per_direction"|"blended"``: Kalker's
    flexibilities per direction, or blended with the combined flexibility as CONTACT's
    FASTSIM does), ``"polach"`` (options ``k_a``, ``k_s`` = 1: Polach 1999; smaller: the 2005
    extension) or ``"exact"`` (Kalker's exact theory of steady rolling on a half-space grid,
    options ``nx``, ``ny`` = 66 × 52 elements over ``factor`` = 1.05 times the Hertz
    ellipse; :class:`ExponentialFriction` acts per element on the local slip speed, as in
    CONTACT's falling-friction series; see docs/mechanics.md). ``xi``, ``eta``, ``phi`` (1/m) may be numpy arrays
    (broadcast); the result is then three arrays of their shape. ``friction``: a number or a
    friction law; ``speed`` (m/s) only for :class:`ExponentialFriction`.
    """
    f, shape, scalar = _forces(model, normal_force, a, b, xi, eta, phi, friction, shear_modulus, poisson,
                               speed, options)
    if scalar:
        return (float(f[0, 0]), float(f[0, 1]), float(f[0, 2]))
    return tuple(f[:, i].reshape(shape) for i in range(3))


def creep_curve(model: str, *, eta: Any, normal_force: float, a: float, b: float, friction: FrictionLike,
                xi: float = 0.0, phi: float = 0.0, shear_modulus: float = STEEL_G, poisson: float = STEEL_NU,
                speed: float | None = None, **options: Any) -> pl.DataFrame:
    """Normalised creep forces against lateral creepage (as the paper's Figure 4).

    Columns: ``eta``, ``mu`` (the friction law's value), ``fx_over_n``, ``fy_over_n``,
    ``mz_over_n`` (m) with the friction law, and ``fy_over_n_mu0`` with the constant static
    μ0 (the curve without falling friction).
    """
    eta = np.atleast_1d(np.asarray(eta, dtype=float))
    if eta.ndim != 1:
        raise InputError("invalid argument `eta`: a 1-D array")
    f, _, _ = _forces(model, normal_force, a, b, xi, eta, phi, friction, shear_modulus, poisson, speed, options)
    c, _, _ = _forces(model, normal_force, a, b, xi, eta, phi, _static_mu(friction), shear_modulus, poisson,
                      speed, options)
    n = float(normal_force)
    return pl.DataFrame({"eta": eta, "mu": f[:, 3], "fx_over_n": f[:, 0] / n, "fy_over_n": f[:, 1] / n,
                         "mz_over_n": f[:, 2] / n, "fy_over_n_mu0": c[:, 1] / n})


def saturation_creepage(method: str = "she", *, normal_force: float, a: float, b: float,
                        friction: FrictionLike, shear_modulus: float = STEEL_G, poisson: float = STEEL_NU,
                        xi: float = 0.0, eta: float = 1.0, phi: float = 0.0,
                        include_spin: bool = False) -> float:
    """κ, the creepage "at saturation of the contact patch" (eq. 1), in the γ_tot measure.

    ``method="she"`` (default, the paper's: its multibody model uses SHE): β = 3;
    ``"fastsim"``: the adhesion zone of FASTSIM (parabolic bound) vanishes; ``"exact"``: the
    adhesion zone of the exact theory (66 × 52 grid) vanishes. ``(xi, eta, phi)``
    gives the creepage direction; ``friction`` its static μ.
    """
    if not isinstance(method, str):
        raise InputError(f"invalid argument `method`: \"she\", \"fastsim\" or \"exact\", got {method!r}")
    return _squeal.mech_saturation_creepage(method, _num("normal_force", normal_force), _num("a", a), _num("b", b),
                                            _num("shear_modulus", shear_modulus), _num("poisson", poisson),
                                            _static_mu(friction), _num("xi", xi), _num("eta", eta),
                                            _num("phi", phi), bool(include_spin))


def linearise(model: str = "fastsim", *, normal_force: float, speed: float, a: float, b: float,
              xi: float, eta: float, phi: float, friction: FrictionLike, shear_modulus: float = STEEL_G,
              poisson: float = STEEL_NU, **options: Any) -> LinearContact:
    """Linearise a steady contact state: the Jacobian of ``(Fx/N, Fy/N, Mz/N)`` w.r.t.
    ``(ξ, η, φ)`` including the friction law (central differences, see docs/mechanics.md),
    the steady normalised forces and the Hertz stiffness of the patch."""
    opts = _options(model, options)
    k, jac, f0, jc = _squeal.mech_linearise(opts, _num("normal_force", normal_force), _num("speed", speed),
                                        _num("a", a), _num("b", b), _num("shear_modulus", shear_modulus),
                                        _num("poisson", poisson), _num("xi", xi), _num("eta", eta),
                                        _num("phi", phi), _friction(friction))
    return LinearContact(normal_load=float(normal_force), speed=float(speed), normal_stiffness=k,
                         jacobian=np.asarray(jac).reshape(3, 3), steady_force=np.asarray(f0),
                         constant_friction_jacobian=None if jc is None else np.asarray(jc).reshape(3, 3))


def linearise_fastsim_falling(*, normal_force: Any, speed: Any, a: Any, b: Any, xi: Any, eta: Any, phi: Any,
                              mu0: Any, kappa: Any, lambda_: Any = 0.65, shear_modulus: float = STEEL_G,
                              poisson: float = STEEL_NU, nx: int = 50, ny: int = 50,
                              bound: str = "parabolic") -> dict[str, np.ndarray]:
    """Vectorised linearisation for Monte Carlo runs: FASTSIM with the paper's falling
    friction, every argument an array (broadcast) or a number. Returns arrays
    ``normal_stiffness`` (n,), ``jacobian`` (n, 3, 3), ``steady_force`` (n, 3)."""
    _options("fastsim", {"nx": nx, "ny": ny, "bound": bound})
    vals = (normal_force, speed, a, b, xi, eta, phi, mu0, lambda_, kappa)
    try:
        arrs = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in vals))
    except (TypeError, ValueError):
        raise InputError("invalid argument `normal_force`: arguments must be numbers or broadcastable arrays") from None
    arrs = [np.ascontiguousarray(x.ravel()) for x in arrs]
    lam = arrs[8]
    if not np.all((lam >= 0.0) & (lam <= 1.0)):
        raise InputError("invalid argument `lambda_`: must be in [0, 1]")
    k, j, s = _squeal.mech_linearise_fastsim_falling(*arrs, _num("shear_modulus", shear_modulus),
                                                     _num("poisson", poisson), int(nx), int(ny), bound)
    return {"normal_stiffness": np.asarray(k), "jacobian": np.asarray(j).reshape(-1, 3, 3),
            "steady_force": np.asarray(s).reshape(-1, 3)}
