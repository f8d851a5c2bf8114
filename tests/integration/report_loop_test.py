"""`liq report` on a loop file (issue 17, acceptance 1, the loop figures): a small real loop, made
as bench/loop makes its proof but tiny (liq synth on 3 conditions of 2 packings each, then liq
loop with one candidate at one magnitude, 3-cycle limits, the quick replica looser than its
default, Dr 0.25, so that every packing builds pore pressure and liquefies within the limit), the loop resumed (it redoes no finished replica), then the report: its files,
every table number against the loop file (tests/support/report_check.py), each figure's marks,
and a progress line while it renders.

    /usr/bin/python3 report_loop_test.py BINARY_DIR OUT_DIR"""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
import report_check  # noqa: E402

SYNTH = """name: report_loop_data
seed: 11
base: {base}
packings: 2
set:
  loading.cycles: 3
  specimen.relative_density: 0.25
factors:
  loading.amplitude: [45.0e3, 50.0e3, 55.0e3]
"""
LOOP = """name: report_loop_model
seed: 3
base: {base}
packings: 2
set:
  loading.cycles: 3
  specimen.relative_density: 0.25
"""


def main(binary_dir, out_dir):
    if os.path.isdir(out_dir):
        shutil.rmtree(out_dir)  # this build's replicas, never an earlier build's
    os.makedirs(out_dir)
    base = os.path.join(HERE, "..", "..", "configs", "quick_uncalibrated.yaml")
    for name, text in (("synth.yaml", SYNTH), ("loop.yaml", LOOP)):
        with open(os.path.join(out_dir, name), "w") as f:
            f.write(text.format(base=base))
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    liq = os.path.join(binary_dir, "liq")
    mpi = ["mpirun", "--oversubscribe", "-np", "2", "--mca", "btl", "self,vader", liq]
    data, loop = os.path.join(out_dir, "data.yaml"), os.path.join(out_dir, "loop.h5")
    steps = [mpi + ["synth", "--study", os.path.join(out_dir, "synth.yaml"), "-q", "-o", data],
             mpi + ["loop", "--measured", data, "--study", os.path.join(out_dir, "loop.yaml"), "--candidate",
                    "compressibility", "--prior", "compressibility=0:1.67e-8", "--magnitudes", "1",
                    "--null-draws", "20", "-q", "-o", loop]]
    for argv in steps:
        r = subprocess.run(argv, env=env, capture_output=True, text=True)
        if r.returncode != 0:
            print(" ".join(argv), r.stdout, r.stderr, sep="\n")
            return 1
    last = r.stdout.strip().splitlines()[-1]
    failures = []
    # Resumed, the loop redoes no finished replica: every run of it reuses the store's.
    r = subprocess.run(steps[1] + ["--resume"], env=env, capture_output=True, text=True)
    if r.returncode != 0 or r.stdout.strip().splitlines()[-1] != last:
        failures.append(f"the resumed loop ended {r.returncode} with {r.stdout.strip().splitlines()[-1:]!r}")
    import glob
    import h5py
    runs = sorted(glob.glob(os.path.join(out_dir, "loop.runs", "*.h5")))
    if len(runs) < 2:
        failures.append(f"the loop wrote {len(runs)} run files (base and a signature at least)")
    for p in runs:
        with h5py.File(p, "r") as f:
            if int(f["run"].attrs["replicas_computed"]) != 0:
                failures.append(f"the resumed loop computed {int(f['run'].attrs['replicas_computed'])} replicas in {p}")
    if not last.startswith("effect=") or "rmse_log_before=" not in last or "loco_rmse_log=" not in last:
        failures.append(f"liq loop's last line is {last!r}")
    report = os.path.join(out_dir, "report")
    r = subprocess.run([liq, "report", loop, "-o", report], capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr)
        return 1
    if "report: figure: candidates and signatures" not in r.stderr:
        failures.append("no progress line while rendering")
    page, f = report_check.check_files(report)
    failures += f + report_check.check_numbers(loop, page) + report_check.check_loop_marks(loop, report)
    for stem in ("loop_conditions", "loop_candidates", "loop_residuals"):
        for ext in ("png", "svg"):
            p = os.path.join(report, f"{stem}.{ext}")
            if not os.path.isfile(p) or os.path.getsize(p) == 0:
                failures.append(f"figure {stem}.{ext} missing")
        if f"{stem}.png" not in page.refs:
            failures.append(f"index.html does not show {stem}.png")
    if len(page.numbers) < 30:
        failures.append(f"only {len(page.numbers)} table numbers: the tables are missing rows")
    text = open(os.path.join(report, "index.html")).read()
    for words in ("Verdict", "null draws", "re-calibrated at each magnitude", last):
        if words not in text:
            failures.append(f"the page does not say {words!r}")
    print(f"report_loop_test: {last}; {len(page.refs)} files referenced, {len(page.numbers)} table numbers checked")
    for x in failures:
        print("FAIL:", x)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
