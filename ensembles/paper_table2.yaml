# The seed paper's six Table 2 conditions on the paper-scale cylinder (70 x 140 mm, ~12k
# spheres, configs/table2/), each on the same packings. Tests 1-3 share everything but
# sigma_d, so they make one resistance curve (biased train wave, q_s/sigma'_3c = 0.3, the lab's Dr 0.3 as DEM Dr 0.6,
# 1 Hz); 4-5 vary the frequency, 6 is the two-way seismic reference (never pooled with train
# loads). Cost with the calibrated material: 682,534 steps, ~10 min per cycle per replica on one
# core at 20 T_1 (measured: bench/train_loads/cylinders.sh) and up to 500 cycles: a cluster job,
#   mpirun -np 64 liq ensemble ensembles/paper_table2.yaml -o table2.h5
# (identical resolved inputs run once: tests 2, 4 and 5 differ only in the physical frequency,
# which the time-scaled DEM does not see, so they are computed once and reported three times).
name: paper_table2
seed: 2024
base: ../configs/table2/2.yaml
packings: 8
set:
  output.vtk_dir: ""          # no snapshots in a study (the replica configs write them)
conditions:
  - {loading.amplitude: 10.0e3}                        # test 1
  - {loading.amplitude: 15.0e3}                        # test 2
  - {loading.amplitude: 20.0e3}                        # test 3
  - {loading.amplitude: 15.0e3, loading.frequency: 0.5}  # test 4
  - {loading.amplitude: 15.0e3, loading.frequency: 2.5}  # test 5
  - {loading.waveform: two_way_sine, loading.amplitude: 60.0e3, static_shear.q: 0.0}  # test 6
