"""squeal.stability: closed forms through the Python API, input validation, Monte Carlo."""

import math

import numpy as np
import polars as pl
import pytest
from pins import within

import squeal
from squeal import stability as st

TAU = 2 * math.pi


def lateral_contact(slope, n=7e4, v=16.7, kn=1.2e9, f0y=0.35):
    j = np.zeros((3, 3))
    j[1, 1] = slope
    return st.LinearContact(n, v, kn, j, [0.0, f0y, 0.0])


# --- rail ------------------------------------------------------------------------------


def free(p: st.BeamParameters) -> st.BeamParameters:
    from dataclasses import replace

    return replace(p, pad_stiffness=0.0, sleeper_mass=0.0, ballast_stiffness=0.0)


def test_free_euler_bernoulli_rail_closed_form():
    """Y = (1 − i)/(4 m c_B), c_B = (EI/m)^{1/4} √ω: exact, round-off tolerance 1e-12."""
    v, l = free(st.BeamParameters.uic60_vertical()), free(st.BeamParameters.uic60_lateral())
    rail = st.EulerBernoulliRail(v, l)
    f = np.array([100.0, 1000.0, 8000.0])
    y = rail.mobility(f)
    assert y.shape == (3, 4, 4) and y.dtype == complex
    for p, k in ((v, 2), (l, 1)):
        m = p.density * p.area
        cb = (p.young * p.inertia / m) ** 0.25 * np.sqrt(TAU * f)
        np.testing.assert_allclose(y[:, k, k], (1 - 1j) / (4 * m * cb), rtol=1e-12)
    assert np.all(y[:, 0, 0] == 0) and np.all(y[:, 3, 3] == 0)


def test_timoshenko_track_resonance():
    """Vertical receptance peaks at the root of ρAω² = s(ω) (rail on pads against the sleeper
    mass) — within 0.5 % on a 0.5 Hz grid with loss factors reduced to 1 %."""
    from dataclasses import replace

    v = replace(st.BeamParameters.uic60_vertical(), pad_loss=0.01, ballast_loss=0.01)
    rail = st.TimoshenkoRail(v, st.BeamParameters.uic60_lateral())
    f = np.arange(300.0, 1000.0, 0.5)
    peak = f[np.argmax(np.abs(rail.mobility(f)[:, 2, 2]))]
    w = TAU * f
    q = v.density * v.area * w**2 - v.pad_stiffness * (v.ballast_stiffness - v.sleeper_mass * w**2) / (
        v.pad_stiffness + v.ballast_stiffness - v.sleeper_mass * w**2)
    root = f[np.argmin(np.abs(q))]
    assert abs(peak - root) < 5e-3 * root


def test_table_rail_and_contact_angle():
    """A table rail interpolates linearly; the contact angle mixes y and z as cos²/sin²."""
    f = np.array([10.0, 20000.0])
    vals = np.zeros((2, 4, 4), complex)
    vals[:, 1, 1] = [1e-6, 3e-6]
    vals[:, 2, 2] = [2e-6j, 2e-6j]
    t = st.TableRail(f, vals)
    d = 0.2
    y = t.mobility([10005.0], contact_angle=d)[0]
    yl = 1e-6 + 2e-6 * (10005.0 - 10.0) / (20000.0 - 10.0)
    assert y[2, 2] == pytest.approx(math.sin(d) ** 2 * yl + math.cos(d) ** 2 * 2e-6j, rel=1e-12)


# --- analysis --------------------------------------------------------------------------


