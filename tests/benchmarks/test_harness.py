#!/usr/bin/python3
"""ctest: ompl_ext_benchmark rejects bad arguments; two shards merged equal one full run; a seed reproduces its runs,
also with two processes at a time; an aborted run is recorded as a crash and the others are kept.

Usage: test_harness.py HARNESS ENVIRONMENT_FILE
"""
import os
import sqlite3
import subprocess
import sys
import tempfile


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True)


def statistics(failures, *args):
    """Runs ompl_benchmark_statistics; a failure (exit code other than 0) is one of the test's."""
    r = run("ompl_benchmark_statistics", *args)
    if r.returncode != 0:
        failures.append(f"ompl_benchmark_statistics {' '.join(args)}: exit {r.returncode}: {r.stderr}")


def solution_lengths(db):
    con = sqlite3.connect(db)
    rows = con.execute("SELECT plannerConfigs.name, runs.solution_length FROM runs JOIN plannerConfigs "
                       "ON runs.plannerid = plannerConfigs.id").fetchall()
    return sorted(((name, round(length, 9) if length is not None else None) for name, length in rows),
                  key=lambda row: (row[0], row[1] is None, row[1] or 0.0))


def statuses(db):
    con = sqlite3.connect(db)
    return sorted(status for (status,) in con.execute("SELECT status FROM runs").fetchall())


def main():
    harness, environment = sys.argv[1], sys.argv[2]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for args, what in [(["--planners", "astar"], "unknown planner"),
                           (["--shard", "2/2"], "shard index out of range"),
                           (["--shard", "x"], "malformed shard"),
                           (["--param", "rrtstar.no_such_parameter=1"], "unknown parameter"),
                           (["--param", "rrtstar.range=abc"], "bad parameter value"),
                           (["--param", "range=0.5"], "parameter without a planner")]:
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
        for label, extra in [("full", []), ("again", []), ("jobs", ["--jobs", "2"]), ("abort", [])]:
            out = os.path.join(tmp, label)
            if label == "abort":
                os.environ["OMPL_EXT_BENCHMARK_ABORT"] = "rrtconnect/1"
            r = run(harness, environment, "--out", out, *common, *extra)
            os.environ.pop("OMPL_EXT_BENCHMARK_ABORT", None)
            if r.returncode != 0:
                failures.append(f"{label}: exit {r.returncode}: {r.stderr}")
                continue
            dbs[label] = os.path.join(tmp, label + ".db")
            statistics(failures, os.path.join(out, name + ".log"), "-d", dbs[label])
        shards = os.path.join(tmp, "shards")
        dbs["shards"] = os.path.join(tmp, "shards.db")
        for i in range(2):
            r = run(harness, environment, "--out", shards, "--shard", f"{i}/2", *common)
            if r.returncode != 0:
                failures.append(f"shard {i}: exit {r.returncode}: {r.stderr}")
            statistics(failures, "-a", os.path.join(shards, f"{name}.shard{i}.log"), "-d", dbs["shards"])
        missing = [label for label, db in dbs.items() if not os.path.exists(db)]
        if missing:
            failures.append(f"no database was written for: {', '.join(missing)}")
        lengths = {label: solution_lengths(db) for label, db in dbs.items() if os.path.exists(db)}
        if len(lengths.get("full", [])) != 4:
            failures.append(f"full run recorded {len(lengths.get('full', []))} runs, expected 4")
        if lengths.get("shards") != lengths.get("full"):
            failures.append(f"shards merged {lengths.get('shards')} != full run {lengths.get('full')}")
        if lengths.get("again") != lengths.get("full"):
            failures.append(f"same seed gave {lengths.get('again')} != {lengths.get('full')}")
        if lengths.get("jobs") != lengths.get("full"):
            failures.append(f"--jobs 2 gave {lengths.get('jobs')} != {lengths.get('full')}")
        # The aborted run is there as a crash (PlannerStatus::CRASH = 7); the three others are the full run's.
        crash = 7
        if "abort" not in dbs:
            failures.append("the aborted run wrote no log, so its crash could not be checked")
        elif os.path.exists(dbs["abort"]):
            if statuses(dbs["abort"]).count(crash) != 1 or len(statuses(dbs["abort"])) != 4:
                failures.append(f"aborted run: statuses {statuses(dbs['abort'])}, expected one {crash} among 4")
            kept = [row for row in lengths["abort"] if row[1] is not None]
            if len(kept) != 3 or not all(row in lengths.get("full", []) for row in kept):
                failures.append(f"aborted run: kept {kept}, expected 3 of the full run's {lengths.get('full')}")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
