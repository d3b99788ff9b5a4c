"""The fast non-steady model's response along the creep direction against the friction memory
length d_c, on the paper-input patches of the three cases (docs/results.md, "Sensitivity to the
friction memory").

    PYTHONPATH=python python3 tools/memory_sensitivity.py

For each case and d_c: g(f) = γ̂ᵀ Re H(f) γ̂ (γ̂ the direction of the steady [ξ, η]; H of F/(μ0 N),
forces on the wheel, so g > 0 is a falling creep curve) at 0 Hz, and its ratio to g(0) at 1, 5
and 8.3 kHz; eq. (1) with the case's nominal κ as the local law, as `creep_transfer("fastsim")`.
"""

from __future__ import annotations

import math

import polars as pl

from squeal import case, contact
from squeal import study as st


def main() -> None:
    base = case.paper_study()
    print("| case | d_c | γ̂ᵀH(0)γ̂ | Re ratio 1 kHz | 5 kHz | 8.3 kHz |")
    print("|---|---|---|---|---|---|")
    for op in base.cases:
        s = st.with_kappa(base, op, st.steady_state(base, op, paper_inputs=True))
        g = math.hypot(s.xi, s.eta)
        u = {"xi": s.xi / g, "eta": s.eta / g}
        out = {"xi": "fx", "eta": "fy"}
        for dc in (3e-6, 10e-6, 30e-6, 100e-6):
            t = contact.creep_transfer("fastsim", normal_force=s.normal_force, a=s.a, b=s.b, xi=s.xi, eta=s.eta,
                                       phi=s.phi, speed=op.speed, frequencies=[0.0, 1000.0, 5000.0, 8300.0],
                                       friction=contact.FallingFriction(mu0=s.friction, kappa=s.kappa,
                                                                        lambda_=base.lambda_),
                                       memory_distance=dc)
            vals = []
            for f in (0.0, 1000.0, 5000.0, 8300.0):
                r = t.filter(pl.col("frequency") == f)
                v = 0.0
                for i in ("xi", "eta"):
                    for j in ("xi", "eta"):
                        row = r.filter((pl.col("input") == j) & (pl.col("output") == out[i]))
                        v += u[i] * row["re"][0] * u[j]
                vals.append(v)
            print(f"| {op.name} | {dc * 1e6:g} µm | {vals[0]:.2f} | " +
                  " | ".join(f"{v / vals[0]:.2f}" for v in vals[1:]) + " |")


if __name__ == "__main__":
    main()
