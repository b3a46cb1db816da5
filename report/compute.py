"""Step 2 of the report: the figures, computed from loaded records. No file access and no formatting here, so
each function can be tested on records made by hand (tests/report)."""
import collections
import math
from statistics import median

import numpy as np

# The asymptotically optimal rivals; OMPL names BIT* and ABIT* kBITstar and kABITstar (k-nearest, the default).
COMPETITORS = ("RRTstar", "InformedRRTstar", "BITstar", "kBITstar", "ABITstar", "kABITstar", "AITstar", "AORRTC")
# Budgets of the planner tables and of the headline [s].
PLANNER_BUDGETS = (0.1, 0.5, 1.0, 2.0, 5.0, 10.0)
HEADLINE_BUDGETS = (0.1, 1.0, 10.0)


def trips_to_within(rows, tolerance):
    """The first trip whose ratio is within \\tolerance of 1, or None."""
    for r in rows:
        if float(r["ratio"]) <= 1.0 + tolerance:
            return int(r["trip"])
    return None


def paper(iterations):
    """Per problem: the first trips, the last, trips to within 1% and 0.1%, and the excess after trip 7."""
    by_problem = collections.defaultdict(list)
    for r in iterations:
        by_problem[r["problem"]].append(r)
    figures = {}
    for problem, rows in by_problem.items():
        trip7 = next((r for r in rows if r["trip"] == "7"), None)
        figures[problem] = {
            "separation": float(rows[0]["separation"]),
            "step": float(rows[0]["step"]),
            "optimum": float(rows[0]["optimum"]),
            "first": [(int(r["trip"]), float(r["length"]), float(r["ratio"]), int(r["states"])) for r in rows[:8]],
            "last": (int(rows[-1]["trip"]), float(rows[-1]["length"]), float(rows[-1]["ratio"])),
            "within_1pct": trips_to_within(rows, 1e-2),
            "within_01pct": trips_to_within(rows, 1e-3),
            "excess_after_7": float(trip7["ratio"]) - 1.0 if trip7 else None,
            "excess": [(int(r["trip"]), float(r["ratio"]) - 1.0) for r in rows],
        }
    return figures


def by_problem_and_method(rows):
    """Rows grouped by (problem, method), the problems and methods in order of appearance, and the run count."""
    groups = collections.defaultdict(list)
    for r in rows:
        groups[(r["problem"], r["method"])].append(r)
    problems = list(dict.fromkeys(r["problem"] for r in rows))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    return groups, problems, methods, len({r["run"] for r in rows})


def open_space_comparison(rows):
    """One figure row per problem and method: length / optimum (median, max), valid count, median time, the
    median per-path time ratio to simplifyMax, and LocalPursuit's share of time validating its input."""
    groups, problems, methods, runs = by_problem_and_method(rows)
    table = []
    for p in problems:
        reference = {r["run"]: float(r["seconds"]) for r in groups[(p, "simplifyMax")]}
        for m in methods:
            g = groups[(p, m)]
            ratio = [float(r["final_length"]) / float(r["optimum"]) for r in g]
            table.append({
                "problem": p, "method": m,
                "median_ratio": median(ratio), "max_ratio": max(ratio),
                "valid": sum(int(r["valid"]) for r in g), "count": len(g),
                "median_seconds": median(float(r["seconds"]) for r in g),
                "time_ratio": median(float(r["seconds"]) / reference[r["run"]] for r in g),
                "input_check_share": (median(float(r["input_check_seconds"]) / float(r["seconds"]) for r in g)
                                      if m.startswith("LocalPursuit") else None),
            })
    return {"runs": runs, "rows": table}


def spaces_comparison(rows):
    """One figure row per problem and method, against simplifyMax on the same raw path: the median per-path length
    and time ratios, how many paths came out shorter, valid counts under the problem's own check and the independent
    one, the median time and the median motion checks per output motion."""
    groups, problems, methods, runs = by_problem_and_method(rows)
    table = []
    for p in problems:
        base = {r["run"]: r for r in groups[(p, "simplifyMax")]}
        for m in methods:
            g = groups[(p, m)]
            table.append({
                "problem": p, "method": m, "count": len(g),
                "length_ratio": median(float(r["final_length"]) / float(base[r["run"]]["final_length"]) for r in g),
                "shorter": sum(float(r["final_length"]) < float(base[r["run"]]["final_length"]) for r in g),
                "time_ratio": median(float(r["seconds"]) / float(base[r["run"]]["seconds"]) for r in g),
                "median_seconds": median(float(r["seconds"]) for r in g),
                "valid": sum(int(r["valid"]) for r in g),
                "valid_independent": sum(int(r["valid_independent"]) for r in g),
                "checks_per_motion": median(int(r["motion_checks"]) / (int(r["final_states"]) - 1) for r in g),
            })
    return {"runs": runs, "rows": table}


