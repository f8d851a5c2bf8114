#!/usr/bin/env bash
# Cost grows linearly? liq bench at 10,000 and 100,000 particles, interleaved on one core over
# several rounds (this machine's speed drifts, so only same-session ratios mean anything);
# prints the medians and the ratio. Packings come from bench/peers/out (made on first use).
#   bash bench/scaling.sh [rounds=3]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
[ -x build/liq ] || bash scripts/setup.sh
out=bench/peers/out; mkdir -p "$out"
for n in 10000 100000; do
  [ -f "$out/packing_$n.txt" ] || build/liq bench --particles $n --steps 10 --write-packing "$out/packing_$n.txt" > /dev/null
done
run() { taskset -c 0 build/liq bench --packing "$out/packing_$1.txt" --steps "$2" | awk '/particle_steps_per_s/ {print $2}'; }
declare -a S L
for r in $(seq "$rounds"); do
  S+=("$(run 10000 2000)"); L+=("$(run 100000 400)")
  echo "round $r: 10,000 particles ${S[-1]}, 100,000 particles ${L[-1]} particle-steps/s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
awk -v s="$(median "${S[@]}")" -v l="$(median "${L[@]}")" 'BEGIN {
  printf "median: %.3g at 10,000, %.3g at 100,000: the larger run keeps %.0f%% of the throughput\n", s, l, 100*l/s }'
