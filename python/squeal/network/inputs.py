"""Network inputs: the curves table (CSV or parquet), friction scenarios and vehicles,
validated once; every error names the file, the row (``curve_id``) and the column.

Curves: ``curve_id`` (text: letters, digits, ``_ . -``; it names the output partition),
``radius`` (m), ``cant`` (m, height of the outer rail), ``direction`` (``left``/``right``),
``length`` (m), ``speed`` (m/s; several as ``"11.1;16.7"`` in CSV or a list column in
parquet), ``rail`` (profile name, e.g. ``60E1``), optional ``gauge`` (m, default 1.435) and
``inclination`` (rad, default 0.025).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import polars as pl

from squeal import _squeal, curving
from squeal._validate import CURVES_MAX
from squeal.case import MAX_CANT
from squeal.errors import InputError

REQUIRED = ("curve_id", "radius", "cant", "direction", "length", "speed", "rail")
OPTIONAL = {"gauge": 1.435, "inclination": 0.025}
_ID = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")
GAUGE_RANGE = (1.425, 1.470)
"""Gauges accepted (m): 1435 mm standard gauge, −10 mm tight to +35 mm (the widest widening
of old European practice for very small radii); a wider gauge is not standard-gauge track."""


@dataclass(frozen=True)
class Curve:
    curve_id: str
    radius: float
    cant: float
    direction: str
    length: float
    speeds: tuple[float, ...]
    rail: str
    gauge: float = OPTIONAL["gauge"]
    inclination: float = OPTIONAL["inclination"]


@dataclass(frozen=True)
class Scenario:
    """A friction scenario: μ0 of the wheel/rail contact and λ of the paper's falling
    friction μ0(1 − λ e^{−κ/γ}) (eq. (1)); λ = 0 is a non-falling (positive) characteristic."""

    name: str
    mu: float
    lambda_: float


#: Default scenarios. μ: dry rail 0.5 and humid/wet rail 0.3 are the values of the brief,
#: inside the ranges the tribology literature reports (dry 0.4–0.6, wet/humid 0.2–0.3:
#: Olofsson & Lewis, "Tribology of the wheel–rail contact", Handbook of Railway Vehicle
#: Dynamics, 2006). λ = 0.65 is the paper's eq. (1). Top-of-rail friction modifiers aim at an
#: intermediate μ (0.3–0.4) with a positive creep-curve slope (Eadie et al., Wear 265, 2008),
#: modelled here as μ = 0.35 and λ = 0 (no falling friction).
SCENARIOS: dict[str, Scenario] = {
    "dry": Scenario("dry", 0.5, 0.65),
    "humid": Scenario("humid", 0.3, 0.65),
    "friction_modifier": Scenario("friction_modifier", 0.35, 0.0),
}


def _where(src: str, cid: str | None, col: str) -> str:
    return f"{src}: row curve_id={cid!r}, column `{col}`" if cid is not None else f"{src}: column `{col}`"


def _speeds(v, where: str) -> tuple[float, ...]:
    if isinstance(v, str):
        try:
            vals = [float(x) for x in v.replace(",", ";").split(";") if x.strip()]
        except ValueError:
            raise InputError(f"{where}: not a speed or a `;`-separated list of speeds (m/s): {v!r}") from None
    elif isinstance(v, (list, tuple, pl.Series)):
        vals = [float(x) for x in v]
    elif isinstance(v, (int, float)) and not isinstance(v, bool):
        vals = [float(v)]
    else:
        raise InputError(f"{where}: must be a speed in m/s or a list of them, got {v!r}")
    if not vals or not all(math.isfinite(x) and x > 0 for x in vals):
        raise InputError(f"{where}: speeds must be finite and > 0 m/s, got {v!r}")
    if len(set(vals)) != len(vals):
        raise InputError(f"{where}: repeated speed in {v!r}")
    return tuple(vals)


def _number(row: dict, col: str, where: str) -> float:
    v = row[col]
    if isinstance(v, str):
        try:
            v = float(v)
        except ValueError:
            raise InputError(f"{where}: must be a number, got {v!r}") from None
    if v is None or isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise InputError(f"{where}: must be a finite number, got {v!r}")
    return float(v)


def read_curves(path: str | Path) -> list[Curve]:
    """The curves of a CSV or parquet file, validated (InputError naming file, row, column)."""
    p = Path(path)
    src = str(p)
    if not p.is_file():
        raise InputError(f"{src}: no such network file")
    try:
        if p.suffix.lower() == ".parquet":
            df = pl.read_parquet(p)
        else:
            df = pl.read_csv(p, infer_schema=False, comment_prefix="#")  # all text: checked below
    except Exception as e:  # polars' parse errors, one line
        raise InputError(f"{src}: cannot read the network table ({type(e).__name__}: {e})") from None
    return curves_from_frame(df, src)


def curves_from_frame(df: pl.DataFrame, src: str = "<table>") -> list[Curve]:
    allowed = set(REQUIRED) | set(OPTIONAL)
    for c in df.columns:
        if c not in allowed:
            raise InputError(f"{src}: unknown column `{c}` (allowed: {', '.join([*REQUIRED, *OPTIONAL])})")
    for c in REQUIRED:
        if c not in df.columns:
            raise InputError(f"{src}: missing column `{c}`")
    if df.is_empty():
        raise InputError(f"{src}: no curves")
    if df.height > CURVES_MAX:
        raise InputError(f"{src}: {df.height} curves, at most {CURVES_MAX} (split the network)")
    curves, seen = [], set()
    for row in df.iter_rows(named=True):
        cid = row["curve_id"]
        cid = None if cid is None else str(cid)
        if cid is None or not _ID.match(cid):
            raise InputError(f"{_where(src, cid, 'curve_id')}: must be 1-64 letters, digits, `_`, `.` or `-`")
        if cid in seen:
            raise InputError(f"{_where(src, cid, 'curve_id')}: repeated curve_id")
        seen.add(cid)
        w = lambda col: _where(src, cid, col)  # noqa: E731
        radius = _number(row, "radius", w("radius"))
        if not radius > 0:
            raise InputError(f"{w('radius')}: must be > 0 m, got {radius}")
        cant = _number(row, "cant", w("cant"))
        if not 0 <= cant <= MAX_CANT:
            raise InputError(f"{w('cant')}: must be in [0, {MAX_CANT}] m (EN 13803), got {cant}")
        direction = str(row["direction"]).strip()
        if direction not in ("left", "right"):
            raise InputError(f"{w('direction')}: must be \"left\" or \"right\", got {row['direction']!r}")
        length = _number(row, "length", w("length"))
        if not length > 0:
            raise InputError(f"{w('length')}: must be > 0 m, got {length}")
        rail = str(row["rail"] or "").strip()
        if not rail:
            raise InputError(f"{w('rail')}: empty rail profile name")
        opt = {}
        for col, default in OPTIONAL.items():
            v = row.get(col)
            opt[col] = default if v is None or (isinstance(v, str) and not v.strip()) else _number(row, col, w(col))
        if not GAUGE_RANGE[0] <= opt["gauge"] <= GAUGE_RANGE[1]:
            raise InputError(f"{w('gauge')}: must be in [{GAUGE_RANGE[0]}, {GAUGE_RANGE[1]}] m, got {opt['gauge']}")
        if abs(opt["inclination"]) > 0.2:
            raise InputError(f"{w('inclination')}: must be within ±0.2 rad, got {opt['inclination']}")
        curves.append(Curve(cid, radius, cant, direction, length, _speeds(row["speed"], w("speed")), rail,
                            opt["gauge"], opt["inclination"]))
    return curves


def scenarios(spec: str | Path | None) -> list[Scenario]:
    """Scenarios by built-in names (``"dry,humid"``) or from a CSV file ``name,mu,lambda``."""
    if spec is None:
        return list(SCENARIOS.values())
    p = Path(str(spec))
    if p.suffix.lower() == ".csv":
        if not p.is_file():
            raise InputError(f"--scenarios {p}: no such file")
        df = pl.read_csv(p, infer_schema=False, comment_prefix="#")
        for c in ("name", "mu", "lambda"):
            if c not in df.columns:
                raise InputError(f"{p}: missing column `{c}`")
        out = []
        for row in df.iter_rows(named=True):
            where = f"{p}: row name={row['name']!r}"
            mu, lam = _number(row, "mu", where + ", column `mu`"), _number(row, "lambda", where + ", column `lambda`")
            if not 0 < mu <= _squeal.MU_MAX:
                raise InputError(f"{where}, column `mu`: must be in (0, {_squeal.MU_MAX}], got {mu}")
            if not 0 <= lam <= 1:
                raise InputError(f"{where}, column `lambda`: must be in [0, 1], got {lam}")
            out.append(Scenario(str(row["name"]), mu, lam))
    else:
        names = [s.strip() for s in str(spec).split(",") if s.strip()]
        bad = [n for n in names if n not in SCENARIOS]
        if bad or not names:
            raise InputError(f"--scenarios: unknown scenario {bad[0] if bad else spec!r} "
                             f"(built-in: {', '.join(SCENARIOS)}; or a CSV file name,mu,lambda)")
        out = [SCENARIOS[n] for n in names]
    if len({s.name for s in out}) != len(out):
        raise InputError(f"--scenarios {spec}: repeated scenario name")
    return out


def vehicle_spec(spec: str) -> tuple[str, str]:
    """(name, source) of a vehicle: a built-in name or a TOML file (checked now)."""
    if spec.endswith(".toml"):
        curving.Vehicle.from_toml(spec)  # checked now: the InputError names the file and key
        return Path(spec).stem, str(Path(spec).resolve())
    if spec not in curving.builtin_names():
        raise InputError(f"--vehicle {spec!r}: not a built-in vehicle ({', '.join(curving.builtin_names())}) "
                         "nor a .toml file")
    return spec, spec


def load_vehicle(source: str) -> curving.Vehicle:
    return curving.Vehicle.from_toml(source) if source.endswith(".toml") else curving.Vehicle.builtin(source)
