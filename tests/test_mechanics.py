"""squeal.contact mechanics: the Python contract, references and bad input."""

import math
import re

import numpy as np
import polars as pl
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import squeal
import squeal.contact as sc
from squeal._linear import LinearContact

G, NU = 82e9, 0.28
E = 2 * G * (1 + NU)


def _contact_cases(path):
    """(Fy/μN, Mz N·mm, approach mm, pmax MPa) per case of a CONTACT .ref_out."""
    text = path.read_text()
    out = []
    for block in re.split(r"\n Case +\d+\n", text)[1:]:
        lines = block.splitlines()
        row = {}
        for i, line in enumerate(lines):
            if "FX/FSTAT/FN" in line:
                v = lines[i + 1].split()
                row.update(fy=float(v[2]), approach=float(v[3]), pmax=float(v[4]))
            if line.strip().startswith("FN ") and "MZ" in line:
                row["mz"] = float(lines[i + 1].split()[3])
            if "FASTSIM APPROACH" in line:
                row["fastsim"] = True
            if "PARABOLICAL TRACTION BOUND" in line:
                row["parabolic"] = True
        out.append(row)
    return out


def test_hertz_contact_reference(refdir):
    # CONTACT fastsim.inp case 1: a = 8 mm, b = 4 mm, 82 kN, G = 82 GPa, ν = 0.28.
    ref = _contact_cases(refdir / "fastsim.ref_out")[0]
    h = sc.hertz_from_semi_axes(82e3, 8e-3, 4e-3, youngs_modulus=E, poisson=NU)
    assert h.approach == pytest.approx(ref["approach"] * 1e-3, rel=5e-4)  # 4 printed digits
    assert h.max_pressure == pytest.approx(ref["pmax"] * 1e6, rel=5e-4)
    assert h.approach * 1e3 == pytest.approx(0.0927, abs=5e-5)
    assert h.max_pressure / 1e6 == pytest.approx(1223, abs=1)
    back = sc.hertz(82e3, h.curvature_long, h.curvature_lat, youngs_modulus=E, poisson=NU)
    assert (back.a, back.b) == pytest.approx((8e-3, 4e-3), rel=1e-10)
    assert back.stiffness == pytest.approx(1.5 * 82e3 / back.approach, rel=1e-12)


def test_hertz_circular_and_zone():
    n, r = 50e3, 0.5
    h = sc.hertz(n, 1 / (2 * r), 1 / (2 * r))
    es = sc.contact_modulus()
    a = (3 * n * r / (4 * es)) ** (1 / 3)
    assert h.a == pytest.approx(a, rel=1e-12) and h.b == pytest.approx(a, rel=1e-12)
    z = sc.hertz_zone(h.approach, 1.0, 1.0)
    assert z.normal_force == pytest.approx(n, rel=1e-10)
    assert sc.hertz_zone(-1e-6, 1.0, 1.0).normal_force == 0.0


def test_kalker_table():
    assert sc.kalker_coefficients(0.8, 0.25)[2] == pytest.approx(1.25, rel=1e-12)
    assert sc.kalker_coefficients(1.0, 0.25) == pytest.approx((4.12, 3.67, 1.47, 1.19), rel=1e-12)


def test_fastsim_against_contact(refdir):
    # Fine-grid FASTSIM (CONTACT 220×220) Fy/μN: -0.6359 parabolic, -0.5956 elliptic. With
    # Kalker's unblended flexibilities we agree within 2 % (CONTACT blends them; the Rust
    # tests reproduce CONTACT within 1 % with its own flexibilities).
    refs = [c for c in _contact_cases(refdir / "fastsim.ref_out") if c.get("fastsim")]
    assert len(refs[2:4]) == 2
    for ref in refs[2:4]:
        bound = "parabolic" if ref.get("parabolic") else "elliptic"
        fx, fy, mz = sc.creep_force("fastsim", normal_force=82e3, a=8e-3, b=4e-3, xi=0.0, eta=-0.000625,
                                    phi=0.625, friction=0.3, shear_modulus=G, poisson=NU, nx=200, ny=200,
                                    bound=bound)
        assert fy / (0.3 * 82e3) == pytest.approx(ref["fy"], rel=0.02)


