"""Table 2's train loads on paired packings (issue 14, acceptance 4): per sigma_d each packing's
N_L (">": censored at the cycle limit), how many flowed on first loading, the peak ru; then per
neighbouring pair of sigma_d levels, on how many packings N_L fell, rose or stayed undecided
(both censored). Usage: /usr/bin/python3 bench/train_loads/paired.py study.h5"""
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
t = f["replica_table"]
cond = t["condition"][()]; pack = t["packing"][()]; nl = t["N_L"][()]; cen = t["censored"][()]
flow = t["flow_first_load"][()]; ru = t["ru_peak"][()]
amps = [v.decode() if isinstance(v, bytes) else v for v in f["conditions/values/loading.amplitude"][()]]
for c in sorted(set(cond)):
    m = cond == c
    print(f"sigma_d {amps[c]}: N_L " + ", ".join(f"{'>' if cen[i] else ''}{nl[i]:.3g}" for i in np.where(m)[0]) +
          f"; flow on first load {int(flow[m].sum())} of {m.sum()}; ru_peak {ru[m].min():.2f}-{ru[m].max():.2f}")
cs = sorted(set(cond))
for a, b in zip(cs, cs[1:]):
    lower = higher = tie = 0
    for p in sorted(set(pack)):
        ia = np.where((cond == a) & (pack == p))[0]; ib = np.where((cond == b) & (pack == p))[0]
        if not len(ia) or not len(ib): continue
        ia, ib = ia[0], ib[0]
        if cen[ia] and cen[ib]: tie += 1
        elif nl[ib] < nl[ia] and not cen[ib]: lower += 1
        elif nl[ib] > nl[ia] and not cen[ia]: higher += 1
        else: tie += 1
    print(f"  {amps[a]} -> {amps[b]}: N_L lower in {lower}, higher in {higher}, undecided (both censored or equal) in {tie} packings")
