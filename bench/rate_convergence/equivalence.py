"""Equivalence test of a paired setting change on ln N_L (issue 14, item 6).

Reads a study file with two conditions that differ only in KEY (listed in /conditions/values),
pairs their replicas by packing, and tests d = ln N_L(slow) - ln N_L(fast) by two one-sided
tests: equivalent when the 90% t-interval of mean d lies inside [-0.05, 0.05] (a change of
N_L below 5%), different when it lies outside, undecided otherwise (exit 3: add packings).
Pairs: a replica that flowed on first loading is not a cyclic count (pair excluded); two
censored replicas carry no rate information (excluded); one censored gives only a bound on
|d|, printed and excluded from the mean. Also prints steps and wall seconds per cycle of
each setting (mean over its replicas that ran cycles).
Usage: /usr/bin/python3 equivalence.py study.h5 KEY [margin]
"""
import math
import sys

import h5py
import numpy as np
from scipy.stats import t as student_t


def text(a):
    return [x.decode() if isinstance(x, bytes) else str(x) for x in a]


def main():
    path, key = sys.argv[1], sys.argv[2]
    margin = float(sys.argv[3]) if len(sys.argv) > 3 else 0.05
    f = h5py.File(path, "r")
    levels = text(f["conditions/values"][key][()])
    if len(levels) != 2:
        sys.exit(f"{path}: expected 2 conditions differing in {key}, found {len(levels)}")
    t = f["replica_table"]
    cond = t["condition"][()]
    pack = t["packing"][()]
    status = text(t["status"][()])
    ids = text(t["id"][()])
    NL = t["N_L"][()]
    cens = t["censored"][()]
    flow = t["flow_first_load"][()]
    by = {}
    for k in range(len(ids)):
        by[(int(cond[k]), int(pack[k]))] = k
    d, notes = [], []
    for p in sorted({int(x) for x in pack}):
        a, b = by.get((0, p)), by.get((1, p))
        if a is None or b is None:
            continue
        if status[a] != "ok" or status[b] != "ok":
            notes.append(f"packing {p}: failed replica, excluded")
        elif flow[a] or flow[b]:
            notes.append(f"packing {p}: flow on first loading, excluded")
        elif cens[a] and cens[b]:
            notes.append(f"packing {p}: both censored, excluded")
        elif cens[a] or cens[b]:
            bound = abs(math.log(NL[b] / NL[a]))
            notes.append(f"packing {p}: one censored, |d| >= {bound:.3f}, excluded")
        else:
            d.append(math.log(NL[b] / NL[a]))
            notes.append(f"packing {p}: N_L {NL[a]:.2f} -> {NL[b]:.2f}, d = {d[-1]:+.3f}")
    for n in notes:
        print("  " + n)
    for c, level in enumerate(levels):
        spc, wpc = [], []
        for k in range(len(ids)):
            if int(cond[k]) != c or status[k] != "ok":
                continue
            r = f["replicas"][ids[k]]["result"].attrs
            if r["cycles_run"] > 0:
                spc.append(r["steps_per_cycle"])
                wpc.append(r["wall_seconds"] / r["cycles_run"])
        if spc:
            print(f"  {key} = {level}: {np.mean(spc):.0f} steps per cycle, {np.mean(wpc):.2f} s per cycle "
                  f"(whole replica / cycles run; {len(spc)} replicas)")
    n = len(d)
    if n < 3:
        print(f"undecided: {n} usable pairs")
        sys.exit(3)
    m, s = float(np.mean(d)), float(np.std(d, ddof=1))
    h = student_t.ppf(0.95, n - 1) * s / math.sqrt(n)
    lo, hi = m - h, m + h
    verdict = ("equivalent" if -margin < lo and hi < margin else
               "different" if hi < -margin or lo > margin else "undecided")
    print(f"mean paired ln N_L ratio ({levels[1]} vs {levels[0]}) {m:+.3f}, 90% CI [{lo:+.3f}, {hi:+.3f}] "
          f"over {n} pairs (margin +-{margin}): {verdict}")
    sys.exit(3 if verdict == "undecided" else 0)


if __name__ == "__main__":
    main()
