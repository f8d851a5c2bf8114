# Monotonic undrained (CU) compression to 5% axial strain on the quick periodic specimen at
# 100 kPa: q-eps_a and du-eps_a curves, peak strength and initial modulus (paper Table 3 gives
# the lab's peak strength 285 kPa and initial modulus 98 MPa for the calibration loop).
material: materials/silty_sand_modulus.yaml
specimen:
  geometry: periodic
  particles: 600
  size_scale: 17.6
  relative_density: 0.4
  seed: 1
consolidation:
  sigma3: 100.0e3           # Pa
loading:
  test: monotonic
  axial_strain: 0.05
output:
  interval: 1.0e-4          # axial strain between records
