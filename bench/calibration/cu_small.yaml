# The recovery script's replica: the quick specimen (600 periodic spheres of the quick
# material, Dr 0.4, 100 kPa) in monotonic CU compression to 0.1% axial strain, enough for the
# initial modulus (the slope over the first 0.05%). About 5-10 s per replica on one core.
material: ../../configs/materials/silty_sand_modulus.yaml
specimen:
  geometry: periodic
  particles: 600
  size_scale: 17.6
  relative_density: 0.4
  seed: 1
consolidation:
  sigma3: 100.0e3
loading:
  test: monotonic
  axial_strain: 0.001
output:
  interval: 1.0e-4
