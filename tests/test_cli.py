"""The study pipeline, case files and the command line."""

import polars as pl
import pytest
from click.testing import CliRunner

import squeal
from squeal import case
from squeal.cli import cli


def test_example_is_the_paper_study():
    s = case.paper_study()
    assert [c.name for c in s.cases] == ["Case 1", "Case 2", "Case 3"]
    # Table 2 of the paper: speeds 60/60/86 km/h, friction 0.35/0.6/0.35; Table 4 ranges.
    assert [round(c.speed * 3.6, 3) for c in s.cases] == [60.0, 60.0, 86.0]
    assert [c.friction for c in s.cases] == [0.35, 0.6, 0.35]
    assert s.radius == 300.0 and s.cant == 0.14 and s.direction == "left" and s.axle == 3
    assert s.ranges["normal_load"] == 0.05 and s.ranges["creepage"] == (0.1, 0.1, 0.1)
    assert s.lambda_ == 0.65 and s.runs == 50
    # The faithful default (issue 12): all four directions, the rolling wheel with its
    # gyroscopic terms, the wheel's modal uncertainty; the paper's own model is a named variant.
    assert s.directions == case.DIRECTIONS and s.rotation and s.rotation_model == "gyroscopic"
    assert s.ranges["frequency_scatter"] == 0.015
    assert s.ranges["damping"] == (0.5e-4, 3e-4) and s.ranges["low_order_damping"] == (1e-3, 1e-2)
    no_key = case.example_text().replace('directions = ["longitudinal", "lateral", "normal", "spin"]', "")
    assert case.parse(no_key).directions == case.DIRECTIONS
    old = case.paper_model(s)
    assert old.directions == ("lateral", "normal", "spin") and not old.rotation
    assert old.ranges["frequency_scatter"] == 0.0 and old.ranges["damping"] is None


@pytest.mark.parametrize(
    "edit, key",
    [
        (("radius = 300.0", "radius = -3.0"), "track.radius"),
        (("radius = 300.0", "radius = 300.0\nradiuss = 2.0"), "track.radiuss"),
        (("runs = 50", "runs = 0"), "monte_carlo.runs"),
        (("friction = 0.6", "friction = \"high\""), "cases[1].friction"),
        (("name = \"Case 3\"", "name = \"Case 3\"\nsped = 3.0"), "cases[2].sped"),
        (("model = \"timoshenko\"", "model = \"steel\""), "rail.model"),
        (("directions = [\"longitudinal\", \"lateral\", \"normal\", \"spin\"]", "directions = [\"lateral\", \"up\"]"),
         "squeal.directions"),
        (("directions = [\"longitudinal\", \"lateral\", \"normal\", \"spin\"]", "directions = []"),
         "squeal.directions"),
        (("rotation_model = \"gyroscopic\"", "rotation_model = \"exact\""), "squeal.rotation_model"),
    ],
)
def test_case_errors_name_the_key(edit, key):
    text = case.example_text().replace(*edit, 1)
    with pytest.raises(squeal.InputError, match=key.replace("[", r"\[").replace("]", r"\]")):
        case.parse(text, "case.toml")


def test_bad_toml_names_the_file():
    with pytest.raises(squeal.InputError, match="bad.toml"):
        case.parse("[track\nradius = 1", "bad.toml")


def test_cli_bad_case_is_one_line_and_nonzero(tmp_path):
    bad = tmp_path / "case.toml"
    bad.write_text(case.example_text().replace("cant = 0.14", "cant = 0.14\ncolour = 1"))
    r = CliRunner().invoke(cli, ["run", str(bad)], standalone_mode=False, catch_exceptions=True)
    assert isinstance(r.exception, squeal.InputError)
    assert "track.colour" in str(r.exception)


def test_cli_main_exit_code(tmp_path, monkeypatch, capsys):
    from squeal import cli as cli_mod

    monkeypatch.setattr("sys.argv", ["squeal", "run", str(tmp_path / "missing.toml")])
    with pytest.raises(SystemExit) as e:
        cli_mod.main()
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "missing.toml" in err and "Traceback" not in err


def test_example_command_prints_a_valid_case(tmp_path):
    r = CliRunner().invoke(cli, ["example"])
    assert r.exit_code == 0
    p = tmp_path / "case.toml"
    p.write_text(r.output)
    assert len(case.load(p).cases) == 3


def test_reproduce_paper_inputs_small(tmp_path, monkeypatch):
    """End to end on the paper's inputs with 3 runs per case: every table and figure is
    written, the instability table has the contract's columns and the result does not
    depend on the thread count."""
    monkeypatch.setenv("SQUEAL_CACHE", str(tmp_path / "cache"))
    from squeal import study

    s = case.paper_study()
    t1 = study.run(s, tmp_path / "a", paper_inputs=True, runs=3, threads=1, progress=False, echo=lambda *_: None)
    for name in ("table3", "runs", "instabilities", "summary", "wheel_modes"):
        assert (tmp_path / "a" / f"{name}.parquet").is_file()
    for fig in ("fig2_wheel_mobility.png", "fig4_creep_curves.png", "fig5_instabilities.png", "fig6_probability.png"):
        assert (tmp_path / "a" / fig).stat().st_size > 10_000
    assert {"case", "run", "frequency", "margin", "mode", "mechanism"} <= set(t1["instabilities"].columns)
    assert t1["runs"].height == 9 and (t1["runs"]["n_unstable"] >= 0).all()
    # The runs were sampled about the paper's Table 3 (Table 4: load ±5 %, creepage ±10 %), not
    # about our curving solve's state (which differs by more, e.g. Case 1's η).
    runs = t1["runs"]
    assert len(s.cases) == 3
    for op in s.cases:
        r = runs.filter(pl.col("case") == op.name)
        assert r.height == 3
        assert ((r["normal_load"] / op.paper.normal_force - 1).abs() <= 0.05).all(), op.name
        assert ((r["eta"] / op.paper.eta - 1).abs() <= 0.1).all(), op.name
    t2 = study.run(s, tmp_path / "b", paper_inputs=True, runs=3, threads=2, progress=False, figures=False,
                   echo=lambda *_: None)
    assert t1["instabilities"].equals(t2["instabilities"])


