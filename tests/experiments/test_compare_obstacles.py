#!/usr/bin/python3
"""ctest: ompl_ext_compare_obstacles --initial starts every run from the given path, every output is no longer than
it and valid under every re-check, and LocalPursuit's runs from that one path agree; --initial with two
environments, or with a path that is not valid in the environment, is refused with a message naming the problem.
In a world with obstacles, from planned paths, every output is valid under every re-check, and a second process
writes the same table field for field (times apart).

Usage: test_compare_obstacles.py COMPARE_OBSTACLES ENVIRONMENT_FILE PATH_FILE OBSTACLE_ENVIRONMENT_FILE
"""
import csv
import os
import subprocess
import sys
import tempfile


# A run's outcome, which runs from one path must share; and the columns that are times, which may differ.
OUTCOME = ("final_length", "final_states", "motion_checks")
TIMES = ("seconds", "seconds_to_simplifymax")


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True)


def path_length(file):
    points = [[float(v) for v in line.split()] for line in open(file) if line.strip()]
    return sum(sum((a - b) ** 2 for a, b in zip(p, q)) ** 0.5 for p, q in zip(points, points[1:]))


def main():
    tool, environment, path, obstacles = sys.argv[1:5]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.csv")
        result = run(tool, "--initial", path, "--runs", "3", "--seed", "2", "--out", out, environment)
        if result.returncode != 0:
            failures.append(f"--initial run failed ({result.returncode}): {result.stderr}")
        else:
            rows = list(csv.DictReader(open(out)))
            expected = path_length(path)
            if sorted({r["run"] for r in rows}) != ["0", "1", "2"] or len(rows) != 9:
                failures.append(f"expected 3 runs of 3 methods, got {len(rows)} rows")
            for r in rows:
                what = f"run {r['run']} {r['method']}"
                if abs(float(r["initial_length"]) - expected) > 1e-9 * expected:
                    failures.append(f"{what}: initial length {r['initial_length']}, the given path is {expected}")
                if float(r["final_length"]) > float(r["initial_length"]) * (1 + 1e-12):
                    failures.append(f"{what}: longer than the given path")
                if not (r["valid"] == r["valid_strict"] == r["valid_fine"] == "1"):
                    failures.append(f"{what}: not valid under every re-check")
            # LocalPursuit is deterministic given its input (simplifyMax draws random shortcuts).
            outcomes = {tuple(r[k] for k in OUTCOME) for r in rows if r["method"] == "LocalPursuit"}
            if len(outcomes) != 1:
                failures.append(f"LocalPursuit: the runs from one path differ: {sorted(outcomes)}")

        tables = []
        for attempt in range(2):
            result = run(tool, "--runs", "3", "--seed", "2", "--out", out, obstacles)
            if result.returncode != 0:
                failures.append(f"{obstacles}: run failed ({result.returncode}): {result.stderr}")
                break
            rows = list(csv.DictReader(open(out)))
            if len(rows) != 9:
                failures.append(f"{obstacles}: expected 3 runs of 3 methods, got {len(rows)} rows")
            for r in rows:
                if not (r["valid"] == r["valid_strict"] == r["valid_fine"] == r["valid_strict_half"] == "1"):
                    failures.append(f"{obstacles} run {r['run']} {r['method']}: not valid under every re-check")
                if float(r["final_length"]) > float(r["initial_length"]) * (1 + 1e-12):
                    failures.append(f"{obstacles} run {r['run']} {r['method']}: longer than its input")
            tables.append([{k: v for k, v in r.items() if k not in TIMES} for r in rows])
        if len(tables) == 2 and tables[0] != tables[1]:
            failures.append(f"{obstacles}: a second process wrote a different table")

        result = run(tool, "--initial", path, "--out", out, environment, environment)
        if result.returncode != 2 or "exactly one environment" not in result.stderr:
            failures.append(f"two environments with --initial: rc {result.returncode}, {result.stderr!r}")

        outside = os.path.join(tmp, "outside.path")
        with open(outside, "w") as f:
            f.write(open(path).read().splitlines()[0] + "\n1e6 1e6\n")
        result = run(tool, "--initial", outside, "--out", out, environment)
        if result.returncode != 1 or "outside.path row 2 is out of bounds" not in result.stderr:
            failures.append(f"a path leaving the bounds: rc {result.returncode}, {result.stderr!r}")
    for failure in failures:
        print("FAIL:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
