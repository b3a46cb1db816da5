#!/usr/bin/python3
"""Writes results/REPORT.md and its PNG plots from the CSV files of ompl_ext_paper, ompl_ext_compare and
ompl_ext_compare_obstacles.

Usage: make_report.py RESULTS_DIR "COMMAND THAT PRODUCED THEM"
"""
import collections
import csv
import math
import os
import platform
import statistics
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def machine():
    cpu = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def commit():
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def trips_to_within(rows, tolerance):
    for r in rows:
        if float(r["ratio"]) <= 1.0 + tolerance:
            return int(r["trip"])
    return None


def paper_section(results, out):
    iterations = collections.defaultdict(list)
    for r in read(os.path.join(results, "paper_iterations.csv")):
        iterations[r["problem"]].append(r)
    paths = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in read(os.path.join(results, "paper_paths.csv")):
        paths[r["problem"]][int(r["trip"])].append((float(r["x"]), float(r["y"]), float(r["z"])))

    out.append("## The paper's experiments\n")
    out.append("Local pursuit from the paper's initial paths with its separations, step ε = Δ/50 "
               "(a near-continuous pursuit). R²: the robots shuttle (even trips drive back); S²: successive "
               "vehicles, no shuttling. Lengths L_k after trip k, ratio to the optimum.\n")
    paper_claim = {"paper_r2": "paths that \"approached a straight line\" (Fig. 6, no lengths given)",
                   "paper_s2": "a path that \"practically becomes a great circle\" (Fig. 7, no lengths given)"}
    for name, title in (("paper_r2", "R² (§3), Δ = 0.5, optimum 3.824265"),
                        ("paper_s2", "S² (§4), Δ = 0.57, optimum 2.331268")):
        rows = iterations[name]
        out.append(f"### {title}\n")
        out.append("| trip | L_k | L_k / optimum | states |")
        out.append("|---:|---:|---:|---:|")
        for r in rows[:8]:
            out.append(f"| {r['trip']} | {float(r['length']):.6f} | {float(r['ratio']):.6f} | {r['states']} |")
        last = rows[-1]
        w1, w01 = trips_to_within(rows, 1e-2), trips_to_within(rows, 1e-3)
        out.append("")
        out.append(f"After {last['trip']} trips: L = {float(last['length']):.6f} "
                   f"(ratio {float(last['ratio']):.6f}). Trips to within 1% of the optimum: {w1}; "
                   f"within 0.1%: {w01}.\n")
        trip7 = next(r for r in rows if r["trip"] == "7")
        out.append(f"Against the paper: it reports {paper_claim[name]} after 7 trips; here trip 7 is still "
                   f"{100 * (float(trip7['ratio']) - 1):.1f}% above the optimum, and reaching 1% takes "
                   f"{w1} trips. The shape agrees (monotone, smooth straightening); the paper's "
                   "\"seven\" is not reproduced quantitatively at its separation.\n")
        out.append(f"![{name}]({name}.png)\n")
        plot_paper(results, name, title, rows, paths[name])


def orthographic(points, centre):
    """Orthographic projection of unit vectors onto the plane facing `centre`."""
    c = centre / np.linalg.norm(centre)
    east = np.cross([0.0, 0.0, 1.0], c)
    east /= np.linalg.norm(east)
    north = np.cross(c, east)
    p = np.asarray(points)
    return p @ east, p @ north, p @ c


def great_circle_polyline(points, pieces=24):
    """The polyline through `points` with each segment drawn as its great-circle arc."""
    p = np.asarray(points)
    dense = [p[0]]
    for a, b in zip(p[:-1], p[1:]):
        angle = np.arctan2(np.linalg.norm(np.cross(a, b)), a @ b)
        if angle < 1e-9:
            dense.append(b)
            continue
        for t in np.linspace(0.0, 1.0, pieces + 1)[1:]:
            dense.append((np.sin((1 - t) * angle) * a + np.sin(t * angle) * b) / np.sin(angle))
    return np.asarray(dense)


def plot_paper(results, name, title, rows, paths):
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8))
    trips = sorted(paths)
    shades = plt.cm.Blues(np.linspace(0.35, 1.0, len(trips)))
    if name == "paper_s2":
        start, goal = np.array(paths[0][0]), np.array(paths[0][-1])
        centre = great_circle_polyline(paths[0]).mean(axis=0)  # faces the initial path
        u, v, w = orthographic(great_circle_polyline([start, goal]), centre)
        ax.plot(np.where(w >= 0, u, np.nan), np.where(w >= 0, v, np.nan), "k--", lw=0.8, label="great circle")
        t = np.linspace(0, 2 * np.pi, 200)
        ax.plot(np.cos(t), np.sin(t), color="0.6", lw=0.8)
        for trip, colour in zip(trips, shades):
            u, v, w = orthographic(great_circle_polyline(paths[trip]), centre)
            u, v = np.where(w >= 0, u, np.nan), np.where(w >= 0, v, np.nan)  # the visible hemisphere only
            ax.plot(u, v, color="tab:orange" if trip == 0 else colour, label=f"trip {trip}",
                    lw=1.5 if trip == 0 else 1.2)
        for point, label in ((start, "start"), (goal, "goal")):
            u, v, _ = orthographic([point], centre)
            ax.annotate(label, (u[0], v[0]), textcoords="offset points", xytext=(4, 4), fontsize=8)
            ax.plot(u, v, "k.", ms=6)
        ax.set_title("paths on S² (orthographic view of the front hemisphere)")
    else:
        for trip, colour in zip(trips, shades):
            xy = np.asarray(paths[trip])
            style = dict(marker="o", ms=3, lw=1.5) if trip == 0 else dict(lw=1.2)
            ax.plot(xy[:, 0], xy[:, 1], color="tab:orange" if trip == 0 else colour, label=f"trip {trip}",
                    **style)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title("paths in the plane")
    ax.set_aspect("equal")
    ax.legend(fontsize=7)
    k = [int(r["trip"]) for r in rows]
    excess = [float(r["ratio"]) - 1.0 for r in rows]
    bx.semilogy(k, excess, "o-", ms=3)
    bx.axhline(1e-3, color="0.5", ls="--", lw=0.8)
    bx.set_xlabel("trip k")
    bx.set_ylabel("L_k / optimum − 1")
    bx.set_title("excess length per trip")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(results, f"{name}.png"), dpi=110)
    plt.close(fig)


