#!/usr/bin/env bash
# Coverage study of the censored intervals (issue 11): builds coverage_study in build/ (after
# scripts/setup.sh) and runs it on one core; the exit code is the study's (0 = the pass
# criteria hold). The output is also kept in build/coverage.txt.
#   bash bench/coverage/run.sh [--draws K] [--seed S] [--band]   (default 4000 draws per cell;
#   --band: also the resistance curve band, pointwise, ~4x slower)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
[ -f "$root/build/CMakeCache.txt" ] || bash "$root/scripts/setup.sh"
cmake --build "$root/build" --target coverage_study -j1 > /dev/null
set +e
"$root/build/coverage_study" "$@" | tee "$root/build/coverage.txt"
exit "${PIPESTATUS[0]}"
