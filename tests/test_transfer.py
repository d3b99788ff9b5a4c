"""squeal.contact.creep_transfer: the contact's frequency response in non-steady rolling."""

import csv

import numpy as np
import polars as pl
import pytest

import squeal
import squeal.contact as sc

# The Case 1 patch of ../shared/reference/contact-transient (CONTACT's Hertz semi-axes).
CASE1 = dict(normal_force=69_700.0, a=6.196e-3, b=4.875e-3, shear_modulus=81e9, poisson=0.28)
STATE = dict(xi=0.0045, eta=0.0087, phi=-0.0355)
MU, SPEED = 0.35, 16.667


def test_table_shape_and_columns():
    t = sc.creep_transfer("exact", **CASE1, **STATE, friction=MU, speed=SPEED, frequencies=[0.0, 8300.0])
    assert isinstance(t, pl.DataFrame)
    assert t.columns == ["frequency", "input", "output", "re", "im"]
    assert t.height == 18
    assert t["frequency"].to_list() == [0.0] * 9 + [8300.0] * 9
    pairs = set(zip(t["input"].to_list()[:9], t["output"].to_list()[:9]))
    assert pairs == {(i, o) for i in ("xi", "eta", "phi") for o in ("fx", "fy", "mz")}
    zero = t.filter(pl.col("frequency") == 0.0)
    assert np.all(np.abs(zero["im"].to_numpy()) < 1e-12)  # the steady slope is real


def test_matches_contact_transient_reference(refdir):
    # one entry end to end against CONTACT (the Rust tests check every entry): ξ → Fx at
    # 8.3 kHz; measured 8.6e-5 of |H(0)| (the reference fit's noise), so 3e-4.
    path = refdir.parent / "contact-transient" / "transient_c1.csv"
    rows = list(csv.DictReader(path.open()))
    pick = {(r["frequency_hz"], r["dq_mm"]): r for r in rows
            if r["law"] == "coulomb" and r["input"] == "xi" and r["output"] == "fx"}
    h0 = float(pick[("0", "0.197148")]["re_h"])
    ref = pick[("8300", "0.197148")]
    t = sc.creep_transfer("exact", **CASE1, **STATE, friction=MU, speed=SPEED, frequencies=[8300.0])
    row = t.filter((pl.col("input") == "xi") & (pl.col("output") == "fx"))
    err = abs(complex(row["re"][0], row["im"][0]) - complex(float(ref["re_h"]), float(ref["im_h"]))) / abs(h0)
    assert err < 3e-4, err


def test_zero_frequency_equals_creep_force_slope():
    # H(0) against central differences of creep_force("exact") on the same grid (every input
    # and output; Mz/(μN) is in m). Measured 4.4e-7 (δ = 1e-6: O(δ²) and the steady
    # solver's tolerance), so 1.3e-6; the issue asks 1e-3.
    t = sc.creep_transfer("exact", **CASE1, **STATE, friction=MU, speed=SPEED, frequencies=[0.0])
    h = {(r["input"], r["output"]): r["re"] for r in t.iter_rows(named=True)}
    scale = MU * CASE1["normal_force"]
    worst = 0.0
    for name, d in (("xi", 1e-6), ("eta", 1e-6), ("phi", 1e-3)):
        plus, minus = dict(STATE), dict(STATE)
        plus[name] += d
        minus[name] -= d
        fp = sc.creep_force("exact", **CASE1, **plus, friction=MU)
        fm = sc.creep_force("exact", **CASE1, **minus, friction=MU)
        for k, out in enumerate(("fx", "fy", "mz")):
            fd = (fp[k] - fm[k]) / (2 * d) / scale
            # put Mz (m) and the spin (1/m) on the forces' footing with a
            s = (1 / CASE1["a"] if out == "mz" else 1.0) * (CASE1["a"] if name == "phi" else 1.0)
            worst = max(worst, abs(h[(name, out)] - fd) * s)
    assert worst < 1.3e-6, worst