def by_problem_and_method(rows):
    """Rows grouped by (problem, method), the problems and methods in order of appearance, and the run count."""
    groups = collections.defaultdict(list)
    for r in rows:
        groups[(r["problem"], r["method"])].append(r)
    problems = list(dict.fromkeys(r["problem"] for r in rows))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    return groups, problems, methods, len({r["run"] for r in rows})


def comparison_section(results, out):
    rows = read(os.path.join(results, "optimizer_comparison.csv"))
    groups, problems, methods, runs = by_problem_and_method(rows)
    out.append("## Optimiser comparison v1 (obstacle-free)\n")
    out.append(f"{runs} raw RRTConnect paths per problem; every optimiser gets copies of the same paths. "
               "Length ratio = final length / optimum (the geodesic; for Dubins the exact Dubins distance). "
               "Time = median wall time of 5 repetitions per path; 'time / simplifyMax' is the median over paths "
               "of the per-path ratio. 'input check' is the share of LocalPursuit's time spent validating its "
               "input, which PathSimplifier does not do. `LocalPursuit(fixed)` runs the paper's regime, a fixed "
               "separation Δ = L₀/10 with ε = Δ/10.\n")
    out.append("| problem | method | median ratio | max ratio | valid | median time [µs] | time / simplifyMax "
               "| input check |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|")
    for p in problems:
        reference = {r["run"]: float(r["seconds"]) for r in groups[(p, "simplifyMax")]}
        for m in methods:
            g = groups[(p, m)]
            ratio = [float(r["final_length"]) / float(r["optimum"]) for r in g]
            seconds = [float(r["seconds"]) for r in g]
            relative = statistics.median(float(r["seconds"]) / reference[r["run"]] for r in g)
            check = statistics.median(float(r["input_check_seconds"]) / float(r["seconds"]) for r in g)
            check_text = f"{100 * check:.0f}%" if m.startswith("LocalPursuit") else "–"
            out.append(f"| {p} | {m} | {statistics.median(ratio):.6f} | {max(ratio):.6f} | "
                       f"{sum(int(r['valid']) for r in g)}/{len(g)} | {1e6 * statistics.median(seconds):.1f} | "
                       f"{relative:.2f} | {check_text} |")
    out.append("")


