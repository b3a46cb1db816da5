#!/usr/bin/python3
"""Writes RESULTS_DIR/REPORT.md and its PNG plots from what the benchmark programs wrote there: their CSV files,
the settings beside each (X.settings.json), the Planner Arena databases and Google Benchmark's JSON. Each section
is three steps, report.load → report.compute → report.render; a section whose files are missing is left out.

Usage: make_report.py RESULTS_DIR "COMMAND THAT PRODUCED THEM" [JOB_SECONDS]

JOB_SECONDS, the command's wall time so far, goes into the header (scripts/main.sh passes bash's SECONDS: its
dependencies and build included).
"""
import collections
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compute  # noqa: E402
import load  # noqa: E402
import render  # noqa: E402


def paper_section(results, out):
    if not load.exists(results, "paper_iterations.csv"):
        return
    paths = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in load.rows(results, "paper_paths.csv"):
        paths[r["problem"]][int(r["trip"])].append((float(r["x"]), float(r["y"]), float(r["z"])))
    render.paper(out, results, compute.paper(load.rows(results, "paper_iterations.csv")),
                 load.settings(results, "paper_iterations.csv"), paths)


def csv_section(results, out, name, figures, section):
    """The common section: if RESULTS/NAME exists, section(out, figures(its rows), its settings)."""
    if load.exists(results, name):
        section(out, figures(load.rows(results, name)), load.settings(results, name))


def open_space_section(results, out):
    csv_section(results, out, "optimizer_comparison.csv", compute.open_space_comparison, render.open_space_comparison)


def spaces_section(results, out):
    csv_section(results, out, "spaces_comparison.csv", compute.spaces_comparison, render.spaces_comparison)


def user_checker_section(results, out):
    if not load.exists(results, "user_checker_comparison.csv"):
        return
    name = "user_checker_comparison.csv"
    render.user_checker_comparison(out, compute.user_checker_comparison(load.rows(results, name)),
                                   load.settings(results, name))


def arm_section(results, out):
    if not load.exists(results, "arm_comparison.csv"):
        return
    checks = context = None
    if load.exists(results, "arm_checks.json"):
        bench = load.json_file(results, "arm_checks.json")
        checks, context = compute.arm_checks(bench["benchmarks"]), bench["context"]
    render.arm_comparison(out, compute.arm_comparison(load.rows(results, "arm_comparison.csv")),
                          load.settings(results, "arm_comparison.csv"), checks, context)


def obstacle_section(results, out):
    files = sorted(f for f in os.listdir(results) if f.startswith("obstacle_comparison") and f.endswith(".csv"))
    if not files:
        return
    rows = [r for f in files for r in load.rows(results, f)]
    cost = None
    if load.exists(results, "clearance_cost.csv"):
        cost = (compute.clearance_cost(load.rows(results, "clearance_cost.csv")),
                load.settings(results, "clearance_cost.csv"))
    optimal = None
    if load.exists(results, "optimal_class.csv"):
        optimal = (compute.optimal_class(load.rows(results, "optimal_class.csv")),
                   load.settings(results, "optimal_class.csv"))
    render.obstacle_comparison(out, results, compute.obstacle_comparison(rows),
                               {f: load.settings(results, f) for f in files}, cost, optimal)


def planners_from(results, out, db_name, logs, title, prefix):
    """One planner benchmark: its database, the paths in LOGS/paths, tables, headline, plots named PREFIX_*.png."""
    db = os.path.join(results, db_name)
    if not os.path.exists(db):
        return
    curves, limits = load.cost_curves(db)
    optima = {p: load.environment_value(p) for p in curves}
    pictures = []
    paths = load.planner_paths(os.path.join(results, logs, "paths"))
    for problem in sorted(paths):
        env = load.environment(problem)
        if env is None or env["space"]["type"] == "s2":
            continue
        spatial = env["space"]["type"] == "se3"
        shortest = compute.shortest_paths({problem: paths[problem]}, dimensions=3 if spatial else 2)[problem]
        pictures.append((render.spatial_path_picture if spatial else render.path_picture)(results, problem, env,
                                                                                           shortest))
    render.planners(out, results, compute.planner_tables(curves, limits, optima),
                    compute.headline(curves, limits, optima), load.experiment_settings(db), db, pictures, title,
                    prefix)


def planner_section(results, out):
    planners_from(results, out, "benchmark.db", "logs", "Planners at equal time budgets", "planners")


def spatial_planner_section(results, out):
    planners_from(results, out, "se3_benchmark.db", "logs_se3", "Planners on SE(3) rigid bodies", "se3_planners")


def arm_planner_section(results, out):
    planners_from(results, out, "arm_benchmark.db", "logs_arm", "Planners on MotionBenchMaker's Panda",
                  "arm_planners")