@pytest.mark.parametrize("factor", [0.95, 1.05])
def test_single_mode_falling_friction_threshold(factor):
    """Unstable exactly when N·|∂μ/∂γ|·ψ²/V > 2ζω (derivation: crates/stability/tests/
    nyquist_poles.rs); Nyquist and exact poles agree, crossing at ω_r with margin = ratio
    (measured: frequency 1.25e-11, margin 7.2e-10 relative; tolerances 4e-11 and 2e-9, ≤ 3.2×)."""
    fr, zeta, psi, n, v = 3000.0, 1e-4, 0.15, 7e4, 16.7
    s = factor * 2 * zeta * TAU * fr * v / (n * psi**2)
    w = st.WheelModes([fr], [zeta], [[0.0, psi, 0.0, 0.0]], nodal_diameters=[4], mode_type=["axial"])
    c = lateral_contact(s)
    ny = st.analyse(w, c)
    po = st.analyse(w, c, method="poles")
    assert set(["frequency", "margin", "mechanism", "mode"]) <= set(ny.columns)
    assert set(["frequency", "growth_rate"]) <= set(po.columns)
    if factor > 1:
        assert ny.height == 1 and po.height == 1
        r = ny.row(0, named=True)
        within("threshold.single_mode_frequency", r["frequency"], fr, rel=4e-11)
        within("threshold.single_mode_margin", r["margin"], factor, rel=2e-9)
        assert r["mechanism"] == "falling_friction" and r["nodal_diameters"] == 4 and r["mode_type"] == "axial"
        within("threshold.single_mode_pole", po["frequency"][0], fr, rel=4e-11)
    else:
        assert ny.height == 0 and po.height == 0


def test_two_contacts_match_exact_poles():
    """Two contacts on one wheel (8×8 open loop, cross mobilities through the shared modes):
    onset found by bisection on the exact poles, then Nyquist stable at 0.97× and finding the
    unstable pole at 1.03× the critical friction slope (frequency: measured 3.1e-9 relative,
    tolerance 9e-9, 2.9×)."""
    rng = np.random.default_rng(3)
    fr = np.array([900.0, 1700.0, 2600.0])
    w = st.WheelModes(fr, [1e-4] * 3, rng.uniform(-0.3, 0.3, (3, 2, 4)))

    def contacts(alpha):
        return [lateral_contact(20.0 * alpha, kn=5e8), lateral_contact(-5.0 * alpha, n=2e4, kn=2e8, f0y=-0.3)]

    def n_poles(alpha):
        return st.analyse(w, contacts(alpha), method="poles").height

    assert n_poles(0.0) == 0 and n_poles(1.0) > 0
    lo, hi = 0.0, 1.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if n_poles(mid) else (mid, hi)
    assert st.analyse(w, contacts(0.97 * hi), contact_angle=[0.0, 0.6]).height == 0
    ny = st.analyse(w, contacts(1.03 * hi), contact_angle=[0.0, 0.6])
    po = st.analyse(w, contacts(1.03 * hi), method="poles")
    assert ny.height == po.height > 0
    for f in ny["frequency"]:
        k = int(np.argmin(np.abs(po["frequency"].to_numpy() - f)))
        within("poles.two_contacts_frequency", f, po["frequency"][k], rel=9e-9)
    # One contact given for a two-contact wheel is an input error.
    with pytest.raises(squeal.InputError, match="contact"):
        st.analyse(w, contacts(1.0)[0])


def test_nyquist_reports_the_exact_closed_loop_pole():
    """Issue 12: both methods return ``frequency``, ``growth_rate`` and ``crossing_frequency``;
    well past the onset (3× the critical slope, two contacts) the Nyquist route's closed-loop
    frequency and growth rate are the exact poles' (measured here 9.2e-9 and 9.8e-8 relative;
    tolerances 3e-8 and 3e-7, ≈ 3×), the crossing is where the locus crossed."""
    rng = np.random.default_rng(3)
    w = st.WheelModes(np.array([900.0, 1700.0, 2600.0]), [1e-4] * 3, rng.uniform(-0.3, 0.3, (3, 2, 4)))

    def contacts(alpha):
        return [lateral_contact(20.0 * alpha, kn=5e8), lateral_contact(-5.0 * alpha, n=2e4, kn=2e8, f0y=-0.3)]

    lo, hi = 0.0, 1.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if st.analyse(w, contacts(mid), method="poles").height else (mid, hi)
    ny = st.analyse(w, contacts(3.0 * hi))
    po = st.analyse(w, contacts(3.0 * hi), method="poles")
    for df in (ny, po):
        assert {"frequency", "growth_rate", "crossing_frequency"} <= set(df.columns)
    assert po["crossing_frequency"].is_nan().all()
    assert ny.height == po.height > 0
    for row in ny.iter_rows(named=True):
        k = int(np.argmin(np.abs(po["frequency"].to_numpy() - row["frequency"])))
        within("poles.nyquist_frequency", row["frequency"], po["frequency"][k], rel=3e-8)
        within("poles.nyquist_growth", row["growth_rate"], po["growth_rate"][k], rel=3e-7)
        assert row["crossing_frequency"] > 0 and row["margin"] > 1


