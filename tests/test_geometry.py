"""squeal.contact geometry: the Python contract and its agreement with the benchmark."""

import math
import os

import numpy as np
import polars as pl
import pytest
from pins import PINS, check

import squeal
from squeal import contact, profiles

COLUMNS = ["lateral_shift", "side", "contact", "wheel_y", "rail_y", "rolling_radius", "contact_angle", "roll", "gap"]


@pytest.fixture(scope="module")
def pair():
    return profiles.s1002(), profiles.rail_60e1()


def test_geometry_table_contract(pair):
    w, r = pair
    shifts = np.linspace(-0.01, 0.01, 41)
    t = contact.geometry_table(w, r, shifts)
    assert isinstance(t, pl.DataFrame)
    assert all(c in t.columns for c in COLUMNS)
    main = t.filter(pl.col("contact") == 0)
    assert main.height == 2 * shifts.size
    assert set(main["side"].unique()) == {"left", "right"}
    assert main["gap"].abs().max() < 1e-9
    # Positive shift moves the wheelset to the right: the right wheel rolls on a larger radius
    # and reaches the flange (contact angle > 1 rad) at +10 mm, the left at -10 mm.
    end = main.filter(pl.col("lateral_shift") == shifts[-1])
    right = end.filter(pl.col("side") == "right")
    left = end.filter(pl.col("side") == "left")
    assert right["rolling_radius"][0] > left["rolling_radius"][0]
    assert right["contact_angle"][0] > 0.7 > left["contact_angle"][0]
    assert right["roll"][0] < 0  # the right side drops
    start = main.filter(pl.col("lateral_shift") == shifts[0])
    assert start.filter(pl.col("side") == "left")["contact_angle"][0] > 0.7
    # Mirror symmetry of the symmetric wheelset: shift -s on the left equals +s on the right.
    a = main.filter((pl.col("side") == "left") & (pl.col("lateral_shift") < 0)).sort("lateral_shift", descending=True)
    b = main.filter((pl.col("side") == "right") & (pl.col("lateral_shift") > 0)).sort("lateral_shift")
    assert np.allclose(a["wheel_y"].to_numpy(), b["wheel_y"].to_numpy(), atol=1e-7)
    assert np.allclose(a["roll"].to_numpy(), -b["roll"].to_numpy(), atol=1e-9)


def test_yaw_moves_the_flange_contact_ahead(pair):
    w, r = pair
    psi = -0.02
    t = contact.geometry_table(w, r, [0.009], yaw=psi)
    f = t.filter((pl.col("side") == "right") & (pl.col("contact") == 0))
    x, delta, rr, yw = f["x"][0], f["contact_angle"][0], f["rolling_radius"][0], f["wheel_y"][0]
    # Small-angle trace line of the right wheel: the yawed wheel plane sits at
    # x = (0.75 + y_w)·ψ and the contact leads by -r·tan(δ)·ψ on the circle. Terms of
    # order r·ψ·roll (0.1 mm here) are neglected, hence 0.3 mm; the exact lead is checked
    # against CONTACT in the Rust Manchester test.
    expected = (0.75 + yw) * psi - rr * math.tan(delta) * psi
    assert abs(x - expected) < 0.3e-3
    assert abs(rr * math.tan(delta) * psi) > 5e-3  # the lead is large on the flange
    none = contact.geometry_table(w, r, [0.009])
    assert abs(none.filter(pl.col("contact") == 0)["x"]).max() < 1e-12


def test_manchester_flange_onset(refdir):
    w = profiles.read(refdir / "MBench_S1002_v3.prw")
    r = profiles.read(refdir / "MBench_UIC60_v3.prr", cant=math.atan(1 / 40))
    shifts = np.arange(0, 10.01, 0.5) * 1e-3
    t = contact.geometry_table(w, r, shifts, yaw=-2.4 * shifts, inclination=math.atan(1 / 40))
    right = t.filter((pl.col("side") == "right") & (pl.col("contact") == 0)).sort("lateral_shift")
    flange = right["contact_angle"].to_numpy() > 0.6
    first = shifts[np.argmax(flange)]
    # CONTACT's reference output: flange root at 6.0 mm, flange from 6.5 mm.
    assert first == pytest.approx(6.5e-3) and not flange[shifts < 6.4e-3].any()


def test_equivalent_conicity_regression_pin(pair):
    """A regression pin, not a validation: γe of the analytic S1002 on 60E1 1:40 at 1435 mm is
    our own output (no public reference value for this pair; the EN 15302 annex's reference
    profiles are others). docs/geometry.md prints 0.356 / 0.177 / 0.294 at ŷ = 1 / 3 / 6 mm:
    the pins hold the full values (tests/pins.py), and the docs' digits are their rounding."""
    w, r = pair
    g = contact.equivalent_conicity(w, r, 0.003)
    for amplitude, name, printed in ((0.001, "conicity.1mm", 0.356), (0.003, "conicity.3mm", 0.177),
                                     (0.006, "conicity.6mm", 0.294)):
        got = contact.equivalent_conicity(w, r, amplitude)
        check(name, got)
        assert round(PINS[name].value, 3) == printed
    assert contact.equivalent_conicity(w, r, 0.003, gauge=1.437) != pytest.approx(g, rel=1e-6)


