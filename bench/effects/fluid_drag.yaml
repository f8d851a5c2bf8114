# Pore-fluid drag at the top of its prior (eta = 1.3e-3 Pa s, water at 10 C) against none, at
# 0.5, 1 and 2.5 Hz, on the same packings of the quick replica. Without the drag the three
# frequencies are one computation per packing; with it, each its own replica (it reads the
# physical clock). d ln N_L / d ln f = (paired change 0.5 -> 2.5 Hz) / ln 5.
name: effect_fluid_drag
seed: 12
base: ../../configs/quick_uncalibrated.yaml
packings: 8
set:
  loading.cycles: 30
factors:
  material.effects: ["[]", "[{effect: fluid_drag, eta: 1.3e-3}]"]
  loading.frequency: [0.5, 1.0, 2.5]
