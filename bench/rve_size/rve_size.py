"""N_L against specimen size (issue 14, item 7), from one study file per size.

Each file holds one cyclic condition on independent packings of one periodic size. Per size:
  * the median N_L: the study summary's censored-lognormal estimate and 95% CI (/summary/conditions/N_L);
  * sigma of ln N_L between packings: the censored normal MLE, with the exact chi-square
    interval when nothing is censored and the profile-likelihood interval otherwise;
  * ru at cycle 5 (q = 0: no swing of the total stress in it), interpolated between the records
    on either side: the median over packings with its distribution-free (order statistic) 95% CI;
    a replica liquefied by cycle 5 ranks above every one still standing ("liquefied" when the
    median or a bound falls among them);
  * the cost: median wall seconds per replica, steps and seconds per cycle.
Then each size's median against the largest size's, exp(mu_a - mu_b), by the two-sample
profile likelihood of the censored normals (independent packings, a sigma each; Welch's t when
nothing is censored), and the
representative size: the smallest whose ratio's 90% CI lies inside [0.85, 1.15] (two one-sided
tests at 5%, "within 15%"); the 95% CI is printed too. The interval thresholds were chosen by
simulation: `rve_size.py --coverage` prints their coverage.
A replica that flowed on first loading (liquefied before the load first reversed) is no cyclic
count: kept out of the N_L figures, as in the study summary, and its fraction given with its
Clopper-Pearson 95% CI (it is a size effect of its own). Failed replicas are excluded and counted.
Post hoc (found after the 600 and 2000 studies ran, so not the size rule): ln N_L against the
preparation friction mu_prep that brought each packing to the target void ratio, and the size
ratio at equal mu_prep (adjusted_ratio).
The cost is from each replica's /cost: its wall time without the density limits (measured once
per material and size, then cached) and its preparation's share of the steps.
Usage: /usr/bin/python3 rve_size.py rve_600.h5 rve_2000.h5 ... [--figure out.png]
       /usr/bin/python3 rve_size.py --coverage [reps] [case,...]   (cases 0-3, default all)
"""
import math
import sys

import numpy as np
from scipy.optimize import brentq, minimize, minimize_scalar
from scipy.stats import beta, binom, chi2, norm
from scipy.stats import t as student_t

MARGIN = 0.15


def text(a):
    return [x.decode() if isinstance(x, bytes) else str(x) for x in a]


# --- censored normal on y = ln N_L (a censored y only says ln N_L > y) -------------------------

def loglik(y, c, mu, s):
    z = (y - mu) / s
    return float(np.sum(np.where(c, norm.logsf(z), norm.logpdf(z) - math.log(s))))


def loglik_grad(y, c, mu, t):
    """The log-likelihood at (mu, sigma = e^t) and its gradient in (mu, t)."""
    s = math.exp(t)
    z = (y - mu) / s
    # censored: d logsf(z)/dz = -h(z), h the inverse Mills ratio pdf/sf
    with np.errstate(over="ignore"):  # inf only where the optimiser probes absurd sigma
        h = np.exp(norm.logpdf(z) - norm.logsf(z))
    l = float(np.sum(np.where(c, norm.logsf(z), norm.logpdf(z) - t)))
    dmu = float(np.sum(np.where(c, h, z))) / s
    dt = float(np.sum(np.where(c, h * z, z * z - 1)))
    return l, dmu, dt


def mle(y, c):
    """(mu, sigma, loglik) of the censored normal; None without two events."""
    if np.sum(~c) < 2:
        return None
    e = y[~c]

    def f(p):
        l, dm, dt = loglik_grad(y, c, p[0], p[1])
        return -l, np.array([-dm, -dt])

    x0 = [float(np.mean(y)), math.log(max(float(np.std(e)), 1e-3))]
    r = minimize(f, x0, jac=True, method="BFGS", options={"gtol": 1e-9})
    return float(r.x[0]), math.exp(float(r.x[1])), -float(r.fun)


