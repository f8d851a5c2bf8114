"""How many of recovery.sh's 95% intervals hold the known value.
Usage: coverage_tally.py OUT_DIR K"""
import sys

import h5py

out, K = sys.argv[1], int(sys.argv[2])
held, fitted = 0, 0
for k in range(1, K + 1):
    try:
        f = h5py.File(f"{out}/cal_{k}.h5", "r")
    except OSError:
        print(f"point {k}: no record")
        continue
    truth = float(open(f"{out}/truth_{k}.yaml").read().split("\n")[-2].split(":")[-1])
    if f.attrs["ended"] not in (b"fitted", "fitted"):
        print(f"point {k}: {f.attrs['ended']}: {f.attrs['message']}")
        continue
    fitted += 1
    v, lo, hi = (f["free"][c][0] for c in ("value", "lo95", "hi95"))
    inside = lo <= truth <= hi
    held += inside
    print(f"point {k}: true {truth:.6g}, fitted {v:.6g} [{lo:.6g}, {hi:.6g}] {'holds' if inside else 'MISSES'}")
print(f"{held} of {fitted} fitted intervals hold the known value ({K} points; nominal 95%)")
