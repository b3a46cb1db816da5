#!/usr/bin/python3
"""ctest: make_report.py on a small fixed benchmark log (tests/data/small_benchmark.log: boxes_r2, RRTConnect
and LocalPursuitPlanner, 3 runs of 0.2 s) writes the planner table with the numbers computed here, independently,
from the log's own lines.

Usage: test_report.py SOURCE_DIR
"""
import os
import shutil
import re
import statistics
import subprocess
import sys
import tempfile



def optimum(source):
    """boxes_r2's optimum, as environments/boxes_r2.yaml gives it."""
    text = open(os.path.join(source, "environments", "boxes_r2.yaml")).read()
    return float(re.search(r"^optimum: ([0-9.]+)$", text, re.M).group(1))


def blocks(log):
    """{planner: (property names, run lines, progress run lines)} from an OMPL benchmark log."""
    lines = open(log).read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.endswith(" planners") and l.split()[0].isdigit())
    out, i = {}, start + 1
    while i < len(lines):
        name = lines[i].replace("geometric_", "")
        i += int(lines[i + 1].split()[0]) + 2
        count = int(lines[i].split()[0])
        names = lines[i + 1:i + 1 + count]
        i += 1 + count
        runs = int(lines[i].split()[0])
        run_lines = lines[i + 1:i + 1 + runs]
        i += 1 + runs
        progress = []
        if lines[i] != ".":
            i += int(lines[i].split()[0]) + 1
            n = int(lines[i].split()[0])
            progress = lines[i + 1:i + 1 + n]
            i += 1 + n
        out[name] = (names, run_lines, progress)
        i += 1  # "."
    return out


def main():
    source = sys.argv[1]
    log = os.path.join(source, "tests", "data", "small_benchmark.log")
    data = blocks(log)
    reference = optimum(source)
    names, runs, _ = data["RRTConnect"]
    k = names.index("simplified solution length REAL")
    rrt = statistics.median(float(r.split("; ")[k]) for r in runs) / reference
    _, _, progress = data["LocalPursuitPlanner"]
    costs = []
    for line in progress:
        samples = [s.split(",") for s in line.split(";") if s]
        costs.append(min(float(c) for c, _, t, _ in samples if float(t) <= 0.1))
    lpp = statistics.median(costs) / reference
    expected = [f"| RRTConnect | {rrt:.4f} (3/3) |", f"| LocalPursuitPlanner | {lpp:.4f} (3/3) |"]

    with tempfile.TemporaryDirectory() as tmp:
        results = os.path.join(tmp, "results")
        os.makedirs(results)
        for name in ("paper_iterations.csv", "paper_paths.csv", "optimizer_comparison.csv", "scaling.csv"):
            shutil.copy(os.path.join(source, "results", name), results)
        subprocess.run(["ompl_benchmark_statistics", log, "-d", os.path.join(results, "benchmark.db")],
                       check=True, capture_output=True)
        subprocess.run(["/usr/bin/python3", os.path.join(source, "benchmarks", "make_report.py"), results, "test"],
                       check=True, capture_output=True)
        report = open(os.path.join(results, "REPORT.md")).read()
    missing = [row for row in expected if row not in report]
    for row in missing:
        print("FAIL: REPORT.md lacks", row)
    if f"### boxes_r2 (reference {reference:.4f}, 3 runs, 0.2 s per run)" not in report:
        print("FAIL: the boxes_r2 heading is missing or wrong")
        missing.append("heading")
    sys.exit(1 if missing else 0)


if __name__ == "__main__":
    main()
