"""How sure is the squeal probability: convergence with the number of runs, and where Case 1's
threshold lies in η/ξ and in κ.

    PYTHONPATH=python python3 tools/convergence.py [--runs 1000] [--sweep-runs 60] [--full-chain]
        [--paper-model] [--out docs/figures] [--threads 0]

Case 1 of the built-in study (``--paper-inputs`` unless ``--full-chain``), the case file's
model as it is (directions, rotation, rail, wheel uncertainty: nothing is changed but the one
input swept):

- ``convergence.png``: the share of squealing runs among the first n of ``--runs`` runs (seed
  0) with its 95 % Wilson interval (``squeal.outputs.wilson``, the code of summary.parquet).
- ``threshold.png``: the probability against the nominal η/ξ (η scaled, ξ fixed) and against the
  nominal κ, ``--sweep-runs`` runs per point with its Wilson interval; the Monte Carlo still
  samples every Table 4 input around each nominal point.

Prints the numbers as Markdown tables (the README text in notes). Nothing is tuned.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
from pathlib import Path

import numpy as np
import polars as pl

from squeal import _style, case, outputs, study


def wilson(k: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    df = pl.DataFrame({"k": k.astype(float), "n": n.astype(float)})
    lo, hi = outputs.wilson(pl.col("k"), pl.col("n"))
    r = df.select(lo.alias("lo"), hi.alias("hi"))
    return r["lo"].to_numpy(), r["hi"].to_numpy()


def squealing(s, op, steady, table, runs, threads) -> np.ndarray:
    r, _ = study.squeal_case(s, op, steady, table, runs=runs, threads=threads, progress=False)
    done = r.filter(pl.col("n_unstable") >= 0)
    return (done.sort("run")["n_unstable"] > 0).to_numpy()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--sweep-runs", type=int, default=60)
    ap.add_argument("--full-chain", action="store_true")
    ap.add_argument("--paper-model", action="store_true",
                    help="the paper model (case.paper_model), as the README's tables (tests/test_threshold.py)")
    ap.add_argument("--out", default="docs/figures")
    ap.add_argument("--threads", type=int, default=0)
    a = ap.parse_args()
    s = case.paper_study()
    if a.paper_model:
        s = case.paper_model(s)
    op = s.cases[0]
    table = study.modal_table(s)
    base = study.with_kappa(s, op, study.steady_state(s, op, paper_inputs=not a.full_chain))
    route = "full chain" if a.full_chain else "paper inputs"

    sq = squealing(s, op, base, table, a.runs, a.threads)
    n = np.arange(1, len(sq) + 1)
    k = np.cumsum(sq)
    lo, hi = wilson(k, n)
    print(f"## Convergence, Case 1 ({route}), seed 0\n\n| runs | squealing | p | 95 % Wilson |\n|---|---|---|---|")
    for m in [x for x in (20, 50, 100, 200, 500, 1000, 2000, 5000) if x <= len(sq)]:
        print(f"| {m} | {k[m - 1]} | {k[m - 1] / m:.3f} | [{lo[m - 1]:.3f}, {hi[m - 1]:.3f}] |")

    ratio0 = base.eta / base.xi
    ratios = ratio0 * np.linspace(0.85, 1.15, 13)
    kappas = base.kappa * np.linspace(0.8, 1.2, 13)
    sweeps = {}
    for name, values, make in (
        ("eta/xi", ratios, lambda v: dataclasses.replace(base, eta=v * base.xi)),
        ("kappa", kappas, lambda v: dataclasses.replace(base, kappa=v)),
    ):
        ks, ns = [], []
        for v in values:
            x = squealing(s, op, make(v), table, a.sweep_runs, a.threads)
            ks.append(int(x.sum()))
            ns.append(len(x))
        ks, ns = np.array(ks), np.array(ns)
        sweeps[name] = (values, ks, ns, *wilson(ks, ns))
        print(f"\n## Probability against nominal {name}, Case 1 ({route}), {a.sweep_runs} runs per point\n\n"
              f"| {name} | squealing | p | 95 % Wilson |\n|---|---|---|---|")
        for v, kk, nn, l_, h_ in zip(values, ks, ns, *sweeps[name][3:]):
            print(f"| {v:.4g} | {kk}/{nn} | {kk / nn:.2f} | [{l_:.2f}, {h_:.2f}] |")

    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    fig, _ = _style.new_figure(3.2)
    ax = fig.add_subplot(1, 1, 1)
    ax.fill_between(n, lo, hi, color="#0072B2", alpha=0.25, lw=0, label="95 % Wilson interval")
    ax.plot(n, k / n, color="#0072B2", lw=1.2, label="share of squealing runs")
    ax.set_xscale("log")
    ax.set_xlabel("number of Monte Carlo runs")
    ax.set_ylabel("squeal probability")
    ax.set_ylim(0, 1)
    ax.legend(loc="upper right")
    ax.set_title(f"Case 1 ({route}): convergence with the number of runs (seed 0)")
    _style.layout(fig, (0, _style.caption(fig, f"Final: {k[-1]}/{len(sq)} = {k[-1] / len(sq):.3f}, 95 % "
                                               f"[{lo[-1]:.3f}, {hi[-1]:.3f}]. Each run samples the "
                                               "Table 4 inputs (and the wheel, if the case file says so)."), 1, 1))
    _style.save(fig, out / "convergence.png")

    fig, _ = _style.new_figure(3.4)
    for j, (name, nominal, label) in enumerate((("eta/xi", ratio0, "nominal η/ξ"), ("kappa", base.kappa, "nominal κ"))):
        v, ks, ns, l_, h_ = sweeps[name]
        ax = fig.add_subplot(1, 2, j + 1)
        ax.errorbar(v, ks / ns, yerr=[ks / ns - l_, h_ - ks / ns], fmt="o-", color="#D55E00", ms=3, lw=1, capsize=2)
        ax.axvline(nominal, color="0.5", ls="--", lw=0.8)
        ax.set_xlabel(label)
        ax.set_ylabel("squeal probability")
        ax.set_ylim(-0.02, 1.02)
    fig.suptitle(f"Case 1 ({route}): where the threshold lies ({a.sweep_runs} runs per point, 95 % Wilson)")
    _style.layout(fig, (0, _style.caption(fig, "Dashed: the case's nominal value. η is scaled with ξ fixed; "
                                               "every other input as in the case, all Table 4 inputs sampled "
                                               "around each point."), 1, 1), wspace=0.25)
    _style.save(fig, out / "threshold.png")
    print(f"\nwrote {out / 'convergence.png'} and {out / 'threshold.png'}")
    assert math.isfinite(k[-1] / len(sq))


if __name__ == "__main__":
    main()
