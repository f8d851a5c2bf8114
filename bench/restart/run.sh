#!/usr/bin/env bash
# Checkpoint and restart of one replica (issue 13, acceptance 1 and 5): the replica run whole,
# and the same replica killed with SIGKILL right after its first checkpoint (cycle 1) and
# resumed; their result lines and every record must be the same bits. Prints the checkpoint's
# size and write time and the replica's particles.
# Usage: bash bench/restart/run.sh [config] [cycle limit] [key=value...]; default
# configs/table2/1.yaml (the paper-scale cylinder of the calibrated material, 12,688 spheres,
# its density limits frozen in the config; a preparation of ~11 min, then ~4 min per cycle on one
# core at 20 T_1 without a static deviator), 3 cycles and a two-way load of 10 kPa without static
# deviator (a load that stands to the first checkpoint): about 25 min, the two runs side by
# side on 2 cores (README's figures were measured with the uncalibrated material).
# CI runs `bash bench/restart/run.sh configs/quick.yaml 3` (600 spheres, a reduced but real run).
set -euo pipefail
cd "$(dirname "$0")/../.."
config=${1:-configs/table2/1.yaml}
cycles=${2:-3}
shift $(( $# > 2 ? 2 : $# )) || true
sets=("$@")
if [ $# -eq 0 ] && [ "$config" == configs/table2/1.yaml ]; then
  sets=(static_shear.q=0 loading.waveform=two_way_sine loading.amplitude=10e3)
fi
set_args=()
for kv in "${sets[@]}"; do set_args+=(--set "$kv"); done
out=build/bench-restart/$(basename "$config" .yaml)
rm -rf "$out"
mkdir -p "$out"
run() {
  exec build/liq run "$config" --set loading.cycles="$cycles" --set output.vtk_dir="$out/vtk_$1" \
    ${set_args[@]+"${set_args[@]}"} "${@:2}"
}
start=$(date +%s)
run whole -o "$out/whole.h5" --checkpoint-every 0 > "$out/whole.out" 2> "$out/whole.err" &
whole=$!
run cut -o "$out/cut.h5" --checkpoint-every 1 > "$out/cut1.out" 2> "$out/cut1.err" &
cut=$!
until [ -e "$out/cut.h5.checkpoint" ]; do
  kill -0 "$cut" 2> /dev/null || { echo "the cut run ended before its first checkpoint:"; cat "$out/cut1.err"; exit 1; }
  sleep 0.2
done
kill -KILL "$cut"
wait "$cut" || true
echo "killed after: $(grep 'checkpoint at cycle' "$out/cut1.err")"
(run cut -o "$out/cut.h5" --checkpoint-every 1 --resume > "$out/cut2.out" 2> "$out/cut2.err")
wait "$whole"
grep -h "resumed from\|checkpoint at cycle\|specimen:" "$out/cut1.err" "$out/cut2.err" | sed 's/^/  /'
echo "whole:   $(tail -1 "$out/whole.out")"
echo "resumed: $(tail -1 "$out/cut2.out")"
/usr/bin/python3 - "$out/whole.h5" "$out/cut.h5" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
names = [f"{g}/{k}" for g in ("series", "extrema") for k in a[g]]
bad = [n for n in names if a[n].shape != b[n].shape or a[n][()].tobytes() != b[n][()].tobytes()]
rows = len(a["series/cycle"]) + len(a["extrema/cycle"])
timing = ("wall_seconds", "seconds_per_cycle")
bad += [f"result/{k}" for k, v in a["result"].attrs.items() if k not in timing and
        np.asarray(v).tobytes() != np.asarray(b["result"].attrs[k]).tobytes()]
print(f"records: {len(names)} fields x {rows} rows, and /result; differing bitwise: {len(bad)} {bad[:5]}")
sys.exit(1 if bad else 0)
PY
[ "$(tail -1 "$out/whole.out")" == "$(tail -1 "$out/cut2.out")" ] || { echo "result lines differ"; exit 1; }
echo "restart bitwise: yes ($(( $(date +%s) - start )) s)"
