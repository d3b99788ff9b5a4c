"""Study case files: TOML read, validated and filled with defaults.

Every key is checked: an unknown key or a value of the wrong type raises
:class:`squeal.InputError` naming the key (``track.radius``, ``cases[1].friction``) and the
file. The built-in case is the paper's study (``squeal example`` prints it).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from squeal import _squeal, curving, wheel
from squeal._validate import DIRECTIONS  # the contact directions, named once in Rust
from squeal._validate import F_MAX, RUNS_MAX, SPEED_MAX
from squeal.errors import InputError

#: How a case file's built-in wheel can be held (the free–free wheelset: API only).
CASE_WHEEL_BOUNDARIES = ("wheelset", "clamped_bore")

#: The rail models a case file can name (the modal and table rails need data: API only).
CASE_RAILS = tuple(m for m in _squeal.RAIL_MODELS if m in ("rigid", "euler_bernoulli", "timoshenko"))


@dataclass(frozen=True)
class PaperInputs:
    """The paper's Table 3 values for one case (SI)."""

    angle_of_attack: float
    contact_angle: float
    normal_force: float
    xi: float
    eta: float
    phi: float


@dataclass(frozen=True)
class OperatingPoint:
    name: str
    speed: float
    friction: float
    paper: PaperInputs | None = None


@dataclass(frozen=True)
class Study:
    vehicle: str
    radius: float
    cant: float
    direction: str
    inclination: float
    axle: int
    wheel_side: str
    lambda_: float
    kappa_method: str
    fastsim_grid: int
    f_min: float
    f_max: float
    wheel: str
    modal_table: str | None
    rail: str
    runs: int
    seed: int
    ranges: dict[str, Any]
    cases: list[OperatingPoint] = field(default_factory=list)
    source: str = "<built-in>"
    directions: tuple[str, ...] = DIRECTIONS
    rotation: bool = False
    contacts: str = "all"
    rotation_model: str = "gyroscopic"
    """Model of the rolling wheel (``squeal.rotation_model``): ``"gyroscopic"`` (the FE's
    Coriolis and centrifugal terms, docs/wheelfe.md) or ``"first_order"`` (each cos/sin pair
    split by ±nΩ only)."""
    curving_contact: str = "strips"
    """Wheel/rail normal contact of the steady curving (``track.contact``): ``"strips"``
    (strip-wise, continuous in the pose) or ``"multi-hertz"`` (a Hertz zone per gap minimum);
    see :func:`squeal.curving.solve`."""
    contact_dynamics: str = "nonsteady"
    """How the contact responds at the squeal frequencies (``squeal.contact_dynamics``):
    ``"nonsteady"`` (the linearised non-steady FASTSIM with eq. (1) as a local law and friction
    memory, docs/mechanics.md "Non-steady rolling") or ``"steady"`` (the quasi-static creep slope
    at every frequency, the paper's)."""
    wheel_boundary: str = "wheelset"
    """How the built-in wheel's FE holds it (``wheel.boundary``): ``"wheelset"`` (n = 0, 1 with
    the axle, the other wheel and the journal restraint) or ``"clamped_bore"``; see
    :func:`squeal.wheel.wheel_modes`."""
    contact_model: str = "fastsim"
    """Creep model of the per-run linearisation (``squeal.contact_model``): ``"fastsim"`` on
    ``fastsim_grid`` cells per semi-axis, or ``"exact"`` (Kalker's exact theory, 66 × 52)."""


_SCHEMA: dict[str, dict[str, tuple[type, Any]]] = {
    # section -> key -> (type, default); default None = required
    "vehicle": {"builtin": (str, "x60")},
    "track": {"radius": (float, None), "cant": (float, 0.0), "direction": (str, "left"),
              "inclination": (float, 0.025), "contact": (str, "strips")},
    "squeal": {"axle": (int, 3), "wheel": (str, "inner"), "lambda": (float, 0.65), "kappa_method": (str, "she"),
               "fastsim_grid": (int, 40), "f_min": (float, 50.0), "f_max": (float, 10000.0),
               "directions": (list, list(DIRECTIONS)), "rotation": (bool, False),
               "contacts": (str, "all"), "contact_model": (str, "fastsim"), "rotation_model": (str, "gyroscopic"),
               "contact_dynamics": (str, "nonsteady")},
    "wheel": {"builtin": (str, "x60"), "modal_table": (str, ""), "boundary": (str, "wheelset")},
    "rail": {"model": (str, "timoshenko")},
    "monte_carlo": {"runs": (int, 50), "seed": (int, 0), "normal_load": (float, 0.05), "speed": (float, 0.05),
                    "kappa": (float, 0.05), "contact_angle": (float, math.radians(0.5)),
                    "creepage": (list, [0.1, 0.1, 0.1]), "lateral_position": (float, 0.005),
                    # wheel uncertainty (squeal.stability.Ranges): off unless given
                    "frequency_scatter": (float, 0.0), "damping": (list, []), "low_order_damping": (list, [])},
}
_CASE_KEYS = {"name": str, "speed": float, "friction": float, "paper": dict}
_PAPER_KEYS = ("angle_of_attack", "contact_angle", "normal_force", "xi", "eta", "phi")


