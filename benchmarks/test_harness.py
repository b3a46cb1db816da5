#!/usr/bin/python3
"""ctest: ompl_ext_benchmark rejects bad arguments; two shards merged equal one full run; a seed reproduces its runs.

Usage: test_harness.py HARNESS ENVIRONMENT_FILE
"""
import os
import sqlite3
import subprocess
import sys
import tempfile


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True)


def solution_lengths(db):
    con = sqlite3.connect(db)
    rows = con.execute("SELECT plannerConfigs.name, runs.solution_length FROM runs JOIN plannerConfigs "
                       "ON runs.plannerid = plannerConfigs.id").fetchall()
    return sorted((name, round(length, 9)) for name, length in rows)


def main():
    harness, environment = sys.argv[1], sys.argv[2]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for args, what in [(["--planners", "astar"], "unknown planner"),
                           (["--shard", "2/2"], "shard index out of range"),
                           (["--shard", "x"], "malformed shard")]:
            r = run(harness, environment, "--out", tmp, *args)
            if r.returncode == 0 or not r.stderr.strip():
                failures.append(f"{what}: exit {r.returncode}, stderr {r.stderr!r}")
        r = run(harness, os.path.join(tmp, "missing.yaml"), "--out", tmp)
        if r.returncode == 0 or "missing.yaml" not in r.stderr:
            failures.append(f"missing file: exit {r.returncode}, stderr {r.stderr!r}")

        # RRTConnect stops at its first solution, so its runs depend on the seed only, not on timing.
        common = ["--planners", "rrtconnect", "--runs", "4", "--time", "5", "--seed", "7"]
        name = os.path.splitext(os.path.basename(environment))[0]
        dbs = {}
        for label, extra in [("full", []), ("again", [])]:
            out = os.path.join(tmp, label)
            r = run(harness, environment, "--out", out, *common, *extra)
            if r.returncode != 0:
                failures.append(f"{label}: exit {r.returncode}: {r.stderr}")
                continue
            dbs[label] = os.path.join(tmp, label + ".db")
            run("ompl_benchmark_statistics", os.path.join(out, name + ".log"), "-d", dbs[label])
        shards = os.path.join(tmp, "shards")
        dbs["shards"] = os.path.join(tmp, "shards.db")
        for i in range(2):
            r = run(harness, environment, "--out", shards, "--shard", f"{i}/2", *common)
            if r.returncode != 0:
                failures.append(f"shard {i}: exit {r.returncode}: {r.stderr}")
            run("ompl_benchmark_statistics", "-a", os.path.join(shards, f"{name}.shard{i}.log"), "-d", dbs["shards"])
        lengths = {label: solution_lengths(db) for label, db in dbs.items() if os.path.exists(db)}
        if len(lengths.get("full", [])) != 4:
            failures.append(f"full run recorded {len(lengths.get('full', []))} runs, expected 4")
        if lengths.get("shards") != lengths.get("full"):
            failures.append(f"shards merged {lengths.get('shards')} != full run {lengths.get('full')}")
        if lengths.get("again") != lengths.get("full"):
            failures.append(f"same seed gave {lengths.get('again')} != {lengths.get('full')}")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
