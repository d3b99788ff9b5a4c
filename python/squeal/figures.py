"""Figures of the study, drawn like the paper's: Figure 2 (wheel mobility), Figure 4 (creep
curves with their range and the steady points) and Figure 5 (unstable frequencies per run)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import polars as pl

from squeal import contact, wheel


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def creep_band(op, s, study, runs: pl.DataFrame, eta: np.ndarray) -> dict[str, np.ndarray]:
    """−Fy/N over ``eta`` for the extreme sampled κ and ξ of the runs (the grey band), the
    nominal curve with and without falling friction, and each run's steady point."""
    grid = study.fastsim_grid
    curves = []
    k_lo, k_hi = runs["kappa"].min(), runs["kappa"].max()
    x_lo, x_hi = runs["xi"].min(), runs["xi"].max()
    for kappa in (k_lo, s.kappa, k_hi):
        for xi in (x_lo, s.xi, x_hi):
            c = contact.creep_curve("fastsim", eta=eta, normal_force=s.normal_force, a=s.a, b=s.b, xi=xi, phi=s.phi,
                                    friction=contact.FallingFriction(op.friction, kappa, study.lambda_),
                                    nx=grid, ny=grid)
            curves.append(-c["fy_over_n"].to_numpy())
    nominal = contact.creep_curve("fastsim", eta=eta, normal_force=s.normal_force, a=s.a, b=s.b, xi=s.xi, phi=s.phi,
                                  friction=contact.FallingFriction(op.friction, s.kappa, study.lambda_),
                                  nx=grid, ny=grid)
    pts = []
    for r in runs.iter_rows(named=True):
        k = (r["normal_load"] / s.normal_force) ** (1 / 3)
        fx, fy, mz = contact.creep_force("fastsim", normal_force=r["normal_load"], a=s.a * k, b=s.b * k, xi=r["xi"],
                                         eta=r["eta"], phi=r["phi"],
                                         friction=contact.FallingFriction(op.friction, r["kappa"], r["lambda"]),
                                         nx=grid, ny=grid)
        pts.append((r["eta"], -float(np.asarray(fy)) / r["normal_load"]))
    a = np.array(curves)
    return {"lo": a.min(axis=0), "hi": a.max(axis=0), "nominal": -nominal["fy_over_n"].to_numpy(),
            "constant": -nominal["fy_over_n_mu0"].to_numpy(), "points": np.array(pts)}


def figure4(study, steadies, runs: pl.DataFrame, path: Path) -> Path:
    plt = _plt()
    n = len(study.cases)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.8), squeeze=False)
    for ax, op in zip(axes[0], study.cases):
        s = steadies[op.name]
        eta = np.linspace(0.0, max(0.02, 2.2 * abs(s.eta)), 160) * (1 if s.eta >= 0 else -1)
        band = creep_band(op, s, study, runs.filter(pl.col("case") == op.name), eta)
        ax.fill_between(eta, band["lo"], band["hi"], color="0.8", label="range (κ, ξ of the runs)")
        ax.plot(eta, band["nominal"], "k-", lw=1, label="falling friction, nominal")
        ax.plot(eta, band["constant"], "k--", lw=0.8, label="constant μ0")
        ax.plot(band["points"][:, 0], band["points"][:, 1], "k.", ms=3, label="steady state of each run")
        ax.set_title(f"{op.name}: μ0 = {op.friction}, V = {op.speed * 3.6:.0f} km/h", fontsize=9)
        ax.set_xlabel("lateral creepage η (–)")
        ax.grid(True, lw=0.3)
    axes[0][0].set_ylabel("normalised lateral creep force −Fy/N (–)")
    axes[0][0].legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def figure5(study, tables: dict[str, pl.DataFrame], modal_table: Path, path: Path) -> Path:
    """Each black dot is an unstable frequency of one run (runs stacked vertically); the wheel
    axial mobility at the nominal contact point in the background."""
    plt = _plt()
    table = wheel.read_modal_table(modal_table)
    f = np.linspace(study.f_min, study.f_max, 6000)
    mob = wheel.point_mobility(table, f)
    n = len(study.cases)
    fig, axes = plt.subplots(n, 1, figsize=(10, 2.8 * n), squeeze=False, sharex=True)
    inst, runs = tables["instabilities"], tables["runs"]
    for ax, op in zip(axes[:, 0], study.cases):
        bg = ax.twinx()
        bg.semilogy(f, np.abs(mob["axial"].to_numpy()), color="0.75", lw=0.7)
        bg.set_ylabel("|Y| axial (m/(s·N))", color="0.5", fontsize=7)
        bg.tick_params(labelsize=6, colors="0.5")
        ax.set_zorder(bg.get_zorder() + 1)
        ax.patch.set_visible(False)
        i = inst.filter(pl.col("case") == op.name)
        nr = runs.filter(pl.col("case") == op.name).height
        squealing = i["run"].n_unique() if i.height else 0
        ax.plot(i["frequency"].to_numpy(), i["run"].to_numpy(), "k.", ms=4)
        ax.set_ylim(-1, nr)
        ax.set_ylabel("run")
        ax.set_title(f"{op.name}: μ0 = {op.friction}, V = {op.speed * 3.6:.0f} km/h — "
                     f"{squealing}/{nr} runs unstable", fontsize=9)
        ax.grid(True, lw=0.3)
    axes[-1, 0].set_xlabel("frequency (Hz)")
    axes[-1, 0].set_xlim(study.f_min, study.f_max)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def all_figures(study, steadies, tables, modal_table: Path, out: Path) -> list[Path]:
    t = wheel.read_modal_table(modal_table)
    return [
        wheel.plot_mobility(t, out / "fig2_wheel_mobility.png", f_max=study.f_max),
        figure4(study, steadies, tables["runs"], out / "fig4_creep_curves.png"),
        figure5(study, tables, modal_table, out / "fig5_instabilities.png"),
    ]
