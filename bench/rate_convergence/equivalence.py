"""Equivalence test of a paired setting change on ln N_L (issue 14, item 6).

Reads a study file with two conditions that differ only in KEY (listed in /conditions/values;
the first the faster setting), pairs their replicas by packing, and tests
d = ln N_L(slow) - ln N_L(fast) by two one-sided tests: equivalent when the t-interval of mean d
lies inside [-margin, margin] (margin 0.05: N_L within 5%), different when it lies outside,
undecided otherwise (exit 3: add packings); a BCa bootstrap interval of the mean at the same
level must give the same verdict (else undecided: the heavy tail decides). The interval is 90% for one look; with K looks
(packings added until it decides) each look's is 1 - 0.1/K (Bonferroni: 97.5% at 4), so that
stopping at an early, lucky look keeps the 5% error per side.
The mean is over pairs where both replicas liquefied cyclically: a flow on first loading is not
a cyclic count and a censored replica has none, so those pairs are left out of it (the estimate
is conditional on both liquefying). Their direction is known, though, and enters the sign test:
one censored (it lasted longer) or one flowed (it failed sooner) counts for its side. Also the
mean over the pairs whose faster N_L lies in [5, 30] cycles (the issue's window, where a
half-cycle step of N_L is below the margin's scale), and steps and wall seconds per cycle of
each setting's cyclic stage, and in all (a long-lived replica weighs by its cycles there).
KEY may be several keys, comma-separated, that the two conditions change together (each
setting then reads `key=value ...`).
Usage: /usr/bin/python3 equivalence.py study.h5 KEY[,KEY...] [margin] [looks]
"""
import math
import sys

import h5py
import numpy as np
from scipy.stats import binomtest, bootstrap
from scipy.stats import t as student_t


def text(a):
    return [x.decode() if isinstance(x, bytes) else str(x) for x in a]


def interval(x, level):
    n = len(x)
    m = float(np.mean(x))
    h = student_t.ppf(0.5 + level / 2, n - 1) * float(np.std(x, ddof=1)) / math.sqrt(n)
    return m, m - h, m + h


