"""What every figure of the report shares: one colour and one label per condition, facets
beyond 8 conditions, the median of a set of replica histories with a distribution-free
interval, and saving each figure as PNG and SVG."""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import FuncFormatter, MaxNLocator, NullFormatter  # noqa: E402,F401

MAX_OVERLAID = 8  # more conditions than this: one facet per condition

plt.rcParams.update({
    "figure.dpi": 100, "savefig.dpi": 130, "font.size": 9, "axes.titlesize": 9,
    "axes.grid": True, "grid.alpha": 0.25, "legend.fontsize": 7.5, "legend.framealpha": 0.85,
    "svg.fonttype": "none",
})


def colour(i, n):
    """The colour of condition i of n, the same in every figure: tab10 up to 10 conditions,
    tab20's dark then light shades up to 20, evenly spaced hues of turbo beyond."""
    if n <= 10:
        return plt.get_cmap("tab10")(i)
    if n <= 20:
        return plt.get_cmap("tab20")(2 * i if i < 10 else 2 * (i - 10) + 1)
    return plt.get_cmap("turbo")(0.05 + 0.9 * i / (n - 1))


def condition_labels(study):
    """One short label per condition: its index, CSR and whatever else varies between them."""
    c = study.conditions
    n = study.n_conditions
    varying = []
    for key, name, fmt in (("waveform", "", "{}"), ("static_ratio", "q_s/s3 ", "{:.3g}"),
                           ("Dr", "Dr ", "{:.3g}"), ("frequency", "f ", "{:.3g} Hz"),
                           ("sigma3", "s3 ", "{:.0f} kPa")):
        vals = list(c[key])
        if len(set(vals)) > 1:
            varying.append((key, name, fmt))
    for key, vals in study.condition_values.items():
        if key.startswith("loading.amplitude") or key.startswith("loading.frequency"):
            continue
        if len(set(vals)) > 1:
            varying.append((key, key.split(".")[-1] + " ", None))
    out = []
    for i in range(n):
        parts = [f"{i}", f"CSR {c['CSR'][i]:.3g}" if c["test"][i] == "cyclic" else c["test"][i]]
        for key, name, fmt in varying:
            if fmt is None:
                parts.append(name + str(study.condition_values[key][i]))
            else:
                v = c[key][i] / (1e3 if key == "sigma3" else 1)
                parts.append(name + fmt.format(v))
        out.append(" ".join(parts[:1]) + ": " + ", ".join(parts[1:]))
    return out


def facets(n_conditions, panels=1, width=7.0, height=3.0):
    """Figure and axes: axes[p][c] is panel p of condition c (the same axes for every c when
    the conditions are overlaid)."""
    if n_conditions <= MAX_OVERLAID:
        fig, ax = plt.subplots(panels, 1, figsize=(width, height * panels), squeeze=False)
        return fig, [[ax[p][0]] * n_conditions for p in range(panels)], False
    cols = min(4, n_conditions)
    rows = math.ceil(n_conditions / cols)
    fig, ax = plt.subplots(rows * panels, cols, figsize=(2.6 * cols, 2.2 * rows * panels), squeeze=False,
                           sharex=True)
    axes = [[ax[(c // cols) * panels + p][c % cols] for c in range(n_conditions)] for p in range(panels)]
    for k in range(n_conditions, rows * cols):
        for p in range(panels):
            ax[(k // cols) * panels + p][k % cols].set_visible(False)
    return fig, axes, True


def median_interval(values):
    """Median of a sample and the distribution-free interval [X_(k), X_(n-k+1)] with k the
    largest rank whose two tails each hold at most 2.5% (Binomial(n, 1/2)), and its coverage.
    With n <= 5 no such k exists: the interval is the range and its coverage 1 - 2^(1-n)."""
    x = np.sort(np.asarray(values, dtype=float))
    n = len(x)
    if n == 0:
        return math.nan, math.nan, math.nan, 0.0
    k, cdf = 0, 0.0
    # P(Bin(n, 1/2) < k) <= 0.025: accumulate the binomial pmf
    pmf = [math.comb(n, j) / 2.0 ** n for j in range(n + 1)]
    while k < n and cdf + pmf[k] <= 0.025:
        cdf += pmf[k]
        k += 1
    if k == 0:
        return float(np.median(x)), x[0], x[-1], 1 - 2.0 ** (1 - n) if n > 1 else 0.0
    return float(np.median(x)), x[k - 1], x[n - k], 1 - 2 * cdf


def history_band(histories, grid, least=2):
    """histories: [(x, y)] per replica. At each grid point reached by at least `least` replicas:
    the median over them, its interval, and how many reach it (a replica stops at liquefaction:
    later points are a survivor sample); NaN elsewhere. Returns (median, lo, hi, count)."""
    vals = np.full((len(histories), len(grid)), np.nan)
    for r, (x, y) in enumerate(histories):
        if len(x) < 2:
            continue
        inside = grid <= x[-1]
        vals[r, inside] = np.interp(grid[inside], x, y)
    med, lo, hi = (np.full(len(grid), np.nan) for _ in range(3))
    cnt = np.sum(~np.isnan(vals), axis=0)
    for j in range(len(grid)):
        col = vals[~np.isnan(vals[:, j]), j]
        if len(col) >= least:
            med[j], lo[j], hi[j], _ = median_interval(col)
    return med, lo, hi, cnt


BAND_NOTE = ("thick line: median of the replicas still running (2 or more); band, pointwise: the "
             "distribution-free 95% CI of that median where 6 or more run, their range where 2-5 "
             "do (it holds the median with probability 1 - 2^(1-n): 50% at 2, 94% at 5)")


def save(fig, outdir, stem, layout=True):
    """PNG and SVG side by side; returns the PNG's file name."""
    if layout:
        fig.tight_layout()
    fig.savefig(os.path.join(outdir, stem + ".png"))
    fig.savefig(os.path.join(outdir, stem + ".svg"))
    plt.close(fig)
    return stem + ".png"
