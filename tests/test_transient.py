"""squeal.transient: the time-domain model through the Python API.

Physics is checked against the exact closed-loop poles of the frequency-domain model (the
same state linearised by ``squeal.contact.linearise``, eigenvalues by ``stability.analyse(...,
method="poles")``); the Rust tests (crates/transient/tests) hold the full acceptance set.
"""

import numpy as np
import polars as pl
import pytest
from pins import within

from squeal import contact, stability, transient
from squeal.errors import ConvergenceError, InputError

N0, V, A, B = 60e3, 20.0, 6e-3, 4e-3
FRICTION = contact.FallingFriction(mu0=0.3, kappa=3e-3)
S = 1.0 / np.sqrt(60.0)


def _rail():
    # three rail-head modes (track frame), 60 kg modal masses, 5 % damping
    shapes = [[0, S, 0.1 * S, 0], [0, 0.1 * S, S, 0], [0, S, -0.2 * S, 0]]
    return stability.ModalRail([450.0, 700.0, 1300.0], [0.05] * 3, shapes)


def _wheel():
    return stability.WheelModes([1500.0], [1e-3], [[0.0, 0.08, 0.03, 0.0]])


def _state(**kw):
    d = dict(normal_force=N0, speed=V, a=A, b=B, xi=0.0, eta=0.01, phi=0.0)
    d.update(kw)
    return transient.ContactState(**d)


def _pole(model, **opts):
    lin = contact.linearise(model, normal_force=N0, speed=V, a=A, b=B, xi=0.0, eta=0.01, phi=0.0,
                            friction=FRICTION, **opts)
    p = stability.analyse(_wheel(), lin, rail=_rail(), method="poles")
    return p.sort("growth_rate", descending=True).row(0, named=True)


@pytest.mark.parametrize("model", ["fastsim", "she", "polach"])
def test_small_amplitude_growth_is_the_exact_pole(model):
    opts = {"nx": 20, "ny": 20} if model == "fastsim" else {}
    pole = _pole(model, **opts)
    r = transient.simulate(_wheel(), _state(), friction=FRICTION, model=model, rail=_rail(), duration=0.3,
                           initial_velocity=1e-9, output_rate=40e3, **opts)
    s = r.summary
    # measured here 4.9e-4 / 1.35e-6 for every model (fastsim 20x20, she, polach); tolerances
    # 1.4e-3 / 3.8e-6, 2.8x (the acceptance was 2 % / 0.5 %)
    within("transient.growth", s.growth_rate, pole["growth_rate"], rel=1.4e-3)
    within("transient.frequency", s.onset_frequency, pole["frequency"], rel=3.8e-6)
    assert not s.limit_cycle_reached


def test_tables_and_determinism():
    kw = dict(friction=FRICTION, model="she", rail=_rail(), duration=0.02, output_rate=20e3, seed=3)
    r = transient.simulate(_wheel(), _state(), **kw)
    assert r.history.columns == ["time", "vx", "vy", "vz", "fx", "fy", "fz", "mz"]
    assert r.history.height == 401 and r.history["time"][-1] == pytest.approx(0.02)
    # steady forces at t = 0 up to the initial perturbation: N0 and the saturated lateral force
    assert r.history["fz"][0] == pytest.approx(N0, rel=1e-6)
    assert set(r.modes["structure"]) == {"wheel", "rail"} and r.modes.height == 4
    assert r.amplitude.shape == (len(r.envelope_time), 4)
    again = transient.simulate(_wheel(), _state(), **kw)
    assert again.history.equals(r.history)
    other = transient.simulate(_wheel(), _state(), **{**kw, "seed": 4})
    assert not other.history.equals(r.history)


def test_two_contacts_give_suffixed_columns():
    w = stability.WheelModes([1500.0], [1e-3], [[[0.0, 0.08, 0.03, 0.0], [0.0, 0.02, 0.05, 0.0]]])
    states = [_state(), _state(normal_force=10e3, contact_angle=-1.0)]
    r = transient.simulate(w, states, friction=FRICTION, model="she", duration=0.01, output_rate=20e3)
    assert {"vx_1", "fz_1", "mz_1"} <= set(r.history.columns)
    assert r.history["fz_1"][0] == pytest.approx(10e3, rel=1e-6)