def user_checker_comparison(rows):
    """Per problem and method, on the raw-planner inputs: outputs that cut through an obstacle (by the independent
    re-check), how many of those had an input that cuts too, and the deepest cut, the median per-path length and
    time ratios to simplifyMax on the same path, the median time and motion checks; and, separately, the rows of
    OMPL's own test paths."""
    raw = [r for r in rows if r["input"] == "rrtconnect"]
    groups, problems, methods, _ = by_problem_and_method(raw)
    table = []
    for p in problems:
        base = {r["run"]: r for r in groups[(p, "simplifyMax")]}
        for m in methods:
            g = [r for r in groups[(p, m)] if r["run"] in base]
            if not g:
                continue
            table.append({
                "problem": p, "method": m, "count": len(g),
                "cuts": sum(int(r["cuts"]) for r in g),
                # Outputs that cut where their input cut too (a motion kept from it may carry the cut).
                "inherited": sum(int(r["cuts"]) and int(r.get("input_cuts", 0)) for r in g),
                "deepest": max(float(r["depth"]) for r in g),
                "length_ratio": median(float(r["final_length"]) / float(base[r["run"]]["final_length"]) for r in g),
                "time_ratio": median(float(r["seconds"]) / float(base[r["run"]]["seconds"]) for r in g),
                "median_seconds": median(float(r["seconds"]) for r in g),
                "checks": median(int(r["motion_checks"]) for r in g),
                "check": sum(int(r["check"]) for r in g),
            })
    given = [{"problem": r["problem"], "input": r["input"], "method": r["method"],
              "initial": float(r["initial_length"]), "final": float(r["final_length"]), "cuts": int(r["cuts"]),
              "check": int(r["check"])} for r in rows if r["input"] != "rrtconnect"]
    return {"rows": table, "given": given}


def obstacle_comparison(rows):
    """Rows of every obstacle_comparison*.csv (their 'problem' becomes 'problem [check]'): the reference of each
    problem (its optimum, else the shortest output that passes the strict check), and per problem and method the
    length ratios, validity counts under the three checks, times, time to simplifyMax's length and checks."""
    for r in rows:
        r["problem"] = f"{r['problem']} [{r['motion_check']}]"
    groups, problems, methods, runs = by_problem_and_method(rows)
    references, table, ratios = {}, [], {}
    for p in problems:
        g_all = [r for r in rows if r["problem"] == p]
        optimum = float(g_all[0]["optimum"])
        base_name = p.split(" [")[0]
        strict_valid = [float(r["final_length"]) for r in rows
                        if r["problem"].split(" [")[0] == base_name and int(r["valid_strict"])]
        if optimum == optimum:  # not NaN
            references[p] = (optimum, "optimum")
        else:
            references[p] = (min(strict_valid or [float(r["final_length"]) for r in g_all]), "best known")
        reference = references[p][0]
        base = {r["run"]: float(r["seconds"]) for r in groups[(p, "simplifyMax")]}
        for m in methods:
            g = groups[(p, m)]
            ratio = [float(r["final_length"]) / reference for r in g]
            ratios[(p, m)] = ratio
            reached = [float(r["seconds_to_simplifymax"]) for r in g
                       if r.get("seconds_to_simplifymax", "nan") != "nan"]
            table.append({
                "problem": p, "method": m, "clearance": g[0].get("clearance", "0"), "strict": g[0]["strict_check"],
                "median_ratio": median(ratio), "max_ratio": max(ratio), "count": len(g),
                "valid": sum(int(r["valid"]) for r in g),
                "valid_strict": sum(int(r["valid_strict"]) for r in g),
                "valid_fine": sum(int(r.get("valid_fine", 0)) for r in g),
                "valid_strict_half": (sum(int(r["valid_strict_half"]) for r in g)
                                      if all("valid_strict_half" in r for r in g) else None),
                "median_seconds": median(float(r["seconds"]) for r in g),
                "time_ratio": median(float(r["seconds"]) / base[r["run"]] for r in g),
                "to_simplifymax": (median(reached), len(reached)) if reached else None,
                "median_checks": median(int(r["motion_checks"]) for r in g),
                "checks_per_motion": median(int(r["motion_checks"]) / max(1, int(r["final_states"]) - 1) for r in g),
            })
    return {"runs": runs, "problems": problems, "methods": methods, "references": references, "rows": table,
            "ratios": ratios}


