"""Reads the rounds of bench/suite_time/run.sh and prints what side B costs the suite over side A.

Per side: the median over rounds of ctest's wall time and of the sum of its test times (the sum is
steadier: it does not depend on how -j2 happened to pack the tests). Per test: the median time on
each side, and the tests only one side has. A difference is only read as real when it exceeds the
spread of the rounds on that side (max - min), which the table prints beside it.
Usage: /usr/bin/python3 bench/suite_time/compare.py OUT_DIR ROUNDS A_LABEL B_LABEL
"""
import re
import statistics
import sys

LINE = re.compile(r"Test\s+#\d+: (\S+) \.*\s*(\**\s*\S+(?: \S+)*?)\s+([\d.]+) sec")


def read(path):
    times, status, wall = {}, {}, None
    with open(path) as f:
        for line in f:
            m = LINE.search(line)
            if m:
                times[m.group(1)] = float(m.group(3))
                status[m.group(1)] = m.group(2).strip("* ")
            elif line.startswith("wall "):
                wall = float(line.split()[1]) / 1000.0
    if wall is None or not times:
        sys.exit(f"compare.py: {path} has no ctest results")
    return times, status, wall


def main():
    out, rounds, label_a, label_b = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
    sides = {}
    for side in "ab":
        runs = [read(f"{out}/{side}-{k}.log") for k in range(1, rounds + 1)]
        sides[side] = runs
    print(f"\nsuite time, A = {label_a}, B = {label_b}, {rounds} round(s) each, ctest -j2 -LE long\n")
    print(f"{'':6} {'ctest wall [s]':>24} {'sum of tests [s]':>24} {'tests':>6}")
    summary = {}
    for side, label in (("a", label_a), ("b", label_b)):
        walls = [r[2] for r in sides[side]]
        sums = [sum(r[0].values()) for r in sides[side]]
        summary[side] = (statistics.median(walls), statistics.median(sums))
        spread = lambda v: f" ({min(v):.0f}-{max(v):.0f})" if len(v) > 1 else ""
        print(f"{side.upper():6} {statistics.median(walls):>12.1f}{spread(walls):>12} "
              f"{statistics.median(sums):>12.1f}{spread(sums):>12} {len(sides[side][0][0]):>6}")
    dw = summary["b"][0] - summary["a"][0]
    ds = summary["b"][1] - summary["a"][1]
    print(f"B - A  {dw:>+12.1f} s wall ({dw / 60:+.2f} min) {ds:>+16.1f} s of tests ({ds / 60:+.2f} min)\n")

    def med(side, name):
        v = [r[0][name] for r in sides[side] if name in r[0]]
        return (statistics.median(v), max(v) - min(v)) if v else None

    names_a = set().union(*(r[0] for r in sides["a"]))
    names_b = set().union(*(r[0] for r in sides["b"]))
    rows = []
    for name in sorted(names_a | names_b):
        ma, mb = med("a", name), med("b", name)
        rows.append((name, ma, mb))
    rows.sort(key=lambda r: -abs((r[2][0] if r[2] else 0) - (r[1][0] if r[1] else 0)))
    print(f"{'test':44} {'A [s]':>14} {'B [s]':>14} {'B - A':>8}")
    for name, ma, mb in rows:
        fa = f"{ma[0]:.1f} +-{ma[1] / 2:.1f}" if ma else "-"
        fb = f"{mb[0]:.1f} +-{mb[1] / 2:.1f}" if mb else "-"
        d = (mb[0] if mb else 0) - (ma[0] if ma else 0)
        print(f"{name:44} {fa:>14} {fb:>14} {d:>+8.1f}")
    only_b = sorted(names_b - names_a)
    only_a = sorted(names_a - names_b)
    if only_b:
        print(f"\nonly in B ({len(only_b)}): {sum(med('b', n)[0] for n in only_b):.1f} s: " + ", ".join(only_b))
    if only_a:
        print(f"only in A ({len(only_a)}): {sum(med('a', n)[0] for n in only_a):.1f} s: " + ", ".join(only_a))
    failed = {(s, n) for s in "ab" for r in sides[s] for n, st in r[1].items() if st != "Passed"}
    if failed:
        print("\nnot passed: " + ", ".join(f"{s.upper()}:{n}" for s, n in sorted(failed)))


if __name__ == "__main__":
    main()
