# Quick replica: a small periodic specimen of loose silty sand (Dr 0.4 against the DEM's own
# e_min/e_max) under two-way (seismic-like) cyclic loading. Liquefies (ru >= 0.95) in about
# 6-7 cycles, ~10 s on one core (plus ~25 s once per machine for the cached density limits).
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
  amplitude: 25.0e3         # Pa, sigma_d (CSR = sigma_d / 2 sigma'_3c = 0.125)
  cycles: 60
liquefaction:
  primary: auto             # two-way wave: ru >= 0.95 or 5% double amplitude
output:
  interval: 0.05            # cycles between interval records
