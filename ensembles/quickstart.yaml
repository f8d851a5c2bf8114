# Quick start: the quick replica (600 periodic spheres of loose silty sand, Dr 0.4, two-way
# seismic-like loading at 1 Hz) at three cyclic stress ratios, on the same four packings each
# (common random numbers). A few minutes under `mpirun -np 2`; the summary table gives N_L with
# 95% CIs per CSR and the resistance curve CSR = a N^-b through the three levels.
name: quickstart
seed: 2026
base: ../configs/quick.yaml
packings: 4
set:
  loading.cycles: 30          # cycle limit: replicas still standing are right-censored
factors:
  loading.amplitude: [30.0e3, 37.5e3, 45.0e3]   # sigma_d, Pa (CSR 0.15, 0.1875, 0.225)