def obstacle_section(results, out):
    rows = []
    for name in sorted(os.listdir(results)):
        if name.startswith("obstacle_comparison") and name.endswith(".csv"):
            rows += read(os.path.join(results, name))
    if not rows:
        return
    for r in rows:  # one table row group per environment and motion check
        r["problem"] = f"{r['problem']} [{r['motion_check']}]"
    groups, problems, methods, runs = by_problem_and_method(rows)
    out.append("## Optimiser comparison among obstacles\n")
    out.append(f"Up to {runs} raw RRTConnect paths per environment (environments/*.yaml; fewer where the row says so) "
               "and motion check; every optimiser gets copies of "
               "the same paths and runs under the environment's own motion check ('check'). Every output is then "
               "re-checked under the strictest check the problem has ('strict': exact segment tests for point "
               "and disc robots among primitives, else certified: the endpoint-clearance bisection rule at the margin "
               "δ), because discrete "
               "checks let paths clip corners. Reference = the exact optimum where known (boxes_r2: visibility "
               "graph), else the best known: the shortest output of any method that passes the strict check. "
               "The reference is the global optimum; a raw path in another homotopy class cannot reach it, so "
               "ratios above 1 mix homotopy class and optimiser quality. 'time / simplifyMax' is the median over "
               "paths of the per-path ratio; 'checks' the median number of motion checks per optimisation, which "
               "dominate the time, and 'checks / motion' that number over the output's motions (what validating "
               "the output once costs). 'valid (fine)' is an independent re-check: FCL collision of solid "
               "primitives (closed-form angles on S²) at 50 samples per resolution step, sharing no code with the "
               "validators. 'to sMax length' is when LocalPursuit's anytime iterates first reached simplifyMax's "
               "length on the same path (median over the paths where it did). δ is the clearance margin.\n")
    out.append("| problem [check] | δ | strict | method | median length / ref | max | valid (check) | valid (strict) "
               "| valid (fine) | median time [ms] | time / simplifyMax | to sMax length [ms] | median checks "
               "| checks / motion |")
    out.append("|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    references = {}
    for p in problems:
        g_all = [r for r in rows if r["problem"] == p]
        optimum = float(g_all[0]["optimum"])
        base_name = p.split(" [")[0]
        strict_valid = [float(r["final_length"]) for r in rows if r["problem"].split(" [")[0] == base_name
                        and int(r["valid_strict"])]
        if optimum == optimum:  # not NaN
            references[p] = (optimum, "optimum")
        else:
            references[p] = (min(strict_valid or [float(r["final_length"]) for r in g_all]), "best known")
        reference, _ = references[p]
        base = {r["run"]: float(r["seconds"]) for r in groups[(p, "simplifyMax")]}
        for m in methods:
            g = groups[(p, m)]
            ratio = [float(r["final_length"]) / reference for r in g]
            relative = statistics.median(float(r["seconds"]) / base[r["run"]] for r in g)
            reached = [float(r["seconds_to_simplifymax"]) for r in g if r.get("seconds_to_simplifymax", "nan") != "nan"]
            to_smax = f"{1e3 * statistics.median(reached):.2f} ({len(reached)}/{len(g)})" if reached else "–"
            per_motion = statistics.median(int(r["motion_checks"]) / max(1, int(r["final_states"]) - 1) for r in g)
            out.append(f"| {p} | {g[0].get('clearance', '0')} | {g[0]['strict_check']} | {m} | "
                       f"{statistics.median(ratio):.4f} | {max(ratio):.4f} | "
                       f"{sum(int(r['valid']) for r in g)}/{len(g)} | "
                       f"{sum(int(r['valid_strict']) for r in g)}/{len(g)} | "
                       f"{sum(int(r.get('valid_fine', 0)) for r in g)}/{len(g)} | "
                       f"{1e3 * statistics.median(float(r['seconds']) for r in g):.2f} | {relative:.2f} | {to_smax} | "
                       f"{statistics.median(int(r['motion_checks']) for r in g):.0f} | {per_motion:.1f} |")
    out.append("")
    out.append("References: " + ", ".join(f"{p} {v:.4f} ({kind})" for p, (v, kind) in references.items()) + ".\n")
    cost = os.path.join(results, "clearance_cost.csv")
    if os.path.exists(cost):
        out.append("What the margin costs in length: the shortest path among the inflated obstacles (visibility "
                   "graph of outlines pushed out by δ with 16 tangent segments per corner arc) against δ = 0.\n")
        out.append("| problem | δ | optimum | / optimum at δ = 0 |")
        out.append("|---|---:|---:|---:|")
        cost_rows = read(cost)
        zero = {r["problem"]: float(r["optimum"]) for r in cost_rows if float(r["clearance"]) == 0.0}
        for r in cost_rows:
            out.append(f"| {r['problem']} | {r['clearance']} | {float(r['optimum']):.6f} | "
                       f"{float(r['optimum']) / zero[r['problem']]:.5f} |")
        out.append("")
    out.append("![obstacle comparison](obstacle_comparison.png)\n")
    fig, axes = plt.subplots(1, len(problems), figsize=(2.3 * len(problems), 3.6), squeeze=False)
    for ax, p in zip(axes[0], problems):
        data = [[float(r["final_length"]) / references[p][0] for r in groups[(p, m)]] for m in methods]
        ax.boxplot(data, labels=[m.replace("LocalPursuit", "LP").replace("simplifyMax", "sMax") for m in methods])
        ax.set_title(p, fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0][0].set_ylabel("final length / reference")
    fig.tight_layout()
    fig.savefig(os.path.join(results, "obstacle_comparison.png"), dpi=110)
    plt.close(fig)


def optimum_from_environment(name, keys=("optimum:",)):
    """The 'optimum:' (or another of \\keys) of environments/NAME.yaml, if the file records one (a plain line)."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "environments", name + ".yaml")
    try:
        with open(path) as f:
            for line in f:
                for key in keys:
                    if line.startswith(key):
                        return float(line.split(":", 1)[1])
    except OSError:
        pass
    return None


def cost_curves(db):
    """{problem: {planner: [per-run list of (time, cost)]}} from an ompl_benchmark_statistics database. Planners
    without a 'best cost' progress property (RRTConnect) get one point: their (simplified) solution at the time
    it was ready."""
    import sqlite3
    con = sqlite3.connect(db)
    cur = con.cursor()
    cols = {row[1] for row in cur.execute("PRAGMA table_info(runs)")}
    progress_cols = {row[1] for row in cur.execute("PRAGMA table_info(progress)")}
    curves = collections.defaultdict(lambda: collections.defaultdict(list))
    limits = {}
    for run_id, problem, planner, limit, solved, t, length, simp_t, simp_len in cur.execute(
            "SELECT runs.id, experiments.name, plannerConfigs.name, experiments.timelimit, runs.solved, runs.time, "
            "runs.solution_length, " + ("runs.simplification_time, runs.simplified_solution_length "
                                        if "simplified_solution_length" in cols else "NULL, NULL ") +
            "FROM runs JOIN experiments ON runs.experimentid = experiments.id "
            "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id").fetchall():
        planner = planner.replace("geometric_", "")
        limits[problem] = limit
        points = []
        if "best_cost" in progress_cols:
            points = [(pt, pc) for pt, pc in con.execute(
                "SELECT time, best_cost FROM progress WHERE runid = ? AND best_cost IS NOT NULL ORDER BY time",
                (run_id,)) if pc is not None and pc == pc and pc < 1e300]
        if not points and solved:
            if simp_len is not None and simp_t is not None:
                points = [((t or 0) + simp_t, simp_len)]
            elif length is not None:
                points = [(t or 0, length)]
        curves[problem][planner].append(points)
    return curves, limits


def experiment_settings(db):
    """The settings ompl_ext_benchmark stores with each experiment (jobs, progress_interval, motion_check,
    clearance), as {column: sorted distinct values}; empty for columns a database does not have."""
    import sqlite3
    con = sqlite3.connect(db)
    columns = {row[1] for row in con.execute("PRAGMA table_info(experiments)")}
    settings = {}
    for column in ("jobs", "progress_interval", "motion_check", "clearance"):
        if column in columns:
            settings[column] = sorted({row[0] for row in con.execute(f"SELECT {column} FROM experiments")},
                                      key=str)
    return settings


def describe(values):
    return " / ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in values) if values else "unknown"


def reference_cost(problem, planners):
    """The environment's exact optimum if it records one, else the best cost any planner reached."""
    finals = [min((c for _, c in run), default=math.inf) for runs in planners.values() for run in runs]
    return optimum_from_environment(problem) or min(finals)


def cost_at(points, t):
    best = math.inf
    for pt, pc in points:
        if pt <= t:
            best = min(best, pc)
    return best


def planner_section(results, out):
    db = os.path.join(results, "benchmark.db")
    if not os.path.exists(db):
        return
    curves, limits = cost_curves(db)
    settings = experiment_settings(db)
    out.append("## Planners at equal time budgets\n")
    out.append("`ompl_ext_benchmark` runs every planner in its own process per run under `ompl::tools::Benchmark` "
               f"(`--jobs {describe(settings.get('jobs'))}` runs at a time), "
               "all under the same motion check and clearance per problem (checks: "
               f"{describe(settings.get('motion_check'))}; δ: {describe(settings.get('clearance'))}; the strictest "
               "check each problem has: exact on boxes_r2, certified on the SE(2) and Dubins worlds), so no planner "
               "gains by clipping corners; `ompl_benchmark_statistics` turns the logs into "
               f"`{db}` (opens in Planner Arena). Cost at budget t = the best cost the planner had "
               "reported by t (its 'best cost' progress property, sampled every "
               f"{describe(settings.get('progress_interval'))} s; RRTConnect: its solution "
               "after OMPL's default simplification, when that was ready). Reference = the environment's exact "
               "optimum where known, else the best cost any planner reached. Entries: median cost / reference over "
               "runs (unsolved runs count as infinite), and the share of runs solved by t. "
               "`LocalPursuitPlanner_simplify` "
               "is RRTConnect + simplifyMax + pursuit.\n")
    headline_table(curves, limits, out)
    figure_problems = sorted(curves)
    fig, axes = plt.subplots(1, len(figure_problems), figsize=(3.0 * len(figure_problems), 3.4), squeeze=False)
    within = []
    for ax, problem in zip(axes[0], figure_problems):
        planners = curves[problem]
        reference = reference_cost(problem, planners)
        limit = limits[problem]
        budgets = [b for b in (0.1, 0.5, 1.0, 2.0, 5.0, 10.0) if b <= limit + 1e-9]
        out.append(f"### {problem} (reference {reference:.4f}, {len(next(iter(planners.values())))} runs, "
                   f"{limit:g} s per run)\n")
        out.append("| planner | " + " | ".join(f"t = {b:g} s" for b in budgets) + " |")
        out.append("|---|" + "---:|" * len(budgets))
        grid = np.geomspace(0.01, limit, 101)
        for planner, runs in planners.items():
            cells = []
            for b in budgets:
                costs = [cost_at(run, b) / reference for run in runs]
                solved = sum(c < math.inf for c in costs)
                median = statistics.median(costs)
                shown = f"{median:.4f}" if median < math.inf else "–"
                cells.append(f"{shown} ({solved}/{len(runs)})")
            out.append(f"| {planner} | " + " | ".join(cells) + " |")
            ratios = np.array([[cost_at(run, t) / reference for t in grid] for run in runs])
            median = np.median(ratios, axis=0)
            ax.plot(grid, np.where(np.isfinite(median), median, np.nan), label=planner, lw=1.2)
            low, high = np.percentile(ratios, 25, axis=0), np.percentile(ratios, 75, axis=0)
            ax.fill_between(grid, np.where(np.isfinite(low), low, np.nan), np.where(np.isfinite(high), high, np.nan),
                            alpha=0.15)
            first = [next((pt for pt, pc in run if pc <= 1.01 * reference), math.inf) for run in runs]
            within.append((problem, planner, statistics.median(first), sum(f < math.inf for f in first), len(first)))
        out.append("")
        ax.set_title(problem, fontsize=8)
        ax.set_xscale("log")
        ax.set_xlim(0.01, limit)
        ax.set_xlabel("time [s] (log)", fontsize=8)
        ax.set_ylim(0.99, 1.4)
        ax.tick_params(labelsize=7)
    axes[0][0].set_ylabel("best cost / reference (median, quartiles)", fontsize=8)
    axes[0][-1].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(results, "planners_cost_vs_time.png"), dpi=110)
    plt.close(fig)
    out.append("![cost vs time](planners_cost_vs_time.png)\n")
    success_and_final_plots(results, curves, limits, out)
    path_pictures(results, out)
    out.append("Time to reach within 1% of the reference (median over runs; runs that never get there count as "
               "infinite):\n")
    out.append("| problem | planner | median time [s] | runs within 1% |")
    out.append("|---|---|---:|---:|")
    for problem, planner, t, count, total in within:
        out.append(f"| {problem} | {planner} | {t:.2f} | {count}/{total} |" if t < math.inf
                   else f"| {problem} | {planner} | – | {count}/{total} |")
    out.append("")


