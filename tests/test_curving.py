"""squeal.curving: the Python contract of the steady curving solve.

The physics is validated in crates/curving/tests/validation.rs (closed forms, balances);
here the same checks run through the public API, plus the input validation."""

import math
import tomllib

import polars as pl
import pytest
from pins import check

import squeal
from squeal import curving

CONTACT_COLUMNS = ["axle", "side", "inner", "contact", "normal_force", "angle_of_attack", "contact_angle", "flank_angle",
                   "wheel_y", "rail_y", "a", "b", "xi", "eta", "phi", "fx", "fy", "mz", "t_gamma"]


@pytest.fixture(scope="module")
def x60_case1():
    return curving.solve(curving.Vehicle.builtin("x60"), curving.Track(300.0, 0.14), 60 / 3.6)


def test_builtins():
    assert set(curving.builtin_names()) >= {"x60", "manchester-v1", "wheelset", "bogie"}
    x60 = curving.Vehicle.builtin("x60")
    assert len(x60.bodies) == 13 and len(x60.wheelsets) == 14
    # 150 kN average axle load (paper, section 2), to 1 %.
    assert x60.mass * 9.81 / 14 == pytest.approx(150e3, rel=0.01)


def test_result_tables(x60_case1):
    r = x60_case1
    assert isinstance(r.contacts, pl.DataFrame)
    for c in CONTACT_COLUMNS:
        assert c in r.contacts.columns
    assert r.wheelsets.height == 14 and r.bodies.height == 27 and r.wheels.height == 28
    # Vertical balance of the train: the primary springs carry everything but the
    # wheelsets (levelled static loads included), to 1 % (cant: cos α, centrifugal sin α).
    primary = r.elements.filter(pl.col("name").str.starts_with("primary"))
    carried = (curving.Vehicle.builtin("x60").mass - 14 * 1600.0) * 9.81
    assert (-primary["fz"]).sum() == pytest.approx(carried, rel=0.01)
    assert r.residual < 1e-7 and r.iterations > 0  # the default tolerance
    third = r.contacts.filter(pl.col("axle") == 3)
    inner = third.filter(pl.col("inner"))
    # Left curve: inner = left wheel, one tread contact; outer wheel one conformal patch
    # from the flange root onto the flank (strips, the default; docs/curving.md), its
    # load-weighted normal between 0.5 and 1 rad.
    assert inner.height == 1 and inner["side"][0] == "left"
    outer = third.filter(~pl.col("inner"))
    assert outer.height == 1 and 0.5 < abs(outer["contact_angle"][0]) < 1.0
    assert inner["eta"][0] > 0 and inner["angle_of_attack"][0] > 0
    # On the tread the lateral creepage is close to the angle of attack (paper, section 4):
    # η = ψ(r/r0)cos δ up to second order, so within 2 %.
    assert inner["eta"][0] == pytest.approx(inner["angle_of_attack"][0], rel=0.02)


def test_from_dict_and_from_toml_round_trip(tmp_path):
    text = curving.Vehicle.builtin("bogie").to_toml()
    d = tomllib.loads(text)
    track = curving.Track(500.0, 0.05)
    a = curving.solve(curving.Vehicle.builtin("bogie"), track, 15.0)
    b = curving.solve(curving.Vehicle.from_dict(d), track, 15.0)
    p = tmp_path / "bogie.toml"
    p.write_text(text)
    c = curving.solve(curving.Vehicle.from_toml(p), track, 15.0)
    for r in (b, c):
        assert r.wheelsets["lateral"].to_list() == pytest.approx(a.wheelsets["lateral"].to_list(), rel=1e-12)


def test_balance_speed():
    # R = 300 m, h = 0.14 m, 1.5 m between rail centres: the exact in-plane balance
    # V² = gR tan(asin(h/s)) to round-off; taken back to the engineering formula V² = gRh/s
    # (the factor (1 − (h/s)²)^(1/4), 0.22 %) it is the quoted 59.7 km/h (its rounding, 0.05).
    t = curving.Track(300.0, 0.14)
    v = curving.balance_speed(t)
    assert v == pytest.approx(math.sqrt(9.81 * 300 * math.tan(math.asin(0.14 / 1.5))), rel=1e-12)
    assert v * (1 - (0.14 / 1.5) ** 2) ** 0.25 * 3.6 == pytest.approx(59.7, abs=0.05)


