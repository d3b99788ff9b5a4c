"""The ``squeal`` command line: ``reproduce``, ``run``, ``example``, ``geometry``."""

from __future__ import annotations

import math
import os
import signal
import sys
import time
from pathlib import Path

import click

from squeal.errors import ConvergenceError, InputError, SquealError


class Finite(click.FloatRange):
    """A float range that refuses NaN and infinities (click's FloatRange lets NaN through:
    every comparison with it is false)."""

    name = "finite float"

    def convert(self, value, param, ctx):
        v = click.FLOAT.convert(value, param, ctx)
        if not math.isfinite(v):
            self.fail(f"{value!r} is not a finite number.", param, ctx)
        return super().convert(v, param, ctx)


RUNS_MAX = 1_000_000
CURVES_MAX = 1_000_000
DURATION_MAX = 10.0  # s, squeal._validate.DURATION_MAX

_OUT = click.option("--out", "out", type=click.Path(file_okay=False, path_type=Path), default=Path("results"),
                    show_default=True, help="Results folder (parquet tables, PNG figures).")
_RUNS = click.option("--runs", type=click.IntRange(min=1, max=RUNS_MAX), default=None,
                     help="Monte Carlo runs per case, 1 to 10**6 (default: the case file's, 50).")
_SEED = click.option("--seed", type=click.IntRange(min=0, max=2**64 - 1), default=None,
                     help="Random seed, 0 to 2**64-1 (default: the case file's).")
_THREADS = click.option("--threads", type=click.IntRange(min=0, max=1024), default=0, show_default=True,
                        help="Worker threads (0 = all cores); results do not depend on it.")
_PAPER = click.option("--paper-inputs", is_flag=True,
                      help="Feed the paper's Table 3 into the squeal step instead of our curving results.")
_QUIET = click.option("--no-progress", is_flag=True,
                      help="No progress bars (they are off anyway when the output is not a terminal).")
_NOFIG = click.option("--no-figures", is_flag=True, help="Write the tables only (no PNG figures; faster).")
_TD = click.option("--time-domain", "time_domain", type=Finite(min=0.0, max=DURATION_MAX), default=0.4,
                   show_default=True,
                   help="Simulated time (s, 0 to 10) of each case's nominal state and fastest unstable run in "
                        "the time domain, and the sound of each squealing case; 0 = off.")


@click.group()
@click.version_option(package_name="squeal")
def cli() -> None:
    """squeal: railway curve-squeal prediction (Alfi et al.'s two-step method)."""


def _writable(out: Path) -> None:
    """Check the results folder before any work is done (a bad --out fails in one line, at once)."""
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".squeal-write-test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise InputError(f"--out {out}: cannot write there ({e.strerror or e})") from None


def _study(study, out: Path, runs, seed, threads, paper_inputs, no_progress, no_figures=False,
           time_domain: float = 0.0) -> None:
    """The study with a short console: a header, a few lines per case (squeal.study.case_lines),
    and the files named once."""
    from squeal import study as st

    _writable(out)
    t0 = time.perf_counter()
    tables = st.run(study, out, paper_inputs=paper_inputs, threads=threads, runs=runs, seed=seed,
                    progress=not no_progress, figures=not no_figures, echo=click.echo, time_domain=time_domain)
    names = ", ".join(n for n in ("summary", "probability", "table3", "runs", "instabilities", "time_domain",
                                  "wheel_modes") if n in tables)
    click.echo(f"wrote {out}/")
    click.echo(f"  tables (.parquet): {names}")
    if not no_figures or time_domain > 0:
        click.echo("  " + ", ".join((["figures (.png)"] if not no_figures else [])
                                    + (["sound of the squealing cases (.wav)"] if time_domain > 0 else [])))
    click.echo(f"done in {time.perf_counter() - t0:.1f} s; columns and units: docs/outputs.md; "
               "Table 3 beside the paper's: table3.parquet")


@cli.command()
@_OUT
@_RUNS
@_SEED
@_THREADS
@_PAPER
@_QUIET
@_NOFIG
@_TD
def reproduce(out, runs, seed, threads, paper_inputs, no_progress, no_figures, time_domain) -> None:
    """Run the paper's study (its three cases) with the built-in data."""
    from squeal import case

    _study(case.paper_study(), out, runs, seed, threads, paper_inputs, no_progress, no_figures, time_domain)


