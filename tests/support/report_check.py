"""Checks of a `liq report` directory against the study (or loop) file it was made from, independent of
analysis/ (plain h5py and html.parser): every file the page references exists and is not empty,
and every number in its tables equals the dataset and row it names (data-h5, data-row, times
data-scale; GROUP@NAME for an attribute) at the precision printed, under the header of that dataset and in its row; every
replica, fitted curve and effect has its mark in the figures (their SVG ids). Then, where Chromium can run, the page as a browser
renders it: every image loaded (naturalWidth > 0) and no console error.

    /usr/bin/python3 tests/support/report_check.py STUDY.h5 REPORT_DIR [--browser]

Exit 0 when every check holds, 1 with the failures listed, 77 (ctest's skip) when --browser
is asked for and Chromium or its driver cannot be started, with the reason."""
import html.parser
import math
import os
import sys

import h5py


# The dataset each table header may show (its name without _lo/_hi): a number under a header
# must come from that header's dataset, so a column filled from the wrong dataset fails.
HEADERS = {
    "CSR": "CSR", "sigma'_3c (kPa)": "sigma3", "cycle limit": "cycle_limit", "n": "n", "liquefied": "liquefied",
    "censored": "censored", "failed": "failed", "flow on first load": "flow_first_load",
    "N_L [95% CI] (cycles)": "N_L", "Kaplan-Meier median [95% CI]": "km_median",
    "peak r_u, mean [t 95% CI]": "ru_peak", "log-normal fit p": "lognormal_gof_p", "CSR levels": "levels",
    "replicas": "replicas", "packings": "packings", "flow (left out)": "flow_first_load", "a [95% CI]": "a",
    "b [95% CI]": "b", "CRR15 [95% CI]": "CRR15", "sigma of ln N_L within packings": "sigma_lnN",
    "sd of ln N_L between packings": "tau_packing", "pairs": "pairs", "censored pairs": "censored_pairs",
    "change of ln N_L [95% CI]": "change_lnN", "condition": "condition", "packing": "packing",
    "N_L (cycles)": "N_L", "peak r_u": "ru_peak",
    # a loop file's page
    "ln f (f in Hz)": "ln_f",
    "measured N_L (cycles)": "N_measured", "lab sigma of ln N_L": "sigma_ln",
    "model before [95%] (cycles)": "model_before|before", "model after [95%] (cycles)": "model_after|after",
    "residual before (ln)": "residual_before", "residual after (ln)": "residual_after", "estimate": "estimate",
    "se": "se", "z": "z", "p": "p", "Holm p": "p_holm", "fitted magnitude": "magnitude",
    "prior": "prior", "chi2": "chi2", "AICc": "aicc", "magnitude needed without bounds": "needed",
}


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs, self.numbers, self._num = [], [], None
        self.headers, self._th, self.column, self.table, self.tr = [], None, -1, -1, -1

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self.table += 1
            self.headers, self.tr = [], -1
        if tag == "th":
            self._th = ""
        if tag == "tr":
            self.column = -1
            self.tr += 1
        if tag == "td":
            self.column += 1
        if tag == "img" and "src" in a:
            self.refs.append(a["src"])
        if tag == "a" and "href" in a and "://" not in a["href"] and not a["href"].startswith("#"):
            self.refs.append(a["href"])
        if tag in ("link", "script") and ("href" in a or "src" in a):
            self.refs.append(a.get("href") or a.get("src"))
        if tag == "span" and "data-h5" in a:
            self._num = [a["data-h5"], int(a["data-row"]), float(a.get("data-scale", "1")), ""]

    def handle_data(self, data):
        if self._num is not None:
            self._num[3] += data
        if self._th is not None:
            self._th += data

    def handle_endtag(self, tag):
        if tag == "th" and self._th is not None:
            self.headers.append(self._th.strip())
            self._th = None
        if tag == "span" and self._num is not None:
            header = self.headers[self.column] if 0 <= self.column < len(self.headers) else ""
            self.numbers.append(tuple(self._num) + (header, self.table, self.tr))
            self._num = None


