"""One look for every figure of squeal: sizes, fonts, colours per mechanism and case, a
caption under the axes, and mode labels placed so that they do not overlap.

Every figure module draws through :func:`new_figure` and :func:`save`, so a change here
changes all of them.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

DPI = 150
WIDTH = 10.0  # in: a full page width at readable font sizes
FONT = 8.5
RC = {
    "font.size": FONT,
    "axes.titlesize": FONT + 0.5,
    "axes.labelsize": FONT,
    "legend.fontsize": FONT - 1,
    "legend.framealpha": 0.95,
    "xtick.labelsize": FONT - 0.5,
    "ytick.labelsize": FONT - 0.5,
    "axes.grid": True,
    "grid.linewidth": 0.3,
    "grid.color": "0.85",
    "axes.spines.top": False,
    "axes.spines.right": False,
    "lines.linewidth": 0.9,
    "savefig.dpi": DPI,
}

# Colour-blind safe (Okabe-Ito); marker as a second cue for grey-scale prints.
MECHANISM = {
    "falling_friction": {"color": "#D55E00", "marker": "o", "label": "falling friction, one mode"},
    "falling_friction_shared": {"color": "#E69F00", "marker": "^",
                                "label": "falling friction shared by modes"},
    "mode_coupling": {"color": "#0072B2", "marker": "s", "label": "mode coupling (survives constant friction)"},
}
CASE_COLOURS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9")
DIRECTION = {"axial": {"color": "#0072B2", "ls": "-"}, "radial": {"color": "#009E73", "ls": "--"}}
BACKGROUND = "0.6"


def plt():
    """pyplot on the non-interactive Agg backend (figures are written, never shown)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot

    return pyplot


def new_figure(height: float, width: float = WIDTH, **gridspec):
    """A figure with the house style; ``gridspec`` goes to ``add_gridspec``."""
    p = plt()
    with p.rc_context(RC):
        fig = p.figure(figsize=(width, height))
        gs = fig.add_gridspec(**gridspec) if gridspec else None
    return fig, gs


def styled(fn):
    """Run a drawing function inside the house rc settings (fonts of text created later)."""
    import functools

    @functools.wraps(fn)
    def wrap(*a, **k):
        with plt().rc_context(RC):
            return fn(*a, **k)

    return wrap


def caption(fig, text: str) -> float:
    """Caption text under the axes (left aligned, wrapped to the figure width). Returns the
    fraction of the figure height it takes: the bottom of the ``rect`` for the layout."""
    import textwrap

    chars = int(fig.get_figwidth() * 72 / ((FONT - 0.5) * 0.55))
    wrapped = textwrap.fill(text, chars)
    fig.text(0.01, 0.008, wrapped, ha="left", va="bottom", fontsize=FONT - 0.5, color="0.2", gid="caption")
    lines = wrapped.count("\n") + 1
    return (lines * (FONT - 0.5) * 1.3 / 72 + 0.12) / fig.get_figheight()


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def log_ticks(axis) -> None:
    """Decade tick labels as plain text "10⁻⁴" (unicode superscripts): the default log
    formatter renders each label with mathtext, whose parser is a large part of the
    drawing time of a log axis."""
    import math

    from matplotlib.ticker import FuncFormatter, NullLocator

    def fmt(v, _pos):
        e = math.log10(v) if v > 0 else float("nan")
        return f"10{str(round(e)).translate(_SUPERSCRIPT)}" if abs(e - round(e)) < 1e-9 else ""

    axis.set_major_formatter(FuncFormatter(fmt))
    axis.set_minor_locator(NullLocator())  # ~80 minor ticks per axis are half its drawing time


def layout(fig, rect: Sequence[float] = (0, 0, 1, 1), *, left: float = 0.8, right: float = 0.25,
           bottom: float = 0.5, top: float = 0.35, wspace: float = 0.3, hspace: float = 0.45) -> None:
    """Fix the axes positions with margins in inches inside ``rect`` (figure fractions; its
    bottom leaves room for a caption). Fixed margins instead of ``tight_layout``: that costs a
    full text-measuring pass of the figure, as much as drawing it. Labels placed afterwards by
    :func:`place_labels` see the final transforms. ``wspace``/``hspace``: fractions of the
    mean axes width/height, as in matplotlib."""
    w, h = fig.get_size_inches()
    fig.subplots_adjust(left=rect[0] + left / w, right=rect[2] - right / w, bottom=rect[1] + bottom / h,
                        top=rect[3] - top / h, wspace=wspace, hspace=hspace)


def save(fig, path: str | Path, *, dpi: int | None = None) -> Path:
    """Write the PNG (laid out by :func:`layout`) and close the figure (it stays inspectable)."""
    p = Path(path)
    with plt().rc_context(RC):
        fig.savefig(p, dpi=int(dpi or DPI))
    plt().close(fig)
    return p


def place_labels(ax, x: Sequence[float], y: Sequence[float], labels: Sequence[str], *, fontsize: float = FONT - 2,
                 pad_points: float = 3.0, color: str = "0.15"):
    """Label points ``(x, y)`` (data coordinates) without overlaps: greedily, left to right,
    each label goes to the lowest row above its point where it clears every label already
    placed; a thin leader joins a raised label to its point. Returns the Text artists."""
    import numpy as np

    fig = ax.figure  # call after the layout (see `layout`): the transforms must be final
    px = ax.transData.transform(np.column_stack([x, y]))
    scale = fig.dpi / 72.0
    h = (1.25 * fontsize + 1.0) * scale  # a text line's height with a little air
    placed: list[tuple[float, float, float, float]] = []  # x0, x1, y0, y1 in pixels
    texts = []
    for k in np.argsort(px[:, 0], kind="stable"):
        w = (0.58 * fontsize * len(labels[k]) + 2) * scale
        x0, x1 = px[k, 0] - w / 2, px[k, 0] + w / 2
        lift = pad_points * scale
        while any(x0 < b1 and b0 < x1 and px[k, 1] + lift < c1 and c0 < px[k, 1] + lift + h
                  for b0, b1, c0, c1 in placed):
            lift += h
        placed.append((x0, x1, px[k, 1] + lift, px[k, 1] + lift + h))
        raised = lift > pad_points * scale * 1.5
        t = ax.annotate(labels[k], (x[k], y[k]), xytext=(0, lift / scale), textcoords="offset points",
                        ha="center", va="bottom", fontsize=fontsize, color=color, annotation_clip=True,
                        arrowprops=dict(arrowstyle="-", lw=0.3, color="0.6", shrinkA=0, shrinkB=1)
                        if raised else None)
        texts.append(t)
    return texts