def test_no_friction_stable_on_timoshenko_rail():
    rng = np.random.default_rng(5)
    w = st.WheelModes(rng.uniform(100, 9000, 30), [1e-4] * 30, rng.uniform(-0.3, 0.3, (30, 4)))
    c = st.LinearContact(7e4, 16.7, 1.2e9, np.zeros((3, 3)), np.zeros(3))
    assert st.analyse(w, c, rail=st.TimoshenkoRail()).height == 0
    assert st.crossings(w, c, rail=st.TimoshenkoRail()).filter(pl.col("downward")).height == \
        st.crossings(w, c, rail=st.TimoshenkoRail()).filter(~pl.col("downward")).height


def sliding_jacobian(xi, eta, mu0=0.35, lam=0.65, kap=0.009):
    """∂(F/N)/∂(ξ, η) of the isotropic fully sliding law F/N = −μ(γ)γ̂ with the paper's
    eq. (1): −(μ/γ)(I − γ̂γ̂ᵀ) − μ'(γ)γ̂γ̂ᵀ, in the 3×3 (ξ, η, φ) layout."""
    g = math.hypot(xi, eta)
    e = math.exp(-kap / g)
    mu, dmu = mu0 * (1 - lam * e), -mu0 * lam * e * kap / g**2
    u = np.array([xi, eta]) / g
    j = np.zeros((3, 3))
    j[:2, :2] = -(mu / g) * (np.eye(2) - np.outer(u, u)) - dmu * np.outer(u, u)
    return j


def test_directions_leave_out_longitudinal_coupling():
    """A cos/sin pair (lateral / longitudinal members, equal frequency) under an isotropic
    falling-friction law: unstable along the creep direction with all four directions,
    stable without the longitudinal one, which equals a wheel with no longitudinal motion
    (the closed form is in crates/stability/tests/degenerate_pair.rs)."""
    j = sliding_jacobian(0.0058, 0.0074)
    c = st.LinearContact(36.7e3, 23.9, 1e9, j, [-0.2, -0.25, 0.0])
    pair = lambda b: st.WheelModes([1121.0] * 2, [6e-4] * 2, [[b, 0, 0, 0], [0, 0.12, 0, 0]])  # noqa: E731
    full = st.analyse(pair(0.07), c)
    assert full.height == 1 and full["mechanism"][0] == "falling_friction"
    assert st.analyse(pair(0.07), c, method="poles").height == 1
    paper = st.analyse(pair(0.07), c, directions=st.PAPER_DIRECTIONS)
    assert paper.height == 0
    assert st.analyse(pair(0.07), c, method="poles", directions=st.PAPER_DIRECTIONS).height == 0
    assert st.analyse(pair(0.0), c).height == 0
    for bad in (["vertical"], "lateral", ["lateral", "lateral"], []):
        with pytest.raises(squeal.InputError, match="directions"):
            st.analyse(pair(0.07), c, directions=bad)


