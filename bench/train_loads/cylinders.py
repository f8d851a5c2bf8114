"""Table 2's cylinders, one packing each (issue 14, acceptance 4): per test the replica (tests with
identical resolved inputs share one), its spheres and Dr reached, flow on first loading, N_L if it
liquefied within the limit, r_u at cycle 5 (or at the limit if lower; interpolated between
records, at the wave's phase 0) and its peak, and the cost. Exits 1 if a replica failed.
Usage: /usr/bin/python3 bench/train_loads/cylinders.py study.h5 [test numbers of its conditions, in order]"""
import sys
import h5py
import numpy as np


def text(a):
    return [v.decode() if isinstance(v, bytes) else str(v) for v in a]


f = h5py.File(sys.argv[1], "r")
t = f["replica_table"]
ids, status = text(t["id"][()]), text(t["status"][()])
cond = t["condition"][()]
limit = float(f["conditions/cycle_limit"][0])
at = min(5.0, limit)
vals = f["conditions/values"]
keys = sorted(vals)
label = [int(a) for a in sys.argv[2:]] or list(range(1, len(f["conditions/index"][()]) + 1))
print(f"{'test':>4} {'replica':>16} {'spheres':>7} {'Dr':>6} {'flow 1st':>8} {'N_L':>7} "
      f"{'r_u@' + format(at, 'g'):>7} {'r_u peak':>8} {'eps_a peak %':>12} {'steps/cycle':>11} {'wall s':>7} {'s/cycle':>7}  condition")
failed = 0
seen = {}
for k in range(len(ids)):
    c = int(cond[k])
    desc = " ".join(f"{n}={v}" for n in keys for v in text([vals[n][c]]) if v != "-")  # "-": the base's
    if status[k] != "ok":
        failed += 1
        print(f"{label[c]:>4} {ids[k]:>16} failed: {status[k]}  {desc}")
        continue
    g = f["replicas"][ids[k]]
    r = g["result"].attrs
    shared = f" (= test {seen[ids[k]]})" if ids[k] in seen else ""
    seen.setdefault(ids[k], label[c])
    cyc, ru = g["series/cycle"][()], g["series/ru"][()]
    liq = bool(r["liquefied"])
    if liq and r["N_L"] <= at:
        ru_at = "liq."
    elif cyc[0] <= at <= cyc[-1]:
        ru_at = f"{np.interp(at, cyc, ru):.3f}"
    else:
        ru_at = "-"
    eps = g["series/eps_a"][()] if "eps_a" in g["series"] else np.array([np.nan])
    NL = f"{r['N_L']:.2f}" if liq else f">{r['cycles_run']:.3g}"
    spc = float(r["seconds_per_cycle"]) if r["cycles_run"] > 0 else float("nan")
    steps = float(r["steps_per_cycle"]) if r["cycles_run"] > 0 else float("nan")
    print(f"{label[c]:>4} {ids[k]:>16} {int(r['particles']):>7} {float(r['Dr_reached']):>6.3f} "
          f"{'yes' if r['flow_first_load'] else 'no':>8} {NL:>7} {ru_at:>7} {float(r['ru_peak']):>8.3f} "
          f"{100 * np.nanmax(np.abs(eps)):>12.3f} {steps:>11.0f} {float(r['wall_seconds']):>7.0f} {spc:>7.1f}  {desc}{shared}")
sys.exit(1 if failed else 0)