def clearance_cost(rows):
    """(problem, δ, optimum, optimum / optimum at δ = 0) per row of clearance_cost.csv."""
    zero = {r["problem"]: float(r["optimum"]) for r in rows if float(r["clearance"]) == 0.0}
    return [(r["problem"], r["clearance"], float(r["optimum"]), float(r["optimum"]) / zero[r["problem"]])
            for r in rows]


def optimal_class(rows, tolerance=1e-3):
    """Per method of optimal_class.csv: worlds, how many ended within \\tolerance of the optimum, median and max
    length / optimum, valid counts, median seconds and the median per-world time over simplifyMax's."""
    base = {r["world"]: float(r["seconds"]) for r in rows if r["method"] == "simplifyMax"}
    table = []
    for method in sorted({r["method"] for r in rows}, key=lambda m: (m != "simplifyMax", m)):
        g = [r for r in rows if r["method"] == method]
        ratio = [float(r["final_length"]) / float(r["optimum"]) for r in g]
        table.append({
            "method": method, "worlds": len(g), "within": sum(x <= 1 + tolerance for x in ratio),
            "median_ratio": median(ratio), "max_ratio": max(ratio),
            "valid": sum(int(r["valid"]) for r in g), "valid_fine": sum(int(r["valid_fine"]) for r in g),
            "median_seconds": median(float(r["seconds"]) for r in g),
            "time_ratio": median(float(r["seconds"]) / base[r["world"]] for r in g),
        })
    return {"rows": table, "tolerance": tolerance, "check": rows[0]["motion_check"], "clearance": rows[0]["clearance"]}


def cost_at(points, t):
    """The best cost a run had reported by time t (infinite before its first solution)."""
    best = math.inf
    for pt, pc in points:
        if pt <= t:
            best = min(best, pc)
    return best


def final_cost(run):
    return min((c for _, c in run), default=math.inf)


def reference_cost(planners, optimum=None):
    """The environment's exact optimum if it records one, else the best cost any planner reached."""
    return optimum or min(final_cost(run) for runs in planners.values() for run in runs)


def median_ratio(runs, t, reference):
    return median(cost_at(run, t) / reference for run in runs)


def planner_tables(curves, limits, optima):
    """Per problem: its reference, run count and limit, the budgets, and per planner the median cost / reference
    and solved count at each budget, median and quartile curves on a log time grid (0.01 s to the limit), and the
    median time to within 1% of the reference."""
    figures = {}
    for problem in sorted(curves):
        planners = curves[problem]
        reference = reference_cost(planners, optima.get(problem))
        limit = limits[problem]
        budgets = [b for b in PLANNER_BUDGETS if b <= limit + 1e-9]
        grid = np.geomspace(0.01, limit, 101)
        rows = []
        for planner, runs in planners.items():
            cells = []
            for b in budgets:
                costs = [cost_at(run, b) / reference for run in runs]
                cells.append((median(costs), sum(c < math.inf for c in costs), len(runs)))
            ratios = np.array([[cost_at(run, t) / reference for t in grid] for run in runs])
            first = [next((pt for pt, pc in run if pc <= 1.01 * reference), math.inf) for run in runs]
            rows.append({"planner": planner, "cells": cells, "median_curve": np.median(ratios, axis=0),
                         "low_curve": np.percentile(ratios, 25, axis=0),
                         "high_curve": np.percentile(ratios, 75, axis=0),
                         "to_1pct": (median(first), sum(f < math.inf for f in first), len(first)),
                         "finals": [final_cost(run) / reference for run in runs],
                         "solved_curve": [np.mean([cost_at(run, t) < math.inf for run in runs])
                                          for t in np.linspace(0.0, limit, 101)]})
        figures[problem] = {"reference": reference, "runs": len(next(iter(planners.values()))), "limit": limit,
                            "budgets": budgets, "grid": grid, "rows": rows}
    return figures


