# The loop on the seed paper's lab counts (configs/measured/seed_paper.yaml, Table 5's
# Experimental rows): the uncalibrated quick periodic specimen (600 spheres) at the lab's state (Dr 0.3,
# sigma'_3c 100 kPa; the data set gives q_s, sigma_d, f and the waveform), the static deviator
# applied drained as the lab did, up to 200 cycles (the lab's counts reach 170). The material is
# the uncalibrated one, so the loop's verdict describes it, not the paper's soil; the calibrated
# material (silty_sand_calibrated) liquefies on none of Table 2's train loads within 150 cycles
# (README), so on it every biased-wave condition would be censored.
#   mpirun -np 2 liq loop --measured configs/measured/seed_paper.yaml \
#     --study ensembles/loop_seed_paper.yaml -o loop_seed_paper.h5
name: loop_seed_paper
seed: 2026
base: ../configs/quick_uncalibrated.yaml
packings: 4
set:
  specimen.relative_density: 0.3
  static_shear.drainage: drained
  loading.cycles: 200
  output.vtk_dir: ""
