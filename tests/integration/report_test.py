"""`liq report` on a study with a censored, a liquefied, a flowed and two failed replicas (issue
17, acceptance 1 and 3): a 3-cycle study of the quick replica on 2 packings, run by liq_faults
(the test-only build whose `fault` effect aborts its replica) under mpirun -np 2; then the
report, its files and every table number against the study file (tests/support/report_check.py),
and the marks: the replica table names each outcome, and the figures' SVG text carries the
legend entries of the censored, flowed and failed replicas.

    /usr/bin/python3 report_test.py BINARY_DIR OUT_DIR"""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
import report_check  # noqa: E402

STUDY = """name: report_marks
seed: 7
base: {base}
packings: 2
set:
  loading.cycles: 3
  specimen.preparation: friction  # its packings give the censored and the flowed replica
conditions:
  - {{loading.amplitude: 37.5e3}}
  - {{loading.amplitude: 60.0e3}}
  - {{loading.amplitude: 37.5e3, material.effects: "[{{effect: fault, kind: 6, after: 20000}}]"}}
"""


def check_median_interval():
    """analysis/style.median_interval: its ranks by hand (n = 6: [X_(1), X_(6)], 1 - 2/64; n = 10:
    [X_(2), X_(9)], 1 - 22/1024; n = 5: the range, 1 - 2^-4), and its coverage of the median of an
    exponential over 4000 samples of 8 (nominal 1 - 2 * 9/256 = 92.97%: at least that, within the
    simulation's 3 sd of 0.4%)."""
    sys.path.insert(0, os.path.join(HERE, "..", "..", "analysis"))
    import numpy as np
    import style
    out = []
    for n, lo, hi, cover in ((6, 0, 5, 1 - 2 / 64), (10, 1, 8, 1 - 22 / 1024), (5, 0, 4, 1 - 2 ** -4)):
        x = np.arange(n, dtype=float) * 10
        _, l, h, c = style.median_interval(x[::-1])
        if (l, h) != (x[lo], x[hi]) or abs(c - cover) > 1e-12:
            out.append(f"median_interval n={n}: [{l}, {h}] coverage {c}, expected [{x[lo]}, {x[hi]}] {cover}")
    rng = np.random.default_rng(5)
    hits = 0
    for _ in range(4000):
        _, l, h, c = style.median_interval(rng.exponential(size=8))
        hits += l <= np.log(2) <= h
    if not hits / 4000 >= c - 3 * (c * (1 - c) / 4000) ** 0.5:
        out.append(f"median_interval covers the median in {hits / 40:.1f}% of samples of 8, nominal {100 * c:.1f}%")
    return out


def main(binary_dir, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    study = os.path.join(out_dir, "report_marks.yaml")
    with open(study, "w") as f:
        f.write(STUDY.format(base=os.path.join(HERE, "..", "..", "configs", "quick_uncalibrated.yaml")))
    h5 = os.path.join(out_dir, "report_marks.h5")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    for stale in (h5, h5[:-3] + ".replicas"):  # this build's replicas, never an earlier build's
        if os.path.isdir(stale):
            shutil.rmtree(stale)
        elif os.path.isfile(stale):
            os.remove(stale)
    r = subprocess.run(["mpirun", "--oversubscribe", "-np", "2", os.path.join(binary_dir, "liq_faults"),
                        "ensemble", study, "-o", h5], env=env, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr)
        return 1
    report = os.path.join(out_dir, "report")
    r = subprocess.run([os.path.join(binary_dir, "liq"), "report", h5, "-o", report], capture_output=True, text=True)
    print(r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "")
    if r.returncode != 0:
        print(r.stdout, r.stderr)
        return 1
    failures = []
    if "report: figure: pore pressure ratio against cycles" not in r.stderr:
        failures.append("no progress line while rendering")
    page, f = report_check.check_files(report)
    failures += f + report_check.check_numbers(h5, page) + report_check.check_marks(h5, report)
    failures += check_median_interval()
    expected = ["ru_cycles", "ru_life", "strain_cycles", "coordination", "porosity", "chains", "anisotropy",
                "energies", "loops", "resistance", "effects"]
    for stem in expected:
        for ext in ("png", "svg"):
            p = os.path.join(report, f"{stem}.{ext}")
            if not os.path.isfile(p) or os.path.getsize(p) == 0:
                failures.append(f"figure {stem}.{ext} missing")
        if f"{stem}.png" not in page.refs:
            failures.append(f"index.html does not show {stem}.png")
    # The study holds each kind of outcome (else the marks below would test nothing).
    import h5py
    with h5py.File(h5, "r") as f5:
        t = f5["replica_table"]
        status = [s.decode() if isinstance(s, bytes) else s for s in t["status"][()]]
        kinds = {"failed": status.count("failed"), "flow": int(sum(t["flow_first_load"][()])),
                 "censored": int(sum(t["censored"][()]))}
    if min(kinds.values()) < 1:
        failures.append(f"the study lacks an outcome kind to mark: {kinds}")
    text = open(os.path.join(report, "index.html")).read()
    for mark in ("failed</span>", "flow on first load</span>", "censored (N_L &gt; limit)"):
        if mark not in text:
            failures.append(f"replica table does not mark '{mark}'")
    svg = open(os.path.join(report, "resistance.svg")).read()
    for mark in ("censored: N_L &gt; cycle limit", "flow on first load (kept out of the fit)", "failed (no N_L"):
        if mark not in svg:
            failures.append(f"resistance figure has no legend entry '{mark}'")
    svg = open(os.path.join(report, "ru_cycles.svg")).read()
    if "2 failed, not drawn" not in svg or "1 flow on first load" not in svg:
        failures.append("ru_cycles legend does not count the failed and flowed replicas")
    print(f"report_test: {len(page.refs)} files referenced, {len(page.numbers)} table numbers checked, "
          f"outcomes {kinds}")
    for x in failures:
        print("FAIL:", x)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
