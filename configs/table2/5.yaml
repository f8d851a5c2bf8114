# Table 2, test 5 of the seed paper: train load, 100 kPa + 30 kPa static, sigma_d 15 kPa at 2.5 Hz.
# Paper-scale cylinder (70 x 140 mm, plates and a lateral wall), loose (Dr 0.3 as the lab's
# wet-tamped specimens), sizes scaled 35x (d50 ~ 5 mm, D/d50 = 14, ~12k particles) keeping the grading.
# Consolidated isotropically to 100 kPa; the static deviator is applied drained (the usual lab
# practice; set static_shear.drainage: undrained for the paper's PFC variant).
material: ../materials/silty_sand_modulus.yaml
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
  frequency: 2.5             # Hz
  amplitude: 15.0e3             # Pa, sigma_d
  cycles: 500
liquefaction:
  primary: auto             # biased (never reverses): peak axial strain 2.5%; two-way: ru 0.95
output:
  interval: 0.05
  vtk_cycles: [0, 1, 5, 10, 20]
  vtk_dir: vtk_test5
