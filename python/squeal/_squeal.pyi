# Type stubs of the private native module squeal._squeal. Each link keeps its own section.

__version__: str

def _check_positive(x: float) -> float: ...

# --- profiles -------------------------------------------------------------------------

# --- geometry -------------------------------------------------------------------------

# --- mechanics ------------------------------------------------------------------------

# --- wheel ----------------------------------------------------------------------------

# --- stability ------------------------------------------------------------------------

# --- curving --------------------------------------------------------------------------

def curving_builtin_names() -> list[str]: ...
def curving_builtin_text(name: str) -> str: ...
def curving_parse_vehicle(text: str, file: str) -> dict[str, object]: ...
def curving_solve(
    text: str,
    file: str,
    radius: float,
    direction: str,
    cant: float,
    gauge: float,
    rail_distance: float,
    rail: str,
    inclination: float,
    friction: tuple[float, float],
    gauge_face_friction: float | None,
    speed: float,
    creep_model: str,
    conicity: float,
    flange_angle: float,
    flange_clearance: float,
    tolerance: float,
    max_iterations: int,
    level: bool,
) -> dict[str, object]: ...
