# Table 2's train loads (tests 1-3: q_s 30 kPa applied drained, then a biased sine of sigma_d
# 10 / 15 / 20 kPa at 1 Hz, sigma'_3c 100 kPa) on the loop's periodic specimen (600 spheres) of
# the calibrated material at the DEM density standing for the lab's Dr 0.3
# (configs/train_load_periodic.yaml), on the same 8 packings at every sigma_d (paired): whether any
# replica flows on first loading and whether N_L falls as sigma_d rises (issue 14, acceptance 4).
#   mpirun -np 2 liq ensemble ensembles/table2_periodic.yaml -o table2_periodic.h5
name: table2_periodic
seed: 2025
base: ../configs/train_load_periodic.yaml
packings: 8
set:
  loading.cycles: 150         # cycle limit (the lab's counts: 59-170): replicas still standing are right-censored
  output.vtk_dir: ""
factors:
  loading.amplitude: [10.0e3, 15.0e3, 20.0e3]   # sigma_d, Pa (tests 1-3)