def test_vectorised_matches_scalar_and_curve():
    kw = dict(normal_force=70e3, a=5e-3, b=8e-3, shear_modulus=G, poisson=NU)
    eta = np.linspace(-0.01, 0.01, 21)
    for model in ("linear", "she", "fastsim", "polach"):
        fx, fy, mz = sc.creep_force(model, xi=1e-3, eta=eta, phi=0.02, friction=0.35, **kw)
        assert fy.shape == eta.shape
        one = sc.creep_force(model, xi=1e-3, eta=float(eta[3]), phi=0.02, friction=0.35, **kw)
        assert one == pytest.approx((fx[3], fy[3], mz[3]), rel=1e-14)
    df = sc.creep_curve("fastsim", eta=np.linspace(0, 0.02, 41), friction=sc.FallingFriction(0.35, 0.007), **kw)
    assert isinstance(df, pl.DataFrame)
    assert df.columns == ["eta", "mu", "fx_over_n", "fy_over_n", "mz_over_n", "fy_over_n_mu0"]
    peak = df["fy_over_n"].arg_min()
    assert 0 < peak < 40  # the falling-friction curve peaks inside, as the paper's Figure 4
    # without falling friction the curve saturates monotonically at μ0
    assert np.all(np.diff(df["fy_over_n_mu0"].to_numpy()) <= 1e-12)
    assert df["fy_over_n_mu0"][-1] == pytest.approx(-0.35, rel=1e-3)


def test_linearise_contract():
    kw = dict(normal_force=69.7e3, speed=16.7, a=5e-3, b=8e-3, shear_modulus=G, poisson=NU)
    c = dict(xi=0.0045, eta=0.0087, phi=-0.0355)
    law = sc.FallingFriction(mu0=0.35, kappa=0.007)
    lc = sc.linearise("fastsim", friction=law, **kw, **c)
    assert isinstance(lc, LinearContact)
    assert lc.jacobian.shape == (3, 3)
    # against finite differences of creep_force (step 1e-6; truncation ~(h/κ)²)
    fkw = {k: v for k, v in kw.items() if k != "speed"}
    h = 1e-6
    up = sc.creep_force("fastsim", friction=law, **fkw, xi=c["xi"], eta=c["eta"] + h, phi=c["phi"])
    dn = sc.creep_force("fastsim", friction=law, **fkw, xi=c["xi"], eta=c["eta"] - h, phi=c["phi"])
    col = (np.array(up) - np.array(dn)) / (2 * h) / kw["normal_force"]
    np.testing.assert_allclose(lc.jacobian[:, 1], col, rtol=1e-3, atol=1e-6)
    batch = sc.linearise_fastsim_falling(normal_force=[69.7e3, 60e3], speed=16.7, a=5e-3, b=8e-3, mu0=0.35,
                                         kappa=0.007, shear_modulus=G, poisson=NU, **c)
    np.testing.assert_allclose(batch["jacobian"][0], lc.jacobian, rtol=1e-12)
    assert batch["normal_stiffness"][0] == pytest.approx(lc.normal_stiffness, rel=1e-12)


def test_saturation_creepage():
    kw = dict(normal_force=70e3, a=5e-3, b=8e-3, friction=0.35, shear_modulus=G, poisson=NU)
    she = sc.saturation_creepage(**kw)
    fs = sc.saturation_creepage("fastsim", **kw)
    assert fs / she == pytest.approx(32 / (9 * math.pi), rel=1e-12)


@settings(max_examples=40, deadline=None)
@given(st.floats(-0.05, 0.05), st.floats(-0.05, 0.05), st.floats(-2.0, 2.0), st.sampled_from(["she", "polach", "fastsim"]))
def test_force_bounded_by_mu_n(xi, eta, phi, model):
    # |(Fx, Fy)| ≤ μN for every saturating model (FASTSIM's bound carries exactly N)
    opts = dict(nx=20, ny=20) if model == "fastsim" else {}
    fx, fy, _ = sc.creep_force(model, normal_force=50e3, a=6e-3, b=4e-3, xi=xi, eta=eta, phi=phi, friction=0.3,
                               shear_modulus=G, poisson=NU, **opts)
    assert math.hypot(fx, fy) <= 0.3 * 50e3 * (1 + 1e-9)


