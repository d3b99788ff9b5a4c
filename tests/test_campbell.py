"""squeal.wheel.campbell: the spinning-body Campbell diagram (docs/wheelfe.md)."""

from __future__ import annotations

import math

import numpy as np
import polars as pl
import pytest
from pins import within

from squeal import InputError, wheel


def ring(big_r: float = 0.4, a: float = 0.01, k: int = 48) -> np.ndarray:
    t = 2 * np.pi * (np.arange(k + 1) % k) / k
    return np.column_stack([big_r + a * np.cos(t), a * np.sin(t)])


@pytest.fixture(scope="module")
def spun_ring() -> pl.DataFrame:
    return wheel.campbell(ring(), [0.0, 1.0, 20.0], harmonics=[0, 2, 3], f_max=300.0, mesh_size=0.005,
                          rim_radius=0.0, centrifugal=False)


def test_columns_and_standing_n0(spun_ring: pl.DataFrame) -> None:
    assert spun_ring.columns == ["rotation_speed", "n", "type", "nodal_circles", "wave", "frequency_rotating",
                                 "frequency_stationary"]
    n0 = spun_ring.filter(pl.col("n") == 0)
    assert set(n0["wave"]) == {"standing"}
    assert (n0["frequency_rotating"] == n0["frequency_stationary"]).all()
    assert set(spun_ring.filter(pl.col("n") > 0)["wave"]) == {"forward", "backward"}


def test_rest_is_the_stationary_modes(spun_ring: pl.DataFrame) -> None:
    t = wheel.axisymmetric_modes(ring(), harmonics=[2, 3], f_max=300.0, mesh_size=0.005, rim_radius=0.0)
    still = spun_ring.filter((pl.col("rotation_speed") == 0) & (pl.col("n") > 0))
    ours = np.sort(still["frequency_rotating"].to_numpy())
    ref = np.sort(t.frequencies["frequency"].to_numpy())  # cos and sin members: each twice
    np.testing.assert_allclose(ours, ref, rtol=1e-9)
    assert (still["frequency_stationary"] == still["frequency_rotating"]).all()


def test_bryan_split_of_the_in_plane_pairs(spun_ring: pl.DataFrame) -> None:
    # Bryan (1890): rotating-frame split 4nΩ/(n²+1) rad/s for a thin ring; R/a = 40 so the
    # inextensional ring holds to ~0.1 %. Measured −4.75e-4 (n = 2) and −1.48e-3 (n = 3), the
    # ring's finite thickness; tolerances 1.2e-3 and 3.5e-3 (2.5x, 2.4x).
    w = 1.0
    for n, tol in ((2, 1.2e-3), (3, 3.5e-3)):
        f = spun_ring.filter((pl.col("rotation_speed") == w) & (pl.col("n") == n) & (pl.col("type") == "radial"))
        f = np.sort(f["frequency_rotating"].to_numpy())[:2]
        split = 2 * math.pi * (f[1] - f[0])
        within(f"bryan.n{n}", split, 4 * n * w / (n * n + 1), rel=tol)


def test_ground_frame_convention(spun_ring: pl.DataFrame) -> None:
    fast = spun_ring.filter((pl.col("rotation_speed") == 20.0) & (pl.col("n") > 0))
    shift = fast["n"].to_numpy() * 20.0 / (2 * math.pi)
    fr, fs = fast["frequency_rotating"].to_numpy(), fast["frequency_stationary"].to_numpy()
    fwd = (fast["wave"] == "forward").to_numpy()
    np.testing.assert_allclose(fs[fwd], fr[fwd] + shift[fwd], rtol=1e-12)
    np.testing.assert_allclose(fs[~fwd], np.abs(fr[~fwd] - shift[~fwd]), rtol=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"rotation_speeds": [-1.0]}, "rotation_speeds"),
        ({"rotation_speeds": [float("nan")]}, "rotation_speeds"),
        ({"rotation_speeds": []}, "rotation_speeds"),
        ({"rotation_speeds": "fast"}, "rotation_speeds"),
        ({"centrifugal": 1}, "centrifugal"),
        ({"youngs_modulus": 0.0}, "youngs_modulus"),
        ({"poisson": 0.5}, "poisson"),
        ({"harmonics": []}, "harmonics"),
        ({"fixed_radius": 0.05}, "fixed_radius"),
    ],
)
def test_bad_input_raises_input_error(kwargs: dict, name: str) -> None:
    args = {"rotation_speeds": [0.0], "harmonics": [2], "f_max": 2000.0}
    args.update(kwargs)
    outline = [[0.1, 0.0], [0.2, 0.0], [0.2, 0.02], [0.1, 0.02], [0.1, 0.0]]
    with pytest.raises(InputError, match=f"`{name}`"):
        wheel.campbell(outline, args.pop("rotation_speeds"), **args)


