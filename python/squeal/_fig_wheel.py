"""Figure 2: the wheel's axial and radial point receptance (the paper's) or mobility at the
nominal contact point, every visibly driven mode labelled once, n = 0 and 1 included."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from squeal import _style

KINDS = ("receptance", "mobility")
_UNIT = {"receptance": "m/N", "mobility": "m/(s·N)"}


def damping_text(table) -> str:
    """The modal damping of a table in words, e.g. 'ζ = 1e-3 (n = 0, 1), 1e-4 (n ≥ 2)'."""
    f = table.frequencies
    lo = sorted(set(f.filter(f["n"] < 2)["damping"].to_list()))
    hi = sorted(set(f.filter(f["n"] >= 2)["damping"].to_list()))
    if len(lo) == 1 and len(hi) == 1:
        return f"ζ = {lo[0]:g} (n = 0, 1), {hi[0]:g} (n ≥ 2)" if lo != hi else f"ζ = {lo[0]:g}"
    d = f["damping"]
    return f"ζ = {d.min():g} … {d.max():g}"


def mode_peaks(table, f: np.ndarray, curves: dict[str, np.ndarray], f_min: float, f_max: float,
               threshold: float = 0.02) -> list[tuple[float, float, str]]:
    """(frequency, curve value, label) of the modes to label: one per label (the member most
    driven at the contact point when FE modes share a name), only if the mode moves the
    contact point by ≥ ``threshold`` of the largest shape value in its curve's direction
    (otherwise its peak is invisible); the cos member stands for its degenerate pair."""
    j = table.nearest_point(0.0)
    fr = table.frequencies
    best: dict[str, tuple[float, int, int]] = {}
    ref = {1: np.abs(table.shapes[:, j, 1]).max(), 2: np.abs(table.shapes[:, j, 2]).max()}
    for i, row in enumerate(fr.iter_rows(named=True)):
        if row["family"] == "sin" or not f_min < row["frequency"] < f_max:
            continue
        # the direction the mode moves the contact point most: its peak is in that curve
        c = 1 if abs(table.shapes[i, j, 1]) >= abs(table.shapes[i, j, 2]) else 2
        amp = abs(table.shapes[i, j, c])
        if amp < threshold * ref[c]:
            continue
        lab = table.label(i)
        if lab not in best or amp > best[lab][0]:
            best[lab] = (amp, i, c)
    out = []
    for lab, (_, i, c) in best.items():
        k = int(np.argmin(np.abs(f - fr["frequency"][i])))
        out.append((float(f[k]), float(curves["axial" if c == 1 else "radial"][k]), lab))
    return sorted(out)


def boundary_text(table) -> str:
    """How the table's wheel is held, for titles: a wheelset's table records the other wheel."""
    return "on its wheelset (n = 0, 1)" if table.other_wheel is not None else "hub bore fixed (axle fit)"


@_style.styled
def figure2(table, path: str | Path | None = None, *, kind: str = "receptance", log_frequency: bool = False,
            f_min: float = 10.0, f_max: float | None = None, points: int = 3000, wheel: str = "x60",
            boundary: str | None = None, title: str | None = None, dpi: int | None = None):
    """Axial and radial point receptance (``kind="receptance"``, m/N, as the paper's Fig. 2)
    or mobility (``"mobility"``, m/(s·N)) of the wheel at the nominal contact point y = 0,
    frequencies in Hz (log axis with ``log_frequency``). ``boundary``: the title's words for
    how the wheel is held (default: from the table, a wheelset's or a clamped bore's).
    Returns the Figure (written to ``path`` and closed if given)."""
    from squeal.wheel import point_mobility

    if boundary is None:
        boundary = boundary_text(table)

    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    top = float(table.frequencies["frequency"].max()) if f_max is None else float(f_max)
    # the peaks are resolved by adding every mode frequency to the grid, so a modest uniform
    # (or log) grid draws them at their true height
    f = np.geomspace(f_min, top, points) if log_frequency else np.linspace(f_min, top, points)
    modes_f = table.frequencies["frequency"].to_numpy()
    f = np.union1d(f, modes_f[(modes_f > f_min) & (modes_f < top)])
    mob = point_mobility(table, f)
    scale = 1.0 / (2 * np.pi * f) if kind == "receptance" else np.ones_like(f)
    curves = {d: mob[f"{d}_magnitude"].to_numpy() * scale for d in ("axial", "radial")}
    fig, _ = _style.new_figure(5.4)
    ax = fig.add_subplot(1, 1, 1)
    for d, st in _style.DIRECTION.items():
        ax.plot(f, curves[d], lw=0.8, label=f"{d} (u_y)" if d == "axial" else f"{d} (u_z)", **st)
    ax.set_yscale("log")
    _style.log_ticks(ax.yaxis)
    if log_frequency:
        ax.set_xscale("log")
        _style.log_ticks(ax.xaxis)
    ax.set_xlim(f_min if log_frequency else 0.0, top)
    lo = min(c[c > 0].min() for c in curves.values())
    hi = max(c.max() for c in curves.values())
    ax.set_ylim(lo * 0.5, hi * 30)  # head room for the stacked labels
    y0 = table.points["y"][table.nearest_point(0.0)]
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel(f"point {kind} |{'H' if kind == 'receptance' else 'Y'}| ({_UNIT[kind]})")
    ax.legend(loc="lower right")
    ax.set_title(title or f"{wheel} wheel, {boundary}, {damping_text(table)}: "
                 f"point {kind} at the nominal contact point (y = {y0 * 1e3:.0f} mm)")
    bottom = _style.caption(fig, "Mode labels (n,m): n nodal diameters, m nodal circles of an axial mode; (n,R) radial, "
                   "(n,C) circumferential. Each degenerate cos/sin pair is one peak. Modes that barely move the "
                   "contact point (< 2 % of the largest shape value) are not labelled.")
    _style.layout(fig, (0, bottom, 1, 1))
    peaks = mode_peaks(table, f, curves, f_min, top)
    if peaks:
        _style.place_labels(ax, [p[0] for p in peaks], [p[1] for p in peaks], [p[2] for p in peaks])
    if path is not None:
        _style.save(fig, path, dpi=dpi)
    return fig
