"""Service-envelope sweep of the steady-curving solve (issue 17), both built-in vehicles.

Envelope: R 80-5000 m (x60 from 150 m: before issue 25 its cars were held at their arcs and
it "lifted" a wheel below ~110-160 m; it now takes R 80 m, docs/curving.md), cant 0-0.16 m,
cant deficiency <= 1.5 m/s^2, cant excess <= 1.0 m/s^2, mu 0.1-0.6, both directions. Each (vehicle, R, cant, mu, direction) is a chain over speed,
each point warm-started from the previous one (the first from tangent track).
Prints failures and the time per solve. Run: PYTHONPATH=python python3 benches/curving_sweep.py
"""

from __future__ import annotations

import itertools
import math
import sys
import time

from squeal import ConvergenceError, curving

G = 9.81  # contact::frames::GRAVITY
RADII = {"x60": (150, 200, 300, 600, 1200, 3000, 5000), "manchester-v1": (80, 150, 300, 600, 1200, 3000, 5000)}
CANTS = (0.0, 0.08, 0.16)
FRICTION = (0.1, 0.35, 0.6)


def speeds(radius: float, cant: float, n: int) -> list[float]:
    """n speeds from the cant-excess limit (or 10 km/h) to the cant-deficiency limit."""
    a = math.asin(cant / 1.5)
    lo = math.sqrt(max(radius * (G * math.sin(a) - 1.0) / math.cos(a), 0.0))
    hi = math.sqrt(radius * (1.5 + G * math.sin(a)) / math.cos(a))
    lo, hi = max(lo, 10 / 3.6) * 1.001, min(hi, 200 / 3.6) * 0.999
    return [lo + (hi - lo) * i / (n - 1) for i in range(n)]


def main(n_speeds: int = 4) -> None:
    total, failed, t_all = 0, [], 0.0
    for name, radii in RADII.items():
        v = curving.Vehicle.builtin(name)
        for k, (r, h, mu) in enumerate(itertools.product(radii, CANTS, FRICTION)):
            track = curving.Track(r, h, friction=mu, direction="left" if k % 2 == 0 else "right")
            prev = None
            for s in speeds(r, h, n_speeds):
                total += 1
                t0 = time.perf_counter()
                try:
                    prev = curving.solve(v, track, s, start=prev)
                except ConvergenceError as e:
                    failed.append((name, r, h, mu, round(s * 3.6, 1), str(e)[:200]))
                    prev = None
                t_all += time.perf_counter() - t0
    for f in failed:
        print("FAIL", f)
    print(f"{total - len(failed)} of {total} converge; {t_all / total * 1e3:.0f} ms per solve (wall, warm chains)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 4)
