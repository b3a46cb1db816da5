#!/usr/bin/python3
"""ctest: ompl_ext_optimize PROBLEM.cfg --initial PROBLEM.path, with no other flags (the certified check at the
default margin), on every solution OMPL.app ships with a geometric problem (OMPL_APP_RESOURCES/2D and 3D). Every
one must be accepted and optimised (exit 0), except where the problem's own goal is in collision, which is named
below and must be refused saying so. Every output is then re-checked by ompl_ext_omplapp_recheck, which loads the
meshes itself and tests FCL collision at dense samples: no sample may collide. On the problems of FROM_PLANNER the
tool also plans its own RRTConnect path (seeds 1 and 2), and that output is re-checked too. A problem whose mesh
is not in the folder is skipped and named. Exits 77 (skipped) when OMPL_APP_RESOURCES is not set.

Usage: test_omplapp_solutions.py OPTIMIZE_TOOL RECHECK_TOOL
"""
import os
import subprocess
import sys
import tempfile

SKIP = 77
# As written, escape.cfg's goal (x = -53.04, turned π about x) overlaps the world mesh; escape.path ends elsewhere.
GOAL_IN_COLLISION = {"escape.cfg": "goal: in collision"}
# Shipped solutions the default (certified) check refuses, at every margin down to 0: two collide (OMPL.app checked
# them discretely), which the independent re-check must confirm; on spirelli a motion passes so close to the world
# that the certified check's budget at δ = 0 cannot certify it, though the re-check finds no collision.
SHIPPED_COLLIDES = {"Barriers.cfg", "UniqueSolutionMaze.cfg"}
NOT_CERTIFIABLE = {"spirelli.cfg"}
REFUSED = "motion to it is invalid"
# Where RRTConnect finds a path within the tool's 5 s under the certified check at the default margin.
FROM_PLANNER = {"Maze_planar.cfg", "BugTrap_planar.cfg", "RandomPolygons_planar.cfg", "Easy.cfg", "cubicles.cfg"}


def recheck(tool, cfg, path):
    """The independent re-check's verdict: None if no sample collides, else its report."""
    run = subprocess.run([tool, cfg, path], capture_output=True, text=True)
    return None if run.returncode == 0 else (run.stdout + run.stderr).strip()


def main():
    tool, recheck_tool = sys.argv[1], sys.argv[2]
    resources = os.environ.get("OMPL_APP_RESOURCES")
    if not resources:
        print("SKIPPED: set OMPL_APP_RESOURCES to an OMPL.app resources folder to run this test")
        return SKIP
    failures, accepted = [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for folder in ("2D", "3D"):
            directory = os.path.join(resources, folder)
            for name in sorted(os.listdir(directory)):
                cfg = os.path.join(directory, name)
                solution = cfg[:-4] + ".path"
                if not name.endswith(".cfg") or not os.path.exists(solution):
                    continue
                with open(cfg) as f:
                    text = f.read()
                if "control" in text:
                    continue
                meshes = [line.split("=", 1)[1].strip() for line in text.splitlines()
                          if line.split("=", 1)[0].strip() in ("world", "robot")]
                missing = [m for m in meshes if not os.path.exists(os.path.join(directory, m))]
                if missing:
                    print(f"{folder}/{name}: skipped, {', '.join(missing)} not in this resources folder")
                    continue
                out = os.path.join(tmp, name + ".path")
                run = subprocess.run([tool, cfg, "--initial", solution, "--time", "1", "--out", out],
                                     capture_output=True, text=True)
                if name in GOAL_IN_COLLISION:
                    if run.returncode != 1 or GOAL_IN_COLLISION[name] not in run.stderr:
                        failures.append(f"{name}: expected to be refused with '{GOAL_IN_COLLISION[name]}', got "
                                        f"exit {run.returncode}: {run.stderr.strip()[-300:]}")
                    else:
                        print(f"{folder}/{name}: refused as expected ({GOAL_IN_COLLISION[name]})")
                    continue
                if name in SHIPPED_COLLIDES | NOT_CERTIFIABLE:
                    verdict = recheck(recheck_tool, cfg, solution)
                    if run.returncode != 1 or REFUSED not in run.stderr:
                        failures.append(f"{name}: expected the shipped solution to be refused ('{REFUSED}'), got "
                                        f"exit {run.returncode}: {run.stderr.strip()[-300:]}")
                    elif (verdict is not None) != (name in SHIPPED_COLLIDES):
                        failures.append(f"{name}: the re-check of the shipped solution says "
                                        f"{verdict or 'no collision'}, against this test's expectation")
                    else:
                        print(f"{folder}/{name}: shipped solution refused as expected "
                              f"({verdict or 'not certifiable, free under the re-check'})")
                    continue
                if "not sound" in run.stderr or "motion check certified" not in run.stderr:
                    failures.append(f"{folder}/{name}: not the certified check by default: {run.stderr[:300]}")
                if run.returncode != 0 or not os.path.exists(out):
                    failures.append(f"{folder}/{name}: exit {run.returncode}: {run.stderr.strip()[-400:]}")
                    continue
                accepted += 1
                print(f"{folder}/{name}: accepted")
                runs = [("the shipped solution", out)]
                for seed in ("1", "2") if name in FROM_PLANNER else ():
                    planned = os.path.join(tmp, f"{name}.{seed}.path")
                    run = subprocess.run([tool, cfg, "--seed", seed, "--time", "5", "--out", planned],
                                         capture_output=True, text=True)
                    if run.returncode != 0:
                        failures.append(f"{folder}/{name} seed {seed}: exit {run.returncode}: "
                                        f"{run.stderr.strip()[-300:]}")
                        continue
                    runs.append((f"RRTConnect seed {seed}", planned))
                for what, path in runs:
                    verdict = recheck(recheck_tool, cfg, path)
                    if verdict:
                        failures.append(f"{folder}/{name}, from {what}: the re-check finds a collision: {verdict}")
                    else:
                        print(f"{folder}/{name}, from {what}: free under the independent re-check")
    for failure in failures:
        print("FAILED:", failure)
    print(f"{accepted} shipped solutions accepted, {len(failures)} failed")
    return 1 if failures or accepted == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