def test_errors_name_the_argument(pair):
    w, r = pair
    with pytest.raises(squeal.InputError, match="gauge"):
        contact.geometry_table(w, r, [0.0], gauge=-1)
    with pytest.raises(squeal.InputError, match="rail"):
        contact.geometry_table(w, w, [0.0])
    with pytest.raises(squeal.InputError, match="lateral_shift"):
        contact.geometry_table(w, r, [math.nan])
    with pytest.raises(squeal.InputError, match="yaw"):
        contact.geometry_table(w, r, [0.0, 0.001], yaw=[0.0, 0.1, 0.2])
    with pytest.raises(squeal.InputError, match="amplitude"):
        contact.equivalent_conicity(w, r, -1.0)
    with pytest.raises(squeal.InputError, match="lateral_shift"):
        contact.geometry_table(w, r, [0.2])


def test_regime_column_follows_the_shift(pair):
    """Issue 17: every row carries its wheel's regime. S1002/60E1 without yaw: the right
    wheel is on its tread (or a tread two-point contact) up to 6 mm, on its 70° flange at
    the onset (CONTACT: 6.0-6.5 mm), climbing just past it, and beyond the profile (on
    the flange tip) at 50-60 mm of shift, where the table used to look like any other."""
    w, r = pair
    t = contact.geometry_table(w, r, np.arange(0.0, 0.0701, 0.0001))
    assert t["regime"].dtype == pl.String
    right = t.filter((pl.col("side") == "right") & (pl.col("contact") == 0))
    at = dict(zip(right["lateral_shift"].round(4).to_list(), right["regime"].to_list()))
    assert at[0.003] == "tread"
    assert at[0.0055] in ("tread", "two-point")
    assert "flange" in right.filter(pl.col("lateral_shift").is_between(0.006, 0.007))["regime"].to_list()
    assert at[0.008] == "climbing"
    assert set(right.filter(pl.col("lateral_shift") >= 0.05)["regime"]) == {"beyond the profile"}
    # The left wheel stays on its tread up to 30 mm; later its contact runs off the field
    # side of the profiles (beyond the profile as well).
    left = t.filter((pl.col("side") == "left") & (pl.col("lateral_shift") <= 0.03))
    assert set(left["regime"]) <= {"tread", "two-point"}


def test_cli_geometry_files_gauge_yaw_out(tmp_path, refdir):
    """`squeal geometry` takes profile files, gauge, yaw and --out table.parquet: the
    Manchester benchmark files give the analytic pair's regimes (the files agree with it to
    45 µm, docs/geometry.md)."""
    from click.testing import CliRunner

    from squeal.cli import cli

    ref = str(refdir)
    out = tmp_path / "table.parquet"
    args = ["geometry", "--min-shift", "0", "--max-shift", "0.06", "--step", "0.005", "--gauge", "1.435",
            "--yaw", "0.001", "--wheel", os.path.join(ref, "MBench_S1002_v3.prw"),
            "--rail", os.path.join(ref, "MBench_UIC60_v3.ban"), "--out", str(out)]
    r = CliRunner().invoke(cli, args)
    assert r.exit_code == 0, r.output
    t = pl.read_parquet(out)
    assert "regime" in t.columns and (t["yaw"] == 0.001).all()
    right = t.filter((pl.col("side") == "right") & (pl.col("contact") == 0))
    assert right["regime"][0] in ("tread", "two-point") and right["regime"][-1] == "beyond the profile"
    bad = CliRunner().invoke(cli, ["geometry", "--out", str(tmp_path / "no" / "dir" / "t.parquet")])
    assert bad.exit_code != 0 and "--out" in str(bad.exception or bad.output)


def test_patch_table_contract_and_the_squeal_steps_patch(pair):
    """``squeal.contact.patch_table`` (issue 25): one row per shift, side and patch, each
    wheel carrying ``normal_force``; the ellipse columns are the strip patch's equivalent
    Hertz ellipse (checked against CONTACT in ``crates/curving/tests/strips_contact.rs``:
    single-lobe tread patches within 6.7 % of area and 0.56 mm). At the paper-inputs
    route's tread point (6.3 mm, 69.7 kN on the inner wheel) it is Hertz on that point's
    curvature sums: measured 0.2 % and 1.3 % on the semi-axes; 3 % allowed."""
    wheel, rail = pair
    t = contact.patch_table(wheel, rail, [0.0, 0.0063], normal_force=69.7e3)
    assert t.columns[:9] == ["lateral_shift", "side", "patch", "normal_force", "area", "length", "width",
                             "contact_angle", "y"]
    per_wheel = t.group_by("lateral_shift", "side").agg(pl.col("normal_force").sum())
    assert per_wheel["normal_force"].to_list() == pytest.approx([69.7e3] * 4, rel=1e-6)
    row = t.filter((pl.col("lateral_shift") == 0.0063) & (pl.col("side") == "left")).row(0, named=True)
    assert row["area"] == pytest.approx(math.pi * row["length"] * row["width"] / 4, rel=1e-12)
    g = contact.geometry_table(wheel, rail, [0.0063]).filter((pl.col("side") == "left") & (pl.col("contact") == 0))
    h = contact.hertz(69.7e3, 0.5 / g["rolling_radius"][0], 0.5 * (g["wheel_curvature"][0] + g["rail_curvature"][0]))
    assert row["length"] == pytest.approx(2 * h.a, rel=0.03) and row["width"] == pytest.approx(2 * h.b, rel=0.03)
    assert 0 < row["contact_angle"] < 0.02  # the tread, just off the crown
    flange = t.filter((pl.col("lateral_shift") == 0.0063) & (pl.col("side") == "right"))
    assert flange["contact_angle"].max() > 0.8  # the outer wheel on its flange (positive towards it)
    with pytest.raises(squeal.InputError, match="contact"):
        contact.patch_table(wheel, rail, [0.0], normal_force=1e4, contact="hertz")
    with pytest.raises(squeal.InputError, match="normal_force"):
        contact.patch_table(wheel, rail, [0.0], normal_force=-1.0)
