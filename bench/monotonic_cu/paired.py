"""The monotonic CU outcomes (peak q, initial modulus) along one setting on paired packings.

Reads a study file whose conditions differ only in KEY (listed in /conditions/values). Prints
every replica, then for each pair of neighbouring levels (ascending; words, e.g. preparation
methods, in the study's order) d = ln y(higher) -
ln y(lower) per packing, with the equivalence test of bench/rate_convergence/equivalence.py:
equivalent when the 90% t-interval of mean d lies inside [-margin, margin], different when it
lies wholly outside, else undecided. Along time_scaling.periods_T1 the strain rate is 1e-3 per
periods_T1 * T_1 (while the inertial bound does not bind), so each packing's peak q is also
fitted as q0 + a / periods_T1 over the levels: the quasi-static limit q0 and each level's
excess over it, mean and 95% t-interval over packings: an extrapolation under an assumed
linear law (with two levels the fit is exact and the law untested; with more, its residuals
are printed). "Peak q" is the largest q up to the test's axial strain: the script says in how
many replicas it is still rising there (the largest q within 5% of the end strain). Per level it
also prints the state each packing reached (Dr after consolidation; how many lie outside the
preparation's tolerance of 0.015 around the target, judged on that Dr) and the between-packing
correlation of ln peak q with it (Pearson, 95% CI by Fisher's z): whether the density goes with
the scatter, a correlation on few packings, not a split of the variance.
Usage: /usr/bin/python3 paired.py study.h5 KEY [margin]
"""
import math
import sys

import h5py
import numpy as np
from scipy.stats import t as student_t

OUTCOMES = (("peak_q",), ("initial_modulus",))
DR_TOLERANCE = 0.015  # src/lab/preparation.cpp, kDrTolerance


def text(a):
    return [x.decode() if isinstance(x, bytes) else str(x) for x in a]


def sd(x):
    return float(np.std(x, ddof=1)) if len(x) > 1 else math.nan


def interval(x, level):
    x = np.asarray(x, float)
    m = float(np.mean(x))
    if len(x) < 2:
        return m, math.nan, math.nan
    h = student_t.ppf(0.5 + level / 2, len(x) - 1) * float(np.std(x, ddof=1)) / math.sqrt(len(x))
    return m, m - h, m + h


def correlation(x, y):
    """Pearson r with its 95% interval by Fisher's z (needs >= 4 pairs)."""
    r = float(np.corrcoef(x, y)[0, 1])
    if len(x) < 4 or not abs(r) < 1:
        return r, math.nan, math.nan
    z, h = math.atanh(r), 1.96 / math.sqrt(len(x) - 3)
    return r, math.tanh(z - h), math.tanh(z + h)


