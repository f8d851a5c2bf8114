"""Prints a study file's paired effects (/summary/effects): the change of ln N_L from the base
level, its 95% CI over packings, and for a frequency factor d ln N_L / d ln f with its CI.
Usage: /usr/bin/python3 bench/effects/effects_table.py study.h5"""
import math
import sys

import h5py

with h5py.File(sys.argv[1], "r") as f:
    e = f["summary/effects"]
    cols = {k: e[k][()] for k in e.keys()}
    text = lambda v: v.decode() if isinstance(v, bytes) else str(v)
    print(f"{'factor':28} {'base -> level':52} {'pairs':>5} {'packings':>8} "
          f"{'censored':>8}  d ln N_L [95% CI]")
    for i in range(len(cols["factor"])):
        factor, base, level = text(cols["factor"][i]), text(cols["base"][i]), text(cols["level"][i])
        d, lo, hi = cols["change_lnN"][i], cols["change_lnN_lo"][i], cols["change_lnN_hi"][i]
        line = (f"{factor:28} {base + ' -> ' + level:52} {cols['pairs'][i]:5d} "
                f"{cols['packings'][i]:8d} {cols['censored_pairs'][i]:8d}  "
                f"{d:+.3f} [{lo:+.3f}, {hi:+.3f}]")
        if factor == "loading.frequency":
            r = math.log(float(level) / float(base))
            line += f"   d ln N_L/d ln f = {d / r:+.3f} [{lo / r:+.3f}, {hi / r:+.3f}]"
        print(line)
