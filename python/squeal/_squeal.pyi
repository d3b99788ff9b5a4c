# Type stubs of the private native module squeal._squeal. Each link keeps its own section.

__version__: str

def _check_positive(x: float) -> float: ...

# --- profiles -------------------------------------------------------------------------

import numpy as _np
from numpy.typing import NDArray as _NDArray

class _Profile:
    """Native wheel/rail profile (metres, squeal's profile convention)."""

    @staticmethod
    def s1002() -> _Profile: ...
    @staticmethod
    def rail_60e1() -> _Profile: ...
    @staticmethod
    def read(path: str, kind: str | None = None, cant: float = 0.0, smoothing: float = 0.0) -> _Profile: ...
    @staticmethod
    def from_points(
        y: _NDArray[_np.float64], z: _NDArray[_np.float64], kind: str, smoothing: float = 0.0
    ) -> _Profile: ...
    @property
    def kind(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def is_analytic(self) -> bool: ...
    @property
    def domain(self) -> tuple[float, float]: ...
    def points(self) -> tuple[_NDArray[_np.float64], _NDArray[_np.float64]]: ...
    def evaluate(
        self, y: _NDArray[_np.float64]
    ) -> tuple[_NDArray[_np.float64], _NDArray[_np.float64], _NDArray[_np.float64]]: ...

# --- geometry -------------------------------------------------------------------------

def geometry_table(
    wheel: _Profile,
    rail: _Profile,
    lateral_shift: _NDArray[_np.float64],
    yaw: _NDArray[_np.float64],
    gauge: float,
    gauge_height: float,
    back_to_back: float,
    flange_back: float,
    wheel_radius: float,
    inclination: float,
    max_gap: float,
) -> dict[str, _NDArray]: ...
def equivalent_conicity(
    wheel: _Profile,
    rail: _Profile,
    amplitude: float,
    gauge: float,
    gauge_height: float,
    back_to_back: float,
    flange_back: float,
    wheel_radius: float,
    inclination: float,
) -> float: ...

# --- mechanics ------------------------------------------------------------------------

# --- wheel ----------------------------------------------------------------------------

# --- stability ------------------------------------------------------------------------

# --- curving --------------------------------------------------------------------------
