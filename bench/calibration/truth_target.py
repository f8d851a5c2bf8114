"""A measured data set from a truth ensemble (bench/calibration/recovery.sh): the ensemble mean
of one CU outcome as the target, its standard error as the target's sd (the truth's own
finite-sample uncertainty: its packings are not the fit's). The state (sigma3c, Dr) is the
truth replica's own, read from its config, so that liq calibrate shears the fit's packings at
the state the truth was made at.
Usage: truth_target.py truth.h5 OUTCOME TRUE_VALUE KEY REPLICA.yaml > measured.yaml"""
import math
import sys

import h5py
import yaml

path, outcome, value, key, replica = sys.argv[1:6]
config = yaml.safe_load(open(replica))
sigma3 = float(config["consolidation"]["sigma3"])
dr = float(config["specimen"]["relative_density"])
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
      sigma3c: {{value: {sigma3 / 1e3:.9g}, unit: kPa, provenance: "{replica}"}}
      Dr: {{value: {100 * dr:.9g}, unit: "%", provenance: "{replica}"}}
    outcomes:
      {outcome}: {{value: {m:.9g}, unit: Pa, sd: {se:.9g}, provenance: "ensemble mean and its se"}}""")