def test_outer_wheel_runs_with_both_contacts():
    """The outer wheel of the third axle flanges. With the multi-Hertzian curving contact
    (``track.contact = "multi-hertz"``): two patches (flange root and flange), each with its
    own κ, both in the Monte Carlo (the second's inputs are the ``_1`` columns, sampled
    within Table 4's ranges around its own nominal values); ``squeal.contacts = "largest"``
    keeps one. Strip-wise (the default) it is one conformal patch from the root onto the
    flank (docs/curving.md)."""
    import dataclasses

    from squeal import study as st

    strips = dataclasses.replace(case.paper_study(), wheel_side="outer")
    op = strips.cases[0]
    one = st.steady_state(strips, op, paper_inputs=False)
    assert one.others == () and 0.5 < abs(one.contact_angle) < 1.0
    s = dataclasses.replace(strips, curving_contact="multi-hertz")
    steady = st.with_kappa(s, op, st.steady_state(s, op, paper_inputs=False))
    assert len(steady.others) == 1
    o = steady.others[0]
    assert o.normal_force < steady.normal_force and o.kappa > 0 and abs(o.contact_angle) > 0.5
    runs, _ = st.squeal_case(s, op, steady, st.modal_table(s), runs=3, progress=False)
    assert runs["error"].null_count() == 3
    n1 = runs["normal_load_1"].to_numpy()
    assert ((abs(n1 / o.normal_force - 1) <= 0.05) & (n1 != runs["normal_load"].to_numpy())).all()
    one = dataclasses.replace(s, contacts="largest")
    assert st.steady_state(one, op, paper_inputs=False).others == ()


def _main(monkeypatch, capsys, *argv):
    """``squeal.cli.main`` with ``argv``: (exit code, stdout, stderr)."""
    from squeal import cli as cli_mod

    monkeypatch.setattr("sys.argv", ["squeal", *argv])
    with pytest.raises(SystemExit) as e:
        cli_mod.main()
    out = capsys.readouterr()
    return e.value.code, out.out, out.err


def test_cli_exit_codes(monkeypatch, capsys):
    """A ConvergenceError is one line and exit 2; a bad option is click's usage error (2); Ctrl-C
    exits 130 with one line; never a traceback."""
    from squeal import cli as cli_mod
    from squeal.errors import ConvergenceError

    def stuck(*_a, **_k):
        raise ConvergenceError("curving did not converge after 60 iterations (residual 1.0e-03): test")

    monkeypatch.setattr(cli_mod, "_study", stuck)
    code, _, err = _main(monkeypatch, capsys, "reproduce", "--no-progress")
    assert code == 2 and err.count("\n") == 1 and "did not converge" in err and "Traceback" not in err
    code, _, err = _main(monkeypatch, capsys, "reproduce", "--runs", "0")
    assert code == 2 and "--runs" in err and "Traceback" not in err

    def interrupted(*_a, **_k):
        raise KeyboardInterrupt

    monkeypatch.setattr(cli_mod, "_study", interrupted)
    code, _, err = _main(monkeypatch, capsys, "reproduce")
    assert code == 130 and err.strip() in ("interrupted", "aborted")  # click reports Ctrl-C as an abort


def test_cli_geometry_command(monkeypatch, capsys):
    """`squeal geometry` prints the rigid S1002/60E1 table over the requested shifts (both wheels,
    centred wheelset in the middle row); a bad step is one line and exit 2."""
    r = CliRunner().invoke(cli, ["geometry", "--min-shift", "-0.002", "--max-shift", "0.002", "--step", "0.002"])
    assert r.exit_code == 0, r.output
    assert "lateral_shift" in r.output and "contact_angle" in r.output
    assert r.output.count("left") >= 3 and r.output.count("right") >= 3
    code, _, err = _main(monkeypatch, capsys, "geometry", "--step", "0")
    assert code == 2 and "Invalid value for '--step'" in err and "Traceback" not in err  # click's usage error


def test_cli_reproduce_prints_a_verdict_per_case(tmp_path, monkeypatch):
    """The console has one verdict line per case (probability with its interval); Table 3 and
    the summary are in the files, named once (issue 28)."""
    monkeypatch.setenv("SQUEAL_CACHE", str(tmp_path / "cache"))
    r = CliRunner().invoke(cli, ["reproduce", "--paper-inputs", "--runs", "2", "--no-progress", "--no-figures",
                                 "--time-domain", "0", "--out", str(tmp_path / "o")])
    assert r.exit_code == 0, r.output
    for c in ("Case 1", "Case 2", "Case 3"):
        assert any(ln.startswith(f"{c}:") and "P = " in ln for ln in r.output.splitlines()), r.output
    assert "table3.parquet" in r.output
    assert (tmp_path / "o" / "summary.parquet").is_file() and not list((tmp_path / "o").glob("*.png"))
