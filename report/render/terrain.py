"""Uneven terrain: the paper's scenario, the optimisers, the planners and the geodesic's cost."""
import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from .common import fmt, fraction_of, save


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
