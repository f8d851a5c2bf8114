#!/usr/bin/env bash
# Preparation to a target Dr (issue 15, item 2): each method prepares the same seeds (the same
# particle clouds), and prep.py prints per method how many reached the target within the
# preparation's tolerance (with a Clopper-Pearson 95% interval), how many took at most two
# compressions, and the steps the preparation took (the specimen's own, from /stages), beside
# each seed's pair.
# Usage: bash bench/preparation/run.sh [config] [seeds] [particles] [METHOD,...] [KEY=VALUE]...
# defaults: configs/quick_uncalibrated.yaml, 40 (seeds 1..40), 600, friction_descent,friction. Each replica
# runs one loading cycle after its preparation (the cheapest whole replica); its file is kept,
# so a rerun redoes only what is missing. No specimen cache: every preparation is made.
# ~8 s per 600-sphere preparation, ~25 s at 2000, on one core; two run at a time.
# CI runs `bash bench/preparation/run.sh configs/quick_uncalibrated.yaml 2 300` (reduced but real).
set -euo pipefail
cd "$(dirname "$0")/../.."
config=${1:-configs/quick_uncalibrated.yaml}
seeds=${2:-40}
particles=${3:-600}
methods=${4:-friction_descent,friction}
shift $(( $# > 4 ? 4 : $# )) || true
out=${PREP_OUT:-build/bench-preparation}/$(basename "$config" .yaml)_$particles
mkdir -p "$out"
export EXTRA="$*"  # KEY=VALUE pairs (no spaces inside one)
jobs=()
for m in ${methods//,/ }; do
  for s in $(seq 1 "$seeds"); do
    f="$out/$m-$s.h5"
    [ -f "$f" ] || jobs+=("$m $s")
  done
done
run_one() {
  set -euo pipefail  # a replica that fails fails the benchmark (xargs exits non-zero)
  local m=$1 s=$2 sets=() kv
  for kv in $EXTRA; do sets+=(--set "$kv"); done
  # A cache directory of its own per replica: the density limits are copied in, no specimen is.
  local c="$out/cache-$m-$s"
  mkdir -p "$c" && cp "$out"/cache/density_limits_*.yaml "$c"/ 2>/dev/null || true
  build/liq run "$config" -q --set specimen.seed="$s" --set specimen.particles="$particles" \
    --set specimen.preparation="$m" --set loading.cycles=1 \
    --set cache_dir="$c" ${sets[@]+"${sets[@]}"} -o "$out/$m-$s.h5.partial" > /dev/null
  mv "$out/$m-$s.h5.partial" "$out/$m-$s.h5"
  rm -rf "$c"
}
# The density limits once, before the replicas that share them.
mkdir -p "$out/cache"
if [ ${#jobs[@]} -gt 0 ] && ! ls "$out"/cache/density_limits_*.yaml > /dev/null 2>&1; then
  extra=()
  for kv in $EXTRA; do extra+=(--set "$kv"); done
  build/liq run "$config" -q --set specimen.particles="$particles" --set loading.cycles=1 \
    --set cache_dir="$out/cache" ${extra[@]+"${extra[@]}"} -o "$out/limits.h5" > /dev/null
  rm -rf "$out/cache/specimens" "$out/limits.h5"
fi
export -f run_one
export out config particles
if [ ${#jobs[@]} -gt 0 ]; then
  printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c 'run_one "$0" "$1"'
fi
/usr/bin/python3 bench/preparation/prep.py "$out" "$seeds" ${methods//,/ }
