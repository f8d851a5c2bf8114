"""Main effects on N_L (/summary/effects): each grid factor's level against its first level as
the mean paired change of ln N_L with its 95% CI (paired by packing), and each sampled
parameter's within-packing slope; a factor that changes no resolved input is written as "not
identifiable" where its bar would be."""
import math

import numpy as np

import style


def figure(study, outdir):
    e = study.effects
    rows = len(e.get("factor", []))
    fig, ax = style.plt.subplots(figsize=(7.0, 1.6 + 0.42 * max(rows, 1)))
    if rows == 0:
        ax.text(0.5, 0.5, "no factor with two levels and no sampled parameter: no main effect",
                ha="center", va="center", transform=ax.transAxes)
        ax.set_axis_off()
        return style.save(fig, outdir, "effects")
    ys = np.arange(rows)[::-1]
    names = []
    for k, y in zip(range(rows), ys):
        slope = e["level"][k] == "slope"
        name = f"{e['factor'][k]} (slope per unit)" if slope else f"{e['factor'][k]}: {e['level'][k]} vs {e['base'][k]}"
        names.append(name + f"  [{int(e['pairs'][k])} pairs]")
        v, lo, hi = (float(e[x][k]) for x in ("change_lnN", "change_lnN_lo", "change_lnN_hi"))
        if not e["identifiable"][k]:
            ax.text(0, y, "not identifiable (no resolved input changes)", ha="center", va="center",
                    fontsize=7.5, style="italic", color="0.3")
            continue
        if not math.isfinite(v):
            ax.text(0, y, "no estimate", ha="center", va="center", fontsize=7.5, color="0.3")
            continue
        lo_d = lo if math.isfinite(lo) else v - 10
        hi_d = hi if math.isfinite(hi) else v + 10
        bar = ax.errorbar([v], [y], xerr=[[v - lo_d], [hi_d - v]], fmt="o", color="C3", capsize=3)
        bar[0].set_gid(f"effect-{k}")
    ax.axvline(0, color="0.3", lw=0.8)
    ax.set_yticks(ys)
    ax.set_yticklabels(names, fontsize=7.5)
    ax.set_ylim(-0.7, rows - 0.3)
    ax.set_xlabel("change of ln N_L: mean over packings, 95% CI\n(0: no effect; -0.69: N_L halved)")
    return style.save(fig, outdir, "effects")