def _value(v: Any, kind: type, where: str, src: str) -> Any:
    if kind is float:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise InputError(f"{src}: `{where}` must be a finite number, got {v!r}")
        return float(v)
    if kind is int:
        if isinstance(v, bool) or not isinstance(v, int):
            raise InputError(f"{src}: `{where}` must be an integer, got {v!r}")
        return v
    if not isinstance(v, kind):
        raise InputError(f"{src}: `{where}` must be a {kind.__name__}, got {v!r}")
    return v


def _section(doc: dict, name: str, src: str) -> dict[str, Any]:
    raw = doc.get(name, {})
    if not isinstance(raw, dict):
        raise InputError(f"{src}: `{name}` must be a table")
    schema = _SCHEMA[name]
    for k in raw:
        if k not in schema:
            raise InputError(f"{src}: unknown key `{name}.{k}` (allowed: {', '.join(schema)})")
    out = {}
    for k, (kind, default) in schema.items():
        if k in raw:
            out[k] = _value(raw[k], kind, f"{name}.{k}", src)
        elif default is None:
            raise InputError(f"{src}: missing key `{name}.{k}`")
        else:
            out[k] = default
    return out


def _damping_range(v: list, where: str, src: str) -> tuple[float, float] | None:
    """``[]`` (nominal damping) or ``[low, high]``, 0 < low <= high < 1 (log-uniform ζ)."""
    if not v:
        return None
    r = tuple(_value(x, float, where, src) for x in v)
    if len(r) != 2 or not 0.0 < r[0] <= r[1] < 1.0:
        raise InputError(f"{src}: `{where}` must be [] or [low, high] with 0 < low <= high < 1, got {v!r}")
    return r


def _case(raw: Any, i: int, src: str) -> OperatingPoint:
    where = f"cases[{i}]"
    if not isinstance(raw, dict):
        raise InputError(f"{src}: `{where}` must be a table")
    for k in raw:
        if k not in _CASE_KEYS:
            raise InputError(f"{src}: unknown key `{where}.{k}` (allowed: {', '.join(_CASE_KEYS)})")
    for k in ("name", "speed", "friction"):
        if k not in raw:
            raise InputError(f"{src}: missing key `{where}.{k}`")
    name = _value(raw["name"], str, f"{where}.name", src)
    speed = _value(raw["speed"], float, f"{where}.speed", src)
    friction = _value(raw["friction"], float, f"{where}.friction", src)
    if not 0 < speed <= SPEED_MAX:
        raise InputError(f"{src}: `{where}.speed` must be in (0, {SPEED_MAX:g}] m/s, got {speed}")
    if not 0 < friction <= _squeal.MU_MAX:
        raise InputError(f"{src}: `{where}.friction` must be in (0, {_squeal.MU_MAX}] (a wheel/rail friction "
                         f"coefficient), got {friction}")
    paper = None
    if "paper" in raw:
        p = _value(raw["paper"], dict, f"{where}.paper", src)
        for k in p:
            if k not in _PAPER_KEYS:
                raise InputError(f"{src}: unknown key `{where}.paper.{k}` (allowed: {', '.join(_PAPER_KEYS)})")
        missing = [k for k in _PAPER_KEYS if k not in p]
        if missing:
            raise InputError(f"{src}: missing key `{where}.paper.{missing[0]}`")
        paper = PaperInputs(**{k: _value(p[k], float, f"{where}.paper.{k}", src) for k in _PAPER_KEYS})
    return OperatingPoint(name, speed, friction, paper)


RADIUS_RANGE = (50.0, 100_000.0)
"""Curve radii a case file accepts (m): from the tightest tram-train curves to near-tangent."""

MAX_CANT = 0.2
"""Largest cant a case file accepts (m): above EN 13803's 0.18 m limit (0.2 m exceptionally)."""


def _known_wheel(name: str) -> bool:
    try:
        wheel.default_wheel(name)
    except InputError:
        return False
    return True


def _native_name(src: str, key: str, value: str, known, names) -> None:
    if not known(value):
        raise InputError(f"{src}: `{key}` = {value!r} is not a built-in name (known: {names()})")


