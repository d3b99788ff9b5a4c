"""The plain-NumPy baseline of benches/ finds the same instabilities as the Rust Monte Carlo.

An independent implementation (uniform grid, nearest-neighbour branch matching, the rail
rotated into the contact frame by NumPy) checks the Rust sweep on the paper's real system,
Case 1 with the paper's inputs, restricted to 200–1200 Hz so that it runs in seconds.
"""

import dataclasses
import importlib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_numpy_sweep_finds_the_rust_monte_carlo_instabilities(tmp_path, monkeypatch):
    """Four Monte Carlo runs (their own sampled contact angle, position and linearisation): the
    NumPy baseline's uncancelled downward crossings equal the Rust instabilities one to one,
    each within one NumPy grid step df (both bracket the same root of Im λ; df is a quarter of
    the sharpest half-bandwidth, 0.011 Hz), and the NumPy rail mobility rotated by the
    contact angle equals the Rust one to round-off (1e-12 relative)."""
    monkeypatch.setenv("SQUEAL_CACHE", str(tmp_path / "cache"))
    from squeal import study

    monkeypatch.syspath_prepend(str(ROOT / "benches"))
    mb = importlib.import_module("montecarlo_baseline")
    sd, op, s, table = mb.setup("Case 1", paper_inputs=True)
    sd = dataclasses.replace(sd, f_min=200.0, f_max=1200.0)  # (1,0), (2,0) and (3,0) axial modes
    runs, inst = study.squeal_case(sd, op, s, table, runs=4, threads=1, progress=False)
    found = 0
    for row in runs.iter_rows(named=True):
        assert mb.check_rail(sd, row["contact_angle"]) < 1e-12
        r = mb.compare_run(sd, op, s, table, row, inst)
        assert r.agree, (row["run"], r.numpy_only, r.rust_only)
        assert r.n_paired == r.n_rust == r.n_numpy
        assert r.max_df < r.df
        found += r.n_rust
    # Stable runs agree too (both find nothing); the band must hold instabilities for the
    # comparison to mean something.
    assert found >= 4, found
