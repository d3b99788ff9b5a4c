"""Time-domain squeal: which mode wins and how large the vibration grows.

The wheel as its modes (a rotating wheel's cos/sin pairs with their gyroscopic terms), the
rail rigid, as its modes (:class:`squeal.stability.ModalRail`) or a beam/table rail through a
passive modal fit of its mobility, and the nonlinear contact:
Hertz normal spring with loss of contact, creep forces of the chosen model at the
instantaneous creepages (steady creepage + relative velocity / V) with the friction law, in
the four contact directions (or the ones given), at one or more contacts. Integration: exact
modal propagation with the contact force linear over each step and solved implicitly, step
control on the force's curvature (``crates/transient``, docs/transient.md).

Conventions of ``contact::frames`` (x forward, y lateral left, z normal into the wheel;
forces on the wheel; SI units).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np
import polars as pl

from squeal import _squeal
from squeal._mechanics import STEEL_G, STEEL_NU, _friction, _options
from squeal._modes import WheelModes
from squeal._rails import _rail
from squeal._validate import (DURATION_MAX, SEMI_AXIS_MAX, SPEED_MAX, _bad, _directions, _finite_array, _scalar,
                              check_memory)

__all__ = ["ContactState", "Summary", "TransientResult", "simulate"]


@dataclass(frozen=True)
class ContactState:
    """Steady state of one contact patch (SI): load (N), rolling speed (m/s), semi-axes (m),
    creepages ξ, η (–) and spin φ (1/m), contact angle (rad)."""

    normal_force: float
    speed: float
    a: float
    b: float
    xi: float
    eta: float
    phi: float
    contact_angle: float = 0.0

    def __post_init__(self) -> None:
        for name in ("normal_force", "speed", "a", "b"):
            object.__setattr__(self, name, _scalar(name, getattr(self, name), positive=True))
        if self.speed > SPEED_MAX:
            raise _bad("speed", f"must be at most {SPEED_MAX:g} m/s (540 km/h), got {self.speed!r}")
        for name in ("a", "b"):
            if getattr(self, name) > SEMI_AXIS_MAX:
                raise _bad(name, f"a contact semi-axis of at most {SEMI_AXIS_MAX} m, got {getattr(self, name)!r}")
        for name in ("xi", "eta", "phi", "contact_angle"):
            object.__setattr__(self, name, _scalar(name, getattr(self, name)))

    def _spec(self) -> tuple:
        return (self.normal_force, self.speed, self.a, self.b, self.xi, self.eta, self.phi, self.contact_angle)


@dataclass(frozen=True)
class Summary:
    """The run in a few numbers (rules in docs/transient.md)."""

    winner: int
    """Row of ``modes`` that wins (largest amplitude over the last 10 %)."""
    winning_mode: int
    winning_structure: str
    dominant_frequency: float
    """Hz, the winner over the last 10 %."""
    onset_frequency: float
    growth_rate: float
    """1/s, the winner's at onset."""
    limit_cycle_amplitude: float
    """m/s, peak wheel velocity magnitude at contact 0 over the last 10 %."""
    limit_cycle_reached: bool


@dataclass(frozen=True)
class TransientResult:
    history: pl.DataFrame
    """``time`` (s), ``vx, vy, vz`` (wheel velocity at the contact, m/s), ``fx, fy, fz, mz``
    (contact forces on the wheel, N, N·m); suffix ``_1``, ``_2`` … for further contacts."""
    modes: pl.DataFrame
    """One row per modal coordinate: ``mode``, ``structure`` (wheel/rail), ``frequency``
    (open loop, Hz), ``onset_frequency``/``final_frequency`` (Hz), ``initial_amplitude``,
    ``peak_amplitude``, ``final_amplitude`` (velocity at the contact, m/s), ``growth_rate``
    (1/s, over the onset window)."""
    summary: Summary
    envelope_time: np.ndarray
    amplitude: np.ndarray
    """(n_envelope, n_modes) velocity amplitude of each coordinate (m/s)."""
    stats: dict


def _states(state) -> list[ContactState]:
    states = list(state) if isinstance(state, (list, tuple)) else [state]
    if not states or not all(isinstance(s, ContactState) for s in states):
        raise _bad("state", "must be a ContactState or a list of them (one per wheel contact point)")
    return states