def parse(text: str, source: str = "<string>") -> Study:
    """Parse and validate a case file's text."""
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise InputError(f"{source}: {e}") from None
    allowed = set(_SCHEMA) | {"cases"}
    for k in doc:
        if k not in allowed:
            raise InputError(f"{source}: unknown key `{k}` (allowed: {', '.join(sorted(allowed))})")
    s = {name: _section(doc, name, source) for name in _SCHEMA}
    cases_raw = doc.get("cases", [])
    if not isinstance(cases_raw, list) or not cases_raw:
        raise InputError(f"{source}: `cases` must be a non-empty array of tables ([[cases]])")
    cases = [_case(c, i, source) for i, c in enumerate(cases_raw)]
    names = [c.name for c in cases]
    for i, n in enumerate(names):
        if n in names[:i]:
            raise InputError(f"{source}: `cases[{i}].name` = {n!r} repeats `cases[{names.index(n)}].name` "
                             "(case names key every output table)")
        if not n.strip():
            raise InputError(f"{source}: `cases[{i}].name` is empty")
    t, q, mc = s["track"], s["squeal"], s["monte_carlo"]
    checks = [
        (RADIUS_RANGE[0] <= t["radius"] <= RADIUS_RANGE[1], "track.radius",
         f"must be in [{RADIUS_RANGE[0]:g}, {RADIUS_RANGE[1]:g}] m (a curve's radius), got {t['radius']}"),
        (0.0 <= t["cant"] <= MAX_CANT, "track.cant",
         f"must be in [0, {MAX_CANT}] m (EN 13803 allows at most 0.18 m, 0.2 m exceptionally), got {t['cant']}"),
        (abs(t["inclination"]) <= 0.2, "track.inclination",
         f"must be within ±0.2 rad (rail inclinations are 1:20 to 1:40, 0.05 to 0.025 rad), got {t['inclination']}"),
        (t["direction"] in ("left", "right"), "track.direction", "must be \"left\" or \"right\""),
        (t["contact"] in ("strips", "multi-hertz"), "track.contact", "must be \"strips\" or \"multi-hertz\""),
        (q["axle"] >= 1, "squeal.axle", "must be >= 1"),
        (q["wheel"] in ("inner", "outer"), "squeal.wheel", "must be \"inner\" or \"outer\""),
        (0.0 <= q["lambda"] <= 1.0, "squeal.lambda", "must be in [0, 1]"),
        (q["kappa_method"] in ("she", "fastsim", "exact"), "squeal.kappa_method",
         "must be \"she\", \"fastsim\" or \"exact\""),
        (q["contact_model"] in _squeal.CREEP_MODELS, "squeal.contact_model",
         f"must be one of {list(_squeal.CREEP_MODELS)}"),
        (q["contact_dynamics"] in ("nonsteady", "steady"), "squeal.contact_dynamics",
         "must be \"nonsteady\" or \"steady\""),
        (q["contact_dynamics"] == "steady" or q["contact_model"] == "fastsim", "squeal.contact_dynamics",
         "\"nonsteady\" is the non-steady FASTSIM: it needs contact_model = \"fastsim\" (or set \"steady\")"),
        (4 <= q["fastsim_grid"] <= 2000, "squeal.fastsim_grid", "must be in 4..=2000 (cells per semi-axis)"),
        (q["contacts"] in ("all", "largest"), "squeal.contacts", "must be \"all\" or \"largest\""),
        (q["rotation_model"] in ("gyroscopic", "first_order"), "squeal.rotation_model",
         "must be \"gyroscopic\" or \"first_order\""),
        (0 < q["f_min"] < q["f_max"], "squeal.f_min", "must satisfy 0 < f_min < f_max"),
        (q["f_max"] <= F_MAX, "squeal.f_max",
         f"must be at most {F_MAX:g} Hz (the contact models' validated band; the modal table ends at 12 kHz), "
         f"got {q['f_max']}"),
        (s["rail"]["model"] in CASE_RAILS, "rail.model", f"must be one of {list(CASE_RAILS)}"),
        (s["wheel"]["boundary"] in CASE_WHEEL_BOUNDARIES, "wheel.boundary",
         f"must be one of {list(CASE_WHEEL_BOUNDARIES)}"),
        (1 <= mc["runs"] <= RUNS_MAX, "monte_carlo.runs", f"must be in 1..={RUNS_MAX}, got {mc['runs']}"),
        (0 <= mc["seed"] < 2**64, "monte_carlo.seed", f"must be in [0, 2**64), got {mc['seed']}"),
        *((0.0 <= mc[k] < 1.0, f"monte_carlo.{k}", f"must be a relative half-width in [0, 1), got {mc[k]}")
          for k in ("normal_load", "speed", "kappa")),
        (0.0 <= mc["contact_angle"] <= 0.5, "monte_carlo.contact_angle", "must be a half-width in [0, 0.5] rad"),
        (0.0 <= mc["lateral_position"] <= 0.05, "monte_carlo.lateral_position",
         "must be a half-width in [0, 0.05] m"),
        (len(mc["creepage"]) == 3, "monte_carlo.creepage", "must be [xi, eta, phi] half-widths"),
        (0.0 <= mc["frequency_scatter"] < 1.0, "monte_carlo.frequency_scatter", "must be in [0, 1)"),
        (bool(q["directions"]) and all(d in DIRECTIONS for d in q["directions"])
         and len(set(q["directions"])) == len(q["directions"]), "squeal.directions",
         f"must be distinct names from {list(DIRECTIONS)}, got {q['directions']!r}"),
    ]
    for ok, key, why in checks:
        if not ok:
            raise InputError(f"{source}: `{key}` {why}")
    ranges = {k: mc[k] for k in ("normal_load", "speed", "kappa", "contact_angle", "lateral_position")}
    ranges["creepage"] = tuple(_value(v, float, "monte_carlo.creepage", source) for v in mc["creepage"])
    if not all(0.0 <= v < 1.0 for v in ranges["creepage"]):
        raise InputError(f"{source}: `monte_carlo.creepage` must be relative half-widths in [0, 1)")
    _native_name(source, "vehicle.builtin", s["vehicle"]["builtin"], lambda v: v in curving.builtin_names(),
                 lambda: ", ".join(curving.builtin_names()))
    if not s["wheel"]["modal_table"]:
        _native_name(source, "wheel.builtin", s["wheel"]["builtin"], _known_wheel, lambda: "x60")
    ranges["frequency_scatter"] = mc["frequency_scatter"]
    for key in ("damping", "low_order_damping"):
        ranges[key] = _damping_range(mc[key], f"monte_carlo.{key}", source)
    return Study(
        vehicle=s["vehicle"]["builtin"], radius=t["radius"], cant=t["cant"], direction=t["direction"],
        inclination=t["inclination"], axle=q["axle"], wheel_side=q["wheel"], lambda_=q["lambda"],
        kappa_method=q["kappa_method"], fastsim_grid=q["fastsim_grid"], contact_model=q["contact_model"], contact_dynamics=q["contact_dynamics"], f_min=q["f_min"], f_max=q["f_max"],
        wheel=s["wheel"]["builtin"], modal_table=s["wheel"]["modal_table"] or None, rail=s["rail"]["model"],
        runs=mc["runs"], seed=mc["seed"], ranges=ranges, cases=cases, source=source,
        directions=tuple(q["directions"]), rotation=q["rotation"], contacts=q["contacts"],
        rotation_model=q["rotation_model"], curving_contact=t["contact"],
        wheel_boundary=s["wheel"]["boundary"],
    )