def is_ours(planner):
    """LocalPursuitPlanner in any configuration (its seedings are logged as LocalPursuitPlanner_*)."""
    return planner.startswith("LocalPursuitPlanner")


def solved_at(runs, t):
    return sum(cost_at(run, t) < math.inf for run in runs)


def headline(curves, limits, optima):
    """Per problem, the best LocalPursuitPlanner configuration against the best asymptotically optimal planner at
    each budget (both named); the ratio of our best median at 1 s to the best rival's at the last budget, and
    whether it is at or below all of them; whether ours is the lowest median of all planners at the last budget;
    and whether the configuration best at 1 s has solved at least as many runs by then as RRTConnect. None if the
    database lacks LocalPursuitPlanner or every rival."""
    budgets = [b for b in HEADLINE_BUDGETS if all(b <= limit + 1e-9 for limit in limits.values())]
    shortest_run = min(limits.values(), default=0.0)
    if budgets and shortest_run > budgets[-1] + 1e-9:
        budgets.append(shortest_run)  # the runs' whole budget (5 s on terrain) is the last one compared
    names = {p for planners in curves.values() for p in planners}
    if not any(is_ours(p) for p in names) or not names.intersection(COMPETITORS) or not budgets:
        return None
    last = budgets[-1]
    rows = []
    for problem in sorted(curves):
        planners = curves[problem]
        ours = [p for p in planners if is_ours(p)]
        if not ours or not any(p in planners for p in COMPETITORS):
            continue
        reference = reference_cost(planners, optima.get(problem))

        def best_of(candidates, b):
            ratios = {p: median_ratio(planners[p], b, reference) for p in candidates}
            best = min(ratios, key=ratios.get)
            return ratios[best], best

        rivals = [p for p in COMPETITORS if p in planners]
        cells = [best_of(ours, b) + best_of(rivals, b) for b in budgets]
        ours_1s, ours_1s_name = best_of(ours, 1.0)
        rival_last, _ = best_of(rivals, last)
        ours_last, _ = best_of(ours, last)
        others_last, _ = best_of([p for p in planners if not is_ours(p)], last)
        rrtc = planners.get("RRTConnect")
        aorrtc_last = median_ratio(planners["AORRTC"], last, reference) if "AORRTC" in planners else None
        rows.append({"problem": problem, "cells": cells, "ours_1s": ours_1s_name,
                     "aorrtc_ratio": ours_1s / aorrtc_last if aorrtc_last and aorrtc_last < math.inf
                     and ours_1s < math.inf else None,
                     "ratio": ours_1s / rival_last if rival_last < math.inf and ours_1s < math.inf else None,
                     "at_or_below": ours_1s <= rival_last, "lowest_at_last": ours_last <= others_last,
                     "solved_1s": (solved_at(planners[ours_1s_name], 1.0), len(planners[ours_1s_name]),
                                   solved_at(rrtc, 1.0) if rrtc else None, len(rrtc) if rrtc else None)})
    return {"budgets": budgets, "last": last, "rivals": [p for p in COMPETITORS if p in names], "rows": rows}


def shortest_paths(paths, dimensions=2):
    """{problem: {planner: (position length, states)}}: each planner's shortest final path, by the length of its
    first \dimensions coordinates ((x, y) on the planar spaces, (x, y, z) on SE(3))."""
    shortest = {}
    for problem, planners in paths.items():
        shortest[problem] = {}
        for planner, runs in planners.items():
            lengths = [(sum(math.dist(a[:dimensions], b[:dimensions]) for a, b in zip(states, states[1:])), states)
                       for states in runs]
            shortest[problem][planner] = min(lengths, key=lambda x: x[0])
    return shortest


def scaling(rows):
    """The input sizes, and per method {states: (seconds, final length / optimum)}."""
    by_method = collections.defaultdict(dict)
    for r in rows:
        by_method[r["method"]][int(r["states"])] = (float(r["seconds"]),
                                                    float(r["final_length"]) / float(r["optimum"]))
    return {"sizes": sorted({int(r["states"]) for r in rows}), "methods": dict(by_method),
            "optimum": float(rows[0]["optimum"])}