def test_rotation_splits_the_aligned_pair():
    """The same pair on a wheel turning at 86 km/h over r = 0.43 m (nΩ = 167 rad/s against a
    growth rate of ~60 1/s at rest): each travelling wave sees only the members' mean
    feedback, so the aligned-pair instability goes, in the Nyquist sweep and in the exact
    poles alike (closed forms of the split in crates/stability/tests/rotation.rs)."""
    j = sliding_jacobian(0.0058, 0.0074)
    c = st.LinearContact(36.7e3, 23.9, 1e9, j, [0.0, 0.0, 0.0])
    w = st.WheelModes([1121.0] * 2, [6e-4] * 2, [[0, 0.12, 0, 0], [0.07, 0, 0, 0]], pairs=[(0, 1, 3)])
    omega = 86 / 3.6 / 0.43
    assert st.analyse(w, c).height == 1 and st.analyse(w, c, method="poles").height == 1
    assert st.analyse(w, c, rotation=omega).height == 0
    assert st.analyse(w, c, rotation=omega, method="poles").height == 0
    # Rotation needs the pairs; the Monte Carlo also the rolling radius.
    bare = st.WheelModes([1121.0] * 2, [6e-4] * 2, [[0, 0.12, 0, 0], [0.07, 0, 0, 0]])
    with pytest.raises(squeal.InputError, match="rotation"):
        st.analyse(bare, c, rotation=omega)
    with pytest.raises(squeal.InputError, match="pairs"):
        st.analyse(st.WheelModes([1121.0] * 2, [6e-4] * 2, [[0, 0.12, 0, 0], [0.07, 0, 0, 0]], pairs=[(0, 5, 3)]), c)
    with pytest.raises(squeal.InputError, match="rotation"):
        st.monte_carlo(w, falling_law, CASE1, runs=1, progress=False, rotation=True)


def test_wheel_mobility_closed_forms():
    """At rest the point mobility at resonance is ψ²/(2ζω) (real); turning at Ω the pair's peak
    halves and moves to ω ∓ nΩ (within 1 %: the other wave adds ζω/(2nΩ))."""
    f, z, a = 1121.0, 1e-4, 0.12
    w = st.WheelModes([f] * 2, [z] * 2, [[0, a, 0, 0], [0.07, 0, 0, 0]], pairs=[(0, 1, 3)])
    wn = 2 * np.pi * f
    y = w.mobility([f])[0]
    assert abs(y[1, 1] - a * a / (2 * z * wn)) < 1e-9 * abs(y[1, 1])
    omega = 55.0
    for x in (wn - 3 * omega, wn + 3 * omega):
        y = w.mobility([x / (2 * np.pi)], rotation=omega)[0]
        assert abs(abs(y[1, 1]) - a * a * x / (4 * z * wn**2)) < 1e-2 * abs(y[1, 1])
    with pytest.raises(squeal.InputError, match="frequency"):
        w.mobility([0.0])


def test_modal_rail_nyquist_matches_poles():
    """A wheel on a modal rail at a contact angle: onset of instability by bisection on the
    exact poles (rail modes in the state space), then Nyquist (rail mobility rotated into the
    contact frame) stable at 0.97× and finding the unstable pole (2 %) at 1.03×."""
    rng = np.random.default_rng(11)
    w = st.WheelModes([900.0, 2100.0], [3e-4, 3e-4], rng.uniform(-0.3, 0.3, (2, 4)))
    rail = st.ModalRail([600.0, 1500.0], [1e-2, 5e-3], rng.uniform(-0.3, 0.3, (2, 4)))
    j0 = rng.uniform(-1, 1, (3, 3))

    def c(alpha):
        return st.LinearContact(7e4, 16.7, 5e8, alpha * j0, [0.0, 0.2, 0.0])

    def n_poles(alpha):
        return st.analyse(w, c(alpha), rail=rail, method="poles", contact_angle=0.4).height

    assert n_poles(0.0) == 0 and n_poles(100.0) > 0
    lo, hi = 0.0, 100.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if n_poles(mid) else (mid, hi)
    assert st.analyse(w, c(0.97 * hi), rail=rail, contact_angle=0.4).height == 0
    ny = st.analyse(w, c(1.03 * hi), rail=rail, contact_angle=0.4)
    po = st.analyse(w, c(1.03 * hi), rail=rail, method="poles", contact_angle=0.4)
    assert ny.height == po.height > 0
    for f in ny["frequency"]:
        assert np.min(np.abs(po["frequency"].to_numpy() - f) / f) < 0.02
    with pytest.raises(squeal.InputError, match="shapes"):
        st.ModalRail([600.0], [1e-2], [[0.1, 0.2, 0.3]])


