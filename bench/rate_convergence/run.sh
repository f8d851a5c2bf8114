#!/usr/bin/env bash
# Loading-rate convergence (issue 14, item 6): one cyclic condition at two time-scaling
# settings on the same packings, judged by an equivalence test on the paired ln N_L ratio (the
# 90% CI of its mean inside [-0.05, 0.05]), adding packings 8 -> 16 -> 24 -> 32 until it decides.
# Prints the verdict, the pairs, and steps and wall time per cycle at each setting.
# Usage: bash bench/rate_convergence/run.sh [config] [sigma_d Pa] [cycle limit] [max packings]
#          [KEY=FAST,SLOW]
# defaults: configs/quick.yaml, 30e3 (CSR 0.15: 5-30 cycles on most packings), 30, 32,
# time_scaling.periods_T1=20,40 (halving the rate). Another setting: e.g.
# time_scaling.inertial_bound=1e-3,5e-4, or time_scaling.periods_T1=5,10 to ask whether the
# periodic cell needs the T_1 bound once the inertial bound holds.
# CI runs `bash bench/rate_convergence/run.sh configs/quick.yaml 35e3 4 2` (reduced but real).
set -euo pipefail
cd "$(dirname "$0")/../.."
config=${1:-configs/quick.yaml}
amplitude=${2:-30.0e3}
cycles=${3:-30}
max=${4:-32}
setting=${5:-time_scaling.periods_T1=20,40}
key=${setting%%=*}
levels=${setting#*=}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=build/bench-rate
mkdir -p "$out"
rm -rf "$out/rate.h5" "$out/rate.replicas"
start=$(date +%s)
for n in 8 16 24 32; do
  (( n > max )) && n=$max
  cat > "$out/rate.yaml" <<YAML
name: rate_convergence
seed: 41
base: $PWD/$config
packings: $n
set:
  loading.amplitude: $amplitude
  loading.cycles: $cycles
  output.vtk_dir: ""
factors:
  $key: [$levels]
YAML
  mpirun -np 2 --oversubscribe build/liq ensemble "$out/rate.yaml" -o "$out/rate.h5" --resume -q > /dev/null
  echo "== $config, sigma_d $amplitude Pa, limit $cycles cycles, $key = $levels, $n packings, $(( $(date +%s) - start )) s so far"
  rc=0
  /usr/bin/python3 bench/rate_convergence/equivalence.py "$out/rate.h5" "$key" || rc=$?
  (( rc == 0 )) && break
  (( rc != 3 )) && exit "$rc"
  (( n >= max )) && { echo "undecided at $n packings: the mean and its CI above are the answer"; break; }
done