def test_materials_and_zone_api():
    same = sc.hertz(5e4, 1.0, 3.0)
    soft = sc.hertz(5e4, 1.0, 3.0, youngs_modulus_rail=1.7e11, poisson_rail=0.26)
    assert soft.a > same.a and soft.max_pressure < same.max_pressure
    z = sc.hertz_zone(same.approach, 1.0, 3.0)
    assert z.normal_force == pytest.approx(5e4, rel=1e-10)
    assert z.stiffness == pytest.approx(same.stiffness, rel=1e-10)
    with pytest.raises(squeal.InputError, match="`lambda_`"):
        sc.FallingFriction(0.35, 0.007, lambda_=1.5)


@pytest.mark.parametrize(
    "change, name",
    [
        (dict(normal_force=0.0), "normal_force"),
        (dict(normal_force=-5.0), "normal_force"),
        (dict(a=0.0), "a"),
        (dict(b=-1e-3), "b"),
        (dict(friction=-0.1), "friction"),
        (dict(eta=math.nan), "eta"),
        (dict(xi=math.nan), "xi"),
        (dict(phi=math.inf), "phi"),
        (dict(poisson=math.nan), "poisson"),
        (dict(model="kalker"), "model"),
        (dict(model="fastsim", nx=1), "nx"),
        (dict(model="fastsim", bound="round"), "bound"),
        (dict(model="she", nx=10), "nx"),
        (dict(friction=sc.ExponentialFriction(0.3, 0.4, 0.5)), "speed"),
    ],
)
def test_bad_input_names_argument(change, name):
    kw = dict(model="she", normal_force=50e3, a=6e-3, b=4e-3, xi=0.0, eta=1e-3, phi=0.0, friction=0.3,
              shear_modulus=G, poisson=NU)
    kw.update(change)
    model = kw.pop("model")
    with pytest.raises(squeal.InputError, match=f"`{name}`"):
        sc.creep_force(model, **kw)


@pytest.mark.parametrize("build, name", [
    (lambda: sc.FallingFriction(0.3, kappa=0.0), "kappa"),
    (lambda: sc.FallingFriction(-0.3, kappa=0.01), "mu0"),
    (lambda: sc.FallingFriction(0.3, kappa=0.01, lambda_=1.5), "lambda_"),
    (lambda: sc.FallingFriction(0.3, kappa="0.01"), "kappa"),
    (lambda: sc.ConstantFriction(math.nan), "friction"),  # the coefficient, as creep_force(friction=) names it
    (lambda: sc.ExponentialFriction(0.3, 1.4, 0.5), "a_ratio"),
])
def test_friction_laws_are_checked_when_built(build, name):
    """A friction law is validated once, in Rust, when it is built; the error names the field."""
    with pytest.raises(squeal.InputError, match=f"`{name}"):
        build()


def test_bad_input_other_entry_points():
    with pytest.raises(squeal.InputError, match="`normal_force`"):
        sc.hertz(0.0, 1.0, 1.0)
    with pytest.raises(squeal.InputError, match="`curvature_lat`"):
        sc.hertz(1e4, 1.0, math.nan)
    with pytest.raises(squeal.InputError, match="`a_over_b`"):
        sc.kalker_coefficients(-1.0, 0.3)
    with pytest.raises(squeal.InputError, match="`speed`"):
        sc.linearise("fastsim", normal_force=1e4, speed=0.0, a=5e-3, b=5e-3, xi=0.0, eta=1e-3, phi=0.0,
                     friction=0.3)
    with pytest.raises(ValueError):  # InputError is a ValueError
        sc.saturation_creepage("magic", normal_force=1e4, a=5e-3, b=5e-3, friction=0.3)
