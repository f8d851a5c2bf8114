"""The loop file's figures (liq loop): measured against the model before and after per
condition with their 95% intervals; the candidates' scores against the generic term and their
signatures; the residual against each descriptor that varies in the data, before and after."""
import math

import numpy as np

import style

DESCRIPTORS = (("ln_f", "ln f (f in Hz)"), ("CSR", "CSR"), ("static_ratio", "q_s / sigma'_3c"),
               ("Dr", "Dr"), ("waveform", "waveform (1 biased sine, 0 two-way)"))


def _finite(x):
    return x is not None and math.isfinite(float(x))


def conditions(loop, outdir):
    c = loop.conditions
    n = len(c["id"])
    fig, ax = style.plt.subplots(figsize=(max(5.5, 0.9 * n + 2.5), 3.6))
    x = np.arange(n)
    for i in range(n):
        col = style.colour(i, n)
        m = ax.plot([i - 0.2], [c["N_measured"][i]], "D", color="k", ms=6, label="measured" if i == 0 else None)
        m[0].set_gid(f"measured-c{i}")
        for off, key, marker, name in ((0.0, "before", "o", "model before"), (0.2, "after", "s", "model after")):
            v = c["model_" + key][i]
            lo, hi = c[key + "_lo95"][i], c[key + "_hi95"][i]
            if not _finite(v):
                continue
            lo_d = lo if _finite(lo) and lo > 0 else v / 1e3
            hi_d = hi if _finite(hi) else v * 1e3
            e = ax.errorbar([i + off], [v], yerr=[[v - lo_d], [hi_d - v]], fmt=marker, color=col, capsize=3,
                            mfc=col if key == "after" else "white", label=name if i == 0 else None)
            e[0].set_gid(f"{key}-c{i}")
        if not c["used"][i]:
            ax.text(i, c["N_measured"][i], "  not compared", fontsize=7, color="0.35", rotation=90, va="bottom")
    ax.set_yscale("log")
    ax.set_xticks(x)
    ax.set_xticklabels(c["id"], rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("N_L (cycles)")
    lim = ax.get_ylim()
    ax.set_ylim(max(lim[0], 1e-2), min(lim[1], 1e4))
    verdict = loop.attrs.get("verdict", "")
    names = loop.attrs.get("names", "")
    ax.set_title(f"verdict: {verdict}{' (' + names + ')' if names else ''}; RMSE of ln N_L "
                 f"{float(loop.attrs['rmse_log_before']):.3g} -> {float(loop.attrs['rmse_log_after']):.3g}")
    ax.legend(loc="best")
    return style.save(fig, outdir, "loop_conditions")


def candidates(loop, outdir):
    k = loop.candidates
    n = len(k.get("name", []))
    fig, (a, b) = style.plt.subplots(1, 2, figsize=(9.0, 3.2 + 0.15 * n))
    if n == 0:
        a.text(0.5, 0.5, "no candidate signatures", ha="center", va="center", transform=a.transAxes)
    ys = np.arange(n)[::-1]
    generic = float(loop.discrepancy.get("aicc", float("nan")))
    for j, y in zip(range(n), ys):
        v = float(k["aicc"][j])
        if math.isfinite(v):
            bar = a.barh([y], [v], color="C2" if k["explains"][j] else "C7")
            bar[0].set_gid(f"candidate-{j}")
        else:
            a.text(0, y, " AICc undefined (too few conditions)", va="center", fontsize=7)
    if math.isfinite(generic):
        a.axvline(generic, color="C3", lw=1.2, label=f"generic term ({generic:.3g})")
        a.axvline(generic - 2, color="C3", lw=0.8, ls="--", label="generic - margin 2")
        a.legend(loc="lower right")
    a.set_yticks(ys)
    a.set_yticklabels([f"{k['name'][j]} @ {float(k['magnitude'][j]):.3g}" for j in range(n)], fontsize=7.5)
    a.set_xlabel("AICc (lower is better; green: leaves no significant residual)")
    used = loop.used
    for j, (name, s) in enumerate(loop.signatures.items()):
        mags = np.atleast_1d(s.get("magnitudes", []))
        if mags.size == 0:
            continue
        far = int(np.argmax(np.abs(mags - float(s.get("null", 0.0)))))
        ch = np.atleast_2d(s["change"])[far]
        se = np.sqrt(np.atleast_2d(s["variance"])[far])
        line = b.errorbar(np.arange(len(ch)), ch, yerr=1.96 * se, marker="o", capsize=2,
                          label=f"{name} at {mags[far]:.3g}")
        line[0].set_gid(f"signature-{name}")
    b.axhline(0, color="0.3", lw=0.8)
    b.set_xticks(np.arange(len(used)))
    b.set_xticklabels([loop.conditions["id"][i] for i in used], rotation=30, ha="right", fontsize=7.5)
    b.set_ylabel("signature: change of ln N_L\n(with - without, paired; 95%)")
    if loop.signatures:
        b.legend(fontsize=7)
    fig.tight_layout()
    return style.save(fig, outdir, "loop_candidates")


def residuals(loop, outdir):
    c = loop.conditions
    used = loop.used
    vary = [(key, label) for key, label in DESCRIPTORS
            if len(set(float(c[key][i]) for i in used)) > 1]
    panels = max(1, len(vary))
    fig, axes = style.plt.subplots(1, panels, figsize=(3.4 * panels + 0.6, 3.0), squeeze=False)
    tests = {name: (float(z), bool(r)) for name, z, r in
             zip(loop.diagnosis.get("name", []), loop.diagnosis.get("z", []), loop.diagnosis.get("rejected", []))}
    if not vary:
        axes[0][0].text(0.5, 0.5, "no descriptor varies in the data", ha="center", va="center",
                        transform=axes[0][0].transAxes)
    for p, (key, label) in enumerate(vary):
        ax = axes[0][p]
        x = np.array([float(c[key][i]) for i in used])
        for arm, marker, name in (("residual_before", "o", "before"), ("residual_after", "s", "after")):
            y = np.array([float(c[arm][i]) for i in used])
            s = np.array([float(c["sigma_ln"][i]) for i in used])
            e = ax.errorbar(x, y, yerr=1.96 * s, fmt=marker, capsize=2, mfc="white" if name == "before" else None,
                            label=name, alpha=0.9)
            e[0].set_gid(f"residual-{name}-{key}")
        ax.axhline(0, color="0.3", lw=0.8)
        ax.set_xlabel(label)
        z, rej = tests.get(key, (float("nan"), False))
        ax.set_title(f"slope z {z:+.2f}{' (significant, Holm)' if rej else ''}", fontsize=8)
        if p == 0:
            ax.set_ylabel("residual: ln N_model - ln N_measured\n(bars: the lab's 95%)")
            ax.legend(fontsize=7)
    fig.tight_layout()
    return style.save(fig, outdir, "loop_residuals")
