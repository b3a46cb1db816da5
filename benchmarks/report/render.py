"""Step 3 of the report: markdown and PNG plots from computed figures and the programs' own settings. The prose
states a setting only by reading it from what the program wrote (load.settings)."""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def fmt(value, spec=".4f"):
    """A number, or '–' for an infinite or missing one."""
    return format(value, spec) if value is not None and value < math.inf else "–"


def describe(values):
    return " / ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in values) if values else "unknown"


def fraction_of(value, symbol):
    """\value times \symbol: 0.02, 'Δ' → 'Δ/50' when the reciprocal is a whole number, else '0.3·Δ'."""
    inverse = 1.0 / value
    return f"{symbol}/{inverse:.0f}" if abs(inverse - round(inverse)) < 1e-9 else f"{value:g}·{symbol}"


def save(fig, results, name, dpi=110):
    fig.tight_layout()
    fig.savefig(os.path.join(results, name), dpi=dpi)
    plt.close(fig)


# The paper's experiments.

PAPER_TITLES = {"paper_r2": "R² (§3)", "paper_s2": "S² (§4)"}
PAPER_CLAIMS = {"paper_r2": "paths that \"approached a straight line\" (Fig. 6, no lengths given)",
                "paper_s2": "a path that \"practically becomes a great circle\" (Fig. 7, no lengths given)"}


def paper(out, results, figures, settings, paths):
    shuttling = [p for p in figures if settings.get(p, {}).get("shuttle")]
    out.append("## The paper's experiments\n")
    out.append(f"Local pursuit from the paper's initial paths with its separations, step ε = "
               f"{fraction_of(settings['step_fraction'], 'Δ')} (a near-continuous pursuit). "
               f"Shuttling (even trips drive back): {', '.join(shuttling) or 'none'}; the others are successive "
               "vehicles, no shuttling. Lengths L_k after trip k, ratio to the optimum.\n")
    for name, f in figures.items():
        title = f"{PAPER_TITLES.get(name, name)}, Δ = {f['separation']:g}, optimum {f['optimum']:.6f}"
        out.append(f"### {title}\n")
        out.append("| trip | L_k | L_k / optimum | states |")
        out.append("|---:|---:|---:|---:|")
        for trip, length, ratio, states in f["first"]:
            out.append(f"| {trip} | {length:.6f} | {ratio:.6f} | {states} |")
        trip, length, ratio = f["last"]
        out.append("")
        out.append(f"After {trip} trips: L = {length:.6f} (ratio {ratio:.6f}). Trips to within 1% of the optimum: "
                   f"{f['within_1pct']}; within 0.1%: {f['within_01pct']}.\n")
        if f["excess_after_7"] is not None and name in PAPER_CLAIMS:
            out.append(f"Against the paper: it reports {PAPER_CLAIMS[name]} after 7 trips; here trip 7 is still "
                       f"{100 * f['excess_after_7']:.1f}% above the optimum, and reaching 1% takes "
                       f"{f['within_1pct']} trips. The shape agrees (monotone, smooth straightening); the paper's "
                       "\"seven\" is not reproduced quantitatively at its separation.\n")
        out.append(f"![{name}]({name}.png)\n")
        plot_paper(results, name, title, f, paths.get(name, {}))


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


def plot_paper(results, name, title, figures, paths):
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8))
    trips = sorted(paths)
    shades = plt.cm.Blues(np.linspace(0.35, 1.0, len(trips)))
    if trips and name == "paper_s2":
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
    k, excess = zip(*figures["excess"])
    bx.semilogy(k, excess, "o-", ms=3)
    bx.axhline(1e-3, color="0.5", ls="--", lw=0.8)
    bx.set_xlabel("trip k")
    bx.set_ylabel("L_k / optimum − 1")
    bx.set_title("excess length per trip")
    fig.suptitle(title)
    save(fig, results, f"{name}.png")


# Optimiser comparisons.

def open_space_comparison(out, figures, settings):
    out.append("## Optimiser comparison v1 (obstacle-free)\n")
    out.append(f"{figures['runs']} raw {settings['raw_planner']} paths per problem; every optimiser gets copies of "
               "the same paths. Length ratio = final length / optimum (the geodesic; for Dubins the exact Dubins "
               f"distance). Time = median wall time of {settings['repeats']:g} repetitions per path, each started "
               "with the caches of ompl_ext's spaces and validators emptied (Dubins curves, terrain geodesics, "
               "contact distances), so that no run reuses what the one before it computed; 'time / "
               "simplifyMax' is the median over paths of the per-path ratio. 'input check' is the share of "
               "LocalPursuit's time spent validating its input up front, which PathSimplifier does not do: its "
               "states (its motions are checked where the run relies on one, and those checks count in the time). "
               "`LocalPursuit(fixed)` runs the paper's regime, a fixed separation Δ = "
               f"{fraction_of(settings['fixed_separation_fraction'], 'L₀')} with ε = "
               f"{fraction_of(settings['fixed_step_fraction'], 'Δ')}.\n")
    out.append("| problem | method | median ratio | max ratio | valid | median time [µs] | time / simplifyMax "
               "| input check |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|")
    for r in figures["rows"]:
        share = r["input_check_share"]
        out.append(f"| {r['problem']} | {r['method']} | {r['median_ratio']:.6f} | {r['max_ratio']:.6f} | "
                   f"{r['valid']}/{r['count']} | {1e6 * r['median_seconds']:.1f} | {r['time_ratio']:.2f} | "
                   f"{'–' if share is None else f'{100 * share:.0f}%'} |")
    out.append("")