def median_ratio(runs, t, reference):
    return statistics.median(cost_at(run, t) / reference for run in runs)


# The asymptotically optimal rivals; OMPL names BIT* and ABIT* kBITstar and kABITstar (k-nearest, the default).
COMPETITORS = ("RRTstar", "InformedRRTstar", "BITstar", "kBITstar", "ABITstar", "kABITstar", "AITstar")


def headline_table(curves, limits, out):
    """LocalPursuitPlanner against the best of the asymptotically optimal planners at 0.1, 1 and 10 s."""
    budgets = [b for b in (0.1, 1.0, 10.0) if all(b <= limit + 1e-9 for limit in limits.values())]
    names = {p for planners in curves.values() for p in planners}
    if "LocalPursuitPlanner" not in names or not names.intersection(COMPETITORS) or not budgets:
        return
    last = budgets[-1]
    out.append("Headline: median cost / reference of LocalPursuitPlanner (LPP) and of the best of the asymptotically "
               "optimal planners (" + ", ".join(p for p in COMPETITORS if p in names) + ") at each budget (that "
               f"planner named); the ratio of LPP's median at 1 s to the best of them at {last:g} s; and whether LPP "
               f"at 1 s is at or below every one of them at {last:g} s.\n")
    out.append("| problem | " + " | ".join(f"LPP {b:g} s | best other {b:g} s" for b in budgets) +
               f" | LPP 1 s / best other {last:g} s | LPP 1 s <= all at {last:g} s |")
    out.append("|---|" + "---:|---:|" * len(budgets) + "---:|---|")
    fmt = lambda v: f"{v:.4f}" if v < math.inf else "–"
    for problem in sorted(curves):
        planners = curves[problem]
        if "LocalPursuitPlanner" not in planners or not any(p in planners for p in COMPETITORS):
            continue
        reference = reference_cost(problem, planners)
        cells = []
        for b in budgets:
            lpp = median_ratio(planners["LocalPursuitPlanner"], b, reference)
            others = {p: median_ratio(planners[p], b, reference) for p in COMPETITORS if p in planners}
            best = min(others, key=others.get)
            cells += [fmt(lpp), f"{fmt(others[best])} ({best})"]
        lpp1 = median_ratio(planners["LocalPursuitPlanner"], 1.0, reference)
        at_last = [median_ratio(planners[p], last, reference) for p in COMPETITORS if p in planners]
        cells.append(f"{lpp1 / min(at_last):.4f}" if min(at_last) < math.inf and lpp1 < math.inf else "–")
        cells.append("yes" if lpp1 <= min(at_last) else "no")
        out.append(f"| {problem} | " + " | ".join(cells) + " |")
    out.append("")


def success_and_final_plots(results, curves, limits, out):
    problems = sorted(curves)
    fig, axes = plt.subplots(2, len(problems), figsize=(3.0 * len(problems), 6.4), squeeze=False)
    for column, problem in enumerate(problems):
        planners = curves[problem]
        finals = {p: [min((c for _, c in run), default=math.inf) for run in runs] for p, runs in planners.items()}
        reference = reference_cost(problem, planners)
        grid = np.linspace(0.0, limits[problem], 101)
        for planner, runs in planners.items():
            solved = [np.mean([cost_at(run, t) < math.inf for run in runs]) for t in grid]
            axes[0][column].plot(grid, solved, label=planner, lw=1.2)
        axes[0][column].set_title(problem, fontsize=8)
        axes[0][column].set_ylim(-0.05, 1.05)
        axes[0][column].tick_params(labelsize=7)
        data = [[c / reference for c in v if c < math.inf] or [math.nan] for v in finals.values()]
        axes[1][column].boxplot(data, labels=[p.replace("LocalPursuitPlanner", "LPP")
                                              .replace("InformedRRTstar", "IRRT*")
                                              .replace("RRTstar", "RRT*").replace("RRTConnect", "RRTC")
                                              for p in finals], showfliers=False)
        axes[1][column].tick_params(labelsize=6, axis="x", rotation=60)
        axes[1][column].tick_params(labelsize=7, axis="y")
    axes[0][0].set_ylabel("share of runs solved", fontsize=8)
    axes[1][0].set_ylabel("final cost / reference", fontsize=8)
    axes[0][-1].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(results, "planners_success_and_final.png"), dpi=110)
    plt.close(fig)
    out.append("![success rate vs time (top), final cost / reference (bottom)](planners_success_and_final.png)\n")


