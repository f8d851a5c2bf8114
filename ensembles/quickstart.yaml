# Quick start: the quick replica (600 periodic spheres of the calibrated silty sand at the DEM
# density that stands for the lab's Dr 0.3, two-way seismic-like loading at 1 Hz) at three
# cyclic stress ratios, on the same four packings each (common random numbers). About 8 minutes
# under `mpirun -np 2` (160 T_1); the summary table gives N_L with 95% CIs per CSR and the resistance
# curve CSR = a N^-b through the three levels. 600 spheres is a smoke-test size (README).
name: quickstart
seed: 2026
base: ../configs/quick.yaml
packings: 4
set:
  loading.cycles: 30          # cycle limit: replicas still standing are right-censored
factors:
  loading.amplitude: [40.0e3, 50.0e3, 60.0e3]   # sigma_d, Pa (CSR 0.2, 0.25, 0.3)