@pytest.mark.parametrize("field, kw", [
    ("normal_force", {"normal_force": -1.0}),
    ("eta", {"eta": float("nan")}),
    ("speed", {"speed": 0.0}),
])
def test_non_physical_state_is_an_input_error(field, kw):
    with pytest.raises(InputError, match=field):
        _state(**kw)


@pytest.mark.parametrize("field, kw", [
    ("duration", {"duration": 0.0}),
    ("duration", {"duration": float("nan")}),
    ("tolerance", {"tolerance": 0.5}),
    ("max_step", {"max_step": -1e-5}),
    ("model", {"model": "nope"}),
    ("rotation", {"rotation": True}),
    ("state", {"state": [_state(), _state()]}),
])
def test_bad_arguments_are_input_errors(field, kw):
    args = dict(friction=FRICTION, model="she", duration=0.01)
    state = kw.pop("state", _state())
    args.update(kw)
    with pytest.raises(InputError, match=field):
        transient.simulate(_wheel(), state, **args)


def test_blow_up_stops_with_a_clear_message():
    # lateral-only falling friction; its limit cycle (~0.19 m/s) is above the lowered bound
    w = stability.WheelModes([1500.0], [1e-3], [[0.0, 0.08, 0.0, 0.0]])
    with pytest.raises(ConvergenceError, match="blow-up"):
        transient.simulate(w, _state(), friction=FRICTION, model="she", directions=["lateral"], duration=1.0,
                           initial_velocity=1e-4, output_rate=20e3, max_velocity_ratio=1e-3)


def test_beam_rail_runs_on_its_modal_fit():
    r = transient.simulate(_wheel(), _state(), friction=FRICTION, model="she", rail=stability.TimoshenkoRail(),
                           duration=0.005, output_rate=20e3)
    ey, ez = r.stats["rail_fit_error"]
    assert ey < 0.045 and ez < 0.115  # measured 3.8 % / 9.1 % (crates/transient/tests/rail_fit.rs)
    assert (r.modes["structure"] == "rail").sum() > 100


def test_figures_and_parquet(tmp_path):
    r = transient.simulate(_wheel(), _state(), friction=FRICTION, model="she", rail=_rail(), duration=0.02,
                           output_rate=20e3)
    written = transient.write(r, tmp_path) + transient.figures(r, tmp_path)
    assert all(p.is_file() and p.stat().st_size > 0 for p in written)
    assert pl.read_parquet(tmp_path / "transient_history.parquet").equals(r.history)


def test_cli_simulate(tmp_path):
    from click.testing import CliRunner

    from squeal import case
    from squeal.cli import cli

    path = tmp_path / "case.toml"
    path.write_text(case.example_text())
    res = CliRunner().invoke(cli, ["simulate", str(path), "--out", str(tmp_path / "out"), "--duration", "0.004",
                                   "--no-figures"])  # 0.004 s: the shortest run with a summary
    assert res.exit_code == 0, res.output
    assert "winner" in res.output and "modal fit" in res.output
    h = pl.read_parquet(tmp_path / "out" / "transient_history.parquet")
    assert h.columns[:4] == ["time", "vx", "vy", "vz"]


def test_nonsteady_contact_in_time():
    """The squeal model's non-steady contact marched in time (the Rust tests check it against
    H(iω) and the closed-loop pole): it runs on fixed steps of one cell, and refuses what it
    cannot march, naming the argument."""
    st = _state(speed=2.0)
    kw = dict(friction=FRICTION, model="fastsim", rail=_rail(), duration=0.002, envelope_interval=1e-4,
              output_rate=40e3, nx=20, ny=20)
    r = transient.simulate(_wheel(), st, contact_dynamics="nonsteady", **kw)
    assert r.stats["rejected"] == 0 and r.stats["max_step"] == r.stats["min_step"]
    # one cell per step: 2a/(V h) cells along the patch, at least the 6 per wavelength at 12 kHz
    assert 2 * A / (2.0 * r.stats["max_step"]) >= 6 * 12e3 * 2 * A / 2.0
    for bad, name in ((dict(contact_dynamics="quasi"), "contact_dynamics"),
                      (dict(contact_dynamics="nonsteady", model="she"), "contact_dynamics"),
                      (dict(contact_dynamics="nonsteady", memory_distance=-1.0), "memory_distance")):
        with pytest.raises(InputError, match=f"`{name}`"):
            transient.simulate(_wheel(), st, **{**kw, **bad})
