# The seed paper's soil as calibrated (issue 14, item 5) to Table 3's lab CU test (peak q 285 kPa,
# initial modulus 98 MPa at 100 kPa), by `OUT=build/bench-calibration-fixed E_C_START=3.44664e8
# MU_START=0.265177 bash bench/calibration/seed_paper.sh 8 2000 no --set
# specimen.preparation=fixed_friction --set "specimen.density_limits=[the table below]"
# --surface-curved material.contact.tangential.mu` (a response surface, square in mu, over a 3x3
# design of E_c and mu on 8 packings of 600 periodic spheres, 10 ensembles of ~250 s and a check
# at 2000 spheres of 1,286 s, ~63 min on 2 cores; README, "The seed paper's fit under one
# preparation friction").
# The as-published material is silty_sand.yaml (Table 4).
# State: a specimen of this material stands for the lab's Dr 0.3 when it is prepared as the fit
# prepared it: one compression at the preparation friction the table below gives for DEM Dr 0.6
# (mu_prep 0.1009, specimen.preparation: fixed_friction), its void ratio its own (e 0.509 is the
# table's for that friction; packings scatter about it, Dr sd ~0.08 at 600 spheres). Configs that
# use it set all three: specimen.relative_density: 0.6, specimen.preparation: fixed_friction and
# specimen.density_limits:
#   [[0, 0.433897], [0.05, 0.471169], [0.1, 0.508606], [0.2, 0.538264], [0.3, 0.56803],
#    [0.5, 0.594338], [1, 0.62133]]
# The "after" and "as shipped" figures below are in-sample (the fit's 8 packings). On 16 fresh
# packings of 600 spheres: peak q 343 kPa, +20% (90% [+1.0%, +39.7%]), initial modulus 97.7 MPa,
# -0.3% (90% [-2.8%, +2.2%]); 1 of the 16 liquefies statically. At 2000 spheres (the size check,
# 8 packings): peak q 307.5 +- 20 kPa, initial modulus 99.1 +- 1.1 MPa (600 / 2000: 0.963
# [0.691, 1.341] and 1.003 [0.960, 1.048]).
# The earlier fit (E_c 3.447e8, mu 0.265) was made on friction-descent packings, whose spread of
# mu_prep at one void ratio split the ensemble between static flow and dilation (README).
# What liq calibrate wrote:
# silty_sand_modulus_calibrated: made by liq calibrate (liq 0.1.0) from /work/main/configs/materials/silty_sand_modulus.yaml
#   liq calibrate --measured configs/measured/seed_paper.yaml --study build/bench-calibration-fixed/study.yaml --free material.contact.normal.E_c=1e8:6e8:3.44664e8 --free material.contact.tangential.mu=0.15:0.6:0.265177 --set specimen.preparation=fixed_friction --set specimen.density_limits=[[0, 0.433897], [0.05, 0.471169], [0.1, 0.508606], [0.2, 0.538264], [0.3, 0.56803], [0.5, 0.594338], [1, 0.62133]] --dem-relative-density 0.6 --default-cv 0.1 --step-fraction 0.05 --max-iterations 30 --max-rounds 3 --check-particles 2000 --method surface --surface-span 0.15 --surface-curved material.contact.tangential.mu -o build/bench-calibration-fixed/cal.h5
# Fitted to configs/measured/seed_paper.yaml at the study's specimen (build/bench-calibration-fixed/study.yaml, 8 packings per point):
#   at DEM relative density 0.6 for the lab's Dr 0.3: a specimen of this material stands for the lab's soil there
#   material.contact.normal.E_c = 3.8514e+08, 95% [1.835e+08, 6e+08] (prior [1e+08, 6e+08])
#   material.contact.tangential.mu = 0.2618, 95% [0.212106, 0.332373] (prior [0.15, 0.6])
#   peak_q: measured 285 +- 28.5 kPa; model before 280.829, after 295.95, as shipped 295.95 +- 46.2116 kPa
#   initial_modulus: measured 98 +- 9.8 MPa; model before 95.2683, after 99.3983, as shipped 99.3983 +- 1.92672 MPa
#   chi2 0.0823443 -> 0.0602773 (0 degrees of freedom); as shipped consistent with the fit
name: silty_sand_calibrated
lab:
  specific_gravity: 2.64
  e_min: 0.48
  e_max: 1.01
grading:
  d10: 7.5e-05
  cu: 2.25
  cc: 0.8
particle_density: 2640
contact:
  normal:
    law: linear
    E_c: 3.8514e+08
  damping:
    law: viscous
    beta_n: 0
    beta_s: 0
  tangential:
    law: coulomb
    kappa: 1
    mu: 0.2618
  rolling:
    law: none
local_damping: 0.7
