"""The README's "How sure is a count?" tables, Case 1 of the paper model (``case.paper_model``)
on the paper's inputs, seed 0: the squealing runs among the first 50 … 1000 runs, and of 60 runs
at each of 7 nominal η/ξ (η scaled, ξ fixed) and κ around the nominal — regression pins of our
own counts (tests/pins.py), the same computation as ``tools/convergence.py --paper-model``.
1840 runs of the paper model, ≈ 20 s on 2 threads with a release build."""

import dataclasses

import numpy as np
import polars as pl
import pytest
from pins import PINS, check

from squeal import case, study


@pytest.fixture(scope="module")
def case1(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setenv("SQUEAL_CACHE", str(tmp_path_factory.mktemp("cache")))
    s = case.paper_model(case.paper_study())
    op = s.cases[0]
    table = study.modal_table(s)
    base = study.with_kappa(s, op, study.steady_state(s, op, paper_inputs=True))
    yield s, op, table, base
    mp.undo()


def _squealing(case1, state, runs):
    s, op, table, _ = case1
    r, _ = study.squeal_case(s, op, state, table, runs=runs, threads=2, progress=False)
    assert r.height == runs and (r["n_unstable"] >= 0).all()
    return (r.sort("run")["n_unstable"] > 0).to_numpy()


def test_convergence_table_regression_pin(case1):
    k = np.cumsum(_squealing(case1, case1[3], 1000))
    for n in (50, 100, 200, 500, 1000):
        check(f"convergence.{n}", int(k[n - 1]))


@pytest.mark.parametrize("name", ["eta_xi", "kappa"])
def test_threshold_table_regression_pin(case1, name):
    base = case1[3]
    if name == "eta_xi":
        points = [dataclasses.replace(base, eta=v * base.xi) for v in base.eta / base.xi * np.linspace(0.85, 1.15, 13)[::2]]
    else:
        points = [dataclasses.replace(base, kappa=v) for v in base.kappa * np.linspace(0.8, 1.2, 13)[::2]]
    assert len(points) == 7
    for i, p in enumerate(points):
        check(f"threshold.{name}.{i}", int(_squealing(case1, p, 60).sum()))
    # the README prints them as probabilities of 60 runs to 2 digits
    printed = {"eta_xi": [0.10, 0.27, 0.52, 0.75, 0.87, 0.92, 1.00],
               "kappa": [0.73, 0.75, 0.75, 0.75, 0.73, 0.72, 0.70]}[name]
    assert [round(PINS[f"threshold.{name}.{i}"].value / 60, 2) for i in range(7)] == printed
