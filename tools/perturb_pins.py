#!/usr/bin/env python3
"""Self-check of the tests' tolerances (issue 27): each check named in tests/pins.py must fail
when its value moves by 1.01 × its own tolerance, and pass unperturbed.

For every check below, runs its test with ``SQUEAL_PERTURB=<name>`` (tests/pins.py moves that
check's error by 1.01 × the tolerance, away from zero) and requires the test to fail naming the
check; runs each test once unperturbed and requires it to pass. A check that is never reached
(an empty loop, a skipped branch) passes perturbed and is reported.

    PYTHONPATH=python python3 tools/perturb_pins.py [name ...]
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: check name -> the test that holds it
CHECKS = {
    "poles.nyquist_frequency": "tests/test_stability.py::test_nyquist_reports_the_exact_closed_loop_pole",
    "poles.nyquist_growth": "tests/test_stability.py::test_nyquist_reports_the_exact_closed_loop_pole",
    "poles.two_contacts_frequency": "tests/test_stability.py::test_two_contacts_match_exact_poles",
    "threshold.single_mode_frequency": "tests/test_stability.py::test_single_mode_falling_friction_threshold",
    "threshold.single_mode_margin": "tests/test_stability.py::test_single_mode_falling_friction_threshold",
    "threshold.single_mode_pole": "tests/test_stability.py::test_single_mode_falling_friction_threshold",
    "transient.growth": "tests/test_transient.py::test_small_amplitude_growth_is_the_exact_pole",
    "transient.frequency": "tests/test_transient.py::test_small_amplitude_growth_is_the_exact_pole",
    "bryan.n2": "tests/test_campbell.py::test_bryan_split_of_the_in_plane_pairs",
    "bryan.n3": "tests/test_campbell.py::test_bryan_split_of_the_in_plane_pairs",
    "wav.doppler": "tests/test_sound.py::test_wav_doppler_and_level",
    "wav.level": "tests/test_sound.py::test_wav_doppler_and_level",
    "exact.python_fx": "tests/test_native.py::test_exact_contact_through_the_python_api",
    "exact.python_fy": "tests/test_native.py::test_exact_contact_through_the_python_api",
    "numpy.frequency": "tests/test_bench_baseline.py::test_numpy_150_mode_sweep_finds_the_same_crossings",
    "numpy.real": "tests/test_bench_baseline.py::test_numpy_150_mode_sweep_finds_the_same_crossings",
    "conicity.1mm": "tests/test_geometry.py::test_equivalent_conicity_regression_pin",
    "conicity.3mm": "tests/test_geometry.py::test_equivalent_conicity_regression_pin",
    "conicity.6mm": "tests/test_geometry.py::test_equivalent_conicity_regression_pin",
    **{f"x60.{m}": "tests/test_wheel.py::test_x60_matches_paper_table_1" for m in ("5R", "7A", "6R", "8A", "7R", "9A")},
    **{f"convergence.{n}": "tests/test_threshold.py::test_convergence_table_regression_pin"
       for n in (50, 100, 200, 500, 1000)},
    **{f"threshold.{w}.{i}": f"tests/test_threshold.py::test_threshold_table_regression_pin[{w}]"
       for w in ("eta_xi", "kappa") for i in range(7)},
    "envelope.converged": "tests/test_curving.py::test_service_envelope_502_of_504",
}


def run(node: str, perturb: str | None) -> tuple[int, str]:
    env = dict(os.environ)
    env.pop("SQUEAL_PERTURB", None)
    if perturb:
        env["SQUEAL_PERTURB"] = perturb
    p = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", node], cwd=ROOT,
                       env=env, capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def main(names: list[str]) -> int:
    names = names or list(CHECKS)
    bad = []
    for node in dict.fromkeys(CHECKS[n] for n in names):
        rc, out = run(node, None)
        print(f"{'pass' if rc == 0 else 'FAIL'} unperturbed  {node}")
        if rc != 0:
            bad.append((None, node, out[-2000:]))
    for n in names:
        rc, out = run(CHECKS[n], n)
        ok = rc != 0 and f"{n}:" in out
        print(f"{'fails as it must' if ok else 'DID NOT FAIL'}  {n}  ({CHECKS[n]})")
        if not ok:
            bad.append((n, CHECKS[n], out[-2000:]))
    for n, node, out in bad:
        print(f"\n--- {n} {node}\n{out}")
    print(f"\n{len(names) - sum(1 for b in bad if b[0])} of {len(names)} checks fail when perturbed by 1.01x their tolerance")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
