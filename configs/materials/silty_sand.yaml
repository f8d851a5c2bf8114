# Silty sand of the seed paper: lab properties (Table 1) and the PFC micro-parameters as the
# paper gives them (Table 4). Units SI.
#
# Conflicts in the paper, recorded here rather than silently chosen (DESIGN.md section 3):
#  - friction: the text says the trial-and-error calibration settled on 1.7 (section 3.4),
#    Table 4 says 0.5. Table 4 is used here.
#  - stiffness: Table 4's kn = ks = 3e8 N/m with millimetre particles makes a skeleton of order
#    10 GPa, about 100x the 92-98 MPa initial modulus of Table 3. Replicas that must match the
#    soil use the contact-modulus form instead (silty_sand_modulus.yaml); this file keeps
#    Table 4 as published.
#  - the grading curve is Figure 1 (not in the text); Table 1 gives Cu and Cc only. D10 is
#    taken as 0.075 mm (the sand/silt boundary, a silty fine sand), so D30 = 0.101 mm,
#    D50 ~ 0.142 mm, D60 = 0.169 mm.
name: silty_sand
lab:                        # Table 1
  specific_gravity: 2.64
  e_min: 0.48
  e_max: 1.01
grading:                    # Table 1: Cu = D60/D10, Cc = D30^2/(D10 D60)
  d10: 0.075e-3             # m
  cu: 2.25
  cc: 0.8
particle_density: 2640      # kg/m3 (Table 4; Gs * 1000)
contact:                    # PFC linear model, Table 4
  normal: {law: linear, kn: 3.0e8}              # N/m per contact
  tangential: {law: coulomb, ks: 3.0e8, mu: 0.5}  # N/m, friction (Table 4; text: 1.7)
  damping: {law: viscous, beta_n: 0.0, beta_s: 0.0}
  rolling: {law: none}
local_damping: 0.7          # Table 4
# Walls (platens, membrane): the particles' springs, no friction (the default when omitted).
