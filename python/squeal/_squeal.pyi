# Type stubs of the private native module squeal._squeal. Each link keeps its own section.

__version__: str

def _check_positive(x: float) -> float: ...

# --- profiles -------------------------------------------------------------------------

# --- geometry -------------------------------------------------------------------------

# --- mechanics ------------------------------------------------------------------------

# --- wheel ----------------------------------------------------------------------------

# --- stability ------------------------------------------------------------------------

import numpy as _np
from numpy.typing import NDArray as _NDArray
from typing import Any as _Any, Callable as _Callable

# Rail spec: (kind, vertical[11], lateral[11], table_frequency, table_values.real, table_values.imag)
_RailSpec = tuple[str, list[float], list[float], list[float], list[float], list[float]]
# Contact spec: (N, V, k_N, jacobian[9] row-major, steady_force[3], contact_angle)
_ContactSpec = tuple[float, float, float, list[float], list[float], float]

def _stability_rail_defaults() -> tuple[list[float], list[float]]: ...
def _stability_rail_mobility(
    spec: _RailSpec, frequency: _NDArray[_np.float64], contact_angle: float
) -> _NDArray[_np.complex128]: ...
def _stability_nyquist(
    frequency: list[float], damping: list[float], n_contacts: int, shapes: list[float],
    contacts: list[_ContactSpec], rail_spec: _RailSpec, f_min: float, f_max: float, base_points: int,
) -> dict[str, _Any]: ...
def _stability_poles(
    frequency: list[float], damping: list[float], n_contacts: int, shapes: list[float],
    contacts: list[_ContactSpec], rail_spec: _RailSpec,
) -> tuple[_NDArray[_np.float64], _NDArray[_np.float64]]: ...
def _stability_monte_carlo(
    frequency: list[float], damping: list[float], shapes: list[float],
    linearise: _Callable[[dict[str, _Any]], tuple[float, float, float, list[float], list[float]]],
    nominal: list[float], ranges: list[float], rail_spec: _RailSpec, f_min: float, f_max: float,
    base_points: int, seed: int, start: int, stop: int, threads: int,
) -> dict[str, _Any]: ...
def _stability_modes_from_table(
    path: str, y: list[float], angle: list[float], side: str, damping: str, low_damping: float,
    per_mode: list[float],
) -> tuple[list[float], list[float], list[float], list[int], list[str]]: ...

# --- curving --------------------------------------------------------------------------
