"""The loop file's figures (liq loop): measured against the model before and after per
condition with their 95% intervals; the candidates' scores against the generic term and their
signatures; the residual against each descriptor that varies in the data, before and after.
Conditions keep their colour in every figure; candidates are drawn in greys, apart from them."""
import math

import numpy as np

import style

DESCRIPTORS = (("ln_f", "ln f (f in Hz)"), ("CSR", "CSR = sigma_d / 2 sigma'_3c"),
               ("static_ratio", "q_s / sigma'_3c"), ("Dr", "Dr"), ("waveform", "waveform (1 biased sine, 0 two-way)"))
GREYS = ("0.1", "0.45", "0.65", "0.3", "0.55", "0.75")
MARKERS = ("o", "s", "^", "v", "D", "P")


def _finite(x):
    return x is not None and math.isfinite(float(x))


def conditions(loop, outdir):
    c = loop.conditions
    n = len(c["id"])
    offset = math.exp(float(loop.attrs.get("offset", 0.0)))
    fig, ax = style.plt.subplots(figsize=(max(5.5, 0.9 * n + 2.5), 3.6))
    labelled = set()

    def label(name):
        if name in labelled:
            return None
        labelled.add(name)
        return name

    for i in range(n):
        col = style.colour(i, n)
        meas, s = float(c["N_measured"][i]), float(c["sigma_ln"][i])
        m = ax.errorbar([i - 0.2], [meas], yerr=[[meas - meas * math.exp(-1.96 * s)], [meas * math.exp(1.96 * s) - meas]],
                        fmt="D", color="k", ms=6, capsize=3, label=label("measured (95%: its sigma_ln)"))
        m[0].set_gid(f"measured-c{i}")
        for off, key, marker in ((0.0, "before", "o"), (0.2, "after", "s")):
            v = float(c["model_" + key][i])
            if not _finite(v):
                continue
            v *= offset
            lo, hi = float(c[key + "_lo95"][i]) * offset, float(c[key + "_hi95"][i]) * offset
            yerr = None
            if _finite(lo) and _finite(hi) and lo > 0:
                yerr = [[max(v - lo, 0.0)], [max(hi - v, 0.0)]]
            e = ax.errorbar([i + off], [v], yerr=yerr, fmt=marker, color=col, capsize=3,
                            mfc=col if key == "after" else "white", label=label(f"model {key} (95%)"))
            e[0].set_gid(f"{key}-c{i}")
        if not c["used"][i]:
            ax.annotate("not compared", (i, meas), fontsize=7, color="0.35", rotation=90, va="bottom",
                        textcoords="offset points", xytext=(0, 8))
    ax.set_yscale("log")
    ax.set_xticks(np.arange(n))
    ax.set_xticklabels(c["id"], rotation=30, ha="right", fontsize=8)
    shifted = " (x exp(specimen offset))" if offset != 1.0 else ""
    ax.set_ylabel("N_L (cycles)" + shifted)
    verdict, names = loop.attrs.get("verdict", ""), loop.attrs.get("names", "")
    ax.set_title(f"verdict: {verdict}{' (' + names + ')' if names else ''}; RMSE of ln N_L "
                 f"{float(loop.attrs['rmse_log_before']):.3g} -> {float(loop.attrs['rmse_log_after']):.3g}")
    ax.legend(loc="best")
    return style.save(fig, outdir, "loop_conditions")


