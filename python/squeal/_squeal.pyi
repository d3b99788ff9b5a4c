# Type stubs of the private native module squeal._squeal. Each link keeps its own section.

__version__: str

def _check_positive(x: float) -> float: ...

# --- profiles -------------------------------------------------------------------------

# --- geometry -------------------------------------------------------------------------

# --- mechanics ------------------------------------------------------------------------

# --- wheel ----------------------------------------------------------------------------

import numpy as _np
from os import PathLike as _PathLike

def wheel_axisymmetric_modes(
    outline: _np.ndarray,
    youngs_modulus: float,
    poisson: float,
    density: float,
    harmonics: list[int],
    f_max: float,
    fixed_radius: float | None,
    mesh_size: float | None,
    points: list[float] | None,
    damping: float,
    damping_low_order: float,
    rim_radius: float | None,
) -> dict: ...
def wheel_geometry_modes(
    geometry: dict[str, float],
    youngs_modulus: float,
    poisson: float,
    density: float,
    harmonics: list[int],
    f_max: float,
    mesh_size: float | None,
    damping: float,
    damping_low_order: float,
) -> dict: ...
def wheel_default_geometry(name: str) -> dict[str, float]: ...
def wheel_geometry_outline(geometry: dict[str, float]) -> _np.ndarray: ...
def wheel_mesh(outline: _np.ndarray, mesh_size: float | None = None) -> tuple[_np.ndarray, _np.ndarray, float]: ...
def wheel_read_table(path: str | _PathLike[str]) -> dict: ...
def wheel_write_table(
    path: str | _PathLike[str],
    n: list[int],
    family: list[str],
    kind: list[str],
    nodal_circles: list[int],
    frequency: _np.ndarray,
    damping: _np.ndarray,
    points_y: _np.ndarray,
    points_r: _np.ndarray,
    shapes: _np.ndarray,
) -> None: ...

# --- stability ------------------------------------------------------------------------

# --- curving --------------------------------------------------------------------------
