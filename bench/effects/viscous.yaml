# The pore water's viscous interaction, drag and lubrication together at the top of their priors
# (eta = 1.3e-3 Pa s, water at 10 C; roughness h_min = 1e-3 R*, the prior's most lubricated end)
# against none, at 0.5, 1 and 2.5 Hz, on the same packings of the quick replica. Without them the
# three frequencies are one computation per packing; with them, each its own replica (both read
# the physical clock). d ln N_L / d ln f = (paired change 0.5 -> 2.5 Hz) / ln 5.
name: effect_viscous
seed: 12
base: ../../configs/quick_uncalibrated.yaml
packings: 8
set:
  loading.cycles: 30
factors:
  material.effects: ["[]", "[{effect: fluid_drag, eta: 1.3e-3},
                         {effect: lubrication, eta: 1.3e-3, h_min: 1.0e-3}]"]
  loading.frequency: [0.5, 1.0, 2.5]
