# A frequency x amplitude x density grid under the biased train wave on periodic specimens
# (600 spheres, as the uncalibrated quick replica, with the paper's 30 kPa static deviator): four CSR levels
# per (Dr, f) group, so each group gets a resistance curve with CRR15. The three frequencies
# resolve to identical replicas (no effect carries a physical time), so they run once and
# the summary says so: 2 x 4 x 5 = 40 distinct replicas of 120 in the table.
name: grid_frequency_amplitude_density
seed: 11
base: ../configs/quick_uncalibrated.yaml
packings: 5
set:
  static_shear.q: 30.0e3
  loading.waveform: biased_sine
  loading.cycles: 150
  liquefaction.primary: auto      # biased wave: peak axial strain >= 2.5%
factors:
  specimen.relative_density: [0.3, 0.5]
  loading.frequency: [0.5, 1.0, 2.5]
  loading.amplitude: [15.0e3, 20.0e3, 25.0e3, 30.0e3]
