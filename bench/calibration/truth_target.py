"""A measured data set from a truth ensemble (bench/calibration/recovery.sh): the ensemble mean
of one CU outcome as the target, its standard error as the target's sd (the truth's own
finite-sample uncertainty: its packings are not the fit's).
Usage: truth_target.py truth.h5 OUTCOME TRUE_VALUE KEY > measured.yaml"""
import math
import sys

import h5py

path, outcome, value, key = sys.argv[1:5]
f = h5py.File(path, "r")
x = [f["replicas"][i]["result"].attrs[outcome] for i in f["replicas"]
     if f["replicas"][i]["result"].attrs["status"] in (b"ok", "ok")]
n = len(x)
m = sum(x) / n
se = math.sqrt(sum((v - m) ** 2 for v in x) / (n - 1) / n)
print(f"""name: recovery_truth
reference: "the DEM at {key} = {value} ({path}, {n} packings)"
tests:
  - id: cu
    test: monotonic_cu
    source: model
    provenance: "{path}"
    conditions:
      sigma3c: {{value: 100, unit: kPa, provenance: "cu_small.yaml"}}
      Dr: {{value: 40, unit: "%", provenance: "cu_small.yaml"}}
    outcomes:
      {outcome}: {{value: {m:.9g}, unit: Pa, sd: {se:.9g}, provenance: "ensemble mean and its se"}}""")
