"""Is the loading-rate effect shrinking as the rate falls? (issue 14, item 6)

Reads the study files of bench/rate_convergence/run.sh for successive settings of one key
(e.g. periods_T1 1,20 then 20,40 then 40,80), whose packings are the same (one study seed;
checked by the packing digests), and prints per packing N_L at every level, then for each step
between neighbouring levels the mean paired d = ln N_L(slower) - ln N_L(faster) with its 90%
t-interval, and for each two successive steps the paired difference of their d on the packings
where all three levels are uncensored cyclic counts (with both d negative, d2 - d1 < 0 says the
second step moves N_L more), and the direct paired d from the first level run on every packing
to each slower one (the whole change on one set of packings, not a sum of steps over different
pairs).
Usage: /usr/bin/python3 trend.py KEY study1.h5 study2.h5 ...
"""
import math
import sys

import h5py
import numpy as np

from equivalence import text
from equivalence import interval as t_interval


def read(path, key):
    f = h5py.File(path, "r")
    levels = [float(x) for x in text(f["conditions/values"][key][()])]
    t = f["replica_table"]
    out = {}
    for k in range(len(t["id"])):
        lvl = levels[int(t["condition"][k])]
        usable = text(t["status"][k:k + 1])[0] == "ok" and not t["flow_first_load"][k] and not t["censored"][k]
        out[(lvl, int(t["packing"][k]))] = (float(t["N_L"][k]) if usable else None,
                                            text(t["packing_digest"][k:k + 1])[0])
    return out


def interval(x):
    if len(x) < 2:
        return float(np.mean(x)), float("nan"), float("nan"), len(x)
    return (*t_interval(x, 0.90), len(x))


def main():
    key, paths = sys.argv[1], sys.argv[2:]
    table = {}
    for p in paths:
        for (lvl, pk), v in read(p, key).items():
            if (lvl, pk) in table and table[(lvl, pk)][1] != v[1]:
                sys.exit(f"{p}: packing {pk} differs from another file's (digest): not paired")
            table[(lvl, pk)] = v
    levels = sorted({lvl for lvl, _ in table})
    packs = sorted({pk for _, pk in table})
    print("packing  " + "  ".join(f"{key.split('.')[-1]}={lvl:g}".rjust(12) for lvl in levels))
    for pk in packs:
        cells = []
        for lvl in levels:
            v = table.get((lvl, pk))
            cells.append("-" if v is None else ("excl." if v[0] is None else f"{v[0]:.2f}"))
        print(f"{pk:7d}  " + "  ".join(c.rjust(12) for c in cells))
    def d(pk, a, b):
        va, vb = table.get((a, pk)), table.get((b, pk))
        if va is None or vb is None or va[0] is None or vb[0] is None:
            return None
        return math.log(vb[0] / va[0])
    for a, b in zip(levels, levels[1:]):
        x = [v for v in (d(pk, a, b) for pk in packs) if v is not None]
        if x:
            m, lo, hi, n = interval(x)
            print(f"step {a:g} -> {b:g}: mean d {m:+.3f}, 90% CI [{lo:+.3f}, {hi:+.3f}] over {n} packings")
    base = next((lvl for lvl in levels if all((lvl, pk) in table for pk in packs)), None)
    for c in levels:
        if base is None or c <= base:
            continue
        x = [v for v in (d(pk, base, c) for pk in packs) if v is not None]
        if len(x) >= 2:
            m, lo, hi, n = interval(x)
            print(f"direct {base:g} -> {c:g}: mean d {m:+.3f}, 90% CI [{lo:+.3f}, {hi:+.3f}], median "
                  f"{float(np.median(x)):+.3f} over {n} packings (N_L ratio {math.exp(m):.3f} "
                  f"[{math.exp(lo):.3f}, {math.exp(hi):.3f}])")
    for a, b, c in zip(levels, levels[1:], levels[2:]):
        x = []
        for pk in packs:
            d1, d2 = d(pk, a, b), d(pk, b, c)
            if d1 is not None and d2 is not None:
                x.append(d2 - d1)
        if len(x) >= 2:
            m, lo, hi, n = interval(x)
            print(f"step {b:g} -> {c:g} minus step {a:g} -> {b:g}: {m:+.3f}, 90% CI [{lo:+.3f}, {hi:+.3f}] "
                  f"over {n} packings")


if __name__ == "__main__":
    main()
