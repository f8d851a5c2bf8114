"""The cyclic resistance curve: CSR against N_L per replica (censored ones as arrows from the
cycle limit, flow on first load and failed replicas marked, none dropped), each fitted curve
CSR = a N^-b of the study summary with its 95% band (the profile interval at each N, from
/summary/curves/band), CRR15 with its interval (flagged when extrapolated), and measured
points when a data set is given."""
import math

import numpy as np

import style


def figure(study, outdir, measured=None):
    t, c = study.table, study.conditions
    labels = style.condition_labels(study)
    fig, ax = style.plt.subplots(figsize=(7.0, 4.6))
    cyclic = [i for i in range(study.n_conditions) if c["test"][i] == "cyclic"]
    n_values = [float(t["N_L"][i]) for i in range(len(t["N_L"])) if t["status"][i] == "ok" and t["N_L"][i] > 0]
    x_min = 0.5 * min(n_values) if n_values else 0.1
    marked = {}  # legend entries of the marks, drawn once in grey after the data

    def once(kind, style_kw):
        marked.setdefault(kind, style_kw)
        return None

    for i in cyclic:
        col = style.colour(i)
        csr = float(c["CSR"][i])
        ax.plot([], [], "o", color=col, label=labels[i])
        for row, _ in study.replicas_of(i):
            N = float(t["N_L"][row])
            if t["status"][row] != "ok":
                ax.plot(x_min, csr, "s", mfc="none", mec=col, ms=7,
                        label=once("failed (no N_L; drawn at the left edge)", dict(marker="s", mfc="none", ms=7)))
            elif t["flow_first_load"][row]:
                ax.plot(N, csr, "x", color=col, ms=7, mew=1.6,
                        label=once("flow on first load (kept out of the fit)", dict(marker="x", ms=7, mew=1.6)))
            elif t["censored"][row]:
                ax.annotate("", xy=(N * 1.8, csr), xytext=(N, csr),
                            arrowprops=dict(arrowstyle="->", color=col, lw=1.4))
                ax.plot(N, csr, "|", color=col, ms=9, mew=1.6, label=once("censored: N_L > cycle limit (arrow)", dict(marker=">", ms=7)))
            else:
                ax.plot(N, csr, "o", color=col, ms=5, alpha=0.85)
    cv = study.curves
    band = study.band
    for k in range(len(cv.get("fitted", []))):
        if not cv["fitted"][k] or not band:
            continue
        N = np.asarray(band["N"][k])
        ls = ["-", "--", ":", "-."][k % 4]
        ax.fill_between(N, band["CSR_lo"][k], band["CSR_hi"][k], color="0.5", alpha=0.15, lw=0,
                        label="95% band of the curve" if k == 0 else None)
        a, b = float(cv["a"][k]), float(cv["b"][k])
        ax.plot(N, a * N ** (-b), ls, color="0.15", lw=1.4,
                label=f"curve {k}: CSR = {a:.3g} N^-{b:.3g} ({cv['group'][k]})")
        crr, lo, hi = (float(cv[x][k]) for x in ("CRR15", "CRR15_lo", "CRR15_hi"))
        flag = " (extrapolated)" if cv["CRR15_extrapolated"][k] else ""
        hi_draw = hi if math.isfinite(hi) else ax.get_ylim()[1]
        ax.errorbar([15], [crr], yerr=[[crr - lo], [hi_draw - crr]], fmt="*", color="0.1", ms=11, capsize=3,
                    label=f"CRR15 {crr:.3g} [{lo:.3g}, {hi:.3g}]{flag}")
    if measured:
        for m in measured:
            kind = f"measured ({m['source']})"
            ax.plot(m["N_L"], m["CSR"], "D", color="black", mfc="gold" if m["source"] == "lab" else "white", ms=6,
                    label=None if kind in marked else kind)
            marked.setdefault(kind, None)
    for kind, kw in marked.items():
        if kw is not None:
            ax.plot([], [], ls="none", color="0.35", label=kind, **kw)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cycles to liquefaction N_L")
    ax.set_ylabel("cyclic stress ratio CSR = sigma_d / (2 sigma'_3c)")
    ax.legend(loc="best", fontsize=7)
    return style.save(fig, outdir, "resistance")
