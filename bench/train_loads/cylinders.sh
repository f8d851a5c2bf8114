#!/usr/bin/env bash
# Table 2's six tests on the paper-scale cylinder (configs/table2/, ~12k spheres of the calibrated
# material at the DEM density standing for the lab's Dr 0.3), each run once on one packing with
# a 5-cycle limit (issue 14, acceptance 4's second half): flow on first loading and r_u after
# 5 cycles. ensembles/paper_table2.yaml with its packings and cycle limit set here; tests 2, 4
# and 5 differ only in the physical frequency, which the time-scaled DEM does not see, so they
# are one replica reported three times (two ranks run the four distinct ones).
# Usage: [TESTS="1 2 3 4 5 6"] [OUT=dir] [NP=ranks] [WALL=40m] bash bench/train_loads/cylinders.sh [cycle limit] [key=value...]
# (TESTS keeps only those tests; key=value pairs set every replica, e.g.
# time_scaling.periods_T1=40 with its own OUT for a slower rate on the same packing; WALL stops
# the study cleanly after that long, its running replicas checkpointed: rerun to continue).
# defaults: 5 cycles, the configs as shipped (20 T_1: the cylinder's rate convergence is not
# measured); about 1 h on 2 cores. CI runs a reduced but real version: `bash
# bench/train_loads/cylinders.sh 1 specimen.height=0.070 specimen.size_scale=60` (a cylinder
# as short as it is wide, coarser: ~1.2k spheres, one cycle). Resumable (--resume).
# --bind-to none: a second mpirun beside a running study would otherwise bind to its core.
set -euo pipefail
cd "$(dirname "$0")/../.."
cycles=${1:-5}
shift $(( $# > 0 ? 1 : 0 ))
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=${OUT:-build/bench-table2-cylinders}
mkdir -p "$out"
adds=(-e "/^set:/a\\  loading.cycles: $cycles")
for kv in "$@"; do adds+=(-e "/^set:/a\\  ${kv%%=*}: ${kv#*=}"); done
tests=${TESTS:-1 2 3 4 5 6}
# each condition line of the study ends "# test N": keep the chosen ones
sed -e "s#^base: .*#base: $PWD/configs/table2/2.yaml#" -e "s#^packings: .*#packings: 1#" "${adds[@]}" \
  ensembles/paper_table2.yaml | awk -v keep=" $tests " \
  '/^  - .*# test [0-9]+$/ { if (index(keep, " " $NF " ") == 0) next } { print }' > "$out/study.yaml"
start=$(date +%s)
mpirun -np "${NP:-2}" --oversubscribe --bind-to none build/liq ensemble "$out/study.yaml" -o "$out/study.h5" --resume \
  ${WALL:+--wall-time "$WALL"} -q > /dev/null || { rc=$?; [ "$rc" = 6 ] && echo "== stopped at WALL=$WALL: rerun to continue"; exit "$rc"; }
echo "== Table 2 cylinders on the calibrated material: 1 packing, $cycles-cycle limit, $(( $(date +%s) - start )) s"
/usr/bin/python3 bench/train_loads/cylinders.py "$out/study.h5" $tests