def terrain_trips(rows):
    """Per (problem, initial trail): ratio to the reference per trip, the last trip, trips to 1% and 0.5%."""
    by = collections.defaultdict(dict)
    for r in rows:
        by[(r["problem"], r["initial"])][int(r["trip"])] = float(r["length"]) / float(r["reference"])
    figures = {}
    for key, ratio in sorted(by.items()):
        to = lambda tol: next((k for k in sorted(ratio) if ratio[k] <= 1 + tol), None)
        figures[key] = {"ratio": ratio, "last": max(ratio), "to_1pct": to(0.01), "to_05pct": to(0.005)}
    return figures


def terrain_optimisers(rows, references):
    """Per (problem, method): median and max length / reference and the median time ratio to simplifyMax."""
    by = collections.defaultdict(list)
    for r in rows:
        by[(r["problem"], r["method"])].append(r)
    table = []
    for (problem, method), g in sorted(by.items()):
        base = {r["run"]: float(r["seconds"]) for r in by[(problem, "simplifyMax")]}
        ratio = [float(r["final_length"]) / references[problem] for r in g]
        table.append((problem, method, median(ratio), max(ratio),
                      median(float(r["seconds"]) / base[r["run"]] for r in g)))
    return table


def terrain_planners(curves, limits, optima):
    """Per problem and planner: median final cost / reference and median times to within 5% and 0.5%."""
    table = []
    for problem in sorted(curves):
        reference = reference_cost(curves[problem], optima.get(problem))
        for planner, runs in curves[problem].items():
            reach = lambda tol: median(next((t for t, c in run if c <= (1 + tol) * reference), math.inf)
                                       for run in runs)
            table.append((problem, planner, median(final_cost(run) / reference for run in runs), reach(0.05),
                          reach(0.005), len(runs), limits[problem]))
    return table


def terrain_distance(benchmarks, default_pieces="16"):
    """Google Benchmark rows (pieces per feature, chart distance, time / the default's, max relative error)."""
    parse = lambda b: dict(kv.split(":") for kv in b["name"].split("/")[1:])
    default = {parse(b)["chart_distance"]: b["real_time"] for b in benchmarks
               if parse(b)["pieces_per_feature"] == default_pieces}
    return [(parse(b)["pieces_per_feature"], parse(b)["chart_distance"],
             b["real_time"] / default[parse(b)["chart_distance"]], b["max_rel_error"]) for b in benchmarks]


def formation_trips(trails):
    """Per trip: the newest trail / optimum of unicycles and holonomic robots, the path-level LocalPursuit, the
    unicycles' minimum separation; the collisions per kinematics and the optimum."""
    by = collections.defaultdict(dict)
    for r in trails:
        by[r["kinematics"]][int(r["trip"])] = r  # the last (newest) trail of each trip
    optimum = float(trails[0]["optimum"])
    table = []
    for trip in sorted(by["unicycle"]):
        u, h = by["unicycle"][trip], by["holonomic"].get(trip)
        table.append((trip, float(u["length"]) / optimum, float(h["length"]) / optimum if h else None,
                      float(h["path_level"]) / optimum if h else None, float(u["min_separation"])))
    return {"rows": table, "optimum": optimum, "collisions": {r["kinematics"]: r["collisions"] for r in trails}}


def formation_obstacles(rows):
    """Per kinematics: newest trail / reference per trip, steps out of sight, collisions."""
    figures = {}
    for kinematics in ("holonomic", "unicycle"):
        g = [r for r in rows if r["kinematics"] == kinematics]
        figures[kinematics] = ([float(r["newest_trail"]) / float(r["reference"]) for r in g],
                               sum(int(r["lost_sight_steps"]) for r in g), g[0]["collisions"] if g else None)
    return figures


STRESS_COUNTS = ("runs", "longer", "invalid", "endpoint_changed", "crashed", "exceptions", "rejected_input",
                 "invalid_unsound_check", "invalid_inputs")
STRESS_OPTIONAL_COUNTS = ("fails_own_check", "invalid_unsound_check_simplifymax")


