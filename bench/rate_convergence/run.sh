#!/usr/bin/env bash
# Loading-rate convergence (issue 14, item 6): one cyclic condition at two time-scaling
# settings on the same packings, judged by an equivalence test on the paired ln N_L ratio (the
# 90% CI of its mean inside [-0.05, 0.05]), adding packings 8 -> 16 -> 24 -> 32 until it decides.
# RATE_OUT=dir keeps its study and store elsewhere (default build/bench-rate); RATE_FIXED=1
# takes one look at [max packings] instead of adding packings until it decides.
# Prints the verdict, the pairs, and steps and wall time per cycle at each setting.
# Usage: bash bench/rate_convergence/run.sh [config] [sigma_d Pa] [cycle limit] [max packings]
#          [KEY=FAST,SLOW]...
# defaults: configs/quick.yaml (the calibrated material), 50e3 (CSR 0.25: 1-40 cycles, most
# packings 3-20), 40, 32, time_scaling.periods_T1=20,40 (halving the rate). Another setting:
# e.g. time_scaling.periods_T1=40,80, or time_scaling.periods_T1=1,20 to ask whether the
# periodic cell needs the T_1 bound once the inertial bound holds (at 1 T_1 the inertial bound
# sets T_sim), or time_scaling.inertial_bound=1e-3,5e-4. Several KEY=FAST,SLOW change their keys
# together (two listed conditions, not a grid): e.g. time_scaling.periods_T1=20,80
# time_scaling.inertial_bound=2e-4,1e-3 sets the adaptive clock (a fast base, here T_I of the lower
# bound, slowed wherever the inertial number passes it) against the fixed converged one (README:
# not shown equivalent).
# CI runs `bash bench/rate_convergence/run.sh configs/quick.yaml 50e3 4 2` (reduced but real).
set -euo pipefail
cd "$(dirname "$0")/../.."
config=${1:-configs/quick.yaml}
amplitude=${2:-50.0e3}
cycles=${3:-40}
max=${4:-32}
settings=("${@:5}")
(( ${#settings[@]} )) || settings=(time_scaling.periods_T1=20,40)
keys= levels= fast= slow=
for s in "${settings[@]}"; do
  k=${s%%=*} l=${s#*=}
  keys+=${keys:+,}$k levels+=${levels:+,}$l
  fast+="    $k: ${l%%,*}"$'\n' slow+="    $k: ${l#*,}"$'\n'
done
if (( ${#settings[@]} == 1 )); then
  design="factors:"$'\n'"  $keys: [$levels]"
else
  design="conditions:"$'\n'"  - "${fast#    }"  - "${slow#    }
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=${RATE_OUT:-build/bench-rate}
mkdir -p "$out"
# The study file (rate.h5, made anew each run, copied to rate-<levels>.h5 for trend.py) and its
# replica store (rate.replicas/), which stays: its files are named by their inputs, so a rerun,
# or a setting shared with an earlier pair (40 in 20,40 and 40,80), redoes nothing.
study="$out/rate.h5"
rm -f "$study"
start=$(date +%s)
# Four looks (8 -> 32) let an early run of well-behaved packings decide; RATE_FIXED=1 takes one
# look at [max packings] (a fixed-size design, the error rate the 90% CI states).
looks="8 16 24 32"
[[ -n ${RATE_FIXED:-} ]] && looks=$max
nlooks=$(wc -w <<< "$looks")
for n in $looks; do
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
$design
YAML
  mpirun -np 2 --oversubscribe build/liq ensemble "$out/rate.yaml" -o "$study" --resume -q > /dev/null
  cp "$study" "$out/rate-${levels//,/-}.h5"
  echo "== $config, sigma_d $amplitude Pa, limit $cycles cycles, $keys = $levels, $n packings, $(( $(date +%s) - start )) s so far"
  rc=0
  /usr/bin/python3 bench/rate_convergence/equivalence.py "$study" "$keys" 0.05 "$nlooks" || rc=$?
  (( rc == 0 )) && break
  (( rc != 3 )) && exit "$rc"
  (( n >= max )) && { echo "undecided at $n packings: the mean and its CI above are the answer"; break; }
done
