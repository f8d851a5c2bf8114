"""The q-eps_a hysteresis loops and the effective stress path q-p' of one representative
replica per condition: the liquefied cyclic replica whose N_L is nearest the condition's median
(on the log scale; the summary's N_L is the log-normal median, or the sample median), else its
first replica that ran; named in the panel's title."""
import math

import numpy as np

import style


def representative(study, condition):
    """(table row, Replica, why) of the condition's representative replica, or None."""
    rows = study.replicas_of(condition)
    median = float(study.summary["N_L"][condition])
    best, best_d = None, math.inf
    for row, rep in rows:
        t = study.table
        if rep is None or t["status"][row] != "ok" or t["censored"][row] or t["flow_first_load"][row]:
            continue
        N = float(t["N_L"][row])
        d = abs(math.log(N / median)) if median > 0 and N > 0 else math.inf
        if d < best_d:
            best, best_d = (row, rep, f"N_L {N:.3g}, nearest the condition's N_L estimate {median:.3g}"), d
    if best:
        return best
    for row, rep in rows:
        if rep is not None and study.table["status"][row] == "ok" and "q" in rep.series:
            return row, rep, "no liquefied cyclic replica: the first that ran"
    return None


def figure(study, outdir):
    n = study.n_conditions
    labels = style.condition_labels(study)
    fig, ax = style.plt.subplots(n, 2, figsize=(8.0, 2.7 * n), squeeze=False)
    for c in range(n):
        col = style.colour(c, n)
        pick = representative(study, c)
        a, b = ax[c]
        if pick is None:
            for x in (a, b):
                x.text(0.5, 0.5, "no replica ran", ha="center", va="center", transform=x.transAxes)
            a.set_title(labels[c], color=col)
            continue
        row, rep, why = pick
        s = rep.series
        q, eps, p = np.asarray(s["q"]) / 1e3, np.asarray(s["eps_a"]) * 100, np.asarray(s["p"]) / 1e3
        a.plot(eps, q, color=col, lw=0.8)
        a.set_xlabel("eps_a (%)")
        a.set_ylabel("q (kPa)")
        a.set_title(f"{labels[c]}\nreplica {rep.id} (packing {int(study.table['packing'][row])}; {why})",
                    color=col, fontsize=7.5)
        b.plot(p, q, color=col, lw=0.8)
        b.plot(p[:1], q[:1], "o", color=col, ms=4, label="start of cycling")
        b.set_xlabel("p' (kPa)")
        b.set_ylabel("q (kPa)")
        b.set_title("effective stress path", fontsize=7.5)
        b.legend(loc="best")
    return style.save(fig, outdir, "loops")
