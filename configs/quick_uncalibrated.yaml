# The uncalibrated quick replica (the quick config before issue 14's calibration): a small
# periodic specimen of loose silty sand (Dr 0.4 against the DEM's own e_min/e_max) of the
# modulus-only material (peak q 39 kPa in the CU test, against the lab's 285) under two-way
# loading. Not the paper's soil: the tests of mechanics (criteria, restart, failures, the study
# runner) use it because it liquefies within a few cycles. Seed 1 liquefies (ru >= 0.95) in
# 2.5 cycles, ~6 s on one core (plus ~30 s once per machine for the cached density limits).
# Sizes are scaled up 17.6x (d50 ~ 2.5 mm) keeping the grading's shape.
material: materials/silty_sand_modulus.yaml
specimen:
  geometry: periodic
  particles: 600
  size_scale: 17.6
  relative_density: 0.4
  seed: 1
consolidation:
  sigma3: 100.0e3           # Pa, effective confining stress
static_shear:
  q: 0.0                    # Pa, no static deviator (seismic)
loading:
  test: cyclic
  waveform: two_way_sine
  frequency: 1.0            # Hz
  amplitude: 35.0e3         # Pa, sigma_d (CSR = sigma_d / 2 sigma'_3c = 0.175)
  cycles: 40
liquefaction:
  primary: auto             # two-way wave: ru >= 0.95 or 5% double amplitude
output:
  interval: 0.05            # cycles between interval records