@cli.command()
@click.argument("case_file", type=click.Path(dir_okay=False, path_type=Path))
@_OUT
@_RUNS
@_SEED
@_THREADS
@_PAPER
@_QUIET
@_NOFIG
@_TD
def run(case_file, out, runs, seed, threads, paper_inputs, no_progress, no_figures, time_domain) -> None:
    """Run a user case file (see `squeal example`)."""
    from squeal import case

    _study(case.load(case_file), out, runs, seed, threads, paper_inputs, no_progress, no_figures, time_domain)


@cli.command()
def example() -> None:
    """Print the built-in case file of the paper's study (copy it to start a case)."""
    from squeal import case

    click.echo(case.example_text(), nl=False)


@cli.command()
@click.option("--min-shift", type=Finite(min=-0.1, max=0.1), default=-0.010, show_default=True,
              help="m, -0.1 to 0.1")
@click.option("--max-shift", type=Finite(min=-0.1, max=0.1), default=0.010, show_default=True,
              help="m, -0.1 to 0.1")
@click.option("--step", type=Finite(min=1e-6, max=0.1), default=0.001, show_default=True, help="m")
@click.option("--wheel", "wheel_file", type=click.Path(dir_okay=False), default=None,
              help="wheel profile file (SIMPACK .prw, MiniProf .whe, CSV y,z); default S1002")
@click.option("--rail", "rail_file", type=click.Path(dir_okay=False), default=None,
              help="rail profile file (SIMPACK .prr, MiniProf .ban, CSV y,z); default 60E1")
@click.option("--units", type=click.Choice(["m", "mm"]), default="m", show_default=True,
              help="units of CSV profile files (SIMPACK and MiniProf files state their own)")
@click.option("--gauge", type=Finite(min=1.0, max=1.7), default=1.435, show_default=True,
              help="m, 14 mm below the crown (1.0 to 1.7)")
@click.option("--yaw", type=Finite(min=-0.1, max=0.1), default=0.0, show_default=True,
              help="wheelset yaw, rad (-0.1 to 0.1)")
@click.option("--out", type=click.Path(dir_okay=False), default=None,
              help="write the whole table (.parquet, with units, or .csv) instead of printing it")
def geometry(min_shift, max_shift, step, wheel_file, rail_file, units, gauge, yaw, out) -> None:
    """Rigid contact geometry table (default S1002 on 60E1 at 1:40), with each wheel's
    regime: tread, flange, two-point, climbing or beyond the profile."""
    import numpy as np
    import polars as pl

    from squeal import contact, outputs, profiles

    if not max_shift >= min_shift:
        raise InputError("--max-shift must be >= --min-shift")
    if (max_shift - min_shift) / step > 1e5:
        raise InputError("--step: more than 100000 shifts; use a larger step")
    if out is not None and not str(out).endswith((".parquet", ".csv")):
        raise InputError(f"--out {out}: must end in .parquet or .csv")

    def read(path, kind):
        try:
            return profiles.read(path, kind, units=units if str(path).lower().endswith(".csv") else None)
        except InputError as e:
            raise InputError(f"--{kind} {path}: {e}") from None

    wheel = read(wheel_file, "wheel") if wheel_file else profiles.s1002()
    rail = read(rail_file, "rail") if rail_file else profiles.rail_60e1()
    # rounded to the step's digits (+0.0: no "-0" for the centred shift)
    shifts = np.round(np.arange(min_shift, max_shift + step / 2, step), 9) + 0.0
    try:
        t = contact.geometry_table(wheel, rail, shifts, yaw=yaw, gauge=gauge)
    except InputError as e:
        msg = str(e).replace("`yaw`", "--yaw").replace("`gauge`", "--gauge")
        if "back_to_back" in msg:
            msg = f"--gauge {gauge} m: the wheelset does not fit on this track ({e})"
        elif "lateral_shift" in msg:  # the solver's failure, not a bad shift range
            msg = (f"no two-wheel contact for --wheel {wheel_file or 'S1002'} on --rail {rail_file or '60E1'} "
                   f"at --gauge {gauge} m, --yaw {yaw} rad over the shifts {min_shift}..{max_shift} m ({e})")
        raise InputError(msg) from None
    if out is not None:
        try:
            if str(out).endswith(".csv"):
                t.write_csv(out)
            else:
                outputs.write(t, out)
        except OSError as e:
            raise InputError(f"--out {out}: cannot write: {e.strerror or e}") from None
        click.echo(f"wrote {len(t)} rows to {out}")
        return
    with pl.Config(tbl_rows=-1, tbl_cols=-1, tbl_hide_dataframe_shape=True, tbl_width_chars=200):
        click.echo(t.select("lateral_shift", "side", "contact", "wheel_y", "rail_y", "rolling_radius",
                            "contact_angle", "roll", "gap", "regime"))