def stress_totals(rows):
    """The sum of every count column and of the optimiser time."""
    totals = {k: sum(int(r[k]) for r in rows) for k in STRESS_COUNTS}
    for optional in STRESS_OPTIONAL_COUNTS:  # columns that files written before them lack
        if rows and all(optional in r for r in rows):
            totals[optional] = sum(int(r[optional]) for r in rows)
    totals["seconds"] = sum(float(r["seconds"]) for r in rows)
    return totals


def deadlines(rows):
    """Per environment and entry point: runs, the p50, p99 and largest overshoot past the budget [ms], the most by
    which a run exceeded its budget plus its longest motion check, and how many runs returned a usable result."""
    groups = collections.defaultdict(list)
    for r in rows:
        groups[(r["environment"], r["entry_point"])].append(r)
    table = []
    for (environment, entry), g in groups.items():
        overshoot = np.array([float(r["overshoot_ms"]) for r in g])
        beyond = [float(r["overshoot_ms"]) - float(r["longest_check_ms"]) for r in g]
        table.append({"environment": environment, "entry_point": entry, "runs": len(g),
                      "p50": float(np.percentile(overshoot, 50)), "p99": float(np.percentile(overshoot, 99)),
                      "max": float(overshoot.max()), "beyond_check": max(beyond),
                      "usable": sum(int(r["valid"]) for r in g)})
    return table


def throughput(rows):
    """Per environment: optimisations per second at 1 and 2 threads, their ratio, and whether every output on 2
    threads matched its single-thread one."""
    by_env = collections.defaultdict(dict)
    for r in rows:
        by_env[r["environment"]][int(r["threads"])] = r
    table = []
    for environment, runs in by_env.items():
        one, two = float(runs[1]["per_second"]), float(runs[2]["per_second"])
        table.append({"environment": environment, "one": one, "two": two, "ratio": two / one,
                      "matching": int(runs[2]["matching_outputs"]), "optimizations": int(runs[2]["optimizations"])})
    return table



def arm_comparison(rows):
    """Per scene, motion check and method, over the problems every method ran on: the median joint-space length and
    time, the median per-problem ratios to simplifyMax's length and time, the median motion checks and microseconds
    per motion check, the outputs the independent re-check finds colliding, and those failing their own check or the
    certified check at half the margin."""
    groups = collections.defaultdict(list)
    for r in rows:
        groups[(r["scene"], r["check"], r["method"])].append(r)
    keys = list(dict.fromkeys((r["scene"], r["check"]) for r in rows))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    table = []
    for scene, check in keys:
        base = {r["problem"]: r for r in groups[(scene, check, "simplifyMax")]}
        for m in methods:
            g = [r for r in groups[(scene, check, m)] if r["problem"] in base]
            if not g:
                continue
            table.append({
                "scene": scene, "check": check, "method": m, "count": len(g),
                "length": median(float(r["length"]) for r in g),
                "length_ratio": median(float(r["length"]) / float(base[r["problem"]]["length"]) for r in g),
                "shorter": sum(float(r["length"]) < float(base[r["problem"]]["length"]) for r in g),
                "seconds": median(float(r["seconds"]) for r in g),
                "time_ratio": median(float(r["seconds"]) / float(base[r["problem"]]["seconds"]) for r in g),
                "checks": median(int(r["motion_checks"]) for r in g),
                "us_per_check": median(1e6 * float(r["seconds"]) / max(1, int(r["motion_checks"])) for r in g),
                "colliding": sum(int(r["reference_colliding_samples"]) > 0 for r in g),
                "own_check": sum(int(r["own_check"]) for r in g),
                "half_margin": sum(int(r["certified_half_margin"]) for r in g),
            })
    return table


def arm_checks(benchmarks):
    """Google Benchmark's rows of ompl_ext_arm_checks: {scene: {benchmark: microseconds}}, and the valid fraction of
    the states isValid was timed on."""
    table = collections.defaultdict(dict)
    for b in benchmarks:
        if b.get("run_type", "iteration") != "iteration":
            continue
        kind, _, scene = b["name"].partition("/")
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
        table[scene or "all"][kind] = b["real_time"] * scale
        if "valid_fraction" in b:
            table[scene]["valid_fraction"] = b["valid_fraction"]
    return dict(table)