def simulate(wheel: WheelModes, state: ContactState | Sequence[ContactState], *, friction: Any,
             model: str = "fastsim", rail=None, directions: Sequence[str] | None = None, rotation: bool = False,
             duration: float = 0.5, initial_velocity: float = 1e-6, seed: int = 0, output_rate: float | None = None,
             max_step: float | None = None, tolerance: float = 1e-3, fixed_step: bool = False,
             envelope_interval: float = 2e-4, max_velocity_ratio: float = 1.0,
             initial_modal_velocity=None, shear_modulus: float = STEEL_G, poisson: float = STEEL_NU,
             progress=False, contact_dynamics: str = "steady", memory_distance: float = 1e-5,
             memory_velocity: float = 1e-3, **options: Any) -> TransientResult:
    """Simulate the vibration from a small seeded start about the steady ``state``.

    ``friction``: a friction law (or a number, constant μ); ``model``: a creep model of
    :mod:`squeal.contact` with its ``**options`` (``nx``, ``ny`` …); ``rail``: ``None``/rigid,
    a ``ModalRail``, or a beam/table rail (run on its passive modal fit over 50 Hz–10 kHz; its
    largest relative mobility error (lateral, vertical) is ``stats["rail_fit_error"]``); ``directions``: coupled contact directions (default all four);
    ``rotation``: the wheel turns at V/r (``wheel.rolling_radius``). Every mode starts with a
    contact velocity amplitude ``initial_velocity`` (m/s) of seeded random sign, or the modal
    velocities ``initial_modal_velocity`` (wheel modes then rail modes, m·√kg/s).
    ``output_rate`` (Hz, default 2.5 × the highest wheel frequency, 20–100 kHz) samples the
    history; the step is at most ``max_step`` (default the output interval), controlled to
    ``tolerance`` (relative local force error) unless ``fixed_step``. A relative slip velocity
    above ``max_velocity_ratio`` × V stops the run (``ConvergenceError``, a blow-up).

    ``duration``: 20 envelope intervals (the summary's windows need them) to
    ``DURATION_MAX`` = 10 s; a run whose history and envelopes would not fit in memory is
    refused before it starts. Ctrl-C stops the run within 50 ms of work (KeyboardInterrupt).
    ``progress``: ``True`` for a bar over the simulated time, or a callable ``f(t)`` called
    at every 1 % of it (what it raises stops the run and is raised here).

    ``contact_dynamics``: ``"steady"`` (the creep model at the instantaneous creepages) or
    ``"nonsteady"``: the squeal model's non-steady contact marched in time (its traction and
    friction memory carried from step to step; ``model`` must be ``"fastsim"``, ``friction``
    constant or the paper's falling law; CONTACT's friction memory ``memory_distance`` (m),
    ``memory_velocity`` (m/s)). It runs on fixed steps of one cell (``dx/V``, the largest
    output-aligned step that resolves the patch at 12 kHz): docs/mechanics.md, "In time".
    """
    if not isinstance(wheel, WheelModes):
        raise _bad("wheel", f"must be WheelModes, got {type(wheel).__name__}")
    states = _states(state)
    rail = _rail(rail)
    dirs = _directions(directions)
    if not isinstance(rotation, bool):
        raise _bad("rotation", f"must be True or False, got {rotation!r}")
    omega = 0.0
    if rotation:
        if wheel.rolling_radius is None:
            raise _bad("rotation", "the wheel has no rolling_radius (give one, or use a modal table)")
        omega = states[0].speed / wheel.rolling_radius
    if output_rate is None:
        output_rate = float(np.clip(2.5 * float(np.max(wheel.frequency)), 20e3, 100e3))
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise _bad("seed", f"must be a non-negative integer, got {seed!r}")
    env = _scalar("envelope_interval", envelope_interval, positive=True)
    dur = _scalar("duration", duration, positive=True, high=DURATION_MAX)
    if dur < 20 * env:
        raise _bad("duration", f"must be at least 20 envelope intervals ({20 * env:g} s) for the summary's "
                               f"onset and final windows, got {duration!r}")
    rate = _scalar("output_rate", output_rate, positive=True)
    # history (8 columns per contact) and complex envelopes, each held about three times
    # (engine, numpy, polars)
    n_coords = 2 * wheel.n_modes + 200  # waves of the wheel, and a fitted rail's modes
    check_memory("the time-domain history", "duration",
                 3 * 8 * (dur * rate * (1 + 8 * len(states)) + 2 * n_coords * dur / env))
    settings = (dur, rate,
                None if max_step is None else _scalar("max_step", max_step), _scalar("tolerance", tolerance),
                bool(fixed_step), _scalar("initial_velocity", initial_velocity), int(seed),
                env, _scalar("max_velocity_ratio", max_velocity_ratio))
    if contact_dynamics not in ("steady", "nonsteady"):
        raise _bad("contact_dynamics", f"must be \"steady\" or \"nonsteady\", got {contact_dynamics!r}")
    dynamics = None
    if contact_dynamics == "nonsteady":
        if model != "fastsim":
            raise _bad("contact_dynamics", f"\"nonsteady\" is the non-steady FASTSIM: it needs model=\"fastsim\", "
                                           f"got {model!r}")
        dynamics = (_scalar("memory_distance", memory_distance, positive=True),
                    _scalar("memory_velocity", memory_velocity))
    init = None
    if initial_modal_velocity is not None:
        init = _finite_array("initial_modal_velocity", initial_modal_velocity, 1).tolist()
    args = (wheel._native, omega, [s._spec() for s in states], _options(model, options), _friction(friction),
            rail._native, dirs, _scalar("shear_modulus", shear_modulus), _scalar("poisson", poisson), settings, init)
    from squeal._progress import bar

    progress = _sigint_hook(progress, dur)
    with bar(progress, total=dur, desc="squeal time domain", unit="s") as hook:
        d = _squeal._transient_simulate(*args, progress=hook, dynamics=dynamics)
    return _result(d)