def _wheels(spec: str) -> tuple[tuple[int, str], ...]:
    """``"1:inner,3:inner"`` → ((1, "inner"), (3, "inner"))."""
    out = []
    for item in spec.split(","):
        axle, _, side = item.strip().partition(":")
        side = side or "inner"
        if not axle.isdigit() or int(axle) < 1 or side not in ("inner", "outer"):
            raise InputError(f"--wheels {spec!r}: items are AXLE[:inner|outer], axles from 1 (e.g. 1:inner,3:inner)")
        out.append((int(axle), side))
    return tuple(out)


@cli.command("map")
@click.argument("network_file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--vehicle", "vehicles", multiple=True, default=("x60",), show_default=True,
              help="Built-in vehicle name or TOML file; repeat for a fleet.")
@click.option("--out", "out", type=click.Path(file_okay=False, path_type=Path), default=Path("network"),
              show_default=True, help="Results folder (risk.parquet, partitioned tables, figures).")
@click.option("--engine", type=click.Choice(["local", "ray"]), default="local", show_default=True)
@click.option("--address", default=None, help="Ray cluster address (`auto` for a running cluster; default: "
              "a local Ray instance).")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="Local worker processes (default: the cores); each Monte Carlo gets cores // workers threads.")
@_RUNS
@click.option("--seed", type=click.IntRange(min=0, max=2**64 - 1), default=0, show_default=True,
              help="Network seed (each point's seed is a hash of it and the point's names).")
@click.option("--scenarios", default=None, help="Friction scenarios: built-in names (dry,humid,friction_modifier; "
              "default all) or a CSV file name,mu,lambda.")
@click.option("--wheels", default="1:inner", show_default=True, help="Studied wheels AXLE[:inner|outer], comma "
              "separated; the worst is reported.")
@click.option("--mitigate", is_flag=True, help="For every squealing point, the smallest change of each lever.")
@click.option("--threshold", type=click.FloatRange(0, 1, min_open=True), default=0.05, show_default=True,
              help="Probability below which a point does not squeal (for --mitigate).")
@click.option("--levers", default=None, help="Levers for --mitigate, comma separated (default all: friction_mu, "
              "friction_lambda, wheel_damping, rail_damping, speed, gauge_widening).")
@click.option("--resume", is_flag=True, help="Continue an interrupted run in --out (finished curves are kept).")
@click.option("--allow-failures", is_flag=True,
              help="Exit 0 even if some points failed (they are rows with status `failed` in risk.parquet).")