def printed_equal(text, value):
    """Whether `value` printed at the precision of `text` gives `text`'s number."""
    t = text.strip()
    if t == "-":
        return math.isnan(value)
    if t in ("inf", "-inf"):
        return math.isinf(value) and (value > 0) == (t == "inf")
    shown = float(t)
    if not math.isfinite(value):
        return False
    mantissa = t.lstrip("-").split("e")[0]
    digits = len(mantissa.replace(".", "").lstrip("0")) or 1
    if "." not in mantissa and "e" not in t:
        # an integer as printed: equal when the value is that integer, or rounds to it at 3 digits
        return value == shown or float(f"{value:.{max(digits, 3)}g}") == shown
    return float(f"{value:.{digits}g}") == shown


def check_files(report_dir):
    page = Page()
    with open(os.path.join(report_dir, "index.html")) as f:
        page.feed(f.read())
    failures = []
    for ref in page.refs:
        p = os.path.join(report_dir, ref)
        if not os.path.isfile(p) or os.path.getsize(p) == 0:
            failures.append(f"referenced file {ref} is missing or empty")
    return page, failures


def check_numbers(study, page):
    """Each number against its dataset and row; its dataset against its column's header; its row
    against its table row (row k of a table shows element k)."""
    failures = []
    with h5py.File(study, "r") as f:
        for path, row, scale, text, header, table, tr in page.numbers:
            if "@" in path:  # an attribute (a key-value table: no column header, no row to match)
                group, name = path.split("@", 1)
                value = float(f[group or "/"].attrs[name]) * scale
                if not printed_equal(text, value):
                    failures.append(f"{path} = {value!r} printed as {text!r}")
                continue
            v = f[path][()][row]
            value = float(v) * scale
            if not printed_equal(text, value):
                failures.append(f"{path}[{row}] = {value!r} printed as {text!r}")
            base = path.rsplit("/", 1)[-1]
            for suffix in ("_lo95", "_hi95", "_lo", "_hi"):
                if base.endswith(suffix):
                    base = base[: -len(suffix)]
                    break
            if base not in HEADERS.get(header, "").split("|"):
                failures.append(f"{path}[{row}] shown under the header {header!r} of table {table}")
            if row != tr - 1:  # tr 0 is the header row
                failures.append(f"{path}[{row}] shown in row {tr - 1} of table {table}")
    return failures


def check_marks(study, report_dir):
    """Every replica of a cyclic condition has its mark in the resistance figure (by its SVG id:
    liquefied, censored, flow or failed, and its table row), every fitted curve its line, band and
    CRR15, every estimable effect its bar, and every condition with a record its median in
    ru_cycles."""
    import re
    failures = []

    def ids(name):
        with open(os.path.join(report_dir, name)) as fh:
            return set(re.findall(r'id="([^"]+)"', fh.read()))

    res, eff, ru = ids("resistance.svg"), ids("effects.svg"), ids("ru_cycles.svg")
    with h5py.File(study, "r") as f:
        t = f["replica_table"]
        text = lambda d: [x.decode() if isinstance(x, bytes) else x for x in d[()]]  # noqa: E731
        status, test = text(t["status"]), text(f["conditions/test"])
        cond = t["condition"][()]
        for row in range(len(status)):
            if test[cond[row]] != "cyclic":
                continue
            kind = ("failed" if status[row] != "ok" else "flow" if t["flow_first_load"][row]
                    else "censored" if t["censored"][row] else "liquefied")
            if f"{kind}-{row}" not in res:
                failures.append(f"replica {row} ({kind}) has no mark in resistance.svg")
        cv = f["summary/curves"]
        for k, fitted in enumerate(cv["fitted"][()] if "fitted" in cv else []):
            for mark in ("curve", "curve-band", "crr15"):
                if fitted and f"{mark}-{k}" not in res:
                    failures.append(f"fitted curve {k} has no {mark} in resistance.svg")
        e = f["summary/effects"]
        for k, ok in enumerate(e["identifiable"][()] if "identifiable" in e else []):
            if ok and math.isfinite(e["change_lnN"][k]) and f"effect-{k}" not in eff:
                failures.append(f"effect {k} has no bar in effects.svg")
        for c in range(len(test)):
            ran = [r for r in range(len(status)) if cond[r] == c and status[r] == "ok"]
            if ran and f"ru_cycles-c{c}-p0-median" not in ru:
                failures.append(f"condition {c} has no median in ru_cycles.svg")
    return failures