def test_mirror_symmetry():
    v = curving.Vehicle.builtin("manchester-v1")
    left = curving.solve(v, curving.Track(300.0, 0.1, direction="left"), 18.0)
    right = curving.solve(v, curving.Track(300.0, 0.1, direction="right"), 18.0)
    assert left.wheelsets["lateral"].to_list() == pytest.approx((-right.wheelsets["lateral"]).to_list(), abs=1e-8)
    assert left.wheelsets["angle_of_attack"].to_list() == pytest.approx(
        right.wheelsets["angle_of_attack"].to_list(), abs=1e-8)
    key = ["axle", "inner", "contact"]
    l_ = left.contacts.sort(key)
    r_ = right.contacts.sort(key)
    assert l_["normal_force"].to_list() == pytest.approx(r_["normal_force"].to_list(), rel=1e-6)
    assert l_["eta"].to_list() == pytest.approx((-r_["eta"]).to_list(), abs=1e-8)


def test_global_lateral_balance():
    # Sum of lateral contact forces = -(gravity + centrifugal) in the track plane, 0.5 %
    # (frame-rotation terms over the car length, see the Rust test).
    r = curving.solve(curving.Vehicle.builtin("manchester-v1"), curving.Track(300.0, 0.05), 20.0)
    assert abs(r.lateral_inertial_force) > 1e3
    assert r.lateral_contact_force == pytest.approx(-r.lateral_inertial_force, rel=5e-3)


@pytest.mark.parametrize("radius", [0.0, -300.0, float("nan"), "300"])
def test_bad_radius(radius):
    with pytest.raises(squeal.InputError, match="radius"):
        curving.Track(radius, 0.1)


def test_bad_inputs():
    v = curving.Vehicle.builtin("bogie")
    t = curving.Track(300.0, 0.1)
    with pytest.raises(squeal.InputError, match="speed"):
        curving.solve(v, t, -1.0)
    with pytest.raises(squeal.InputError, match="speed"):
        curving.solve(v, t, float("nan"))
    with pytest.raises(squeal.InputError, match="cant"):
        curving.Track(300.0, float("nan"))
    with pytest.raises(squeal.InputError, match="direction"):
        curving.Track(300.0, 0.1, direction="up")
    with pytest.raises(squeal.InputError, match="friction"):
        curving.Track(300.0, 0.1, friction=-0.1)
    with pytest.raises(squeal.InputError, match="creep_model"):
        curving.solve(v, t, 10.0, creep_model="magic")
    with pytest.raises(squeal.InputError, match="name"):
        curving.Vehicle.builtin("x61")


def test_bad_vehicle_files(tmp_path):
    d = tomllib.loads(curving.Vehicle.builtin("bogie").to_toml())
    d["bodies"][0]["cog_hieght"] = 0.6
    with pytest.raises(squeal.InputError, match="cog_hieght"):
        curving.Vehicle.from_dict(d)
    d = tomllib.loads(curving.Vehicle.builtin("bogie").to_toml())
    d["suspension"][0]["between"] = ["ws1", "frme"]
    with pytest.raises(squeal.InputError, match=r"suspension\[0\]\.between"):
        curving.Vehicle.from_dict(d)
    d = tomllib.loads(curving.Vehicle.builtin("bogie").to_toml())
    del d["wheelsets"]
    with pytest.raises(squeal.InputError, match="wheelsets"):
        curving.Vehicle.from_dict(d)
    p = tmp_path / "typo.toml"
    p.write_text(curving.Vehicle.builtin("bogie").to_toml().replace("nominal_radius", "nominal_radios", 1))
    with pytest.raises(squeal.InputError, match="nominal_radios"):
        curving.Vehicle.from_toml(p)
    with pytest.raises(squeal.InputError, match="missing.toml: cannot read"):
        curving.Vehicle.from_toml(tmp_path / "missing.toml")


def test_convergence_error_carries_diagnostics():
    with pytest.raises(squeal.ConvergenceError) as e:
        curving.solve(curving.Vehicle.builtin("bogie"), curving.Track(300.0, 0.1), 20.0, max_iterations=1)
    assert e.value.iterations >= 1 and e.value.residual > 0
    assert "worst equation" in str(e.value)