@_QUIET
@_NOFIG
def map_(network_file, vehicles, out, engine, address, workers, runs, seed, scenarios, wheels, mitigate, threshold,
         levers, resume, allow_failures, no_progress, no_figures) -> None:
    """Squeal risk of every curve of a network (CSV or parquet; docs/network.md). Exit 1 if a
    point failed, unless --allow-failures."""
    from squeal import network as nw

    if levers is not None and not mitigate:
        raise InputError("--levers: only with --mitigate")
    if address is not None and engine != "ray":
        raise InputError("--address: only with --engine ray")
    if workers is not None and engine != "local":
        raise InputError("--workers: only with --engine local (Ray places its own tasks)")
    specs = [nw.vehicle_spec(v) for v in vehicles]
    names = [n for n, _ in specs]
    if len(set(names)) < len(names):
        raise InputError(f"--vehicle: {sorted({n for n in names if names.count(n) > 1})} given more than once")
    wheel_list = _wheels(wheels)
    if len(set(wheel_list)) < len(wheel_list):
        raise InputError(f"--wheels {wheels!r}: a wheel is given more than once")
    for name, source in specs:
        n_axles = len(nw.inputs.load_vehicle(source).wheelsets)
        bad = [a for a, _ in wheel_list if a > n_axles]
        if bad:
            raise InputError(f"--wheels {wheels!r}: vehicle {name!r} has axles 1 to {n_axles}, not {bad[0]}")
    _writable(out)
    curves = nw.read_curves(network_file)
    cfg = nw.NetworkConfig(vehicles=tuple(specs), scenarios=tuple(nw.scenarios(scenarios)),
                           settings=nw.Settings(runs=runs or 50, seed=seed, wheels=wheel_list),
                           mitigate=mitigate, threshold=threshold, levers=nw.mitigation.lever_names(levers))
    from squeal._validate import check_time

    points = sum(len(c.speeds) for c in curves) * len(cfg.vehicles) * len(cfg.scenarios) * len(wheel_list)
    check_time(f"{points} points x {cfg.settings.runs} runs", "runs", points * cfg.settings.runs)
    t0 = time.perf_counter()
    try:
        tables = nw.run_map(curves, cfg, out, engine=engine, workers=workers, resume=resume,
                            progress=not no_progress, address=address)
    except nw.NetworkInterrupted as e:
        raise click.ClickException(str(e)) from None
    if not no_figures:
        from squeal.network import figures

        figures.all_figures(tables, out)
    risk = tables["risk"]
    bad = risk.filter(risk["status"] != "ok")
    written = "risk.parquet" + (", mitigation.parquet" if tables["mitigation"].width else "")
    click.echo(f"{len(curves)} curves, {risk.height} points ({bad.height} failed) in {time.perf_counter() - t0:.1f} s; "
               f"wrote {out}/{written} and runs/, instabilities/ partitions")
    if bad.height:
        first = bad.row(0, named=True)
        click.echo(f"{'warning' if allow_failures else 'error'}: {bad.height} of {risk.height} points failed, first "
                   f"curve {first['curve_id']!r}: {str(first['error'])[:120]} (column `error` of risk.parquet)",
                   err=True)
        if not allow_failures:
            sys.exit(1)


@cli.command("example-network")
@click.option("--curves", type=click.IntRange(min=1, max=CURVES_MAX), default=100, show_default=True,
              help="Number of curves, 1 to 10**6.")
@click.option("--seed", type=click.IntRange(min=0), default=0, show_default=True)
@click.option("--out", "out", type=click.Path(dir_okay=False, path_type=Path), default=Path("network.csv"),
              show_default=True, help="CSV (or .parquet) file of curves.")
def example_network(curves, seed, out) -> None:
    """Write a seeded example network (radii, EN 13803 speeds and cants; docs/network.md)."""
    from squeal import network as nw

    if out.suffix not in (".csv", ".parquet"):
        raise InputError(f"--out {out}: must end in .csv or .parquet")
    df = nw.example_network(curves, seed)
    try:
        df.write_parquet(out) if out.suffix == ".parquet" else df.write_csv(out)
    except OSError as e:
        raise InputError(f"--out {out}: cannot write there ({e.strerror or e})") from None
    click.echo(f"wrote {curves} curves to {out}")


@cli.command()
@click.argument("case_file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--case", "case_name", default=None, help="Operating point name (default: the file's first).")
@_OUT
@click.option("--duration", type=Finite(min=0.004, max=DURATION_MAX), default=0.5, show_default=True,
              help="Simulated time (s), 0.004 to 10.")
