"""The plain-NumPy baseline of benches/ finds the same instabilities as the Rust Monte Carlo.

An independent implementation (uniform grid, nearest-neighbour branch matching, the rail
rotated into the contact frame by NumPy) checks the Rust sweep on the paper's real system,
Case 1 with the paper's inputs, restricted to 200–1200 Hz so that it runs in seconds.
"""

import dataclasses
import importlib
from pathlib import Path

from pins import within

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
        # docs/stability.md: pairs within 7e-4 Hz measured (the grid step bounds it loosely,
        # 0.011 Hz here); 1e-3 Hz is that plus a 40 % margin
        assert r.max_df < 1e-3, (row["run"], r.max_df)
        print(f"run {row['run']}: {r.n_rust} instabilities, max |df| {r.max_df:.1e} Hz")
        found += r.n_rust
    # Stable runs agree too (both find nothing); the band must hold instabilities for the
    # comparison to mean something.
    assert found >= 4, found


def test_numpy_150_mode_sweep_finds_the_same_crossings(monkeypatch):
    """docs/stability.md: on the 150-mode bench system the NumPy baseline and the Rust sweep
    find the same crossings of the real axis beyond +1, frequencies within 0.001 Hz and real
    parts within 0.7 % (the uniform grid's linear interpolation). Here on 50-800 Hz of the
    rigid-rail system (15 crossings, 48 273 NumPy frequencies, ~3 s; measured 2.39e-4 Hz and
    7.1e-4 relative; tolerances 7e-4 Hz and 2e-3, 2.9x and 2.8x; on 50-1500 Hz 30 crossings,
    2.5e-4 Hz and 0.65 %)."""
    monkeypatch.syspath_prepend(str(ROOT / "benches"))
    nb = importlib.import_module("numpy_baseline")
    from squeal import stability as st

    lo, hi = 50.0, 800.0
    ours, _ = nb.sweep(nb.bench_system(None), lo, hi)
    wheel, contact = st.WheelModes(*nb.bench_modes()), st.LinearContact(*nb.BENCH_CONTACT)
    rust = st.crossings(wheel, contact, f_min=lo, f_max=hi).sort("frequency")
    assert len(ours) == rust.height >= 5, (len(ours), rust.height)
    for (f, re, sign, _), r in zip(sorted(ours), rust.iter_rows(named=True)):
        assert (sign > 0) == r["downward"], (f, r)
        within("numpy.frequency", f, r["frequency"], tol=7e-4)
        within("numpy.real", re, r["real"], rel=2e-3)