def profile_sigma(y, c, s):
    r = minimize_scalar(lambda mu: -loglik(y, c, mu, s), bracket=(float(np.min(y)) - 1, float(np.max(y)) + 1))
    return -float(r.fun)


def root_outward(f, x0, step, limit=60):
    """The first x beyond x0 (in the direction of step) where f changes sign; inf if none."""
    a, fa = x0, f(x0)
    for _ in range(limit):
        b = a + step
        fb = f(b)
        if fa * fb <= 0:
            return brentq(f, a, b, xtol=1e-6)
        a, fa, step = b, fb, step * 1.6
    return math.copysign(math.inf, step)


def sigma_interval(y, c, level=0.95):
    """(sigma_hat, lo, hi): exact chi-square without censoring, profile likelihood with."""
    n = len(y)
    if not np.any(c):
        s = float(np.std(y, ddof=1))
        a = 1 - level
        return s, s * math.sqrt((n - 1) / chi2.ppf(1 - a / 2, n - 1)), s * math.sqrt((n - 1) / chi2.ppf(a / 2, n - 1))
    m = mle(y, c)
    if m is None:
        return math.nan, math.nan, math.nan
    mu, s, l0 = m
    thr = chi2.ppf(level, 1)
    f = lambda ls: 2 * (l0 - profile_sigma(y, c, math.exp(ls))) - thr
    lo = root_outward(f, math.log(s), -0.05)
    hi = root_outward(f, math.log(s), 0.05)
    return s, math.exp(lo), math.exp(hi)


def ratio_interval(ya, ca, yb, cb, level):
    """exp(mu_a - mu_b) and its interval: Welch's t without censoring; with censoring the
    profile-likelihood interval, its threshold (nu + 1) ln(1 + t_nu^2/nu) (the summary's one-sample
    one) at Welch's nu on the event counts. None without two events in each."""
    if not np.any(ca) and not np.any(cb):  # nothing censored: Welch's t interval, exactly
        va, vb = np.var(ya, ddof=1) / len(ya), np.var(yb, ddof=1) / len(yb)
        nu = (va + vb) ** 2 / (va * va / (len(ya) - 1) + vb * vb / (len(yb) - 1))
        d0, h = float(np.mean(ya) - np.mean(yb)), student_t.ppf(0.5 + level / 2, nu) * math.sqrt(va + vb)
        return math.exp(d0), math.exp(d0 - h), math.exp(d0 + h)
    ma, mb = mle(ya, ca), mle(yb, cb)
    if ma is None or mb is None:
        return None
    l0 = ma[2] + mb[2]
    d0 = ma[0] - mb[0]
    # Welch-Satterthwaite degrees of freedom on the event counts: the two sizes have their own
    # sigma, and a pooled count under-covers when the smaller sample is the noisier one.
    da, db = int(np.sum(~ca)), int(np.sum(~cb))
    va, vb = ma[1] ** 2 / da, mb[1] ** 2 / db
    nu = max(1.0, (va + vb) ** 2 / (va * va / max(da - 1, 1) + vb * vb / max(db - 1, 1)))
    tq = student_t.ppf(0.5 + level / 2, nu)
    thr = (nu + 1) * math.log(1 + tq * tq / nu)

    def prof(d):
        def f(p):
            la, dma, dta = loglik_grad(ya, ca, p[0] + d, p[1])
            lb, dmb, dtb = loglik_grad(yb, cb, p[0], p[2])
            return -(la + lb), -np.array([dma + dmb, dta, dtb])

        x0 = [mb[0] + (d0 - d) * 0.5, math.log(ma[1]), math.log(mb[1])]
        return -float(minimize(f, x0, jac=True, method="BFGS", options={"gtol": 1e-9}).fun)

    f = lambda d: 2 * (l0 - prof(d)) - thr
    scale = 0.1 * (ma[1] + mb[1])
    return math.exp(d0), math.exp(root_outward(f, d0, -scale)), math.exp(root_outward(f, d0, scale))


