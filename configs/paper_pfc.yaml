# The paper's PFC variant of Table 2 test 2: the 30 kPa static deviator applied undrained, as
# their numerical samples were (instantaneous du 9.25-9.30 kPa in the paper). Quick periodic
# specimen; compare result.du_static with the paper's figure.
material: materials/silty_sand_modulus.yaml
specimen:
  geometry: periodic
  particles: 600
  size_scale: 17.6
  relative_density: 0.4
  seed: 1
consolidation:
  sigma3: 100.0e3
static_shear:
  q: 30.0e3
  drainage: undrained
loading:
  test: cyclic
  waveform: biased_sine
  frequency: 1.0
  amplitude: 15.0e3
  cycles: 60