def main():
    path, key = sys.argv[1], sys.argv[2]
    margin = float(sys.argv[3]) if len(sys.argv) > 3 else 0.05
    looks = int(sys.argv[4]) if len(sys.argv) > 4 else 1
    level = 1 - 0.1 / looks
    f = h5py.File(path, "r")
    columns = [text(f["conditions/values"][k][()]) for k in key.split(",")]
    levels = columns[0] if len(columns) == 1 else [
        " ".join(f"{k}={c[j]}" for k, c in zip(key.split(","), columns)) for j in range(len(columns[0]))]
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
    d, window, notes = [], [], []
    sooner = later = tied = 0  # the slower setting's replica against the faster one's
    for p in sorted({int(x) for x in pack}):
        a, b = by.get((0, p)), by.get((1, p))
        if a is None or b is None:
            continue
        if status[a] != "ok" or status[b] != "ok":
            notes.append(f"packing {p}: failed replica, excluded")
        elif flow[a] and flow[b]:
            notes.append(f"packing {p}: both flowed on first loading, excluded")
        elif flow[a] or flow[b]:
            sooner += bool(flow[b])
            later += bool(flow[a])
            notes.append(f"packing {p}: flow on first loading at {levels[1] if flow[b] else levels[0]} "
                         f"(N_L {NL[a]:.2f} -> {NL[b]:.2f}): out of the mean, in the sign test")
        elif cens[a] and cens[b]:
            notes.append(f"packing {p}: both censored, excluded")
        elif cens[a] or cens[b]:
            sooner += bool(cens[a])
            later += bool(cens[b])
            bound = math.log(NL[b] / NL[a])
            notes.append(f"packing {p}: one censored, d {'<=' if cens[a] else '>='} {bound:+.3f}: out of the "
                         f"mean, in the sign test")
        else:
            d.append(math.log(NL[b] / NL[a]))
            if 5 <= NL[a] <= 30:
                window.append(d[-1])
            sooner += d[-1] < -0.01
            later += d[-1] > 0.01
            tied += abs(d[-1]) <= 0.01
            notes.append(f"packing {p}: N_L {NL[a]:.2f} -> {NL[b]:.2f}, d = {d[-1]:+.3f}")
    for n in notes:
        print("  " + n)
    for c, lvl in enumerate(levels):
        spc, wpc, steps, wall = [], [], 0, 0.0
        for k in range(len(ids)):
            if int(cond[k]) != c or status[k] != "ok":
                continue
            g = f["replicas"][ids[k]]
            r = g["result"].attrs
            if r["cycles_run"] > 0:
                # the cyclic stage's own steps and time: the packing is prepared once and
                # restored for the other setting, so the whole replica's would not compare
                cyc = g["cost"]["05_cyclic_loading"].attrs
                spc.append(cyc["steps"] / r["cycles_run"])
                steps += cyc["steps"]
                wall += cyc["wall_seconds"]
                wpc.append(cyc["wall_seconds"] / r["cycles_run"])
        if spc:
            print(f"  {lvl if ',' in key else f'{key} = {lvl}'}: {np.mean(spc):.0f} steps per cycle, {np.mean(wpc):.2f} s per cycle "
                  f"(cyclic stage / cycles run; {len(spc)} replicas); in all {steps:.4g} steps, {wall:.0f} s")
    # N_L moves in steps of about half a cycle (ru peaks as q passes 0), so most pairs tie and a
    # few move by a step: the sign of those that move says whether the change is systematic,
    # whatever the heavy tail does to the t-interval (two-sided sign test, ties dropped).
    p_sign = binomtest(sooner, sooner + later).pvalue if sooner + later else 1.0
    print(f"  {levels[1]} vs {levels[0]}: sooner in {sooner}, later in {later}, tied (|d| <= 0.01) in {tied} "
          f"pairs; sign test p {p_sign:.3g}" + (f"; median d {float(np.median(d)):+.3f}" if d else ""))
    pct = f"{100 * level:g}%"
    if len(window) >= 3:
        m, lo, hi = interval(window, level)
        print(f"  faster N_L in [5, 30] cycles: mean d {m:+.3f}, {pct} CI [{lo:+.3f}, {hi:+.3f}] over "
              f"{len(window)} pairs")
    n = len(d)
    if n < 3:
        print(f"undecided: {n} usable pairs")
        sys.exit(3)
    m, lo, hi = interval(d, level)
    # d is mostly ties and a few half-cycle steps, one of them often far out: the t-interval's
    # coverage rests on a normality these data lack, so a BCa bootstrap interval at the same
    # level must agree before either verdict is read (the stricter of the two counts).
    b = bootstrap((np.asarray(d),), np.mean, confidence_level=level, method="BCa", n_resamples=20000,
                  random_state=np.random.default_rng(1))
    blo, bhi = float(b.confidence_interval.low), float(b.confidence_interval.high)

    def judge(a, z):
        return ("equivalent" if -margin < a and z < margin else
                "different" if z < -margin or a > margin else "undecided")

    verdict_t, verdict_b = judge(lo, hi), judge(blo, bhi)
    verdict = verdict_t if verdict_t == verdict_b else "undecided"
    print(f"mean paired ln N_L ratio ({levels[1]} vs {levels[0]}) {m:+.3f}, {pct} CI [{lo:+.3f}, {hi:+.3f}] "
          f"(t: {verdict_t}), BCa bootstrap [{blo:+.3f}, {bhi:+.3f}] ({verdict_b}), "
          f"over {n} pairs (margin +-{margin}{f', {looks} looks' if looks > 1 else ''}): {verdict}")
    sys.exit(3 if verdict == "undecided" else 0)


if __name__ == "__main__":
    main()
