#!/usr/bin/env bash
# What a change costs the suite: the README's ctest command (-j2, long tests left out) on two
# builds, back to back, rounds in the order A B B A A B ..., so drift in the machine's speed falls
# on both alike. Each side is a git revision (checked out and built cold in build/bench-suite/<rev>/,
# the build timed: the README's test command builds too) or an existing build directory.
# Every round starts as a fresh clone would: no test cache, no specimen cache, no ctest cost data
# (which reorders tests), so the -j2 schedule is the one CI gets.
# Prints, per side, the median ctest wall time and sum of test times; per test, the median time
# on each side; tests present on one side only; and the difference of the medians.
# Usage: bash bench/suite_time/run.sh A B [rounds] [ctest -R regex]
# e.g.   bash bench/suite_time/run.sh c12490e HEAD 2   (before issue 14 against now)
# CI runs `bash bench/suite_time/run.sh build build 1 '^unit/(anisotropy|criteria)'` (reduced:
# the build against itself on two unit tests; its difference must be noise).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
a=${1:?usage: run.sh A B [rounds] [regex]} b=${2:?usage: run.sh A B [rounds] [regex]}
rounds=${3:-2} regex=${4:-}
out=build/bench-suite
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# A side's build directory: itself if it is one, else a cold build of the revision.
build_of() {
  local side=$1
  if [[ -f $side/CTestTestfile.cmake ]]; then (cd "$side" && pwd); return; fi
  local rev tree
  rev=$(git rev-parse --short "$side^{commit}") || { echo "run.sh: $side is neither a build directory nor a revision" >&2; exit 2; }
  tree=$root/$out/$rev
  if [[ ! -f $tree/build/CTestTestfile.cmake ]]; then
    rm -rf "$tree"
    git worktree add -f --detach "$tree" "$rev" > /dev/null 2>&1
    local t0=$SECONDS
    cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release > /dev/null
    cmake --build "$tree/build" -j"$(nproc)" > "$tree/build.log" 2>&1 || { echo "run.sh: $rev does not build: $tree/build.log" >&2; exit 1; }
    echo "$((SECONDS - t0))" > "$tree/build-seconds"
  fi
  echo "$tree/build"
}
dir_a=$(build_of "$a")
dir_b=$(build_of "$b")
for s in a b; do
  d=dir_$s
  t=${!d}/../build-seconds
  [[ -f $t ]] && echo "build $s (${!s}): cold build $(cat "$t") s on $(nproc) cores"
done

# One round of one side: ctest's per-test lines and its wall time into $out/<side>-<round>.log.
one_round() {
  local side=$1 dir=$2 k=$3 cache
  cache=$(mktemp -d)
  rm -rf "$dir/test-cache" "$dir/Testing/Temporary/CTestCostData.txt"
  local t0
  t0=$(date +%s%N)
  XDG_CACHE_HOME=$cache LIQ_CACHE_DIR=$cache ctest --test-dir "$dir" -j2 -LE long ${regex:+-R "$regex"} \
    > "$out/$side-$k.log" 2>&1 || echo "run.sh: side $side round $k had failures ($out/$side-$k.log)" >&2
  echo "wall $(( ($(date +%s%N) - t0) / 1000000 )) ms" >> "$out/$side-$k.log"
  rm -rf "$cache"
  echo "round $k side $side: $(tail -1 "$out/$side-$k.log")"
}
for ((k = 1; k <= rounds; k++)); do
  if (( k % 2 )); then one_round a "$dir_a" "$k"; one_round b "$dir_b" "$k"
  else one_round b "$dir_b" "$k"; one_round a "$dir_a" "$k"; fi
done
/usr/bin/python3 bench/suite_time/compare.py "$out" "$rounds" "$a" "$b"
