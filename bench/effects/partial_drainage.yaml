# Partial drainage through the specimen's ends against the exact undrained constraint, on the
# same packings of the quick replica at 1 Hz: at the top of the prior (k = 6.5e-9 m/s, closed
# valves: a held pore pressure relaxes by at most 2% per cycle at 0.5 Hz) and at ten times it
# (k = 6.5e-8 m/s, outside the prior: valves slightly open), which shows what the law can move.
name: effect_partial_drainage
seed: 12
base: ../../configs/quick_uncalibrated.yaml
packings: 8
set:
  loading.cycles: 30
factors:
  drainage: ["{law: undrained}", "{law: partial, permeability: 6.5e-9}",
             "{law: partial, permeability: 6.5e-8}"]