def path_pictures(results, out):
    """One picture per planar problem: each planner's shortest final path over the obstacles."""
    import glob
    import yaml
    from matplotlib.patches import Circle, Polygon, Rectangle
    from matplotlib.transforms import Affine2D
    paths = collections.defaultdict(lambda: collections.defaultdict(list))
    for file in glob.glob(os.path.join(results, "logs", "paths", "*.path")):
        problem, planner, _ = os.path.basename(file)[:-5].rsplit(".", 2)
        rows = [list(map(float, line.split())) for line in open(file) if line.strip()]
        if rows:
            length = sum(math.dist(a[:2], b[:2]) for a, b in zip(rows, rows[1:]))
            paths[problem][planner].append((length, rows))
    if not paths:
        return
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "environments")
    names = []
    for problem in sorted(paths):
        try:
            env = yaml.safe_load(open(os.path.join(here, problem + ".yaml")))
        except OSError:
            continue
        if env["space"]["type"] == "s2":
            continue
        fig, ax = plt.subplots(figsize=(5.0, 5.0))
        for o in env.get("obstacles") or []:
            if o["type"] == "box":
                (cx, cy), (w, h) = o["center"], o["size"]
                patch = Rectangle((cx - w / 2, cy - h / 2), w, h, color="0.6")
                patch.set_transform(Affine2D().rotate_around(cx, cy, o.get("yaw", 0.0)) + ax.transData)
                ax.add_patch(patch)
            elif o["type"] == "circle":
                ax.add_patch(Circle(o["center"], o["radius"], color="0.6"))
            elif o["type"] == "polygon":
                ax.add_patch(Polygon(o["vertices"], color="0.6"))
        for planner, runs in sorted(paths[problem].items()):
            length, rows = min(runs, key=lambda r: r[0])
            ax.plot([r[0] for r in rows], [r[1] for r in rows], lw=1.2, label=f"{planner} ({length:.2f})")
        low, high = env["space"]["bounds"]["low"], env["space"]["bounds"]["high"]
        ax.set_xlim(low[0], high[0])
        ax.set_ylim(low[1], high[1])
        ax.set_aspect("equal")
        ax.set_title(f"{problem}: shortest final path of each planner (x, y)", fontsize=8)
        ax.legend(fontsize=6, loc="best")
        fig.tight_layout()
        name = f"planners_paths_{problem}.png"
        fig.savefig(os.path.join(results, name), dpi=100)
        plt.close(fig)
        names.append(name)
    out.append("Each planner's shortest final path, drawn over the obstacles (position only; lengths in the legend "
               "are planar, not the space's cost):\n")
    out.append(" ".join(f"![{n}]({n})" for n in names) + "\n")


def scaling_section(results, out):
    rows = read(os.path.join(results, "scaling.csv"))
    by_method = collections.defaultdict(list)
    for r in rows:
        by_method[r["method"]].append((int(r["states"]), float(r["seconds"]), float(r["final_length"]),
                                       float(r["optimum"])))
    sizes = sorted({int(r["states"]) for r in rows})
    out.append("## Cost against input size\n")
    out.append("R² without obstacles, a zig-zag path of n states between paper_r2's ends (optimum 3.824265). "
               "Median wall time in ms (one repetition at n ≥ 3000); final length / optimum in brackets.\n")
    out.append("| method | " + " | ".join(f"n = {n}" for n in sizes) + " |")
    out.append("|---|" + "---:|" * len(sizes))
    for m, v in by_method.items():
        cells = {n: f"{1e3 * s:.3f} ({length / opt:.4f})" for n, s, length, opt in v}
        out.append(f"| {m} | " + " | ".join(cells.get(n, "–") for n in sizes) + " |")
    out.append("")
    out.append("![scaling](scaling.png)\n")
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for m, v in by_method.items():
        n, s = zip(*[(a, b) for a, b, _, _ in v])
        ax.loglog(n, s, "o-", ms=3, label=m)
    ax.loglog(sizes, [1e-7 * n for n in sizes], color="0.6", ls="--", lw=0.8, label="∝ n")
    ax.set_xlabel("states in the input path")
    ax.set_ylabel("seconds")
    ax.legend(fontsize=8)
    ax.set_title("optimiser time vs input size (R², no obstacles)")
    fig.tight_layout()
    fig.savefig(os.path.join(results, "scaling.png"), dpi=110)
    plt.close(fig)


