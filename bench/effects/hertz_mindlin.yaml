# A Hertz-Mindlin skeleton against the baseline linear one, on the same packings of the quick
# replica (both slots change, so the factor is the whole contact model). G = 3.5e9 Pa (inside
# the prior [1e8, 3e10]) gives Hertz contacts at the consolidated specimen's mean overlap about
# the tangent stiffness of the linear law's kn = 2 E_c Rbar at E_c = 150 MPa, so the change is
# the stress dependence (k ~ Fn^(1/3)) and Mindlin's shear law, not a softer or stiffer
# skeleton. Each model has its own DEM density limits (Dr 0.4 against each one's e_min, e_max).
name: effect_hertz_mindlin
seed: 12
base: ../../configs/quick_uncalibrated.yaml
packings: 8
set:
  loading.cycles: 30
factors:
  material.contact:
    - "{normal: {law: linear, E_c: 1.5e8}, tangential: {law: coulomb, kappa: 1.0, mu: 0.5},
        damping: {law: viscous, beta_n: 0.0, beta_s: 0.0}, rolling: {law: none}}"
    - "{normal: {law: hertz, G: 3.5e9, nu: 0.25}, tangential: {law: mindlin, G: 3.5e9, nu: 0.25,
        mu: 0.5}, damping: {law: viscous, beta_n: 0.0, beta_s: 0.0}, rolling: {law: none}}"