def median_interval(x, level=0.95):
    """Sample median and the order-statistic interval [x_(l), x_(n+1-l)] of coverage >= level."""
    x = np.sort(np.asarray(x, float))
    n = len(x)
    med = float(np.median(x)) if n else math.nan
    best = None
    for l in range(1, n // 2 + 1):
        if binom.cdf(n - l, n, 0.5) - binom.cdf(l - 1, n, 0.5) >= level:
            best = l
    if best is None:
        return med, math.nan, math.nan
    return med, float(x[best - 1]), float(x[n - best])


def flow_interval(k, n, level=0.95):
    """k of n, with the Clopper-Pearson interval."""
    if n == 0:
        return math.nan, math.nan, math.nan
    a = 1 - level
    lo = 0.0 if k == 0 else float(beta.ppf(a / 2, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(1 - a / 2, k + 1, n - k))
    return k / n, lo, hi


# --- the study files ---------------------------------------------------------------------------

def read_size(path):
    import h5py
    f = h5py.File(path, "r")
    t = f["replica_table"]
    if len(f["conditions/index"][()]) != 1:
        sys.exit(f"{path}: expected one condition (one size), found {len(f['conditions/index'][()])}")
    status = text(t["status"][()])
    ids = text(t["id"][()])
    ok = [k for k in range(len(ids)) if status[k] == "ok"]
    at = min(5.0, float(f["conditions/cycle_limit"][0]))  # ru "after 5 cycles", or at a lower limit
    flow_all = t["flow_first_load"][()].astype(bool)
    flow = int(sum(flow_all[k] for k in ok))
    cyclic = [k for k in ok if not flow_all[k]]
    NL = t["N_L"][()][cyclic]
    cens = t["censored"][()][cyclic].astype(bool)
    ru5, before5, wall, prep, spc, spcs, particles = [], 0, [], [], [], [], set()
    for k in ok:
        g = f["replicas"][ids[k]]
        r = g["result"].attrs
        particles.add(int(r["particles"]))
        if "cost" in g:
            stages = [g["cost"][n].attrs for n in sorted(g["cost"])]
            wall.append(sum(float(a["wall_seconds"]) for a in stages if text([a["stage"]])[0] != "density limits"))
            total = sum(int(a["steps"]) for a in stages if text([a["stage"]])[0] != "density limits")
            prep.append(sum(int(a["steps"]) for a in stages if text([a["stage"]])[0] == "preparation") / max(total, 1))
        else:  # a file from before the cost breakdown: the whole replica
            wall.append(float(r["wall_seconds"]))
        if r["cycles_run"] > 0:
            spc.append(float(r["steps_per_cycle"]))
            loading = [a for a in stages if text([a["stage"]])[0] == "cyclic loading"] if "cost" in g else []
            # seconds per cycle of the loading itself (the older files: the whole replica's)
            spcs.append(float(loading[0]["wall_seconds"]) / float(r["cycles_run"]) if loading
                        else float(r["seconds_per_cycle"]))
        if r["liquefied"] and r["N_L"] <= at:
            before5 += 1
            ru5.append(math.inf)  # liquefied by then: above every r_u of a replica still standing
            continue
        cyc, ru = g["series/cycle"][()], g["series/ru"][()]
        ru5.append(float(np.interp(at, cyc, ru)) if cyc[0] <= at <= cyc[-1] else math.nan)
    mu_prep = [float(f["replicas"][ids[k]]["result"].attrs["mu_prep"]) for k in cyclic]
    Dr = [float(f["replicas"][ids[k]]["result"].attrs["Dr_reached"]) for k in cyclic]
    s = f["summary/conditions"]
    return {
        "path": path, "particles": sorted(particles), "n": len(ids), "failed": len(ids) - len(ok),
        "y": np.log(NL), "c": cens, "flow": flow, "ok": len(ok), "NL": NL, "mu_prep": np.array(mu_prep), "Dr": np.array(Dr),
        "prep": float(np.mean(prep)) if prep else math.nan,
        "median": (float(s["N_L"][0]), float(s["N_L_lo"][0]), float(s["N_L_hi"][0])),
        "method": text(s["method"][()])[0], "ru5": np.array(ru5), "before5": before5,
        "wall": float(np.median(wall)) if wall else math.nan,
        "spc": float(np.mean(spc)) if spc else math.nan, "spcs": float(np.mean(spcs)) if spcs else math.nan,
        "limit": float(f["conditions/cycle_limit"][0]), "at": at, "csr": float(f["conditions/CSR"][0]),
    }


def fmt(v, lo, hi, p=3):
    return f"{v:.{p}g} [{lo:.{p}g}, {hi:.{p}g}]"


def fmt_ru(v, lo, hi):
    f = [x if isinstance(x, str) else f"{x:.2g}" for x in (v, lo, hi)]
    return f"{f[0]} [{f[1]}, {f[2]}]"


def adjusted_ratio(sizes, level=0.90):
    """Post hoc: ln N_L = a_size + b mu_prep + e, e ~ N(0, s^2) censored at the limit (one b and one s
    for all sizes), fitted by maximum likelihood. Returns b, s, the R^2 of mu_prep within each size
    (liquefied replicas), and exp(a_small - a_largest) for each smaller size with its Wald interval:
    the size effect at equal preparation friction. Valid only if the friction's spread is not itself
    a size effect."""
    k = len(sizes)
    y = np.concatenate([d["y"] for d in sizes])
    c = np.concatenate([d["c"] for d in sizes])
    x = np.concatenate([d["mu_prep"] for d in sizes])
    g = np.concatenate([np.full(len(d["y"]), j) for j, d in enumerate(sizes)])

    def nll(th):
        mu = th[g] + th[k] * x
        return -loglik(y, c, mu, math.exp(th[k + 1]))

    th0 = np.array([float(np.mean(d["y"])) for d in sizes] + [0.0, 0.0])
    th = minimize(nll, th0, method="Nelder-Mead", options={"maxiter": 20000, "xatol": 1e-8, "fatol": 1e-10}).x
    th = minimize(nll, th, method="BFGS").x
    h = 1e-4  # central-difference Hessian of the negative log-likelihood
    n = len(th)
    H = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            e_i, e_j = np.eye(n)[i] * h, np.eye(n)[j] * h
            H[i, j] = (nll(th + e_i + e_j) - nll(th + e_i - e_j) - nll(th - e_i + e_j) + nll(th - e_i - e_j)) / (4 * h * h)
    cov = np.linalg.inv(H)
    z = norm.ppf(0.5 + level / 2)
    ratios = []
    for j in range(k - 1):
        dlt = th[j] - th[k - 1]
        se = math.sqrt(cov[j, j] + cov[k - 1, k - 1] - 2 * cov[j, k - 1])
        ratios.append((sizes[j]["particles"][0], math.exp(dlt), math.exp(dlt - z * se), math.exp(dlt + z * se)))
    r2 = []
    for d in sizes:
        m = ~d["c"]
        r2.append(float(np.corrcoef(d["mu_prep"][m], d["y"][m])[0, 1] ** 2) if m.sum() > 2 else math.nan)
    return th[k], math.exp(th[k + 1]), r2, ratios


def report(paths, figure):
    sizes = sorted((read_size(p) for p in paths), key=lambda d: d["particles"][0])
    for d in sizes:
        if len(d["particles"]) != 1:
            sys.exit(f"{d['path']}: replicas of several sizes {d['particles']}")
    at = sizes[0]["at"]
    print(f"condition: CSR {sizes[0]['csr']:.4g}, cycle limit {sizes[0]['limit']:.0f}")
    print("size | packings ok (failed) | liquefied / censored / flow on first load | median N_L [95% CI] (method) "
          f"| sigma ln N_L [95% CI] | ru at cycle {at:g} (q = 0), median [95% CI] (liquefied by then) "
          "| flow fraction [95% CI] | wall s per replica (no density limits) | preparation's share of steps "
          "| steps per cycle | s per cycle")
    for d in sizes:
        s = sigma_interval(d["y"], d["c"])
        r = median_interval(d["ru5"][~np.isnan(d["ru5"])])
        r = tuple("liquefied" if math.isinf(v) else v for v in r)
        print(f"{d['particles'][0]} | {d['ok']} ({d['failed']}) | {int(np.sum(~d['c']))} / {int(np.sum(d['c']))} / "
              f"{d['flow']} | {fmt(*d['median'])} ({d['method']}) | {fmt(*s)} | {fmt_ru(*r)} ({d['before5']}) | "
              f"{fmt(*flow_interval(d['flow'], d['ok']), p=2)} | {d['wall']:.0f} | {d['prep']:.0%} | {d['spc']:.0f} | "
              f"{d['spcs']:.2f}")
    for d in sizes:  # the state each size reached: one void ratio (the descent) or one friction
        m = ~d["c"]
        line = (f"  {d['particles'][0]}: Dr reached mean {np.mean(d['Dr']):.3f}, sd {np.std(d['Dr'], ddof=1):.3f}; "
                f"mu_prep mean {np.mean(d['mu_prep']):.4f}, sd {np.std(d['mu_prep'], ddof=1):.4f}")
        if m.sum() > 3 and np.ptp(d["Dr"][m]) > 0:
            r = float(np.corrcoef(d["Dr"][m], d["y"][m])[0, 1])
            lo, hi = (math.tanh(math.atanh(r) + z * 1.96 / math.sqrt(m.sum() - 3)) for z in (-1, 1))
            line += f"; corr(Dr, ln N_L) over the liquefied {r:+.2f}, 95% [{lo:+.2f}, {hi:+.2f}]"
        print(line)
    big = sizes[-1]
    chosen = None
    print(f"median N_L against the largest size ({big['particles'][0]}): ratio, 90% CI (equivalence, margin "
          f"+-{MARGIN:.0%}), 95% CI")
    for d in sizes[:-1]:
        r90 = ratio_interval(d["y"], d["c"], big["y"], big["c"], 0.90)
        r95 = ratio_interval(d["y"], d["c"], big["y"], big["c"], 0.95)
        if r90 is None:
            print(f"  {d['particles'][0]}: no ratio (fewer than 2 liquefied replicas at a size)")
            continue
        verdict = ("within 15%" if 1 - MARGIN < r90[1] and r90[2] < 1 + MARGIN else
                   "differs" if r90[2] < 1 - MARGIN or r90[1] > 1 + MARGIN else "undecided")
        print(f"  {d['particles'][0]}: {r90[0]:.3f}, 90% [{r90[1]:.3f}, {r90[2]:.3f}], 95% [{r95[1]:.3f}, {r95[2]:.3f}]: "
              f"{verdict}")
        if verdict == "within 15%" and chosen is None:
            chosen = d["particles"][0]
    fit = None
    one_friction = all(np.ptp(d["mu_prep"]) == 0 for d in sizes)
    if one_friction and len(sizes) >= 2:
        print("one preparation friction in every packing (fixed_friction): no adjustment for it")
    elif len(sizes) >= 2 and all(np.sum(~d["c"]) >= 3 for d in sizes):
        try:
            fit = adjusted_ratio(sizes)
        except (np.linalg.LinAlgError, ValueError, OverflowError):
            fit = None
        if fit is not None and not all(math.isfinite(v) for _, r, lo, hi in fit[3] for v in (r, lo, hi)):
            fit = None
    if len(sizes) >= 2 and fit is None and not one_friction:
        print("post hoc, at equal preparation friction: no fit (fewer than 3 liquefied replicas at a size, or a "
              "singular likelihood)")
    if fit is not None:
        b, sd, r2, ratios = fit
        print(f"post hoc, at equal preparation friction (ln N_L = a_size + b mu_prep, censored normal, one b and "
              f"sigma): b {b:.1f}, residual sigma {sd:.2f}; R^2 of mu_prep within each size (liquefied): "
              + ", ".join(f"{d['particles'][0]} {v:.2f}" for d, v in zip(sizes, r2))
              + "; mu_prep mean / sd: " + ", ".join(f"{d['particles'][0]} {np.mean(d['mu_prep']):.4f} / "
                                                     f"{np.std(d['mu_prep'], ddof=1):.4f}" for d in sizes))
        for n, r, lo, hi in ratios:
            print(f"  {n} against {big['particles'][0]} at equal mu_prep: {r:.3f}, 90% [{lo:.3f}, {hi:.3f}] (Wald)")
    if len(sizes) < 2:
        print("representative size: one size only, nothing to compare")
    elif chosen is not None:
        print(f"representative size: {chosen} spheres (the smallest within 15% of {big['particles'][0]})")
    else:
        print(f"representative size: none smaller than {big['particles'][0]} is shown within 15% of it")
    if figure:
        draw(sizes, figure)


def draw(sizes, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    # The state that varies between packings: the friction (the descent: one void ratio) or the
    # void ratio (fixed_friction: one friction).
    state = "Dr" if all(np.ptp(d["mu_prep"]) == 0 for d in sizes) else "mu_prep"
    fig, (ax, ax2, ax4, ax3) = plt.subplots(1, 4, figsize=(16, 3.8), gridspec_kw={"width_ratios": [1.3, 1, 1.2, 1]})
    rng = np.random.default_rng(0)
    for d in sizes:
        n = d["particles"][0]
        x = n * np.exp(rng.uniform(-0.08, 0.08, len(d["NL"])))
        ev = ~d["c"]
        ax.scatter(x[ev], d["NL"][ev], s=12, color="0.55", zorder=2)
        ax.scatter(x[d["c"]], d["NL"][d["c"]], marker="^", s=20, color="0.55", zorder=2)
        m, lo, hi = d["median"]
        ax.errorbar([n], [m], yerr=[[m - lo], [hi - m]] if math.isfinite(hi) else None, fmt="o", color="C0",
                    capsize=4, zorder=3)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("periodic specimen size (spheres)")
    ax.set_ylabel("cycles to liquefaction N_L")
    ax.set_title(f"N_L at CSR {sizes[0]['csr']:.3g}: replicas (triangles censored at {sizes[0]['limit']:.0f}),\n"
                 "censored median with 95% CI", fontsize=9)
    # r_u after 5 cycles: the spread between packings, which the size should narrow
    n_all = [d["particles"][0] for d in sizes]
    top = 1.08  # where a replica liquefied by cycle 5 is drawn
    for d in sizes:
        ru = d["ru5"][~np.isnan(d["ru5"])]
        x = d["particles"][0] * np.exp(rng.uniform(-0.08, 0.08, len(ru)))
        ax2.scatter(x[np.isfinite(ru)], ru[np.isfinite(ru)], s=12, color="0.55")
        ax2.scatter(x[np.isinf(ru)], np.full(int(np.isinf(ru).sum()), top), marker="x", s=14, color="0.35")
        if len(ru):
            m, lo, hi = (min(v, top) for v in median_interval(ru))
            ax2.errorbar([d["particles"][0]], [m], yerr=[[m - lo], [hi - m]], fmt="o", color="C1", capsize=4, zorder=3)
    ax2.axhline(1.0, color="0.8", lw=0.8)
    ax2.set_xscale("log")
    ax2.set_xlabel("periodic specimen size (spheres)")
    ax2.set_ylabel(f"r_u at cycle {sizes[0]['at']:g} (q = 0)")
    ax2.set_title("r_u at cycle 5 (crosses: liquefied by then),\nmedian with 95% CI", fontsize=9)
    # what the packings differ in: the preparation friction that reached the target void ratio
    for j, d in enumerate(sizes):
        ev = ~d["c"]
        x = d[state]
        ax4.scatter(x[ev], d["NL"][ev], s=14, color=f"C{j}", label=f"{d['particles'][0]} spheres")
        ax4.scatter(x[d["c"]], d["NL"][d["c"]], marker="^", s=20, color=f"C{j}")
    ax4.set_yscale("log")
    ax4.set_xlabel("preparation friction mu_prep (reaches the target e)" if state == "mu_prep" else
                   "relative density reached (one preparation friction)")
    ax4.set_ylabel("cycles to liquefaction N_L")
    ax4.set_title(f"N_L against the {'preparation friction' if state == 'mu_prep' else 'density reached'}"
                  "\n(post hoc; triangles censored)", fontsize=9)
    ax4.legend(fontsize=8)
    # what a replica costs: wall time per replica (median) and per cycle
    ax3.plot(n_all, [d["wall"] / 60 for d in sizes], "o-", color="C2", label="per replica (median)")
    ax3.plot(n_all, [d["spcs"] / 60 for d in sizes], "s--", color="C3", label="per cycle (mean)")
    ax3.set_xscale("log")
    ax3.set_yscale("log")
    ax3.set_xlabel("periodic specimen size (spheres)")
    ax3.set_ylabel("wall minutes on one core")
    ax3.set_title("cost", fontsize=9)
    ax3.legend(fontsize=8)
    for a in (ax, ax2, ax3):
        a.set_xticks(n_all)
        a.set_xticklabels([str(n) for n in n_all])
        a.minorticks_off()
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    print(f"figure: {path}")


# --- coverage of the intervals, by simulation -------------------------------------------------

CASES = [(30, 10, 0.0), (30, 10, 0.3), (30, 30, 0.3), (30, 10, 0.5)]


def coverage(reps, cases):
    print("coverage of the intervals (censored normals, censoring at a fixed limit):")
    for i in cases:
        na, nb, q = CASES[i]
        rng = np.random.default_rng(11 + i)
        limit = norm.ppf(1 - q) if q > 0 else math.inf
        hit90 = hit95 = hits = tried = 0
        for _ in range(reps):
            ya, yb = rng.standard_normal(na), rng.standard_normal(nb) * 1.3 + 0.2
            ca, cb = ya >= limit, yb >= (limit * 1.3 + 0.2)
            ya, yb = np.minimum(ya, limit), np.minimum(yb, limit * 1.3 + 0.2)
            r90 = ratio_interval(ya, ca, yb, cb, 0.90)
            r95 = ratio_interval(ya, ca, yb, cb, 0.95)
            s = sigma_interval(ya, ca)
            if r90 is None or r95 is None:
                continue
            tried += 1
            hit90 += r90[1] <= math.exp(-0.2) <= r90[2]
            hit95 += r95[1] <= math.exp(-0.2) <= r95[2]
            hits += s[1] <= 1.0 <= s[2]
        print(f"  n {na} vs {nb}, {q:.0%} censored: ratio 90% {hit90 / tried:.3f}, 95% {hit95 / tried:.3f}; "
              f"sigma 95% {hits / tried:.3f} ({tried} samples)")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args and args[0] == "--coverage":
        coverage(int(args[1]) if len(args) > 1 else 400,
                 [int(x) for x in args[2].split(",")] if len(args) > 2 else range(len(CASES)))
        sys.exit(0)
    fig = None
    if "--figure" in args:
        i = args.index("--figure")
        fig = args[i + 1]
        del args[i:i + 2]
    if not args:
        sys.exit(__doc__)
    report(args, fig)
