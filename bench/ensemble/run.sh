#!/usr/bin/env bash
# Scheduling efficiency of `liq ensemble` (issue 4, acceptance 7): runs bench/ensemble/
# scheduling.yaml under mpirun -np 2 and compares the study's wall time with two bounds from
# the measured replica times: the longest-first (LPT) schedule of those times on 2 ranks, and
# the lower bound max(sum/2, longest). Prints the ratios; efficiency = LPT makespan / wall.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-/tmp/liq-bench-scheduling}
rm -rf "$out" && mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Density limits first, so the benchmark times replicas, not the once-per-material measurement.
build/liq run configs/quick_uncalibrated.yaml --set loading.cycles=1 -q -o "$out/warm.h5" > /dev/null
mpirun -np 2 build/liq ensemble bench/ensemble/scheduling.yaml -o "$out/study.h5" -q > "$out/summary.txt"
/usr/bin/python3 - "$out/study.h5" <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r")
ids = [x.decode() for x in f["replica_table/id"][()]]
t = sorted((float(f["replicas"][i]["result"].attrs["wall_seconds"]) for i in set(ids)), reverse=True)
wall = float(f["run"].attrs["wall_seconds"])
load = [0.0, 0.0]
for x in t:  # longest processing time first, each to the least-loaded rank
    load[load.index(min(load))] += x
lpt = max(load)
lower = max(sum(t) / 2, t[0])
print(f"replicas {len(t)} (16 per rank), replica time {t[-1]:.1f}..{t[0]:.1f} s (sum {sum(t):.1f} s)")
print(f"wall {wall:.1f} s; LPT bound {lpt:.1f} s; lower bound {lower:.1f} s")
print(f"efficiency vs LPT {lpt / wall:.3f} (target >= 0.9), vs lower bound {lower / wall:.3f}")
PY
