# Table 2, test 6 of the seed paper: equivalent seismic load, two-way sine, sigma_d 60 kPa at 1 Hz, no static deviator.
# Paper-scale cylinder (70 x 140 mm, plates and a lateral wall), sizes scaled 35x (d50 ~ 5 mm,
# D/d50 = 14, ~12k particles) keeping the grading. The calibrated material at the DEM density that
# stands for the lab's Dr 0.3 (wet-tamped): DEM Dr 0.6 against the calibration's frozen limits, e 0.509,
# measured in the core cylinder (3 d50 clear of the walls), as in a periodic cell.
# Consolidated isotropically to 100 kPa; the static deviator is applied drained (the usual lab
# practice; set static_shear.drainage: undrained for the paper's PFC variant).
material: ../materials/silty_sand_calibrated.yaml
specimen:
  geometry: cylinder
  diameter: 0.070           # m
  height: 0.140             # m
  size_scale: 35
  relative_density: 0.6     # DEM; the lab's Dr 0.3
  preparation: fixed_friction  # one compression at the table's friction for that Dr (mu_prep 0.1009),
                            # as the calibration prepared it: one fabric, the density its own
  density_limits: [[0, 0.433897], [0.05, 0.471169], [0.1, 0.508606], [0.2, 0.538264], [0.3, 0.56803],
                   [0.5, 0.594338], [1, 0.62133]]   # the calibration's frozen [mu_prep, e]
  seed: 1
consolidation:
  sigma3: 100.0e3           # Pa
static_shear:
  q: 0.0                     # Pa
  drainage: drained
loading:
  test: cyclic
  waveform: two_way_sine
  frequency: 1.0             # Hz
  amplitude: 60.0e3             # Pa, sigma_d
  cycles: 500
liquefaction:
  primary: auto             # biased (never reverses): peak axial strain 2.5%; two-way: ru 0.95
output:
  interval: 0.05
  vtk_cycles: [0, 1, 5, 10, 20]
  vtk_dir: vtk_test6