SIGINT_HOOK = "SQUEAL_TEST_SIGINT_AT"
"""Test hook: a fraction of the duration at which the run sends itself a real SIGINT (the
CLI's Ctrl-C test triggers it from inside the work, at a known point, never by a timer)."""


def _sigint_hook(progress, duration: float):
    import os

    at = os.environ.get(SIGINT_HOOK)
    if not at:
        return progress
    import signal

    sent = []

    def hook(t):
        if not sent and t >= float(at) * duration:
            sent.append(t)
            os.kill(os.getpid(), signal.SIGINT)
        if callable(progress):
            progress(t)

    return hook


_V = ("vx", "vy", "vz")
_F = ("fx", "fy", "fz", "mz")


def _result(d: dict) -> TransientResult:
    nc = d["n_contacts"]
    t = np.asarray(d["time"])
    v = np.asarray(d["velocity"]).reshape(len(t), nc, 4)
    f = np.asarray(d["force"]).reshape(len(t), nc, 4)
    cols: dict[str, np.ndarray] = {"time": t}
    for c in range(nc):
        sfx = "" if c == 0 else f"_{c}"
        for i, n in enumerate(_V):
            cols[n + sfx] = v[:, c, i]
        for i, n in enumerate(_F):
            cols[n + sfx] = f[:, c, i]
    history = pl.DataFrame(cols)
    modes = pl.DataFrame({k: d[k] for k in ("mode", "structure", "frequency", "onset_frequency", "final_frequency",
                                            "initial_amplitude", "peak_amplitude", "final_amplitude",
                                            "growth_rate")})
    # One row per modal coordinate: a turning wheel's cos/sin pair is two waves, so `mode`
    # repeats; `coordinate` is the row's own id. A frequency read off the phase of a
    # coordinate that has decayed into round-off can come out negative: it is missing.
    modes = modes.with_row_index("coordinate").with_columns(
        pl.col("coordinate").cast(pl.Int64),
        *(pl.when(pl.col(c) >= 0).then(pl.col(c)).otherwise(None).alias(c)
          for c in ("onset_frequency", "final_frequency")))
    w = d["winner"]
    summary = Summary(winner=w, winning_mode=int(modes["mode"][w]), winning_structure=modes["structure"][w],
                      dominant_frequency=d["dominant_frequency"], onset_frequency=d["onset_frequency_winner"],
                      growth_rate=d["growth_rate_winner"], limit_cycle_amplitude=d["limit_cycle_amplitude"],
                      limit_cycle_reached=bool(d["limit_cycle_reached"]))
    et = np.asarray(d["envelope_time"])
    amp = np.asarray(d["amplitude"]).reshape(d["n_coordinates"], len(et)).T
    stats = {k: d[k] for k in ("steps", "rejected", "evaluations", "max_step", "min_step", "rail_fit_error")}
    return TransientResult(history, modes, summary, et, amp, stats)


# --- figures --------------------------------------------------------------------------


