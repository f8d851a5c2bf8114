#!/usr/bin/env bash
# Cost of the contact laws and effects (issue 12, acceptance 2-3): `liq bench` on the bench
# packing with each `--law` (baseline, rolling, hertz_mindlin, rate_friction, lubrication),
# interleaved round by round on one core, and optionally the baseline of another build (e.g. the
# previous main, to show the change costs nothing). Prints each median and its ratio to the
# baseline of this build.
# Usage: bash bench/laws.sh [rounds=7] [other_liq]; LAWS="baseline rolling" narrows the list.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-7}
other=${2:-}
laws=(${LAWS:-baseline rolling hertz_mindlin rate_friction lubrication})
pack=bench/peers/out/bench_10000.pack
mkdir -p bench/peers/out
[ -f "$pack" ] || build/liq bench --particles 10000 --steps 10 --write-packing "$pack" > /dev/null
rate() { taskset -c 0 "$@" --packing "$pack" --steps 2000 | awk '/particle_steps_per_s/{print $2}'; }
declare -A runs
for ((r = 0; r < rounds; ++r)); do
  for law in "${laws[@]}"; do runs[$law]+="$(rate build/liq bench --law "$law") "; done
  [ -z "$other" ] || runs[other]+="$(rate "$other" bench) "
done
median() { printf '%s\n' $@ | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
mb=$(median ${runs[${laws[0]}]})
for law in "${laws[@]}"; do
  m=$(median ${runs[$law]})
  printf '%-14s (this build): %s particle-steps/s  [%s]  /%s %s\n' "$law" "$m" "${runs[$law]% }" \
    "${laws[0]}" "$(awk -v a="$m" -v b="$mb" 'BEGIN{printf "%.3f", a/b}')"
done
if [ -n "$other" ]; then
  mp=$(median ${runs[other]})
  printf 'baseline (%s): %s particle-steps/s  [%s]  this/other %s\n' "$other" "$mp" \
    "${runs[other]% }" "$(awk -v a="$mb" -v b="$mp" 'BEGIN{printf "%.3f", a/b}')"
fi