def candidates(loop, outdir):
    k = loop.candidates
    n = len(k.get("name", []))
    fig, (a, b) = style.plt.subplots(1, 2, figsize=(9.0, 3.2 + 0.15 * n))
    ys = np.arange(n)[::-1]
    generic = float(loop.discrepancy.get("aicc", float("nan")))
    margin = float(loop.attrs.get("margin", 2.0))
    finite = [float(v) for v in k.get("aicc", []) if math.isfinite(float(v))]
    for j, y in zip(range(n), ys):
        v = float(k["aicc"][j])
        if math.isfinite(v):
            bar = a.barh([y], [v], color="0.35" if k["explains"][j] else "0.75", height=0.6)
            bar[0].set_gid(f"candidate-{j}")
        else:
            a.text(0.02, y, "AICc undefined: more parameters than the conditions allow", va="center", fontsize=7,
                   transform=a.get_yaxis_transform())
    if math.isfinite(generic):
        a.axvline(generic, color="k", lw=1.2, label=f"generic term ({generic:.3g})")
        a.axvline(generic - margin, color="k", lw=0.8, ls="--", label=f"generic - margin {margin:g}")
        a.legend(loc="lower right", fontsize=7)
    values = finite + ([generic] if math.isfinite(generic) else [])
    if values:
        a.set_xlim(min(0.0, min(values) - 1), max(values) * 1.1 + 1)
    if n == 0:
        a.text(0.5, 0.5, "no candidate signatures", ha="center", va="center", transform=a.transAxes)
    a.set_yticks(ys)
    units = {name: s.get("magnitude_unit", "") for name, s in loop.signatures.items()}
    a.set_yticklabels([f"{k['name'][j]} @ {float(k['magnitude'][j]):.3g}" + (" (at a bound)" if k["at_bound"][j] else "")
                       for j in range(n)], fontsize=7.5)
    a.set_xlabel("AICc (lower is better; dark: leaves no significant residual)")
    used = loop.used
    for j, (name, s) in enumerate(loop.signatures.items()):
        mags = np.atleast_1d(s.get("magnitudes", []))
        if mags.size == 0:
            continue
        far = int(np.argmax(np.abs(mags - float(s.get("null", 0.0)))))
        ch = np.atleast_2d(s["change"])[far]
        se = np.sqrt(np.atleast_2d(s["variance"])[far])
        line = b.errorbar(np.arange(len(ch)) + 0.06 * (j - len(loop.signatures) / 2), ch, yerr=1.96 * se,
                          marker=MARKERS[j % len(MARKERS)], color=GREYS[j % len(GREYS)], capsize=2,
                          label=f"{name} at {mags[far]:.3g} {units.get(name, '')}")
        line[0].set_gid(f"signature-{name}")
    b.axhline(0, color="0.3", lw=0.8)
    b.set_xticks(np.arange(len(used)))
    b.set_xticklabels([loop.conditions["id"][i] for i in used], rotation=30, ha="right", fontsize=7.5)
    b.set_ylabel("signature: change of ln N_L\n(with - without, paired; 95%)")
    if loop.signatures:
        b.legend(fontsize=6.5)
    fig.tight_layout()
    return style.save(fig, outdir, "loop_candidates")


def residuals(loop, outdir):
    c = loop.conditions
    used = loop.used
    n = len(c["id"])
    vary = []
    for key, label in DESCRIPTORS:
        vals = [float(c[key][i]) for i in used]
        if all(math.isfinite(v) for v in vals) and max(vals) - min(vals) > 1e-12 * max(1.0, max(abs(v) for v in vals)):
            vary.append((key, label))
    panels = max(1, len(vary))
    fig, axes = style.plt.subplots(1, panels, figsize=(3.4 * panels + 0.6, 3.0), squeeze=False)
    tests = {name: (float(z), bool(r)) for name, z, r in
             zip(loop.diagnosis.get("name", []), loop.diagnosis.get("z", []), loop.diagnosis.get("rejected", []))}
    sd = np.sqrt(np.diag(loop.covariance)) if loop.covariance.size else np.full(len(used), float("nan"))
    if not vary:
        axes[0][0].text(0.5, 0.5, "no descriptor varies in the data", ha="center", va="center",
                        transform=axes[0][0].transAxes)
    for p, (key, label) in enumerate(vary):
        ax = axes[0][p]
        span = max(float(c[key][i]) for i in used) - min(float(c[key][i]) for i in used)
        for k, i in enumerate(used):
            col = style.colour(i, n)
            x = float(c[key][i])
            e = ax.errorbar([x], [float(c["residual_before"][i])], yerr=[1.96 * sd[k]], fmt="o", mfc="white",
                            color=col, capsize=2, label="before (95%: the residual's sd)" if k == 0 else None)
            e[0].set_gid(f"residual-before-{key}-c{i}")
            after = float(c["residual_after"][i])
            if math.isfinite(after):
                ax.plot([x + 0.03 * span], [after], "s", color=col, label="after" if k == 0 else None)
        ax.axhline(0, color="0.3", lw=0.8)
        ax.set_xlabel(label)
        z, rej = tests.get(key, (float("nan"), False))
        ax.set_title(f"before: slope z {z:+.2f}{' (significant, Holm)' if rej else ''}", fontsize=8)
        if p == 0:
            ax.set_ylabel("residual: ln N_model - ln N_measured\n(+ specimen offset)")
            ax.legend(fontsize=7)
    fig.tight_layout()
    return style.save(fig, outdir, "loop_residuals")
