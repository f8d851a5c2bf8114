"""Checks of a `liq report` directory against the study file it was made from, independent of
analysis/ (plain h5py and html.parser): every file the page references exists and is not empty,
and every number in its tables equals the dataset and row it names (data-h5, data-row, times
data-scale) at the precision printed. Then, where Chromium can run, the page as a browser
renders it: every image loaded (naturalWidth > 0) and no console error.

    /usr/bin/python3 tests/support/report_check.py STUDY.h5 REPORT_DIR [--browser]

Exit 0 when every check holds, 1 with the failures listed, 77 (ctest's skip) when --browser
is asked for and Chromium or its driver cannot be started, with the reason."""
import html.parser
import math
import os
import sys

import h5py


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs, self.numbers, self._num = [], [], None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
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

    def handle_endtag(self, tag):
        if tag == "span" and self._num is not None:
            self.numbers.append(tuple(self._num))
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
    failures = []
    with h5py.File(study, "r") as f:
        for path, row, scale, text in page.numbers:
            v = f[path][()][row]
            value = float(v) * scale
            if not printed_equal(text, value):
                failures.append(f"{path}[{row}] = {value!r} printed as {text!r}")
    return failures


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
