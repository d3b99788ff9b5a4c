"""squeal.wheel: axisymmetric FE wheel modes through the Python API.

References: the paper's Table 1 (Alfi et al., X60 wheel, ANSYS) within 5 % for the built-in
``x60`` wheel (its cross-section is not published; ours is a plausible one, docs/wheelfe.md);
the classical thin-ring in-plane bending formula (Blevins 1979, Table 9-2) within 1 %. The
full validation (plate, ring out-of-plane, normalisation, convergence) is in the Rust tests
of crates/wheelfe.
"""

import math
import sys
import threading
from dataclasses import asdict

import numpy as np
import polars as pl
import pytest
from pins import PINS, check

from squeal import InputError, wheel

README_TABLE1 = {"x60.5R": 4582, "x60.7A": 5097, "x60.6R": 5458, "x60.8A": 6171, "x60.7R": 6385, "x60.9A": 7244}
TABLE1 = [((5, "radial"), 4708.0), ((7, "axial"), 5013.0), ((6, "radial"), 5468.0),
          ((8, "axial"), 6063.0), ((7, "radial"), 6293.0), ((9, "axial"), 7114.0)]


@pytest.fixture(scope="module")
def x60_table() -> wheel.ModalTable:
    return wheel.wheel_modes(wheel.default_wheel("x60"), harmonics=range(0, 10), f_max=7500.0)


def ring(n_sides: int = 48, big_r: float = 0.4, a: float = 0.01) -> np.ndarray:
    t = np.linspace(0.0, 2 * np.pi, n_sides + 1)
    pts = np.column_stack([big_r + a * np.cos(t), a * np.sin(t)])
    pts[-1] = pts[0]
    return pts


def test_x60_matches_paper_table_1(x60_table: wheel.ModalTable) -> None:
    fr = x60_table.frequencies
    for (n, kind), paper in TABLE1:
        sel = fr.filter((pl.col("n") == n) & (pl.col("type") == kind) & (pl.col("family") == "cos"))
        if kind == "axial":
            sel = sel.filter(pl.col("nodal_circles") == 0)
        f = sel["frequency"][0]
        assert abs(f / paper - 1) < 0.05, (n, kind, f, paper)  # calibration: measured ≤ 2.7 %
        name = f"x60.{n}{kind[0].upper()}"
        check(name, f)  # regression pin of the README's table (printed to 1 Hz)
        assert round(PINS[name].value) == README_TABLE1[name]


def test_frequencies_frame_and_families(x60_table: wheel.ModalTable) -> None:
    fr = x60_table.frequencies
    for col in ("n", "frequency", "type", "nodal_circles", "family", "damping"):
        assert col in fr.columns
    assert fr["frequency"].is_sorted()
    assert (fr["frequency"] < 7500.0).all()
    # n = 0 axisymmetric only; for n >= 1 each frequency appears once per family.
    assert set(fr.filter(pl.col("n") == 0)["family"]) == {"axisymmetric"}
    for n in range(1, 10):
        sub = fr.filter(pl.col("n") == n)
        assert sub.filter(pl.col("family") == "cos").height == sub.filter(pl.col("family") == "sin").height
    # Damping: the paper's 1e-4 for n >= 2, the stated default for n = 0, 1.
    assert (fr.filter(pl.col("n") >= 2)["damping"] == 1e-4).all()
    assert (fr.filter(pl.col("n") <= 1)["damping"] == wheel.DAMPING_LOW_ORDER).all()
    # At θ = 0 a cos mode has no circumferential motion (u_x) and turns only about x; a sin
    # mode moves only circumferentially and turns about y and z.
    s = x60_table.shapes
    cos = (fr["family"] == "cos").to_numpy()
    sin = (fr["family"] == "sin").to_numpy()
    assert np.all(s[cos][:, :, [0, 4, 5]] == 0.0)
    assert np.all(s[sin][:, :, [1, 2, 3]] == 0.0)
    assert x60_table.points.height == 17 and x60_table.nearest_point(0.0) == 8


def test_table_cache_round_trip(x60_table: wheel.ModalTable, tmp_path) -> None:
    p = x60_table.write(tmp_path / "x60.csv")
    back = wheel.read_modal_table(p)
    assert back.frequencies.equals(x60_table.frequencies)
    assert np.array_equal(back.shapes, x60_table.shapes)
    assert back.points.equals(x60_table.points)
    text = p.read_text().splitlines()
    text[5] = text[5].replace("cos", "tan", 1) if "cos" in text[5] else text[5].replace(",", ";", 1)
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join(text) + "\n")
    with pytest.raises(InputError, match="bad.csv, line 6"):
        wheel.read_modal_table(bad)


