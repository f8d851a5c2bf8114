#!/usr/bin/env bash
# Calibration recovery on DEM targets (issue 14, acceptance 3): at each of K known values of a
# parameter, a truth ensemble (its own packings: another study seed; prepared as shipped)
# makes the target; `liq calibrate` fits it back on packings of its own (study seed k); the
# script counts how many 95% intervals hold the known value out of all K (nominal: 95%; a
# refused fit counts as not holding), then checks that an ill-posed request (two free
# parameters, one target) is refused. Measured with the defaults (README, "Recovery of known
# frictions from DEM targets"): 2 of 5 hold; the two highest frictions are refused, their
# targets beyond what one design about the start reaches.
# Usage: bash bench/calibration/recovery.sh [K] [packings] [KEY=LO:HI:START] [target] [law key=value|-] [replica] [calibrate options ...]
# defaults: 5 points, 4 packings, material.contact.tangential.mu=0.15:0.4:0.26, peak_q, no law
# key, the replica configs/monotonic_cu_calibrated.yaml, and the shipped fit's method
# (--method surface --surface-curved KEY --surface-span 0.3: three levels about the start,
# 0.185-0.335 in mu, a square term in ln peak q). That is the shipped regime: every packing is
# prepared at one friction (mu_prep) that the sliding friction mu does not enter, so the fit's
# trial points shear the very same packings (common random numbers, exactly). The trust-region
# fit (--method lm) is refused there at its start (measured at the first point, 4 packings):
# across mu 0.2475 -> 0.2725 (its central difference, 5% of the prior either side) each
# packing's peak q rises, but by 12-49% (24-170 kPa), so the mean slope is 2.5 standard errors
# from zero, under the rule's 3.
# The earlier default (a rolling friction mu_r in [0, 0.2] against the initial modulus of
# bench/calibration/cu_small.yaml, law material.contact.rolling.law=rrlinear) is refused at its
# start point: over the first 0.05% of strain mu_r moves the modulus less than 3 standard
# errors, as liq calibrate's ill-posed rule says.
# Resumable: rerun the same command and every finished replica is kept (RECOVERY_OUT= another
# store than build/bench-calibration; RECOVERY_FRESH=1 empties it first).
set -euo pipefail
cd "$(dirname "$0")/../.."
K=${1:-5}
packings=${2:-4}
free=${3:-material.contact.tangential.mu=0.15:0.4:0.26}
target=${4:-peak_q}
law=${5:--}
base=$(realpath "${6:-configs/monotonic_cu_calibrated.yaml}")
key=${free%%=*}
shift $(( $# < 6 ? $# : 6 ))
options=("$@")
((${#options[@]})) || options=(--method surface --surface-curved "$key" --surface-span 0.3)
range=${free#*=}
lo=$(echo "$range" | cut -d: -f1)
hi=$(echo "$range" | cut -d: -f2)
law_set=()
law_yaml=""
if [ "$law" != - ]; then
  law_set=(--set "$law")
  law_yaml="  ${law%%=*}: ${law#*=}"
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=${RECOVERY_OUT:-build/bench-calibration}
[ "${RECOVERY_FRESH:-0}" = 1 ] && rm -rf "$out"
mkdir -p "$out"
start=$(date +%s)
for k in $(seq 1 "$K"); do
  # Each point's fit has packings of its own (study seed k), as its truth has (1000 + k): with
  # one fit study for all, its packings' deviation from the material's mean would be shared by
  # every point, and the K intervals would not be K independent trials of the coverage.
  cat > "$out/fit_$k.yaml" <<YAML
name: recovery_fit_$k
seed: $k
base: $base
packings: $packings
YAML
  # Known values spread over the inner 80% of the prior.
  truth=$(/usr/bin/python3 -c "print('%.6g' % ($lo + ($hi - $lo) * (0.1 + 0.8 * ($k - 0.5) / $K)))")
  cat > "$out/truth_$k.yaml" <<YAML
name: recovery_truth_$k
seed: $((1000 + k))
base: $base
packings: $packings
set:
$law_yaml
  $key: $truth
YAML
  mpirun -np 2 build/liq ensemble "$out/truth_$k.yaml" -o "$out/truth_$k.h5" --resume -q 2> /dev/null > /dev/null
  /usr/bin/python3 bench/calibration/truth_target.py "$out/truth_$k.h5" "$target" "$truth" "$key" "$base" \
    > "$out/measured_$k.yaml"
  rc=0
  mpirun -np 2 build/liq calibrate --measured "$out/measured_$k.yaml" --study "$out/fit_$k.yaml" "${law_set[@]}" \
    --free "$free" --target "$target" --test cu "${options[@]}" -o "$out/cal_$k.h5" --resume -q > "$out/cal_$k.log" 2>&1 || rc=$?
  echo "point $k: $key = $truth (exit $rc, $(( $(date +%s) - start )) s so far)"
  grep -E "^  $key|^  $target|^as shipped|refused" "$out/cal_$k.log" || true
done
/usr/bin/python3 bench/calibration/coverage_tally.py "$out" "$K"
# An ill-posed request: a stiffness and a friction for one target.
rc=0
mpirun -np 2 build/liq calibrate --measured "$out/measured_1.yaml" --study "$out/fit_1.yaml" "${law_set[@]}" \
  --free "$free" --free material.contact.normal.E_c=1e8:6e8 --target "$target" --test cu "${options[@]}" -o "$out/ill.h5" \
  > "$out/ill.log" 2>&1 || rc=$?
echo "ill-posed request (2 free, 1 target): exit $rc: $(grep -o 'refused: .*' "$out/ill.log" | head -1)"
[ "$rc" = 2 ] && grep -q "refused: " "$out/ill.log"
