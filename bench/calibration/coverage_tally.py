"""How many of recovery.sh's 95% intervals hold the known value, out of all K points: a point
whose fit is refused, fails or ends without intervals counts as not holding, and is listed.
Prints each point's standardised error (fitted - true) / sd, the count with its Clopper-Pearson
95% interval, and the chance of as few or fewer holding under a true coverage of 95% and 80%
(what K points can tell apart).
Usage: coverage_tally.py OUT_DIR K"""
import math
import sys

import h5py
import yaml
from scipy import stats



def text(v):
    return v.decode() if isinstance(v, bytes) else v


out, K = sys.argv[1], int(sys.argv[2])
held, z = 0, []
for k in range(1, K + 1):
    truth_cfg = yaml.safe_load(open(f"{out}/truth_{k}.yaml"))
    try:
        f = h5py.File(f"{out}/cal_{k}.h5", "r")
    except OSError:
        print(f"point {k}: no record (counts as not holding)")
        continue
    ended, message = text(f.attrs["ended"]), text(f.attrs["message"])
    truth = float(truth_cfg["set"][text(f["free"]["key"][0])])
    if "lo95" not in f["free"] or not math.isfinite(f["free"]["lo95"][0]):
        print(f"point {k}: true {truth:.6g}, {ended}, no interval: {message} (counts as not holding)")
        continue
    v, lo, hi, sd = (f["free"][c][0] for c in ("value", "lo95", "hi95", "sd"))
    inside = lo <= truth <= hi
    if ended != "fitted":  # no material, no claimed interval: shown, not counted
        print(f"point {k}: true {truth:.6g}, {ended} (its interval [{lo:.6g}, {hi:.6g}] about {v:.6g} "
              f"{'would hold' if inside else 'would miss'}): {message} (counts as not holding)")
        continue
    held += inside
    z.append((v - truth) / sd)
    print(f"point {k}: true {truth:.6g}, fitted {v:.6g} [{lo:.6g}, {hi:.6g}]: "
          f"{'holds' if inside else 'MISSES'} (z {z[-1]:+.2f})")
lo_cp = stats.beta.ppf(0.025, held, K - held + 1) if held > 0 else 0.0
hi_cp = stats.beta.ppf(0.975, held + 1, K - held) if held < K else 1.0
print(f"{held} of {K} intervals hold the known value (nominal 95%; Clopper-Pearson 95% "
      f"[{lo_cp:.3f}, {hi_cp:.3f}]); as few or fewer would hold with probability "
      f"{stats.binom.cdf(held, K, 0.95):.3g} at a true coverage of 95%, {stats.binom.cdf(held, K, 0.80):.3g} at 80%")
if len(z) >= 2:
    m = sum(z) / len(z)
    s = math.sqrt(sum((x - m) ** 2 for x in z) / (len(z) - 1))
    print(f"standardised errors: mean {m:+.2f}, sd {s:.2f} over {len(z)} fitted points (mean 0 and sd 1 if the sd is right "
          f"and the fit unbiased; an sd below 1 means the intervals are wider than they need be)")
