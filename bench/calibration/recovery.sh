#!/usr/bin/env bash
# Calibration recovery on DEM targets (issue 14, acceptance 3): at each of K known values of a
# parameter, a truth ensemble (its own packings: another study seed; prepared as shipped)
# makes the target; `liq calibrate` on the study's packings fits it back; the script counts
# how many 95% intervals hold the known value (nominal: 95%), then checks that an ill-posed
# request (two free parameters, one target) is refused.
# Usage: bash bench/calibration/recovery.sh [K] [packings] [KEY=LO:HI:START] [target] [law key=value]
# defaults: 5 points, 4 packings, material.contact.rolling.mu_r=0:0.2:0.05, initial_modulus,
# material.contact.rolling.law=rrlinear; the replica is bench/calibration/cu_small.yaml.
set -euo pipefail
cd "$(dirname "$0")/../.."
K=${1:-5}
packings=${2:-4}
free=${3:-material.contact.rolling.mu_r=0:0.2:0.05}
target=${4:-initial_modulus}
law=${5:-material.contact.rolling.law=rrlinear}
key=${free%%=*}
range=${free#*=}
lo=$(echo "$range" | cut -d: -f1)
hi=$(echo "$range" | cut -d: -f2)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=build/bench-calibration
rm -rf "$out"
mkdir -p "$out"
base=$PWD/bench/calibration/cu_small.yaml
cat > "$out/fit.yaml" <<YAML
name: recovery_fit
seed: 1
base: $base
packings: $packings
YAML
start=$(date +%s)
for k in $(seq 1 "$K"); do
  # Known values spread over the inner 80% of the prior.
  truth=$(/usr/bin/python3 -c "print('%.6g' % ($lo + ($hi - $lo) * (0.1 + 0.8 * ($k - 0.5) / $K)))")
  cat > "$out/truth_$k.yaml" <<YAML
name: recovery_truth_$k
seed: $((1000 + k))
base: $base
packings: $packings
set:
  ${law%%=*}: ${law#*=}
  $key: $truth
YAML
  mpirun -np 2 build/liq ensemble "$out/truth_$k.yaml" -o "$out/truth_$k.h5" -q 2> /dev/null > /dev/null
  /usr/bin/python3 bench/calibration/truth_target.py "$out/truth_$k.h5" "$target" "$truth" "$key" > "$out/measured_$k.yaml"
  rc=0
  mpirun -np 2 build/liq calibrate --measured "$out/measured_$k.yaml" --study "$out/fit.yaml" --set "$law" \
    --free "$free" --target "$target" --test cu -o "$out/cal_$k.h5" -q > "$out/cal_$k.log" 2>&1 || rc=$?
  echo "point $k: $key = $truth (exit $rc, $(( $(date +%s) - start )) s so far)"
  grep -E "^  $key|^  $target|^as shipped|refused" "$out/cal_$k.log" || true
done
/usr/bin/python3 bench/calibration/coverage_tally.py "$out" "$K"
# An ill-posed request: a stiffness and a friction for one target.
rc=0
mpirun -np 2 build/liq calibrate --measured "$out/measured_1.yaml" --study "$out/fit.yaml" --set "$law" \
  --free "$free" --free material.contact.normal.E_c=1e8:4e8 --target "$target" --test cu -o "$out/ill.h5" > "$out/ill.log" 2>&1 || rc=$?
echo "ill-posed request (2 free, 1 target): exit $rc: $(grep -o 'refused: .*' "$out/ill.log" | head -1)"
[ "$rc" = 2 ] && grep -q "refused: " "$out/ill.log"