def test_documented_csv_header_is_the_written_one(x60_table: wheel.ModalTable, tmp_path) -> None:
    """docs/wheelfe.md and docs/stability.md show the header the code writes."""
    from pathlib import Path

    written = [ln for ln in x60_table.write(tmp_path / "x.csv").read_text().splitlines() if not ln.startswith("#")][0]
    docs = Path(__file__).resolve().parents[1] / "docs"
    for name in ("wheelfe.md", "stability.md"):
        assert written in (docs / name).read_text(), name


def test_free_ring_in_plane_bending() -> None:
    # Blevins Table 9-2: ω² = (EI/ρAR⁴) n²(n²−1)²/(n²+1); R/a = 40 so thin-ring theory holds
    # to ~0.3 % for n ≤ 4 (see crates/wheelfe/tests/ring.rs); tolerance 1 %.
    big_r, a, e, rho = 0.4, 0.01, 2.1e11, 7850.0
    t = wheel.axisymmetric_modes(ring(), harmonics=[2, 3, 4], f_max=400.0, mesh_size=0.005, rim_radius=0.0)
    base = e * (math.pi * a**4 / 4) / (rho * math.pi * a * a * big_r**4)
    fr = t.frequencies
    for n in (2, 3, 4):
        ref = math.sqrt(base * n * n * (n * n - 1) ** 2 / (n * n + 1)) / (2 * math.pi)
        f = fr.filter((pl.col("n") == n) & (pl.col("type") == "radial"))["frequency"][0]
        assert abs(f / ref - 1) < 0.01, (n, f, ref)


def test_mesh_is_checked() -> None:
    nodes, elements, min_angle = wheel.mesh(wheel.default_wheel("x60").outline(), 0.01)
    assert elements.shape[1] == 6 and nodes.shape[1] == 2
    assert min_angle >= 19.5


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"outline": [[0.1, 0.0], [0.2, 0.1], [0.2, 0.0], [0.1, 0.1], [0.1, 0.0]]}, "outline"),  # bow-tie
        ({"outline": [[0.1, 0.0], [0.2, 0.0], [0.2, 0.1], [0.1, 0.1]]}, "outline"),  # open
        ({"outline": [[-0.1, 0.0], [0.2, 0.0], [0.2, 0.1], [-0.1, 0.0]]}, "outline"),  # r < 0
        ({"outline": [[0.1, 0.0], [0.2]]}, "outline"),
        ({"youngs_modulus": -1.0}, "youngs_modulus"),
        ({"density": 0.0}, "density"),
        ({"poisson": 0.5}, "poisson"),
        ({"harmonics": [-1]}, "harmonics"),
        ({"f_max": float("nan")}, "f_max"),
        ({"fixed_radius": 0.05}, "fixed_radius"),
        ({"mesh_size": 0.0}, "mesh_size"),
    ],
)
def test_bad_input_raises_input_error(kwargs: dict, name: str) -> None:
    args = {"outline": [[0.1, 0.0], [0.2, 0.0], [0.2, 0.02], [0.1, 0.02], [0.1, 0.0]], "harmonics": [2]}
    args.update(kwargs)
    outline = args.pop("outline")
    with pytest.raises(InputError, match=f"`{name}`"):
        wheel.axisymmetric_modes(outline, **args)


def test_bad_geometry_and_names() -> None:
    with pytest.raises(InputError, match="`name`"):
        wheel.default_wheel("x2000")
    g = wheel.default_wheel("x60").replace(hub_radius=0.05)
    with pytest.raises(InputError, match="`hub_radius`"):
        wheel.wheel_modes(g)


def test_mobility_plot(x60_table: wheel.ModalTable, tmp_path) -> None:
    mob = wheel.point_mobility(x60_table, [1000.0, 5013.0])
    assert mob.columns == ["frequency", "axial_real", "axial_imag", "axial_magnitude",
                           "radial_real", "radial_imag", "radial_magnitude"]
    assert all(dt == pl.Float64 for dt in mob.dtypes)  # not Python objects: parquet and .abs() work
    mob.write_parquet(tmp_path / "mobility.parquet")
    np.testing.assert_allclose(mob["axial_magnitude"], np.hypot(mob["axial_real"], mob["axial_imag"]), rtol=1e-12)
    p = wheel.plot_mobility(x60_table, tmp_path / "mobility.png", f_max=7500.0)
    assert p.stat().st_size > 20_000


