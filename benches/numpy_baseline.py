"""Speed baseline: the same Nyquist sweep in plain vectorised NumPy on a uniform grid.

    PYTHONPATH=python python3 benches/numpy_baseline.py [--rail rigid|timoshenko]

The system (150 wheel modes, 50 Hz–10 kHz, Case-1-like contact) is defined by closed-form
formulas identical to ``benches/benches/stability.rs``. The uniform grid resolves the
sharpest peak (half-bandwidth ζf ≈ 0.07 Hz for ζ = 1e-4 at ~700 Hz) with 4 points per
half-bandwidth, about 6e5 frequencies. Eigenvalues are matched between neighbouring
frequencies (vectorised greedy nearest-neighbour assignment); each matched segment that
crosses the real axis beyond +1 is a crossing, down (+1) or up (−1). The script prints
both crossing lists, the net counts and the timings of this baseline and of
``squeal.stability`` (Rust) on the same system.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

N_MODES = 150
F_MIN, F_MAX = 50.0, 10000.0


def bench_system():
    """(frequency, damping, shapes (150, 4), N, V, k_N, J (3, 3), f0 (3,))."""
    r = np.arange(N_MODES, dtype=float)
    f = 80.0 + 65.0 * r + 25.0 * np.sin(1.7 * r)
    z = np.where(r < 8, 1e-3, 1e-4)
    s = 1.0 / np.sqrt(1.0 + r / 20.0)
    psi = s[:, None] * np.stack(
        [0.03 * np.sin(2.1 * r + 0.3), 0.2 * np.cos(1.3 * r), 0.15 * np.sin(0.7 * r + 1.1), 0.4 * np.cos(2.9 * r + 0.5)],
        axis=1,
    )
    jac = np.array([[-45.0, 0.0, 0.0], [0.0, 5.0, -0.2], [0.0, 0.2, -0.004]])
    f0 = np.array([-0.1, -0.3, 0.002])
    return f, z, psi, 69.7e3, 60.0 / 3.6, 1.1e9, jac, f0


def contact_law(n, v, kn, jac, f0):
    av, au = np.zeros((4, 4)), np.zeros((4, 4))
    t = [0, 1, 3]
    for a, i in enumerate(t):
        for b, j in enumerate(t):
            av[i, j] = n / v * jac[a, b]
        au[i, 2] = -kn * f0[a]
    au[2, 2] = -kn
    return av, au


def timoshenko_mobility(f, p):
    """Vertical/lateral point mobility of the Timoshenko rail (same formula as beam.rs)."""
    young, shear, inertia, area, kappa, rho, kp0, etap, ms, kb0, etab = p
    w = 2 * np.pi * f
    kp, kb = kp0 * (1 + 1j * etap), kb0 * (1 + 1j * etab)
    lower = kb - ms * w**2
    s = kp * lower / (kp + lower)
    q = rho * area * w**2 - s
    ei, kga, rhoi = young * inertia, kappa * shear * area, rho * inertia
    r = rhoi * w**2 - kga
    a, b, c = kga * ei, -(kga * rhoi * w**2 + q * ei), q * r
    disc = np.sqrt(b * b - 4 * a * c)
    t = np.where((np.conj(b) * disc).real >= 0, -(b + disc) / 2, -(b - disc) / 2)
    x1, x2 = t / a, c / t

    def root(x):
        k = np.sqrt(x)
        return np.where(k.imag > 0, -k, k)

    k1, k2 = root(x1), root(x2)
    alpha = -1j / (2 * a) * ((ei * x1 - r) / ((x1 - x2) * k1) + (ei * x2 - r) / ((x2 - x1) * k2))
    return 1j * w * alpha


def open_loop(f, system, rail):
    fr, z, psi, n, v, kn, jac, f0 = system
    w, wr = 2 * np.pi * f[:, None], 2 * np.pi * fr[None, :]
    h = 1j * w / (wr**2 - w**2 + 2j * z * wr * w)
    y = np.einsum("fr,ri,rj->fij", h, psi, psi)
    if rail is not None:
        vert, lat = rail
        y[:, 1, 1] += timoshenko_mobility(f, lat)
        y[:, 2, 2] += timoshenko_mobility(f, vert)
    av, au = contact_law(n, v, kn, jac, f0)
    a = av[None] + au[None] / (1j * 2 * np.pi * f[:, None, None])
    return a @ y


def match(prev, cur):
    """Vectorised greedy assignment: perm[k, b] = index in cur[k] of branch b of prev[k]."""
    m, n = prev.shape
    d = np.abs(prev[:, :, None] - cur[:, None, :])
    perm = np.empty((m, n), dtype=int)
    rows = np.arange(m)
    for _ in range(n):
        flat = d.reshape(m, -1).argmin(axis=1)
        b, j = np.divmod(flat, n)
        perm[rows, b] = j
        d[rows, b, :] = np.inf
        d[rows, :, j] = np.inf
    return perm


def sweep(system, rail=None, df=None, chunk=40000):
    fr, z = system[0], system[1]
    df = df or 0.25 * float(np.min(z * fr))
    grid = np.arange(F_MIN, F_MAX + df, df)
    crossings = []
    last = None
    for start in range(0, grid.size, chunk):
        f = grid[start : start + chunk]
        lam = np.linalg.eigvals(open_loop(f, system, rail))
        ff = f
        if last is not None:
            lam = np.concatenate([last[1][None], lam])
            ff = np.concatenate([[last[0]], f])
        perm = match(lam[:-1], lam[1:])
        a = lam[:-1]
        c = np.take_along_axis(lam[1:], perm, axis=1)
        down = (a.imag >= 0) & (c.imag < 0)
        up = (a.imag < 0) & (c.imag >= 0)
        t = a.imag / np.where(a.imag == c.imag, 1.0, a.imag - c.imag)
        re = a.real + t * (c.real - a.real)
        fc = ff[:-1, None] + t * (ff[1:, None] - ff[:-1, None])
        for mask, sign in ((down & (re > 1), 1), (up & (re > 1), -1)):
            for k, b in zip(*np.nonzero(mask)):
                crossings.append((float(fc[k, b]), float(re[k, b]), sign))
        last = (f[-1], lam[-1])
    crossings.sort()
    return crossings, grid.size


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rail", choices=["rigid", "timoshenko"], default="rigid")
    args = ap.parse_args()
    from squeal import stability as st

    system = bench_system()
    fr, z, psi, n, v, kn, jac, f0 = system
    rail_np, rail_sq = None, None
    if args.rail == "timoshenko":
        vert, lat = st.BeamParameters.uic60_vertical(), st.BeamParameters.uic60_lateral()
        rail_np = (vert._list(), lat._list())
        rail_sq = st.TimoshenkoRail(vert, lat)
    t0 = time.perf_counter()
    cr, n_f = sweep(system, rail_np)
    t_np = time.perf_counter() - t0
    wheel = st.WheelModes(fr, z, psi)
    contact = st.LinearContact(n, v, kn, jac, f0)
    st.analyse(wheel, contact, rail=rail_sq)  # warm-up
    reps = 5
    t0 = time.perf_counter()
    for _ in range(reps):
        res = st.analyse(wheel, contact, rail=rail_sq)
    t_rs = (time.perf_counter() - t0) / reps
    xs = st.crossings(wheel, contact, rail=rail_sq)
    print(f"rail: {args.rail}")
    print(f"numpy: {n_f} uniform frequencies, {t_np:.2f} s, net count {sum(c[2] for c in cr)}")
    for c in cr:
        print(f"   {'down' if c[2] > 0 else 'up  '} {c[0]:10.3f} Hz  Re {c[1]:.4g}")
    print(f"squeal: {t_rs * 1e3:.1f} ms per sweep (Python call), net count "
          f"{int(xs['downward'].sum()) - int((~xs['downward']).sum())}, {res.height} instabilities")
    for row in xs.sort("frequency").iter_rows(named=True):
        print(f"   {'down' if row['downward'] else 'up  '} {row['frequency']:10.3f} Hz  Re {row['real']:.4g}")
    print(f"speed-up: {t_np / t_rs:.0f}x")


if __name__ == "__main__":
    main()
