# A quick-sized replica (600 periodic spheres) of the calibrated material
# (materials/silty_sand_calibrated.yaml) at the DEM density that stands for the lab's Dr 0.3
# (DEM Dr 0.6 against the calibration's frozen limits, e 0.509), under Table 2's train load of
# test 1 (q_s 30 kPa applied drained, biased sine of sigma_d 10 kPa at 1 Hz, sigma'_3c 100 kPa).
# ensembles/table2_periodic.yaml runs Table 2 tests 1-3 on it (README).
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
  q: 30.0e3                 # Pa, the train's static deviator
  drainage: drained
loading:
  test: cyclic
  waveform: biased_sine
  frequency: 1.0            # Hz
  amplitude: 10.0e3         # Pa, sigma_d
  cycles: 30
liquefaction:
  primary: auto             # biased (never reverses): peak axial strain 2.5%
output:
  interval: 0.05            # cycles between interval records
