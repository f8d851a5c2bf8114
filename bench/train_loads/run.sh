#!/usr/bin/env bash
# Table 2's train loads (tests 1-3, sigma_d 10 / 15 / 20 kPa) on the loop's periodic specimen of
# the calibrated material (ensembles/table2_periodic.yaml), on paired packings: flow on first
# loading and whether N_L falls as sigma_d rises (issue 14, acceptance 4).
# Usage: bash bench/train_loads/run.sh [packings] [cycle limit]
# defaults: the study's 8 packings and 150 cycles (~15 min on 2 cores). CI runs
# `bash bench/train_loads/run.sh 2 3` (reduced but real). Resumable.
set -euo pipefail
cd "$(dirname "$0")/../.."
packings=${1:-8}
cycles=${2:-150}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=${OUT:-build/bench-train-loads}
mkdir -p "$out"
sed -e "s#^base: .*#base: $PWD/configs/train_load_periodic.yaml#" -e "s#^packings: .*#packings: $packings#" \
  -e "s#^  loading.cycles: .*#  loading.cycles: $cycles#" ensembles/table2_periodic.yaml > "$out/study.yaml"
start=$(date +%s)
mpirun -np 2 --oversubscribe build/liq ensemble "$out/study.yaml" -o "$out/study.h5" --resume -q > /dev/null
echo "== train loads on the calibrated material: $packings packings, $cycles cycles, $(( $(date +%s) - start )) s"
/usr/bin/python3 bench/train_loads/paired.py "$out/study.h5"
