"""Preparation to a target Dr, per method, from bench/preparation/run.sh's replica files.

Per method: the packings within the preparation's Dr tolerance after consolidation (the Dr a
replica is loaded at) with a Clopper-Pearson 95% interval, the packings prepared in at most two
compressions, and the preparation's steps (the specimen's own, /stages) with their median; then
each seed's pair side by side. Usage: prep.py DIR SEEDS METHOD... (fails unless every method has
all seeds 1..SEEDS).
"""
import glob
import os
import re
import sys

import h5py
import numpy as np
from scipy.stats import beta


def clopper_pearson(k, n, level=0.95):
    a = (1 - level) / 2
    lo = 0.0 if k == 0 else beta.ppf(a, k, n - k + 1)
    hi = 1.0 if k == n else beta.ppf(1 - a, k + 1, n - k)
    return lo, hi


def read(path):
    with h5py.File(path, "r") as f:
        r = f["result"].attrs
        prep = [g for g in f["stages"].values() if g.attrs["stage"] in (b"preparation", "preparation")][0]
        cost = [g for g in f["cost"].values() if g.attrs["stage"] in (b"preparation", "preparation")][0]
        return {
            "Dr": float(r["Dr_reached"]), "target": float(r["Dr_target"]), "tol": float(r["Dr_tolerance"]),
            "steps": int(prep.attrs["steps"]), "attempts": int(cost.attrs["attempts"]),
            "mu": float(r["mu_prep"]),
        }


def main():
    folder, expected, methods = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
    runs = {}
    for m in methods:
        for p in glob.glob(os.path.join(folder, f"{m}-*.h5")):
            seed = int(re.search(r"-(\d+)\.h5$", p).group(1))
            runs.setdefault(m, {})[seed] = read(p)
    print(f"preparation to the target Dr, {folder}")
    for m in methods:
        rs = list(runs.get(m, {}).values())
        if not rs:
            print(f"{m}: no replicas")
            continue
        n = len(rs)
        hit = sum(abs(r["Dr"] - r["target"]) <= r["tol"] + 1e-12 for r in rs)
        two = sum(1 <= r["attempts"] <= 2 for r in rs)
        both = sum(abs(r["Dr"] - r["target"]) <= r["tol"] + 1e-12 and 1 <= r["attempts"] <= 2 for r in rs)
        steps = np.array([r["steps"] for r in rs], float)
        lo, hi = clopper_pearson(both, n)
        print(f"{m}: {n} packings; within Dr {rs[0]['target']:.3f} +- {rs[0]['tol']:.3f}: {hit}; "
              f"in <= 2 compressions: {two}; both: {both} ({100 * both / n:.0f}%, 95% CI "
              f"[{100 * lo:.0f}, {100 * hi:.0f}]%); steps mean {steps.mean():.0f}, median "
              f"{np.median(steps):.0f}, max {steps.max():.0f}")
    seeds = sorted(set().union(*[set(runs.get(m, {})) for m in methods]))
    print("seed " + "  ".join(f"{m:>32}" for m in methods))
    for s in seeds:
        cells = []
        for m in methods:
            r = runs.get(m, {}).get(s)
            cells.append(f"{'':>32}" if r is None else
                         f"Dr {r['Dr']:.3f}{'*' if abs(r['Dr'] - r['target']) > r['tol'] + 1e-12 else ' '} "
                         f"{r['attempts']}x {r['steps']:>8d} steps".rjust(32))
        print(f"{s:>4} " + "  ".join(cells))
    print("(* outside the tolerance; Nx: compressions)")
    missing = [(m, s) for m in methods for s in range(1, expected + 1) if s not in runs.get(m, {})]
    if missing:
        print(f"missing replicas: {missing}")
        sys.exit(1)


if __name__ == "__main__":
    main()
