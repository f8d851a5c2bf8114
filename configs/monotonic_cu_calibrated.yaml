# Monotonic undrained (CU) compression to 5% axial strain at the lab's state with the calibrated
# material (materials/silty_sand_calibrated.yaml): 600 periodic spheres at 100 kPa, at the DEM
# density that stands for the lab's Dr 0.3 (DEM Dr 0.6 against the calibration's frozen limits,
# e 0.509). Table 3's lab test: peak q 285 kPa, initial modulus 98 MPa.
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
  sigma3: 100.0e3           # Pa
loading:
  test: monotonic
  axial_strain: 0.05
output:
  interval: 1.0e-4          # axial strain between records
