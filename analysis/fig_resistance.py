"""The cyclic resistance curve: CSR against N_L per replica (censored ones as arrows from the
cycle limit, flow on first load and failed replicas marked, none dropped), each fitted curve
CSR = a N^-b of the study summary with its pointwise 95% band (the profile interval at each N,
from /summary/curves/band: where the median packing's curve lies, not where specimens fall),
CRR15 with its interval (flagged when extrapolated), and measured points when a data set is
given. Every mark carries an SVG id (its kind and replica-table row) that a test can count."""
import math

import numpy as np
from matplotlib.patches import FancyArrowPatch

import style


def figure(study, outdir, measured=None):
    t, c = study.table, study.conditions
    n = study.n_conditions
    labels = style.condition_labels(study)
    fig, ax = style.plt.subplots(figsize=(7.0, 4.8))
    cyclic = [i for i in range(n) if c["test"][i] == "cyclic"]
    n_values = [float(t["N_L"][i]) for i in range(len(t["N_L"])) if t["status"][i] == "ok" and t["N_L"][i] > 0]
    x_min = 0.5 * min(n_values) if n_values else 0.1
    x_max = 2.5 * max(n_values) if n_values else 10.0
    marked = {}  # legend entries of the marks, drawn once in grey after the data
    for i in cyclic:
        col = style.colour(i, n)
        csr = float(c["CSR"][i])
        ax.plot([], [], "o", color=col, label=labels[i])
        failed = 0
        for row, _ in study.replicas_of(i):
            N = float(t["N_L"][row])
            if t["status"][row] != "ok":
                failed += 1
                ax.plot(x_min, csr, "s", mfc="none", mec=col, ms=7, gid=f"failed-{row}")
                marked.setdefault("failed (no N_L; at the left edge, with their count)", dict(marker="s", mfc="none", ms=7))
            elif t["flow_first_load"][row]:
                ax.plot(N, csr, "x", color=col, ms=7, mew=1.6, gid=f"flow-{row}")
                marked.setdefault("flow on first load (kept out of the fit)", dict(marker="x", ms=7, mew=1.6))
            elif t["censored"][row]:
                ax.add_patch(FancyArrowPatch((N, csr), (N * 1.8, csr), arrowstyle="->", mutation_scale=10,
                                             color=col, lw=1.4, clip_on=False, gid=f"censored-{row}"))
                ax.plot(N, csr, "|", color=col, ms=9, mew=1.6)
                marked.setdefault("censored: N_L > cycle limit (arrow)", dict(marker=">", ms=7))
            else:
                ax.plot(N, csr, "o", color=col, ms=5, alpha=0.85, gid=f"liquefied-{row}")
        if failed > 1:
            ax.annotate(f"x{failed}", (x_min, csr), xytext=(6, 3), textcoords="offset points", fontsize=7, color=col)
    cv, band = study.curves, study.band
    for k in range(len(cv.get("fitted", []))):
        if not cv["fitted"][k] or not band:
            continue
        N = np.asarray(band["N"][k])
        ls = ["-", "--", ":", "-."][k % 4]
        ax.fill_between(N, band["CSR_lo"][k], band["CSR_hi"][k], color="0.5", alpha=0.15, lw=0, gid=f"curve-band-{k}",
                        label="pointwise 95% CI of the curve (the median packing's; not where specimens fall)"
                        if k == 0 else None)
        a, b = float(cv["a"][k]), float(cv["b"][k])
        ax.plot(N, a * N ** (-b), ls, color="0.15", lw=1.4, gid=f"curve-{k}",
                label=f"curve {k}: CSR = {a:.3g} N^-{b:.3g} ({cv['group'][k]})")
        crr, lo, hi = (float(cv[x][k]) for x in ("CRR15", "CRR15_lo", "CRR15_hi"))
        flag = " (extrapolated)" if cv["CRR15_extrapolated"][k] else ""
        hi_draw = hi if math.isfinite(hi) else 10 * crr
        bar = ax.errorbar([15], [crr], yerr=[[crr - lo], [hi_draw - crr]], fmt="*", color="0.1", ms=11, capsize=3,
                          label=f"CRR15 {crr:.3g} [{lo:.3g}, {hi:.3g}]{flag}")
        bar[0].set_gid(f"crr15-{k}")
        x_min, x_max = min(x_min, N.min()), max(x_max, N.max())
    if measured:
        groups = {}
        for m in measured:
            groups.setdefault((m["source"], m.get("loading", "")), []).append(m)
        for (source, loading), pts in groups.items():
            ax.plot([p["N_L"] for p in pts], [p["CSR"] for p in pts], "D", color="black",
                    mfc="gold" if source == "lab" else "white", ms=6, gid=f"measured-{source}",
                    label=f"measured, {'lab' if source == 'lab' else 'another model'}: {loading}")
            x_min = min(x_min, min(p["N_L"] for p in pts) / 2)
            x_max = max(x_max, max(p["N_L"] for p in pts) * 2)
    for kind, kw in marked.items():
        ax.plot([], [], ls="none", color="0.35", label=kind, **kw)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(x_min / 1.3, x_max * 1.3)
    # CSR as plain numbers: every tick labelled within a decade, only the decades beyond one
    plain = style.FuncFormatter(lambda v, _: f"{v:.3g}")
    lo, hi = ax.get_ylim()
    ax.yaxis.set_major_formatter(plain)
    ax.yaxis.set_minor_formatter(plain if hi / lo < 10 else style.NullFormatter())
    ax.tick_params(axis="y", which="minor", labelsize=7)
    ax.set_xlabel("cycles to liquefaction N_L")
    ax.set_ylabel("cyclic stress ratio CSR = sigma_d / (2 sigma'_3c)")
    ax.legend(loc="best", fontsize=6.8)
    return style.save(fig, outdir, "resistance")