def _other_thread_ran_during(call) -> bool:
    """Whether a second Python thread completed a fixed amount of Python work while ``call``
    ran in another thread, with ``call``'s completion as the only synchronisation (no clock).

    The switch interval is raised to 1000 s for the duration, so that no thread is ever forced
    off the GIL: the worker, woken when the call is about to start, can run only if ``call``
    releases the GIL, and otherwise waits until the caller has recorded the outcome."""
    started, finished, seen = threading.Event(), threading.Event(), []

    def work() -> None:
        started.wait()
        total = 0
        for k in range(20_000):  # a fixed amount of pure-Python work
            total += k * k
        finished.set()

    def caller() -> None:
        started.set()
        call()
        seen.append(finished.is_set())

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        threads = [threading.Thread(target=work), threading.Thread(target=caller)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        sys.setswitchinterval(old)
    return seen == [True]


def test_gil_is_released() -> None:
    """The FE solve (the native call itself, several hundred ms) releases the GIL: another
    thread's Python work completes while it runs. The harness's own check: a C call that holds
    the GIL (the builtin ``sum`` over 1e7 integers) lets no Python thread run meanwhile."""
    from squeal import _squeal

    g = asdict(wheel.default_wheel("x60"))
    assert _other_thread_ran_during(
        lambda: _squeal.wheel_geometry_modes(g, 2.1e11, 0.3, 7850.0, [6, 7], 7000.0, None, 1e-4, 1e-3))
    assert not _other_thread_ran_during(lambda: sum(range(10_000_000)))


@pytest.fixture(scope="module")
def x60_both() -> tuple[wheel.ModalTable, wheel.ModalTable]:
    g = wheel.default_wheel("x60")
    return (wheel.wheel_modes(g, harmonics=range(0, 4), f_max=5000.0, boundary="clamped_bore"),
            wheel.wheel_modes(g, harmonics=range(0, 4), f_max=5000.0))


def test_wheelset_is_the_default_and_leaves_n_ge_2_alone(x60_both, tmp_path) -> None:
    """n >= 2 are the clamped wheel's bit for bit (the same solve); n = 0, 1 come from the
    wheelset (docs/wheelfe.md): the wheel's first torsion and axial modes with the axle,
    each mode symmetric (+1) or antisymmetric (-1) at the other wheel; the table round-trips."""
    clamped, ws = x60_both
    assert clamped.other_wheel is None
    for n in (2, 3):
        a = clamped.frequencies.filter(pl.col("n") == n)
        b = ws.frequencies.filter(pl.col("n") == n)
        assert a.drop("mode").equals(b.drop("mode"))
        assert np.array_equal(clamped.shapes[a["mode"].to_numpy()], ws.shapes[b["mode"].to_numpy()])
    ow = ws.other_wheel
    low = (ws.frequencies["n"] <= 1).to_numpy()
    assert set(ow[low]) == {-1.0, 1.0} and np.all(ow[~low] == 0.0)
    # twice as many n <= 1 modes below 5 kHz as the clamped wheel, more with the axle's own
    assert low.sum() > 2 * (clamped.frequencies["n"] <= 1).sum()
    back = wheel.read_modal_table(ws.write(tmp_path / "ws.csv"))
    assert np.array_equal(back.other_wheel, ow) and np.array_equal(back.shapes, ws.shapes)
    with pytest.raises(InputError, match="boundary"):
        wheel.wheel_modes(wheel.default_wheel("x60"), boundary="pinned")


def test_case_key_wheel_boundary() -> None:
    from squeal import case

    text = case.example_text()
    assert 'boundary = "wheelset"' in text and case.paper_study().wheel_boundary == "wheelset"
    s = case.parse(text.replace('boundary = "wheelset"', 'boundary = "clamped_bore"'))
    assert s.wheel_boundary == "clamped_bore"
    with pytest.raises(InputError, match="wheel.boundary"):
        case.parse(text.replace('boundary = "wheelset"', 'boundary = "free"'))


def test_mode_cache_survives_a_rebuild_not_an_input_change(tmp_path, monkeypatch) -> None:
    """The cache key is the FE's inputs and `WHEELFE_VERSION`, not the module's file time:
    touching the compiled module keeps the cached modes, a changed boundary or band does not."""
    import functools
    import os
    from dataclasses import replace

    from squeal import _squeal, case, study

    monkeypatch.setenv("SQUEAL_CACHE", str(tmp_path))
    calls = []
    fe = wheel.wheel_modes

    @functools.wraps(fe)
    def counted(geometry, **kw):
        calls.append(kw)
        return fe(geometry, **{**kw, "harmonics": range(0, 2), "f_max": 1000.0})

    monkeypatch.setattr(wheel, "wheel_modes", counted)
    s = case.paper_study()
    first = study.modal_table(s)
    assert len(calls) == 1
    st = os.stat(_squeal.__file__)
    os.utime(_squeal.__file__, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    try:
        assert study.modal_table(s) == first and len(calls) == 1
    finally:
        os.utime(_squeal.__file__, ns=(st.st_atime_ns, st.st_mtime_ns))
    other = study.modal_table(replace(s, wheel_boundary="clamped_bore"))
    assert other != first and len(calls) == 2 and calls[1]["boundary"] == "clamped_bore"
    g = wheel.default_wheel("x60")
    key = study.wheel_cache_key(g, 12000.0, "wheelset")
    assert key != study.wheel_cache_key(g, 12500.0, "wheelset")
    assert key != study.wheel_cache_key(g.replace(web_thickness_rim=0.033), 12000.0, "wheelset")
