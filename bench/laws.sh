#!/usr/bin/env bash
# Cost of the contact laws (issue 12, acceptance 2-3): `liq bench` on the bench packing with the
# baseline model and with rolling resistance, interleaved on one core, and optionally the
# baseline of another build (e.g. the previous main, to show the change costs nothing).
# Usage: bash bench/laws.sh [rounds=7] [other_liq]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-7}
other=${2:-}
pack=bench/peers/out/bench_10000.pack
mkdir -p bench/peers/out
[ -f "$pack" ] || build/liq bench --particles 10000 --steps 10 --write-packing "$pack" > /dev/null
rate() { taskset -c 0 "$@" --packing "$pack" --steps 2000 | awk '/particle_steps_per_s/{print $2}'; }
declare -a base roll prev
for ((r = 0; r < rounds; ++r)); do
  base+=("$(rate build/liq bench --law baseline)")
  roll+=("$(rate build/liq bench --law rolling)")
  [ -z "$other" ] || prev+=("$(rate "$other" bench)")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
mb=$(median "${base[@]}"); mr=$(median "${roll[@]}")
echo "baseline (this build): $mb particle-steps/s  [${base[*]}]"
echo "rolling  (this build): $mr particle-steps/s  [${roll[*]}]  rolling/baseline $(awk -v a="$mr" -v b="$mb" 'BEGIN{printf "%.3f", a/b}')"
if [ -n "$other" ]; then
  mp=$(median "${prev[@]}")
  echo "baseline ($other): $mp particle-steps/s  [${prev[*]}]  this/other $(awk -v a="$mb" -v b="$mp" 'BEGIN{printf "%.3f", a/b}')"
fi