def test_levelling_keeps_the_equilibrium_forces():
    # Levelling moves the bodies to their nominal heights without changing the wheel
    # loads on tangent track (same spring forces): the static wheel loads agree to 1e-6.
    v = curving.Vehicle.builtin("manchester-v1")
    t = curving.Track(math.inf, 0.0)
    a = curving.solve(v, t, 10.0, level=True)
    b = curving.solve(v, t, 10.0, level=False)
    assert a.contacts["normal_force"].to_list() == pytest.approx(b.contacts["normal_force"].to_list(), rel=1e-6)
    assert abs(a.bodies.filter(pl.col("name") == "body")["z"][0]) < 1e-9
    assert b.bodies.filter(pl.col("name") == "body")["z"][0] < -0.05  # unloaded springs: sag


@pytest.mark.parametrize("model", ["she", "fastsim", "polach"])
def test_real_profiles(model):
    # (Kalker's unsaturated linear law is left out: with flange contact it has no
    # equilibrium within the continuation's reach.)
    # Default geometry (S1002 on 60E1 1:40): the bogie on R = 300 m without cant at 15 m/s;
    # the leading outer (right) wheel touches its flange (its steepest loaded strip at
    # |δ| > 1 rad, S1002 flange 70°), the leading inner wheel rolls on its tread; lateral
    # forces balance (0.5 %).
    r = curving.solve(curving.Vehicle.builtin("bogie"), curving.Track(300.0, 0.0), 15.0, creep_model=model)
    lead = r.contacts.filter((pl.col("axle") == 1) & (pl.col("normal_force") > 1e3))
    outer = lead.filter(~pl.col("inner"))["flank_angle"].abs().max()
    inner = lead.filter(pl.col("inner"))["flank_angle"].abs().max()
    assert outer > 1.0 and inner < 0.1
    assert r.lateral_contact_force == pytest.approx(-r.lateral_inertial_force, rel=5e-3)


def test_table3_beside_the_paper_as_documented():
    """docs/curving.md: our steady state of the third axle's inner wheel beside the paper's
    Table 3 (strip-wise contact; a regression pin of our own output against the documented
    figures) — N of Cases 1–2 within 7 % (measured +5.3 %, +6.7 %), angle of attack and η
    7–16 % low (measured 7.2–15.4 %), ξ 1–9 % low (measured 1.3–8.8 %); each bound the
    printed figure's rounding. (Before issue 25, with the x60's cars held at their arcs:
    N within 0.9 %, angle of attack and η 10–20 % low, ξ 1–6 % high.)"""
    from squeal import case, study

    sd = case.paper_study()
    rel = {}
    for op in sd.cases:
        s, p = study.steady_state(sd, op, paper_inputs=False), op.paper
        rel[op.name] = {q: getattr(s, q) / getattr(p, q) - 1 for q in ("normal_force", "angle_of_attack", "eta", "xi")}
    for name in ("Case 1", "Case 2"):
        assert abs(rel[name]["normal_force"]) < 0.07, rel[name]
    for r in rel.values():
        assert -0.165 <= r["angle_of_attack"] <= -0.065 and -0.165 <= r["eta"] <= -0.065, r
        assert -0.095 <= r["xi"] <= -0.005, r


def test_wheel_lift_is_diagnosed_with_fraction_limit_and_state():
    """A wheel that lifts is diagnosed (issue 17): the x60 on R 300 m without cant at
    150 km/h (cant deficiency 5.8 m/s²) unloads its inner wheels below the rigid-body
    overturning bound (fraction 0.88 of the path; measured 0.58, the suspension's roll,
    ``crates/curving/tests/envelope.rs``). The error says so and carries the continuation
    fraction reached and the last converged state. (Issue 25: the lift at R 110 m near
    balance was an artefact of cars held at their arcs.)"""
    x60 = curving.Vehicle.builtin("x60")
    with pytest.raises(squeal.ConvergenceError) as e:
        curving.solve(x60, curving.Track(300.0, 0.0), 150 / 3.6)
    err = e.value
    assert "wheel lift at axle" in err.limit and "inner wheel" in err.limit and "singular" not in str(err)
    assert 0.5 < err.fraction < 0.88
    assert len(err.state) == 161 and "ws7.y" in err.state and "car1.x" in err.state


