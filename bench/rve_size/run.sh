#!/usr/bin/env bash
# N_L against specimen size (issue 14, item 7): one cyclic condition on periodic specimens of
# several sizes, independent packings at each, then rve_size.py: the censored median N_L, the
# between-packing sigma of ln N_L and the median ru after 5 cycles, each with a 95% CI, the cost
# per replica, and each size's median against the largest's (the ratio's CI), which names the
# smallest representative size.
# Usage: bash bench/rve_size/run.sh [config] [sigma_d Pa] [cycle limit] [SIZE:PACKINGS,...] [KEY=VALUE]...
# defaults: configs/quick.yaml (the calibrated material), 50e3 (CSR 0.25), 40,
# 600:30,2000:30,6000:10; every KEY=VALUE is set on every replica (e.g. material=... for another
# material, time_scaling.periods_T1=...). The quick config gives its density limits (the
# calibration's frozen table) and one preparation friction (mu_prep 0.1009 for DEM Dr 0.6), so
# every size is prepared alike, each packing to its own void ratio.
# Each size is its own study (out/rve_<size>.h5), resumed when rerun: a stopped run loses no
# finished replica. ~15-60 s per 600-sphere replica on one core at 20 T_1.
# CI runs it reduced but real: 300:3,600:3 after the friction descent and 300:3 as shipped, 3 cycles.
set -euo pipefail
cd "$(dirname "$0")/../.."
config=${1:-configs/quick.yaml}
amplitude=${2:-50.0e3}
cycles=${3:-40}
sizes=${4:-600:30,2000:30,6000:10}
shift $(( $# > 4 ? 4 : $# )) || true
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=${RVE_OUT:-build/bench-rve}
mkdir -p "$out"
files=()
for entry in ${sizes//,/ }; do
  n=${entry%%:*}
  packings=${entry#*:}
  {
    echo "name: rve_$n"
    echo "seed: $(( 7000 + n ))"  # every size its own packings: sizes never share a seed
    echo "base: $PWD/$config"
    echo "packings: $packings"
    echo "set:"
    echo "  specimen.geometry: periodic"
    echo "  specimen.particles: $n"
    echo "  loading.amplitude: $amplitude"
    echo "  loading.cycles: $cycles"
    echo "  output.vtk_dir: \"\""
    for kv in "$@"; do echo "  ${kv%%=*}: ${kv#*=}"; done
  } > "$out/rve_$n.yaml"
  start=$(date +%s)
  mpirun -np 2 --oversubscribe build/liq ensemble "$out/rve_$n.yaml" -o "$out/rve_$n.h5" --resume -q > /dev/null
  echo "== $n spheres, $packings packings: $(( $(date +%s) - start )) s"
  files+=("$out/rve_$n.h5")
done
/usr/bin/python3 bench/rve_size/rve_size.py "${files[@]}"
