# Rolling resistance on and off (PFC rrlinear, mu_r = 0.3, inside its prior [0, 0.5]) on the
# same packings of the quick replica: the summary's effects table gives the paired change of
# ln N_L with its 95% CI. Each contact model has its own DEM density limits, so "Dr 0.4" is
# relative to each material's own e_min and e_max (measured once and cached).
name: effect_rolling
seed: 12
base: ../../configs/quick_uncalibrated.yaml
packings: 8
set:
  loading.cycles: 30
factors:
  material.contact.rolling: ["{law: none}", "{law: rrlinear, mu_r: 0.3}"]