def check_loop_marks(loop, report_dir):
    """Every condition of a loop file has its measured point, and its model before and after
    where they have an estimate, in loop_conditions.svg; every candidate with a finite AICc its
    bar in loop_candidates.svg, and every signature its line."""
    import re
    failures = []

    def ids(name):
        with open(os.path.join(report_dir, name)) as fh:
            return set(re.findall(r'id="([^"]+)"', fh.read()))

    cond, cand = ids("loop_conditions.svg"), ids("loop_candidates.svg")
    with h5py.File(loop, "r") as f:
        c = f["conditions"]
        for i in range(len(c["id"])):
            if f"measured-c{i}" not in cond:
                failures.append(f"condition {i} has no measured point in loop_conditions.svg")
            for arm in ("before", "after"):
                if math.isfinite(c[f"model_{arm}"][i]) and f"{arm}-c{i}" not in cond:
                    failures.append(f"condition {i} has no model {arm} in loop_conditions.svg")
        k = f["candidates"]
        for j in range(len(k["aicc"])):
            if math.isfinite(k["aicc"][j]) and f"candidate-{j}" not in cand:
                failures.append(f"candidate {j} has no bar in loop_candidates.svg")
        for name in f["signatures"]:
            if len(f["signatures"][name]["magnitudes"]) and f"signature-{name}" not in cand:
                failures.append(f"signature {name} has no line in loop_candidates.svg")
    return failures


def is_loop(path):
    with h5py.File(path, "r") as f:
        v = f.attrs.get("kind", "")
        return (v.decode() if isinstance(v, bytes) else str(v)) == "loop"


def check_browser(report_dir):
    """(failures, skip reason)."""
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.options import Options
        from selenium.webdriver.chrome.service import Service
    except ImportError as e:
        return [], f"python3-selenium is not installed ({e})"
    if not os.path.exists("/usr/bin/chromium") or not os.path.exists("/usr/bin/chromedriver"):
        return [], "Debian's chromium and chromium-driver are not installed"
    o = Options()
    o.binary_location = "/usr/bin/chromium"
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--allow-file-access-from-files", "--window-size=1280,900"):
        o.add_argument(arg)
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        d = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
    except Exception as e:  # noqa: BLE001 - any failure to start is a skip, with its reason
        return [], f"chromium did not start: {e}"
    failures = []
    try:
        d.get("file://" + os.path.abspath(os.path.join(report_dir, "index.html")))
        d.execute_script("return Promise.all(Array.from(document.images).map(i => i.decode().catch(() => 0)))")
        images = d.execute_script(
            "return Array.from(document.images).map(i => [i.getAttribute('src'), i.complete, i.naturalWidth])")
        if not images:
            failures.append("the rendered page has no image")
        for src, complete, width in images:
            if not complete or not width:
                failures.append(f"image {src} did not load in the browser (naturalWidth {width})")
        for entry in d.get_log("browser"):
            if entry.get("level") == "SEVERE":
                failures.append(f"console error: {entry.get('message')}")
        title = d.title
        if not title.startswith("liq report"):
            failures.append(f"page title {title!r}")
    finally:
        d.quit()
    return failures, ""


def main(argv):
    study, report_dir = argv[1], argv[2]
    page, failures = check_files(report_dir)
    failures += check_numbers(study, page)
    failures += check_loop_marks(study, report_dir) if is_loop(study) else check_marks(study, report_dir)
    print(f"report_check: {len(page.refs)} referenced files, {len(page.numbers)} table numbers checked")
    if "--browser" in argv:
        f, skip = check_browser(report_dir)
        if skip:
            print(f"report_check: browser check skipped: {skip}")
            if not failures:
                return 77
        failures += f
        if not skip:
            print("report_check: rendered in headless Chromium: every image loaded, no console error"
                  if not f else "report_check: browser check failed")
    for x in failures:
        print("FAIL:", x)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
