"""Planners at equal time budgets (OMPL benchmark databases): tables, the headline, plots and path pictures."""
import math

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from .common import describe, fmt, save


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
        cells.append(fmt(row["ratio"], ".6f"))  # six places: an "at or below" by 1e-5 shows
        if aorrtc:
            cells.append(fmt(row.get("aorrtc_ratio"), ".6f"))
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
