"""liq report: a study file's (or a loop file's) figures and tables as one self-contained page.

    /usr/bin/python3 analysis/report.py STUDY.h5|LOOP.h5 -o report/ [--measured POINTS.json]

(`liq report` runs this.) Writes report/index.html with the summary tables, a model-status
block and every figure as PNG and SVG beside it; nothing is fetched from anywhere. Every number
of a table carries the dataset and row it was read from (data-h5, data-row, data-scale), so a
test can check it against the file. POINTS.json, written by `liq report --measured`, lists
measured points {CSR, N_L, source, id} to overlay on the resistance curve.
"""
import argparse
import html
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

try:
    import liqh5  # noqa: E402
    import style  # noqa: E402
except ImportError as missing:
    sys.exit(f"report: {missing}: the figures need Debian's python3-numpy, python3-h5py and python3-matplotlib "
             "(bash scripts/setup.sh installs them)")

# Representative specimen sizes and loading-rate convergence measured per material (bench/rve_size,
# bench/rate_convergence; README, "Specimen size on the shipped fit", "Loading-rate convergence on the
# shipped fit").
MEASURED_SIZE = {
    "silty_sand_calibrated": "2000 periodic spheres (median N_L 1.044x that at 6000, 90% CI [0.953, 1.143], inside "
                             "+-15% by a margin of 0.007, so marginal: one 6000-sphere N_L half a cycle lower would undo "
                             "it; 600 spheres undecided at 1.112 [0.993, 1.246]; CSR 0.25 two-way, 80 T_1, one "
                             "preparation friction; bench/rve_size)",
}
MEASURED_RATE = {
    # material: (the converged periods_T1, what it rests on)
    "silty_sand_calibrated": (160, "on 32 paired periodic packings (600 spheres, CSR 0.25 two-way, one preparation "
                                   "friction) halving the rate from 160 to 320 T_1 moved N_L by -2.5% [90% CI -4.1, -0.9], "
                                   "inside the 5% margin over all pairs (on the 14 packings of 5-30 cycles -3.6% [-5.6, "
                                   "-1.5], not); from 80 to 160 by -4.2% [-6.0, -2.4], undecided; the step did not "
                                   "shrink measurably (+0.018 [-0.011, +0.046]), so the bias left at 160 T_1 is not bounded "
                                   "(bench/rate_convergence; periodic cell only, the cylinder and the biased train wave not "
                                   "measured)"),
}


def progress(message):
    sys.stderr.write(f"report: {message}\n")
    sys.stderr.flush()


def fmt(v, digits=3):
    if isinstance(v, str):
        return v
    v = float(v)
    if math.isnan(v):
        return "-"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if v == int(v) and abs(v) < 1e6:
        return str(int(v))
    return f"{v:.{digits}g}"


class Page:
    def __init__(self, study):
        self.s = study
        self.parts = []

    def num(self, path, row, value, scale=1.0, digits=3):
        """A number read from dataset `path`, row `row` (times `scale`), with where it came from."""
        v = float(value) * scale
        why = ""
        if math.isnan(v):
            why = row_reason(self.s.nan_reasons.get(path, ""), row)
        title = f' title="{html.escape(why)}"' if why else ""
        return (f'<span class="num" data-h5="{path}" data-row="{row}" data-scale="{scale:g}"{title}>'
                f"{fmt(v, digits)}</span>")

    def ci(self, base, column, row, scale=1.0):
        d = self.s.summary if base == "/summary/conditions" else self.s.curves if base == "/summary/curves" else self.s.effects
        return (self.num(f"{base}/{column}", row, d[column][row], scale) + " [" +
                self.num(f"{base}/{column}_lo", row, d[column + "_lo"][row], scale) + ", " +
                self.num(f"{base}/{column}_hi", row, d[column + "_hi"][row], scale) + "]")

    def add(self, text):
        self.parts.append(text)


def row_reason(reasons, row):
    """The part of a dataset's nan_reason that names this row ("why (conditions 0, 2); ...")."""
    import re
    for part in reasons.split("; "):
        m = re.search(r"\((?:conditions?|curves?|effects?|elements?) ([0-9, ]+)\)\s*$", part)
        if m and row in [int(x) for x in m.group(1).split(",") if x.strip()]:
            return part[:m.start()].strip()
    return reasons