def terrain_section(results, out):
    """The paper's scenario on terrain, the planners and optimisers on terrain, and the geodesic solver's cost."""
    iterations_file = os.path.join(results, "terrain_iterations.csv")
    if not os.path.exists(iterations_file):
        return
    out.append("## Uneven terrain\n")
    out.append("Height-field surfaces with their induced metric (`TerrainStateSpace`: distance = length of a discrete "
               "surface geodesic, interpolate follows it). References: terrain_corrugated (h = sin 3x) unrolls onto "
               "the plane, so its optimum is exact; the others use the refined 16-neighbour grid geodesic "
               "(`terrain::gridGeodesic`, cell 0.05), whose error on the corrugated surface is below 1e-4 "
               "(tests/terrain). No obstacles on terrain yet.\n")
    rows = collections.defaultdict(list)
    for r in read(iterations_file):
        rows[(r["problem"], r["initial"])].append(r)
    out.append("### The paper's scenario: robots learn the shortest path from a long trail\n")
    out.append("`ompl_ext_terrain`: local pursuit with a fixed separation Δ = 1 m along the surface and ε = Δ/10, "
               "shuttling, from the file's wandering exploration trail and from the chart-straight line (what "
               "odometry alone would drive; not a geodesic). L_k / reference after trip k:\n")
    out.append("| problem | initial trail | L0 | trip 1 | trip 5 | trip 10 | trip 20 | last | trips to 1% "
               "| trips to 0.5% |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (problem, initial), g in sorted(rows.items()):
        ratio = {int(r["trip"]): float(r["length"]) / float(r["reference"]) for r in g}
        last = max(ratio)
        to = lambda tol: next((k for k in sorted(ratio) if ratio[k] <= 1 + tol), None)
        cell = lambda k: f"{ratio[k]:.4f}" if k in ratio else "–"
        out.append(f"| {problem} | {initial} | {cell(0)} | {cell(1)} | {cell(5)} | {cell(10)} | {cell(20)} | "
                   f"{cell(last)} (trip {last}) | {to(0.01) if to(0.01) is not None else '–'} | "
                   f"{to(0.005) if to(0.005) is not None else '–'} |")
    out.append("")
    problems = sorted({p for p, _ in rows})
    fig, axes = plt.subplots(1, len(problems), figsize=(3.4 * len(problems), 3.2), squeeze=False)
    for ax, problem in zip(axes[0], problems):
        for (p, initial), g in sorted(rows.items()):
            if p == problem:
                ax.semilogy([int(r["trip"]) for r in g], [float(r["length"]) / float(r["reference"]) - 1 + 1e-6
                                                           for r in g], label=initial)
        ax.set_title(problem, fontsize=8)
        ax.set_xlabel("trip k", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0][0].set_ylabel("L_k / reference - 1", fontsize=8)
    axes[0][-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(results, "terrain_iterations.png"), dpi=110)
    plt.close(fig)
    out.append("![L_k per trip](terrain_iterations.png)\n")
    # Trails over the shaded height maps.
    from matplotlib.colors import LightSource
    paths = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in read(os.path.join(results, "terrain_paths.csv")):
        paths[(r["problem"], r["initial"])][int(r["trip"])].append((float(r["x"]), float(r["y"])))
    fig, axes = plt.subplots(2, len(problems), figsize=(3.6 * len(problems), 7.0), squeeze=False)
    for column, problem in enumerate(problems):
        heights = np.loadtxt(os.path.join(results, f"terrain_heights_{problem}.csv"), delimiter=",")
        shade = LightSource(azdeg=315, altdeg=45).shade(heights, cmap=plt.cm.gist_earth, vert_exag=2,
                                                        blend_mode="soft")
        for row, initial in enumerate(("wandering", "chart_line")):
            ax = axes[row][column]
            ax.imshow(shade, origin="lower", extent=(0, 10, 0, 10))
            trips = sorted(paths[(problem, initial)])
            for k, trip in enumerate(trips):
                xy = np.array(paths[(problem, initial)][trip])
                ax.plot(xy[:, 0], xy[:, 1], color=plt.cm.Reds(0.3 + 0.7 * k / max(1, len(trips) - 1)), lw=1.2,
                        label=f"trip {trip}")
            ax.set_title(f"{problem}, from the {initial.replace('_', ' ')}", fontsize=8)
            ax.tick_params(labelsize=6)
        axes[0][column].legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(results, "terrain_paths.png"), dpi=110)
    plt.close(fig)
    out.append("![trails over the shaded height maps (darker = later trip)](terrain_paths.png)\n")
    hills = rows.get(("terrain_hills", "wandering"))
    if hills and float(hills[-1]["length"]) / float(hills[-1]["reference"]) > 1.01:
        out.append("From the wandering trail on terrain_hills the trail settles on a longer local geodesic "
                   f"({float(hills[-1]['length']) / float(hills[-1]['reference']):.4f} of the reference): the "
                   "trail's first swing passes the pit on the other side, and local pursuit keeps a locally shortest "
                   "path, as the paper says; from the chart line it reaches the reference.\n")

    # Optimisers (same raw paths) and planners (equal time) on terrain.
    comparison = os.path.join(results, "terrain_comparison.csv")
    if os.path.exists(comparison):
        crows = read(comparison)
        out.append("### Optimisers and planners on terrain\n")
        out.append("Optimisers on the same raw RRTConnect paths (`ompl_ext_compare_obstacles`; every motion is a "
                   "surface geodesic, checked discretely):\n")
        out.append("| problem | method | median length / ref | max | median time / simplifyMax |")
        out.append("|---|---|---:|---:|---:|")
        by = collections.defaultdict(list)
        for r in crows:
            by[(r["problem"], r["method"])].append(r)
        for (problem, method), g in sorted(by.items()):
            reference = optimum_from_environment(problem, ("optimum:", "best_known:"))
            base = {r["run"]: float(r["seconds"]) for r in by[(problem, "simplifyMax")]}
            ratio = [float(r["final_length"]) / reference for r in g]
            rel = statistics.median(float(r["seconds"]) / base[r["run"]] for r in g)
            out.append(f"| {problem} | {method} | {statistics.median(ratio):.5f} | {max(ratio):.5f} | {rel:.2f} |")
        out.append("")
    db = os.path.join(results, "terrain_benchmark.db")
    if os.path.exists(db):
        curves, limits = cost_curves(db)
        out.append("Planners at equal time (`ompl_ext_benchmark`, `" + db + "`): median final cost "
                   "/ reference, and median time to get within 5% and 0.5% of it (runs that never do count as "
                   "infinite):\n")
        out.append("| problem | planner | final / ref | time to 5% [s] | time to 0.5% [s] | runs |")
        out.append("|---|---|---:|---:|---:|---:|")
        for problem in sorted(curves):
            reference = (optimum_from_environment(problem, ("optimum:", "best_known:"))
                         or reference_cost(problem, curves[problem]))
            for planner, runs in curves[problem].items():
                final = statistics.median(min((c for _, c in run), default=math.inf) / reference for run in runs)
                reach = lambda tol: statistics.median(next((t for t, c in run if c <= (1 + tol) * reference), math.inf)
                                                      for run in runs)
                fmt = lambda v: f"{v:.3f}" if v < math.inf else "–"
                out.append(f"| {problem} | {planner} | {fmt(final)} | {fmt(reach(0.05))} | {fmt(reach(0.005))} | "
                           f"{len(runs)} ({limits[problem]:g} s) |")
        out.append("")
    micro = os.path.join(results, "terrain_distance.json")
    if os.path.exists(micro):
        import json
        with open(micro) as f:
            bench = json.load(f)["benchmarks"]
        out.append("Cost of one `distance` (a geodesic solve; Google Benchmark `ompl_ext_terrain_distance`, on h = sin "
                   "3x) against the discretisation, relative to the default (16 pieces per feature length), and the "
                   "largest error against the exact length over 64 pairs:\n")
        out.append("| pieces per feature | chart distance | time / default | max relative error |")
        out.append("|---:|---:|---:|---:|")
        parse = lambda b: dict(kv.split(":") for kv in b["name"].split("/")[1:])
        default = {parse(b)["chart_distance"]: b["real_time"] for b in bench if parse(b)["pieces_per_feature"] == "16"}
        for b in bench:
            args = parse(b)
            out.append(f"| {args['pieces_per_feature']} | {args['chart_distance']} | "
                       f"{b['real_time'] / default[args['chart_distance']]:.2f} | {b['max_rel_error']:.1e} |")
        out.append("")


