# The ensemble behind `liq calibrate` on the seed paper's CU test: the monotonic CU config
# (configs/monotonic_cu.yaml, 600 periodic spheres to 5% axial strain) on the same packings at
# every trial point; the measured test sets sigma'_3c and Dr (100 kPa, 0.3). About 100 s per
# replica on one core, so one trial point is ~packings x 100 s / ranks.
#   mpirun -np 2 liq calibrate --measured configs/measured/seed_paper.yaml \
#     --study ensembles/calibration_cu.yaml --set material.contact.rolling.law=rrlinear \
#     --free material.contact.normal.E_c=1e8:2e9:4.5e8 --free material.contact.rolling.mu_r=0:0.5:0.05 \
#     -o calibration.h5
name: calibration_cu
seed: 314
base: ../configs/monotonic_cu.yaml
packings: 4