def table(head, rows):
    h = "".join(f"<th>{x}</th>" for x in head)
    body = "".join("<tr>" + "".join(f"<td>{x}</td>" for x in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>"


def model_status(study):
    """Material (calibrated or as published), loading-rate setting, specimen size against a
    measured representative size, code version: from the replicas' resolved configs."""
    import re
    materials, rates, sizes, periods, geometries = set(), set(), set(), set(), set()
    for rep in study.replicas.values():
        if rep.status != "ok":
            continue  # a failed replica's particle count may be 0: it says nothing of the specimen
        y = rep.resolved
        m = re.search(r"^material:\n  name: (\S+)", y, re.M)
        f = re.search(r"^material_file: (\S+)", y, re.M)
        if m:
            materials.add((m.group(1), f.group(1) if f else ""))
        t = re.search(r"^time_scaling:\n  inertial_bound: (\S+)\n  periods_T1: (\S+)", y, re.M)
        if t:
            rates.add(f"T_sim = {fmt(float(t.group(2)))} T_1, inertial-number bound {fmt(float(t.group(1)))}")
            periods.add(t.group(2))
        g = re.search(r"^specimen:\n  geometry: (\S+)", y, re.M)
        sizes.add(f"{g.group(1) if g else '?'}, {int(rep.number('particles', 0))} particles")
        geometries.add(g.group(1) if g else "?")
    rows = []
    for name, file in sorted(materials):
        state = ("calibrated by liq calibrate (its file's header gives the fit)" if name.endswith("_calibrated")
                 else "not calibrated: as published or hand-set")
        rows.append(["material", f"{html.escape(name)} ({html.escape(file)}): {state}"])
    rate_status = []
    for n, _ in sorted(materials):
        if n in MEASURED_RATE:
            converged, basis = MEASURED_RATE[n]
            fastest = min((float(p) for p in periods), default=0.0)
            verdict = ("rate convergence measured for the periodic cell only" if geometries - {"periodic"} else
                       f"converged by the halving rule (T_sim >= {converged} T_1; the remaining bias is not "
                       f"bounded)" if fastest >= converged else
                       f"NOT rate-converged: below the {converged} T_1 measured as converged")
            rate_status.append(f"{verdict}; {basis}")
    rows.append(["loading rate", ("; ".join(sorted(rates)) or "-") + "; " +
                 html.escape(rate_status[0] if rate_status else "loading-rate convergence not measured for this material")])
    for s in sorted(sizes):
        known = [MEASURED_SIZE[n] for n, _ in materials if n in MEASURED_SIZE]
        rows.append(["specimen", html.escape(s) + ("; representative size " + known[0] if known else
                                                   "; no representative size measured for this material")])
    rows.append(["code", f"liq {html.escape(str(study.attrs.get('liq_version', '?')))}"])
    rows.append(["study", f"{html.escape(str(study.attrs.get('name', '')))}: {study.n_conditions} conditions, "
                 f"{len(study.table['id'])} replicas in use, seed {html.escape(str(study.attrs.get('seed', '')))}"])
    return table(["", ""], rows)


def condition_table(p):
    s, c, m = p.s, p.s.conditions, p.s.summary
    labels = style.condition_labels(s)
    rows = []
    for i in range(s.n_conditions):
        sw = f'<span class="swatch" style="background:{_hex(style.colour(i, s.n_conditions))}"></span>'
        rows.append([sw + html.escape(labels[i]),
                     p.num("/conditions/CSR", i, c["CSR"][i]),
                     p.num("/conditions/sigma3", i, c["sigma3"][i], 1e-3),
                     p.num("/conditions/cycle_limit", i, c["cycle_limit"][i]),
                     p.num("/summary/conditions/n", i, m["n"][i]),
                     p.num("/summary/conditions/liquefied", i, m["liquefied"][i]),
                     p.num("/summary/conditions/censored", i, m["censored"][i]),
                     p.num("/summary/conditions/failed", i, m["failed"][i]),
                     p.num("/summary/conditions/flow_first_load", i, m["flow_first_load"][i]),
                     p.ci("/summary/conditions", "N_L", i),
                     html.escape(str(m["method"][i])),
                     p.ci("/summary/conditions", "km_median", i),
                     p.ci("/summary/conditions", "ru_peak", i),
                     p.num("/summary/conditions/lognormal_gof_p", i, m["lognormal_gof_p"][i])])
    return table(["condition", "CSR", "sigma'_3c (kPa)", "cycle limit", "n", "liquefied", "censored", "failed",
                  "flow on first load", "N_L [95% CI] (cycles)", "estimate", "Kaplan-Meier median [95% CI]",
                  "peak r_u, mean [t 95% CI]", "log-normal fit p"], rows)


def curve_table(p):
    cv = p.s.curves
    rows = []
    for k in range(len(cv.get("group", []))):
        flag = " (extrapolated)" if cv["CRR15_extrapolated"][k] else ""
        rows.append([html.escape(cv["group"][k]), html.escape(cv["conditions"][k]),
                     p.num("/summary/curves/levels", k, cv["levels"][k]),
                     p.num("/summary/curves/replicas", k, cv["replicas"][k]),
                     p.num("/summary/curves/packings", k, cv["packings"][k]),
                     p.num("/summary/curves/flow_first_load", k, cv["flow_first_load"][k]),
                     p.ci("/summary/curves", "a", k), p.ci("/summary/curves", "b", k),
                     p.ci("/summary/curves", "CRR15", k) + flag,
                     p.num("/summary/curves/sigma_lnN", k, cv["sigma_lnN"][k]),
                     p.num("/summary/curves/tau_packing", k, cv["tau_packing"][k])])
    if not rows:
        return "<p>No resistance curve: no group of conditions with at least 3 CSR levels.</p>"
    return table(["group", "conditions", "CSR levels", "replicas", "packings", "flow (left out)", "a [95% CI]",
                  "b [95% CI]", "CRR15 [95% CI]", "sigma of ln N_L within packings",
                  "sd of ln N_L between packings"], rows)


def effect_table(p):
    e = p.s.effects
    rows = []
    for k in range(len(e.get("factor", []))):
        change = (p.ci("/summary/effects", "change_lnN", k) if e["identifiable"][k]
                  else "not identifiable (no resolved input changes)")
        rows.append([html.escape(e["factor"][k]), html.escape(e["level"][k]), html.escape(e["base"][k]),
                     p.num("/summary/effects/pairs", k, e["pairs"][k]),
                     p.num("/summary/effects/packings", k, e["packings"][k]),
                     p.num("/summary/effects/censored_pairs", k, e["censored_pairs"][k]), change])
    if not rows:
        return "<p>No main effect: no grid factor with two levels and no sampled parameter.</p>"
    return table(["factor", "level", "against", "pairs", "packings", "censored pairs",
                  "change of ln N_L [95% CI]"], rows)


def replica_table(p):
    t = p.s.table
    rows = []
    for i in range(len(t["id"])):
        if t["status"][i] != "ok":
            mark = '<span class="bad">failed</span>: ' + html.escape(t["reason"][i])
        elif t["flow_first_load"][i]:
            mark = '<span class="warn">flow on first load</span>'
        elif t["censored"][i]:
            mark = "censored (N_L &gt; limit)"
        else:
            mark = "liquefied" if t["liquefied"][i] else "-"
        ok = t["status"][i] == "ok"
        n_l = p.num("/replica_table/N_L", i, t["N_L"][i]) if ok else "-"
        if ok and t["censored"][i]:
            n_l = "&gt; " + n_l
        rows.append([p.num("/replica_table/condition", i, t["condition"][i]),
                     p.num("/replica_table/packing", i, t["packing"][i]),
                     f"<code>{html.escape(t['id'][i])}</code>", mark, n_l,
                     p.num("/replica_table/ru_peak", i, t["ru_peak"][i]) if ok else "-"])
    return table(["condition", "packing", "replica", "outcome", "N_L (cycles)", "peak r_u"], rows)


def _hex(rgba):
    return "#" + "".join(f"{int(round(255 * x)):02x}" for x in rgba[:3])


CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:0;color:#1d2330;background:#f6f7f9}
header{background:#1d2330;color:#fff;padding:18px 32px}header h1{margin:0;font-size:22px}
header p{margin:4px 0 0;color:#c8cdd8;font-size:13px}main{padding:8px 32px 40px;max-width:1180px}
section{background:#fff;border-radius:8px;box-shadow:0 1px 3px rgba(0,0,0,.08);padding:14px 20px;margin:16px 0}
h2{font-size:17px;margin:4px 0 10px}table{border-collapse:collapse;font-size:12.5px;width:100%}
th{background:#eef0f4;text-align:left;padding:5px 7px;font-weight:600}td{padding:4px 7px;border-top:1px solid #e6e8ee}
.num{font-variant-numeric:tabular-nums}.swatch{display:inline-block;width:10px;height:10px;border-radius:2px;margin-right:6px}
.bad{color:#b3261e;font-weight:600}.warn{color:#a05a00;font-weight:600}
figure{margin:10px 0 22px}figure img{max-width:100%;height:auto;border:1px solid #e6e8ee;border-radius:4px}
figcaption{font-size:12.5px;color:#4a5263;margin-top:4px}.grid{display:grid;grid-template-columns:1fr;gap:4px}
"""


def loop_page(loop, outdir, source):
    """A loop file's page: the verdict and its evidence, per condition measured against the
    model before and after, the residual tests, the candidates, and the loop's figures."""
    import fig_loop
    a = loop.attrs
    p = Page(loop)
    progress("figure: measured against the model, before and after")
    figs = [("loop_conditions", "Per condition: measured N_L, the model before and after with their 95% intervals",
             fig_loop.conditions(loop, outdir))]
    progress("figure: candidates and signatures")
    figs.append(("loop_candidates", "Each candidate's AICc against the generic term (a level and slopes in the "
                 "varying descriptors, the best subset) and its signature at the prior's far end", fig_loop.candidates(loop, outdir)))
    progress("figure: residual against each descriptor")
    figs.append(("loop_residuals", "The residual against each descriptor that varies in the data, before and after",
                 fig_loop.residuals(loop, outdir)))
    c = loop.conditions
    rows = []
    for i in range(len(c["id"])):
        ci = lambda key: (p.num(f"/conditions/model_{key}", i, c[f"model_{key}"][i]) + " [" +  # noqa: E731
                          p.num(f"/conditions/{key}_lo95", i, c[f"{key}_lo95"][i]) + ", " +
                          p.num(f"/conditions/{key}_hi95", i, c[f"{key}_hi95"][i]) + "]")
        sw = f'<span class="swatch" style="background:{_hex(style.colour(i, len(c["id"])))}"></span>'
        rows.append([sw + html.escape(c["id"][i]), p.num("/conditions/CSR", i, c["CSR"][i]),
                     p.num("/conditions/ln_f", i, c["ln_f"][i]),
                     p.num("/conditions/N_measured", i, c["N_measured"][i]),
                     p.num("/conditions/sigma_ln", i, c["sigma_ln"][i]) + " (" + html.escape(c["sigma_source"][i]) + ")",
                     ci("before"), ci("after"),
                     p.num("/conditions/residual_before", i, c["residual_before"][i]),
                     p.num("/conditions/residual_after", i, c["residual_after"][i]),
                     html.escape(c["why"][i]) or "compared"])
    cond = table(["test", "CSR", "ln f (f in Hz)", "measured N_L (cycles)", "lab sigma of ln N_L", "model before [95%] (cycles)",
                  "model after [95%] (cycles)", "residual before (ln)", "residual after (ln)", "status"], rows)
    d = loop.diagnosis
    rows = [[html.escape(d["name"][k]), p.num("/diagnosis/estimate", k, d["estimate"][k]),
             p.num("/diagnosis/se", k, d["se"][k]), p.num("/diagnosis/z", k, d["z"][k]),
             p.num("/diagnosis/p", k, d["p"][k]), p.num("/diagnosis/p_holm", k, d["p_holm"][k]),
             "significant" if d["rejected"][k] else "-"] for k in range(len(d.get("name", [])))]
    diag = table(["test", "estimate", "se", "z", "p", "Holm p", "at alpha"], rows)
    k = loop.candidates
    unit = lambda name: html.escape(str(loop.signatures.get(name, {}).get("magnitude_unit", "")))  # noqa: E731
    rows = [[html.escape(k["name"][j]) + " <small>" + unit(k["name"][j]) + "</small>",
             p.num("/candidates/magnitude", j, k["magnitude"][j]) + (" (at a bound)" if k["at_bound"][j] else ""),
             p.num("/candidates/prior_lo", j, k["prior_lo"][j]) + " to " +
             p.num("/candidates/prior_hi", j, k["prior_hi"][j]),
             p.num("/candidates/chi2", j, k["chi2"][j]), p.num("/candidates/aicc", j, k["aicc"][j]),
             "yes" if k["explains"][j] else "no", p.num("/candidates/needed", j, k["needed"][j])]
            for j in range(len(k.get("name", [])))]
    cand = table(["candidate", "fitted magnitude", "prior", "chi2", "AICc", "leaves no significant residual",
                  "magnitude needed without bounds"], rows)
    names = html.escape(str(a.get("names", "")))
    status = [["verdict", f"<b>{html.escape(str(a.get('verdict', '')))}</b>" + (f" ({names})" if names else "") +
               f": {html.escape(str(a.get('reason', '')))}"],
              ["last line", f"<code>{html.escape(str(a.get('last_line', '')))}</code>"],
              ["generic term", f"{html.escape(', '.join(loop.discrepancy.get('terms', [])))}: AICc " +
               p.num("/discrepancy@aicc", 0, loop.discrepancy.get("aicc", float("nan")))],
              ["with the default lab sigma at " + p.num("/sensitivity@sigma_lnN", 0,
                                                       loop.sensitivity.get("sigma_lnN", float("nan"))) +
               " (where the data set's default applied; a sigma an outcome gives stays)",
               html.escape(str(loop.sensitivity.get("verdict", "-"))) + " " +
               html.escape(str(loop.sensitivity.get("names", "")))],
              ["re-calibrated at each magnitude", "yes" if int(a.get("recalibrated", 0)) else
               "no (no calibrated material yet): signatures measured on the base as it is"],
              ["calibration uncertainty", html.escape(str(a.get("calibration_uncertainty", "")))],
              ["specimen offset", p.num("/@offset", 0, a.get("offset", 0)) + " +- " +
               p.num("/@offset_sd", 0, a.get("offset_sd", 0)) + " (ln N_L)"],
              ["command", f"<code>{html.escape(str(a.get('command', '')))}</code>"],
              ["code", f"liq {html.escape(str(a.get('code_version', '?')))}"]]
    if loop.null_draws:
        nd = loop.null_draws
        n = lambda k: p.num(f"/null_draws@{k}", 0, nd[k])  # noqa: E731
        status.append(["null draws", f"{n('draws')} draws: effect {n('effect')}, ambiguous {n('ambiguous')}, "
                       f"unexplained {n('unexplained')}, none {n('none')}; Clopper-Pearson 95% upper bound of an "
                       f"effect {n('effect_upper95')}"])
    out = [f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>liq report: loop</title>"
           f"<style>{CSS}</style></head><body>",
           f"<header><h1>liq report: loop</h1><p>{html.escape(os.path.abspath(source))}</p></header><main>",
           "<section><h2>Verdict</h2>" + table(["", ""], status) + "</section>",
           "<section><h2>Conditions</h2>" + cond + "<p>Residual: ln N_model - ln N_measured (the model's "
           "censored log-normal median, plus the specimen offset). A dash: no estimate (status says why).</p>"
           "</section>",
           "<section><h2>Residual pattern</h2>" + diag + "<p>Generalised least squares on the residual's "
           "covariance (the lab's scatter, the model's estimates correlated through shared packings, the "
           "specimen offset); Holm-corrected over the tests.</p></section>",
           "<section><h2>Candidates</h2>" + cand + "</section>",
           "<section><h2>Figures</h2><div class=\"grid\">"]
    for stem, caption, png in figs:
        out.append(f'<figure id="{stem}"><img src="{png}" alt="{html.escape(caption)}">'
                   f'<figcaption>{html.escape(caption)} (<a href="{stem}.svg">SVG</a>)</figcaption></figure>')
    out.append("</div></section></main></body></html>")
    with open(os.path.join(outdir, "index.html"), "w") as f:
        f.write("\n".join(out))
    progress(f"wrote {os.path.join(outdir, 'index.html')} ({len(figs)} figures)")


def main(argv=None):
    ap = argparse.ArgumentParser(description="liq report: figures and tables of a liq study file")
    ap.add_argument("file")
    ap.add_argument("-o", "--output", default="report")
    ap.add_argument("--measured", help="JSON list of measured points (written by liq report --measured)")
    a = ap.parse_args(argv)
    kind = liqh5.kind(a.file)
    if kind == "loop":
        os.makedirs(a.output, exist_ok=True)
        progress(f"reading {a.file}")
        return loop_page(liqh5.Loop(a.file), a.output, a.file)
    if kind != "study":
        sys.exit(f"report: {a.file} is {'a replica file' if kind == 'replica' else 'not a liq study or loop file'}: "
                 "liq report reads a study file (liq ensemble -o FILE.h5) or a loop file (liq loop -o FILE.h5)")
    os.makedirs(a.output, exist_ok=True)
    progress(f"reading {a.file}")
    study = liqh5.Study(a.file)
    measured = json.load(open(a.measured)) if a.measured else None

    import fig_effects
    import fig_histories
    import fig_loops
    import fig_resistance
    figs = []
    figs += fig_histories.figures(study, a.output, lambda m: progress(f"figure: {m}"))
    progress("figure: hysteresis loops and stress paths")
    figs.append(("loops", "q-eps_a hysteresis loops and the effective stress path q-p' of the representative "
                 "replica of each condition (the liquefied one nearest the condition's median N_L)",
                 fig_loops.figure(study, a.output)))
    progress("figure: cyclic resistance curve")
    figs.append(("resistance", "Cyclic resistance: CSR against N_L, the fitted power law with its 95% band and "
                 "CRR15; censored replicas as arrows, flow on first load and failed replicas marked",
                 fig_resistance.figure(study, a.output, measured)))
    progress("figure: main effects")
    figs.append(("effects", "Main effects on N_L (paired by packing)", fig_effects.figure(study, a.output)))

    p = Page(study)
    name = html.escape(str(study.attrs.get("name", "")))
    out = [f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>liq report: {name}</title>"
           f"<style>{CSS}</style></head><body>",
           f"<header><h1>liq report: {name}</h1><p>{html.escape(os.path.abspath(a.file))}</p></header><main>",
           "<section><h2>Model status</h2>" + model_status(study) + "</section>",
           "<section><h2>Conditions</h2>" + condition_table(p) +
           "<p>N_L: cycles to liquefaction over the cyclic replicas (flow on first load counted apart and kept "
           "out). Estimate: <b>t</b> the geometric mean with the t interval of ln N_L (nothing censored); "
           "<b>censored_profile</b> the censored log-normal median with its profile interval; "
           "<b>order_statistics</b> the sample median with its distribution-free interval. Peak r_u: the mean "
           "over the replicas that ran, with a t interval (r_u is at most 1 and a replica stops at its "
           "criterion, so an edge above 1 says the interval is wide, not that r_u can be). A dash is a "
           "value that does not apply (hover for why); inf an unbounded side.</p></section>",
           "<section><h2>Resistance curves</h2>" + curve_table(p) + "</section>",
           "<section><h2>Main effects</h2>" + effect_table(p) + "</section>",
           "<section><h2>Figures</h2><div class=\"grid\">"]
    for stem, caption, png in figs:
        out.append(f'<figure id="{stem}"><img src="{png}" alt="{html.escape(caption)}">'
                   f'<figcaption>{html.escape(caption)} (<a href="{stem}.svg">SVG</a>)</figcaption></figure>')
    out.append("</div></section>")
    out.append("<section><h2>Replicas</h2>" + replica_table(p) + "</section></main></body></html>")
    with open(os.path.join(a.output, "index.html"), "w") as f:
        f.write("\n".join(out))
    progress(f"wrote {os.path.join(a.output, 'index.html')} ({len(figs)} figures)")


if __name__ == "__main__":
    main()
