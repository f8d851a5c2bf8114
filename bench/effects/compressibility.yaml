# A compressible pore fluid against the exact undrained constraint, on the same packings of the
# quick replica: at the bottom of the prior (K_f = 6e8 Pa, Skempton's B ~ 0.98 for this
# skeleton, the lab's acceptance) and at a tenth of it (K_f = 6e7 Pa, B ~ 0.8, outside the
# prior: an unsaturated specimen), which shows what the law can move.
name: effect_compressibility
seed: 12
base: ../../configs/quick_uncalibrated.yaml
packings: 8
set:
  loading.cycles: 30
factors:
  drainage: ["{law: undrained}", "{law: compressible, K_f: 6.0e8}", "{law: compressible, K_f: 6.0e7}"]
