# Table 2's test 1 on the paper-scale cylinder (70 x 140 mm, plates and a lateral wall, sizes
# scaled 35x) as it was before the calibration: the uncalibrated material (silty_sand_modulus) at
# DEM Dr 0.3 against its own density limits. The tests of the cylinder's mechanics (consolidation,
# loading fidelity, restart) use it with their own overrides, because their figures were measured
# on it; configs/table2/ ships the calibrated material.
# Consolidated isotropically to 100 kPa; the static deviator is applied drained (the usual lab
# practice; set static_shear.drainage: undrained for the paper's PFC variant).
material: materials/silty_sand_modulus.yaml
specimen:
  geometry: cylinder
  diameter: 0.070           # m
  height: 0.140             # m
  size_scale: 35
  relative_density: 0.3
  seed: 1
consolidation:
  sigma3: 100.0e3           # Pa
static_shear:
  q: 30.0e3                     # Pa
  drainage: drained
loading:
  test: cyclic
  waveform: biased_sine
  frequency: 1.0             # Hz
  amplitude: 10.0e3             # Pa, sigma_d
  cycles: 500
liquefaction:
  primary: auto             # biased (never reverses): peak axial strain 2.5%; two-way: ru 0.95
output:
  interval: 0.05
