# The seed paper's soil as calibrated (issue 14, item 5) to Table 3's lab CU test (peak q 285 kPa,
# initial modulus 98 MPa at 100 kPa), by `OUT=build/bench-calibration-dense bash
# bench/calibration/seed_paper.sh 8 0 no --max-rounds 1` (a response surface over a 3x3 design
# of E_c and mu on 8 packings of 600 periodic spheres, 10 ensembles, ~37 min on 2 cores; README,
# "The seed paper's fit at DEM Dr 0.6"). The as-published material is silty_sand.yaml (Table 4).
# State: a specimen of this material stands for the lab's Dr 0.3 at DEM Dr 0.6 against the
# density limits the fit froze, i.e. e 0.509 at 100 kPa; configs that use it set both
# (specimen.relative_density: 0.6 and specimen.density_limits: the table below):
#   [[0, 0.433897], [0.05, 0.471169], [0.1, 0.508606], [0.2, 0.538264], [0.3, 0.56803],
#    [0.5, 0.594338], [1, 0.62133]]
# Limits re-measured at the solution (one packing per friction) came out 0.009-0.012 higher in
# e, a target e 0.010 looser, and there the peak q is 182 +- 30 kPa (initial modulus 82.9 +-
# 3.1 MPa): liq calibrate's as-shipped check therefore reads "NOT consistent" below. In this
# regime the peak is that sensitive to the void ratio, so the state ships as the void ratio.
# What liq calibrate wrote:
# silty_sand_modulus_calibrated: made by liq calibrate (liq 0.1.0) from /work/main/configs/materials/silty_sand_modulus.yaml
#   liq calibrate --measured configs/measured/seed_paper.yaml --study build/bench-calibration-dense/study.yaml --free material.contact.normal.E_c=1e8:6e8:3e8 --free material.contact.tangential.mu=0.15:0.6:0.32 --dem-relative-density 0.6 --default-cv 0.1 --step-fraction 0.05 --max-iterations 30 --max-rounds 1 --method surface --surface-span 0.15 -o build/bench-calibration-dense/cal.h5
# Fitted to configs/measured/seed_paper.yaml at the study's specimen (build/bench-calibration-dense/study.yaml, 8 packings per point):
#   at DEM relative density 0.6 for the lab's Dr 0.3: a specimen of this material stands for the lab's soil at that Dr
#   material.contact.normal.E_c = 3.44664e+08, 95% [2.25479e+08, 4.81975e+08] (prior [1e+08, 6e+08])
#   material.contact.tangential.mu = 0.265177, 95% [0.157596, 0.342582] (prior [0.15, 0.6])
#   peak_q: measured 285 +- 28.5 kPa; model before 401.639, after 297.486, as shipped 181.562 +- 30.0244 kPa
#   initial_modulus: measured 98 +- 9.8 MPa; model before 93.3354, after 94.6814, as shipped 82.8781 +- 3.1415 MPa
#   chi2 4.05831 -> 0.125023 (0 degrees of freedom); as shipped NOT consistent with the fit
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
    E_c: 3.44664e+08
  damping:
    law: viscous
    beta_n: 0
    beta_s: 0
  tangential:
    law: coulomb
    kappa: 1
    mu: 0.265177
  rolling:
    law: none
local_damping: 0.7
