#!/usr/bin/python3
"""ctest: ompl_ext_optimize is deterministic given a seed, across processes. On every bundled environment (every
space and obstacle world of environments/), and on each with two seeds and two motion checks where it has more than
one, the tool runs twice in separate processes; both optimised paths must agree field for field (the tool writes
17 significant digits, which round-trip a double exactly). The time limit is generous, so that no run is cut short
by the clock.

Usage: test_determinism.py OPTIMIZE_TOOL ENVIRONMENTS_FOLDER
"""
import os
import subprocess
import sys
import tempfile


def run(tool, environment, seed, check, out):
    subprocess.run([tool, environment, "--seed", str(seed), "--time", "120", "--motion-check", check, "--out", out],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    with open(out) as f:
        rows = [line.split() for line in f if line.strip()]
    if len(rows) < 2:
        raise AssertionError(f"{environment}: fewer than two states in {out}")
    return rows


def main():
    tool, folder = sys.argv[1], sys.argv[2]
    environments = sorted(os.path.join(folder, n) for n in os.listdir(folder) if n.endswith(".yaml"))
    failures, compared = [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for environment in environments:
            for seed, check in ((1, "file"), (2, "strict")):
                first = run(tool, environment, seed, check, os.path.join(tmp, "a.path"))
                second = run(tool, environment, seed, check, os.path.join(tmp, "b.path"))
                compared += 1
                if first != second:
                    differing = next((i for i, (x, y) in enumerate(zip(first, second)) if x != y),
                                     min(len(first), len(second)))
                    failures.append(f"{os.path.basename(environment)} seed {seed} --motion-check {check}: "
                                    f"{len(first)} and {len(second)} states, first difference at state {differing}")
    for failure in failures:
        print("NOT DETERMINISTIC:", failure)
    print(f"{compared - len(failures)} of {compared} runs repeated exactly in a second process "
          f"({len(environments)} environments)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