def test_bad_input():
    good = dict(frequency=[1000.0], damping=[1e-4], shapes=[[0, 0.1, 0, 0]])
    for bad, name in (
        (dict(shapes=[[0, 0.1, 0]]), "shapes"),
        (dict(damping=[-1e-4]), "damping"),
        (dict(damping=[1e-4, 1e-4]), "damping"),
        (dict(frequency=[float("nan")]), "frequency"),
        (dict(shapes=[[0, float("nan"), 0, 0]]), "shapes"),
    ):
        with pytest.raises(squeal.InputError, match=name):
            st.WheelModes(**{**good, **bad})
    w = st.WheelModes(**good)
    c = lateral_contact(1.0)
    with pytest.raises(squeal.InputError, match="f_min"):
        st.analyse(w, c, f_min=5000.0, f_max=100.0)
    with pytest.raises(squeal.InputError, match="speed"):
        st.LinearContact(7e4, 0.0, 1e9, np.zeros((3, 3)), np.zeros(3))
    with pytest.raises(squeal.InputError, match="method"):
        st.analyse(w, c, method="bode")
    with pytest.raises(squeal.InputError, match="rail"):
        st.analyse(w, c, rail=st.TimoshenkoRail(), method="poles")
    with pytest.raises(squeal.InputError):
        st.TimoshenkoRail().mobility([-1.0])
    assert issubclass(squeal.InputError, ValueError)


# --- Monte Carlo -----------------------------------------------------------------------

MU0, ETA_S = 0.35, 0.002


def falling_law(inputs: st.SampledInputs) -> st.LinearContact:
    """f(η) = −μ0 tanh(η/η_s)(1 − λ e^{−κ/η}) and its exact slope (lateral only)."""
    eta, k, lam = inputs.creepage[1], inputs.kappa, inputs.lambda_
    t, e = math.tanh(eta / ETA_S), math.exp(-k / eta)
    g, dg = 1 - lam * e, -lam * e * k / eta**2
    slope = -MU0 * ((1 - t * t) / ETA_S * g + t * dg)
    j = np.zeros((3, 3))
    j[1, 1] = slope
    return st.LinearContact(inputs.normal_load, inputs.speed, 1.2e9, j, [0.0, -MU0 * t * g, 0.0])


CASE1 = st.Nominal(69.7e3, 60 / 3.6, 0.007, math.radians(-1.0), (0.0045, 0.0087, -0.0355))


def mc_wheel():
    fr = np.array([450.0, 1200.0, 2500.0, 4900.0])
    return st.WheelModes(fr, [2e-3, 1e-3, 3e-4, 1e-4], np.tile([0.0, 0.02, 0.01, 0.0], (4, 1)))


def test_monte_carlo_reproducible_and_tabular():
    a = st.monte_carlo(mc_wheel(), falling_law, CASE1, runs=10, seed=11, threads=1, progress=False)
    b = st.monte_carlo(mc_wheel(), falling_law, CASE1, runs=10, seed=11, threads=2, progress=False, chunk=3)
    assert a.runs.equals(b.runs) and a.instabilities.equals(b.instabilities)
    assert a.runs.height == 10 and a.runs["error"].null_count() == 10
    assert {"run", "frequency", "margin", "mode", "mechanism"} <= set(a.instabilities.columns)
    # Sampled within Table 4.
    assert a.runs["normal_load"].is_between(0.95 * 69.7e3, 1.05 * 69.7e3).all()
    assert (a.runs["lambda"] == 0.65).all()
    assert a.instabilities.height > 0


