#!/usr/bin/env bash
# The seed paper's calibration (issue 14, items 4-5): `liq calibrate` fits the contact modulus
# E_c and the sliding friction mu to Table 3's lab CU test (peak q 285 kPa, initial modulus
# 98 MPa, at 100 kPa) on the packings of ensembles/calibration_cu.yaml, then runs the solution
# as shipped at a second, larger periodic size (--check-particles) and prints each target's
# ratio between the sizes. The DEM specimen stands for the lab's Dr 0.3 at DEM Dr 0.6
# (--dem-relative-density): at DEM Dr 0.3-0.5 the packings split between flow (peak q 5-30 kPa)
# and strong dilation (0.8-2 MPa), so an ensemble mean of peak q has a se of 30-60% and no fit
# can place it within 10% (README); at Dr 0.6 every packing dilates moderately (peak q cv ~0.4,
# initial modulus cv ~0.1). Priors: E_c 0.1-0.6 GPa; mu 0.15-0.6 (Table 4's 0.5 inside; the
# text's 1.7 outside); no rolling resistance (the paper's model has none, and at a fixed Dr it
# loosens the packing: README). The fit is a response surface (--method surface): E_c prepares
# new packings at every trial point, so the model is not smooth in it; the surface runs a 3x3
# design about the start with a half-span of 0.15 prior widths (ln peak q is concave in mu over
# wider spans), fits ln peak q and ln E_i as planes, solves them for the targets and checks the
# solution with one more ensemble.
# Usage: bash bench/calibration/seed_paper.sh [packings] [check particles] [install] [calibrate options ...]
# defaults: 8 packings, check at 2000 spheres; `install` copies the calibrated material to
# configs/materials/silty_sand_calibrated.yaml (the full run only). Later arguments go to liq
# calibrate (a reduced run: --set specimen.particles=400 --set loading.axial_strain=0.005).
# E_C_START and MU_START move the start point (defaults 3e8 Pa and 0.32, the earlier fit's; the
# shipped fit's command, from 3.44664e8 and 0.265177 under fixed_friction, is in its material's header).
# Resumable: a stopped run (or one with more options) reruns nothing finished.
# CI runs `OUT=build/bench-calibration-reduced bash bench/calibration/seed_paper.sh 2 600 no --set specimen.particles=400 --set
# loading.axial_strain=0.005 --max-iterations 2` (reduced but real: it may end refused or not
# converged, which the script reports).
set -euo pipefail
cd "$(dirname "$0")/../.."
packings=${1:-8}
check=${2:-2000}
install=${3:-no}
shift $(( $# < 3 ? $# : 3 ))
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=${OUT:-build/bench-calibration-seed-paper}  # another OUT keeps a reduced run apart
mkdir -p "$out"
sed -e "s#^base: .*#base: $PWD/configs/monotonic_cu.yaml#" -e "s#^packings: .*#packings: $packings#" \
  ensembles/calibration_cu.yaml > "$out/study.yaml"
start=$(date +%s)
rc=0
mpirun -np 2 --oversubscribe build/liq calibrate --measured configs/measured/seed_paper.yaml \
  --study "$out/study.yaml" \
  --dem-relative-density 0.6 --free material.contact.normal.E_c=1e8:6e8:${E_C_START:-3e8} \
  --free material.contact.tangential.mu=0.15:0.6:${MU_START:-0.32} --method surface --surface-span 0.15 \
  --check-particles "$check" --resume "$@" -o "$out/cal.h5" || rc=$?
echo "== liq calibrate: exit $rc after $(( $(date +%s) - start )) s ($packings packings, check at $check spheres)"
case $rc in
  0) ;;
  2|3) echo "== not fitted (2: refused, 3: not converged or inconsistent): no material installed"; exit 0 ;;
  *) exit "$rc" ;;
esac
if [ "$install" = install ]; then
  cp "$out/cal.material.yaml" configs/materials/silty_sand_calibrated.yaml
  echo "== installed configs/materials/silty_sand_calibrated.yaml"
fi
