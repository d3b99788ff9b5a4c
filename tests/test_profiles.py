"""squeal.profiles: the Python contract, readers and errors."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import squeal
from squeal import profiles


def test_s1002_contract():
    w = profiles.s1002()
    assert w.kind == "wheel" and w.is_analytic
    assert w.height(-0.055) == pytest.approx(0.028, abs=1e-12)
    assert w.height(0.0) == pytest.approx(0.0, abs=1e-15)
    y = np.linspace(-0.06, 0.05, 7)
    h = w.height(y)
    assert isinstance(h, np.ndarray) and h.shape == y.shape
    assert np.allclose(h, [w.height(v) for v in y])
    assert math.isnan(w.height(0.2))
    assert isinstance(w.y, np.ndarray) and w.y.shape == w.z.shape
    assert np.allclose(w.height(w.y), w.z)


def test_rail_60e1_contract():
    r = profiles.rail_60e1()
    assert r.kind == "rail"
    assert r.height(0.0) == 0.0
    assert r.height(0.03) < 0 and r.height(0.03) == pytest.approx(r.height(-0.03))
    # Crown radius 300 mm from the curvature (convex: negative).
    assert -1 / r.curvature(0.0) == pytest.approx(0.300, rel=1e-9)
    assert r.height(np.zeros((2, 3))).shape == (2, 3)


def test_read_prw_equals_analytic(refdir):
    p = profiles.read(refdir / "MBench_S1002_v3.prw")
    assert p.kind == "wheel" and not p.is_analytic and p.name == "MBench_S1002_v3.prw"
    y = np.linspace(-0.06, 0.055, 500)
    # The file samples S1002 (8 digits); the C2 spline stays within 1 µm of it.
    assert np.max(np.abs(p.height(y) - profiles.s1002().height(y))) < 1e-6


def test_read_canted_rail(refdir):
    r = profiles.read(refdir / "MBench_UIC60_v3.prr", cant=math.atan(1 / 40))
    y = np.linspace(-0.01, 0.01, 101)
    # The crown is the 60E1 R300 to 0.1 µm (see the Rust test for the R80 difference).
    assert np.max(np.abs(r.height(y) - profiles.rail_60e1().height(y))) < 1e-7


def test_profile_from_arrays_and_errors(tmp_path):
    y = np.linspace(-0.02, 0.02, 41)
    p = profiles.Profile(y, 0.5 * y**2, "rail")
    assert p.kind == "rail" and np.allclose(p.y, y)
    assert p.height(0.01) == pytest.approx(0.5e-4, rel=1e-3)
    assert p.slope(0.01) == pytest.approx(0.01, rel=1e-2)
    with pytest.raises(squeal.InputError, match="kind"):
        profiles.Profile(y, y, "tram")
    with pytest.raises(squeal.InputError, match="y"):
        profiles.Profile([0, 1, 2], [0, 1, 2], "wheel")
    with pytest.raises(squeal.InputError, match="monotonic"):
        profiles.Profile([0, 1, 0.5, 2], [0, 1, 2, 3], "wheel")
    with pytest.raises(squeal.InputError, match="finite"):
        profiles.Profile([0, 1, 2, np.nan], [0, 1, 2, 3], "wheel")
    bad = tmp_path / "bad.csv"
    bad.write_text("y,z\n0,0\n0.001,0\n0.002,abc\n0.003,0\n")
    with pytest.raises(squeal.InputError, match=r"bad\.csv, line 4"):
        profiles.read(bad, "wheel")
    assert issubclass(squeal.InputError, ValueError)
    empty = tmp_path / "empty.prr"
    empty.write_text("")
    with pytest.raises(squeal.InputError, match="empty"):
        profiles.read(empty)
    dup = tmp_path / "dup.csv"
    dup.write_text("0,0\n0.001,0\n0.001,0\n0.003,0\n0.004,0\n")
    with pytest.raises(squeal.InputError, match="line 3.*duplicated"):
        profiles.read(dup, "rail")
    with pytest.raises(squeal.InputError, match="kind"):
        profiles.read(dup)
    with pytest.raises(squeal.InputError):
        profiles.read(tmp_path / "missing.prw")


@settings(max_examples=60, deadline=None)
@given(st.binary(max_size=300), st.sampled_from(["prw", "prr", "whe", "ban", "csv"]))
def test_no_bytes_crash_the_readers(tmp_path_factory, data, ext):
    f = tmp_path_factory.mktemp("fuzz") / f"x.{ext}"
    f.write_bytes(data)
    try:
        profiles.read(f, "rail" if ext == "csv" else None)
    except squeal.InputError:
        pass