def spaces_comparison(out, figures, settings):
    out.append("## Optimiser comparison on spaces a user brings\n")
    out.append(f"{figures['runs']} raw {settings['raw_planner']} paths per problem, set up as an OMPL user would: "
               "their own state validity checker (a point, or a disc robot with an arm, kept "
               f"{settings['user_space_margin']:g} from ball obstacles) and OMPL's DiscreteMotionValidator at steps of "
               f"{settings['user_space_check_step']:g}. r3_balls and r7_balls are R³ and R⁷ "
               "(RealVectorStateSpace) among 12 balls; r2_so2_r_arm is a CompoundStateSpace R² × SO(2) × R (position, "
               "arm angle, arm extension). Each problem's direct start–goal motion is blocked. Ratios are to "
               "simplifyMax on the same path (median over paths); time = median wall time of "
               f"{settings['repeats']:g} repetitions. 'valid' counts paths that pass the problem's own check, "
               "'independent' those that pass exact geometry at margin 0 (closed-form segment–ball distances on R^n, "
               "16 samples per check step on the compound space).\n")
    out.append("| problem | method | length / simplifyMax | shorter | valid | independent | median time [µs] "
               "| time / simplifyMax | checks / output motion |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in figures["rows"]:
        out.append(f"| {r['problem']} | {r['method']} | {r['length_ratio']:.4f} | {r['shorter']}/{r['count']} | "
                   f"{r['valid']}/{r['count']} | {r['valid_independent']}/{r['count']} | "
                   f"{1e6 * r['median_seconds']:.1f} | {r['time_ratio']:.2f} | {r['checks_per_motion']:.1f} |")
    out.append("")


def user_checker_comparison(out, figures, settings):
    out.append("## On the user's own checker\n")
    out.append("Problems set up as OMPL's own tests and demos set them up: their own state validity checker, OMPL's "
               "DiscreteMotionValidator at their resolution, no margin. circles: a point among OMPL's 70 test circles "
               "(resolution 0.002, as its path-simplifier test); balls_r3/r7: a point among 12 balls in [0, 10]^n "
               "(steps of 0.2); chain10/20: OMPL's KinematicChain demo (workspace distance, per-joint interpolation, "
               "its narrow horn); hypercube6/8: OMPL's Hypercube demo (valid within 0.1 of a path of edges, "
               "resolution 0.001); arm_r2_so2_r: the compound R² × SO(2) × R disc robot with an arm among 12 discs "
               "of the spaces comparison, here with no margin. "
               f"Up to {settings['runs']:g} raw RRTConnect paths per problem (at most "
               f"{settings['raw_planning_seconds']:g} s each, {settings['hard_raw_planning_seconds']:g} s on "
               "chain20 and hypercube8; problems where it found none in time have "
               "fewer rows or none), every method on the same paths. Each output is re-checked by code that shares "
               "nothing with the checker: closed-form segment distances among circles and balls, exact clipping "
               "against the hypercube's valid boxes (a penetration below 1e-12, the rounding where two boxes meet, "
               "is not counted), and on the chain and the arm each motion at "
               f"{settings['dense_factor']:g} times the check's samples (the arm by exact disc and arm distances). "
               "'cuts' counts outputs that leave "
               "the valid set anywhere, and in brackets how many of those had a raw input that cuts too (the "
               "re-check applied to the input; a motion kept from it can carry its cut); 'deepest' is the largest "
               "penetration (chain: the largest fraction of dense "
               "samples that are invalid; arm: the deepest sample). rope is this project's rope shortcutting, "
               "after OMPL 1.7's "
               f"ropeShortcutPath, at steps of {settings['rope_step_fraction']:g} of the input's length. "
               "The discrete check is not sound: no method here is guaranteed free of cuts. 'LocalPursuit "
               "(ClearanceMotionValidator)' runs on the same checker behind this library's ClearanceMotionValidator "
               "(installed in one line where the checker's clearance is exact: circles and balls), which is sound.\n")
    out.append("| problem | method | cuts | deepest | length / simplifyMax | time / simplifyMax | median time [µs] "
               "| motion checks | pass check() |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in figures["rows"]:
        out.append(f"| {r['problem']} | {r['method']} | {r['cuts']}/{r['count']} ({r['inherited']}) | "
                   f"{r['deepest']:.2g} | "
                   f"{r['length_ratio']:.4f} | {r['time_ratio']:.2f} | {1e6 * r['median_seconds']:.0f} | "
                   f"{r['checks']:.0f} | {r['check']}/{r['count']} |")
    out.append("")
    if figures["given"]:
        out.append("OMPL's own two test paths on the circles (some of their states lie outside the circles' bounding "
                   "box, which the checker accepts):\n")
        out.append("| path | method | length in | length out | cuts | pass check() |")
        out.append("|---|---|---:|---:|---:|---:|")
        for r in figures["given"]:
            out.append(f"| {r['input']} | {r['method']} | {r['initial']:.4f} | {r['final']:.4f} | {r['cuts']} | "
                       f"{r['check']} |")
        out.append("")


def obstacle_comparison(out, results, figures, settings_by_file, cost, optimal=None):
    """\settings_by_file: {CSV name: what the run that wrote it ran with}; \\cost and \\optimal: the clearance-cost
    and optimal-class tables with their settings, or None."""
    distinct = lambda key: describe(sorted({s[key] for s in settings_by_file.values()}, key=str))
    limits = ", ".join(f"{s['time']:g} s in {f}" for f, s in settings_by_file.items())
    out.append("## Optimiser comparison among obstacles\n")
    out.append(f"Up to {figures['runs']} raw {distinct('raw_planner')} paths per environment (environments/*.yaml; "
               "fewer where the row says so) and motion check; every optimiser gets copies of the same paths and "
               f"runs under the environment's own motion check ('check') or the one the run sets for all, at most "
               f"{limits} per optimisation, each started with the caches of ompl_ext's spaces and validators emptied. "
               "Every output is then re-checked under the strictest check the problem "
               "has ('strict': exact segment tests for point and disc robots among primitives, else certified: the "
               "endpoint-clearance bisection rule at the margin δ), because discrete checks let paths clip corners. "
               "Reference = the exact optimum where known (boxes_r2: visibility graph), else the best known: the "
               "shortest output of any method that passes the strict check. The reference is the global optimum; a "
               "raw path in another homotopy class cannot reach it, so ratios above 1 mix homotopy class and "
               "optimiser quality. 'time / simplifyMax' is the median over paths of the per-path ratio; 'checks' the "
               "median number of motion checks per optimisation, which dominate the time, and 'checks / motion' "
               "that number over the output's motions (what validating the output once costs). 'valid (fine)' is "
               "an independent re-check: FCL collision of solid primitives (closed-form angles on S²) at "
               f"{distinct('fine_samples_per_step')} samples per resolution step, sharing no code with the "
               "validators. 'strict at δ/2' is the strict check at half the margin: what a discrete check at δ must at "
               "least keep. 'to sMax length' is when LocalPursuit's anytime iterates first reached simplifyMax's "
               "length on the same path (median over the paths where it did). δ is the clearance margin.\n")
    out.append("| problem [check] | δ | strict | method | median length / ref | max | valid (check) | valid (strict) "
               "| valid (strict at δ/2) | valid (fine) | median time [ms] | time / simplifyMax | to sMax length [ms] "
               "| median checks | checks / motion |")
    out.append("|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in figures["rows"]:
        n = r["count"]
        to_smax = (f"{1e3 * r['to_simplifymax'][0]:.2f} ({r['to_simplifymax'][1]}/{n})"
                   if r["to_simplifymax"] else "–")
        out.append(f"| {r['problem']} | {r['clearance']} | {r['strict']} | {r['method']} | "
                   f"{r['median_ratio']:.4f} | {r['max_ratio']:.4f} | {r['valid']}/{n} | {r['valid_strict']}/{n} | "
                   + (f"{r['valid_strict_half']}/{n}" if r["valid_strict_half"] is not None else "–") + " | "
                   f"{r['valid_fine']}/{n} | {1e3 * r['median_seconds']:.2f} | {r['time_ratio']:.2f} | {to_smax} | "
                   f"{r['median_checks']:.0f} | {r['checks_per_motion']:.1f} |")
    out.append("")
    out.append("References: " + ", ".join(f"{p} {v:.4f} ({kind})" for p, (v, kind) in figures["references"].items())
               + ".\n")
    if cost is not None:
        table, cost_settings = cost
        out.append("What the margin costs in length: the shortest path among the inflated obstacles (visibility "
                   "graph of outlines pushed out by δ with "
                   f"{cost_settings['inflated_arc_segments']:g} tangent segments per corner arc) against δ = 0.\n")
        out.append("| problem | δ | optimum | / optimum at δ = 0 |")
        out.append("|---|---:|---:|---:|")
        for problem, clearance, optimum, relative in table:
            out.append(f"| {problem} | {clearance} | {optimum:.6f} | {relative:.5f} |")
        out.append("")
    if optimal is not None:
        optimal_class(out, *optimal)
    out.append("![obstacle comparison](obstacle_comparison.png)\n")
    problems, methods = figures["problems"], figures["methods"]
    fig, axes = plt.subplots(1, len(problems), figsize=(2.3 * len(problems), 3.6), squeeze=False)
    for ax, p in zip(axes[0], problems):
        ax.boxplot([figures["ratios"][(p, m)] for m in methods],
                   labels=[m.replace("LocalPursuit", "LP").replace("simplifyMax", "sMax") for m in methods])
        ax.set_title(p, fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0][0].set_ylabel("final length / reference")
    save(fig, results, "obstacle_comparison.png")


def optimal_class(out, figures, settings):
    """From the optimal homotopy class: how close to the optimum each method ends."""
    sizes = settings["box_sizes"]
    worlds = figures["rows"][0]["worlds"]
    out.append(f"From the optimal homotopy class ({settings['program']}): on {worlds} box worlds, the file's own "
               f"and random ones with {settings['boxes_per_world']:g} boxes of sides {sizes[0]:g} to "
               f"{sizes[1]:g}, at δ = {figures['clearance']}, a path in the optimal class (the visibility-graph path "
               f"around the obstacles inflated by a further {settings['loose_inflation']:g}, each segment split at a "
               f"point moved up to {settings['sideways_shift']:g} sideways) is shortened under the "
               f"{figures['check']} check. Optimum: the visibility-graph path at δ, an upper bound on the true "
               f"optimum within 10⁻⁵ relative. LocalPursuit runs with its defaults, LocalPursuit(tight) with "
               f"relative_tolerance {settings['tight_relative_tolerance']:g} and search_resolution "
               f"{settings['tight_search_resolution']:g}. 'valid (fine)': the independent re-check "
               f"at {settings['fine_samples_per_step']:g} samples per resolution step.\n")
    out.append(f"| method | within {100 * figures['tolerance']:g}% of the optimum | median length / optimum | max | "
               "valid (check) | valid (fine) | median time [ms] | time / simplifyMax |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in figures["rows"]:
        n = r["worlds"]
        out.append(f"| {r['method']} | {r['within']}/{n} | {r['median_ratio']:.6f} | {r['max_ratio']:.6f} | "
                   f"{r['valid']}/{n} | {r['valid_fine']}/{n} | {1e3 * r['median_seconds']:.2f} | "
                   f"{r['time_ratio']:.2f} |")
    out.append("")


# Planners at equal time.

def short_name(planner):
    return (planner.replace("LocalPursuitPlanner", "LPP").replace("InformedRRTstar", "IRRT*")
            .replace("RRTstar", "RRT*").replace("RRTConnect", "RRTC"))


def planners(out, results, tables, head, db_settings, db_name, pictures, title, prefix):
    """\title: the section's heading; \prefix: of its plots' file names."""
    out.append(f"## {title}\n")
    out.append("`ompl_ext_benchmark` runs every planner in its own process per run under `ompl::tools::Benchmark` "
               f"(`--jobs {describe(db_settings.get('jobs'))}` runs at a time), "
               "all under the same motion check and clearance per problem (checks: "
               f"{describe(db_settings.get('motion_check'))}; δ: {describe(db_settings.get('clearance'))}), "
               "so no "
               "planner gains by clipping corners; `ompl_benchmark_statistics` turns the logs into "
               f"`{db_name}` (opens in Planner Arena). Cost at budget t = the best cost the planner had "
               "reported by t (its 'best cost' progress property, sampled every "
               f"{describe(db_settings.get('progress_interval'))} s; RRTConnect: its solution "
               "after OMPL's default simplification, when that was ready). Reference = the environment's exact "
               "optimum where known, else the best cost any planner reached. Entries: median cost / reference over "
               "runs (unsolved runs count as infinite), and the share of runs solved by t. "
               "`LocalPursuitPlanner` runs with its defaults (docs/planner.md); "
               "`LocalPursuitPlanner_X` is seeded by planner X (fresh RRTConnect paths, or an asymptotically optimal "
               "planner's improving solutions, that planner resumed in slices); `LocalPursuitPlanner_simplify` is "
               "RRTConnect + simplifyMax + pursuit.\n")
    if head is not None:
        headline(out, head)
    fig, axes = plt.subplots(1, len(tables), figsize=(3.0 * len(tables), 3.4), squeeze=False)
    for ax, (problem, t) in zip(axes[0], tables.items()):
        out.append(f"### {problem} (reference {t['reference']:.4f}, {t['runs']} runs, {t['limit']:g} s per run)\n")
        out.append("| planner | " + " | ".join(f"t = {b:g} s" for b in t["budgets"]) + " |")
        out.append("|---|" + "---:|" * len(t["budgets"]))
        for row in t["rows"]:
            cells = [f"{fmt(median)} ({solved}/{runs})" for median, solved, runs in row["cells"]]
            out.append(f"| {row['planner']} | " + " | ".join(cells) + " |")
            finite = lambda curve: np.where(np.isfinite(curve), curve, np.nan)
            ax.plot(t["grid"], finite(row["median_curve"]), label=row["planner"], lw=1.2)
            ax.fill_between(t["grid"], finite(row["low_curve"]), finite(row["high_curve"]), alpha=0.15)
        out.append("")
        ax.set_title(problem, fontsize=8)
        ax.set_xscale("log")
        ax.set_xlim(0.01, t["limit"])
        ax.set_xlabel("time [s] (log)", fontsize=8)
        ax.set_ylim(0.99, 1.4)
        ax.tick_params(labelsize=7)
    axes[0][0].set_ylabel("best cost / reference (median, quartiles)", fontsize=8)
    axes[0][-1].legend(fontsize=6)
    save(fig, results, f"{prefix}_cost_vs_time.png")
    out.append(f"![cost vs time]({prefix}_cost_vs_time.png)\n")
    success_and_final(out, results, tables, prefix)
    if pictures:
        out.append("Each planner's shortest final path, drawn over the obstacles (position only; lengths in the "
                   "legend are of the position, not the space's cost):\n")
        out.append(" ".join(f"![{n}]({n})" for n in pictures) + "\n")
    out.append("Time to reach within 1% of the reference (median over runs; runs that never get there count as "
               "infinite):\n")
    out.append("| problem | planner | median time [s] | runs within 1% |")
    out.append("|---|---|---:|---:|")
    for problem, t in tables.items():
        for row in t["rows"]:
            median, count, total = row["to_1pct"]
            out.append(f"| {problem} | {row['planner']} | {fmt(median, '.2f')} | {count}/{total} |")
    out.append("")


def headline(out, head):
    budgets, last = head["budgets"], head["last"]
    out.append("Headline: median cost / reference of the best LocalPursuitPlanner configuration in the database "
               "(LPP*) and of the best of the asymptotically optimal planners (" + ", ".join(head["rivals"]) +
               ") at each budget (each named); the ratio "
               f"of LPP*'s median at 1 s to the best of them at {last:g} s; whether LPP* at 1 s is at or below every "
               f"one of them at {last:g} s; whether LPP* is the lowest median of all planners at {last:g} s; and the "
               "runs solved by 1 s of the configuration best at 1 s, against RRTConnect's.\n")
    aorrtc = any(row.get("aorrtc_ratio") is not None for row in head["rows"])
    out.append("| problem | " + " | ".join(f"LPP* {b:g} s | best other {b:g} s" for b in budgets) +
               f" | LPP* 1 s / best other {last:g} s |" + (f" LPP* 1 s / AORRTC {last:g} s |" if aorrtc else "") +
               f" LPP* 1 s <= all at {last:g} s | lowest at {last:g} s | solved by 1 s: LPP* / RRTC |")
    out.append("|---|" + "---:|---:|" * len(budgets) + "---:|" + ("---:|" if aorrtc else "") + "---|---|---|")
    for row in head["rows"]:
        cells = []
        for ours, ours_name, best, name in row["cells"]:
            cells += [f"{fmt(ours)} ({short_name(ours_name)})", f"{fmt(best)} ({name})"]
        cells.append(fmt(row["ratio"]))
        if aorrtc:
            cells.append(fmt(row.get("aorrtc_ratio")))
        cells.append("yes" if row["at_or_below"] else "no")
        cells.append("yes" if row["lowest_at_last"] else "no")
        solved, runs, rrtc_solved, rrtc_runs = row["solved_1s"]
        cells.append(f"{solved}/{runs} / " + (f"{rrtc_solved}/{rrtc_runs}" if rrtc_runs else "–"))
        out.append(f"| {row['problem']} | " + " | ".join(cells) + " |")
    out.append("")


def success_and_final(out, results, tables, prefix):
    fig, axes = plt.subplots(2, len(tables), figsize=(3.0 * len(tables), 6.4), squeeze=False)
    for column, (problem, t) in enumerate(tables.items()):
        grid = np.linspace(0.0, t["limit"], 101)
        for row in t["rows"]:
            axes[0][column].plot(grid, row["solved_curve"], label=row["planner"], lw=1.2)
        axes[0][column].set_title(problem, fontsize=8)
        axes[0][column].set_ylim(-0.05, 1.05)
        axes[0][column].tick_params(labelsize=7)
        data = [[c for c in row["finals"] if c < math.inf] or [math.nan] for row in t["rows"]]
        axes[1][column].boxplot(data, labels=[short_name(row["planner"]) for row in t["rows"]], showfliers=False)
        axes[1][column].tick_params(labelsize=6, axis="x", rotation=60)
        axes[1][column].tick_params(labelsize=7, axis="y")
    axes[0][0].set_ylabel("share of runs solved", fontsize=8)
    axes[1][0].set_ylabel("final cost / reference", fontsize=8)
    axes[0][-1].legend(fontsize=6)
    save(fig, results, f"{prefix}_success_and_final.png")
    out.append(f"![success rate vs time (top), final cost / reference (bottom)]({prefix}_success_and_final.png)\n")


def path_picture(results, problem, env, shortest):
    """planners_paths_PROBLEM.png: each planner's shortest final path over the obstacles; returns its name."""
    from matplotlib.patches import Circle, Polygon, Rectangle
    from matplotlib.transforms import Affine2D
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
    for planner, (length, states) in sorted(shortest.items()):
        ax.plot([s[0] for s in states], [s[1] for s in states], lw=1.2, label=f"{planner} ({length:.2f})")
    low, high = env["space"]["bounds"]["low"], env["space"]["bounds"]["high"]
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_aspect("equal")
    ax.set_title(f"{problem}: shortest final path of each planner (x, y)", fontsize=8)
    ax.legend(fontsize=6, loc="best")
    name = f"planners_paths_{problem}.png"
    save(fig, results, name, dpi=100)
    return name


def cuboid_faces(center, size, yaw):
    """The six faces of a box (centre, side lengths, rotation about z) as lists of 3D corners."""
    c, s = math.cos(yaw), math.sin(yaw)
    corner = lambda i: [center[0] + c * size[0] * (i[0] - 0.5) - s * size[1] * (i[1] - 0.5),
                        center[1] + s * size[0] * (i[0] - 0.5) + c * size[1] * (i[1] - 0.5),
                        center[2] + size[2] * (i[2] - 0.5)]
    faces = []
    for axis in range(3):
        for side in (0, 1):
            square = [(0, 0), (1, 0), (1, 1), (0, 1)]
            face = []
            for a, b in square:
                index = [a, b]
                index.insert(axis, side)
                face.append(corner(index))
            faces.append(face)
    return faces


def spatial_path_picture(results, problem, env, shortest):
    """planners_paths_PROBLEM.png for an SE(3) world: an oblique 3D view of its boxes and spheres (meshes are not
    drawn) with each planner's shortest final path (the robot's origin); returns its name."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    fig = plt.figure(figsize=(6.0, 5.0))
    ax = fig.add_subplot(projection="3d")
    faces = []
    for o in env.get("obstacles") or []:
        if o["type"] == "box":
            faces.extend(cuboid_faces(o["center"], o["size"], o.get("yaw", 0.0)))
        elif o["type"] == "sphere":
            u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 16), np.linspace(0, np.pi, 9))
            (cx, cy, cz), r = o["center"], o["radius"]
            ax.plot_surface(cx + r * np.cos(u) * np.sin(v), cy + r * np.sin(u) * np.sin(v), cz + r * np.cos(v),
                            color="0.6", alpha=0.5, linewidth=0)
    ax.add_collection3d(Poly3DCollection(faces, facecolor="0.7", edgecolor="0.4", linewidths=0.2, alpha=0.25))
    for planner, (length, states) in sorted(shortest.items()):
        ax.plot([s[0] for s in states], [s[1] for s in states], [s[2] for s in states], lw=1.2,
                label=f"{planner} ({length:.2f})")
    low, high = env["space"]["bounds"]["low"], env["space"]["bounds"]["high"]
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_zlim(low[2], high[2])
    ax.set_box_aspect([h - l for l, h in zip(low, high)])
    ax.view_init(elev=35, azim=-60)
    ax.tick_params(labelsize=6)
    ax.set_title(f"{problem}: shortest final path of each planner (x, y, z of the robot)", fontsize=8)
    ax.legend(fontsize=6, loc="upper left")
    name = f"planners_paths_{problem}.png"
    save(fig, results, name, dpi=100)
    return name


# Scaling, terrain, formation, stress, fuzzing.

def scaling(out, results, figures, settings):
    sizes = figures["sizes"]
    out.append("## Cost against input size\n")
    out.append("R² without obstacles, a zig-zag path of n states between paper_r2's ends (optimum "
               f"{figures['optimum']:.6f}). Median wall time in ms (one repetition at n ≥ "
               f"{settings['single_repetition_states']:g}); final length / optimum in brackets.\n")
    out.append("| method | " + " | ".join(f"n = {n}" for n in sizes) + " |")
    out.append("|---|" + "---:|" * len(sizes))
    for m, cells in figures["methods"].items():
        shown = {n: f"{1e3 * s:.3f} ({ratio:.4f})" for n, (s, ratio) in cells.items()}
        out.append(f"| {m} | " + " | ".join(shown.get(n, "–") for n in sizes) + " |")
    out.append("")
    out.append("![scaling](scaling.png)\n")
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for m, cells in figures["methods"].items():
        n = sorted(cells)
        ax.loglog(n, [cells[k][0] for k in n], "o-", ms=3, label=m)
    ax.loglog(sizes, [1e-7 * n for n in sizes], color="0.6", ls="--", lw=0.8, label="∝ n")
    ax.set_xlabel("states in the input path")
    ax.set_ylabel("seconds")
    ax.legend(fontsize=8)
    ax.set_title("optimiser time vs input size (R², no obstacles)")
    save(fig, results, "scaling.png")


def terrain_trips(out, results, trips, settings, paths, heights):
    out.append("## Uneven terrain\n")
    out.append("Height-field surfaces with their induced metric (`TerrainStateSpace`: distance = length of a discrete "
               "surface geodesic, interpolate follows it). References: terrain_corrugated (h = sin 3x) unrolls onto "
               "the plane, so its optimum is exact; the others use the refined 16-neighbour grid geodesic "
               "(`terrain::gridGeodesic`) that `ompl_ext_make_environments` wrote into the files, whose error on the "
               "corrugated surface is below 1e-4 (tests/terrain). No obstacles on terrain yet.\n")
    out.append("### The paper's scenario: robots learn the shortest path from a long trail\n")
    out.append(f"`ompl_ext_terrain`: local pursuit with a fixed separation Δ = {settings['separation']:g} m along the "
               f"surface and ε = {fraction_of(settings['step_fraction'], 'Δ')}, "
               f"{'shuttling' if settings.get('shuttle') else 'no shuttling'}, from the file's wandering exploration "
               "trail and from the chart-straight line (what odometry alone would drive; not a geodesic). L_k / "
               "reference after trip k:\n")
    out.append("| problem | initial trail | L0 | trip 1 | trip 5 | trip 10 | trip 20 | last | trips to 1% "
               "| trips to 0.5% |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (problem, initial), f in trips.items():
        cell = lambda k: f"{f['ratio'][k]:.4f}" if k in f["ratio"] else "–"
        shown = lambda v: v if v is not None else "–"
        out.append(f"| {problem} | {initial} | {cell(0)} | {cell(1)} | {cell(5)} | {cell(10)} | {cell(20)} | "
                   f"{cell(f['last'])} (trip {f['last']}) | {shown(f['to_1pct'])} | {shown(f['to_05pct'])} |")
    out.append("")
    problems = sorted({p for p, _ in trips})
    fig, axes = plt.subplots(1, len(problems), figsize=(3.4 * len(problems), 3.2), squeeze=False)
    for ax, problem in zip(axes[0], problems):
        for (p, initial), f in trips.items():
            if p == problem:
                k = sorted(f["ratio"])
                ax.semilogy(k, [f["ratio"][i] - 1 + 1e-6 for i in k], label=initial)
        ax.set_title(problem, fontsize=8)
        ax.set_xlabel("trip k", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0][0].set_ylabel("L_k / reference - 1", fontsize=8)
    axes[0][-1].legend(fontsize=7)
    save(fig, results, "terrain_iterations.png")
    out.append("![L_k per trip](terrain_iterations.png)\n")
    from matplotlib.colors import LightSource
    fig, axes = plt.subplots(2, len(problems), figsize=(3.6 * len(problems), 7.0), squeeze=False)
    for column, problem in enumerate(problems):
        shade = LightSource(azdeg=315, altdeg=45).shade(heights[problem], cmap=plt.cm.gist_earth, vert_exag=2,
                                                        blend_mode="soft")
        for row, initial in enumerate(("wandering", "chart_line")):
            ax = axes[row][column]
            ax.imshow(shade, origin="lower", extent=(0, 10, 0, 10))
            drawn = paths.get((problem, initial), {})
            for k, trip in enumerate(sorted(drawn)):
                xy = np.array(drawn[trip])
                ax.plot(xy[:, 0], xy[:, 1], color=plt.cm.Reds(0.3 + 0.7 * k / max(1, len(drawn) - 1)), lw=1.2,
                        label=f"trip {trip}")
            ax.set_title(f"{problem}, from the {initial.replace('_', ' ')}", fontsize=8)
            ax.tick_params(labelsize=6)
        axes[0][column].legend(fontsize=6, loc="lower right")
    save(fig, results, "terrain_paths.png")
    out.append("![trails over the shaded height maps (darker = later trip)](terrain_paths.png)\n")
    hills = trips.get(("terrain_hills", "wandering"))
    if hills and hills["ratio"][hills["last"]] > 1.01:
        out.append("From the wandering trail on terrain_hills the trail settles on a longer local geodesic "
                   f"({hills['ratio'][hills['last']]:.4f} of the reference): the trail's first swing passes the pit "
                   "on the other side, and local pursuit keeps a locally shortest path, as the paper says; from the "
                   "chart line it reaches the reference.\n")


def terrain_optimisers(out, table, settings):
    out.append("### Optimisers and planners on terrain\n")
    out.append(f"Optimisers on the same raw {settings['raw_planner']} paths (`ompl_ext_compare_obstacles`; every "
               "motion is a surface geodesic, checked discretely):\n")
    out.append("| problem | method | median length / ref | max | median time / simplifyMax |")
    out.append("|---|---|---:|---:|---:|")
    for problem, method, med, worst, rel in table:
        out.append(f"| {problem} | {method} | {med:.5f} | {worst:.5f} | {rel:.2f} |")
    out.append("")


def terrain_planners(out, table, db_name):
    out.append("Planners at equal time (`ompl_ext_benchmark`, `" + db_name + "`): median final cost / reference, and "
               "median time to get within 5% and 0.5% of it (runs that never do count as infinite):\n")
    out.append("| problem | planner | final / ref | time to 5% [s] | time to 0.5% [s] | runs |")
    out.append("|---|---|---:|---:|---:|---:|")
    for problem, planner, final, to5, to05, runs, limit in table:
        out.append(f"| {problem} | {planner} | {fmt(final, '.3f')} | {fmt(to5, '.3f')} | {fmt(to05, '.3f')} | "
                   f"{runs} ({limit:g} s) |")
    out.append("")


def terrain_distance(out, table, context):
    out.append("Cost of one `distance` (a geodesic solve; Google Benchmark `ompl_ext_terrain_distance`, on h = sin "
               "3x) against the discretisation, relative to the default "
               f"({context['default_pieces_per_feature']} pieces per feature length), and the largest error against "
               f"the exact length over {context['pairs']} pairs:\n")
    out.append("| pieces per feature | chart distance | time / default | max relative error |")
    out.append("|---:|---:|---:|---:|")
    for pieces, chart, relative, error in table:
        out.append(f"| {pieces} | {chart} | {relative:.2f} | {error:.1e} |")
    out.append("")


def formation(out, results, trips, points, sweep, settings):
    out.append("## The robot formation\n")
    out.append(f"`ompl_ext_formation` simulates the robots (`formation::FormationSimulator`, dt = "
               f"{settings['time_step']:g} s, unit speed): on paper_r2, {settings['robots']:g} robots depart "
               f"{settings['separation']:g} m apart and shuttle {settings['trips']:g} times between start and "
               "target; at the target the order reverses and the robot that arrived last leads back along its own "
               f"trail, so each trip lays {settings['robots'] - 1:g} new trails. Unicycles turn at most "
               f"{settings['unicycle_turn_rate']:g} rad/s toward the robot ahead; holonomic robots move along the "
               "straight line to it. 'path-level' is LocalPursuit with the same Δ and ε = dt, one iteration per "
               f"trail, in the robots' direction of travel. Trail / optimum ({trips['optimum']:.4f}):\n")
    out.append("| trip | unicycles (newest trail) | holonomic (newest trail) | path-level LocalPursuit | "
               "min separation (unicycles) [m] |")
    out.append("|---:|---:|---:|---:|---:|")
    for trip, unicycle, holonomic, path_level, separation in trips["rows"]:
        out.append(f"| {trip} | {unicycle:.4f} | {holonomic:.4f} | {path_level:.4f} | {separation:.3f} |"
                   if holonomic is not None else f"| {trip} | {unicycle:.4f} | | | |")
    out.append("")
    out.append(f"Trails that collide under the independent reference check (FCL, dense samples): unicycles "
               f"{trips['collisions'].get('unicycle')}, holonomic {trips['collisions'].get('holonomic')}. The paper "
               f"reports the trails approaching the straight line over 7 trips (its Fig. 6) without numbers.\n")
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    for ax, kinematics in zip(axes, ("unicycle", "holonomic")):
        count = len(points[kinematics])
        for t in sorted(points[kinematics]):
            xy = np.array(points[kinematics][t])
            ax.plot(xy[:, 0], xy[:, 1], color=plt.cm.Blues(0.25 + 0.75 * t / max(1, count - 1)),
                    lw=2.0 if t == 0 else 1.0, label="initial trail" if t == 0 else None)
        first = np.array(points[kinematics][0])
        ax.plot([first[0, 0], first[-1, 0]], [first[0, 1], first[-1, 1]], "k--", lw=0.8, label="optimum")
        ax.set_title(f"paper_r2: {count - 1} trails of {settings['robots']:g} {kinematics} robots over "
                     f"{settings['trips']:g} trips", fontsize=9)
        ax.set_aspect("equal")
        ax.legend(fontsize=7)
    save(fig, results, "formation_trips.png")
    out.append("![formation trails (darker = later)](formation_trips.png)\n")
    out.append("Animation of the unicycles: [formation.html](formation.html) (self-contained SVG, no network needed); "
               "trajectories: `formation_trajectories.csv`.\n")
    formation_sweep(out, results, sweep, settings)


def formation_sweep(out, results, sweep, settings):
    out.append("### The paper's open questions: Δ, N and non-holonomic following\n")
    out.append(f"Holonomic robots on paper_r2 from the paper's initial trail, {settings['sweep_trips']:g} trips at "
               "most: trips until the newest trail is within 1% of the optimum ('–': not within "
               f"{settings['sweep_trips']:g} trips), and its ratio after 7 trips. Larger Δ converges in fewer trips "
               "(each follower cuts more), more robots lay more trails per trip.\n")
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
    right.set_xlabel(f"ω_max [rad/s] ({settings['robots']:g} unicycles, Δ = {settings['separation']:g})")
    right.set_ylabel("trail / optimum after 7 trips")
    save(fig, results, "formation_sweep.png")
    out.append("![trips to 1% against Δ; cost of the turn rate](formation_sweep.png)\n")


def formation_obstacles(out, figures, problem, settings):
    trips = len(figures["holonomic"][0])
    out.append(f"Among obstacles ({problem}, exact checks, sensing range {settings['sensing_range']:g} m: a robot "
               "that cannot see the one ahead follows its trail): newest trail / optimum per trip.\n")
    out.append("| kinematics | " + " | ".join(f"trip {k}" for k in range(1, trips + 1)) +
               " | steps out of sight | colliding trails |")
    out.append("|---|" + "---:|" * (trips + 2))
    for kinematics, (ratios, lost, collisions) in figures.items():
        out.append(f"| {kinematics} | " + " | ".join(f"{r:.4f}" for r in ratios) + f" | {lost} | {collisions} |")
    out.append("")


def animation(results, trails, trajectories):
    """formation.html: the unicycles over their trails, animated with SVG <animate> (no script, no network)."""
    rows = [r for r in trajectories if r["kinematics"] == "unicycle"]
    robots = sorted({r["robot"] for r in rows})
    times = sorted({float(r["time"]) for r in rows})
    stride = max(1, len(times) // 1500)
    keep = set(times[::stride])
    duration = times[-1] / 4.0  # four times real speed
    sx = lambda x: 40 + (x + 1.0) * 100
    sy = lambda y: 40 + (3.0 - y) * 100
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="680" height="580" viewBox="0 0 680 580">',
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
    svg.append(f'<text x="20" y="570" font-family="sans-serif" font-size="13">paper_r2: {len(robots)} unicycles, '
               'trips at 4x real speed; trails darken as they shorten</text></svg>')
    with open(os.path.join(results, "formation.html"), "w") as f:
        f.write("<!DOCTYPE html><html><head><meta charset='utf-8'><title>ompl_ext formation</title></head><body>\n"
                + "\n".join(svg) + "\n</body></html>\n")


def stress(out, rows, totals, settings):
    out.append("## Reliability at scale (`ompl_ext_stress`)\n")
    out.append(f"{totals['runs']} randomised optimisations: random worlds (boxes, circles, polygons, caps, balls), "
               "random valid input paths (raw RRTConnect paths and random valid polylines, some densely "
               "interpolated), random Options in their documented ranges, and random termination conditions (none "
               f"within {settings['safety_seconds']:g} s, short time limits, and ones that fire after a number of "
               "polls, mid-iteration). Every output is re-checked independently of the optimiser's validator: FCL "
               f"solids at {settings['fine_samples_per_step']:g} samples per resolution step (planar, Dubins, "
               "Reeds-Shepp, S², terrain), closed-form segment–ball distances (R^n, SE(3)). 'invalid' counts outputs "
               "that fail it under a sound check (exact, certified, or discrete at the automatic resolution for a "
               "margin δ > 0); 'fails own check' those that fail `path.check()` on their own SpaceInformation. "
               "'invalid, unsound check' counts, under OMPL's discrete check with δ = 0 (which guarantees only its "
               "samples: a taut path may graze an obstacle between them) and on Reeds-Shepp, the outputs of inputs "
               "the independent check accepts that it rejects; beside it 'simplifyMax, unsound check', the same "
               "count for OMPL's simplifyMax on the same inputs, the baseline where no sound check exists, which "
               "pursuit may not exceed. 'of them, input invalid' counts the invalid outputs under a sound check "
               "whose input already failed the independent check; 'rejected input' the valid inputs the optimiser "
               "refused. The campaign fails on any count from 'longer' to 'rejected input' above 0, or where "
               "pursuit's unsound count exceeds simplifyMax's. 'not run': a file written before the column was "
               "counted.\n")
    out.append("| space | runs | longer | invalid | fails own check | endpoint changed | crashed | exceptions | "
               "rejected input | invalid, unsound check | simplifyMax, unsound check | of them, input invalid | "
               "optimiser time [s] |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        out.append(f"| {r['space']} | {r['runs']} | {r['longer']} | {r['invalid']} | "
                   f"{r.get('fails_own_check', 'not run')} | {r['endpoint_changed']} | "
                   f"{r['crashed']} | {r['exceptions']} | {r['rejected_input']} | {r['invalid_unsound_check']} | "
                   f"{r.get('invalid_unsound_check_simplifymax', 'not run')} | {r['invalid_inputs']} | "
                   f"{float(r['seconds']):.2f} |")
    from .compute import STRESS_COUNTS

    def total(key):
        return str(totals[key]) if key in totals else "not run"

    counts = [total(k) for k in STRESS_COUNTS]
    counts.insert(STRESS_COUNTS.index("invalid_unsound_check") + 1, total("invalid_unsound_check_simplifymax"))
    counts.insert(STRESS_COUNTS.index("invalid") + 1, total("fails_own_check"))
    out.append("| **all** | " + " | ".join(counts) + f" | {totals['seconds']:.2f} |")
    out.append("")


def fuzz(out, rows, settings):
    out.append("## Fuzzing (`scripts/fuzz.sh`)\n")
    limits = (f"a hang ({settings['hang_seconds']:g} s), memory above {settings['rss_limit_mb']:g} MB"
              if settings else "a hang, too much memory (the limits were not recorded with this run)")
    out.append("libFuzzer (clang 14, ASan + UBSan) on the readers of files users write, from corpora seeded with "
               f"`environments/`. A target fails on a crash, {limits}, or an error that does not name its file "
               "(environment files: file, line and key).\n")
    out.append("| target | seconds | executions | corpus | failed | commit |")
    out.append("|---|---:|---:|---:|---:|---|")
    for r in rows:
        out.append(f"| {r['target']} | {r['seconds']} | {r['executions']} | {r['corpus']} | "
                   f"{'yes' if r['failed'] == '1' else 'no'} | {r.get('commit') or 'not recorded'} |")
    out.append("")


def deadlines(out, table, settings):
    out.append("## Deadlines\n")
    out.append(f"Each optimiser entry point given {settings['runs']:g} time budgets per environment, drawn "
               f"log-uniformly from {settings['lowest_budget_ms']:g} to {settings['highest_budget_ms']:g} ms "
               "(ompl::base::timedPlannerTerminationCondition): LocalPursuit::optimize on one of "
               f"{settings['raw_paths']:g} raw RRTConnect paths in turn, LocalPursuitPlanner::solve from scratch, "
               "each with the caches of ompl_ext's spaces and validators emptied first. Overshoot = wall time minus "
               "budget. A motion check in progress is not interrupted (OMPL's MotionValidator cannot be), so a run "
               "can end up to one check past its budget: 'beyond its longest check' is the largest overshoot minus "
               "the longest single motion check of that run. 'usable': runs whose result is a valid path (the "
               "planner: a solution, or none found in time).\n")
    out.append("| environment | entry point | runs | p50 [ms] | p99 [ms] | max [ms] | beyond its longest check [ms] "
               "| usable |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|")
    for r in table:
        out.append(f"| {r['environment']} | {r['entry_point']} | {r['runs']} | {r['p50']:.3f} | {r['p99']:.3f} | "
                   f"{r['max']:.3f} | {r['beyond_check']:.3f} | {r['usable']}/{r['runs']} |")
    out.append("")


def throughput(out, table, settings):
    out.append("## Threads\n")
    out.append(f"{settings['optimizations']:g} optimisations per environment (LocalPursuit, default Options, on "
               f"{settings['raw_paths']:g} raw RRTConnect paths in turn) on 1 thread, then the same on 2 threads "
               "sharing one SpaceInformation and taking them from one counter, on a machine with "
               f"{settings['hardware_threads']:g} hardware threads. 'matching': outputs on 2 threads bit-identical "
               "to the single-thread output of their path.\n")
    out.append("| environment | per second, 1 thread | per second, 2 threads | ratio | matching |")
    out.append("|---|---:|---:|---:|---:|")
    for r in table:
        out.append(f"| {r['environment']} | {r['one']:.1f} | {r['two']:.1f} | {r['ratio']:.2f} | "
                   f"{r['matching']}/{r['optimizations']} |")
    out.append("")



def arm_comparison(out, table, settings, checks=None, context=None):
    """\\checks, \\context: ompl_ext_arm_checks' per-scene times (compute.arm_checks) and Google Benchmark's context,
    or None."""
    out.append("## Manipulators: MotionBenchMaker's Panda\n")
    out.append(f"The first {int(settings['problems'])} requests of each MotionBenchMaker scene bundled in "
               f"{settings['folder']} ({', '.join(settings['scenes'])}), for the 59-sphere Panda of VAMP's "
               "panda_spherized.urdf; problems whose start or goal the spheres put in collision are left out, as VAMP "
               f"leaves them out. One RRTConnect path per problem (at most {settings['time']:g} s) under each motion "
               "check, then every method on copies of it under the same check: 'certified' is "
               "CertifiedMotionValidator with the arm's sweep bound (sound), 'discrete' OMPL's DiscreteMotionValidator "
               "at 32 samples per unit of joint-space distance, VAMP's resolution (not sound). The validity checker "
               f"has a margin of {settings['margin']:g} m, lowered to half the start's or goal's clearance where that "
               "is smaller. rope is this project's rope shortcutting after OMPL 1.7's description, at steps of "
               f"{settings['rope_step_fraction']:g} of the input's length; simplifyMax+smoothBSpline is what VAMP's "
               "SHORTCUT+BSPLINE does. Length is the path's joint-space (L2) length; ratios are medians of "
               "per-problem ratios to simplifyMax on the same path. Every output is re-checked by "
               "reference/ArmReference (urdfdom, its own kinematics, FCL spheres against FCL boxes and cylinders), "
               f"which shares no code with the checker, at {settings['dense']:g} samples per unit of joint-space "
               "distance ('colliding': outputs with a colliding sample), and by the certified check at half the "
               "margin ('certified at δ/2'). 'pass own check' is PathGeometric::check() under the check the method ran "
               "with; 'µs per check' is the method's time divided by its motion checks.\n")
    out.append("| scene | check | method | problems | median length | length / simplifyMax | shorter | "
               "median time [ms] | time / simplifyMax | motion checks | µs per check | colliding | "
               "pass own check | certified at δ/2 |")
    out.append("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in table:
        out.append(f"| {r['scene']} | {r['check']} | {r['method']} | {r['count']} | {r['length']:.3f} | "
                   f"{r['length_ratio']:.4f} | {r['shorter']}/{r['count']} | {1e3 * r['seconds']:.2f} | "
                   f"{r['time_ratio']:.2f} | {r['checks']:.0f} | {r['us_per_check']:.1f} | "
                   f"{r['colliding']}/{r['count']} | {r['own_check']}/{r['count']} | "
                   f"{r['half_margin']}/{r['count']} |")
    out.append("")
    out.append("For scale: VAMP's authors report a median of 57 µs for SHORTCUT+BSPLINE on the Panda (AMD Ryzen 9 "
               "7950X; median path cost from 7.76 to 4.90). Their check is discrete, in single precision, 8 "
               "configurations at a time with SIMD; the times above are double precision, one configuration at a "
               "time, and under 'certified' a proof that every motion is free of collision.\n")
    if checks:
        machine = f" on {context['num_cpus']} CPUs at {context['mhz_per_cpu']} MHz" if context else ""
        out.append(f"One state check (ompl_ext_arm_checks, Google Benchmark{machine}; states drawn uniformly in the "
                   "joint limits):\n")
        out.append("| scene | isValid [µs] | contactDistance [µs] | FCL re-check [µs] | valid states |")
        out.append("|---|---:|---:|---:|---:|")
        for scene, row in sorted(checks.items()):
            if "isValid" not in row:
                continue
            out.append(f"| {scene} | {row['isValid']:.2f} | {row['contactDistance']:.2f} | "
                       f"{row['fclReferenceCheck']:.2f} | {row['valid_fraction']:.2f} |")
        if "forwardKinematics" in checks.get("all", {}):
            out.append(f"\nForward kinematics of the 59 spheres alone: {checks['all']['forwardKinematics']:.2f} µs.")
        out.append("")
