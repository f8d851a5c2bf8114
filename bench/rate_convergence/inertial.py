"""How close each setting of a rate study keeps the specimen to quasi-static (issue 14, item 6).

For every condition of a bench/rate_convergence study file: the median over its replicas of the
largest inertial number recorded before 0.8 N_L (before liquefaction sets in; a censored replica
over its whole run, a flow on first loading left out), beside the median of the whole-run
maximum. The clock's inertial bound (time_scaling.inertial_bound, 1e-3 by default) is what the
first is read against: a setting whose specimen passes the bound before it softens is not
quasi-static there.
Usage: /usr/bin/python3 inertial.py study.h5 [study.h5 ...]
"""
import sys

import h5py
import numpy as np

from equivalence import text


def main():
    for path in sys.argv[1:]:
        f = h5py.File(path, "r")
        t = f["replica_table"]
        keys = list(f["conditions/values"].keys())
        values = {k: text(f["conditions/values"][k][()]) for k in keys}
        ids = text(t["id"][()])
        for c in range(len(f["conditions/index"])):
            before, whole = [], []
            for k in range(len(ids)):
                if int(t["condition"][k]) != c or t["flow_first_load"][k] or text(t["status"][k:k + 1])[0] != "ok":
                    continue
                s = f[f"replicas/{ids[k]}/series"]
                inertial, cycle = s["inertial_number"][()], s["cycle"][()]
                limit = np.inf if t["censored"][k] else 0.8 * float(t["N_L"][k])
                early = inertial[cycle < limit]
                if early.size:
                    before.append(early.max())
                whole.append(inertial.max())
            label = ", ".join(f"{k} = {values[k][c]}" for k in keys)
            print(f"{path}: {label}: max inertial number before 0.8 N_L, median {np.median(before):.2e} "
                  f"over {len(before)} replicas (range {min(before):.2e}-{max(before):.2e}); "
                  f"whole run {np.median(whole):.2e}")


if __name__ == "__main__":
    main()