def scaling_section(results, out):
    if not load.exists(results, "scaling.csv"):
        return
    render.scaling(out, results, compute.scaling(load.rows(results, "scaling.csv")),
                   load.settings(results, "scaling.csv"))


def terrain_section(results, out):
    """Each part where its files are (a campaign of the terrain planners alone has their database only)."""
    if load.exists(results, "terrain_iterations.csv"):
        trips = compute.terrain_trips(load.rows(results, "terrain_iterations.csv"))
        paths = collections.defaultdict(lambda: collections.defaultdict(list))
        for r in load.rows(results, "terrain_paths.csv"):
            paths[(r["problem"], r["initial"])][int(r["trip"])].append((float(r["x"]), float(r["y"])))
        heights = {p: np.loadtxt(os.path.join(results, f"terrain_heights_{p}.csv"), delimiter=",")
                   for p, _ in trips}
        render.terrain_trips(out, results, trips, load.settings(results, "terrain_iterations.csv"), paths, heights)
    reference = lambda problem: load.environment_value(problem, ("optimum:", "best_known:"))
    if load.exists(results, "terrain_comparison.csv"):
        rows = load.rows(results, "terrain_comparison.csv")
        render.terrain_optimisers(out, compute.terrain_optimisers(rows, {r["problem"]: reference(r["problem"])
                                                                         for r in rows}),
                                  load.settings(results, "terrain_comparison.csv"))
    db = os.path.join(results, "terrain_benchmark.db")
    if os.path.exists(db):
        if not load.exists(results, "terrain_iterations.csv") and not load.exists(results, "terrain_comparison.csv"):
            out.append("## Planners on uneven terrain\n")
        curves, limits = load.cost_curves(db)
        references = {p: reference(p) for p in curves}
        render.terrain_planners(out, compute.terrain_planners(curves, limits, references), db)
        head = compute.headline(curves, limits, references)
        if head is not None:
            render.headline(out, head)
    if load.exists(results, "terrain_distance.json"):
        bench = load.json_file(results, "terrain_distance.json")
        context = bench["context"]
        render.terrain_distance(out, compute.terrain_distance(bench["benchmarks"],
                                                              context["default_pieces_per_feature"]), context)


def formation_section(results, out):
    if not load.exists(results, "formation_trails.csv"):
        return
    settings = load.settings(results, "formation_trails.csv")
    points = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in load.rows(results, "formation_trail_points.csv"):
        points[r["kinematics"]][int(r["trail"])].append((float(r["x"]), float(r["y"])))
    render.formation(out, results, compute.formation_trips(load.rows(results, "formation_trails.csv")), points,
                     load.rows(results, "formation_sweep.csv"), settings)
    render.animation(results, points["unicycle"], load.rows(results, "formation_trajectories.csv"))
    if load.exists(results, "formation_obstacles.csv"):
        rows = load.rows(results, "formation_obstacles.csv")
        render.formation_obstacles(out, compute.formation_obstacles(rows), rows[0]["problem"],
                                   load.settings(results, "formation_obstacles.csv"))


def stress_section(results, out):
    if not load.exists(results, "stress.csv"):
        return
    rows = load.rows(results, "stress.csv")
    render.stress(out, rows, compute.stress_totals(rows), load.settings(results, "stress.csv"))


def deadlines_section(results, out):
    csv_section(results, out, "deadlines.csv", compute.deadlines, render.deadlines)


def throughput_section(results, out):
    csv_section(results, out, "throughput.csv", compute.throughput, render.throughput)


def fuzz_section(results, out):
    if not load.exists(results, "fuzz.csv"):
        return
    settings = load.settings(results, "fuzz.csv") if load.exists(results, "fuzz.settings.json") else None
    render.fuzz(out, load.rows(results, "fuzz.csv"), settings)


SECTIONS = (paper_section, open_space_section, obstacle_section, spaces_section, user_checker_section, arm_section,
            planner_section, spatial_planner_section, arm_planner_section, scaling_section, terrain_section,
            formation_section, deadlines_section, throughput_section, stress_section, fuzz_section)


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    results, command = sys.argv[1], sys.argv[2]
    elapsed = []
    if len(sys.argv) == 4:
        seconds = int(sys.argv[3])
        elapsed = [f"- wall time of the command up to this report: {seconds // 60} min {seconds % 60} s"]
    out = ["# ompl_ext results\n",
           f"- machine: {load.machine()}",
           f"- commit: {load.commit()}",
           *elapsed,
           f"- command: `{command}`\n",
           "Figures below are measured by that command; times are wall-clock on that machine, so compare "
           "ratios, not absolute values.\n"]
    for section in SECTIONS:
        section(results, out)
    with open(os.path.join(results, "REPORT.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    print(f"wrote {os.path.join(results, 'REPORT.md')}")


if __name__ == "__main__":
    main()