@_SEED
@_NOFIG
@_QUIET
def simulate(case_file, case_name, out, duration, seed, no_figures, no_progress) -> None:
    """Time-domain squeal at a case's nominal steady state: which mode wins, how large it grows."""
    from squeal import contact, stability, transient
    from squeal import case as cs
    from squeal import study as st
    from squeal import wheel as wheel_mod

    study = cs.load(case_file)
    _writable(out)
    ops = [op for op in study.cases if case_name is None or op.name == case_name]
    if not ops:
        raise InputError(f"--case: no operating point {case_name!r} in {case_file} "
                         f"(have {[op.name for op in study.cases]})")
    op = ops[0]
    s = st.with_kappa(study, op, st.steady_state(study, op, paper_inputs=False))
    table = st.modal_table(study, progress=not no_progress)
    labels = wheel_mod.read_modal_table(table)
    wheel = stability.WheelModes.from_table(str(table), s.wheel_y, s.contact_angle, side=st._wheel_side(study),
                                            damping="paper")
    rail = st._rail(study)
    state = transient.ContactState(s.normal_force, op.speed, s.a, s.b, s.xi, s.eta, s.phi, s.contact_angle)
    friction = contact.FallingFriction(mu0=s.friction, kappa=s.kappa, lambda_=study.lambda_)
    opts = {"nx": study.fastsim_grid, "ny": study.fastsim_grid} if study.contact_model == "fastsim" else {}
    t0 = time.perf_counter()
    r = transient.simulate(wheel, state, friction=friction, model=study.contact_model, rail=rail,
                           directions=list(study.directions), rotation=study.rotation, duration=duration,
                           seed=study.seed if seed is None else seed, progress=not no_progress, **opts)
    written = transient.write(r, out, table=labels)
    if not no_figures:
        written += transient.figures(r, out, table=labels)
    m = r.summary
    label = transient.mode_label(m.winning_structure, m.winning_mode, labels)
    band = "" if study.f_min <= m.dominant_frequency <= study.f_max else \
        f" (outside the frequency domain's {study.f_min:g}-{study.f_max:g} Hz)"
    click.echo(f"case {op.name}: winner {label} at {m.dominant_frequency:.1f} Hz{band}, "
               f"growth {m.growth_rate:.2f} 1/s at onset")
    click.echo(f"amplitude {m.limit_cycle_amplitude:.3e} m/s "
               f"(limit cycle {'reached' if m.limit_cycle_reached else 'not reached'})")
    if r.stats["rail_fit_error"] is not None:
        ey, ez = r.stats["rail_fit_error"]
        click.echo(f"rail {study.rail!r} as its modal fit: largest mobility error {ey:.1%} lateral, {ez:.1%} vertical")
    click.echo(f"wrote {len(written)} files to {out}/ in {time.perf_counter() - t0:.1f} s")


class Terminated(KeyboardInterrupt):
    """SIGTERM, turned into an interrupt so the same clean-up runs (finished work kept)."""


def _on_sigterm(signum, frame):
    raise Terminated()


def _abort(code: int) -> None:
    click.echo("aborted", err=True)
    sys.exit(code)


def run() -> None:
    """The `squeal` command: :func:`main`, and after an abort an immediate exit. What finished
    is on disk by then (written before the interrupt went on) and the workers are ended; the
    interpreter's own teardown (matplotlib, polars) can take a second on a loaded machine, so
    it is skipped (``os._exit``) once the streams are flushed."""
    try:
        main()
    except SystemExit as e:
        if e.code in (130, 143):
            if "multiprocessing" in sys.modules:  # its queues' semaphores, or its tracker warns
                try:
                    from multiprocessing import util

                    util._exit_function()
                except Exception:  # a clean-up only: the exit goes on
                    pass
            for stream in (sys.stdout, sys.stderr):
                try:
                    stream.flush()
                except (OSError, ValueError):
                    pass
            os._exit(e.code)
        raise


def main() -> None:
    # SIGTERM stops like Ctrl-C (what finished is kept), with the shell's code for it, 143
    signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        cli(standalone_mode=False)
    except click.exceptions.Abort as e:  # click turns KeyboardInterrupt into Abort (from it)
        _abort(143 if isinstance(e.__cause__ or e.__context__, Terminated) else 130)
    except click.ClickException as e:
        e.show()
        sys.exit(e.exit_code)
    except KeyboardInterrupt as e:
        _abort(143 if isinstance(e, Terminated) else 130)
    except (InputError, ConvergenceError) as e:  # one line, no traceback
        click.echo(f"error: {e}", err=True)
        sys.exit(2)
    except SquealError as e:
        click.echo(f"error: {e}", err=True)
        sys.exit(1)
    except MemoryError:
        click.echo("error: out of memory (ask for fewer runs, curves or a shorter duration)", err=True)
        sys.exit(1)
    except Exception as e:  # a bug: one line for the user, the traceback on request
        if os.environ.get("SQUEAL_TRACEBACK"):
            raise
        click.echo(f"error: internal error ({type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''}); "
                   "please report it (SQUEAL_TRACEBACK=1 shows the traceback)", err=True)
        sys.exit(1)
