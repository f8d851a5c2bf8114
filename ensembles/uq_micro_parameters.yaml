# Uncertainty in the micro-parameters: contact friction, contact modulus and local damping
# drawn by a Latin hypercube (20 samples) and each run on the same 3 packings of the uncalibrated quick
# replica (two-way 35 kPa). The summary's effects table gives the within-packing slope of
# ln N_L on each parameter with its 95% CI. Each sample has its own DEM density limits
# (Dr is defined against the material's own e_min and e_max), measured once and cached.
name: uq_micro_parameters
seed: 5
base: ../configs/quick_uncalibrated.yaml
packings: 3
sampling:
  design: latin_hypercube
  samples: 20
  parameters:
    material.contact.tangential.mu: {distribution: uniform, min: 0.3, max: 0.7}
    material.contact.normal.E_c: {distribution: lognormal, median: 1.5e8, sigma: 0.3, min: 0.75e8, max: 3.0e8}
    material.local_damping: {distribution: normal, mean: 0.7, sd: 0.05, min: 0.5, max: 0.9}