def main():
    path, key = sys.argv[1], sys.argv[2]
    margin = float(sys.argv[3]) if len(sys.argv) > 3 else 0.05
    f = h5py.File(path, "r")
    keys = list(f["conditions/values"].keys())
    if keys != [key]:
        sys.exit(f"{path}: expected conditions differing in {key} alone, found {keys}")
    words = text(f["conditions/values"][key][()])
    try:
        levels = [float(v) for v in words]
    except ValueError:  # words (a method): kept in the study's order
        levels = list(range(len(words)))
    name_of = {c: f"{levels[c]:g}" if isinstance(levels[c], float) else words[c] for c in range(len(words))}
    if len(set(levels)) != len(levels):
        sys.exit(f"{path}: repeated levels of {key}: {levels}")
    t = f["replica_table"]
    cond, pack = t["condition"][()], t["packing"][()]
    status, ids = text(t["status"][()]), text(t["id"][()])
    y, rising = {}, {}  # (condition, packing) -> result attributes; peak q at the strain limit
    for k in range(len(ids)):
        a = f["replicas"][ids[k]]["result"].attrs if status[k] == "ok" else None
        if a is not None and all(np.isfinite(a[n]) and a[n] > 0 for (n,) in OUTCOMES):
            y[(int(cond[k]), int(pack[k]))] = a
            s = f["replicas"][ids[k]]["series"]
            q, e = s["q"][()], s["eps_a"][()]
            rising[(int(cond[k]), int(pack[k]))] = e[int(np.argmax(q))] >= 0.95 * e[-1]
        else:
            print(f"  packing {int(pack[k])} at {key} {name_of[int(cond[k])]}: {status[k]} "
                  "(or a non-positive outcome), excluded")
    packs = sorted({int(p) for p in pack})
    order = sorted(range(len(levels)), key=lambda c: levels[c])
    for c in order:
        r = [y[(c, p)] for p in packs if (c, p) in y]
        if not r:
            continue
        print(f"  {key} {name_of[c]}: peak q " + " ".join(f"{a['peak_q'] / 1e3:.0f}" for a in r)
              + f" kPa (mean {np.mean([a['peak_q'] for a in r]) / 1e3:.0f}, sd {sd([a['peak_q'] for a in r]) / 1e3:.0f}),"
              + " initial modulus "
              + " ".join(f"{a['initial_modulus'] / 1e6:.1f}" for a in r)
              + f" MPa (mean {np.mean([a['initial_modulus'] for a in r]) / 1e6:.1f}, "
              + f"sd {sd([a['initial_modulus'] for a in r]) / 1e6:.1f}), "
              + f"{np.mean([a['wall_seconds'] for a in r]):.0f} s per replica ({len(r)} packings; q still "
              + f"rising at the strain limit in {sum(rising[(c, p)] for p in packs if (c, p) in y)})")
        dr = np.array([a["Dr_reached"] for a in r])
        miss = int(np.sum(np.abs(dr - np.array([a["Dr_target"] for a in r])) > DR_TOLERANCE))
        line = (f"    state: Dr reached {dr.min():.3f}-{dr.max():.3f} (target {r[0]['Dr_target']:.3f}; "
                f"{miss} of {len(r)} outside +-{DR_TOLERANCE})")
        if len(r) >= 4 and np.ptp(dr) > 0:
            rho, lo, hi = correlation(dr, np.log([a["peak_q"] for a in r]))
            line += f"; corr(Dr, ln peak q) {rho:+.2f}, 95% CI [{lo:+.2f}, {hi:+.2f}]"
        print(line)
    for a, b in zip(order, order[1:]):
        both = [p for p in packs if (a, p) in y and (b, p) in y]
        differ = [p for p in both if y[(a, p)]["packing_digest"] != y[(b, p)]["packing_digest"]]
        if differ:
            print(f"  {key} {name_of[a]} and {name_of[b]} sheared different packings in {len(differ)} of "
                  f"{len(both)} pairs (the key changes the preparation): the pairs carry packing noise")
        for (name,) in OUTCOMES:
            d = [math.log(y[(b, p)][name] / y[(a, p)][name]) for p in both]
            if len(d) < 3:
                print(f"  {name} {name_of[a]} -> {name_of[b]}: {len(d)} pairs, undecided")
                continue
            m, lo, hi = interval(d, 0.90)
            v = "equivalent" if -margin < lo and hi < margin else "different" if lo > margin or hi < -margin else "undecided"
            print(f"  {name} {name_of[a]} -> {name_of[b]}: mean paired ln ratio {m:+.4f}, "
                  f"90% CI [{lo:+.4f}, {hi:+.4f}] over {len(d)} packings: {v} (margin {margin})")
    if key != "time_scaling.periods_T1" or len(levels) < 2:
        return
    x = np.array([1.0 / levels[c] for c in order])
    q0, excess, residual = [], {c: [] for c in order}, []
    for p in packs:
        if not all((c, p) in y for c in order):
            print(f"  packing {p}: not at every level, left out of the extrapolation")
            continue
        q = np.array([y[(c, p)]["peak_q"] for c in order])
        slope, icpt = np.polyfit(x, q, 1)
        if not icpt > 0:
            print(f"  packing {p}: extrapolated peak q {icpt / 1e3:.0f} kPa <= 0, left out")
            continue
        residual.append(np.max(np.abs(q - (icpt + slope * x)) / icpt))
        q0.append(icpt / 1e3)
        for c in order:
            excess[c].append(y[(c, p)]["peak_q"] / icpt - 1)
    if len(q0) < 2:
        return
    m, lo, hi = interval(q0, 0.95)
    law = ("exact through 2 levels: the linear law untested" if len(levels) == 2 else
           f"largest residual {100 * max(residual):.1f}% of q0")
    print(f"  peak q extrapolated to the quasi-static limit (q0 + a / periods_T1, {law}): {m:.0f} kPa, "
          f"95% CI [{lo:.0f}, {hi:.0f}] over {len(q0)} packings")
    for c in order:
        m, lo, hi = interval(excess[c], 0.95)
        print(f"    periods_T1 {levels[c]:g}: peak q {100 * m:+.1f}% over it, 95% CI [{100 * lo:+.1f}, {100 * hi:+.1f}]%")


if __name__ == "__main__":
    main()
