"""The Monte Carlo of ``squeal reproduce`` side by side: this tree against a baseline tree.

    python3 benches/native_speedup.py --baseline /path/to/old/checkout/python [--runs 50]
        [--repeat 5] [--rounds 2] [--case "Case 1"] [--full-chain]

Each tree is imported in its own subprocess (``PYTHONPATH`` = its ``python/`` folder, each
with its own built ``_squeal`` module: ``tools/devbuild --release`` in that checkout). Each
runs ``study.squeal_case`` for the paper's case (Table 3 inputs unless ``--full-chain``),
exactly as ``squeal reproduce`` does, on 1 and on 2 threads, after one warm-up call; the
figure is the minimum over ``--repeat`` calls (the machine is shared with other jobs, the
minimum is the least disturbed), in ms per run. Reported: both trees' figures, the speed-up
of this tree on 1 thread, the 2-thread scaling of each, and whether both trees found the
same instabilities (they must: the change is in how, not what).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1] / "python"

CHILD = r"""
import json, os, sys, time
from squeal import case, study
name, runs, repeat, paper = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4] == "1"
sd = case.paper_study()
op = [o for o in sd.cases if o.name == name][0]
table = study.modal_table(sd)
s = study.with_kappa(sd, op, study.steady_state(sd, op, paper_inputs=paper))
out = {}
for threads in (1, 2):
    study.squeal_case(sd, op, s, table, threads=threads, runs=4, progress=False)  # warm-up
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        r, i = study.squeal_case(sd, op, s, table, threads=threads, runs=runs, progress=False)
        best = min(best, time.perf_counter() - t0)
    out[threads] = 1e3 * best / runs
out["instabilities"] = sorted(round(f, 6) for f in i["frequency"].to_list())
out["squealing"] = int((r["n_unstable"] > 0).sum())
print(json.dumps(out))
"""


def measure(pythonpath: Path, args) -> dict:
    env = {**os.environ, "PYTHONPATH": str(pythonpath), "SQUEAL_CACHE": f"/tmp/squeal-bench-{abs(hash(pythonpath))}"}
    p = subprocess.run([sys.executable, "-c", CHILD, args.case, str(args.runs), str(args.repeat),
                        "0" if args.full_chain else "1"], env=env, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"{pythonpath}: {p.stderr.strip().splitlines()[-1] if p.stderr else p.returncode}")
    return json.loads(p.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", type=Path, required=True, help="python/ folder of the baseline checkout")
    ap.add_argument("--runs", type=int, default=50)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--case", default="Case 1")
    ap.add_argument("--full-chain", action="store_true")
    ap.add_argument("--rounds", type=int, default=2, help="alternations of the two trees")
    args = ap.parse_args()
    # Alternate the trees so that a change of machine load hits both; keep each one's best.
    best: dict[str, dict] = {}
    for _ in range(args.rounds):
        for name, path in (("base", args.baseline), ("new", HERE)):
            m = measure(path, args)
            old = best.get(name)
            best[name] = m if old is None else {**m, "1": min(m["1"], old["1"]), "2": min(m["2"], old["2"])}
    base, new = best["base"], best["new"]
    print(f"{args.case} ({'full chain' if args.full_chain else 'paper inputs'}), {args.runs} runs, "
          f"min of {args.repeat}; ms per run:")
    print(f"{'':>10} {'1 thread':>10} {'2 threads':>10} {'2 vs 1':>8}")
    for name, m in (("baseline", base), ("this tree", new)):
        print(f"{name:>10} {m['1']:10.2f} {m['2']:10.2f} {m['1'] / m['2']:7.2f}x")
    print(f"speed-up on 1 thread: {base['1'] / new['1']:.2f}x; on 2 threads: {base['2'] / new['2']:.2f}x")
    same = base["instabilities"] == new["instabilities"] and base["squealing"] == new["squealing"]
    print(f"same instabilities: {same} ({new['squealing']} squealing runs, {len(new['instabilities'])} rows)")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
