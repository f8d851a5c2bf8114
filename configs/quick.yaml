# Quick replica: a small periodic specimen (600 spheres) of the calibrated silty sand
# (materials/silty_sand_calibrated.yaml) at the DEM density that stands for the lab's Dr 0.3
# (DEM Dr 0.6 against the calibration's frozen density limits: one compression at their
# friction for it, mu_prep 0.1009), consolidated to
# 100 kPa and loaded with a two-way (seismic-like) sine at constant volume, CSR 0.25.
# 600 spheres is a smoke-test size: the size study on this material (issue 14, item 7; README,
# "Specimen size on the shipped fit") shows 2000 periodic spheres within 15% of 6000 (median N_L
# ratio 1.044, 90% [0.953, 1.143]) and leaves 600 undecided (1.112, 90% [0.993, 1.246]). Seed 1 liquefies (ru >= 0.95) in 3.51 cycles,
# ~38 s on one core at 160 T_1 (~36 s once its packing is in the specimen cache). Sizes are scaled up 17.6x (d50 ~ 2.5 mm) keeping the grading's shape. The quick
# replica of the uncalibrated material, liquefying within a few cycles, is
# quick_uncalibrated.yaml (the tests of mechanics use it).
material: materials/silty_sand_calibrated.yaml
specimen:
  geometry: periodic
  particles: 600
  size_scale: 17.6
  relative_density: 0.6     # DEM; the lab's Dr 0.3
  preparation: fixed_friction  # one compression at the table's friction for that Dr (mu_prep 0.1009),
                            # as the calibration prepared it: one fabric, the density its own
  density_limits: [[0, 0.433897], [0.05, 0.471169], [0.1, 0.508606], [0.2, 0.538264], [0.3, 0.56803],
                   [0.5, 0.594338], [1, 0.62133]]   # the calibration's frozen [mu_prep, e]
  seed: 1
consolidation:
  sigma3: 100.0e3           # Pa, effective confining stress
static_shear:
  q: 0.0                    # Pa, no static deviator (seismic)
loading:
  test: cyclic
  waveform: two_way_sine
  frequency: 1.0            # Hz
  amplitude: 50.0e3         # Pa, sigma_d (CSR = sigma_d / 2 sigma'_3c = 0.25)
  cycles: 40
time_scaling:
  periods_T1: 160           # the rate-converged setting of the periodic cell on this fit (README,
                            # "Loading-rate convergence on the shipped fit": 160 -> 320 T_1 moves
                            # N_L by -2.5% [90% -4.1, -0.9], inside 5% over all pairs, not on the
                            # packings of 5-30 cycles; 80 -> 160 by -4.2% [-6.0, -2.4], undecided;
                            # the remaining bias is not bounded; the code's default is 20 T_1)
liquefaction:
  primary: auto             # two-way wave: ru >= 0.95 or 5% double amplitude
output:
  interval: 0.05            # cycles between interval records
