# Scheduling benchmark (issue 4, acceptance 7): 32 quick replicas whose cost varies several-fold
# (4 stress levels, a 6-cycle limit), 16 per rank under mpirun -np 2.
name: scheduling_bench
seed: 99
base: ../../configs/quick_uncalibrated.yaml
packings: 8
set:
  loading.cycles: 6
factors:
  loading.amplitude: [20.0e3, 30.0e3, 45.0e3, 60.0e3]
