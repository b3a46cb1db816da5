"""The optimisers against PathSimplifier and rope shortcutting: open space, spaces a user brings, the user's own
checker, among obstacles, from the optimal class, scaling."""
import matplotlib.pyplot as plt

from .common import describe, fraction_of, save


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
