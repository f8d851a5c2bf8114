# The paper's silty sand with the contact stiffness in modulus form, kn = 2 E_c Rbar, so that a
# size-scaled specimen keeps the soil's skeleton modulus (DESIGN.md section 3). Measured with
# E_c = 150 MPa (configs/monotonic_cu.yaml, Dr 0.4, 100 kPa): initial CU modulus 33 MPa and peak
# q 39 kPa at 5%, against Table 3's 92-98 MPa and 285 kPa: loose frictional spheres are softer
# and weaker than the silty sand; closing that gap is the calibration loop's job, not a guess
# here. Everything else as silty_sand.yaml.
name: silty_sand_modulus
lab:
  specific_gravity: 2.64
  e_min: 0.48
  e_max: 1.01
grading:
  d10: 0.075e-3             # m (see silty_sand.yaml)
  cu: 2.25
  cc: 0.8
particle_density: 2640      # kg/m3
contact:
  normal: {law: linear, E_c: 1.5e8}              # Pa: kn = 2 E_c Rbar
  tangential: {law: coulomb, kappa: 1.0, mu: 0.5}  # ks = kn/kappa (Table 4: kn = ks)
  damping: {law: viscous, beta_n: 0.0, beta_s: 0.0}
  rolling: {law: none}
local_damping: 0.7
