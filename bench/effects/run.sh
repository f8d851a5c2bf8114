#!/usr/bin/env bash
# Paired effect studies (issue 12, item 6 and acceptance 5): each candidate effect on and off on
# the same packings of the quick replica, and rate friction at three frequencies. Prints each
# study's effects table: the paired change of ln N_L per level with its 95% CI over packings.
# Usage: bash bench/effects/run.sh [packings] [cycle limit] [study...]; defaults 8, 30, all
# (rolling, hertz_mindlin, rate_friction, fluid_drag, viscous, partial_drainage,
# compressibility).
# CI runs `bash bench/effects/run.sh 2 3 rolling` (a reduced but real run).
set -euo pipefail
cd "$(dirname "$0")/../.."
packings=${1:-8}
cycles=${2:-30}
shift $(( $# > 2 ? 2 : $# )) || true
studies=("$@")
((${#studies[@]})) || studies=(rolling hertz_mindlin rate_friction fluid_drag viscous partial_drainage
                               compressibility)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=build/bench-effects
mkdir -p "$out"
for s in "${studies[@]}"; do
  study="$out/$s.yaml"
  # The same study with the packing count and cycle limit of this run.
  sed -e "s/^packings: .*/packings: $packings/" -e "s/  loading.cycles: .*/  loading.cycles: $cycles/" \
      -e "s|^base: ../../configs/|base: $PWD/configs/|" "bench/effects/$s.yaml" > "$study"
  rm -rf "$out/$s.h5" "$out/$s.replicas"
  start=$(date +%s)
  mpirun -np 2 --oversubscribe build/liq ensemble "$study" -o "$out/$s.h5" -q > /dev/null
  echo "== $s: $packings packings, cycle limit $cycles, $(( $(date +%s) - start )) s"
  build/liq summarize "$out/$s.h5"
  /usr/bin/python3 bench/effects/effects_table.py "$out/$s.h5"
done