def test_monte_carlo_records_failed_runs():
    def picky(i):
        if i.run % 3 == 0:
            raise RuntimeError("no convergence")
        return falling_law(i)

    r = st.monte_carlo(mc_wheel(), picky, CASE1, runs=9, threads=2, progress=False)
    err = r.runs["error"].to_list()
    assert [e is not None for e in err] == [k % 3 == 0 for k in range(9)]
    assert "no convergence" in err[0]
    assert (r.runs.filter(pl.col("error").is_not_null())["n_unstable"] == -1).all()


def test_monte_carlo_bad_input():
    with pytest.raises(squeal.InputError, match="speed"):
        st.monte_carlo(mc_wheel(), falling_law, st.Nominal(7e4, -1.0, 0.007, 0.0, (0, 0.01, 0)), progress=False)
    with pytest.raises(squeal.InputError, match="runs"):
        st.monte_carlo(mc_wheel(), falling_law, CASE1, runs=-1, progress=False)


def _cancelling_at(k, study_ref, calls):
    """A user contact law that records each call's run and cancels the study at run ``k``."""

    def law(i):
        calls.append(i.run)  # list.append is atomic under the GIL
        if i.run == k:
            study_ref[0].cancel()
        return falling_law(i)

    return law


def test_monte_carlo_cancel_one_thread_stops_at_the_run():
    """The cancellation token is checked by every run before it starts. On one thread the runs
    go in index order, so a cancel set inside run 10 leaves exactly runs 0..10 done (chunk 8:
    the second chunk is cut after its third run, no third chunk starts), and each finished run
    is the uncancelled study's. No clock, no signal: the same under any load."""
    calls, ref = [], [None]
    ref[0] = st.MonteCarloStudy(mc_wheel(), _cancelling_at(10, ref, calls), CASE1, threads=1)
    res = ref[0].run(400, chunk=8, progress=False)
    assert sorted(calls) == list(range(11)) and ref[0].python_calls == 11
    assert ref[0].cancelled and res.runs["run"].to_list() == list(range(11))
    full = st.monte_carlo(mc_wheel(), falling_law, CASE1, runs=11, threads=1, progress=False)
    assert res.runs.equals(full.runs) and res.instabilities.equals(full.instabilities)
    # A new run starts with the token clear.
    again = ref[0].run(3, start=20, progress=False)
    assert not ref[0].cancelled and again.runs["run"].to_list() == [20, 21, 22]