def formation_section(results, out):
    """The robots themselves: trips of the formation against LocalPursuit and the optimum, pictures, animation,
    and the paper's open questions (Δ, N, turn rate)."""
    trails_file = os.path.join(results, "formation_trails.csv")
    if not os.path.exists(trails_file):
        return
    trails = read(trails_file)
    out.append("## The robot formation\n")
    out.append("`ompl_ext_formation` simulates the robots (`formation::FormationSimulator`, dt = 0.01 s, unit speed): "
               "on paper_r2, 3 robots depart 0.5 m apart and shuttle 7 times between start and target; at the "
               "target the order reverses and the robot that arrived last leads back along its own trail, so each "
               "trip lays 2 new trails. Unicycles turn at most 4 rad/s toward the robot ahead; holonomic robots move "
               "along the straight line to it. 'path-level' is LocalPursuit with the same Δ and ε = dt, one "
               "iteration per trail, in the robots' direction of travel. Trail / optimum (3.8243):\n")
    out.append("| trip | unicycles (newest trail) | holonomic (newest trail) | path-level LocalPursuit | "
               "min separation (unicycles) [m] |")
    out.append("|---:|---:|---:|---:|---:|")
    by = collections.defaultdict(dict)
    for r in trails:
        by[r["kinematics"]][int(r["trip"])] = r  # the last (newest) trail of each trip
    for trip in sorted(by["unicycle"]):
        u, h = by["unicycle"][trip], by["holonomic"].get(trip)
        optimum = float(u["optimum"])
        out.append(f"| {trip} | {float(u['length']) / optimum:.4f} | "
                   f"{float(h['length']) / optimum:.4f} | {float(h['path_level']) / optimum:.4f} | "
                   f"{float(u['min_separation']):.3f} |"
                   if h else f"| {trip} | {float(u['length']) / optimum:.4f} | | | |")
    collisions = {r["kinematics"]: r["collisions"] for r in trails}
    out.append("")
    out.append(f"Collisions (recorded positions and motions failing an independent check): unicycles "
               f"{collisions.get('unicycle')}, holonomic {collisions.get('holonomic')}. The paper reports the "
               "trails approaching the straight line over 7 trips (its Fig. 6) without numbers.\n")
    # All trips, trails darkening as they shorten.
    points = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in read(os.path.join(results, "formation_trail_points.csv")):
        points[r["kinematics"]][int(r["trail"])].append((float(r["x"]), float(r["y"])))
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    for ax, kinematics in zip(axes, ("unicycle", "holonomic")):
        count = len(points[kinematics])
        for t in sorted(points[kinematics]):
            xy = np.array(points[kinematics][t])
            ax.plot(xy[:, 0], xy[:, 1], color=plt.cm.Blues(0.25 + 0.75 * t / max(1, count - 1)),
                    lw=2.0 if t == 0 else 1.0, label="initial trail" if t == 0 else None)
        ax.plot([0, 3.75], [0, 0.75], "k--", lw=0.8, label="optimum")
        ax.set_title(f"paper_r2: {count - 1} trails of 3 {kinematics} robots over 7 trips", fontsize=9)
        ax.set_aspect("equal")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(results, "formation_trips.png"), dpi=110)
    plt.close(fig)
    out.append("![formation trails (darker = later)](formation_trips.png)\n")
    write_animation(results, points["unicycle"])
    out.append("Animation of the unicycles: [formation.html](formation.html) (self-contained SVG, no network needed); "
               "trajectories: `formation_trajectories.csv`.\n")

    sweep = read(os.path.join(results, "formation_sweep.csv"))
    out.append("### The paper's open questions: Δ, N and non-holonomic following\n")
    out.append("Holonomic robots on paper_r2 from the paper's initial trail, 40 trips at most: trips until the newest "
               "trail is within 1% of the optimum ('–': not within 40 trips), and its ratio after 7 trips. Larger "
               "Δ converges in fewer trips (each follower cuts more), more robots lay more trails per trip.\n")
    out.append("| robots | Δ [m] | kinematics | ω_max [rad/s] | trips to 1% | trail / optimum after 7 trips |")
    out.append("|---:|---:|---|---:|---:|---:|")
    for r in sweep:
        out.append(f"| {r['robots']} | {r['separation']} | {r['kinematics']} | {r['max_turn_rate']} | "
                   f"{r['trips_to_1pct'] if r['trips_to_1pct'] != '0' else '–'} | "
                   f"{float(r['ratio_after_7_trips']):.4f} |")
    out.append("")
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.4))
    for robots in sorted({r["robots"] for r in sweep if r["kinematics"] == "holonomic"}, key=int):
        rows = [r for r in sweep if r["kinematics"] == "holonomic" and r["robots"] == robots]
        left.plot([float(r["separation"]) for r in rows],
                  [int(r["trips_to_1pct"]) if r["trips_to_1pct"] != "0" else np.nan for r in rows], "o-",
                  label=f"N = {robots}")
    left.set_xscale("log")
    left.set_xlabel("separation Δ [m]")
    left.set_ylabel("trips to within 1%")
    left.legend(fontsize=7)
    uni = [r for r in sweep if r["kinematics"] == "unicycle"]
    right.plot([float(r["max_turn_rate"]) for r in uni], [float(r["ratio_after_7_trips"]) for r in uni], "o-")
    right.set_xscale("log")
    right.set_xlabel("ω_max [rad/s] (3 unicycles, Δ = 0.5)")
    right.set_ylabel("trail / optimum after 7 trips")
    fig.tight_layout()
    fig.savefig(os.path.join(results, "formation_sweep.png"), dpi=110)
    plt.close(fig)
    out.append("![trips to 1% against Δ; cost of the turn rate](formation_sweep.png)\n")
    obstacles = os.path.join(results, "formation_obstacles.csv")
    if os.path.exists(obstacles):
        rows = read(obstacles)
        out.append(f"Among obstacles ({rows[0]['problem']}, exact checks, sensing range {rows[0]['sensing_range']} m: "
                   "a robot that cannot see the one ahead follows its trail): newest trail / optimum per trip.\n")
        out.append("| kinematics | " + " | ".join(f"trip {r['trip']}" for r in rows if r["kinematics"] == "holonomic")
                   + " | steps out of sight | collisions |")
        out.append("|---|" + "---:|" * (len([r for r in rows if r["kinematics"] == "holonomic"]) + 2))
        for kinematics in ("holonomic", "unicycle"):
            g = [r for r in rows if r["kinematics"] == kinematics]
            out.append(f"| {kinematics} | " + " | ".join(f"{float(r['newest_trail']) / float(r['reference']):.4f}"
                                                          for r in g) +
                       f" | {sum(int(r['lost_sight_steps']) for r in g)} | {g[0]['collisions']} |")
        out.append("")


