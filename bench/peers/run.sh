#!/usr/bin/env bash
# Peer benchmark: liq against LAMMPS (gran/hooke/history) and LIGGGHTS (hooke/stiffness, tangential
# history) on the very same packing and contact law, one core each, interleaved over several
# rounds in one run; prints the medians and the ratios. Usage:
#   bash bench/peers/run.sh [particles=10000] [steps=2000] [rounds=3]
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-10000}; steps=${2:-2000}; rounds=${3:-3}
skin=2.5e-4
# Normal dashpot per unit effective mass (LAMMPS/LIGGGHTS gamma_n), chosen so that a pair of
# 1.5 mm spheres has e = 0.5: gamma_n = 2*beta*sqrt(kn/m*), beta = -ln e/sqrt(pi^2 + ln^2 e).
gamman=$(awk 'BEGIN{pi=atan2(0,-1); m=2640*4/3*pi*(1.5e-3)^3; ms=m/2; l=log(0.5);
              b=-l/sqrt(pi*pi+l*l); printf "%.6e", 2*b*sqrt(3e8/ms)}')
for p in lammps liggghts; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="${missing:-} $p"
done
if [ -n "${missing:-}" ]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing > /dev/null
fi
[ -x build/liq ] || bash scripts/setup.sh
out=bench/peers/out; mkdir -p "$out"
packing="$out/packing_$n.txt"
if [ ! -f "$packing" ]; then
  echo "generating the packing ($n spheres, solid fraction 0.64)..."
  build/liq bench --particles "$n" --steps 10 --write-packing "$packing" > /dev/null
fi
awk -v density=2640 -f bench/peers/to_data.awk "$packing" > "$out/packing_$n.data"
run_liq() { taskset -c 0 build/liq bench --packing "$packing" --steps "$steps" --skin $skin |
            awk '/particle_steps_per_s/ {print $2}'; }
run_peer() {  # $1 = executable, $2 = deck; the deck's last "Loop time" is the timed run
  (cd "$out" && taskset -c 0 "$1" -in "../$2" -var data "packing_$n.data" -var steps "$steps" \
     -var skin $skin -var gamman "$gamman" -log none -echo none 2>&1) |
    awk -v n="$n" -v k="$steps" '/Loop time of/ {t=$4} END {printf "%.4g\n", n*k/t}'
}
declare -a L G P
for r in $(seq "$rounds"); do
  L+=("$(run_liq)"); P+=("$(run_peer lmp lammps.in)"); G+=("$(run_peer liggghts liggghts.in)")
  echo "round $r: liq ${L[-1]}  lammps ${P[-1]}  liggghts ${G[-1]}  particle-steps/s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
ml=$(median "${L[@]}"); mp=$(median "${P[@]}"); mg=$(median "${G[@]}")
awk -v l="$ml" -v p="$mp" -v g="$mg" -v n="$n" 'BEGIN {
  printf "median particle-steps/s, %d particles, one core: liq %.3g, LAMMPS %.3g, LIGGGHTS %.3g\n", n, l, p, g
  printf "ratio liq/LAMMPS %.2f, liq/LIGGGHTS %.2f, liq/faster peer %.2f\n", l/p, l/g, l/(p > g ? p : g) }'
