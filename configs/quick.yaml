# Quick replica: a small periodic specimen of loose silty sand under two-way (seismic-like)
# cyclic loading; liquefies in well under a minute on one core. Sizes scaled so that the
# particles are a few millimetres (the grading's shape is kept).
material: materials/silty_sand_modulus.yaml
specimen:
  geometry: periodic
  particles: 600
  size_scale: 17.6          # d50 ~ 2.5 mm
  relative_density: 0.3
  seed: 1
consolidation:
  sigma3: 100.0e3           # Pa
static_shear:
  q: 0.0
loading:
  test: cyclic
  waveform: two_way_sine
  frequency: 1.0            # Hz
  amplitude: 30.0e3         # Pa (CSR = 0.15)
  cycles: 60
liquefaction:
  primary: auto
output:
  interval: 0.05