def write_animation(results, trails):
    """formation.html: the unicycles over their trails, animated with SVG <animate> (no script, no network)."""
    rows = [r for r in read(os.path.join(results, "formation_trajectories.csv")) if r["kinematics"] == "unicycle"]
    robots = sorted({r["robot"] for r in rows})
    times = sorted({float(r["time"]) for r in rows})
    stride = max(1, len(times) // 1500)
    keep = set(times[::stride])
    duration = times[-1] / 4.0  # four times real speed
    sx = lambda x: 40 + (x + 1.0) * 100
    sy = lambda y: 40 + (3.0 - y) * 100
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="680" height="580" viewBox="0 0 680 580">',
           '<rect width="100%" height="100%" fill="white"/>']
    count = len(trails)
    for t in sorted(trails):
        shade = int(200 - 170 * t / max(1, count - 1))
        pts = " ".join(f"{sx(x):.1f},{sy(y):.1f}" for x, y in trails[t])
        svg.append(f'<polyline points="{pts}" fill="none" stroke="rgb({shade},{shade},255)" stroke-width="1.2"/>')
    colours = ["#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"]
    for i, robot in enumerate(robots):
        own = [r for r in rows if r["robot"] == robot and float(r["time"]) in keep]
        xs = ";".join(f"{sx(float(r['x'])):.1f}" for r in own)
        ys = ";".join(f"{sy(float(r['y'])):.1f}" for r in own)
        svg.append(f'<circle r="6" fill="{colours[i % len(colours)]}">'
                   f'<animate attributeName="cx" dur="{duration:.1f}s" '
                   f'repeatCount="indefinite" values="{xs}"/><animate attributeName="cy" dur="{duration:.1f}s" '
                   f'repeatCount="indefinite" values="{ys}"/></circle>')
    svg.append('<text x="20" y="570" font-family="sans-serif" font-size="13">paper_r2: 3 unicycles, 0.5 m apart, '
               '7 trips (4x real speed); trails darken as they shorten</text></svg>')
    with open(os.path.join(results, "formation.html"), "w") as f:
        f.write("<!DOCTYPE html><html><head><meta charset='utf-8'><title>ompl_ext formation</title></head><body>\n"
                + "\n".join(svg) + "\n</body></html>\n")


def stress_section(results, out):
    """ompl_ext_stress: randomised runs per space, every output re-checked independently."""
    path = os.path.join(results, "stress.csv")
    if not os.path.exists(path):
        return
    rows = read(path)
    total = lambda key: sum(int(r[key]) for r in rows)
    out.append("## Reliability at scale (`ompl_ext_stress`)\n")
    out.append(f"{total('runs')} randomised optimisations: random worlds (boxes, circles, polygons, caps, balls), "
               "random "
               "valid input paths (raw RRTConnect paths and random valid polylines, some densely interpolated), "
               "random Options in their documented ranges, and random termination conditions (none within 0.5 s, "
               "short time limits, and ones that fire after a number of polls, mid-iteration). Every output is "
               "re-checked independently of the optimiser's validator: FCL solids at 8 samples per resolution "
               "step (planar, Dubins, Reeds-Shepp, S², terrain), closed-form segment–ball distances (R^n, SE(3)). "
               "'invalid' counts outputs that fail it under a sound check (exact, certified, or discrete at the "
               "automatic resolution for a margin δ > 0); 'invalid, unsound check' those under OMPL's discrete "
               "check with δ = 0, which guarantees only its samples (a taut path may graze an obstacle between "
               "them), and 'of them, input invalid' how many of all invalid outputs had an input that already "
               "failed the independent check. 'rejected input' counts valid inputs the optimiser refused.\n")
    out.append("| space | runs | longer | invalid | endpoint changed | crashed | exceptions | rejected input | "
               "invalid, unsound check | of them, input invalid | optimiser time [s] |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        out.append(f"| {r['space']} | {r['runs']} | {r['longer']} | {r['invalid']} | {r['endpoint_changed']} | "
                   f"{r['crashed']} | {r['exceptions']} | {r['rejected_input']} | {r['invalid_unsound_check']} | "
                   f"{r['invalid_inputs']} | {float(r['seconds']):.2f} |")
    counts = ["runs", "longer", "invalid", "endpoint_changed", "crashed", "exceptions", "rejected_input",
              "invalid_unsound_check", "invalid_inputs"]
    out.append("| **all** | " + " | ".join(str(total(k)) for k in counts) +
               f" | {sum(float(r['seconds']) for r in rows):.2f} |")
    out.append("")


def fuzz_section(results, out):
    """scripts/fuzz.sh's summary: executions per libFuzzer target and whether it failed."""
    path = os.path.join(results, "fuzz.csv")
    if not os.path.exists(path):
        return
    rows = read(path)
    out.append("## Fuzzing (`scripts/fuzz.sh`)\n")
    out.append("libFuzzer (clang 14, ASan + UBSan) on the readers of files users write, from corpora seeded with "
               "`environments/`. A target fails on a crash, a hang (20 s), memory above 4 GB, or an error that "
               "does not name its file (environment files: file, line and key).\n")
    out.append("| target | seconds | executions | corpus | failed | commit |")
    out.append("|---|---:|---:|---:|---:|---|")
    for r in rows:
        out.append(f"| {r['target']} | {r['seconds']} | {r['executions']} | {r['corpus']} | "
                   f"{'yes' if r['failed'] == '1' else 'no'} | {r.get('commit') or 'not recorded'} |")
    out.append("")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    results, command = sys.argv[1], sys.argv[2]
    out = ["# ompl_ext results\n",
           f"- machine: {machine()}",
           f"- commit: {commit()}",
           f"- command: `{command}`\n",
           "Figures below are measured by that command; times are wall-clock on that machine, so compare "
           "ratios, not absolute values.\n"]
    paper_section(results, out)
    comparison_section(results, out)
    obstacle_section(results, out)
    planner_section(results, out)
    scaling_section(results, out)
    terrain_section(results, out)
    formation_section(results, out)
    stress_section(results, out)
    fuzz_section(results, out)
    with open(os.path.join(results, "REPORT.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    print(f"wrote {os.path.join(results, 'REPORT.md')}")


if __name__ == "__main__":
    main()
