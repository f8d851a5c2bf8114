#!/usr/bin/env bash
# The monotonic CU test (the calibration's forward model) along one setting on paired packings:
# the same packings sheared at each level of KEY, and per neighbouring pair of levels the
# paired ln ratio of peak q and of the initial modulus, judged by the equivalence test of
# bench/rate_convergence (90% CI inside [-0.05, 0.05]); along time_scaling.periods_T1 (the
# loading rate), also each packing's peak q extrapolated to the quasi-static limit. A key the
# preparation does not read (the sliding friction mu, replaced there by mu_prep) shears the
# very same packings at every level. Prints every replica and the cost per replica.
# Usage: bash bench/monotonic_cu/run.sh [config] [packings] [KEY=L1,L2,...] [key=value ...]
# defaults: configs/monotonic_cu.yaml, 3 packings, time_scaling.periods_T1=5,10,20,40, at the
# lab's state (Dr 0.3; 100 kPa from the config) on 2000 spheres; later arguments are --set keys
# for every replica (given any, they replace the default ones).
# CI runs `bash bench/monotonic_cu/run.sh configs/monotonic_cu.yaml 3 time_scaling.periods_T1=2,4
# loading.axial_strain=0.005` (reduced but real).
set -euo pipefail
cd "$(dirname "$0")/../.."
config=${1:-configs/monotonic_cu.yaml}
packings=${2:-3}
setting=${3:-time_scaling.periods_T1=5,10,20,40}
shift $(( $# < 3 ? $# : 3 ))
sets=("$@")
(( ${#sets[@]} )) || sets=(specimen.particles=2000 specimen.relative_density=0.3)
key=${setting%%=*}
levels=${setting#*=}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=build/bench-monotonic-cu
mkdir -p "$out"
{
  echo "name: monotonic_cu_paired"
  echo "seed: 43"
  echo "base: $PWD/$config"
  echo "packings: $packings"
  echo "set:"
  echo "  output.vtk_dir: \"\""
  for s in "${sets[@]}"; do echo "  ${s%%=*}: ${s#*=}"; done
  echo "factors:"
  echo "  $key: [$levels]"
} > "$out/study.yaml"
start=$(date +%s)
# --resume: a stopped run (or one with more packings) reruns nothing finished.
mpirun -np 2 --oversubscribe build/liq ensemble "$out/study.yaml" -o "$out/study.h5" --resume -q > /dev/null
echo "== $config, ${sets[*]}, $key = $levels, $packings packings, $(( $(date +%s) - start )) s"
/usr/bin/python3 bench/monotonic_cu/paired.py "$out/study.h5" "$key"
