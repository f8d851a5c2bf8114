#!/usr/bin/env bash
# The loop's proof (issue 16, item 3; acceptance 1 and 2): synthetic data made by `liq synth` with
# an effect the file does not declare, on packings disjoint from the loop's, at another specimen
# size and with the base parameters perturbed, noise sigma_lnN 0.3; `liq loop`, untold, must name
# the effect and bring the RMSE of ln N_L to <= 1.5x the realised noise; a change outside the
# library must come out unexplained or none; noise-only draws must add an effect in <= 10%
# (Clopper-Pearson 95% upper bound <= 12%), and the one null draw on packings of its own must
# add none. One loop store serves every case: the model's base
# and signature runs are computed once and reused; each case adds its data's judgement and, when
# it names a winner, one run with it. Resumable: rerun the same command after a stop.
# Usage: bash bench/loop/run.sh [packings=8] [cycles=30] [case]...
#   case NAME=VALUE  data made with a loop candidate at that magnitude (liq loop --help);
#   case outside     data made with a change outside the library ($OUTSIDE);
#   case null        data made with no effect (one null draw on packings of its own), and the null
#                    case's rate by $NULL_DRAWS parametric-bootstrap draws (liq loop --null-draws).
#   default cases: rate_friction=0.015 partial_drainage=5e-8 hertz_mindlin=1 fluid_drag=0.15 outside null
#   (magnitudes between the measured ones: the loop interpolates its signatures)
# Environment (defaults): SYNTH_PARTICLES (800) and LOOP_PARTICLES (600); FREQUENCIES ("0.5, 1.0,
# 2.5") and AMPLITUDES ("35.0e3, 45.0e3") of the data; CANDIDATES (every one); MAGNITUDES (3);
# PRIORS, wider priors given to the loop for the proof ("fluid_drag=0:0.2
# partial_drainage=0:1e-7": at water's viscosity and closed valves neither moves N_L beyond the
# noise); PERTURB, the base keys of the data's truth ("material.contact.normal.E_c=1.545e8
# material.contact.tangential.mu=0.51", +3% and +2%); OUTSIDE ("material.grading.cu=3.0");
# NOISE (0.3); NULL_DRAWS (500); OUT (build/bench-loop).
# CI runs it reduced but real (one effect at two magnitudes, one null draw, ~90 s):
#   PERTURB= CANDIDATES=compressibility PRIORS=compressibility=0:1.67e-8 MAGNITUDES=2 \
#   FREQUENCIES=1.0 AMPLITUDES="30.0e3, 37.5e3, 45.0e3" SYNTH_PARTICLES=600 NULL_DRAWS=1 \
#   bash bench/loop/run.sh 2 10 compressibility=1.67e-8 null
set -euo pipefail
cd "$(dirname "$0")/../.."
packings=${1:-8}
cycles=${2:-30}
shift $(( $# > 2 ? 2 : $# )) || true
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(rate_friction=0.015 partial_drainage=5e-8 hertz_mindlin=1 fluid_drag=0.15 outside null)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=${OUT:-build/bench-loop}
synth_n=${SYNTH_PARTICLES:-800}
loop_n=${LOOP_PARTICLES:-600}
freqs=${FREQUENCIES:-0.5, 1.0, 2.5}
amps=${AMPLITUDES:-35.0e3, 45.0e3}
magnitudes=${MAGNITUDES:-3}
priors=${PRIORS-fluid_drag=0:0.2 partial_drainage=0:1e-7}
perturb=${PERTURB-material.contact.normal.E_c=1.545e8 material.contact.tangential.mu=0.51}
outside=${OUTSIDE:-material.grading.cu=3.0}
noise=${NOISE:-0.3}
null_draws=${NULL_DRAWS:-500}
mkdir -p "$out"
{
  echo "name: loop_synth"
  echo "seed: 7"
  echo "base: $PWD/configs/quick_uncalibrated.yaml"
  echo "packings: $packings"
  echo "set:"
  echo "  specimen.particles: $synth_n"
  echo "  loading.cycles: $cycles"
  echo "factors:"
  echo "  loading.frequency: [$freqs]"
  echo "  loading.amplitude: [$amps]"
} > "$out/synth_study.yaml"
{
  echo "name: loop_model"
  echo "seed: 3"
  echo "base: $PWD/configs/quick_uncalibrated.yaml"
  echo "packings: $packings"
  echo "set:"
  echo "  specimen.particles: $loop_n"
  echo "  loading.cycles: $cycles"
} > "$out/loop_study.yaml"
loop_args=(--study "$out/loop_study.yaml" --store "$out/loop.replicas" --resume --magnitudes "$magnitudes")
for c in ${CANDIDATES:-}; do loop_args+=(--candidate "$c"); done
for p in $priors; do loop_args+=(--prior "$p"); done
synth_set=()
for kv in $perturb; do synth_set+=(--set "$kv"); done
summary=()
for case in "${cases[@]}"; do
  label=${case%%=*}
  args=("${synth_set[@]}")
  case_noise=$noise
  extra=()
  if [ "$case" = outside ]; then
    for kv in $outside; do args+=(--set "$kv"); done
  elif [ "$case" = null ]; then
    extra=(--null-draws "$null_draws")
  else
    args+=(--effect "$case")
  fi
  start=$(date +%s)
  line=$(mpirun -np 2 --oversubscribe build/liq synth --study "$out/synth_study.yaml" "${args[@]}" --noise "$case_noise" \
           --seed 1 --resume -q -o "$out/data_$label.yaml" | tail -n 1)
  rms=$(sed -n 's/.*realised noise rms \([0-9.e+-]*\).*/\1/p' <<< "$line")
  echo "== $case: $line ($(( $(date +%s) - start )) s)"
  start=$(date +%s)
  mpirun -np 2 --oversubscribe build/liq loop --measured "$out/data_$label.yaml" "${loop_args[@]}" "${extra[@]}" \
    -o "$out/loop_$label.h5" | tee "$out/loop_$label.txt" | tail -n 1
  echo "   ($(( $(date +%s) - start )) s)"
  summary+=("$case:$rms:$out/loop_$label.h5")
done
/usr/bin/python3 bench/loop/judge.py "${summary[@]}"