def figures(result: TransientResult, out, *, top: int = 6, table=None) -> list:
    """Time history with its envelope, spectrogram, and per-mode amplitude build-up (PNG)."""
    from pathlib import Path

    from squeal import _style

    out = Path(out)
    h = result.history
    t = h["time"].to_numpy()
    paths = []
    # 1. time history of the wheel velocity at the contact with its envelope (window max)
    fig, gs = _style.new_figure(4.0, nrows=2, ncols=1)
    for k, name in enumerate(("vy", "vz")):
        ax = fig.add_subplot(gs[k, 0])
        v = h[name].to_numpy()
        win = max(1, int(round(len(t) / 400)))
        n = len(v) // win * win
        env = np.abs(v[:n]).reshape(-1, win).max(axis=1)
        ax.plot(t, v, color="0.55", lw=0.4, label=name)
        ax.plot(t[:n].reshape(-1, win)[:, 0], env, color="C3", lw=1.0, label="envelope")
        ax.set_ylabel(f"{name} (m/s)")
        ax.legend(loc="upper left")
    ax.set_xlabel("time (s)")
    _style.layout(fig, (0, 0.1, 1, 1), left=1.0)
    _style.caption(fig, "Wheel velocity at the contact (lateral, normal) and its envelope (max |v| per window).")
    paths.append(_style.save(fig, out / "transient_history.png"))
    # 2. spectrogram of the lateral velocity
    fig, gs = _style.new_figure(3.5)
    ax = fig.add_subplot(111)
    fs = 1.0 / (t[1] - t[0])
    nfft = int(2 ** np.ceil(np.log2(max(256, fs / 50.0))))
    ax.specgram(h["vy"].to_numpy(), NFFT=min(nfft, max(16, len(t) // 4)), Fs=fs, noverlap=min(nfft, len(t) // 4) // 2,
                cmap="magma")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("frequency (Hz)")
    _style.layout(fig, (0, 0.12, 1, 1), left=1.0)
    _style.caption(fig, f"Spectrogram of vy; dominant frequency {result.summary.dominant_frequency:.1f} Hz.")
    paths.append(_style.save(fig, out / "transient_spectrogram.png"))
    # 3. per-mode amplitude build-up (the largest few at the end)
    fig, gs = _style.new_figure(3.5)
    ax = fig.add_subplot(111)
    order = np.argsort(-result.modes["final_amplitude"].to_numpy())[:top]
    for k in order:
        row = result.modes.row(int(k), named=True)
        ax.semilogy(result.envelope_time, np.maximum(result.amplitude[:, k], 1e-30),
                    label=f"{mode_label(row['structure'], row['mode'], table)} ({row['frequency']:.0f} Hz)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("amplitude at the contact (m/s)")
    ax.legend(loc="lower right")
    _style.layout(fig, (0, 0.12, 1, 1), left=1.0)
    _style.caption(fig, "Velocity amplitude of each modal coordinate at the contact: build-up and competition.")
    paths.append(_style.save(fig, out / "transient_modes.png"))
    return paths


def mode_label(structure: str, mode: int, table=None) -> str:
    """``(n,m)``/``(n,R)``/``(n,C)`` of a wheel mode of ``table`` (a ModalTable; ``wheel k``
    without one), ``rail k`` for a rail mode."""
    if structure != "wheel":
        return f"rail {mode}"
    return f"wheel {mode}" if table is None else table.label(int(mode))


def write(result: TransientResult, out, table=None) -> list:
    """History, modes and summary as parquet in ``out``, with the units in the metadata
    (docs/outputs.md); with the wheel's ModalTable ``table``, each mode's label."""
    from dataclasses import asdict
    from pathlib import Path

    from squeal import outputs

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    modes = result.modes.with_columns(pl.Series(
        "mode_label", [mode_label(s, m, table) for s, m in zip(result.modes["structure"], result.modes["mode"])],
        dtype=pl.Utf8))
    m = result.summary
    summary = pl.DataFrame([asdict(m)]).with_columns(
        pl.lit(mode_label(m.winning_structure, m.winning_mode, table)).alias("winning_label"))
    outputs.write(result.history, out / "transient_history.parquet")
    outputs.write(modes, out / "transient_modes.parquet")
    outputs.write(summary, out / "transient_summary.parquet")
    return [out / f"transient_{n}.parquet" for n in ("history", "modes", "summary")]