def test_memory_option_changes_the_falling_law():
    # CONTACT's falling law (μ0 = 0.35, μ∞/μ0 = 0.35, half-value slip 116.67 mm/s) with and
    # without its friction memory (d_c = 10 µm): the steady η → Fy slope is 5.789 without and
    # 9.076 with memory (CONTACT's steady_c1_falling / _fallmem10). Measured 2.2e-4 and
    # 9.1e-3 (CONTACT's slip-velocity loop stops at 1e-3 relative), so 6.5e-4 and 0.027.
    law = sc.ExponentialFriction(mu0=0.35, a_ratio=0.35, b_decay=np.log(2) / 0.11667)
    kw = dict(**CASE1, **STATE, friction=law, speed=SPEED, frequencies=[0.0])
    h = sc.creep_transfer("exact", **kw).filter((pl.col("input") == "eta") & (pl.col("output") == "fy"))
    hm = sc.creep_transfer("exact", **kw, memory_distance=1e-5).filter(
        (pl.col("input") == "eta") & (pl.col("output") == "fy"))
    assert abs(h["re"][0] - 5.78869) < 6.5e-4
    assert abs(hm["re"][0] - 9.07625) < 0.027


@pytest.mark.parametrize("change, name", [
    (dict(model="fastsimx"), "model"),
    (dict(model=3), "model"),
    (dict(frequencies=[30_000.0]), "frequencies"),
    (dict(frequencies=[-1.0]), "frequencies"),
    (dict(frequencies=[[1.0, 2.0]]), "frequencies"),
    (dict(frequencies=[]), "frequencies"),
    (dict(frequencies="abc"), "frequencies"),
    (dict(speed=0.0), "speed"),
    (dict(nx=1000), "nx"),
    (dict(ny=2.5), "ny"),
    (dict(grid=3), "grid"),
    (dict(route="fast"), "route"),
    (dict(delta=0.5), "delta"),
    (dict(memory_velocity=1e-3), "memory_velocity"),
    (dict(memory_distance=-1.0), "memory_distance"),
    (dict(friction="high"), "friction"),
    (dict(xi="a"), "xi"),
    (dict(normal_force=-1.0), "normal_force"),
    (dict(dq=1.0), "dq"),
])
def test_bad_input_names_argument(change, name):
    kw = dict(model="exact", **CASE1, **STATE, friction=MU, speed=SPEED, frequencies=[1000.0], nx=16, ny=12)
    kw.update(change)
    model = kw.pop("model")
    with pytest.raises(squeal.InputError, match=f"`{name}`"):
        sc.creep_transfer(model, **kw)


def test_fastsim_model_against_contact_transient(refdir):
    """The fast per-run model (linearised non-steady FASTSIM) end to end, ξ → Fx at 1 and
    8.3 kHz against CONTACT's transient rolling (the Rust tests check every entry): measured
    7.6 % and 1.7 % of |H(0)| (FASTSIM's own approximation; 6.0 % at 1 kHz before the uniform
    shift term of session 7), so 8.5 % and 2.5 %; and the model name's errors."""
    path = refdir.parent / "contact-transient" / "transient_c1.csv"
    rows = list(csv.DictReader(path.open()))
    pick = {r["frequency_hz"]: r for r in rows if r["law"] == "coulomb" and r["input"] == "xi"
            and r["output"] == "fx" and r["dq_mm"] == "0.197148"}
    h0 = abs(float(pick["0"]["re_h"]))
    t = sc.creep_transfer("fastsim", **CASE1, **STATE, friction=MU, speed=SPEED, frequencies=[1000.0, 8300.0])
    assert t.columns == ["frequency", "input", "output", "re", "im"] and t.height == 18
    for f, tol in (("1000", 0.085), ("8300", 0.025)):
        row = t.filter((pl.col("input") == "xi") & (pl.col("output") == "fx") & (pl.col("frequency") == float(f)))
        err = abs(complex(row["re"][0], row["im"][0]) - complex(float(pick[f]["re_h"]), float(pick[f]["im_h"])))
        assert err / h0 <= tol, (f, err / h0)
    with pytest.raises(squeal.InputError, match="nx"):
        sc.creep_transfer("fastsim", **CASE1, **STATE, friction=MU, speed=SPEED, frequencies=[1.0], nx=4)