def load(path: str | Path) -> Study:
    """Read a case file (errors name the file and key)."""
    p = Path(path)
    try:
        text = p.read_bytes().decode("utf-8")
    except OSError as e:
        raise InputError(f"{p}: cannot read case file ({e.strerror})") from None
    except UnicodeDecodeError as e:
        line = p.read_bytes()[: e.start].count(b"\n") + 1
        raise InputError(f"{p}: line {line}: not a text (UTF-8) case file") from None
    return parse(text, str(p))


def example_text() -> str:
    """The built-in case file of the paper's study."""
    return resources.files("squeal").joinpath("cases/paper.toml").read_text()


PAPER_DIRECTIONS = ("lateral", "normal", "spin")
"""The coupled directions of the paper's own model as squeal reads it (no longitudinal coupling)."""


def paper_model(study: Study) -> Study:
    """``study`` with the paper's own model (the built-in case's default before the faithful one,
    kept as a named variant): lateral, normal and spin coupled, a standing wheel, the wheel's
    modal frequencies and damping fixed, and the quasi-static contact (the paper's linearised
    creep slope at every frequency, ``contact_dynamics = "steady"``)."""
    from dataclasses import replace

    fixed = {"frequency_scatter": 0.0, "damping": None, "low_order_damping": None}
    return replace(study, directions=PAPER_DIRECTIONS, rotation=False, ranges={**study.ranges, **fixed},
                   contact_dynamics="steady")


def paper_study() -> Study:
    return parse(example_text(), "<built-in paper.toml>")
