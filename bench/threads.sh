#!/usr/bin/env bash
# Threads within a replica (issue 15, item 4): `liq bench` on one dense periodic packing at 1
# and at N threads, alternating, ROUNDS rounds each; prints the median wall time of each, their
# ratio, and checks that every run ends in the same state digest (the same bits).
# Usage: bash bench/threads.sh [particles=12000] [threads=2] [steps=3000] [rounds=3]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-12000}; t=${2:-2}; steps=${3:-3000}; rounds=${4:-3}
pk=build/bench-threads-$n.txt
[[ -s $pk ]] || build/liq bench --particles "$n" --steps 10 --write-packing "$pk" > /dev/null
one=(); many=(); digests=()
for ((r = 0; r < rounds; ++r)); do
  for k in 1 "$t"; do
    out=$(build/liq bench --packing "$pk" --steps "$steps" --threads "$k")
    w=$(sed -n 's/.*wall_s: \([0-9.]*\).*/\1/p' <<< "$out")
    digests+=("$(sed -n 's/.*state_digest: \([0-9a-f]*\).*/\1/p' <<< "$out")")
    if [[ $k == 1 ]]; then one+=("$w"); else many+=("$w"); fi
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
m1=$(median "${one[@]}"); mt=$(median "${many[@]}")
echo "== $n spheres, $steps steps, $rounds rounds: 1 thread ${one[*]} s (median $m1), $t threads ${many[*]} s (median $mt)"
awk -v a="$m1" -v b="$mt" -v t="$t" 'BEGIN {printf "speed-up at %d threads: %.2fx\n", t, a / b}'
if [[ $(printf '%s\n' "${digests[@]}" | sort -u | wc -l) == 1 ]]; then
  echo "state digest ${digests[0]} in all $(( 2 * rounds )) runs: the same bits"
else
  echo "state digests differ: ${digests[*]}"; exit 1
fi
