"""The robots themselves: trips, sweeps, among obstacles, and the animation."""
import os

import matplotlib.pyplot as plt
import numpy as np

from .common import save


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
