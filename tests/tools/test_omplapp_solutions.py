#!/usr/bin/python3
"""ctest: ompl_ext_optimize PROBLEM.cfg --initial PROBLEM.path on every solution OMPL.app ships with a geometric
problem (OMPL_APP_RESOURCES/2D and 3D). Every one must be accepted and optimised (exit 0), except where the
problem's own goal is in collision, which is named below and must be refused saying so. A problem whose mesh is
not in the folder is skipped and named. Exits 77 (skipped) when OMPL_APP_RESOURCES is not set.

Usage: test_omplapp_solutions.py OPTIMIZE_TOOL
"""
import os
import subprocess
import sys
import tempfile

SKIP = 77
# As written, escape.cfg's goal (x = -53.04, turned π about x) overlaps the world mesh; escape.path ends elsewhere.
GOAL_IN_COLLISION = {"escape.cfg": "goal: in collision"}


def main():
    tool = sys.argv[1]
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
                if run.returncode != 0 or not os.path.exists(out):
                    failures.append(f"{folder}/{name}: exit {run.returncode}: {run.stderr.strip()[-400:]}")
                    continue
                accepted += 1
                print(f"{folder}/{name}: accepted")
    for failure in failures:
        print("FAILED:", failure)
    print(f"{accepted} shipped solutions accepted, {len(failures)} failed")
    return 1 if failures or accepted == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