def test_x60_takes_tight_curves_with_cant_excess():
    """Issue 25: R 110 m, 0.14 m cant, 20 km/h (cant excess 0.64 m/s²) solves, the inner
    wheels carry more than the outer ones (static load transfer), every wheel keeps over
    half its static load (the Rust test ``x60_cant_excess.rs`` checks the whole range
    against the hand calculation)."""
    r = curving.solve(curving.Vehicle.builtin("x60"), curving.Track(110.0, 0.14), 20 / 3.6)
    w = r.wheels
    assert w.filter(pl.col("inner"))["q_force"].sum() > w.filter(~pl.col("inner"))["q_force"].sum()
    assert w["q_force"].min() > 35e3


def test_warm_start_matches_cold_and_checks_its_argument(x60_case1):
    """A neighbouring solution (62 km/h) as ``start`` gives the cold solve's state (normal
    forces within 1e-5 of the mean wheel load; measured 5 mN) in a few iterations."""
    x60 = curving.Vehicle.builtin("x60")
    track = curving.Track(300.0, 0.14)
    near = curving.solve(x60, track, 62 / 3.6)
    warm = curving.solve(x60, track, 60 / 3.6, start=near)
    w = x60.mass * 9.81 / 28
    diff = (warm.contacts["normal_force"] - x60_case1.contacts["normal_force"]).abs().max()
    assert diff < 1e-5 * w
    assert 2 * warm.iterations < x60_case1.iterations
    with pytest.raises(squeal.InputError, match="start"):
        curving.solve(x60, track, 60 / 3.6, start="yesterday")
    with pytest.raises(squeal.InputError, match="previous"):
        curving.solve(curving.Vehicle.builtin("bogie"), track, 60 / 3.6, start=near)


def test_nadal_limit_per_wheel(x60_case1):
    """Nadal's limit (tan δ − μ)/(1 + μ tan δ) at S1002's 70° flank and μ = 0.35 is 1.22 on
    the flanging outer wheel of axle 3; NaN on its inner wheel (tread contact only). The
    paper's Case 1 stays below it."""
    wh = x60_case1.wheels.filter(pl.col("axle") == 3)
    outer = wh.filter(~pl.col("inner"))
    t = math.tan(math.radians(70.0))
    assert outer["nadal_limit"][0] == pytest.approx((t - 0.35) / (1 + 0.35 * t), abs=0.01)
    assert math.isnan(wh.filter(pl.col("inner"))["nadal_limit"][0])
    assert (x60_case1.wheels["y_over_q"] < x60_case1.wheels["nadal_limit"].fill_nan(math.inf)).all()


def test_service_envelope_502_of_504():
    """The README's and docs/curving.md's service envelope, in full (benches/curving_sweep.py's
    grid: both vehicles, R 80/150–5000 m, cant 0–0.16 m, μ 0.1–0.6, 4 speeds per chain from the
    cant-excess to the cant-deficiency limit, each warm-started from the previous point): 502
    of 504 converge (a regression pin, tests/pins.py), and the two failures are the flange
    climbing the docs name: Manchester vehicle, R 80 m, μ 0.6, 0.16 m cant, the two lowest
    speeds. ~25 s with a release build."""
    import importlib
    import itertools
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benches"))
    try:
        sweep = importlib.import_module("curving_sweep")
    finally:
        sys.path.pop(0)
    total, failed = 0, []
    for name, radii in sweep.RADII.items():
        v = curving.Vehicle.builtin(name)
        for k, (r, h, mu) in enumerate(itertools.product(radii, sweep.CANTS, sweep.FRICTION)):
            track = curving.Track(r, h, friction=mu, direction="left" if k % 2 == 0 else "right")
            prev = None
            for s in sweep.speeds(r, h, 4):
                total += 1
                try:
                    prev = curving.solve(v, track, s, start=prev)
                except squeal.ConvergenceError as e:
                    failed.append((name, r, h, mu, round(s * 3.6), e.limit))
                    prev = None
    assert total == 504
    check("envelope.converged", total - len(failed))
    assert [f[:4] for f in failed] == [("manchester-v1", 80, 0.16, 0.6)] * 2, failed
    assert all("flange climbing" in f[5] for f in failed), failed