@pytest.mark.parametrize("chunk", [4, 8, 32])
def test_monte_carlo_cancel_two_threads_stops_within_the_chunk(chunk):
    """On two threads the runs under way when the token is set still finish, so which runs of
    the current chunk are done depends on the scheduler; what does not: run 10 and every run
    of the earlier chunks are done, nothing past the end of run 10's chunk starts, and each
    finished run (its inputs and instabilities) is the uncancelled study's."""
    calls, ref = [], [None]
    ref[0] = st.MonteCarloStudy(mc_wheel(), _cancelling_at(10, ref, calls), CASE1, threads=2)
    res = ref[0].run(400, chunk=chunk, progress=False)
    end = (10 // chunk + 1) * chunk
    done = res.runs["run"].to_list()
    assert ref[0].cancelled and sorted(calls) == done
    assert set(range(10 // chunk * chunk)) | {10} <= set(done) <= set(range(end))
    full = st.monte_carlo(mc_wheel(), falling_law, CASE1, runs=end, threads=1, progress=False)
    assert res.runs.equals(full.runs.filter(pl.col("run").is_in(done)))
    assert res.instabilities.equals(full.instabilities.filter(pl.col("run").is_in(done)))


@pytest.mark.parametrize("chunk", [4, 32])
def test_monte_carlo_ctrl_c_stops_after_the_chunk(chunk):
    """SIGINT during the runs raises KeyboardInterrupt after the current chunk, with the
    finished runs kept (the exception's and the study's ``partial``).

    The signal is sent from inside run 10 itself, not by a timer, and the main thread cannot
    handle it before the chunk returns (the GIL is released during the chunk; the binding
    handles it then): exactly the runs up to the end of run 10's chunk are done, under any
    load. The test installs Python's own SIGINT handler: a process started in the background
    by a non-interactive shell (as CI may be) inherits SIGINT ignored, and then no signal
    test could see it."""
    import os
    import signal

    calls = []

    def interrupting(i):
        calls.append(i.run)
        if i.run == 10:
            os.kill(os.getpid(), signal.SIGINT)
        return falling_law(i)

    end = (10 // chunk + 1) * chunk
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        study = st.MonteCarloStudy(mc_wheel(), interrupting, CASE1, threads=2)
        with pytest.raises(KeyboardInterrupt) as info:
            study.run(400, chunk=chunk, progress=False)
    finally:
        signal.signal(signal.SIGINT, previous)
    assert sorted(calls) == list(range(end))
    assert info.value.partial is study.partial and study.cancelled
    assert study.partial.runs["run"].to_list() == list(range(end))
    full = st.monte_carlo(mc_wheel(), falling_law, CASE1, runs=end, threads=1, progress=False)
    assert study.partial.runs.equals(full.runs) and study.partial.instabilities.equals(full.instabilities)


def test_wheel_modes_from_table_csv(tmp_path):
    """A hand-built modal table (rigid rocking of the rim section + lateral translation) read
    from CSV: the shape at a contact point between nodes equals the rigid-body field there,
    rotated by the contact angle (exact up to round-off, 1e-12)."""
    theta, u0 = 0.3, 0.1  # rotation about x (rad/(m√kg)) and lateral translation (1/√kg)
    pts = [(-0.02, 0.46), (0.0, 0.46), (0.03, 0.457)]
    rows = []
    for mode, (fam, scale) in enumerate((("cos", 1.0), ("sin", 0.0))):
        for k, (y, r) in enumerate(pts):
            uy, uz = scale * (u0 + theta * r), scale * theta * y  # u = u0 + θ × X, X = (0, y, −r)
            rows.append(f"{mode},2000.0,0.0005,2,0,{fam},axial,{k},{y},{r},0,{uy},{uz},{scale * theta},0,0")
    path = tmp_path / "wheel.csv"
    path.write_text("# test\n" + "mode,frequency,damping,nodal_diameters,nodal_circles,family,type,point,y,r,"
                    "u_x,u_y,u_z,rot_x,rot_y,rot_z\n" + "\n".join(rows) + "\n")
    yc, d = 0.012, math.radians(-1.0)
    w = st.WheelModes.from_table(path, yc, d)
    rc = 0.46 + (0.457 - 0.46) * (yc - 0.0) / 0.03
    uy, uz = u0 + theta * rc, theta * yc
    expect = [0.0, math.cos(d) * uy + math.sin(d) * uz, -math.sin(d) * uy + math.cos(d) * uz, 0.0]
    np.testing.assert_allclose(w.shapes[0, 0], expect, rtol=1e-12, atol=1e-15)
    assert w.damping.tolist() == [1e-4, 1e-4]  # the paper's rule for n >= 2
    assert w.nodal_diameters.tolist() == [2, 2] and w.mode_type == ["axial", "axial"]
    # The pair and the running-surface radius at the contact, for a rotating wheel.
    assert w.pairs == [(0, 1, 2)] and abs(w.rolling_radius - rc) < 1e-15
    # Two contacts, table damping.
    w2 = st.WheelModes.from_table(path, [0.0, -0.015], [0.0, 0.5], damping="table")
    assert w2.shapes.shape == (2, 2, 4) and w2.damping.tolist() == [5e-4, 5e-4]
    # A broken file names the line.
    path.write_text(path.read_text().replace("2000.0", "abc", 1))
    with pytest.raises(squeal.InputError, match="line 3"):
        st.WheelModes.from_table(path, 0.0)