def test_figure(spun_ring: pl.DataFrame, tmp_path) -> None:
    from squeal._fig_campbell import campbell_figure

    df = spun_ring.with_columns((pl.col("rotation_speed") * 0.43 * 3.6).alias("speed_kmh"))
    p = tmp_path / "c.png"
    fig = campbell_figure(df, p, wheel="ring")
    assert p.stat().st_size > 10_000 and len(fig.axes) == 2


@pytest.fixture(scope="module")
def x60_rolling(tmp_path_factory):
    g = wheel.default_wheel("x60")
    radius = g.nominal_diameter / 2
    omega = 86.0 / 3.6 / radius
    path = tmp_path_factory.mktemp("x60") / "x60.csv"
    wheel.wheel_modes(g, harmonics=[0, 2, 3], f_max=2500.0).write(path)
    camp = wheel.campbell(g.outline(), [omega], harmonics=[0, 2, 3], f_max=2500.0, fixed_radius=g.bore_radius,
                          mesh_size=0.008, rim_radius=radius - g.rim_thickness)
    return path, omega, camp


def test_table_carries_the_rotating_terms_and_the_rolling_wheel_peaks_follow_campbell(x60_rolling) -> None:
    # The mobility of the x60 wheel rolling at 86 km/h (modal table of squeal.wheel, gyroscopic
    # model, the default with the table's rotating terms) peaks where the Campbell diagram puts
    # the (3,0) waves seen from the contact; the first-order model (f ± nΩ/2π) misses them by the
    # rotating-frame split (~1 Hz, ten half-bandwidths). Grid 2 mHz; peak within 5 mHz.
    from squeal.stability import WheelModes

    path, omega, camp = x60_rolling
    table = wheel.read_modal_table(path)
    assert table._raw["rotation"], "the table lost its rotating terms"
    gyro = WheelModes.from_table(path, 0.0)
    first = WheelModes.from_table(path, 0.0, rotation_model="first_order")
    assert (gyro.rotation_model, first.rotation_model) == ("gyroscopic", "first_order")
    waves = camp.filter((pl.col("n") == 3) & (pl.col("type") == "axial") & (pl.col("nodal_circles") == 0))
    assert waves.height == 2
    for fs in waves["frequency_stationary"]:
        f = np.arange(fs - 0.5, fs + 0.5, 0.002)
        y = np.abs(gyro.mobility(f, rotation=omega)[:, 1, 1])
        assert abs(f[np.argmax(y)] - fs) < 0.005, (fs, f[np.argmax(y)])
        # the first-order waves f0 ± 3Ω/2π are measurably elsewhere (> 0.3 Hz = 60 tolerances)
        f0 = table.frequencies.filter((pl.col("n") == 3) & (pl.col("type") == "axial")
                                      & (pl.col("nodal_circles") == 0))["frequency"][0]
        assert min(abs(fs - (f0 + k * 3 * omega / (2 * math.pi))) for k in (-1, 1)) > 0.3
        y1 = np.abs(first.mobility(f, rotation=omega)[:, 1, 1])
        assert abs(f[np.argmax(y1)] - fs) > 0.1
    with pytest.raises(InputError, match="`rotation_model`"):
        WheelModes.from_table(path, 0.0, rotation_model="second_order")
